// SPDX-License-Identifier: MIT
// hamilton/vector3.hpp - Vector3<T>, a literal 3-vector value type.
//
// Why not Eigen::Matrix<T,3,1>: Eigen 3.4's matrices are not literal types, so no
// constexpr function can take or return one. Vector3 is the constexpr face; it converts
// implicitly to and from Eigen::Matrix<T,3,1> (and is built from any Eigen expression of
// that shape) for the run-time face.
#ifndef HAMILTON_VECTOR3_HPP
#define HAMILTON_VECTOR3_HPP

#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/config.hpp"
#include "hamilton/detail/eigen_shape.hpp"
#include "hamilton/detail/norm.hpp"
#include "hamilton/math.hpp"
#include "hamilton/scalar.hpp"

namespace hamilton {

/// Eigen expressions that are 3x1 column vectors of scalar T (matrices, Maps, blocks,
/// products, ...).
template <class Derived, class T>
concept EigenVector3 = EigenShape<Derived, T, 3, 1>;

/// A 3-vector of T. Invariant: none. A default-constructed vector is zero.
/// Layout: exactly three T, contiguous, aligned as T (trivially copyable, standard
/// layout), so data() can be handed to Eigen::Map<Eigen::Matrix<T,3,1>>.
template <Real T>
class Vector3 {
 public:
  using Scalar = T;  ///< The component type.

  /// The zero vector.
  constexpr Vector3() noexcept = default;
  /// The same vector in scalar U, each entry converted with static_cast (as Eigen's
  /// cast<U>()); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<U> cast() const noexcept {
    return Vector3<U>(*this);
  }
  /// From a Vector3 of another scalar, each entry converted with static_cast (explicit,
  /// as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Vector3(const Vector3<U>& o) noexcept {
    for (std::size_t i = 0; i < 3; ++i) v_[i] = static_cast<T>(o.data()[i]);
  }
  /// (x, y, z).
  HAMILTON_HOST_DEVICE constexpr Vector3(T x, T y, T z) noexcept : v_{x, y, z} {}

  /// From any Eigen 3x1 expression of scalar T (implicit, so Eigen vectors can be passed
  /// wherever a Vector3 is taken).
  template <class Derived>
  requires EigenVector3<Derived, T> Vector3(
      const Eigen::MatrixBase<Derived>& e)  // NOLINT(google-explicit-constructor)
  {
    // eval() is a reference for plain vectors and evaluates an expression (a product,
    // say) once, instead of once per coefficient.
    const auto& v = e.eval();
    v_[0] = v.coeff(0);
    v_[1] = v.coeff(1);
    v_[2] = v.coeff(2);
  }

  /// To an Eigen column vector (implicit).
  operator Eigen::Matrix<T, 3, 1>() const {  // NOLINT(google-explicit-constructor)
    return to_eigen();
  }
  /// From an Eigen 3-vector expression of scalar T (the converting constructor's named form).
  template <class Derived>
  requires EigenShape<Derived, T, 3, 1>
  [[nodiscard]] static Vector3 from_eigen(const Eigen::MatrixBase<Derived>& e) {
    return Vector3(e);
  }
  /// The same components as an Eigen column vector.
  [[nodiscard]] Eigen::Matrix<T, 3, 1> to_eigen() const {
    return Eigen::Matrix<T, 3, 1>(v_[0], v_[1], v_[2]);
  }

  /// The zero vector.
  HAMILTON_HOST_DEVICE static constexpr Vector3 zero() noexcept { return {}; }
  /// (1, 0, 0).
  HAMILTON_HOST_DEVICE static constexpr Vector3 unit_x() noexcept { return {T(1), T(0), T(0)}; }
  /// (0, 1, 0).
  HAMILTON_HOST_DEVICE static constexpr Vector3 unit_y() noexcept { return {T(0), T(1), T(0)}; }
  /// (0, 0, 1).
  HAMILTON_HOST_DEVICE static constexpr Vector3 unit_z() noexcept { return {T(0), T(0), T(1)}; }

  /// Component i; precondition i < 3 (HAMILTON_ASSERT; past it, the last component).
  HAMILTON_HOST_DEVICE constexpr T& operator[](std::size_t i) noexcept {
    return v_[detail::checked_index<3>(i, "Vector3 index out of range")];
  }
  /// Component i, read only; precondition i < 3 (HAMILTON_ASSERT; past it, the last component).
  HAMILTON_HOST_DEVICE constexpr const T& operator[](std::size_t i) const noexcept {
    return v_[detail::checked_index<3>(i, "Vector3 index out of range")];
  }
  /// The x component (writable).
  HAMILTON_HOST_DEVICE constexpr T& x() noexcept { return v_[0]; }
  /// The y component (writable).
  HAMILTON_HOST_DEVICE constexpr T& y() noexcept { return v_[1]; }
  /// The z component (writable).
  HAMILTON_HOST_DEVICE constexpr T& z() noexcept { return v_[2]; }
  /// The x component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& x() const noexcept { return v_[0]; }
  /// The y component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& y() const noexcept { return v_[1]; }
  /// The z component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& z() const noexcept { return v_[2]; }
  /// Pointer to the storage x, y, z.
  HAMILTON_HOST_DEVICE constexpr T* data() noexcept { return v_; }
  /// Pointer to the storage x, y, z (read only).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return v_; }
  /// The vector stored as three T at `xyz`, in the order x, y, z (as
  /// Eigen::Map<const Eigen::Matrix<T, 3, 1>>(xyz) reads them): for Ceres parameter blocks
  /// and message buffers; the counterpart of UnitQuaternion::from_storage.
  HAMILTON_HOST_DEVICE static constexpr Vector3 from_storage(const T* xyz) noexcept {
    return {xyz[0], xyz[1], xyz[2]};
  }
  /// Writes the components to three T at `xyz` in the order x, y, z (read back by
  /// from_storage() and by Eigen::Map<Eigen::Matrix<T, 3, 1>>(xyz)).
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* xyz) const noexcept {
    xyz[0] = v_[0];
    xyz[1] = v_[1];
    xyz[2] = v_[2];
  }

  /// The dot product x1 x2 + y1 y2 + z1 z2.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T dot(const Vector3& b) const noexcept {
    return v_[0] * b.v_[0] + v_[1] * b.v_[1] + v_[2] * b.v_[2];
  }
  /// The cross product this x b, right-handed: unit_x().cross(unit_y()) == unit_z().
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3 cross(const Vector3& b) const noexcept {
    return {v_[1] * b.v_[2] - v_[2] * b.v_[1], v_[2] * b.v_[0] - v_[0] * b.v_[2],
            v_[0] * b.v_[1] - v_[1] * b.v_[0]};
  }
  /// x^2 + y^2 + z^2, the plain sum (may overflow or underflow for extreme components; norm() does
  /// not).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T squared_norm() const noexcept {
    return dot(*this);
  }

  /// Euclidean length, without overflow or underflow for any finite components (scaled
  /// by the largest one when the plain sum of squares is out of range). NaN propagates.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T norm() const noexcept {
    T n2{};
    if (detail::plain_squared_norm(v_, n2)) return math::sqrt(n2);
    return detail::scaled_norm(v_);
  }

  /// This vector divided by its length, unit to rounding for every finite nonzero vector
  /// (scaled by its largest component when the plain sum of squares would overflow or
  /// lose precision to underflow). The zero vector gives the zero vector; a NaN or an
  /// infinite component gives all NaN.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3 normalized() const noexcept {
    T n2{};
    if (detail::plain_squared_norm(v_, n2)) return *this / math::sqrt(n2);
    T u[3]{};
    switch (detail::scaled_unit(v_, u)) {
      case detail::ScaledUnit::unit:
        return {u[0], u[1], u[2]};
      case detail::ScaledUnit::zero:
        return {};
      case detail::ScaledUnit::invalid:
        break;
    }
    const T nan = math::constants<T>::quiet_nan();
    return {nan, nan, nan};
  }

  /// Adds b component-wise.
  HAMILTON_HOST_DEVICE constexpr Vector3& operator+=(const Vector3& b) noexcept {
    v_[0] += b.v_[0];
    v_[1] += b.v_[1];
    v_[2] += b.v_[2];
    return *this;
  }
  /// Subtracts b component-wise.
  HAMILTON_HOST_DEVICE constexpr Vector3& operator-=(const Vector3& b) noexcept {
    v_[0] -= b.v_[0];
    v_[1] -= b.v_[1];
    v_[2] -= b.v_[2];
    return *this;
  }
  /// Multiplies each component by s.
  HAMILTON_HOST_DEVICE constexpr Vector3& operator*=(T s) noexcept {
    v_[0] *= s;
    v_[1] *= s;
    v_[2] *= s;
    return *this;
  }
  /// Divides each component by s (s = 0 is not checked: IEEE inf or NaN).
  HAMILTON_HOST_DEVICE constexpr Vector3& operator/=(T s) noexcept {
    v_[0] /= s;
    v_[1] /= s;
    v_[2] /= s;
    return *this;
  }

  /// Component-wise sum.
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator+(Vector3 a, const Vector3& b) noexcept {
    return a += b;
  }
  /// Component-wise difference.
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator-(Vector3 a, const Vector3& b) noexcept {
    return a -= b;
  }
  /// The negated vector (-x, -y, -z).
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator-(const Vector3& a) noexcept {
    return {-a.v_[0], -a.v_[1], -a.v_[2]};
  }
  /// Each component times s.
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator*(Vector3 a, T s) noexcept {
    return a *= s;
  }
  /// Each component times s.
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator*(T s, Vector3 a) noexcept {
    return a *= s;
  }
  /// Each component divided by s.
  HAMILTON_HOST_DEVICE friend constexpr Vector3 operator/(Vector3 a, T s) noexcept {
    return a /= s;
  }
  /// Exact component-wise equality (so NaN != NaN, and +0 == -0).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Vector3& a,
                                                        const Vector3& b) noexcept {
    using math::detail::exactly_equal;
    return exactly_equal(a.v_[0], b.v_[0]) && exactly_equal(a.v_[1], b.v_[1]) &&
           exactly_equal(a.v_[2], b.v_[2]);
  }

 private:
  T v_[3]{};
};

template <class T>
HAMILTON_HOST_DEVICE constexpr T dot(const Vector3<T>& a, const Vector3<T>& b) noexcept {
  return a.dot(b);
}
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) noexcept {
  return a.cross(b);
}

/// Vector3(e) of an Eigen 3-vector expression e is a Vector3 of e's scalar.
template <class Derived>
requires EigenFixed<Derived, 3, 1> Vector3(const Eigen::MatrixBase<Derived>&)
->Vector3<typename Derived::Scalar>;

namespace detail {
template <class A>
inline constexpr bool is_vector3 = false;
template <class T>
inline constexpr bool is_vector3<Vector3<T>> = true;

template <class A, class... B>
inline constexpr bool same_scalar = (std::is_same_v<typename A::Scalar, typename B::Scalar> && ...);

// The arguments of a function's Eigen overload that stand for 3-vectors: each a Vector3 or an
// Eigen 3-vector expression, all of one scalar, and at least one of them Eigen (calls with
// hamilton vectors only go to the constexpr overload).
template <class... A>
concept EigenVector3Args = ((is_vector3<A> || EigenFixed<A, 3, 1>)&&...) &&
                           !(is_vector3<A> && ...) && same_scalar<A...>;
}  // namespace detail

using Vector3f = Vector3<float>;
using Vector3d = Vector3<double>;
using Vector3ld = Vector3<long double>;

}  // namespace hamilton

#endif  // HAMILTON_VECTOR3_HPP
