// SPDX-License-Identifier: MIT
// hamilton/vector2.hpp - Vector2<T>, the literal 2-vector value type of Rotation2D, converting
// to and from Eigen's fixed-size 2-vectors (its 2x2 matrix, Matrix2<T>, is in matrix.hpp).
#ifndef HAMILTON_VECTOR2_HPP
#define HAMILTON_VECTOR2_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/config.hpp"
#include "hamilton/detail/eigen_shape.hpp"
#include "hamilton/math.hpp"
#include "hamilton/scalar.hpp"

namespace hamilton {

/// A 2-vector of T; zero by default; exactly two T, aligned as T.
template <Real T>
class Vector2 {
 public:
  using Scalar = T;  ///< The component type.
  constexpr Vector2() noexcept = default;
  /// The same vector in scalar U, each entry converted with static_cast (as Eigen's
  /// cast<U>()); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector2<U> cast() const noexcept {
    return Vector2<U>(*this);
  }
  /// From a Vector2 of another scalar, each entry converted with static_cast (explicit,
  /// as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Vector2(const Vector2<U>& o) noexcept {
    for (std::size_t i = 0; i < 2; ++i) v_[i] = static_cast<T>(o.data()[i]);
  }
  /// (x, y).
  HAMILTON_HOST_DEVICE constexpr Vector2(T x, T y) noexcept : v_{x, y} {}
  /// From any Eigen 2x1 expression of scalar T (implicit; evaluated once).
  template <class Derived>
  requires EigenShape<Derived, T, 2, 1> Vector2(
      const Eigen::MatrixBase<Derived>& e)  // NOLINT(google-explicit-constructor)
  {
    const auto& v = e.eval();
    v_[0] = v.coeff(0);
    v_[1] = v.coeff(1);
  }
  /// To an Eigen 2-vector (implicit).
  operator Eigen::Matrix<T, 2, 1>() const {  // NOLINT(google-explicit-constructor)
    return to_eigen();
  }
  /// From an Eigen 2-vector expression of scalar T (the converting constructor's named form).
  template <class Derived>
  requires EigenShape<Derived, T, 2, 1>
  [[nodiscard]] static Vector2 from_eigen(const Eigen::MatrixBase<Derived>& e) {
    return Vector2(e);
  }
  /// The same components as an Eigen 2-vector.
  [[nodiscard]] Eigen::Matrix<T, 2, 1> to_eigen() const {
    return Eigen::Matrix<T, 2, 1>(v_[0], v_[1]);
  }
  /// Component i; precondition i < 2 (HAMILTON_ASSERT; past it, the last component).
  HAMILTON_HOST_DEVICE constexpr T& operator[](std::size_t i) noexcept {
    return v_[detail::checked_index<2>(i, "Vector2 index out of range")];
  }
  /// Component i, read only; precondition i < 2 (HAMILTON_ASSERT; past it, the last component).
  HAMILTON_HOST_DEVICE constexpr const T& operator[](std::size_t i) const noexcept {
    return v_[detail::checked_index<2>(i, "Vector2 index out of range")];
  }
  /// The x component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& x() const noexcept { return v_[0]; }
  /// The y component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& y() const noexcept { return v_[1]; }
  /// Pointer to the storage x, y (read only).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return v_; }
  /// The dot product x1 x2 + y1 y2.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T dot(const Vector2& b) const noexcept {
    return v_[0] * b.v_[0] + v_[1] * b.v_[1];
  }
  /// Component-wise sum.
  HAMILTON_HOST_DEVICE friend constexpr Vector2 operator+(const Vector2& a,
                                                          const Vector2& b) noexcept {
    return {a.v_[0] + b.v_[0], a.v_[1] + b.v_[1]};
  }
  /// Component-wise difference.
  HAMILTON_HOST_DEVICE friend constexpr Vector2 operator-(const Vector2& a,
                                                          const Vector2& b) noexcept {
    return {a.v_[0] - b.v_[0], a.v_[1] - b.v_[1]};
  }
  /// Each component times s (the scalar on the left only).
  HAMILTON_HOST_DEVICE friend constexpr Vector2 operator*(T s, const Vector2& a) noexcept {
    return {s * a.v_[0], s * a.v_[1]};
  }
  /// Exact component-wise equality (so NaN != NaN, and +0 == -0).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Vector2& a,
                                                        const Vector2& b) noexcept {
    return a.v_[0] == b.v_[0] && a.v_[1] == b.v_[1];
  }

 private:
  T v_[2]{};
};

using Vector2d = Vector2<double>;
using Vector2f = Vector2<float>;

}  // namespace hamilton

#endif  // HAMILTON_VECTOR2_HPP
