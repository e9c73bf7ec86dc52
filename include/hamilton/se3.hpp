// SPDX-License-Identifier: MIT
// hamilton/se3.hpp - the calculus of the rigid-motion group SE(3) on Transform: twists,
// Exp and Log, the right and left Jacobians and their inverses, the adjoint, plus and minus
// with their Jacobians; and pose interpolation (screw motion and decoupled).
//
// Conventions as so3.hpp (docs/lie-groups.md): right perturbations, X (+) xi = X Exp(xi);
// tangent vectors with the linear part first, xi = (rho, theta), as in manif and Sophus;
// 6x6 matrices in the same order, [linear rows; angular rows].
#ifndef HAMILTON_SE3_HPP
#define HAMILTON_SE3_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::se3 {

// The matrices of SE(3) are hamilton's one matrix family (matrix.hpp): Matrix6 (6x6, the
// Jacobians and adjoints on twists) and Matrix3x6 (the Jacobian of a point with respect to
// a pose), column-major like every other.
using hamilton::Matrix;
using hamilton::Matrix3x6;
using hamilton::Matrix6;

/// The number of degrees of freedom.
inline constexpr std::size_t dof = 6;

/// A tangent vector of SE(3): linear part rho (first) and angular part theta. As an Eigen
/// 6-vector, [linear; angular].
template <Real T>
struct Twist {
  using Scalar = T;      ///< The scalar type.
  Vector3<T> linear{};   ///< rho
  Vector3<T> angular{};  ///< theta

  /// The zero twist.
  constexpr Twist() noexcept = default;
  /// (linear, angular) = (rho, theta).
  HAMILTON_HOST_DEVICE constexpr Twist(const Vector3<T>& rho, const Vector3<T>& theta) noexcept
      : linear(rho), angular(theta) {}
  /// From a twist of another scalar, each component converted with static_cast (explicit,
  /// as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Twist(const Twist<U>& o) noexcept
      : linear(o.linear), angular(o.angular) {}

  /// The same twist in scalar U, each component converted with static_cast.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<U> cast() const noexcept {
    return Twist<U>(*this);
  }

  /// From an Eigen 6-vector [linear; angular].
  template <class Derived>
  requires EigenShape<Derived, T, 6, 1>
  [[nodiscard]] static Twist from_eigen(const Eigen::MatrixBase<Derived>& e) {
    const auto& v = e.eval();
    return {Vector3<T>{v[0], v[1], v[2]}, Vector3<T>{v[3], v[4], v[5]}};
  }
  /// To an Eigen 6-vector [linear; angular].
  [[nodiscard]] Eigen::Matrix<T, 6, 1> to_eigen() const {
    Eigen::Matrix<T, 6, 1> v;
    v << linear[0], linear[1], linear[2], angular[0], angular[1], angular[2];
    return v;
  }
  /// The squared Euclidean norm of [linear; angular].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return linear.squared_norm() + angular.squared_norm();
  }
  /// Component i of [linear; angular]; precondition i < 6.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T operator[](std::size_t i) const noexcept {
    return i < 3 ? linear[i] : angular[i - 3];
  }

  /// Sum.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator+(const Twist& a, const Twist& b) noexcept {
    return {a.linear + b.linear, a.angular + b.angular};
  }
  /// Difference.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator-(const Twist& a, const Twist& b) noexcept {
    return {a.linear - b.linear, a.angular - b.angular};
  }
  /// Negation.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator-(const Twist& a) noexcept {
    return {-a.linear, -a.angular};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator*(const Twist& a, T s) noexcept {
    return {a.linear * s, a.angular * s};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator*(T s, const Twist& a) noexcept {
    return {a.linear * s, a.angular * s};
  }
  /// Matrix6 times a twist.
  HAMILTON_HOST_DEVICE friend constexpr Twist operator*(const Matrix6<T>& m,
                                                        const Twist& a) noexcept {
    T r[6] = {};
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = 0; j < 6; ++j) r[i] += m(i, j) * a[j];
    }
    return {Vector3<T>{r[0], r[1], r[2]}, Vector3<T>{r[3], r[4], r[5]}};
  }
  /// Exact component-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Twist& a, const Twist& b) noexcept {
    return a.linear == b.linear && a.angular == b.angular;
  }
};

/// The group type: rigid motions.
template <class T>
using Element = Transform<T>;
/// The tangent type: a Twist, [linear; angular].
template <class T>
using Tangent = Twist<T>;
/// The type of every Jacobian and of the adjoint.
template <class T>
using Jacobian = Matrix6<T>;

/// The Lie-algebra matrix of a twist: [[theta]x, rho; 0, 0], the 4x4 of to_matrix()'s shape.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix4<T> hat(const Twist<T>& tau) noexcept {
  Matrix4<T> m;
  m.set_block(0, 0, so3::hat(tau.angular));
  for (std::size_t i = 0; i < 3; ++i) m(i, 3) = tau.linear[i];
  return m;
}

/// The twist of a 4x4 matrix: linear part the top of the last column, angular part
/// so3::vee of the top-left block (its skew part); the last row is not read.
/// vee(hat(tau)) == tau exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<T> vee(const Matrix4<T>& m) noexcept {
  return {Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}, so3::vee(m.block(0, 0))};
}

/// The Lie bracket [a, b] = ad(a) b = (theta_a x rho_b - theta_b x rho_a, theta_a x theta_b)
/// (vee of hat(a) hat(b) - hat(b) hat(a)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<T> bracket(
    const Twist<T>& a, const std::type_identity_t<Twist<T>>& b) noexcept {
  return {cross(a.angular, b.linear) - cross(b.angular, a.linear), cross(a.angular, b.angular)};
}

namespace detail {

// [a b; 0 a] from 3x3 blocks: the shape of every SE(3) Jacobian and adjoint.
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix6<T> upper(const Matrix3<T>& a, const Matrix3<T>& b) noexcept {
  Matrix6<T> m;
  m.set_block(0, 0, a);
  m.set_block(0, 3, b);
  m.set_block(3, 3, a);
  return m;
}

// The Q block of the left Jacobian (Barfoot and Furgale, "Associating uncertainty with
// three-dimensional poses for use in estimation problems", 2014):
//   Q = 1/2 P + b (TP + PT + TPT) + e (TTP + PTT - 3 TPT) + f (TPTT + TTPT),
// P = [rho]x, T = [theta]x, b = (t - sin t)/t^3, e = (cos t - 1 + t^2/2)/t^4,
// f = (2t - 3 sin t + t cos t)/(2 t^5) = (e + 3 g) / 2 with g = (t - sin t - t^3/6)/t^5.
// The products reduce with [a]x [b]x = b a^T - (a.b) I and u v^T - v u^T = [v x u]x to
//   Q = [w]x + b (rho theta^T + theta rho^T) + 2 s (f t^2 - b) I - 2 f s theta theta^T,
//   w = (1/2 - e t^2) rho + (2e - b) s theta,   s = theta . rho,
// about 60 operations instead of eight 3x3 products (tests/se3_test.cpp checks Q against
// central differences of Exp in tests/lie_group_properties.hpp).
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> q_block(
    const Vector3<T>& rho, const Vector3<T>& theta,
    const hamilton::detail::lie::RotationCoefficients<T>& k) noexcept {
  const T t2 = theta.squared_norm();
  const T f = k.f;
  const T s = dot(theta, rho);
  const Vector3<T> w = rho * (T(0.5) - k.e * t2) + theta * ((T(2) * k.e - k.b) * s);
  const T diag = T(2) * s * (f * t2 - k.b);
  const T kk = T(2) * f * s;
  Matrix3<T> q;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      q(i, j) = k.b * (rho[i] * theta[j] + theta[i] * rho[j]) - kk * theta[i] * theta[j];
    }
    q(i, i) += diag;
  }
  return q + so3::hat(w);
}

}  // namespace detail

/// Exp(rho, theta) = (Exp(theta), Jl(theta) rho).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> exp(const Twist<T>& xi) noexcept {
  return {so3::exp(xi.angular), so3::left_jacobian(xi.angular) * xi.linear};
}

/// exp of an Eigen 6-vector expression [linear; angular] (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 6, 1>
[[nodiscard]] auto exp(const E& xi) noexcept {
  return exp(Twist<typename E::Scalar>::from_eigen(xi));
}

/// Log(R, t) = (Jl(theta)^-1 t, theta), theta = Log(R) in the ball |theta| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<T> log(const Transform<T>& x) noexcept {
  const Vector3<T> theta = so3::log(x.rotation());
  return {so3::left_jacobian_inverse(theta) * x.translation(), theta};
}

/// The adjoint [R, [t]x R; 0, R]: Exp(Ad(X) xi) = X Exp(xi) X^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> adjoint(const Transform<T>& x) noexcept {
  const Matrix3<T> r = x.rotation().to_matrix();
  return detail::upper(r, so3::hat(x.translation()) * r);
}

/// The left Jacobian [Jl(theta), Q(rho, theta); 0, Jl(theta)].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> left_jacobian(const Twist<T>& xi) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<false>(xi.angular.squared_norm());
  return detail::upper(hamilton::detail::lie::combine(k.sinc, k.a, k.b, xi.angular),
                       detail::q_block(xi.linear, xi.angular, k));
}

/// left_jacobian of an Eigen 6-vector expression [linear; angular] (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 6, 1>
[[nodiscard]] auto left_jacobian(const E& xi) noexcept {
  return left_jacobian(Twist<typename E::Scalar>::from_eigen(xi));
}

/// The right Jacobian Jr(xi) = Jl(-xi).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> right_jacobian(
    const Twist<T>& xi) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<false>(xi.angular.squared_norm());
  return detail::upper(hamilton::detail::lie::combine(k.sinc, -k.a, k.b, xi.angular),
                       detail::q_block(-xi.linear, -xi.angular, k));
}

/// right_jacobian of an Eigen 6-vector expression [linear; angular] (the scalar is deduced from
/// it).
template <class E>
requires EigenFixed<E, 6, 1>
[[nodiscard]] auto right_jacobian(const E& xi) noexcept {
  return right_jacobian(Twist<typename E::Scalar>::from_eigen(xi));
}

/// Jl(xi)^-1 = [Jl^-1, -Jl^-1 Q Jl^-1; 0, Jl^-1]; defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> left_jacobian_inverse(
    const Twist<T>& xi) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<true>(xi.angular.squared_norm());
  const Matrix3<T> ji = hamilton::detail::lie::combine(k.d, T(-0.5), k.c, xi.angular);
  return detail::upper(ji, -(ji * detail::q_block(xi.linear, xi.angular, k) * ji));
}

/// left_jacobian_inverse of an Eigen 6-vector expression [linear; angular] (the scalar is deduced
/// from it).
template <class E>
requires EigenFixed<E, 6, 1>
[[nodiscard]] auto left_jacobian_inverse(const E& xi) noexcept {
  return left_jacobian_inverse(Twist<typename E::Scalar>::from_eigen(xi));
}

/// Jr(xi)^-1 = Jl(-xi)^-1; defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> right_jacobian_inverse(
    const Twist<T>& xi) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<true>(xi.angular.squared_norm());
  const Matrix3<T> ji = hamilton::detail::lie::combine(k.d, T(0.5), k.c, xi.angular);
  return detail::upper(ji, -(ji * detail::q_block(-xi.linear, -xi.angular, k) * ji));
}

/// right_jacobian_inverse of an Eigen 6-vector expression [linear; angular] (the scalar is deduced
/// from it).
template <class E>
requires EigenFixed<E, 6, 1>
[[nodiscard]] auto right_jacobian_inverse(const E& xi) noexcept {
  return right_jacobian_inverse(Twist<typename E::Scalar>::from_eigen(xi));
}

/// X (+) xi = X Exp(xi).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> plus(
    const Transform<T>& x, const std::type_identity_t<Twist<T>>& xi) noexcept {
  return x * exp(xi);
}

/// plus with an Eigen 6-vector expression [linear; angular] as the twist.
template <class T, class E>
requires EigenShape<E, T, 6, 1>
[[nodiscard]] auto plus(const Transform<T>& x, const Eigen::MatrixBase<E>& xi) noexcept {
  return plus(x, Twist<T>::from_eigen(xi));
}

/// a (-) b = Log(b^-1 a).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<T> minus(const Transform<T>& a,
                                                            const Transform<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// The left plus: Exp(tau) x.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> lplus(
    const Transform<T>& x, const std::type_identity_t<Twist<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// The left minus: Log(a b^-1).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Twist<T> lminus(const Transform<T>& a,
                                                             const Transform<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b, the motion from a to b in a's frame: minus(b, a) == log(between(a, b)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> between(const Transform<T>& a,
                                                                  const Transform<T>& b) noexcept {
  return a.inverse() * b;
}

/// The Jacobians of plus(x, tau) with respect to x and tau.
template <class T>
struct PlusJacobians {
  Matrix6<T> x;    ///< Ad(Exp(tau))^-1 = Ad(Exp(-tau))
  Matrix6<T> tau;  ///< Jr(tau)
};
/// The Jacobians of minus(a, b) with respect to a and b.
template <class T>
struct MinusJacobians {
  Matrix6<T> a;  ///< Jr^-1(tau), tau = minus(a, b)
  Matrix6<T> b;  ///< -Jl^-1(tau)
};
/// The Jacobians of lplus(x, tau) with respect to x and tau.
template <class T>
struct LplusJacobians {
  Matrix6<T> x;    ///< I
  Matrix6<T> tau;  ///< Ad(x)^-1 Jr(tau)
};
/// The Jacobians of lminus(a, b) with respect to a and b.
template <class T>
struct LminusJacobians {
  Matrix6<T> a;  ///< Jr^-1(tau) Ad(b), tau = lminus(a, b)
  Matrix6<T> b;  ///< -Jr^-1(tau) Ad(b)
};
/// The Jacobians of between(a, b) with respect to a and b.
template <class T>
struct BetweenJacobians {
  Matrix6<T> a;  ///< -Ad(a^-1 b)^-1
  Matrix6<T> b;  ///< I
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Matrix6<T> a;  ///< Ad(b)^-1
  Matrix6<T> b;  ///< I
};
/// The Jacobians of x * p (a point) with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix3x6<T> x;  ///< [R, -R [p]x]
  Matrix3<T> p;    ///< R
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const Transform<T>& x, const std::type_identity_t<Twist<T>>& tau) noexcept {
  static_cast<void>(x);
  return {adjoint(exp(tau).inverse()), right_jacobian(tau)};
}

/// plus_jacobians with an Eigen 6-vector expression [linear; angular] as the twist.
template <class T, class E>
requires EigenShape<E, T, 6, 1>
[[nodiscard]] auto plus_jacobians(const Transform<T>& x, const Eigen::MatrixBase<E>& tau) noexcept {
  return plus_jacobians(x, Twist<T>::from_eigen(tau));
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const Transform<T>& a, const Transform<T>& b) noexcept {
  const Twist<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const Transform<T>& x, const std::type_identity_t<Twist<T>>& tau) noexcept {
  return {Matrix6<T>::identity(), adjoint(x.inverse()) * right_jacobian(tau)};
}

/// The Jacobians of lminus(a, b), at tau = lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const Transform<T>& a, const Transform<T>& b) noexcept {
  const Matrix6<T> j = right_jacobian_inverse(lminus(a, b)) * adjoint(b);
  return {j, -j};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const Transform<T>& a, const Transform<T>& b) noexcept {
  return {-adjoint(between(b, a)), Matrix6<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const Transform<T>& a, const Transform<T>& b) noexcept {
  static_cast<void>(a);
  return {adjoint(b.inverse()), Matrix6<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -Ad(x).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix6<T> inverse_jacobian(
    const Transform<T>& x) noexcept {
  return -adjoint(x);
}

/// The Jacobians of x * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const Transform<T>& x, const std::type_identity_t<Vector3<T>>& p) noexcept {
  const Matrix3<T> r = x.rotation().to_matrix();
  Matrix3x6<T> j;
  j.set_block(0, 0, r);
  j.set_block(0, 3, -(r * so3::hat(p)));
  return {j, r};
}

/// A random pose: the rotation so3::random's (uniform), the translation's components
/// standard normal (detail/lie_random.hpp).
template <class T, class URBG>
[[nodiscard]] Transform<T> random(URBG& g) {
  const UnitQuaternion<T> r = so3::random<T>(g);
  const auto a = hamilton::detail::lie::standard_normal_pair<T>(g);
  const auto b = hamilton::detail::lie::standard_normal_pair<T>(g);
  return {r, Vector3<T>{a.a, a.b, b.a}};
}

/// SE(3) as a type, for generic code (see so3::Group).
struct Group {
  static constexpr std::size_t dof = se3::dof;  ///< degrees of freedom
  template <class T>
  using Element = se3::Element<T>;  ///< the group type
  template <class T>
  using Tangent = se3::Tangent<T>;  ///< the tangent type
  template <class T>
  using Jacobian = se3::Jacobian<T>;  ///< the Jacobian type

  /// se3::exp
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return se3::exp(tau);
  }
  /// se3::log
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return se3::log(x);
  }
  /// se3::hat
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix4<T> hat(const Tangent<T>& tau) noexcept {
    return se3::hat(tau);
  }
  /// se3::vee
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix4<T>& m) noexcept {
    return se3::vee(m);
  }
  /// se3::adjoint
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return se3::adjoint(x);
  }
  /// se3::right_jacobian
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return se3::right_jacobian(tau);
  }
  /// se3::left_jacobian
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return se3::left_jacobian(tau);
  }
  /// se3::right_jacobian_inverse
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se3::right_jacobian_inverse(tau);
  }
  /// se3::left_jacobian_inverse
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se3::left_jacobian_inverse(tau);
  }
  /// se3::plus
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(const Element<T>& x,
                                                        const Tangent<T>& tau) noexcept {
    return se3::plus(x, tau);
  }
  /// se3::minus
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return se3::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean of poses: the pose m with
/// sum_i w_i minus(x_i, m) = 0, iterated as so3::average (detail/lie_mean.hpp: the same
/// start, stopping rule and weights). Where the translations are equal, its rotation is
/// so3::average's and its translation the common one.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> average(
    std::span<const Transform<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::se3

namespace hamilton {

/// The screw motion from a (t = 0) to b (t = 1): a Exp(t Log(a^-1 b)), constant linear and
/// angular velocity in a's moving frame; the shorter rotation (angle <= pi).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> interpolate(
    const Transform<T>& a, const Transform<T>& b, std::type_identity_t<T> t) noexcept {
  return a * se3::exp(se3::minus(b, a) * t);
}

/// Rotation and translation interpolated apart: slerp of the rotations, lerp of the
/// translations (the translation moves on a straight line, unlike interpolate's helix).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> interpolate_decoupled(
    const Transform<T>& a, const Transform<T>& b, std::type_identity_t<T> t) noexcept {
  return {slerp(a.rotation(), b.rotation(), t),
          a.translation() + (b.translation() - a.translation()) * t};
}

}  // namespace hamilton

#endif  // HAMILTON_SE3_HPP
