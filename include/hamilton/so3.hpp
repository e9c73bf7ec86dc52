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
#include <span>
#include <type_traits>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/detail/lie_series.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation_vector.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::so3 {

/// The group type: rotations as unit quaternions.
template <class T>
using Element = UnitQuaternion<T>;
/// The tangent type: the rotation vector, [x, y, z].
template <class T>
using Tangent = Vector3<T>;
/// The number of degrees of freedom.
inline constexpr std::size_t dof = 3;
/// The type of every Jacobian and of the adjoint.
template <class T>
using Jacobian = Matrix3<T>;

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

/// The right Jacobian Jr(tau) = I - (1 - cos t)/t^2 [tau]x + (t - sin t)/t^3 [tau]x^2,
/// t = |tau|: Exp(tau + d) = Exp(tau) Exp(Jr d + O(|d|^2)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> right_jacobian(
    const Vector3<T>& tau) noexcept {
  const auto k = hamilton::detail::lie::coefficients(tau.squared_norm());
  // [tau]x^2 = tau tau^T - t^2 I, and 1 - b t^2 = sin t / t.
  return hamilton::detail::lie::combine(k.sinc, -k.a, k.b, tau);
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
  const auto k = hamilton::detail::lie::coefficients(tau.squared_norm());
  return hamilton::detail::lie::combine(k.sinc, k.a, k.b, tau);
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
  const auto k = hamilton::detail::lie::inverse_coefficients(tau.squared_norm());
  return hamilton::detail::lie::combine(k.d, T(0.5), k.c, tau);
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
  const auto k = hamilton::detail::lie::inverse_coefficients(tau.squared_norm());
  return hamilton::detail::lie::combine(k.d, T(-0.5), k.c, tau);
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

/// x (+) tau = x Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> plus(
    const UnitQuaternion<T>& x, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  return x * exp(tau);
}

/// a (-) b = Log(b^-1 a), in the ball |tau| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> minus(const UnitQuaternion<T>& a,
                                                              const UnitQuaternion<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// The left plus: Exp(tau) x.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> lplus(
    const UnitQuaternion<T>& x, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// The left minus: Log(a b^-1), in the ball |tau| <= pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> lminus(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b, the motion from a to b in a's frame: minus(b, a) == log(between(a, b)).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> between(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  return a.inverse() * b;
}

/// The Lie bracket [a, b] = ad(a) b = a x b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> bracket(
    const Vector3<T>& a, const std::type_identity_t<Vector3<T>>& b) noexcept {
  return cross(a, b);
}

/// The Jacobians of plus(x, tau) with respect to x and tau.
template <class T>
struct PlusJacobians {
  Matrix3<T> x;    ///< R(Exp(tau))^T
  Matrix3<T> tau;  ///< Jr(tau)
};
/// The Jacobians of minus(a, b) with respect to a and b.
template <class T>
struct MinusJacobians {
  Matrix3<T> a;  ///< Jr^-1(tau), tau = minus(a, b)
  Matrix3<T> b;  ///< -Jl^-1(tau)
};
/// The Jacobians of lplus(x, tau) with respect to x and tau.
template <class T>
struct LplusJacobians {
  Matrix3<T> x;    ///< I
  Matrix3<T> tau;  ///< R(x)^T Jr(tau)
};
/// The Jacobians of lminus(a, b) with respect to a and b.
template <class T>
struct LminusJacobians {
  Matrix3<T> a;  ///< Jr^-1(tau) R(b), tau = lminus(a, b)
  Matrix3<T> b;  ///< -Jr^-1(tau) R(b)
};
/// The Jacobians of between(a, b) with respect to a and b.
template <class T>
struct BetweenJacobians {
  Matrix3<T> a;  ///< -R(a^-1 b)^T
  Matrix3<T> b;  ///< I
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Matrix3<T> a;  ///< R(b)^T
  Matrix3<T> b;  ///< I
};
/// The Jacobians of x * p (rotating the point p) with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix3<T> x;  ///< -R(x) [p]x
  Matrix3<T> p;  ///< R(x)
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const UnitQuaternion<T>& x, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  static_cast<void>(x);  // the Jacobians of right plus do not depend on x
  return {exp(tau).to_matrix().transpose(), right_jacobian(tau)};
}

/// The Jacobians of minus(a, b), at tau = minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  const Vector3<T> tau = minus(a, b);
  return {right_jacobian_inverse(tau), -left_jacobian_inverse(tau)};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const UnitQuaternion<T>& x, const std::type_identity_t<Vector3<T>>& tau) noexcept {
  return {Matrix3<T>::identity(), x.to_matrix().transpose() * right_jacobian(tau)};
}

/// The Jacobians of lminus(a, b), at tau = lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  const Matrix3<T> j = right_jacobian_inverse(lminus(a, b)) * b.to_matrix();
  return {j, -j};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  return {-between(a, b).to_matrix().transpose(), Matrix3<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  static_cast<void>(a);
  return {b.to_matrix().transpose(), Matrix3<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -R(x).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> inverse_jacobian(
    const UnitQuaternion<T>& x) noexcept {
  return -x.to_matrix();
}

/// The Jacobians of x * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const UnitQuaternion<T>& x, const std::type_identity_t<Vector3<T>>& p) noexcept {
  const Matrix3<T> r = x.to_matrix();
  return {-(r * hat(p)), r};
}

/// A rotation drawn uniformly (Haar measure): four standard normal numbers, normalised
/// (detail/lie_random.hpp: the same rotations for a seed with every standard library).
template <class T, class URBG>
[[nodiscard]] UnitQuaternion<T> random(URBG& g) {
  const auto a = hamilton::detail::lie::standard_normal_pair<T>(g);
  const auto b = hamilton::detail::lie::standard_normal_pair<T>(g);
  return UnitQuaternion<T>::from_wxyz(a.a, a.b, b.a, b.b);
}

/// SO(3) as a type, for generic code (lie_spline.hpp, the means, the Ceres manifolds, the
/// property suite): the types, dof, and the group's functions as static members.
struct Group {
  static constexpr std::size_t dof = so3::dof;  ///< degrees of freedom
  template <class T>
  using Element = so3::Element<T>;  ///< the group type
  template <class T>
  using Tangent = so3::Tangent<T>;  ///< the tangent type
  template <class T>
  using Jacobian = so3::Jacobian<T>;  ///< the Jacobian type

  /// so3::exp
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return so3::exp(tau);
  }
  /// so3::log
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return so3::log(x);
  }
  /// so3::hat
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix3<T> hat(const Tangent<T>& tau) noexcept {
    return so3::hat(tau);
  }
  /// so3::vee
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix3<T>& m) noexcept {
    return so3::vee(m);
  }
  /// so3::adjoint
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return so3::adjoint(x);
  }
  /// so3::right_jacobian
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return so3::right_jacobian(tau);
  }
  /// so3::left_jacobian
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return so3::left_jacobian(tau);
  }
  /// so3::right_jacobian_inverse
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return so3::right_jacobian_inverse(tau);
  }
  /// so3::left_jacobian_inverse
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return so3::left_jacobian_inverse(tau);
  }
  /// so3::plus
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(const Element<T>& x,
                                                        const Tangent<T>& tau) noexcept {
    return so3::plus(x, tau);
  }
  /// so3::minus
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return so3::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean: the rotation m with sum_i w_i minus(x_i, m) = 0,
/// by the iteration and stopping rule of detail/lie_mean.hpp (from the input of the largest
/// weight; until the step is at most 4 eps (1 + r), r the data's spread, or stops
/// shrinking; at most 64 steps). Weights as hamilton::average's: finite, >= 0, as many as
/// xs, none meaning all 1; empty input or all weights zero give the identity. Unlike
/// hamilton::average (chordal: the eigenvector of sum w q q^T), this is the mean of Sophus
/// and manif users' geodesic averages; the two agree to O(spread^3).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(
    std::span<const UnitQuaternion<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::so3

#endif  // HAMILTON_SO3_HPP
