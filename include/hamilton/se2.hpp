// SPDX-License-Identifier: MIT
// hamilton/se2.hpp - the calculus of the rigid-motion group SE(2) on Transform2D: tangent
// vectors (v_x, v_y, theta), hat and vee, Exp and Log, the adjoint, the right and left
// Jacobians and their inverses in closed form, plus, minus, lplus, lminus, between and the
// Jacobians of each, of composition, inversion and action, pose interpolation, random
// poses, and the group as a type.
//
// Conventions as so3.hpp (docs/lie-groups.md): right perturbations, x (+) tau = x Exp(tau);
// a Jacobian maps a right perturbation of each group argument (an additive one of a tangent
// or point argument) to the right perturbation of the result. Tangent order as Sophus:
// [v_x, v_y, theta], the linear part first; 3x3 matrices in the same order.
//
// With J = [0 -1; 1 0], s = sin t / t, c = (1 - cos t) / t, V = s I + c J, Exp(v, t) =
// (R(t), V v) (Sola, Deray and Atchuthan, "A micro Lie theory for state estimation in
// robotics", 2018, appendix C, where the Jacobians below are derived too). The coefficients
// are those of SO(3) as functions of t^2 (detail/lie_series.hpp: Taylor series below
// t^2 = 1/16, half-angle closed forms above, which do not cancel near pi): exact at 0, within
// a few eps up to pi and beyond.
#ifndef HAMILTON_SE2_HPP
#define HAMILTON_SE2_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/detail/lie_series.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/so2.hpp"
#include "hamilton/transform2d.hpp"
#include "hamilton/vector2.hpp"

namespace hamilton::se2 {

/// The group element: a rigid motion of the plane.
template <class T>
using Element = Transform2D<T>;

/// The number of degrees of freedom, 3.
inline constexpr std::size_t dof = 3;

/// The Jacobians and the adjoint: 3x3 matrices in the tangent order [v_x, v_y, theta].
template <class T>
using Jacobian = Matrix<T, dof, dof>;

/// A tangent vector of SE(2): the linear part v (first) and the angle theta. As an Eigen
/// 3-vector, [v_x, v_y, theta] (Sophus' order).
template <Real T>
struct Tangent {
  using Scalar = T;                      ///< The scalar type.
  static constexpr std::size_t dof = 3;  ///< The number of components.
  Vector2<T> linear{};                   ///< v
  T angular{};                           ///< theta

  /// The zero tangent.
  constexpr Tangent() noexcept = default;
  /// (linear, angular) = (v, theta).
  // NOLINTNEXTLINE(modernize-pass-by-value): constexpr, and T is a scalar (or an autodiff one)
  HAMILTON_HOST_DEVICE constexpr Tangent(const Vector2<T>& v, const T& theta) noexcept
      : linear(v), angular(theta) {}
  /// From a tangent of another scalar, each component converted with static_cast
  /// (explicit, as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Tangent(const Tangent<U>& o) noexcept
      : linear(o.linear), angular(static_cast<T>(o.angular)) {}
  /// The same tangent in scalar U, each component converted with static_cast.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<U> cast() const noexcept {
    return Tangent<U>(*this);
  }
  /// From an Eigen 3-vector [v_x, v_y, theta].
  template <class Derived>
  requires EigenShape<Derived, T, 3, 1>
  [[nodiscard]] static Tangent from_eigen(const Eigen::MatrixBase<Derived>& e) {
    const auto& v = e.eval();
    return {Vector2<T>{v[0], v[1]}, v[2]};
  }
  /// To an Eigen 3-vector [v_x, v_y, theta].
  [[nodiscard]] Eigen::Matrix<T, 3, 1> to_eigen() const {
    return Eigen::Matrix<T, 3, 1>(linear[0], linear[1], angular);
  }
  /// Component i of [v_x, v_y, theta]; precondition i < 3 (past it, theta).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T operator[](std::size_t i) const noexcept {
    return i < 2 ? linear[i] : angular;
  }
  /// v_x^2 + v_y^2 + theta^2.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return linear.dot(linear) + angular * angular;
  }

  /// Sum.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator+(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear + b.linear, a.angular + b.angular};
  }
  /// Difference.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear - b.linear, a.angular - b.angular};
  }
  /// Negation.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a) noexcept {
    return {Vector2<T>{-a.linear[0], -a.linear[1]}, -a.angular};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Tangent& a, T s) noexcept {
    return {Vector2<T>{a.linear[0] * s, a.linear[1] * s}, a.angular * s};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(T s, const Tangent& a) noexcept {
    return a * s;
  }
  /// A 3x3 Jacobian times a tangent.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Matrix<T, 3, 3>& m,
                                                          const Tangent& a) noexcept {
    T r[3] = {};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) r[i] += m(i, j) * a[j];
    }
    return {Vector2<T>{r[0], r[1]}, r[2]};
  }
  /// Exact component-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Tangent& a,
                                                        const Tangent& b) noexcept {
    return a.linear == b.linear && a.angular == b.angular;
  }
};

namespace detail {

// The coefficients of the SE(2) Jacobians as functions of theta: s = sin t / t,
// c = (1 - cos t) / t, the V block; a = (1 - cos t) / t^2 and tb = (t - sin t) / t^2, the
// third column of Jl. From lie::coefficients(t^2) (sinc, a, b = (t - sin t) / t^3), so
// c = a t and tb = b t: odd in t, exactly 0 at t = 0.
template <class T>
struct Coefficients {
  T s, c, a, tb;
};
template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> coefficients(const T& theta) noexcept {
  const auto k = hamilton::detail::lie::coefficients(theta * theta);
  return {k.sinc, k.a * theta, k.a, k.b * theta};
}

// d = (t/2) cot(t/2) and ci = (1 - d) / t^2 (lie::inverse_coefficients): V^-1 = d I - (t/2) J,
// and the third column of Jl^-1 is (t ci I + J / 2) v. d = 0 at t = pi, a pole at 2 pi.
template <class T>
HAMILTON_HOST_DEVICE constexpr hamilton::detail::lie::InverseCoefficients<T> inverse_coefficients(
    const T& theta) noexcept {
  return hamilton::detail::lie::inverse_coefficients(theta * theta);
}

// [a b e; c d f; 0 0 1]: the shape of every SE(2) Jacobian and adjoint.
template <class T>
HAMILTON_HOST_DEVICE constexpr Jacobian<T> affine(T a, T b, T e, T c, T d, T f) noexcept {
  return {a, b, e, c, d, f, T(0), T(0), T(1)};
}

}  // namespace detail

/// The Lie-algebra matrix [0 -theta v_x; theta 0 v_y; 0 0 0].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> hat(const Tangent<T>& tau) noexcept {
  return {T(0), -tau.angular, tau.linear[0], tau.angular, T(0), tau.linear[1], T(0), T(0), T(0)};
}

/// hat of an Eigen 3-vector expression [v_x, v_y, theta] (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto hat(const E& tau) noexcept {
  return hat(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// The tangent of m: v = (m02, m12) and theta the skew part of the rotation block,
/// (m10 - m01) / 2, as so3::vee does; vee(hat(tau)) == tau exactly. The bottom row and the
/// diagonal are not read.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> vee(const Matrix3<T>& m) noexcept {
  return {Vector2<T>{m(0, 2), m(1, 2)}, (m(1, 0) - m(0, 1)) / T(2)};
}

/// Exp(v, theta) = (R(theta), V v), V = (sin t / t) I + ((1 - cos t) / t) [0 -1; 1 0];
/// Exp(0) is the identity exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> exp(const Tangent<T>& tau) noexcept {
  const auto k = detail::coefficients(tau.angular);
  const T x = tau.linear[0], y = tau.linear[1];
  return {Rotation2D<T>::from_angle(tau.angular), Vector2<T>{k.s * x - k.c * y, k.c * x + k.s * y}};
}

/// exp of an Eigen 3-vector expression [v_x, v_y, theta] (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto exp(const E& tau) noexcept {
  return exp(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Log(R, t) = (V^-1 t, theta), theta = so2::log(R) in (-pi, pi] (never -pi: the half turn,
/// approached from either side, gives +pi);
/// V^-1 = d I - (theta/2) [0 -1; 1 0], d = (theta/2) cot(theta/2), which is 0 at pi, so
/// the half turn has a finite logarithm.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> log(const Transform2D<T>& x) noexcept {
  const T theta = so2::log(x.rotation()).angle;
  const T d = detail::inverse_coefficients(theta).d;
  const T h = theta / T(2);
  const T tx = x.translation()[0], ty = x.translation()[1];
  return {Vector2<T>{d * tx + h * ty, d * ty - h * tx}, theta};
}

/// The adjoint [R, (t_y, -t_x)^T; 0 0 1]: Exp(Ad(x) tau) = x Exp(tau) x^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> adjoint(const Transform2D<T>& x) noexcept {
  const T c = x.rotation().real(), s = x.rotation().imag();
  const T tx = x.translation()[0], ty = x.translation()[1];
  return detail::affine(c, -s, ty, s, c, -tx);
}

/// The left Jacobian [V, w; 0 0 1], w = (b v_x + a v_y, b v_y - a v_x), a = (1 - cos t)/t^2,
/// b = (t - sin t)/t^2: Exp(tau + d) = Exp(Jl d + O(|d|^2)) Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian(
    const Tangent<T>& tau) noexcept {
  const auto k = detail::coefficients(tau.angular);
  const T x = tau.linear[0], y = tau.linear[1];
  return detail::affine(k.s, -k.c, k.tb * x + k.a * y, k.c, k.s, k.tb * y - k.a * x);
}

/// left_jacobian of an Eigen 3-vector expression [v_x, v_y, theta].
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto left_jacobian(const E& tau) noexcept {
  return left_jacobian(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// The right Jacobian Jr(tau) = Jl(-tau) = [V^T, w; 0 0 1], w = (b v_x - a v_y,
/// b v_y + a v_x): Exp(tau + d) = Exp(tau) Exp(Jr d + O(|d|^2)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian(
    const Tangent<T>& tau) noexcept {
  const auto k = detail::coefficients(tau.angular);
  const T x = tau.linear[0], y = tau.linear[1];
  return detail::affine(k.s, k.c, k.tb * x - k.a * y, -k.c, k.s, k.tb * y + k.a * x);
}

/// right_jacobian of an Eigen 3-vector expression [v_x, v_y, theta].
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto right_jacobian(const E& tau) noexcept {
  return right_jacobian(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Jl(tau)^-1 = [V^-1, u; 0 0 1] in closed form, V^-1 = d I - (t/2) [0 -1; 1 0],
/// u = -V^-1 w = (t ci v_x - v_y / 2, t ci v_y + v_x / 2), d = (t/2) cot(t/2),
/// ci = (1 - d) / t^2; defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  const auto k = detail::inverse_coefficients(tau.angular);
  const T t = tau.angular, h = tau.angular / T(2);
  const T x = tau.linear[0], y = tau.linear[1];
  const T tc = t * k.c;
  return detail::affine(k.d, h, tc * x - y / T(2), -h, k.d, tc * y + x / T(2));
}

/// left_jacobian_inverse of an Eigen 3-vector expression [v_x, v_y, theta].
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto left_jacobian_inverse(const E& tau) noexcept {
  return left_jacobian_inverse(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Jr(tau)^-1 = Jl(-tau)^-1 = [V^-T, u; 0 0 1], u = (t ci v_x + v_y / 2,
/// t ci v_y - v_x / 2); defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  const auto k = detail::inverse_coefficients(tau.angular);
  const T t = tau.angular, h = tau.angular / T(2);
  const T x = tau.linear[0], y = tau.linear[1];
  const T tc = t * k.c;
  return detail::affine(k.d, -h, tc * x + y / T(2), h, k.d, tc * y - x / T(2));
}

/// right_jacobian_inverse of an Eigen 3-vector expression [v_x, v_y, theta].
template <class E>
requires EigenFixed<E, 3, 1>
[[nodiscard]] auto right_jacobian_inverse(const E& tau) noexcept {
  return right_jacobian_inverse(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// x (+) tau = x Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> plus(
    const Transform2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return x * exp(tau);
}

/// plus with an Eigen 3-vector expression [v_x, v_y, theta] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 3, 1>
[[nodiscard]] auto plus(const Transform2D<T>& x, const Eigen::MatrixBase<E>& tau) noexcept {
  return plus(x, Tangent<T>::from_eigen(tau));
}

/// a (-) b = Log(b^-1 a).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> minus(const Transform2D<T>& a,
                                                              const Transform2D<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// Exp(tau) x: tau a perturbation in the fixed (world) frame.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> lplus(
    const Transform2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// lplus with an Eigen 3-vector expression [v_x, v_y, theta] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 3, 1>
[[nodiscard]] auto lplus(const Transform2D<T>& x, const Eigen::MatrixBase<E>& tau) noexcept {
  return lplus(x, Tangent<T>::from_eigen(tau));
}

/// Log(a b^-1).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> lminus(const Transform2D<T>& a,
                                                               const Transform2D<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b: b seen from a.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> between(
    const Transform2D<T>& a, const Transform2D<T>& b) noexcept {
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
  Jacobian<T> tau;  ///< Ad(x^-1) Jr(tau)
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
  Jacobian<T> a;  ///< -Ad(b^-1 a)
  Jacobian<T> b;  ///< I
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Jacobian<T> a;  ///< Ad(b^-1)
  Jacobian<T> b;  ///< I
};
/// The Jacobians of x * p (a point) with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix<T, 2, 3> x;  ///< [R, R [0 -1; 1 0] p]
  Matrix2<T> p;       ///< R
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const Transform2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  static_cast<void>(x);
  return {adjoint(exp(-tau)), right_jacobian(tau)};
}

/// plus_jacobians with an Eigen 3-vector expression [v_x, v_y, theta] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 3, 1>
[[nodiscard]] auto plus_jacobians(const Transform2D<T>& x,
                                  const Eigen::MatrixBase<E>& tau) noexcept {
  return plus_jacobians(x, Tangent<T>::from_eigen(tau));
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const Transform2D<T>& a, const Transform2D<T>& b) noexcept {
  const Tangent<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const Transform2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return {Jacobian<T>::identity(), adjoint(x.inverse()) * right_jacobian(tau)};
}

/// lplus_jacobians with an Eigen 3-vector expression [v_x, v_y, theta] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 3, 1>
[[nodiscard]] auto lplus_jacobians(const Transform2D<T>& x,
                                   const Eigen::MatrixBase<E>& tau) noexcept {
  return lplus_jacobians(x, Tangent<T>::from_eigen(tau));
}

/// The Jacobians of lminus(a, b), at tau = lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const Transform2D<T>& a, const Transform2D<T>& b) noexcept {
  const Jacobian<T> j = right_jacobian_inverse(lminus(a, b)) * adjoint(b);
  return {j, -j};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const Transform2D<T>& a, const Transform2D<T>& b) noexcept {
  return {-adjoint(b.inverse() * a), Jacobian<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const Transform2D<T>& a, const Transform2D<T>& b) noexcept {
  static_cast<void>(a);
  return {adjoint(b.inverse()), Jacobian<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -Ad(x).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> inverse_jacobian(
    const Transform2D<T>& x) noexcept {
  return -adjoint(x);
}

/// The Jacobians of x * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const Transform2D<T>& x, const std::type_identity_t<Vector2<T>>& p) noexcept {
  const Matrix2<T> r = x.rotation().to_matrix();
  const Vector2<T> rjp = x.rotation().rotate(Vector2<T>{-p[1], p[0]});
  Matrix<T, 2, 3> j;
  j.set_block(0, 0, r);
  j(0, 2) = rjp[0];
  j(1, 2) = rjp[1];
  return {j, r};
}

/// A random pose: the rotation so2::random's (Haar), each translation component standard
/// normal (detail/lie_random.hpp: the same poses for a seed with every standard library).
template <class T, class URBG>
[[nodiscard]] Transform2D<T> random(URBG& g) {
  const Rotation2D<T> r = so2::random<T>(g);
  const auto n = hamilton::detail::lie::standard_normal_pair<T>(g);
  return {r, Vector2<T>{n.a, n.b}};
}

/// SE(2) as a type, for generic code: the dimension, the element, tangent and Jacobian
/// types, and the functions of this namespace as static members.
struct Group {
  static constexpr std::size_t dof = se2::dof;  ///< The number of degrees of freedom.
  /// The element, Transform2D.
  template <class T>
  using Element = se2::Element<T>;
  /// The tangent, se2::Tangent.
  template <class T>
  using Tangent = se2::Tangent<T>;
  /// The 3x3 Jacobian.
  template <class T>
  using Jacobian = se2::Jacobian<T>;

  /// se2::exp.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return se2::exp(tau);
  }
  /// se2::log.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return se2::log(x);
  }
  /// se2::hat.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix3<T> hat(const Tangent<T>& tau) noexcept {
    return se2::hat(tau);
  }
  /// se2::vee.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix3<T>& m) noexcept {
    return se2::vee(m);
  }
  /// se2::adjoint.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return se2::adjoint(x);
  }
  /// se2::right_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return se2::right_jacobian(tau);
  }
  /// se2::left_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return se2::left_jacobian(tau);
  }
  /// se2::right_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se2::right_jacobian_inverse(tau);
  }
  /// se2::left_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se2::left_jacobian_inverse(tau);
  }
  /// se2::plus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(const Element<T>& x,
                                                        const Tangent<T>& tau) noexcept {
    return se2::plus(x, tau);
  }
  /// se2::minus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return se2::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean of poses: the pose m with
/// sum_i w_i minus(x_i, m) = 0, iterated as so3::average (detail/lie_mean.hpp: the same
/// start, stopping rule and weights).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> average(
    std::span<const Transform2D<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::se2

namespace hamilton {

/// The constant-velocity motion from a (t = 0) to b (t = 1): a Exp(t minus(b, a)), the
/// shorter rotation (|angle| <= pi); t = 0 gives a exactly, t = 1 gives b to rounding.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<T> interpolate(
    const Transform2D<T>& a, const Transform2D<T>& b, std::type_identity_t<T> t) noexcept {
  return a * se2::exp(se2::minus(b, a) * t);
}

}  // namespace hamilton

#endif  // HAMILTON_SE2_HPP
