// SPDX-License-Identifier: MIT
// hamilton/so2.hpp - the calculus of the rotation group SO(2) on Rotation2D: the tangent (one
// angle), hat and vee, Exp and Log, the adjoint, the Jacobians (all 1: the group is
// commutative), plus, minus, lplus, lminus, between and the Jacobians of each, of
// composition, inversion and action, random rotations, and the group as a type.
//
// Conventions as so3.hpp (docs/lie-groups.md): right perturbations, x (+) tau = x Exp(tau);
// a Jacobian maps a right perturbation of each group argument (an additive one of a tangent
// or point argument) to the right perturbation of the result.
#ifndef HAMILTON_SO2_HPP
#define HAMILTON_SO2_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/lie_mean.hpp"
#include "hamilton/detail/lie_random.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector2.hpp"

namespace hamilton::so2 {

/// The group element: a plane rotation.
template <class T>
using Element = Rotation2D<T>;

/// The number of degrees of freedom, 1.
inline constexpr std::size_t dof = 1;

/// The Jacobians and the adjoint: 1x1 matrices.
template <class T>
using Jacobian = Matrix<T, dof, dof>;

/// A tangent vector of SO(2): the rotation angle (radians, counter-clockwise). As an Eigen
/// vector, [angle].
template <Real T>
struct Tangent {
  using Scalar = T;                      ///< The scalar type.
  static constexpr std::size_t dof = 1;  ///< The number of components.
  T angle{};                             ///< The angle theta.

  /// The zero tangent.
  constexpr Tangent() noexcept = default;
  /// From the angle theta (explicit: a scalar is not silently a tangent).
  // NOLINTNEXTLINE(modernize-pass-by-value): constexpr, and T is a scalar (or an autodiff one)
  HAMILTON_HOST_DEVICE constexpr explicit Tangent(const T& theta) noexcept : angle(theta) {}
  /// From a tangent of another scalar, converted with static_cast (explicit, as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Tangent(const Tangent<U>& o) noexcept
      : angle(static_cast<T>(o.angle)) {}
  /// The same tangent in scalar U, converted with static_cast.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<U> cast() const noexcept {
    return Tangent<U>(*this);
  }
  /// From an Eigen 1-vector [angle].
  template <class Derived>
  requires EigenShape<Derived, T, 1, 1>
  [[nodiscard]] static Tangent from_eigen(const Eigen::MatrixBase<Derived>& e) {
    return Tangent(e.eval().coeff(0));
  }
  /// To an Eigen 1-vector [angle].
  [[nodiscard]] Eigen::Matrix<T, 1, 1> to_eigen() const {
    Eigen::Matrix<T, 1, 1> v;
    v << angle;
    return v;
  }
  /// Component i of [angle]; precondition i < 1 (every i reads the angle).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T operator[](std::size_t i) const noexcept {
    static_cast<void>(i);
    return angle;
  }
  /// angle^2.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return angle * angle;
  }

  /// Sum.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator+(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return Tangent(a.angle + b.angle);
  }
  /// Difference.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a,
                                                          const Tangent& b) noexcept {
    return Tangent(a.angle - b.angle);
  }
  /// Negation.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator-(const Tangent& a) noexcept {
    return Tangent(-a.angle);
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Tangent& a, T s) noexcept {
    return Tangent(a.angle * s);
  }
  /// Scaling.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(T s, const Tangent& a) noexcept {
    return Tangent(s * a.angle);
  }
  /// A 1x1 Jacobian times a tangent.
  HAMILTON_HOST_DEVICE friend constexpr Tangent operator*(const Matrix<T, 1, 1>& m,
                                                          const Tangent& a) noexcept {
    return Tangent(m(0, 0) * a.angle);
  }
  /// Exact equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Tangent& a,
                                                        const Tangent& b) noexcept {
    return a.angle == b.angle;
  }
};

namespace detail {
// The 1x1 matrix [v].
template <class T>
HAMILTON_HOST_DEVICE constexpr Jacobian<T> one_by_one(T v) noexcept {
  Jacobian<T> m;
  m(0, 0) = v;
  return m;
}
}  // namespace detail

/// The Lie-algebra matrix theta [0 -1; 1 0].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix2<T> hat(const Tangent<T>& tau) noexcept {
  return {T(0), -tau.angle, tau.angle, T(0)};
}

/// The angle of the skew-symmetric part of m, (m10 - m01) / 2: vee(hat(tau)) == tau exactly,
/// and for any m the tangent whose hat is nearest to m (Frobenius norm).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> vee(const Matrix2<T>& m) noexcept {
  return Tangent<T>((m(1, 0) - m(0, 1)) / T(2));
}

/// Exp: the rotation by tau.angle (Rotation2D::from_angle); Exp(0) is the identity exactly.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> exp(const Tangent<T>& tau) noexcept {
  return Rotation2D<T>::from_angle(tau.angle);
}

/// Exp of an angle: the rotation by `angle` radians.
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> exp(T angle) noexcept {
  return Rotation2D<T>::from_angle(angle);
}

/// Log: the angle in (-pi, pi] (Rotation2D::angle), the half turn +pi, never -pi.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> log(const Rotation2D<T>& x) noexcept {
  return Tangent<T>(x.angle());
}

/// The adjoint, [1] (the group is commutative): Exp(Ad(x) tau) = x Exp(tau) x^-1.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> adjoint(const Rotation2D<T>& x) noexcept {
  static_cast<void>(x);
  return Jacobian<T>::identity();
}

/// The right Jacobian, [1]: Exp(tau + d) = Exp(tau) Exp(d).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian(
    const Tangent<T>& tau) noexcept {
  static_cast<void>(tau);
  return Jacobian<T>::identity();
}

/// The left Jacobian, [1]: Exp(tau + d) = Exp(d) Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian(
    const Tangent<T>& tau) noexcept {
  static_cast<void>(tau);
  return Jacobian<T>::identity();
}

/// The inverse of the right Jacobian, [1].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> right_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  static_cast<void>(tau);
  return Jacobian<T>::identity();
}

/// The inverse of the left Jacobian, [1].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> left_jacobian_inverse(
    const Tangent<T>& tau) noexcept {
  static_cast<void>(tau);
  return Jacobian<T>::identity();
}

/// x (+) tau = x Exp(tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> plus(
    const Rotation2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return x * exp(tau);
}

/// a (-) b = Log(b^-1 a), in (-pi, pi].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> minus(const Rotation2D<T>& a,
                                                              const Rotation2D<T>& b) noexcept {
  return log(b.inverse() * a);
}

/// Exp(tau) x (the same rotation as plus(x, tau): the group is commutative; here the product
/// is formed in the other order).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> lplus(
    const Rotation2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  return exp(tau) * x;
}

/// Log(a b^-1), in (-pi, pi].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Tangent<T> lminus(const Rotation2D<T>& a,
                                                               const Rotation2D<T>& b) noexcept {
  return log(a * b.inverse());
}

/// a^-1 b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> between(
    const Rotation2D<T>& a, const Rotation2D<T>& b) noexcept {
  return a.inverse() * b;
}

/// The Jacobians of plus(x, tau) with respect to x and tau.
template <class T>
struct PlusJacobians {
  Jacobian<T> x;    ///< Ad(Exp(-tau)) = [1]
  Jacobian<T> tau;  ///< Jr(tau) = [1]
};
/// The Jacobians of minus(a, b) with respect to a and b.
template <class T>
struct MinusJacobians {
  Jacobian<T> a;  ///< Jr^-1 = [1]
  Jacobian<T> b;  ///< -Jl^-1 = [-1]
};
/// The Jacobians of lplus(x, tau) with respect to x and tau.
template <class T>
struct LplusJacobians {
  Jacobian<T> x;    ///< [1]
  Jacobian<T> tau;  ///< Ad(x^-1) Jr(tau) = [1]
};
/// The Jacobians of lminus(a, b) with respect to a and b.
template <class T>
struct LminusJacobians {
  Jacobian<T> a;  ///< Jr^-1 Ad(b) = [1]
  Jacobian<T> b;  ///< -Jr^-1 Ad(b) = [-1]
};
/// The Jacobians of between(a, b) with respect to a and b.
template <class T>
struct BetweenJacobians {
  Jacobian<T> a;  ///< -Ad(b^-1 a) = [-1]
  Jacobian<T> b;  ///< [1]
};
/// The Jacobians of a * b with respect to a and b.
template <class T>
struct ComposeJacobians {
  Jacobian<T> a;  ///< Ad(b^-1) = [1]
  Jacobian<T> b;  ///< [1]
};
/// The Jacobians of x * p (rotating the point p) with respect to x and p.
template <class T>
struct ActJacobians {
  Matrix<T, 2, 1> x;  ///< R [0 -1; 1 0] p = (-(R p)_y, (R p)_x)
  Matrix2<T> p;       ///< R
};

/// The Jacobians of plus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr PlusJacobians<T> plus_jacobians(
    const Rotation2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  static_cast<void>(x);
  static_cast<void>(tau);
  return {Jacobian<T>::identity(), Jacobian<T>::identity()};
}

/// The Jacobians of minus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr MinusJacobians<T> minus_jacobians(
    const Rotation2D<T>& a, const Rotation2D<T>& b) noexcept {
  static_cast<void>(a);
  static_cast<void>(b);
  return {Jacobian<T>::identity(), detail::one_by_one(T(-1))};
}

/// The Jacobians of lplus(x, tau).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LplusJacobians<T> lplus_jacobians(
    const Rotation2D<T>& x, const std::type_identity_t<Tangent<T>>& tau) noexcept {
  static_cast<void>(x);
  static_cast<void>(tau);
  return {Jacobian<T>::identity(), Jacobian<T>::identity()};
}

/// The Jacobians of lminus(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr LminusJacobians<T> lminus_jacobians(
    const Rotation2D<T>& a, const Rotation2D<T>& b) noexcept {
  static_cast<void>(a);
  static_cast<void>(b);
  return {Jacobian<T>::identity(), detail::one_by_one(T(-1))};
}

/// The Jacobians of between(a, b).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr BetweenJacobians<T> between_jacobians(
    const Rotation2D<T>& a, const Rotation2D<T>& b) noexcept {
  static_cast<void>(a);
  static_cast<void>(b);
  return {detail::one_by_one(T(-1)), Jacobian<T>::identity()};
}

/// The Jacobians of a * b.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ComposeJacobians<T> compose_jacobians(
    const Rotation2D<T>& a, const Rotation2D<T>& b) noexcept {
  static_cast<void>(a);
  static_cast<void>(b);
  return {Jacobian<T>::identity(), Jacobian<T>::identity()};
}

/// The Jacobian of x^-1 with respect to x: -Ad(x) = [-1].
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Jacobian<T> inverse_jacobian(
    const Rotation2D<T>& x) noexcept {
  static_cast<void>(x);
  return detail::one_by_one(T(-1));
}

/// The Jacobians of x * p.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr ActJacobians<T> act_jacobians(
    const Rotation2D<T>& x, const std::type_identity_t<Vector2<T>>& p) noexcept {
  const Vector2<T> rp = x.rotate(p);
  Matrix<T, 2, 1> jx;
  jx(0, 0) = -rp[1];
  jx(1, 0) = rp[0];
  return {jx, x.to_matrix()};
}

/// A rotation by an angle uniform in (-pi, pi] (2 pi u - pi, u uniform in (0, 1] from
/// detail/lie_random.hpp: the same rotations for a seed with every standard library), the
/// Haar measure of SO(2).
template <class T, class URBG>
[[nodiscard]] Rotation2D<T> random(URBG& g) {
  const long double u = hamilton::detail::lie::uniform_open0(g);
  return Rotation2D<T>::from_angle(static_cast<T>((2.0L * u - 1.0L) * math::pi<long double>));
}

/// SO(2) as a type, for generic code: the dimension, the element, tangent and Jacobian
/// types, and the functions of this namespace as static members.
struct Group {
  static constexpr std::size_t dof = so2::dof;  ///< The number of degrees of freedom.
  /// The element, Rotation2D.
  template <class T>
  using Element = so2::Element<T>;
  /// The tangent, so2::Tangent.
  template <class T>
  using Tangent = so2::Tangent<T>;
  /// The 1x1 Jacobian.
  template <class T>
  using Jacobian = so2::Jacobian<T>;

  /// so2::exp.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> exp(const Tangent<T>& tau) noexcept {
    return so2::exp(tau);
  }
  /// so2::log.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> log(const Element<T>& x) noexcept {
    return so2::log(x);
  }
  /// so2::hat.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Matrix2<T> hat(const Tangent<T>& tau) noexcept {
    return so2::hat(tau);
  }
  /// so2::vee.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> vee(const Matrix2<T>& m) noexcept {
    return so2::vee(m);
  }
  /// so2::adjoint.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> adjoint(const Element<T>& x) noexcept {
    return so2::adjoint(x);
  }
  /// so2::right_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian(const Tangent<T>& tau) noexcept {
    return so2::right_jacobian(tau);
  }
  /// so2::left_jacobian.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian(const Tangent<T>& tau) noexcept {
    return so2::left_jacobian(tau);
  }
  /// so2::right_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> right_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return so2::right_jacobian_inverse(tau);
  }
  /// so2::left_jacobian_inverse.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Jacobian<T> left_jacobian_inverse(
      const Tangent<T>& tau) noexcept {
    return so2::left_jacobian_inverse(tau);
  }
  /// so2::plus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Element<T> plus(const Element<T>& x,
                                                        const Tangent<T>& tau) noexcept {
    return so2::plus(x, tau);
  }
  /// so2::minus.
  template <class T>
  HAMILTON_HOST_DEVICE static constexpr Tangent<T> minus(const Element<T>& a,
                                                         const Element<T>& b) noexcept {
    return so2::minus(a, b);
  }
};

/// The weighted geodesic (Karcher) mean: the rotation m with sum_i w_i minus(x_i, m) = 0,
/// iterated as so3::average (detail/lie_mean.hpp: the same start, stopping rule and
/// weights); on SO(2), the weighted mean of the angles unwrapped about the result.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<T> average(
    std::span<const Rotation2D<T>> xs,
    std::span<const std::type_identity_t<T>> weights = {}) noexcept {
  return hamilton::detail::lie::iterated_mean<Group, T>(xs, weights).mean;
}

}  // namespace hamilton::so2

#endif  // HAMILTON_SO2_HPP
