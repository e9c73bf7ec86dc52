// SPDX-License-Identifier: MIT
// hamilton/vector2.hpp - Vector2<T> and Matrix2<T>, literal 2-D value types for
// Rotation2D, converting to and from Eigen's fixed-size 2-vectors and 2x2 matrices.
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

/// A 2x2 matrix of T; zero by default; entries in reading order, stored column-major.
template <Real T>
class Matrix2 {
 public:
  using Scalar = T;  ///< The entry type.
  constexpr Matrix2() noexcept = default;
  /// The same matrix in scalar U, each entry converted with static_cast (as Eigen's
  /// cast<U>()); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix2<U> cast() const noexcept {
    return Matrix2<U>(*this);
  }
  /// From a Matrix2 of another scalar, each entry converted with static_cast (explicit,
  /// as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Matrix2(const Matrix2<U>& o) noexcept {
    for (std::size_t i = 0; i < 4; ++i) m_[i] = static_cast<T>(o.data()[i]);
  }
  /// Entries in reading order: m00 m01 / m10 m11.
  HAMILTON_HOST_DEVICE constexpr Matrix2(T m00, T m01, T m10, T m11) noexcept
      : m_{m00, m10, m01, m11} {}
  /// From any Eigen 2x2 expression of scalar T (implicit; evaluated once).
  template <class Derived>
  requires EigenShape<Derived, T, 2, 2> Matrix2(
      const Eigen::MatrixBase<Derived>& e)  // NOLINT(google-explicit-constructor)
  {
    const auto& m = e.eval();
    m_[0] = m.coeff(0, 0);
    m_[1] = m.coeff(1, 0);
    m_[2] = m.coeff(0, 1);
    m_[3] = m.coeff(1, 1);
  }
  /// To an Eigen 2x2 matrix (implicit).
  operator Eigen::Matrix<T, 2, 2>() const {  // NOLINT(google-explicit-constructor)
    return to_eigen();
  }
  /// From an Eigen 2x2 expression of scalar T (the converting constructor's named form).
  template <class Derived>
  requires EigenShape<Derived, T, 2, 2>
  [[nodiscard]] static Matrix2 from_eigen(const Eigen::MatrixBase<Derived>& e) {
    return Matrix2(e);
  }
  /// The same entries as an Eigen 2x2 matrix.
  [[nodiscard]] Eigen::Matrix<T, 2, 2> to_eigen() const {
    return Eigen::Map<const Eigen::Matrix<T, 2, 2>>(m_);
  }
  /// Entry (r, c); precondition r, c < 2 (HAMILTON_ASSERT; past it, row or column 1).
  HAMILTON_HOST_DEVICE constexpr T& operator()(std::size_t r, std::size_t c) noexcept {
    return m_[2 * detail::checked_index<2>(c, "Matrix2 index out of range") +
              detail::checked_index<2>(r, "Matrix2 index out of range")];
  }
  /// Entry (r, c), read only; precondition r, c < 2 (HAMILTON_ASSERT; past it, row or
  /// column 1).
  HAMILTON_HOST_DEVICE constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept {
    return m_[2 * detail::checked_index<2>(c, "Matrix2 index out of range") +
              detail::checked_index<2>(r, "Matrix2 index out of range")];
  }
  /// Pointer to the column-major storage m00, m10, m01, m11 (read only).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return m_; }
  /// Matrix product: 8 multiplications and 4 additions.
  HAMILTON_HOST_DEVICE friend constexpr Matrix2 operator*(const Matrix2& a,
                                                          const Matrix2& b) noexcept {
    return {a(0, 0) * b(0, 0) + a(0, 1) * b(1, 0), a(0, 0) * b(0, 1) + a(0, 1) * b(1, 1),
            a(1, 0) * b(0, 0) + a(1, 1) * b(1, 0), a(1, 0) * b(0, 1) + a(1, 1) * b(1, 1)};
  }
  /// Matrix times column vector: 4 multiplications and 2 additions.
  HAMILTON_HOST_DEVICE friend constexpr Vector2<T> operator*(const Matrix2& a,
                                                             const Vector2<T>& v) noexcept {
    return {a(0, 0) * v[0] + a(0, 1) * v[1], a(1, 0) * v[0] + a(1, 1) * v[1]};
  }
  /// Exact entry-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Matrix2& a,
                                                        const Matrix2& b) noexcept {
    return a.m_[0] == b.m_[0] && a.m_[1] == b.m_[1] && a.m_[2] == b.m_[2] && a.m_[3] == b.m_[3];
  }

 private:
  T m_[4]{};
};

using Vector2d = Vector2<double>;
using Vector2f = Vector2<float>;
using Matrix2d = Matrix2<double>;
using Matrix2f = Matrix2<float>;

}  // namespace hamilton

#endif  // HAMILTON_VECTOR2_HPP
