// SPDX-License-Identifier: MIT
// hamilton/so3.hpp - the calculus of the rotation group SO(3) on unit quaternions: hat and
// vee, Exp and Log, the right and left Jacobians and their inverses, the adjoint, plus and
// minus, and the Jacobians of plus, minus, composition, inversion and action.
//
// Conventions (docs/lie-groups.md; those of Sola, Deray and Atchuthan, "A micro Lie
// theory for state estimation in robotics", 2018, which manif follows):
// - right (local) perturbations: plus(q, tau) = q Exp(tau), minus(a, b) = Log(b^-1 a);
// - a Jacobian J of y = f(x) maps a local perturbation of x to one of y:
//   f(x (+) dx) = f(x) (+) (J dx + O(|dx|^2)).
//
// The coefficients of the Jacobians, functions of theta = |tau|, are evaluated from
// theta^2 = |tau|^2 by their Taylor series for theta^2 < 1/16 (8 terms, 14 for binary128
// long double: the first dropped term is below 1e-21, 1e-36 relative) and by half-angle
// closed forms above, which do not cancel
// near pi. So every entry is within a few eps of the exact value from 0 to beyond pi, and
// automatic-differentiation scalars get the right derivatives at 0.
#ifndef HAMILTON_SO3_HPP
#define HAMILTON_SO3_HPP

#include <cstddef>
#include <limits>
#include <type_traits>

#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation_vector.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::so3 {

/// The skew-symmetric matrix [v]x with [v]x p == v x p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> hat(const Vector3<T>& v) noexcept {
  return {T(0), -v[2], v[1], v[2], T(0), -v[0], -v[1], v[0], T(0)};
}

/// hat of an Eigen 3-vector expression (v; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto hat(const E& v) noexcept { return hat(Vector3(v)); }

/// The vector of the skew-symmetric part of m, (m - m^T) / 2: vee(hat(v)) == v exactly, and
/// for any m the vector whose hat is nearest to m (Frobenius norm).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> vee(const Matrix3<T>& m) noexcept {
  return {(m(2, 1) - m(1, 2)) / T(2), (m(0, 2) - m(2, 0)) / T(2), (m(1, 0) - m(0, 1)) / T(2)};
}

/// vee of an Eigen 3x3 expression (m; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires EigenFixed<E, 3, 3>
[[nodiscard]] auto vee(const E& m) noexcept { return vee(Matrix3<typename E::Scalar>(m)); }

/// Exp: the rotation by |tau| about tau / |tau| (from_rotation_vector).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> exp(const Vector3<T>& tau) noexcept {
  return from_rotation_vector(tau);
}

/// exp of an Eigen 3-vector expression (tau; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto exp(const E& tau) noexcept { return exp(Vector3(tau)); }

/// Log: the rotation vector with |tau| in [0, pi] (to_rotation_vector).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> log(const UnitQuaternion<T>& q) noexcept {
  return to_rotation_vector(q);
}

namespace detail {

// sum_k c[k] x^k over the first n coefficients by Horner's rule, for the series in theta^2.
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr T horner_n(const long double (&c)[N], std::size_t n,
                                          const T& x) noexcept {
  T s = T(static_cast<math::RealOf<T>>(c[n - 1]));
  for (std::size_t i = n - 1; i-- > 0;) s = s * x + T(static_cast<math::RealOf<T>>(c[i]));
  return s;
}

// The Taylor coefficients in theta^2: 1 / n! for the series sum_k (-1)^k t2^k / (2k + m)!,
// and the Bernoulli numbers |B_2n| / (2n)! for the inverse Jacobians' coefficient. The
// series use their first series_terms<T>() terms: 8 where long double is at most the x87
// format (the first dropped term is below 1e-21 relative, and below 1e-22 for e and g up
// to t^2 = 1/4), 14 for binary128 (below 1e-36).
inline constexpr long double inverse_factorial[32] = {1.0L / 1.0L,
                                                      1.0L / 1.0L,
                                                      1.0L / 2.0L,
                                                      1.0L / 6.0L,
                                                      1.0L / 24.0L,
                                                      1.0L / 120.0L,
                                                      1.0L / 720.0L,
                                                      1.0L / 5040.0L,
                                                      1.0L / 40320.0L,
                                                      1.0L / 362880.0L,
                                                      1.0L / 3628800.0L,
                                                      1.0L / 39916800.0L,
                                                      1.0L / 479001600.0L,
                                                      1.0L / 6227020800.0L,
                                                      1.0L / 87178291200.0L,
                                                      1.0L / 1307674368000.0L,
                                                      1.0L / 20922789888000.0L,
                                                      1.0L / 355687428096000.0L,
                                                      1.0L / 6402373705728000.0L,
                                                      1.0L / 121645100408832000.0L,
                                                      1.0L / 2432902008176640000.0L,
                                                      1.0L / 51090942171709440000.0L,
                                                      1.0L / 1124000727777607680000.0L,
                                                      1.0L / 25852016738884976640000.0L,
                                                      1.0L / 620448401733239439360000.0L,
                                                      1.0L / 15511210043330985984000000.0L,
                                                      1.0L / 403291461126605635584000000.0L,
                                                      1.0L / 10888869450418352160768000000.0L,
                                                      1.0L / 304888344611713860501504000000.0L,
                                                      1.0L / 8841761993739701954543616000000.0L,
                                                      1.0L / 265252859812191058636308480000000.0L,
                                                      1.0L / 8222838654177922817725562880000000.0L};
inline constexpr long double c_series[14] = {  // (1 - (t/2) cot(t/2)) / t^2
    1.0L / 6.0L / 2.0L,
    1.0L / 30.0L / 24.0L,
    1.0L / 42.0L / 720.0L,
    1.0L / 30.0L / 40320.0L,
    5.0L / 66.0L / 3628800.0L,
    691.0L / 2730.0L / 479001600.0L,
    7.0L / 6.0L / 87178291200.0L,
    3617.0L / 510.0L / 20922789888000.0L,
    43867.0L / 798.0L / 6402373705728000.0L,
    174611.0L / 330.0L / 2432902008176640000.0L,
    854513.0L / 138.0L / 1124000727777607680000.0L,
    236364091.0L / 2730.0L / 620448401733239439360000.0L,
    8553103.0L / 6.0L / 403291461126605635584000000.0L,
    23749461029.0L / 870.0L / 304888344611713860501504000000.0L};
template <class T>
HAMILTON_HOST_DEVICE constexpr std::size_t series_terms() noexcept {
  return std::numeric_limits<math::RealOf<T>>::digits > 64 ? 14 : 8;
}

// sum_k (-1)^k x^k / (2k + m)! over the first series_terms<T>() terms, negated when
// `negate`: sin t / t (m = 1), (1 - cos t) / t^2 (2), (t - sin t) / t^3 (3),
// (cos t - 1 + t^2/2) / t^4 (4) and, negated, (t - sin t - t^3/6) / t^5 (5).
template <class T>
HAMILTON_HOST_DEVICE constexpr T factorial_series(std::size_t m, bool negate, const T& x) noexcept {
  const auto c = [&](std::size_t k) {
    const long double v = inverse_factorial[2 * k + m];
    return T(static_cast<math::RealOf<T>>((k % 2 == 0) != negate ? v : -v));
  };
  const std::size_t n = series_terms<T>();
  T s = c(n - 1);
  for (std::size_t i = n - 1; i-- > 0;) s = s * x + c(i);
  return s;
}

// The coefficients of the Jacobians as functions of t = |tau|, from t^2.
template <class T>
struct Coefficients {
  T sinc;  // sin t / t
  T a;     // (1 - cos t) / t^2
  T b;     // (t - sin t) / t^3
};
template <class T>
struct InverseCoefficients {
  T d;  // (t/2) cot(t/2) = 1 - t^2 c
  T c;  // (1 - (t/2) cot(t/2)) / t^2
};

template <class T>
HAMILTON_HOST_DEVICE constexpr bool use_series(const T& t2) noexcept {
  return t2 < T(0.0625);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> coefficients(const T& t2) noexcept {
  if (use_series(t2))
    return {factorial_series(1, false, t2), factorial_series(2, false, t2),
            factorial_series(3, false, t2)};
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T sinc_h = h.sin / (t / T(2));
  const T sinc = sinc_h * h.cos;  // sin t / t = sin(t/2) cos(t/2) / (t/2)
  return {sinc, sinc_h * sinc_h / T(2), (T(1) - sinc) / t2};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr InverseCoefficients<T> inverse_coefficients(const T& t2) noexcept {
  if (use_series(t2)) {
    const T c = horner_n(c_series, series_terms<T>(), t2);
    return {T(1) - t2 * c, c};
  }
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T d = (t / T(2)) * h.cos / h.sin;
  return {d, (T(1) - d) / t2};
}

// Every coefficient the SE(3) Jacobians need, with one square root and one sin_cos: those
// of coefficients() (and of inverse_coefficients() when Inverse, else d = c = 0), and
// e = (cos t - 1 + t^2/2) / t^4 and g = (t - sin t - t^3/6) / t^5 for the Q block. The same
// arithmetic as coefficients() and inverse_coefficients(), so the SO(3) blocks of the SE(3)
// Jacobians equal the SO(3) Jacobians bit for bit.
template <class T>
struct SE3Coefficients {
  T sinc, a, b, d, c, e, g;
};
template <bool Inverse, class T>
HAMILTON_HOST_DEVICE constexpr SE3Coefficients<T> se3_coefficients(const T& t2) noexcept {
  SE3Coefficients<T> k{T(0), T(0), T(0), T(0), T(0), T(0), T(0)};
  // e and g by their series up to t^2 = 1/4 (the first dropped term is below 1e-22
  // relative): the closed form of g cancels as t^5 / 120 against t, which costs 2000 eps
  // relative at t = 1/2.
  if (t2 < T(0.25)) {
    k.e = factorial_series(4, false, t2);
    k.g = factorial_series(5, true, t2);
  }
  if (use_series(t2)) {
    k.sinc = factorial_series(1, false, t2);
    k.a = factorial_series(2, false, t2);
    k.b = factorial_series(3, false, t2);
    if constexpr (Inverse) {
      k.c = horner_n(c_series, series_terms<T>(), t2);
      k.d = T(1) - t2 * k.c;
    }
    return k;
  }
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T sinc_h = h.sin / (t / T(2));
  k.sinc = sinc_h * h.cos;
  k.a = sinc_h * sinc_h / T(2);
  k.b = (T(1) - k.sinc) / t2;
  if constexpr (Inverse) {
    k.d = (t / T(2)) * h.cos / h.sin;
    k.c = (T(1) - k.d) / t2;
  }
  if (!(t2 < T(0.25))) {
    const T s = T(2) * h.sin * h.cos;              // sin t
    const T one_minus_cos = T(2) * h.sin * h.sin;  // 1 - cos t, no cancellation
    k.e = (t2 / T(2) - one_minus_cos) / (t2 * t2);
    k.g = (t - s - t * t2 / T(6)) / (t2 * t2 * t);
  }
  return k;
}

// c0 I + c1 [v]x + c2 v v^T.
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> combine(const T& c0, const T& c1, const T& c2,
                                                  const Vector3<T>& v) noexcept {
  const T x = v[0], y = v[1], z = v[2];
  return {c0 + c2 * x * x,     c2 * x * y - c1 * z, c2 * x * z + c1 * y,
          c2 * x * y + c1 * z, c0 + c2 * y * y,     c2 * y * z - c1 * x,
          c2 * x * z - c1 * y, c2 * y * z + c1 * x, c0 + c2 * z * z};
}

}  // namespace detail

/// The right Jacobian Jr(tau) = I - (1 - cos t)/t^2 [tau]x + (t - sin t)/t^3 [tau]x^2,
/// t = |tau|: Exp(tau + d) = Exp(tau) Exp(Jr d + O(|d|^2)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> right_jacobian(
    const Vector3<T>& tau) noexcept {
  const auto k = detail::coefficients(tau.squared_norm());
  // [tau]x^2 = tau tau^T - t^2 I, and 1 - b t^2 = sin t / t.
  return detail::combine(k.sinc, -k.a, k.b, tau);
}

/// right_jacobian of an Eigen 3-vector expression (tau; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto right_jacobian(const E& tau) noexcept { return right_jacobian(Vector3(tau)); }

/// The left Jacobian Jl(tau) = Jr(-tau) = Jr(tau)^T:
/// Exp(tau + d) = Exp(Jl d + O(|d|^2)) Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> left_jacobian(
    const Vector3<T>& tau) noexcept {
  const auto k = detail::coefficients(tau.squared_norm());
  return detail::combine(k.sinc, k.a, k.b, tau);
}

/// left_jacobian of an Eigen 3-vector expression (tau; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto left_jacobian(const E& tau) noexcept { return left_jacobian(Vector3(tau)); }

/// Jr(tau)^-1 = I + [tau]x / 2 + (1/t^2 - (1 + cos t)/(2 t sin t)) [tau]x^2;
/// defined for |tau| < 2 pi, where Jr is invertible.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> right_jacobian_inverse(
    const Vector3<T>& tau) noexcept {
  const auto k = detail::inverse_coefficients(tau.squared_norm());
  return detail::combine(k.d, T(0.5), k.c, tau);
}

/// right_jacobian_inverse of an Eigen 3-vector expression (tau; the scalar is deduced from it, and
/// an expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto right_jacobian_inverse(const E& tau) noexcept {
  return right_jacobian_inverse(Vector3(tau));
}

/// Jl(tau)^-1 = Jr(-tau)^-1; defined for |tau| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> left_jacobian_inverse(
    const Vector3<T>& tau) noexcept {
  const auto k = detail::inverse_coefficients(tau.squared_norm());
  return detail::combine(k.d, T(-0.5), k.c, tau);
}

/// left_jacobian_inverse of an Eigen 3-vector expression (tau; the scalar is deduced from it, and
/// an expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto left_jacobian_inverse(const E& tau) noexcept {
  return left_jacobian_inverse(Vector3(tau));
}

/// The adjoint Ad(q) = R(q): Exp(Ad(q) tau) = q Exp(tau) q^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> adjoint(
    const UnitQuaternion<T>& q) noexcept {
  return q.to_matrix();
}

/// q (+) tau = q Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> plus(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  return q * exp(tau);
}

/// a (-) b = Log(b^-1 a), in the ball |tau| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> minus(const UnitQuaternion<T>& a,
                                                              const UnitQuaternion<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// The Jacobians of plus(q, tau) with respect to q and tau.
template <class T>
struct PlusJacobians {
  Matrix3<T> q;    ///< R(Exp(tau))^T
  Matrix3<T> tau;  ///< Jr(tau)
};
/// The Jacobians of minus(a, b) with respect to a and b.
template <class T>
struct MinusJacobians {
  Matrix3<T> a;  ///< Jr^-1(tau), tau = minus(a, b)
  Matrix3<T> b;  ///< -Jl^-1(tau)
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Matrix3<T> a;  ///< R(b)^T
  Matrix3<T> b;  ///< I
};
/// The Jacobians of q * p (rotating the point p) with respect to q and p.
template <class T>
struct ActJacobians {
  Matrix3<T> q;  ///< -R(q) [p]x
  Matrix3<T> p;  ///< R(q)
};

/// The Jacobians of plus(q, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  static_cast<void>(q);  // the Jacobians of right plus do not depend on q
  return {exp(tau).to_matrix().transpose(), right_jacobian(tau)};
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  const Vector3<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  static_cast<void>(a);
  return {b.to_matrix().transpose(), Matrix3<T>::identity()};
}

/// The Jacobian of q^-1 with respect to q: -R(q).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> inverse_jacobian(
    const UnitQuaternion<T>& q) noexcept {
  return -q.to_matrix();
}

/// The Jacobians of q * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& p) noexcept {
  const Matrix3<T> r = q.to_matrix();
  return {-(r * hat(p)), r};
}

}  // namespace hamilton::so3

#endif  // HAMILTON_SO3_HPP
