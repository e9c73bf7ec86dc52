// SPDX-License-Identifier: MIT
// hamilton/checked.hpp - factories that report instead of repair, for rotations read from
// outside (files, messages, other libraries).
//
// UnitQuaternion::from_xyzw and from_matrix are total: every input gives a defined
// rotation (the zero quaternion the identity, any norm normalised, a reflection the
// rotation of -M; docs/degenerate-input.md). The checked_from_* functions below compute
// the same result and also say whether the input was a rotation to within a tolerance,
// and if not, why (InputError). std::expected would be the standard shape, but it is
// C++23; Checked<V> keeps the repaired value beside the reason, so a caller may still use
// it (or log it) after a failed check.
#ifndef HAMILTON_CHECKED_HPP
#define HAMILTON_CHECKED_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/config.hpp"
#include "hamilton/detail/eigen_shape.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton {

/// Why a checked factory found its input not to be a rotation. The checks run in the order
/// listed, and the first that fails is reported.
enum class InputError : int {
  /// The input is a rotation to within the tolerance.
  none,
  /// The tolerance itself is NaN or negative, so nothing could pass; the input was not
  /// examined. (+inf is a valid tolerance: it accepts every finite input.)
  bad_tolerance,
  /// A component or entry is NaN or infinite.
  not_finite,
  /// A quaternion whose norm is not within the tolerance of 1 (the zero quaternion, for
  /// every tolerance below 1).
  not_unit,
  /// A matrix M with max |(M^T M - I)_ij| above the tolerance: a column's squared length
  /// is not within the tolerance of 1, or two columns are not perpendicular to within it.
  not_orthonormal,
  /// A matrix that passed the other checks but whose determinant is not positive: an
  /// orthonormal one has det -1 (a reflection, an improper rotation). With an infinite
  /// tolerance a singular matrix ends here too.
  not_proper,
};

/// The result of a checked factory: the value and whether the input passed. The value is
/// always the one the unchecked factory gives for the same input (defined for every input;
/// see docs/degenerate-input.md), so a caller may still use it after a failed check.
template <class V>
struct Checked {
  V value;           ///< The result of the unchecked factory: normalised, repaired.
  InputError error;  ///< InputError::none when the input is a rotation to within the tolerance.

  /// True when the input passed every check (error == InputError::none).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr bool ok() const noexcept {
    return error == InputError::none;
  }
  /// ok(): `if (auto r = checked_from_xyzw(x, y, z, w)) use(r.value);`.
  HAMILTON_HOST_DEVICE constexpr explicit operator bool() const noexcept { return ok(); }
};

/// The default tolerance of the checked factories, 1e-5 for every scalar type (an absolute
/// bound on | |q| - 1 | and on max |(M^T M - I)_ij|). Data from outside are unit only to the
/// precision they were stored with: a rotation normalised in float is off by up to a few
/// float epsilons (about 3e-7), one printed with six significant digits by up to about
/// 1e-6 (each component within 5e-7, |q| - 1 within sum |q_i| 5e-7 <= 1e-6). 1e-5 accepts
/// both with a margin of ten, and is still five orders of magnitude below what a corrupt
/// value shows (an all-zero message is off by 1, a half-written one by about 0.3 or more).
/// Data computed in double and kept in double can be checked far tighter: pass the bound
/// your pipeline guarantees, e.g. 1e-12.
template <class T>
inline constexpr math::RealOf<T> default_input_tolerance = math::RealOf<T>(1e-5);

namespace detail {

template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_finite_value(const T& x) noexcept {
  return !math::detail::is_nan(x) && !math::detail::is_inf(x);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_bad_tolerance(const T& tolerance) noexcept {
  return math::detail::is_nan(tolerance) || tolerance < T(0);
}

// The checks of a quaternion read as w + xi + yj + zk; value is its from_wxyz.
template <class T>
HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> check_quaternion(
    const Quaternion<T>& q, const T& tolerance) noexcept {
  const UnitQuaternion<T> value(q);
  if (is_bad_tolerance(tolerance)) return {value, InputError::bad_tolerance};
  for (std::size_t i = 0; i < 4; ++i) {
    if (!is_finite_value(q.data()[i])) return {value, InputError::not_finite};
  }
  // norm() neither overflows nor underflows (docs/degenerate-input.md, B7 and B8), so a huge
  // or tiny finite quaternion is measured, and rejected, correctly.
  if (!(math::abs(q.norm() - T(1)) <= tolerance)) return {value, InputError::not_unit};
  return {value, InputError::none};
}

// max |(A^T A - c I)_ij| for a matrix A whose entries are at most 2 in magnitude (no
// product overflows).
template <class T>
HAMILTON_HOST_DEVICE constexpr T gram_deviation(const Matrix3<T>& a, const T& c) noexcept {
  T worst = T(0);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i; j < 3; ++j) {
      const T d = math::abs(a.col(i).dot(a.col(j)) - (i == j ? c : T(0)));
      if (worst < d) worst = d;
    }
  }
  return worst;
}

}  // namespace detail

/// The rotation x i + y j + z k + w (components listed scalar last, as ROS messages, Eigen's
/// storage and SciPy's as_quat order them), checked: InputError::none when every component
/// is finite and | |q| - 1 | <= tolerance. The value is UnitQuaternion::from_xyzw(x, y, z,
/// w) in every case (the zero quaternion gives the identity, NaN all NaN). The scalar is
/// deduced from the components (`checked_from_xyzw<double>(0, 0, 0, 1)` for plain
/// numbers); the tolerance never takes part in the deduction.
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> checked_from_xyzw(
    T x, T y, T z, T w,
    std::type_identity_t<T> tolerance = T(default_input_tolerance<T>)) noexcept {
  return detail::check_quaternion(Quaternion<T>{w, x, y, z}, tolerance);
}

/// checked_from_xyzw of four components in a span, scalar last (T is given, or deduced
/// from a `std::span<const T, 4>`).
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> checked_from_xyzw(
    std::span<const T, 4> xyzw,
    std::type_identity_t<T> tolerance = T(default_input_tolerance<T>)) noexcept {
  return checked_from_xyzw(xyzw[0], xyzw[1], xyzw[2], xyzw[3], tolerance);
}

/// The rotation w + x i + y j + z k (scalar first), checked as checked_from_xyzw; the value
/// is UnitQuaternion::from_wxyz(w, x, y, z).
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> checked_from_wxyz(
    T w, T x, T y, T z,
    std::type_identity_t<T> tolerance = T(default_input_tolerance<T>)) noexcept {
  return detail::check_quaternion(Quaternion<T>{w, x, y, z}, tolerance);
}

/// checked_from_wxyz of four components in a span, scalar first.
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> checked_from_wxyz(
    std::span<const T, 4> wxyz,
    std::type_identity_t<T> tolerance = T(default_input_tolerance<T>)) noexcept {
  return checked_from_wxyz(wxyz[0], wxyz[1], wxyz[2], wxyz[3], tolerance);
}

/// The rotation of a rotation matrix, checked: InputError::none when every entry is finite,
/// max |(M^T M - I)_ij| <= tolerance (the largest entry, not the Frobenius norm: each
/// column's squared length within the tolerance of 1, each pair of columns' dot product
/// within it of 0), and det M > 0 (else not_proper; checked last, so a reflection that is not
/// orthonormal either is not_orthonormal). The value is
/// UnitQuaternion::from_matrix(M) in every case (a reflection gives the rotation of -M).
/// Huge entries are measured without overflow (M is scaled by its largest entry first).
template <Real T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Checked<UnitQuaternion<T>> checked_from_matrix(
    const Matrix3<T>& m,
    std::type_identity_t<T> tolerance = T(default_input_tolerance<T>)) noexcept {
  const UnitQuaternion<T> value = UnitQuaternion<T>::from_matrix(m);
  if (detail::is_bad_tolerance(tolerance)) return {value, InputError::bad_tolerance};
  const T big = detail::max_abs_entry(m);  // NaN when an entry is NaN
  if (!detail::is_finite_value(big)) return {value, InputError::not_finite};
  // Entries of an orthonormal matrix are at most 1. Beyond 2, M^T M might overflow, so it
  // is formed from A = M / big instead: M^T M - I = big^2 (A^T A - I / big^2), compared
  // with tolerance / big^2 (which rounds to zero rather than overflowing).
  const bool scaled = big > T(2);
  Matrix3<T> a = m;
  if (scaled) {
    for (std::size_t i = 0; i < 9; ++i) a.data()[i] /= big;  // exact for big's own entries
  }
  const T c = scaled ? T(1) / big / big : T(1);
  const T limit = scaled ? tolerance / big / big : tolerance;
  if (!(detail::gram_deviation(a, c) <= limit)) return {value, InputError::not_orthonormal};
  if (!(a.determinant() > T(0))) return {value, InputError::not_proper};  // the sign of det M
  return {value, InputError::none};
}

/// checked_from_matrix of an Eigen 3x3 expression (a matrix, Map, block or product; the
/// scalar is deduced from it, and an expression is evaluated once). Not constexpr.
template <class Derived>
requires EigenShape<Derived, typename Derived::Scalar, 3, 3> && Real<typename Derived::Scalar>
[[nodiscard]] Checked<UnitQuaternion<typename Derived::Scalar>> checked_from_matrix(
    const Eigen::MatrixBase<Derived>& m,
    std::type_identity_t<typename Derived::Scalar> tolerance =
        typename Derived::Scalar(default_input_tolerance<typename Derived::Scalar>)) noexcept {
  return checked_from_matrix(Matrix3<typename Derived::Scalar>(m), tolerance);
}

/// checked_from_wxyz of an Eigen quaternion (or a Map of one over a message buffer): the
/// value is UnitQuaternion(q), normalised. Not constexpr.
template <class Derived>
requires Real<typename Derived::Scalar>
[[nodiscard]] Checked<UnitQuaternion<typename Derived::Scalar>> checked_from_eigen(
    const Eigen::QuaternionBase<Derived>& q,
    std::type_identity_t<typename Derived::Scalar> tolerance =
        typename Derived::Scalar(default_input_tolerance<typename Derived::Scalar>)) noexcept {
  return checked_from_wxyz(q.w(), q.x(), q.y(), q.z(), tolerance);
}

}  // namespace hamilton

#endif  // HAMILTON_CHECKED_HPP
