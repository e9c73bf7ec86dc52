// SPDX-License-Identifier: MIT
// hamilton/matrix.hpp - Matrix<T, R, C>, the one literal fixed-size matrix type, and its
// aliases Matrix2, Matrix3, Matrix4 (rotations and homogeneous transforms), Matrix6 and
// Matrix3x6 (the SE(3) Jacobians and adjoints).
//
// Every matrix is stored column-major, as Eigen's default, so
// Eigen::Map<Eigen::Matrix<T, R, C>>(m.data()) views any of them without a copy. The 2x2 and
// 3x3 constructors take the entries in reading order (row by row, as a matrix is written on
// paper and as Eigen's comma initialiser takes them).
#ifndef HAMILTON_MATRIX_HPP
#define HAMILTON_MATRIX_HPP

#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/config.hpp"
#include "hamilton/detail/eigen_shape.hpp"
#include "hamilton/detail/norm.hpp"
#include "hamilton/math.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector2.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// Eigen expressions that are 3x3 matrices of scalar T.
template <class Derived, class T>
concept EigenMatrix3 = EigenShape<Derived, T, 3, 3>;

/// An R x C matrix of T. Invariant: none (a rotation matrix is a Matrix3 that happens to be
/// orthonormal with determinant +1). A default-constructed matrix is zero.
/// Layout: exactly R C scalars T, column-major, aligned as T (trivially copyable, standard
/// layout), so data() can be handed to Eigen::Map<Eigen::Matrix<T, R, C>>.
template <Real T, std::size_t R, std::size_t C>
class Matrix {
  static_assert(R > 0 && C > 0, "a matrix has at least one row and one column");

 public:
  using Scalar = T;                                    ///< The entry type.
  using EigenType = Eigen::Matrix<T, int(R), int(C)>;  ///< The Eigen matrix of this shape.
  static constexpr std::size_t rows = R;               ///< The number of rows.
  static constexpr std::size_t cols = C;               ///< The number of columns.

  /// The zero matrix.
  constexpr Matrix() noexcept = default;
  // The members for some shapes only are templates on the shape (defaulted to this one),
  // so that an explicit instantiation of another shape does not instantiate them.

  /// Entries in reading order: m00 m01 / m10 m11 (2x2 only).
  template <std::size_t R_ = R, std::size_t C_ = C>
  requires(R_ == R && C_ == C && R == 2 && C == 2) HAMILTON_HOST_DEVICE
      constexpr Matrix(T m00, T m01, T m10, T m11) noexcept
      : m_{m00, m10, m01, m11} {}
  /// Entries in reading order: m00 m01 m02 / m10 m11 m12 / m20 m21 m22 (3x3 only).
  template <std::size_t R_ = R, std::size_t C_ = C>
  requires(R_ == R && C_ == C && R == 3 && C == 3) HAMILTON_HOST_DEVICE
      constexpr Matrix(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21, T m22) noexcept
      : m_{m00, m10, m20, m01, m11, m21, m02, m12, m22} {}

  /// The same matrix in scalar U, each entry converted with static_cast (as Eigen's
  /// cast<U>()); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix<U, R, C> cast() const noexcept {
    return Matrix<U, R, C>(*this);
  }
  /// From a matrix of another scalar, each entry converted with static_cast (explicit, as
  /// cast<T>()).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Matrix(const Matrix<U, R, C>& o) noexcept {
    for (std::size_t i = 0; i < R * C; ++i) m_[i] = static_cast<T>(o.data()[i]);
  }

  /// From any Eigen R x C expression of scalar T (implicit, so Eigen matrices can be passed
  /// wherever a Matrix is taken; an expression is evaluated once).
  template <class Derived>
  requires EigenShape<Derived, T, int(R), int(C)> Matrix(
      const Eigen::MatrixBase<Derived>& e)  // NOLINT(google-explicit-constructor)
  {
    const auto& m = e.eval();
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t r = 0; r < R; ++r) {
        m_[R * c + r] = m.coeff(Eigen::Index(r), Eigen::Index(c));
      }
    }
  }
  /// To an Eigen matrix (implicit).
  operator EigenType() const {  // NOLINT(google-explicit-constructor)
    return to_eigen();
  }
  /// From an Eigen R x C expression of scalar T (the converting constructor's named form).
  template <class Derived>
  requires EigenShape<Derived, T, int(R), int(C)>
  [[nodiscard]] static Matrix from_eigen(const Eigen::MatrixBase<Derived>& e) { return Matrix(e); }
  /// The same entries as an Eigen matrix.
  [[nodiscard]] EigenType to_eigen() const { return Eigen::Map<const EigenType>(m_); }

  /// The zero matrix.
  HAMILTON_HOST_DEVICE static constexpr Matrix zero() noexcept { return {}; }
  /// The identity (square matrices only).
  template <std::size_t R_ = R>
  requires(R_ == R && R == C) HAMILTON_HOST_DEVICE static constexpr Matrix identity() noexcept {
    Matrix m;
    for (std::size_t i = 0; i < R; ++i) m.m_[R * i + i] = T(1);
    return m;
  }
  /// The matrix with rows r0, r1, r2 (3x3 only).
  template <std::size_t R_ = R>
  requires(R_ == R && R == 3 && C == 3) HAMILTON_HOST_DEVICE static constexpr Matrix
      from_rows(const Vector3<T>& r0, const Vector3<T>& r1, const Vector3<T>& r2) noexcept {
    return {r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]};
  }
  /// The matrix with columns c0, c1, c2 (3x3 only).
  template <std::size_t R_ = R>
  requires(R_ == R && R == 3 && C == 3) HAMILTON_HOST_DEVICE static constexpr Matrix
      from_columns(const Vector3<T>& c0, const Vector3<T>& c1, const Vector3<T>& c2) noexcept {
    return {c0[0], c1[0], c2[0], c0[1], c1[1], c2[1], c0[2], c1[2], c2[2]};
  }

  /// Entry (row, col); precondition row < R, col < C (HAMILTON_ASSERT; past it, the last row
  /// or column).
  HAMILTON_HOST_DEVICE constexpr T& operator()(std::size_t row, std::size_t col) noexcept {
    return m_[R * detail::checked_index<C>(col, "Matrix column index out of range") +
              detail::checked_index<R>(row, "Matrix row index out of range")];
  }
  /// Entry (row, col), read only; precondition row < R, col < C (HAMILTON_ASSERT; past it,
  /// the last row or column).
  HAMILTON_HOST_DEVICE constexpr const T& operator()(std::size_t row,
                                                     std::size_t col) const noexcept {
    return m_[R * detail::checked_index<C>(col, "Matrix column index out of range") +
              detail::checked_index<R>(row, "Matrix row index out of range")];
  }
  /// Row i as a vector (three columns only); precondition i < R (HAMILTON_ASSERT; past it,
  /// the last row).
  template <std::size_t C_ = C>
  requires(C_ == C && C == 3) [[nodiscard]] HAMILTON_HOST_DEVICE
      constexpr Vector3<T> row(std::size_t i) const noexcept {
    const std::size_t r = detail::checked_index<R>(i, "Matrix row index out of range");
    return {m_[r], m_[R + r], m_[2 * R + r]};
  }
  /// Column j as a vector (three rows only); precondition j < C (HAMILTON_ASSERT; past it,
  /// the last column).
  template <std::size_t R_ = R>
  requires(R_ == R && R == 3) [[nodiscard]] HAMILTON_HOST_DEVICE
      constexpr Vector3<T> col(std::size_t j) const noexcept {
    const std::size_t c = detail::checked_index<C>(j, "Matrix column index out of range");
    return {m_[3 * c], m_[3 * c + 1], m_[3 * c + 2]};
  }
  /// Column-major storage.
  HAMILTON_HOST_DEVICE constexpr T* data() noexcept { return m_; }
  /// Column-major storage (read only).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return m_; }

  /// The BR x BC block (3 x 3 unless given) whose top-left entry is (r0, c0); precondition
  /// r0 + BR <= R, c0 + BC <= C (each index checked as by operator()).
  template <std::size_t BR = 3, std::size_t BC = BR>
  requires(BR <= R && BC <= C) [[nodiscard]] HAMILTON_HOST_DEVICE
      constexpr Matrix<T, BR, BC> block(std::size_t r0, std::size_t c0) const noexcept {
    Matrix<T, BR, BC> b;
    for (std::size_t j = 0; j < BC; ++j) {
      for (std::size_t i = 0; i < BR; ++i) b(i, j) = (*this)(r0 + i, c0 + j);
    }
    return b;
  }
  /// Sets the block of b's shape whose top-left entry is (r0, c0); precondition as block().
  template <std::size_t BR, std::size_t BC>
  requires(BR <= R && BC <= C) HAMILTON_HOST_DEVICE
      constexpr void set_block(std::size_t r0, std::size_t c0,
                               const Matrix<T, BR, BC>& b) noexcept {
    for (std::size_t j = 0; j < BC; ++j) {
      for (std::size_t i = 0; i < BR; ++i) (*this)(r0 + i, c0 + j) = b(i, j);
    }
  }

  /// The transpose.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix<T, C, R> transpose() const noexcept {
    Matrix<T, C, R> t;
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t r = 0; r < R; ++r) t(c, r) = m_[R * c + r];
    }
    return t;
  }
  /// The sum of the diagonal entries (square matrices only).
  template <std::size_t R_ = R>
  requires(R_ == R && R == C) [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T
      trace() const noexcept {
    T s = m_[0];
    for (std::size_t i = 1; i < R; ++i) s += m_[R * i + i];
    return s;
  }
  /// The determinant (2x2: m00 m11 - m01 m10; 3x3: the triple product
  /// col(0) . (col(1) x col(2))).
  template <std::size_t R_ = R>
  requires(R_ == R && R == C && (R == 2 || R == 3)) [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T
      determinant() const noexcept {
    if constexpr (R == 2) {
      return m_[0] * m_[3] - m_[2] * m_[1];
    } else {
      return col(0).dot(col(1).cross(col(2)));
    }
  }

  /// Adds b entry-wise.
  HAMILTON_HOST_DEVICE constexpr Matrix& operator+=(const Matrix& b) noexcept {
    for (std::size_t i = 0; i < R * C; ++i) m_[i] += b.m_[i];
    return *this;
  }
  /// Subtracts b entry-wise.
  HAMILTON_HOST_DEVICE constexpr Matrix& operator-=(const Matrix& b) noexcept {
    for (std::size_t i = 0; i < R * C; ++i) m_[i] -= b.m_[i];
    return *this;
  }
  /// Multiplies each entry by s.
  HAMILTON_HOST_DEVICE constexpr Matrix& operator*=(T s) noexcept {
    for (T& c : m_) c *= s;
    return *this;
  }

  /// Entry-wise sum.
  HAMILTON_HOST_DEVICE friend constexpr Matrix operator+(Matrix a, const Matrix& b) noexcept {
    return a += b;
  }
  /// Entry-wise difference.
  HAMILTON_HOST_DEVICE friend constexpr Matrix operator-(Matrix a, const Matrix& b) noexcept {
    return a -= b;
  }
  /// The negated matrix (each entry negated).
  HAMILTON_HOST_DEVICE friend constexpr Matrix operator-(Matrix a) noexcept {
    for (T& c : a.m_) c = -c;
    return a;
  }
  /// Each entry times s.
  HAMILTON_HOST_DEVICE friend constexpr Matrix operator*(Matrix a, T s) noexcept { return a *= s; }
  /// Each entry times s.
  HAMILTON_HOST_DEVICE friend constexpr Matrix operator*(T s, Matrix a) noexcept { return a *= s; }

  /// Matrix product; each entry is a(r, 0) b(0, c) + a(r, 1) b(1, c) + ..., summed left to
  /// right (a 3x3 product: 27 multiplications and 18 additions).
  template <std::size_t K>
  HAMILTON_HOST_DEVICE friend constexpr Matrix<T, R, K> operator*(
      const Matrix& a, const Matrix<T, C, K>& b) noexcept {
    Matrix<T, R, K> p;
    for (std::size_t k = 0; k < K; ++k) {
      for (std::size_t r = 0; r < R; ++r) {
        T s = a.m_[r] * b(0, k);
        for (std::size_t c = 1; c < C; ++c) s += a.m_[R * c + r] * b(c, k);
        p(r, k) = s;
      }
    }
    return p;
  }
  /// Times an Eigen matrix expression of C rows and scalar T (a `Matrix3X` for a Matrix3, a
  /// 6-vector for a Matrix6, a block, ...): Eigen's product, evaluated, as an Eigen matrix.
  template <class Derived>
  requires(Derived::RowsAtCompileTime == int(C) &&
           std::is_same_v<typename Derived::Scalar, T>) friend auto
  operator*(const Matrix& a, const Eigen::MatrixBase<Derived>& b) {
    return (a.to_eigen() * b.derived()).eval();
  }
  /// Exact entry-wise equality (so NaN != NaN, and +0 == -0).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Matrix& a, const Matrix& b) noexcept {
    for (std::size_t i = 0; i < R * C; ++i) {
      if (!(a.m_[i] == b.m_[i])) return false;
    }
    return true;
  }

 private:
  template <Real, std::size_t, std::size_t>
  friend class Matrix;
  T m_[R * C]{};
};

/// Matrix times column vector (3x3): 9 multiplications and 6 additions.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> operator*(const Matrix<T, 3, 3>& a,
                                                    const Vector3<T>& v) noexcept {
  return {a(0, 0) * v[0] + a(0, 1) * v[1] + a(0, 2) * v[2],
          a(1, 0) * v[0] + a(1, 1) * v[1] + a(1, 2) * v[2],
          a(2, 0) * v[0] + a(2, 1) * v[1] + a(2, 2) * v[2]};
}
/// Matrix times column vector (2x2): 4 multiplications and 2 additions.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector2<T> operator*(const Matrix<T, 2, 2>& a,
                                                    const Vector2<T>& v) noexcept {
  return {a(0, 0) * v[0] + a(0, 1) * v[1], a(1, 0) * v[0] + a(1, 1) * v[1]};
}

/// 2x2: the matrix of a Rotation2D.
template <class T>
using Matrix2 = Matrix<T, 2, 2>;
/// 3x3: rotation matrices, Jacobians of SO(3).
template <class T>
using Matrix3 = Matrix<T, 3, 3>;
/// 4x4: homogeneous transforms.
template <class T>
using Matrix4 = Matrix<T, 4, 4>;
/// 6x6: the Jacobians and adjoints of SE(3) on twists.
template <class T>
using Matrix6 = Matrix<T, 6, 6>;
/// 3x6: the Jacobian of a point with respect to a pose.
template <class T>
using Matrix3x6 = Matrix<T, 3, 6>;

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

using Matrix2f = Matrix2<float>;
using Matrix2d = Matrix2<double>;
using Matrix3f = Matrix3<float>;
using Matrix3d = Matrix3<double>;
using Matrix3ld = Matrix3<long double>;
using Matrix4f = Matrix4<float>;
using Matrix4d = Matrix4<double>;

}  // namespace hamilton

#endif  // HAMILTON_MATRIX_HPP
