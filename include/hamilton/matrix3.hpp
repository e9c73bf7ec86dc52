// SPDX-License-Identifier: MIT
// hamilton/matrix3.hpp - Matrix3<T>, a literal 3x3 matrix value type.
//
// The constructor takes the nine entries in reading order (row by row, as a matrix is
// written on paper and as Eigen's comma initialiser takes them); storage is column-major,
// as Eigen's default, so Eigen::Map<Eigen::Matrix<T,3,3>>(m.data()) views it without a
// copy.
#ifndef HAMILTON_MATRIX3_HPP
#define HAMILTON_MATRIX3_HPP

#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/config.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// Eigen expressions that are 3x3 matrices of scalar T.
template <class Derived, class T>
concept EigenMatrix3 = EigenShape<Derived, T, 3, 3>;

/// A 3x3 matrix of T. Invariant: none (a rotation matrix is a Matrix3 that happens to be
/// orthonormal with determinant +1). A default-constructed matrix is zero.
/// Layout: exactly nine T, column-major, aligned as T.
template <Real T>
class Matrix3 {
 public:
  using Scalar = T;  ///< The entry type.

  /// The zero matrix.
  constexpr Matrix3() noexcept = default;
  /// The same matrix in scalar U, each entry converted with static_cast (as Eigen's
  /// cast<U>()); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<U> cast() const noexcept {
    return Matrix3<U>(*this);
  }
  /// From a Matrix3 of another scalar, each entry converted with static_cast (explicit,
  /// as cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Matrix3(const Matrix3<U>& o) noexcept {
    for (std::size_t i = 0; i < 9; ++i) m_[i] = static_cast<T>(o.data()[i]);
  }

  /// Entries in reading order: m00 m01 m02 / m10 m11 m12 / m20 m21 m22.
  HAMILTON_HOST_DEVICE constexpr Matrix3(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21,
                                         T m22) noexcept
      : m_{m00, m10, m20, m01, m11, m21, m02, m12, m22} {}

  /// From any Eigen 3x3 expression of scalar T (implicit).
  template <class Derived>
  requires EigenMatrix3<Derived, T> Matrix3(
      const Eigen::MatrixBase<Derived>& e)  // NOLINT(google-explicit-constructor)
  {
    const auto& m = e.eval();  // an expression is evaluated once, not per coefficient
    for (Eigen::Index c = 0; c < 3; ++c) {
      for (Eigen::Index r = 0; r < 3; ++r) m_[3 * c + r] = m.coeff(r, c);
    }
  }

  /// To an Eigen matrix (implicit).
  operator Eigen::Matrix<T, 3, 3>() const {  // NOLINT(google-explicit-constructor)
    return to_eigen();
  }
  /// From an Eigen 3x3 expression of scalar T (the converting constructor's named form).
  template <class Derived>
  requires EigenShape<Derived, T, 3, 3>
  [[nodiscard]] static Matrix3 from_eigen(const Eigen::MatrixBase<Derived>& e) {
    return Matrix3(e);
  }
  /// The same entries as an Eigen 3x3 matrix.
  [[nodiscard]] Eigen::Matrix<T, 3, 3> to_eigen() const {
    return Eigen::Map<const Eigen::Matrix<T, 3, 3>>(m_);
  }

  /// The zero matrix.
  HAMILTON_HOST_DEVICE static constexpr Matrix3 zero() noexcept { return {}; }
  /// The identity matrix.
  HAMILTON_HOST_DEVICE static constexpr Matrix3 identity() noexcept {
    return {T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)};
  }
  /// The matrix with rows r0, r1, r2.
  HAMILTON_HOST_DEVICE static constexpr Matrix3 from_rows(const Vector3<T>& r0,
                                                          const Vector3<T>& r1,
                                                          const Vector3<T>& r2) noexcept {
    return {r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]};
  }
  /// The matrix with columns c0, c1, c2.
  HAMILTON_HOST_DEVICE static constexpr Matrix3 from_columns(const Vector3<T>& c0,
                                                             const Vector3<T>& c1,
                                                             const Vector3<T>& c2) noexcept {
    return {c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]};
  }

  /// Entry (row, col); precondition row, col < 3 (HAMILTON_ASSERT; past it, row or column
  /// 2).
  HAMILTON_HOST_DEVICE constexpr T& operator()(std::size_t row, std::size_t col) noexcept {
    return m_[3 * detail::checked_index<3>(col, "Matrix3 index out of range") +
              detail::checked_index<3>(row, "Matrix3 index out of range")];
  }
  /// Entry (row, col), read only; precondition row, col < 3 (HAMILTON_ASSERT; past it, row or
  /// column 2).
  HAMILTON_HOST_DEVICE constexpr const T& operator()(std::size_t row,
                                                     std::size_t col) const noexcept {
    return m_[3 * detail::checked_index<3>(col, "Matrix3 index out of range") +
              detail::checked_index<3>(row, "Matrix3 index out of range")];
  }
  /// Row i as a vector; precondition i < 3 (HAMILTON_ASSERT; past it, row 2).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> row(std::size_t i) const noexcept {
    const std::size_t r = detail::checked_index<3>(i, "Matrix3 index out of range");
    return {m_[r], m_[3 + r], m_[6 + r]};
  }
  /// Column j as a vector; precondition j < 3 (HAMILTON_ASSERT; past it, column 2).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> col(std::size_t j) const noexcept {
    const std::size_t c = detail::checked_index<3>(j, "Matrix3 index out of range");
    return {m_[3 * c], m_[3 * c + 1], m_[3 * c + 2]};
  }
  /// Column-major storage.
  HAMILTON_HOST_DEVICE constexpr T* data() noexcept { return m_; }
  /// Column-major storage (read only).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return m_; }

  /// The transpose.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3 transpose() const noexcept {
    Matrix3 t;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) t(c, r) = (*this)(r, c);
    }
    return t;
  }
  /// m00 + m11 + m22.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T trace() const noexcept {
    return m_[0] + m_[4] + m_[8];
  }
  /// The determinant, as the triple product col(0) . (col(1) x col(2)).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T determinant() const noexcept {
    return col(0).dot(col(1).cross(col(2)));
  }

  /// Adds b entry-wise.
  HAMILTON_HOST_DEVICE constexpr Matrix3& operator+=(const Matrix3& b) noexcept {
    for (std::size_t i = 0; i < 9; ++i) m_[i] += b.m_[i];
    return *this;
  }
  /// Subtracts b entry-wise.
  HAMILTON_HOST_DEVICE constexpr Matrix3& operator-=(const Matrix3& b) noexcept {
    for (std::size_t i = 0; i < 9; ++i) m_[i] -= b.m_[i];
    return *this;
  }
  /// Multiplies each entry by s.
  HAMILTON_HOST_DEVICE constexpr Matrix3& operator*=(T s) noexcept {
    for (T& c : m_) c *= s;
    return *this;
  }

  /// Entry-wise sum.
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator+(Matrix3 a, const Matrix3& b) noexcept {
    return a += b;
  }
  /// Entry-wise difference.
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator-(Matrix3 a, const Matrix3& b) noexcept {
    return a -= b;
  }
  /// The negated matrix (each entry times -1).
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator-(Matrix3 a) noexcept { return a *= T(-1); }
  /// Each entry times s.
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator*(Matrix3 a, T s) noexcept {
    return a *= s;
  }
  /// Each entry times s.
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator*(T s, Matrix3 a) noexcept {
    return a *= s;
  }

  /// Matrix product: 27 multiplications and 18 additions.
  HAMILTON_HOST_DEVICE friend constexpr Matrix3 operator*(const Matrix3& a,
                                                          const Matrix3& b) noexcept {
    Matrix3 p;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t r = 0; r < 3; ++r) {
        p(r, c) = a(r, 0) * b(0, c) + a(r, 1) * b(1, c) + a(r, 2) * b(2, c);
      }
    }
    return p;
  }
  /// Matrix times column vector: 9 multiplications and 6 additions.
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const Matrix3& a,
                                                             const Vector3<T>& v) noexcept {
    return {a(0, 0) * v[0] + a(0, 1) * v[1] + a(0, 2) * v[2],
            a(1, 0) * v[0] + a(1, 1) * v[1] + a(1, 2) * v[2],
            a(2, 0) * v[0] + a(2, 1) * v[1] + a(2, 2) * v[2]};
  }
  /// Times an Eigen matrix expression of three rows and scalar T (a `Matrix3X`, a
  /// `Matrix3Xd` block, a 3-vector, ...): Eigen's product, evaluated, as an Eigen matrix.
  template <class Derived>
  requires(Derived::RowsAtCompileTime == 3 &&
           std::is_same_v<typename Derived::Scalar, T>) friend auto
  operator*(const Matrix3& a, const Eigen::MatrixBase<Derived>& b) {
    return (a.to_eigen() * b.derived()).eval();
  }
  /// Exact entry-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Matrix3& a,
                                                        const Matrix3& b) noexcept {
    for (std::size_t i = 0; i < 9; ++i) {
      if (!(a.m_[i] == b.m_[i])) return false;
    }
    return true;
  }

 private:
  T m_[9]{};
};

namespace detail {

// The largest |m(i, j)|; NaN if any entry is NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr T max_abs_entry(const Matrix3<T>& m) noexcept {
  return max_abs<9>(m.data());
}

// 3 sqrt(eps) of the floating type under T, a constant: where |M|_F^2 is this close to 3 the
// matrix is a rotation to within about sqrt(eps), and sqrt(|M|_F^2 / 3) is replaced by its
// Taylor polynomial (UnitQuaternion::from_matrix).
template <class T>
inline constexpr math::RealOf<T> unit_scale_band =
    math::RealOf<T>(3) * math::sqrt(math::constants<math::RealOf<T>>::epsilon());

// |M|_F^2, column by column.
template <class T>
HAMILTON_HOST_DEVICE constexpr T squared_frobenius(const Matrix3<T>& m) noexcept {
  T s = T(0);
  for (std::size_t c = 0; c < 3; ++c) s += m.col(c).squared_norm();
  return s;
}

}  // namespace detail

/// Matrix3(e) of an Eigen 3x3 expression e is a Matrix3 of e's scalar.
template <class Derived>
requires EigenFixed<Derived, 3, 3> Matrix3(const Eigen::MatrixBase<Derived>&)
->Matrix3<typename Derived::Scalar>;

using Matrix3f = Matrix3<float>;
using Matrix3d = Matrix3<double>;
using Matrix3ld = Matrix3<long double>;

}  // namespace hamilton

#endif  // HAMILTON_MATRIX3_HPP
