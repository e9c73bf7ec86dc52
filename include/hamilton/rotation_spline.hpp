// SPDX-License-Identifier: MIT
// hamilton/rotation_spline.hpp - RotationSpline: interpolation of rotations at given times
// with continuous angular rate and angular acceleration (C^2).
//
// The method is SciPy's RotationSpline (scipy.spatial.transform, since 1.4; its reference
// is N. Mayorov's note "Smooth attitude interpolation", linked from SciPy's documentation):
// on segment i, R(t) = R_i Exp(theta(s)), s = t - t_i, with theta a cubic in s,
// theta(0) = 0 and theta(dt_i) = r_i = Log(R_i^-1 R_(i+1)). The body angular rate is
// omega = Jr(theta) theta' and the acceleration Jr(theta) theta'' + N(theta, theta'), where
//   N = (theta . theta') (-a1 theta x theta' + b1 theta x (theta x theta'))
//       + beta theta' x (theta x theta'),
// beta = (t - sin t) / t^3, a1 = beta_1'(t) / t and b1 = beta'(t) / t with
// beta_1 = (1 - cos t) / t^2 (the derivative of Jr along the curve). Each cubic is the
// Hermite cubic of its end rates; continuity of the acceleration at the interior knots is
// a block-tridiagonal system in the knot rates, nonlinear through N. The rates at the
// first and last knot are r_0 / dt_0 and r_(n-2) / dt_(n-2), as SciPy's.
//
// Unlike SciPy, which stops after 10 iterations or a relative step of 1e-9, the system is
// solved to its fixed point in T's precision (see RotationSpline).
#ifndef HAMILTON_ROTATION_SPLINE_HPP
#define HAMILTON_ROTATION_SPLINE_HPP

#include <cstddef>
#include <span>
#include <vector>

#include "hamilton/config.hpp"
#include "hamilton/detail/containers.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/orthonormalize.hpp"  // detail::inverse3
#include "hamilton/quaternion.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

namespace detail {

// N(theta, theta') above, with the coefficients of se3_coefficients (which are accurate
// from 0 to beyond pi): beta = b, a1 = 2 e - b, b1 = -3 g - e.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> rate_nonlinear_term(const Vector3<T>& th,
                                                              const Vector3<T>& thd) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<false>(th.squared_norm());
  const T a1 = T(2) * k.e - k.b;
  const T b1 = T(-2) * k.f;  // -3g - e
  const Vector3<T> cp = th.cross(thd);
  return (cp * (-a1) + th.cross(cp) * b1) * th.dot(thd) + thd.cross(cp) * k.b;
}

}  // namespace detail

/// Interpolation of rotations R_0 .. R_(n-1) at strictly increasing times t_0 .. t_(n-1)
/// (non-uniform) with continuous angular rate and acceleration, by SciPy's RotationSpline
/// method (see the header comment); values, rates and accelerations agree with SciPy 1.10
/// to SciPy's own solver tolerance (tests/rotation_spline_test.cpp). The knot rates are
/// iterated until a step changes them by at most 4 eps relative, or, once below sqrt(eps),
/// no longer shrinks; at most 64 times (iterations() tells how many). It allocates (std::vector),
/// so it is not constexpr.
/// - The sign of each R_i does not matter: segments take the short way, |r_i| <= pi.
/// - t outside [t_0, t_(n-1)] extrapolates the first or last segment's cubic, as SciPy.
/// - One rotation: that rotation at every t, zero rate and acceleration. None: the identity.
/// - Times not strictly increasing, not finite (or with a difference that overflows), or
///   not as many as the rotations (HAMILTON_ASSERT; past it, valid() is false) and a NaN
///   t: value, rate and acceleration all NaN. A NaN rotation gives NaN on every segment its
///   solve reaches. Times so close that r_i / dt_i overflows give infinite or NaN rates, as
///   IEEE's division does.
template <class T>
class RotationSpline {
 public:
  /// No rotations: the identity at every t.
  RotationSpline() = default;

  /// The spline through rotations[i] at times[i] (copied); solves for the knot rates.
  RotationSpline(std::span<const T> times, std::span<const UnitQuaternion<T>> rotations) {
    init(times, rotations);
  }
  /// The spline through rotations[i] at times[i] for any container of rotations
  /// (docs/reference.md, "Containers": contiguous ranges of UnitQuaternion or
  /// Eigen::Quaternion, taken as unit as stored, or Eigen matrices of 4 rows x, y, z, w),
  /// copied once into the spline: the same spline as from a span of the same values.
  template <class R>
  requires detail::Rotations<const R> && std::is_same_v<detail::container_scalar_t<R>, T>
  RotationSpline(std::span<const T> times, const R& rotations) {
    init(times, detail::view_of(rotations));
  }

  /// Whether the times were valid (see the class comment).
  [[nodiscard]] bool valid() const noexcept { return valid_; }
  /// The knot times (empty when not valid()).
  [[nodiscard]] std::span<const T> times() const noexcept { return times_; }
  /// The knot rotations, as given (empty when not valid()).
  [[nodiscard]] std::span<const UnitQuaternion<T>> rotations() const noexcept { return rotations_; }

  /// The rotation at time t.
  [[nodiscard]] UnitQuaternion<T> operator()(T t) const noexcept {
    if (!valid_ || math::detail::is_nan(t)) {
      return UnitQuaternion<T>::unchecked(detail::nan_quaternion<T>());
    }
    if (rotations_.empty()) return {};
    if (rotations_.size() == 1) return rotations_[0];
    const std::size_t i = segment(t);
    return rotations_[i] * so3::exp(theta(i, t - times_[i]));
  }

  /// The angular rate at time t in the body frame (R^T dR/dt = [omega]x), as SciPy's
  /// spline(t, 1), in radians per unit of time.
  [[nodiscard]] Vector3<T> angular_rate(T t) const noexcept {
    if (!valid_ || math::detail::is_nan(t)) return nan3();
    if (rotations_.size() < 2) return {};
    const std::size_t i = segment(t);
    const T s = t - times_[i];
    return so3::right_jacobian(theta(i, s)) * theta_dot(i, s);
  }

  /// The angular acceleration at time t, the derivative of angular_rate (SciPy's
  /// spline(t, 2)).
  [[nodiscard]] Vector3<T> angular_acceleration(T t) const noexcept {
    if (!valid_ || math::detail::is_nan(t)) return nan3();
    if (rotations_.size() < 2) return {};
    const std::size_t i = segment(t);
    const T s = t - times_[i];
    const Vector3<T> th = theta(i, s), thd = theta_dot(i, s);
    const Vector3<T> thdd = (c3_[i] * (T(6) * s) + c2_[i] * T(2));
    return so3::right_jacobian(th) * thdd + detail::rate_nonlinear_term(th, thd);
  }

  /// The number of fixed-point iterations the knot rates took (0 for fewer than 3 keys).
  [[nodiscard]] int iterations() const noexcept { return iterations_; }

 private:
  // Validates the times, copies the knots from a view of rotations (a span, or
  // detail::view_of of a container) and solves.
  template <class V>
  void init(std::span<const T> times, const V& rotations) {
    HAMILTON_ASSERT(times.size() == rotations.size(), "RotationSpline: as many times as rotations");
    bool ok = times.size() == rotations.size();
    for (std::size_t i = 0; ok && i < times.size(); ++i) {
      // Finite, increasing, and with finite differences (t_0 = -max, t_1 = max is not).
      ok = math::abs(times[i]) <= math::constants<T>::max() &&
           (i == 0 ||
            (times[i - 1] < times[i] && times[i] - times[i - 1] <= math::constants<T>::max()));
    }
    HAMILTON_ASSERT(ok, "RotationSpline: times must be finite and strictly increasing");
    valid_ = ok;
    if (!ok) return;
    times_.assign(times.begin(), times.end());
    rotations_.reserve(rotations.size());
    for (std::size_t i = 0; i < rotations.size(); ++i) rotations_.push_back(rotations[i]);
    solve();
  }

  static Vector3<T> nan3() noexcept {
    const T n = math::constants<T>::quiet_nan();
    return {n, n, n};
  }

  // The segment of t: the last knot at or before t, clamped to the segments.
  [[nodiscard]] std::size_t segment(T t) const noexcept {
    std::size_t lo = 0, hi = times_.size() - 1;  // times_[lo] <= t < times_[hi] after
    if (!(t >= times_[0])) return 0;
    if (t >= times_[hi]) return hi - 1;
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      (t < times_[mid] ? hi : lo) = mid;
    }
    return lo;
  }

  [[nodiscard]] Vector3<T> theta(std::size_t i, T s) const noexcept {
    return ((c3_[i] * s + c2_[i]) * s + c1_[i]) * s;
  }
  [[nodiscard]] Vector3<T> theta_dot(std::size_t i, T s) const noexcept {
    return (c3_[i] * (T(3) * s) + c2_[i] * T(2)) * s + c1_[i];
  }

  void solve() {
    const std::size_t n = rotations_.size();
    if (n < 2) return;
    const std::size_t segs = n - 1;
    std::vector<Vector3<T>> r(segs);  // r_i = Log(R_i^-1 R_(i+1)), |r_i| <= pi
    std::vector<T> dt(segs);
    for (std::size_t i = 0; i < segs; ++i) {
      r[i] = so3::log(rotations_[i].inverse() * rotations_[i + 1]);
      dt[i] = times_[i + 1] - times_[i];
    }
    // Knot rates omega_0 .. omega_(n-1); the ends fixed, the interior solved.
    std::vector<Vector3<T>> w(n);
    for (std::size_t i = 0; i < segs; ++i) w[i] = r[i] / dt[i];
    w[n - 1] = r[segs - 1] / dt[segs - 1];
    std::vector<Matrix3<T>> jinv(segs);  // Jr(r_i)^-1: theta'(dt_i) = Jr^-1 omega_(i+1)
    for (std::size_t i = 0; i < segs; ++i) jinv[i] = so3::right_jacobian_inverse(r[i]);
    if (n > 2) {
      // Knot i + 1 (e = i, for the unknown omega_(e+1)), e = 0 .. m - 1:
      //   (2/dt_e) Jr(r_e) omega_e + 4 (1/dt_e + 1/dt_(e+1)) omega_(e+1)
      //     + (2/dt_(e+1)) Jr(r_(e+1))^-1 omega_(e+2)
      //   = 6 (r_e / dt_e^2 + r_(e+1) / dt_(e+1)^2) - N(r_e, Jr(r_e)^-1 omega_(e+1)).
      // Block Thomas elimination, factored once: the blocks do not depend on omega.
      const std::size_t m = n - 2;
      std::vector<Matrix3<T>> lower(m), cprime(m), sinv(m);
      std::vector<Vector3<T>> base(m);
      for (std::size_t e = 0; e < m; ++e) {
        lower[e] = so3::right_jacobian(r[e]) * (T(2) / dt[e]);
        const Matrix3<T> upper = jinv[e + 1] * (T(2) / dt[e + 1]);
        const T d = T(4) * (T(1) / dt[e] + T(1) / dt[e + 1]);
        base[e] = r[e] * (T(6) / (dt[e] * dt[e])) + r[e + 1] * (T(6) / (dt[e + 1] * dt[e + 1]));
        Matrix3<T> s = Matrix3<T>::identity() * d;
        if (e > 0) s -= lower[e] * cprime[e - 1];
        sinv[e] = detail::inverse3(s);
        cprime[e] = sinv[e] * upper;
      }
      base[0] -= lower[0] * w[0];
      base[m - 1] -= jinv[m] * (T(2) / dt[m]) * w[n - 1];
      std::vector<Vector3<T>> y(m);
      const T eps = math::constants<T>::epsilon();
      T last = math::constants<T>::infinity();
      for (iterations_ = 1; iterations_ <= 64; ++iterations_) {
        for (std::size_t e = 0; e < m; ++e) {
          Vector3<T> rhs = base[e] - detail::rate_nonlinear_term(r[e], jinv[e] * w[e + 1]);
          if (e > 0) rhs -= lower[e] * y[e - 1];
          y[e] = sinv[e] * rhs;
        }
        T change = T(0);
        for (std::size_t e = m; e-- > 0;) {
          const Vector3<T> next = e + 1 < m ? y[e] - cprime[e] * w[e + 2] : y[e];
          const Vector3<T> d = next - w[e + 1];
          for (std::size_t k = 0; k < 3; ++k) {
            const T rel = math::abs(d[k]) / (T(1) + math::abs(next[k]));
            change = rel > change ? rel : change;
          }
          w[e + 1] = next;
        }
        // Converged, or stalled at rounding: a step that no longer shrinks once the change
        // is below sqrt(eps) (earlier steps may grow before the iteration settles).
        if (!(change > T(4) * eps) || (change < math::sqrt(eps) && !(change < last))) break;
        last = change;
      }
      if (iterations_ > 64) iterations_ = 64;
    }
    // Hermite cubics: theta(s) = c3 s^3 + c2 s^2 + c1 s with theta'(0) = omega_i,
    // theta(dt) = r_i and theta'(dt) = v = Jr(r_i)^-1 omega_(i+1).
    c1_.resize(segs);
    c2_.resize(segs);
    c3_.resize(segs);
    for (std::size_t i = 0; i < segs; ++i) {
      const T h = dt[i];
      const Vector3<T> v = jinv[i] * w[i + 1];
      c1_[i] = w[i];
      c2_[i] = (r[i] * T(3) - w[i] * (T(2) * h) - v * h) / (h * h);
      c3_[i] = (r[i] * T(-2) + w[i] * h + v * h) / (h * h * h);
    }
  }

  std::vector<T> times_;
  std::vector<UnitQuaternion<T>> rotations_;
  std::vector<Vector3<T>> c1_, c2_, c3_;
  bool valid_ = true;
  int iterations_ = 0;
};

/// The scalar from the rotations: RotationSpline spline(times, rotations) for any container
/// of rotations, with times convertible to std::span<const T>.
template <class Times, class R>
requires detail::Rotations<const R> RotationSpline(const Times&, const R&)
->RotationSpline<detail::container_scalar_t<R>>;

}  // namespace hamilton

#endif  // HAMILTON_ROTATION_SPLINE_HPP
