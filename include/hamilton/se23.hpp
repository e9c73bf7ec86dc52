// SPDX-License-Identifier: MIT
// hamilton/se23.hpp - the calculus of the group SE_2(3) of extended poses (rotation,
// velocity, position) on ExtendedPose: tangents, hat and vee, Exp and Log, the adjoint,
// the right and left Jacobians and their inverses, plus, minus, lplus, lminus and between
// with their Jacobians, interpolation and random elements.
//
// Conventions as so3.hpp and se3.hpp (docs/lie-groups.md; Sola, Deray and Atchuthan, "A
// micro Lie theory for state estimation in robotics", 2018): right perturbations,
// X (+) tau = X Exp(tau). The tangent order is manif's SE_2_3Tangent: tau = (rho, theta,
// nu), rho (3) the position part, theta (3) the rotation, nu (3) the velocity part; 9x9
// matrices in the same order. The algebra is two copies of se(3) that share the rotation,
// (rho, theta) and (nu, theta), so every 9x9 matrix has the SE(3) structure twice: the
// Jacobians are [J, Q(rho), 0; 0, J, 0; 0, Q(nu), J] with J the SO(3) Jacobian and Q
// Barfoot's block of se3.hpp (Barrau and Bonnabel, "The invariant extended Kalman filter
// as a stable observer", 2017, appendix; Brossard, Barrau, Chauchat and Bonnabel,
// "Associating uncertainty to extended poses for on Lie group IMU preintegration with
// rotating Earth", 2021). The rotation blocks are so3's and the Q blocks se3's, with the
// same coefficient arithmetic, so they agree with so3:: and se3:: bit for bit.
#ifndef HAMILTON_SE23_HPP
#define HAMILTON_SE23_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/detail/lie_series.hpp"
#include "hamilton/extended_pose.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/se3.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::se23 {

/// The group element: an ExtendedPose (rotation, velocity, position).
template <class T>
using Element = ExtendedPose<T>;

/// A tangent vector of SE_2(3) in manif's order tau = (rho, theta, nu): `linear` = rho
/// (components 0-2, the part Exp turns into the position), `angular` = theta (3-5, the
/// rotation vector), `velocity` = nu (6-8, the part Exp turns into the velocity). As an
/// Eigen 9-vector, [linear; angular; velocity].
template <Real T>
struct Tangent {
  using Scalar = T;                      ///< The scalar type.
  static constexpr std::size_t dof = 9;  ///< The number of components.
  Vector3<T> linear{};                   ///< rho, the position part
  Vector3<T> angular{};                  ///< theta, the rotation vector
  Vector3<T> velocity{};                 ///< nu, the velocity part

  /// The zero tangent.
  constexpr Tangent() noexcept = default;
  /// (linear, angular, velocity) = (rho, theta, nu), manif's order.
  HAMILTON_HOST_DEVICE constexpr Tangent(const Vector3<T>& rho, const Vector3<T>& theta,
                                         const Vector3<T>& nu) noexcept
      : linear(rho), angular(theta), velocity(nu) {}
  /// From a tangent of another scalar, each component converted with static_cast
  /// (explicit, as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Tangent(const Tangent<U>& o) noexcept
      : linear(o.linear), angular(o.angular), velocity(o.velocity) {}

  /// The same tangent in scalar U, each component converted with static_cast.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<U> cast() const noexcept {
    return Tangent<U>(*this);
  }

  /// From an Eigen 9-vector [linear; angular; velocity].
  template <class Derived>
  requires EigenShape<Derived, T, 9, 1>
  [[nodiscard]] static Tangent from_eigen(const Eigen::MatrixBase<Derived>& e) {
    const auto& v = e.eval();
    return {Vector3<T>{v[0], v[1], v[2]}, Vector3<T>{v[3], v[4], v[5]},
            Vector3<T>{v[6], v[7], v[8]}};
  }
  /// To an Eigen 9-vector [linear; angular; velocity].
  [[nodiscard]] Eigen::Matrix<T, 9, 1> to_eigen() const {
    Eigen::Matrix<T, 9, 1> v;
    for (std::size_t i = 0; i < 9; ++i) v[Eigen::Index(i)] = (*this)[i];
    return v;
  }
  /// Component i of [linear; angular; velocity]; precondition i < 9.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T operator[](std::size_t i) const noexcept {
    return i < 3 ? linear[i] : i < 6 ? angular[i - 3] : velocity[i - 6];
  }
  /// The sum of the squares of the nine components.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return linear.squared_norm() + angular.squared_norm() + velocity.squared_norm();
  }

  /// Sum.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator+(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear + b.linear, a.angular + b.angular, a.velocity + b.velocity};
  }
  /// Difference.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return {a.linear - b.linear, a.angular - b.angular, a.velocity - b.velocity};
  }
  /// Negation.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a) noexcept {
    return {-a.linear, -a.angular, -a.velocity};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Tangent& a, T s) noexcept {
    return {a.linear * s, a.angular * s, a.velocity * s};
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(T s, const Tangent& a) noexcept {
    return {a.linear * s, a.angular * s, a.velocity * s};
  }
  /// A 9x9 matrix (a Jacobian or an adjoint) times a tangent.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Matrix<T, 9, 9>& m,
                                                          const Tangent& a) noexcept {
    T r[9] = {};
    for (std::size_t i = 0; i < 9; ++i) {
      for (std::size_t j = 0; j < 9; ++j) r[i] += m(i, j) * a[j];
    }
    return {Vector3<T>{r[0], r[1], r[2]}, Vector3<T>{r[3], r[4], r[5]},
            Vector3<T>{r[6], r[7], r[8]}};
  }
  /// Exact component-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Tangent& a,
                                                        const Tangent& b) noexcept {
    return a.linear == b.linear && a.angular == b.angular && a.velocity == b.velocity;
  }
};

/// The number of degrees of freedom (tangent components).
inline constexpr std::size_t dof = 9;
/// The 9x9 matrices on tangents: Jacobians and adjoints, in the tangent order.
template <class T>
using Jacobian = Matrix<T, dof, dof>;

namespace detail {

// [d qr 0; 0 d 0; 0 qn d]: the shape of every SE_2(3) Jacobian and adjoint in the order
// (rho, theta, nu); the four zero blocks are zero by structure.
template <class T>
HAMILTON_HOST_DEVICE constexpr Jacobian<T> assemble(const Matrix3<T>& d, const Matrix3<T>& qr,
                                                    const Matrix3<T>& qn) noexcept {
  Jacobian<T> m;
  m.set_block(0, 0, d);
  m.set_block(0, 3, qr);
  m.set_block(3, 3, d);
  m.set_block(6, 3, qn);
  m.set_block(6, 6, d);
  return m;
}

}  // namespace detail

/// The Lie-algebra matrix [[theta]x nu rho; 0 0 0 0 0; 0 0 0 0 0] (5x5, the layout of
/// ExtendedPose::to_matrix: nu in column 3, rho in column 4).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix<T, 5, 5> hat(const Tangent<T>& tau) noexcept {
  Matrix<T, 5, 5> m;
  m.set_block(0, 0, so3::hat(tau.angular));
  for (std::size_t i = 0; i < 3; ++i) {
    m(i, 3) = tau.velocity[i];
    m(i, 4) = tau.linear[i];
  }
  return m;
}

/// hat of an Eigen 9-vector expression [linear; angular; velocity] (the scalar is deduced
/// from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto hat(const E& tau) noexcept {
  return hat(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// The tangent of a 5x5 matrix: theta from the skew-symmetric part of the top-left 3x3
/// block, (m - m^T) / 2 as so3::vee, nu from column 3, rho from column 4 (rows 0-2); the
/// last two rows are not read. vee(hat(tau)) == tau exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> vee(const Matrix<T, 5, 5>& m) noexcept {
  return {Vector3<T>{m(0, 4), m(1, 4), m(2, 4)}, so3::vee(m.template block<3, 3>(0, 0)),
          Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}};
}

/// vee of an Eigen 5x5 expression (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 5, 5>
[[nodiscard]] auto vee(const E& m) noexcept { return vee(Matrix<typename E::Scalar, 5, 5>(m)); }

/// Exp(rho, theta, nu) = (Exp(theta), Jl(theta) nu, Jl(theta) rho) as (rotation, velocity,
/// position), Jl the SO(3) left Jacobian; Exp(0) is the identity exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> exp(const Tangent<T>& tau) noexcept {
  const Matrix3<T> jl = so3::left_jacobian(tau.angular);
  return {so3::exp(tau.angular), jl * tau.velocity, jl * tau.linear};
}

/// exp of an Eigen 9-vector expression [linear; angular; velocity] (the scalar is deduced
/// from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto exp(const E& tau) noexcept {
  return exp(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Log(R, v, p) = (Jl(theta)^-1 p, theta, Jl(theta)^-1 v), theta = so3::log(R) on the
/// principal branch, |theta| in [0, pi].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> log(const ExtendedPose<T>& x) noexcept {
  const Vector3<T> theta = so3::log(x.rotation());
  const Matrix3<T> ji = so3::left_jacobian_inverse(theta);
  return {ji * x.position(), theta, ji * x.velocity()};
}

/// The adjoint [R, [p]x R, 0; 0, R, 0; 0, [v]x R, R]: Exp(Ad(X) tau) = X Exp(tau) X^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> adjoint(
    const ExtendedPose<T>& x) noexcept {
  const Matrix3<T> r = x.rotation().to_matrix();
  return detail::assemble(r, so3::hat(x.position()) * r, so3::hat(x.velocity()) * r);
}

/// The left Jacobian [Jl(theta), Q(rho, theta), 0; 0, Jl(theta), 0; 0, Q(nu, theta),
/// Jl(theta)], Q se3.hpp's block: Exp(tau + d) = Exp(Jl d + O(|d|^2)) Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian(
    const Tangent<T>& tau) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<false>(tau.angular.squared_norm());
  return detail::assemble(hamilton::detail::lie::combine(k.sinc, k.a, k.b, tau.angular),
                          se3::detail::q_block(tau.linear, tau.angular, k),
                          se3::detail::q_block(tau.velocity, tau.angular, k));
}

/// left_jacobian of an Eigen 9-vector expression (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto left_jacobian(const E& tau) noexcept {
  return left_jacobian(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// The right Jacobian Jr(tau) = Jl(-tau): Exp(tau + d) = Exp(tau) Exp(Jr d + O(|d|^2)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian(
    const Tangent<T>& tau) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<false>(tau.angular.squared_norm());
  return detail::assemble(hamilton::detail::lie::combine(k.sinc, -k.a, k.b, tau.angular),
                          se3::detail::q_block(-tau.linear, -tau.angular, k),
                          se3::detail::q_block(-tau.velocity, -tau.angular, k));
}

/// right_jacobian of an Eigen 9-vector expression (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto right_jacobian(const E& tau) noexcept {
  return right_jacobian(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Jl(tau)^-1 = [Ji, -Ji Q(rho) Ji, 0; 0, Ji, 0; 0, -Ji Q(nu) Ji, Ji], Ji = Jl(theta)^-1
/// (closed form, no matrix inversion); defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<true>(tau.angular.squared_norm());
  const Matrix3<T> ji = hamilton::detail::lie::combine(k.d, T(-0.5), k.c, tau.angular);
  return detail::assemble(ji, -(ji * se3::detail::q_block(tau.linear, tau.angular, k) * ji),
                          -(ji * se3::detail::q_block(tau.velocity, tau.angular, k) * ji));
}

/// left_jacobian_inverse of an Eigen 9-vector expression (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto left_jacobian_inverse(const E& tau) noexcept {
  return left_jacobian_inverse(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// Jr(tau)^-1 = Jl(-tau)^-1 (closed form); defined for |theta| < 2 pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  const auto k = hamilton::detail::lie::rotation_coefficients<true>(tau.angular.squared_norm());
  const Matrix3<T> ji = hamilton::detail::lie::combine(k.d, T(0.5), k.c, tau.angular);
  return detail::assemble(ji, -(ji * se3::detail::q_block(-tau.linear, -tau.angular, k) * ji),
                          -(ji * se3::detail::q_block(-tau.velocity, -tau.angular, k) * ji));
}

/// right_jacobian_inverse of an Eigen 9-vector expression (the scalar is deduced from it).
template <class E>
requires EigenFixed<E, 9, 1>
[[nodiscard]] auto right_jacobian_inverse(const E& tau) noexcept {
  return right_jacobian_inverse(Tangent<typename E::Scalar>::from_eigen(tau));
}

/// X (+) tau = X Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> plus(
    const ExtendedPose<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return x * exp(tau);
}

/// plus with an Eigen 9-vector expression [linear; angular; velocity] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 9, 1>
[[nodiscard]] auto plus(const ExtendedPose<T>& x, const Eigen::MatrixBase<E>& tau) noexcept {
  return plus(x, Tangent<T>::from_eigen(tau));
}

/// a (-) b = Log(b^-1 a), the rotation part in the ball |theta| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> minus(const ExtendedPose<T>& a,
                                                              const ExtendedPose<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// The left plus Exp(tau) X.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> lplus(
    const ExtendedPose<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// lplus with an Eigen 9-vector expression [linear; angular; velocity] as the tangent.
template <class T, class E>
requires EigenShape<E, T, 9, 1>
[[nodiscard]] auto lplus(const ExtendedPose<T>& x, const Eigen::MatrixBase<E>& tau) noexcept {
  return lplus(x, Tangent<T>::from_eigen(tau));
}

/// The left minus Log(a b^-1), the rotation part in the ball |theta| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> lminus(const ExtendedPose<T>& a,
                                                               const ExtendedPose<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b, the motion from a to b in a's frame (manif's a.between(b)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> between(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b) noexcept {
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
/// The Jacobians of lplus(x, tau) with respect to x and tau (the result perturbed on the
/// right).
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
/// The Jacobians of between(a, b) = a^-1 b with respect to a and b.
template <class T>
struct BetweenJacobians {
  Jacobian<T> a;  ///< -Ad(b^-1 a)
  Jacobian<T> b;  ///< I
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Jacobian<T> a;  ///< Ad(b)^-1
  Jacobian<T> b;  ///< I
};
/// The Jacobians of act(x, p) = R p + position with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix<T, 3, dof> x;  ///< [R, -R [p]x, 0]
  Matrix3<T> p;         ///< R
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const ExtendedPose<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  static_cast<void>(x);  // the Jacobians of right plus do not depend on x
  return {adjoint(exp(tau).inverse()), right_jacobian(tau)};
}

/// plus_jacobians with an Eigen 9-vector expression as the tangent.
template <class T, class E>
requires EigenShape<E, T, 9, 1>
[[nodiscard]] auto plus_jacobians(const ExtendedPose<T>& x,
                                  const Eigen::MatrixBase<E>& tau) noexcept {
  return plus_jacobians(x, Tangent<T>::from_eigen(tau));
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b) noexcept {
  const Tangent<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const ExtendedPose<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return {Jacobian<T>::identity(), adjoint(x.inverse()) * right_jacobian(tau)};
}

/// lplus_jacobians with an Eigen 9-vector expression as the tangent.
template <class T, class E>
requires EigenShape<E, T, 9, 1>
[[nodiscard]] auto lplus_jacobians(const ExtendedPose<T>& x,
                                   const Eigen::MatrixBase<E>& tau) noexcept {
  return lplus_jacobians(x, Tangent<T>::from_eigen(tau));
}

/// The Jacobians of lminus(a, b), at tau = lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b) noexcept {
  const Jacobian<T> j = right_jacobian_inverse(lminus(a, b)) * adjoint(b);
  return {j, -j};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b) noexcept {
  return {-adjoint(b.inverse() * a), Jacobian<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b) noexcept {
  static_cast<void>(a);
  return {adjoint(b.inverse()), Jacobian<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -Ad(x).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> inverse_jacobian(
    const ExtendedPose<T>& x) noexcept {
  return -adjoint(x);
}

/// The Jacobians of act(x, p).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const ExtendedPose<T>& x, const std::type_identity_t<Vector3<T>>& p) noexcept {
  const Matrix3<T> r = x.rotation().to_matrix();
  Matrix<T, 3, dof> j;
  j.set_block(0, 0, r);
  j.set_block(0, 3, -(r * so3::hat(p)));
  return {j, r};
}

/// A random extended pose: the rotation so3::random's (Haar-uniform), then the three
/// velocity and the three position components standard normal (detail/lie_random.hpp: the
/// same elements for a seed with every standard library).
template <class T, class URBG>
[[nodiscard]] ExtendedPose<T> random(URBG& g) {
  const UnitQuaternion<T> r = so3::random<T>(g);
  const auto a = hamilton::detail::lie::standard_normal_pair<T>(g);
  const auto b = hamilton::detail::lie::standard_normal_pair<T>(g);
  const auto c = hamilton::detail::lie::standard_normal_pair<T>(g);
  return {r, Vector3<T>{a.a, a.b, b.a}, Vector3<T>{b.b, c.a, c.b}};
}

/// SE_2(3) as a type, for generic code (splines, means, Ceres, the property suite): its
/// dof, element, tangent and Jacobian types and its functions, forwarded to se23::.
struct Group {
  static constexpr std::size_t dof = se23::dof;  ///< The number of degrees of freedom.
  /// The element type.
  template <class T>
  using Element = se23::Element<T>;
  /// The tangent type.
  template <class T>
  using Tangent = se23::Tangent<T>;
  /// The 9x9 matrix type.
  template <class T>
  using Jacobian = se23::Jacobian<T>;

  /// se23::exp.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return se23::exp(tau);
  }
  /// se23::log.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return se23::log(x);
  }
  /// se23::hat.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix<T, 5, 5> hat(const Tangent<T>& tau) noexcept {
    return se23::hat(tau);
  }
  /// se23::vee.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix<T, 5, 5>& m) noexcept {
    return se23::vee(m);
  }
  /// se23::adjoint.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return se23::adjoint(x);
  }
  /// se23::right_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return se23::right_jacobian(tau);
  }
  /// se23::left_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return se23::left_jacobian(tau);
  }
  /// se23::right_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se23::right_jacobian_inverse(tau);
  }
  /// se23::left_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return se23::left_jacobian_inverse(tau);
  }
  /// se23::plus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(
      const Element<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
    return se23::plus(x, tau);
  }
  /// se23::minus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return se23::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean of extended poses: the element m with
/// sum_i w_i minus(x_i, m) = 0, iterated as so3::average and se3::average
/// (detail/lie_mean.hpp: the same start, stopping rule and weights).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> average(
    std::span<const ExtendedPose<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::se23

namespace hamilton {

/// The geodesic from a (t = 0) to b (t = 1): a Exp(t minus(b, a)), constant body rates in
/// a's frame; the shorter rotation (angle <= pi). t outside [0, 1] extrapolates.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<T> interpolate(
    const ExtendedPose<T>& a, const ExtendedPose<T>& b, std::type_identity_t<T> t) noexcept {
  return a * se23::exp(se23::minus(b, a) * t);
}

}  // namespace hamilton

#endif  // HAMILTON_SE23_HPP
