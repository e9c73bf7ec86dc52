// SPDX-License-Identifier: MIT
// hamilton/lie_spline.hpp - LieSpline: the cumulative cubic B-spline on any Lie group of
// hamilton (a `Group` descriptor, docs/adding-a-group.md), with uniform knots, and its
// body velocity and body acceleration in closed form.
//
// The curve (Kim, Kim and Shin, "A general construction scheme for unit quaternion curves
// with simple high order derivatives", SIGGRAPH 1995; on SE(3): Lovegrove, Patron-Perez and
// Sibley, "Spline Fusion", BMVC 2013): with control points x_0 .. x_(n-1), start time t0
// and knot spacing dt, on segment i (t in [t0 + i dt, t0 + (i + 1) dt], u = (t - t0) / dt - i)
//   x(t) = x_i Exp(B1(u) W1) Exp(B2(u) W2) Exp(B3(u) W3),  Wj = minus(x_(i+j), x_(i+j-1)),
// with the cumulative basis of the uniform cubic B-spline, Bj = sum_(l >= j) b_l of the
// ordinary basis b_0 = (1 - u)^3 / 6, b_1 = (3u^3 - 6u^2 + 4) / 6, b_2 = (-3u^3 + 3u^2 +
// 3u + 1) / 6, b_3 = u^3 / 6:
//   B1 = (5 + 3u - 3u^2 + u^3) / 6,  B2 = (1 + 3u + 3u^2 - 2u^3) / 6,  B3 = u^3 / 6.
// In a vector space (Exp = +) this is the ordinary uniform cubic B-spline of the x_i.
//
// The derivatives (Sommer, Usenko, Schubert, Demmel and Cremers, "Efficient derivative
// computation for cumulative B-splines on Lie groups", CVPR 2020): with A_j = Exp(Bj Wj),
// the partial products X_j = x_i A_1 .. A_j have body velocities w_j = X_j^-1 dX_j/dt,
//   w_j = Ad(A_j^-1) w_(j-1) + Bj' Wj,                                   w_0 = 0,
// since A_j^-1 dA_j/dt = Bj' Wj (each A_j moves on a one-parameter subgroup); differentiating
// once more, with d/dt Ad(A_j^-1) = -Bj' ad(Wj) Ad(A_j^-1) and [Wj, Wj] = 0,
//   a_j = Ad(A_j^-1) a_(j-1) + Bj'' Wj + [w_j, Bj' Wj],                  a_0 = 0,
// (' = d/dt: the u-derivatives over dt and dt^2). The velocity is w_3, the acceleration a_3,
// both as tangents: x^-1 dx/dt = hat(w_3). The Lie bracket is the commutator of the
// algebra's matrices, [a, b] = vee(hat(a) hat(b) - hat(b) hat(a)), which every group has
// through hat and vee (for SO(3) it is a x b, so3::bracket; for SE(3) se3::bracket).
//
// The curve is C^2 (the basis is), and it does not pass through its control points: at the
// knot t0 + i dt (u = 0) it is x_i Exp(5/6 W1) Exp(1/6 W2), which in a vector space is
// (x_i + 4 x_(i+1) + x_(i+2)) / 6.
#ifndef HAMILTON_LIE_SPLINE_HPP
#define HAMILTON_LIE_SPLINE_HPP

#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"

namespace hamilton {

/// The value, body velocity and body acceleration of a LieSpline at one time.
template <class G, class T>
struct LieSplineState {
  typename G::template Element<T> value;         ///< x(t)
  typename G::template Tangent<T> velocity;      ///< w with x^-1 dx/dt = hat(w)
  typename G::template Tangent<T> acceleration;  ///< dw/dt
};

/// The cumulative cubic B-spline on the Lie group G (a `Group` descriptor: so3::Group,
/// se3::Group, se2::Group, ...) with uniform knots, as Sophus' BasisSpline and the
/// continuous-time estimators (Lovegrove et al. 2013, Sommer et al. 2020) use it; the curve
/// and its derivatives are those of the header comment.
///
/// n control points x_0 .. x_(n-1) (n >= 4) give n - 3 segments; segment i is shaped by
/// x_i .. x_(i+3) and covers [t0 + i dt, t0 + (i + 1) dt], so the curve is defined on
/// [t_min(), t_max()] = [t0, t0 + (n - 3) dt]. Its derivatives are in closed form, in
/// units of T's time: velocity(t) = w with x(t)^-1 dx/dt = hat(w) (the right-trivialised,
/// body-frame velocity; for SO(3) the body angular rate as RotationSpline's), and
/// acceleration(t) = dw/dt. Each segment costs three Exp, three Log (minus), two adjoints
/// and two brackets for all three quantities (evaluate()).
///
/// The control points are approximated, not interpolated (see the header comment). The
/// evaluation is also offered without a LieSpline object, on a span of control points
/// (LieSpline::evaluate(points, t0, dt, t)), which is constexpr; the object itself holds a
/// std::vector.
///
/// Defined results for every input (docs/degenerate-input.md):
/// - t outside [t_min(), t_max()] (infinite too) is clamped into it: value, velocity and
///   acceleration are those at the nearer end (so outside, velocity is not the derivative of
///   value, which is constant there). A time on a knot belongs to the segment that starts
///   there; t_max() to the last segment at u = 1.
/// - A NaN t: value, velocity and acceleration all NaN.
/// - Fewer than 4 control points, dt not finite and > 0, or t0 not finite: HAMILTON_ASSERT
///   in the constructor; past it valid() is false and every evaluation all NaN. The
///   default-constructed spline is not valid either (no assertion).
/// - A NaN control point x_k: NaN on the segments that read it (k - 3 .. k), the others
///   unchanged.
/// - Consecutive control points a half turn apart: Wj is minus's principal branch (its
///   rotation angle pi, one of the two half-turn tangents as minus documents it), so the
///   segment turns the way that branch says.
template <class G, class T>
class LieSpline {
 public:
  using Element = typename G::template Element<T>;    ///< the group type
  using Tangent = typename G::template Tangent<T>;    ///< the tangent type
  using Jacobian = typename G::template Jacobian<T>;  ///< the adjoint's type
  using State = LieSplineState<G, T>;                 ///< value, velocity, acceleration

  /// No control points: not valid(), every evaluation all NaN.
  LieSpline() = default;

  /// The spline of control points (copied) with start time t0 and knot spacing dt.
  LieSpline(std::span<const Element> control_points, T t0, T dt)
      : points_(control_points.begin(), control_points.end()), t0_(t0), dt_(dt) {
    HAMILTON_ASSERT(points_.size() >= 4, "LieSpline: at least 4 control points");
    HAMILTON_ASSERT(valid_timing(t0, dt), "LieSpline: t0 must be finite and dt finite and > 0");
  }

  /// The spline of control points (moved in) with start time t0 and knot spacing dt.
  LieSpline(std::vector<Element>&& control_points, T t0, T dt)
      : points_(static_cast<std::vector<Element>&&>(control_points)), t0_(t0), dt_(dt) {
    HAMILTON_ASSERT(points_.size() >= 4, "LieSpline: at least 4 control points");
    HAMILTON_ASSERT(valid_timing(t0, dt), "LieSpline: t0 must be finite and dt finite and > 0");
  }

  /// Whether there are at least 4 control points and the timing is valid (see the class
  /// comment).
  [[nodiscard]] bool valid() const noexcept { return valid(points_, t0_, dt_); }
  /// The control points, as given.
  [[nodiscard]] std::span<const Element> control_points() const noexcept { return points_; }
  /// The start time t0: the time of the first segment's start.
  [[nodiscard]] T t0() const noexcept { return t0_; }
  /// The knot spacing dt.
  [[nodiscard]] T dt() const noexcept { return dt_; }
  /// The start of the range of definition: t0.
  [[nodiscard]] T t_min() const noexcept { return t0_; }
  /// The end of the range of definition: t0 + (n - 3) dt (t0 for fewer than 4 points).
  [[nodiscard]] T t_max() const noexcept { return t_max(points_, t0_, dt_); }

  /// The value, body velocity and body acceleration at t (cheaper than the three calls).
  [[nodiscard]] State evaluate(T t) const noexcept { return evaluate(points_, t0_, dt_, t); }
  /// The value x(t).
  [[nodiscard]] Element operator()(T t) const noexcept { return evaluate(t).value; }
  /// The value x(t).
  [[nodiscard]] Element value(T t) const noexcept { return evaluate(t).value; }
  /// The body velocity w: x(t)^-1 dx/dt = hat(w), per unit of time.
  [[nodiscard]] Tangent velocity(T t) const noexcept { return evaluate(t).velocity; }
  /// The body acceleration dw/dt, per unit of time squared.
  [[nodiscard]] Tangent acceleration(T t) const noexcept { return evaluate(t).acceleration; }

  /// Whether control points, t0 and dt make a valid spline: at least 4 points, t0 finite,
  /// dt finite and > 0.
  [[nodiscard]] HAMILTON_HOST_DEVICE static constexpr bool valid(std::span<const Element> points,
                                                                 T t0, T dt) noexcept {
    return points.size() >= 4 && valid_timing(t0, dt);
  }

  /// t0 + (n - 3) dt for n control points (t0 for fewer than 4).
  [[nodiscard]] HAMILTON_HOST_DEVICE static constexpr T t_max(std::span<const Element> points, T t0,
                                                              T dt) noexcept {
    return points.size() >= 4 ? t0 + T(points.size() - 3) * dt : t0;
  }

  /// The value, body velocity and body acceleration at t of the spline of points, t0 and
  /// dt, without a LieSpline object (constexpr; the same results as LieSpline::evaluate,
  /// including the defined results of the class comment, without the assertion).
  [[nodiscard]] HAMILTON_HOST_DEVICE static constexpr State evaluate(
      std::span<const Element> points, T t0, T dt, T t) noexcept {
    if (!valid(points, t0, dt) || math::detail::is_nan(t)) return nan_state();
    const std::size_t segments = points.size() - 3;
    const T s = (t - t0) / dt;  // in segment units; not NaN: t0, dt finite, t not NaN
    std::size_t i = 0;
    T u = T(0);
    if (!(s > T(0))) {
      u = T(0);
    } else if (!(s < T(segments))) {
      i = segments - 1;
      u = T(1);
    } else {
      i = static_cast<std::size_t>(s);  // 0 <= s < segments: representable
      if (i >= segments) i = segments - 1;
      u = s - T(i);
    }
    return segment(points.subspan(i, 4), u, dt);
  }

  /// The cumulative basis functions B1, B2, B3 of the uniform cubic B-spline at u (the header
  /// comment) and their first and second derivatives in u.
  struct Basis {
    T b[3];    ///< B1(u), B2(u), B3(u)
    T db[3];   ///< their derivatives in u
    T ddb[3];  ///< their second derivatives in u
  };
  /// The cumulative basis at u (u in [0, 1] on a segment; any u gives the polynomials).
  [[nodiscard]] HAMILTON_HOST_DEVICE static constexpr Basis basis(T u) noexcept {
    const T u2 = u * u, u3 = u2 * u;
    const T one_minus = T(1) - u;
    return {{(T(5) + T(3) * u - T(3) * u2 + u3) / T(6),
             (T(1) + T(3) * u + T(3) * u2 - T(2) * u3) / T(6), u3 / T(6)},
            {one_minus * one_minus / T(2), (T(1) + T(2) * u - T(2) * u2) / T(2), u2 / T(2)},
            {u - T(1), T(1) - T(2) * u, u}};
  }

  /// The Lie bracket [a, b] = ad(a) b = vee(hat(a) hat(b) - hat(b) hat(a)), from G's hat and
  /// vee (so it exists for every group).
  [[nodiscard]] HAMILTON_HOST_DEVICE static constexpr Tangent bracket(const Tangent& a,
                                                                      const Tangent& b) noexcept {
    const auto ha = G::hat(a);
    const auto hb = G::hat(b);
    return G::vee(ha * hb - hb * ha);
  }

 private:
  HAMILTON_HOST_DEVICE static constexpr bool valid_timing(T t0, T dt) noexcept {
    const T max = math::constants<T>::max();
    return t0 >= -max && t0 <= max && dt > T(0) && dt <= max;
  }

  HAMILTON_HOST_DEVICE static constexpr State nan_state() noexcept {
    const Tangent nan = Tangent{} * math::constants<T>::quiet_nan();
    return {G::exp(nan), nan, nan};
  }

  // One segment, from its four control points p[0..3], at u, with knot spacing dt: the
  // recursions of the header comment, the u-derivatives scaled by 1 / dt and 1 / dt^2.
  HAMILTON_HOST_DEVICE static constexpr State segment(std::span<const Element> p, T u,
                                                      T dt) noexcept {
    const Basis k = basis(u);
    const T inv = T(1) / dt;
    const T inv2 = inv * inv;
    // j = 1: w_0 = a_0 = 0, so no adjoint and no bracket ([w_1, B1' W1] = 0).
    const Tangent w1 = G::minus(p[1], p[0]);
    Element x = p[0] * G::exp(w1 * k.b[0]);
    Tangent w = w1 * (k.db[0] * inv);
    Tangent a = w1 * (k.ddb[0] * inv2);
    for (std::size_t j = 1; j < 3; ++j) {
      const Tangent wj = G::minus(p[j + 1], p[j]);
      const Element step = G::exp(wj * k.b[j]);
      x = x * step;
      const Jacobian ad_inv = G::adjoint(step.inverse());
      const Tangent dw = wj * (k.db[j] * inv);
      w = ad_inv * w + dw;
      a = ad_inv * a + wj * (k.ddb[j] * inv2) + bracket(w, dw);
    }
    return {x, w, a};
  }

  std::vector<Element> points_;
  T t0_ = T(0);
  T dt_ = T(1);
};

}  // namespace hamilton

#endif  // HAMILTON_LIE_SPLINE_HPP
