// SPDX-License-Identifier: MIT
// hamilton/transform2d.hpp - Transform2D<T>, a rigid motion of the plane p -> R p + t (its
// homogeneous form is a Matrix3<T>, matrix.hpp), the element of SE(2) (se2.hpp).
#ifndef HAMILTON_TRANSFORM2D_HPP
#define HAMILTON_TRANSFORM2D_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Geometry>

#include "hamilton/matrix.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector2.hpp"

namespace hamilton {

/// A rigid motion of the plane: p -> R p + t, R a rotation (Rotation2D), t a translation.
/// Default: the identity. (a * b) applies b first. Layout: the rotation (two T, real part
/// first), then the translation (two T), as Sophus' SE2 stores them.
template <Real T>
class Transform2D {
 public:
  using Scalar = T;  ///< The scalar type.

  constexpr Transform2D() noexcept = default;
  /// The same motion in scalar U: the rotation as Rotation2D::cast (normalised again in U),
  /// the translation converted with static_cast; cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D<U> cast() const noexcept {
    return Transform2D<U>(*this);
  }
  /// From a motion of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Transform2D(const Transform2D<U>& o) noexcept
      : r_(o.rotation()), t_(o.translation()) {}
  /// p -> rotation p + translation.
  HAMILTON_HOST_DEVICE constexpr Transform2D(const Rotation2D<T>& rotation,
                                             const Vector2<T>& translation) noexcept
      : r_(rotation), t_(translation) {}
  /// The identity motion: no rotation, zero translation.
  HAMILTON_HOST_DEVICE static constexpr Transform2D identity() noexcept { return {}; }

  /// From a homogeneous matrix [R t; 0 1]: R through Rotation2D::from_matrix (so a block
  /// that is not quite orthonormal gives the nearest rotation), t from the last column. The
  /// bottom row is not read.
  HAMILTON_HOST_DEVICE static constexpr Transform2D from_matrix(const Matrix3<T>& m) noexcept {
    const Matrix2<T> r{m(0, 0), m(0, 1), m(1, 0), m(1, 1)};
    return {Rotation2D<T>::from_matrix(r), Vector2<T>{m(0, 2), m(1, 2)}};
  }
  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 4;
  /// From four values (re, im, tx, ty): the rotation as Rotation2D::from_storage (wrapped as
  /// it is, not normalised), then the translation; Sophus' SE2 layout.
  HAMILTON_HOST_DEVICE static constexpr Transform2D from_storage(const T* s) noexcept {
    return {Rotation2D<T>::from_storage(s), Vector2<T>{s[2], s[3]}};
  }
  /// Writes (re, im, tx, ty) to s[0..3], the layout from_storage() reads.
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* s) const noexcept {
    r_.to_storage(s);
    s[2] = t_[0];
    s[3] = t_[1];
  }
  /// From an Eigen 2-D isometry (its linear part through Rotation2D::from_matrix).
  explicit Transform2D(const Eigen::Transform<T, 2, Eigen::Isometry>& iso)
      : Transform2D(Rotation2D<T>::from_matrix(Matrix2<T>(iso.linear())),
                    Vector2<T>(iso.translation())) {}
  /// From an Eigen 2-D isometry, as the explicit constructor.
  [[nodiscard]] static Transform2D from_eigen(const Eigen::Transform<T, 2, Eigen::Isometry>& iso) {
    return Transform2D(iso);
  }
  /// To an Eigen 2-D isometry: linear part the rotation's to_matrix(), the same translation.
  [[nodiscard]] Eigen::Transform<T, 2, Eigen::Isometry> to_eigen() const {
    Eigen::Transform<T, 2, Eigen::Isometry> iso =
        Eigen::Transform<T, 2, Eigen::Isometry>::Identity();
    iso.linear() = r_.to_matrix().to_eigen();
    iso.translation() = t_.to_eigen();
    return iso;
  }

  /// The rotation R.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Rotation2D<T>& rotation() const noexcept {
    return r_;
  }
  /// The translation t.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Vector2<T>& translation() const noexcept {
    return t_;
  }

  /// R d: directions (differences of points) are not translated.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector2<T> apply_to_direction(
      const Vector2<T>& d) const noexcept {
    return r_.rotate(d);
  }
  /// The inverse motion p -> R^-1 (p - t), that is (R^-1, -R^-1 t).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform2D inverse() const noexcept {
    const Rotation2D<T> ri = r_.inverse();
    const Vector2<T> u = ri.rotate(t_);
    return {ri, Vector2<T>{-u[0], -u[1]}};
  }
  /// [R t; 0 0 1].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> to_matrix() const noexcept {
    return {r_.real(), -r_.imag(), t_[0], r_.imag(), r_.real(), t_[1], T(0), T(0), T(1)};
  }

  /// Composition: (a * b)(p) == a(b(p)); the rotation is not renormalised.
  HAMILTON_HOST_DEVICE friend constexpr Transform2D operator*(const Transform2D& a,
                                                              const Transform2D& b) noexcept {
    return {a.r_ * b.r_, a.r_.rotate(b.t_) + a.t_};
  }
  /// The motion applied to a point: R p + t.
  HAMILTON_HOST_DEVICE friend constexpr Vector2<T> act(const Transform2D& x,
                                                       const Vector2<T>& p) noexcept {
    return x.r_.rotate(p) + x.t_;
  }
  /// act(x, p) of an Eigen 2-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenShape<Derived, T, 2, 1>
  friend Eigen::Matrix<T, 2, 1> act(const Transform2D& x, const Eigen::MatrixBase<Derived>& p) {
    return act(x, Vector2<T>(p)).to_eigen();
  }
  /// Applies the transform to a point: act(x, p).
  HAMILTON_HOST_DEVICE friend constexpr Vector2<T> operator*(const Transform2D& x,
                                                             const Vector2<T>& p) noexcept {
    return act(x, p);
  }
  /// act(x, p) of an Eigen 2-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenShape<Derived, T, 2, 1>
  friend Eigen::Matrix<T, 2, 1> operator*(const Transform2D& x,
                                          const Eigen::MatrixBase<Derived>& p) {
    return act(x, p);
  }
  /// Exact component-wise equality of rotation and translation.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Transform2D& a,
                                                        const Transform2D& b) noexcept {
    return a.r_ == b.r_ && a.t_ == b.t_;
  }

 private:
  Rotation2D<T> r_{};
  Vector2<T> t_{};
};

using Transform2Df = Transform2D<float>;
using Transform2Dd = Transform2D<double>;

}  // namespace hamilton

#endif  // HAMILTON_TRANSFORM2D_HPP
