// SPDX-License-Identifier: MIT
// hamilton/sim3.hpp - the calculus of the similarity group Sim(3) on Similarity: tangents,
// hat and vee, Exp and Log, the adjoint, the right and left Jacobians and their inverses,
// plus, minus, lplus, lminus and between with the Jacobians of every operation,
// interpolation, random elements, and the group as a type (Group).
//
// Conventions as so3.hpp and se3.hpp (docs/lie-groups.md): right perturbations,
// X (+) tau = X Exp(tau); the tangent in Sophus' order tau = (upsilon, omega, sigma):
// translation part upsilon (3), rotation part omega (3), log-scale sigma (1); 7x7 matrices
// in the same order.
//
// Formulas (re-derived; Sophus' sim3.hpp and sim_details.hpp give the same W and adjoint):
// - hat(tau) = [[omega]x + sigma I, upsilon; 0 0];
// - Exp(tau) = (rotation Exp(omega), translation W upsilon, scale e^sigma), where
//   W = int_0^1 e^(sigma r) Exp(r omega) dr = phi1(M), M = sigma I + [omega]x,
//   phi1(x) = (e^x - 1) / x (Strasdat, "Local accuracy and global consistency for efficient
//   visual SLAM", PhD thesis 2012, A.5);
// - a function f(M) of M is C I + A Omega + B Omega^2, Omega = [omega]x, with, for
//   z = sigma + i theta (theta = |omega|): C = f(sigma), A theta = Im f(z),
//   B theta^2 = f(sigma) - Re f(z) (M has the eigenvalues sigma, sigma +- i theta);
// - the left Jacobian phi1(ad tau) is block upper-triangular
//   [[W, Q, -phi2(M) upsilon], [0, Jl_so3(omega), 0], [0, 0, 1]], phi2(x) = (phi1(x) - 1) / x.
#ifndef HAMILTON_SIM3_HPP
#define HAMILTON_SIM3_HPP

#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/detail/lie_series.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/similarity.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::sim3 {

/// The group element: a Similarity (rotation, translation, scale).
template <class T>
using Element = Similarity<T>;

/// The number of degrees of freedom of Sim(3).
inline constexpr std::size_t dof = 7;

/// A 7x7 matrix on tangents (Jacobians, adjoints), in the order [upsilon; omega; sigma].
template <class T>
using Jacobian = Matrix<T, dof, dof>;

/// A tangent vector of Sim(3) in Sophus' order: translation part upsilon (`linear`, entries
/// 0-2), rotation part omega (`angular`, entries 3-5), log-scale sigma (`scale`, entry 6).
/// As an Eigen 7-vector, [linear; angular; scale].
template <Real T>
struct Tangent {
  using Scalar = T;                      ///< The scalar type.
  static constexpr std::size_t dof = 7;  ///< The number of components.
  Vector3<T> linear{};                   ///< upsilon
  Vector3<T> angular{};                  ///< omega
  T scale{};                             ///< sigma, the logarithm of the scale

  /// The zero tangent.
  constexpr Tangent() noexcept = default;
  /// (linear, angular, scale) = (upsilon, omega, sigma).
  HAMILTON_HOST_DEVICE constexpr Tangent(const Vector3<T>& upsilon, const Vector3<T>& omega,
                                         std::type_identity_t<T> sigma) noexcept
      : linear(upsilon), angular(omega), scale(sigma) {}
  /// From a tangent of another scalar, each component converted with static_cast
  /// (explicit, as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Tangent(const Tangent<U>& o) noexcept
      : linear(o.linear), angular(o.angular), scale(static_cast<T>(o.scale)) {}
  /// The same tangent in scalar U, each component converted with static_cast.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<U> cast() const noexcept {
    return Tangent<U>(*this);
  }
  /// From an Eigen 7-vector [linear; angular; scale].
  template <class Derived>
  requires EigenShape<Derived, T, 7, 1>
  [[nodiscard]] static Tangent from_eigen(const Eigen::MatrixBase<Derived>& e) {
    const auto& v = e.eval();
    return {Vector3<T>{v[0], v[1], v[2]}, Vector3<T>{v[3], v[4], v[5]}, v[6]};
  }
  /// To an Eigen 7-vector [linear; angular; scale].
  [[nodiscard]] Eigen::Matrix<T, 7, 1> to_eigen() const {
    Eigen::Matrix<T, 7, 1> v;
    v << linear[0], linear[1], linear[2], angular[0], angular[1], angular[2], scale;
    return v;
  }
  /// Component i of [linear; angular; scale]; precondition i < 7.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T operator[](std::size_t i) const noexcept {
    return i < 3 ? linear[i] : i < 6 ? angular[i - 3] : scale;
  }
  /// The squared Euclidean norm of the 7 components.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return linear.squared_norm() + angular.squared_norm() + scale * scale;
  }

  /// Sum.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator+(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear + b.linear, a.angular + b.angular, a.scale + b.scale};
  }
  /// Difference.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear - b.linear, a.angular - b.angular, a.scale - b.scale};
  }
  /// Negation.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a) noexcept {
    return {-a.linear, -a.angular, -a.scale};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Tangent& a, T s) noexcept {
    return {a.linear * s, a.angular * s, a.scale * s};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(T s, const Tangent& a) noexcept {
    return {a.linear * s, a.angular * s, a.scale * s};
  }
  /// A 7x7 matrix times a tangent.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Matrix<T, 7, 7>& m,
                                                          const Tangent& a) noexcept {
    T r[7] = {};
    for (std::size_t i = 0; i < 7; ++i) {
      for (std::size_t j = 0; j < 7; ++j) r[i] += m(i, j) * a[j];
    }
    return {Vector3<T>{r[0], r[1], r[2]}, Vector3<T>{r[3], r[4], r[5]}, r[6]};
  }
  /// Exact component-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Tangent& a,
                                                        const Tangent& b) noexcept {
    return a.linear == b.linear && a.angular == b.angular && a.scale == b.scale;
  }
};

namespace detail {

// f(M) = c I + a Omega + b Omega^2 for M = sigma I + Omega, Omega = [omega]x (see the file
// comment: c = f(sigma), a theta = Im f(z), b theta^2 = f(sigma) - Re f(z)).
template <class T>
struct Coefficients {
  T c, a, b;
};

// The number of power-series terms for |z|^2 = sigma^2 + theta^2 < 1: the term k is at most
// k^2 / (k + 1)! relative, below 2.3e-8 (float, 13 terms), 2e-20 (double, 22), 2e-24
// (x87 long double, 25); binary128 uses 29, the most inverse_factorial allows (3e-30).
template <class T>
HAMILTON_HOST_DEVICE constexpr std::size_t power_terms() noexcept {
  constexpr int d = std::numeric_limits<math::RealOf<T>>::digits;
  return d <= 24 ? 13 : d <= 53 ? 22 : d <= 64 ? 25 : 29;
}

// sum_k x^k / (k + m)! for |x| < 1/2, m = 1 or 2 (phi1, phi2 of a real argument).
template <class T>
HAMILTON_HOST_DEVICE constexpr T phi_real_series(std::size_t m, const T& x) noexcept {
  const std::size_t n = power_terms<T>();
  T s = T(static_cast<math::RealOf<T>>(hamilton::detail::lie::inverse_factorial[n - 1 + m]));
  for (std::size_t k = n - 1; k-- > 0;) {
    s = s * x + T(static_cast<math::RealOf<T>>(hamilton::detail::lie::inverse_factorial[k + m]));
  }
  return s;
}

// The coefficients of phi_m(M) (m = 1: W; m = 2: phi2) by the power series
// sum_k z^k / (k + m)!, with z^k = P_k + i theta Q_k and D_k = (sigma^k - P_k) / theta^2
// carried as real polynomials in sigma and theta^2 (no division by theta):
// P_k+1 = sigma P_k - theta^2 Q_k, Q_k+1 = P_k + sigma Q_k, D_k+1 = sigma D_k + Q_k.
template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> phi_series(std::size_t m, const T& sigma,
                                                          const T& t2) noexcept {
  T p = T(1), q = T(0), d = T(0), sk = T(1);
  const auto f = [&](std::size_t k) {
    return T(static_cast<math::RealOf<T>>(hamilton::detail::lie::inverse_factorial[k + m]));
  };
  Coefficients<T> r{f(0), T(0), T(0)};
  const std::size_t n = power_terms<T>();
  for (std::size_t k = 1; k < n; ++k) {
    const T pn = sigma * p - t2 * q;
    const T qn = p + sigma * q;
    d = sigma * d + q;
    p = pn;
    q = qn;
    sk = sk * sigma;
    const T fk = f(k);
    r.c += fk * sk;
    r.a += fk * q;
    r.b += fk * d;
  }
  return r;
}

// The coefficients of W = phi1(M): the power series for sigma^2 + theta^2 < 1, else the
// closed forms (with e = e^sigma, C = (e - 1) / sigma, sinc = sin theta / theta,
// h = (1 - cos theta) / theta^2 from lie::coefficients, half-angle forms that do not cancel)
//   A = (sigma e sinc - sigma C + theta^2 e h) / |z|^2,
//   B = (sigma e h - e sinc + C) / |z|^2,
// which are Im phi1(z) / theta and (C - Re phi1(z)) / theta^2 with the common factor
// theta (and theta^2) divided out by hand, so neither divides by a small theta.
template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> w_coefficients(const T& sigma,
                                                              const T& t2) noexcept {
  const T z2 = sigma * sigma + t2;
  if (z2 < T(1)) return phi_series(1, sigma, t2);
  const T e = math::exp(sigma);
  const T c = math::abs(sigma) < T(0.5) ? phi_real_series(1, sigma) : (e - T(1)) / sigma;
  const auto k = hamilton::detail::lie::coefficients(t2);
  // e (t2 a) = e (1 - cos t) <= 2 e: no product t2 e, which overflows for huge t.
  return {c, (sigma * e * k.sinc - sigma * c + e * (t2 * k.a)) / z2,
          (sigma * e * k.a - e * k.sinc + c) / z2};
}

// The coefficients of phi2(M) = (W - I) M^-1, from those of W (closed forms: with
// phi2(z) = (phi1(z) - 1) / z, Im phi1(z) = theta A and Re phi1(z) = C - theta^2 B,
//   A2 = (sigma A + 1 - C + theta^2 B) / |z|^2,  B2 = (C2 + sigma B - A) / |z|^2).
template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> phi2_coefficients(
    const T& sigma, const T& t2, const Coefficients<T>& w) noexcept {
  const T z2 = sigma * sigma + t2;
  if (z2 < T(1)) return phi_series(2, sigma, t2);
  const T c2 = math::abs(sigma) < T(0.5) ? phi_real_series(2, sigma) : (w.c - T(1)) / sigma;
  return {c2, (sigma * w.a + (T(1) - w.c) + t2 * w.b) / z2, (c2 + sigma * w.b - w.a) / z2};
}

// The coefficients of W^-1 from those of W = C + A Omega + B Omega^2, by solving
// (C + A Omega + B Omega^2)(c + a Omega + b Omega^2) = I with Omega^3 = -theta^2 Omega:
// c = 1 / C, a = -A / D, b = (A^2 - B (C - theta^2 B)) / (C D), D = |phi1(z)|^2 =
// (C - theta^2 B)^2 + theta^2 A^2 > 0 except where e^z = 1, z != 0 (sigma = 0, theta = 2 pi k).
template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> inverse_coefficients(const Coefficients<T>& w,
                                                                    const T& t2) noexcept {
  const T re = w.c - t2 * w.b;
  const T dd = re * re + t2 * w.a * w.a;
  return {T(1) / w.c, -w.a / dd, (w.a * w.a - w.b * re) / (w.c * dd)};
}

// c I + a Omega + b Omega^2 as a matrix (Omega^2 = omega omega^T - theta^2 I).
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> to_matrix(const Coefficients<T>& k,
                                                    const Vector3<T>& omega, const T& t2) noexcept {
  return hamilton::detail::lie::combine(k.c - k.b * t2, k.a, k.b, omega);
}

// The number of series terms of the coupling block at |tau_h|^2 <= 1/64: term j is below
// (j + 1) 8^-j / (j + 2)! relative.
template <class T>
HAMILTON_HOST_DEVICE constexpr std::size_t coupling_terms() noexcept {
  constexpr int d = std::numeric_limits<math::RealOf<T>>::digits;
  return d <= 24 ? 6 : d <= 53 ? 11 : d <= 64 ? 13 : 21;
}

// The block Q (rows upsilon, columns omega) of the left Jacobian phi1(ad tau), the one block
// without a closed form here. Method (convergent, no cancellation): phi1(2Y) =
// (e^Y + I) phi1(Y) / 2 applied to Y = ad tau, where e^(ad tau) = Ad(Exp(tau)) is known in
// closed form. tau is halved k times until sigma^2 + theta^2 <= 1/64 (upsilon enters
// linearly and does not need it), Q at tau / 2^k is the series
//   Q = sum_j S_j / (j + 2)!,  S_0 = U,  S_j = M S_j-1 + U Omega^j  (U = [upsilon]x),
// and each doubling is Q <- ((s R + I) Q + [t]x R Jl_so3(omega)) / 2 with (R, t, s) =
// Exp(tau'), tau' the tangent before doubling. Each level uses its own closed-form Exp, so
// errors do not compound through a matrix power. A sigma or theta that is inf or NaN gives
// NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> coupling_block(const Tangent<T>& tau) noexcept;

}  // namespace detail

/// The Lie-algebra matrix [[omega]x + sigma I, upsilon; 0 0 0 0] (4x4).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix4<T> hat(const Tangent<T>& tau) noexcept {
  Matrix4<T> m;
  Matrix3<T> a = so3::hat(tau.angular);
  for (std::size_t i = 0; i < 3; ++i) a(i, i) = tau.scale;
  m.set_block(0, 0, a);
  for (std::size_t i = 0; i < 3; ++i) m(i, 3) = tau.linear[i];
  return m;
}

/// The tangent of a 4x4 matrix: upsilon from the last column, omega from the skew part of
/// the 3x3 block ((m - m^T) / 2, as so3::vee), sigma the mean of its diagonal, evaluated as
/// m00 + ((m11 - m00) + (m22 - m00)) / 3 so that three equal entries give that entry
/// exactly; the bottom row is not read. vee(hat(tau)) == tau exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> vee(const Matrix4<T>& m) noexcept {
  const Matrix3<T> a = m.template block<3, 3>(0, 0);
  return {Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}, so3::vee(a),
          a(0, 0) + ((a(1, 1) - a(0, 0)) + (a(2, 2) - a(0, 0))) / T(3)};
}

/// Exp(upsilon, omega, sigma) = (rotation Exp(omega), translation W upsilon, scale
/// e^sigma), W = phi1(sigma I + [omega]x) (file comment). Exp(0) is the identity exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> exp(const Tangent<T>& tau) noexcept {
  const T t2 = tau.angular.squared_norm();
  const auto w = detail::w_coefficients(tau.scale, t2);
  return {so3::exp(tau.angular), detail::to_matrix(w, tau.angular, t2) * tau.linear,
          math::exp(tau.scale)};
}

/// exp of an Eigen 7-vector expression [upsilon; omega; sigma] (the scalar is deduced).
template <class E>
requires EigenFixed<E, 7, 1>
[[nodiscard]] auto exp(const E& tau) noexcept {
  return exp(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Log(x) = (W^-1 t, omega, log s), omega = so3::log(R) in the ball |omega| <= pi (the
/// principal branch: rotation angle in [0, pi]); W^-1 in closed form (detail).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> log(const Similarity<T>& x) noexcept {
  const Vector3<T> omega = so3::log(x.rotation());
  const T sigma = math::log(x.scale());
  const T t2 = omega.squared_norm();
  const auto wi = detail::inverse_coefficients(detail::w_coefficients(sigma, t2), t2);
  return {detail::to_matrix(wi, omega, t2) * x.translation(), omega, sigma};
}

/// The adjoint [[sR, [t]x R, -t], [0, R, 0], [0, 0, 1]]: Exp(Ad(x) tau) = x Exp(tau) x^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> adjoint(const Similarity<T>& x) noexcept {
  const Matrix3<T> r = x.rotation().to_matrix();
  Jacobian<T> m;
  m.set_block(0, 0, r * x.scale());
  m.set_block(0, 3, so3::hat(x.translation()) * r);
  m.set_block(3, 3, r);
  for (std::size_t i = 0; i < 3; ++i) m(i, 6) = -x.translation()[i];
  m(6, 6) = T(1);
  return m;
}

/// The left Jacobian phi1(ad tau) = [[W, Q, -phi2(M) upsilon], [0, Jl_so3(omega), 0],
/// [0, 0, 1]]: Exp(tau + d) = Exp(Jl d + O(|d|^2)) Exp(tau). W, phi2 and Jl_so3 in closed
/// form; Q by the doubling method of detail::coupling_block (no closed form here).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian(
    const Tangent<T>& tau) noexcept {
  const T t2 = tau.angular.squared_norm();
  const auto w = detail::w_coefficients(tau.scale, t2);
  const auto p2 = detail::phi2_coefficients(tau.scale, t2, w);
  Jacobian<T> m;
  m.set_block(0, 0, detail::to_matrix(w, tau.angular, t2));
  m.set_block(0, 3, detail::coupling_block(tau));
  m.set_block(3, 3, so3::left_jacobian(tau.angular));
  const Vector3<T> c = -(detail::to_matrix(p2, tau.angular, t2) * tau.linear);
  for (std::size_t i = 0; i < 3; ++i) m(i, 6) = c[i];
  m(6, 6) = T(1);
  return m;
}

/// The right Jacobian Jr(tau) = Jl(-tau): Exp(tau + d) = Exp(tau) Exp(Jr d + O(|d|^2)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian(
    const Tangent<T>& tau) noexcept {
  return left_jacobian(-tau);
}

/// Jl(tau)^-1 = [[W^-1, -W^-1 Q Jl_so3^-1, -W^-1 c], [0, Jl_so3^-1, 0], [0, 0, 1]] (the
/// inverse of the block-triangular Jl, with W^-1 and Jl_so3^-1 in closed form, c the
/// sigma column of Jl); defined for |omega| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  const T t2 = tau.angular.squared_norm();
  const auto w = detail::w_coefficients(tau.scale, t2);
  const auto p2 = detail::phi2_coefficients(tau.scale, t2, w);
  const Matrix3<T> wi = detail::to_matrix(detail::inverse_coefficients(w, t2), tau.angular, t2);
  const Matrix3<T> ji = so3::left_jacobian_inverse(tau.angular);
  Jacobian<T> m;
  m.set_block(0, 0, wi);
  m.set_block(0, 3, -(wi * detail::coupling_block(tau) * ji));
  m.set_block(3, 3, ji);
  const Vector3<T> c = wi * (detail::to_matrix(p2, tau.angular, t2) * tau.linear);
  for (std::size_t i = 0; i < 3; ++i) m(i, 6) = c[i];
  m(6, 6) = T(1);
  return m;
}

/// Jr(tau)^-1 = Jl(-tau)^-1; defined for |omega| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  return left_jacobian_inverse(-tau);
}

namespace detail {

template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> coupling_block(const Tangent<T>& tau) noexcept {
  T r2 = tau.angular.squared_norm() + tau.scale * tau.scale;
  if (!(r2 <= std::numeric_limits<math::RealOf<T>>::max())) {
    const T nan = std::numeric_limits<math::RealOf<T>>::quiet_NaN();
    return Matrix3<T>{nan, nan, nan, nan, nan, nan, nan, nan, nan};
  }
  std::size_t k = 0;
  T h = T(1);
  while (r2 > T(1) / T(64)) {
    r2 = r2 / T(4);
    h = h / T(2);
    ++k;
  }
  const Tangent<T> th = tau * h;
  const Matrix3<T> u = so3::hat(th.linear);
  const Matrix3<T> om = so3::hat(th.angular);
  Matrix3<T> mm = om;
  for (std::size_t i = 0; i < 3; ++i) mm(i, i) = th.scale;
  Matrix3<T> s = u, p = Matrix3<T>::identity();
  const auto f = [](std::size_t j) {
    return T(static_cast<math::RealOf<T>>(hamilton::detail::lie::inverse_factorial[j + 2]));
  };
  Matrix3<T> q = s * f(0);
  const std::size_t n = coupling_terms<T>();
  for (std::size_t j = 1; j <= n; ++j) {
    p = p * om;
    s = mm * s + u * p;
    q += s * f(j);
  }
  for (std::size_t level = 0; level < k; ++level) {
    const Tangent<T> tl = tau * h;
    const Similarity<T> x = exp(tl);
    const Matrix3<T> r = x.rotation().to_matrix();
    Matrix3<T> sr = r * x.scale();
    for (std::size_t i = 0; i < 3; ++i) sr(i, i) += T(1);
    q = (sr * q + so3::hat(x.translation()) * (r * so3::left_jacobian(tl.angular))) * T(0.5);
    h = h * T(2);
  }
  return q;
}

}  // namespace detail

/// x (+) tau = x Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> plus(
    const Similarity<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return x * exp(tau);
}

/// a (-) b = Log(b^-1 a).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> minus(const Similarity<T>& a,
                                                              const Similarity<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// Left plus: Exp(tau) x.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> lplus(
    const Similarity<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// Left minus: Log(a b^-1).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> lminus(const Similarity<T>& a,
                                                               const Similarity<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> between(
    const Similarity<T>& a, const Similarity<T>& b) noexcept {
  return a.inverse() * b;
}

/// The Jacobians of plus(x, tau) with respect to x and tau.
template <class T>
struct PlusJacobians {
  Jacobian<T> x;    ///< Ad(Exp(tau))^-1 = Ad(Exp(-tau))
  Jacobian<T> tau;  ///< Jr(tau)
};
/// The Jacobians of minus(a, b) with respect to a and b.
template <class T>
struct MinusJacobians {
  Jacobian<T> a;  ///< Jr^-1(tau), tau = minus(a, b)
  Jacobian<T> b;  ///< -Jl^-1(tau)
};
/// The Jacobians of lplus(x, tau) with respect to x and tau.
template <class T>
struct LplusJacobians {
  Jacobian<T> x;    ///< I
  Jacobian<T> tau;  ///< Ad(x)^-1 Jr(tau)
};
/// The Jacobians of lminus(a, b) with respect to a and b.
template <class T>
struct LminusJacobians {
  Jacobian<T> a;  ///< Jr^-1(tau) Ad(b), tau = lminus(a, b)
  Jacobian<T> b;  ///< -Jr^-1(tau) Ad(b)
};
/// The Jacobians of between(a, b) with respect to a and b.
template <class T>
struct BetweenJacobians {
  Jacobian<T> a;  ///< -Ad(a^-1 b)^-1
  Jacobian<T> b;  ///< I
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Jacobian<T> a;  ///< Ad(b)^-1
  Jacobian<T> b;  ///< I
};
/// The Jacobians of x * p (a point) with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix<T, 3, 7> x;  ///< [sR, -sR [p]x, sR p]
  Matrix3<T> p;       ///< sR
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const Similarity<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  static_cast<void>(x);
  return {adjoint(exp(-tau)), right_jacobian(tau)};
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const Similarity<T>& a, const Similarity<T>& b) noexcept {
  const Tangent<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const Similarity<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return {Jacobian<T>::identity(), adjoint(x.inverse()) * right_jacobian(tau)};
}

/// The Jacobians of lminus(a, b), at tau = lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const Similarity<T>& a, const Similarity<T>& b) noexcept {
  const Jacobian<T> j = right_jacobian_inverse(lminus(a, b)) * adjoint(b);
  return {j, -j};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const Similarity<T>& a, const Similarity<T>& b) noexcept {
  return {-adjoint(between(b, a)), Jacobian<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const Similarity<T>& a, const Similarity<T>& b) noexcept {
  static_cast<void>(a);
  return {adjoint(b.inverse()), Jacobian<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -Ad(x).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> inverse_jacobian(
    const Similarity<T>& x) noexcept {
  return -adjoint(x);
}

/// The Jacobians of x * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const Similarity<T>& x, const std::type_identity_t<Vector3<T>>& p) noexcept {
  const Matrix3<T> sr = x.rotation().to_matrix() * x.scale();
  Matrix<T, 3, 7> j;
  j.set_block(0, 0, sr);
  j.set_block(0, 3, -(sr * so3::hat(p)));
  const Vector3<T> c = sr * p;
  for (std::size_t i = 0; i < 3; ++i) j(i, 6) = c[i];
  return {j, sr};
}

/// A random element: rotation so3::random's (Haar-uniform), translation components
/// standard normal, log-scale standard normal (scale e^N(0, 1)); the draws of
/// detail/lie_random.hpp, the same for a seed with every standard library.
template <class T, class URBG>
[[nodiscard]] Similarity<T> random(URBG& g) {
  const UnitQuaternion<T> r = so3::random<T>(g);
  const auto a = hamilton::detail::lie::standard_normal_pair<T>(g);
  const auto b = hamilton::detail::lie::standard_normal_pair<T>(g);
  return {r, Vector3<T>{a.a, a.b, b.a}, math::exp(b.b)};
}

/// Sim(3) as a type, for generic code: its element, tangent and Jacobian types and static
/// forwarding functions.
struct Group {
  static constexpr std::size_t dof = sim3::dof;  ///< 7
  /// Similarity<T>.
  template <class T>
  using Element = sim3::Element<T>;
  /// sim3::Tangent<T>.
  template <class T>
  using Tangent = sim3::Tangent<T>;
  /// Matrix<T, 7, 7>.
  template <class T>
  using Jacobian = sim3::Jacobian<T>;
  /// sim3::exp.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return sim3::exp(tau);
  }
  /// sim3::log.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return sim3::log(x);
  }
  /// sim3::hat.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix4<T> hat(const Tangent<T>& tau) noexcept {
    return sim3::hat(tau);
  }
  /// sim3::vee.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix4<T>& m) noexcept {
    return sim3::vee(m);
  }
  /// sim3::adjoint.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return sim3::adjoint(x);
  }
  /// sim3::right_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return sim3::right_jacobian(tau);
  }
  /// sim3::left_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return sim3::left_jacobian(tau);
  }
  /// sim3::right_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return sim3::right_jacobian_inverse(tau);
  }
  /// sim3::left_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return sim3::left_jacobian_inverse(tau);
  }
  /// sim3::plus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(const Element<T>& x,
                                                        const Tangent<T>& tau) noexcept {
    return sim3::plus(x, tau);
  }
  /// sim3::minus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return sim3::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean: the element m with sum_i w_i minus(x_i, m) = 0,
/// iterated as so3::average (detail/lie_mean.hpp: the same start, stopping rule and
/// weights). Where the rotations and translations are equal, the scale is the weighted
/// geometric mean of the scales.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> average(
    std::span<const Similarity<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::sim3

namespace hamilton {

/// The geodesic from a (t = 0) to b (t = 1) in Sim(3): a Exp(t minus(b, a)), constant
/// velocity in a's moving frame; the shorter rotation (angle <= pi); the scale moves
/// geometrically, s_a (s_b / s_a)^t.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<T> interpolate(
    const Similarity<T>& a, const Similarity<T>& b, std::type_identity_t<T> t) noexcept {
  return a * sim3::exp(sim3::minus(b, a) * t);
}

}  // namespace hamilton

#endif  // HAMILTON_SIM3_HPP
