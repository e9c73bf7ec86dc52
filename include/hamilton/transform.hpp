// SPDX-License-Identifier: MIT
// hamilton/transform.hpp - Transform<T>, a rigid motion p -> R p + t (its homogeneous form is
// a Matrix4<T>, matrix.hpp).
#ifndef HAMILTON_TRANSFORM_HPP
#define HAMILTON_TRANSFORM_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Geometry>

#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// A rigid motion of 3-space: p -> R p + t, R a rotation (UnitQuaternion), t a
/// translation. Default: the identity. (a * b) applies b first.
template <Real T>
class Transform {
 public:
  using Scalar = T;  ///< The scalar type.

  constexpr Transform() noexcept = default;
  /// The same motion in scalar U: the rotation as UnitQuaternion::cast (normalised again
  /// in U), the translation converted with static_cast; cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<U> cast() const noexcept {
    return Transform<U>(*this);
  }
  /// From a motion of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Transform(const Transform<U>& o) noexcept
      : r_(o.rotation()), t_(o.translation()) {}
  /// p -> rotation p + translation.
  HAMILTON_HOST_DEVICE constexpr Transform(const UnitQuaternion<T>& rotation,
                                           const Vector3<T>& translation) noexcept
      : r_(rotation), t_(translation) {}
  /// The identity motion: no rotation, zero translation.
  HAMILTON_HOST_DEVICE static constexpr Transform identity() noexcept { return {}; }

  /// From a homogeneous matrix [R t; 0 1]: R through UnitQuaternion::from_matrix (so a
  /// block that is not quite orthonormal gives the nearby rotation), t from the last
  /// column. The bottom row is not read (a projective matrix is not a rigid motion).
  HAMILTON_HOST_DEVICE static constexpr Transform from_matrix(const Matrix4<T>& m) noexcept {
    const Matrix3<T> r{m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1),
                       m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
    return {UnitQuaternion<T>::from_matrix(r), Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}};
  }
  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 7;
  /// From seven values (qx, qy, qz, qw, tx, ty, tz): the rotation as
  /// UnitQuaternion::from_storage (scalar last, wrapped as it is, not normalised), then the
  /// translation; Sophus' SE3 layout (manif's SE3 stores the translation first).
  HAMILTON_HOST_DEVICE static constexpr Transform from_storage(const T* s) noexcept {
    return {UnitQuaternion<T>::from_storage(s), Vector3<T>{s[4], s[5], s[6]}};
  }
  /// Writes (qx, qy, qz, qw, tx, ty, tz) to s[0..6], the layout from_storage() reads.
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* s) const noexcept {
    r_.to_storage(s);
    t_.to_storage(s + 4);
  }
  /// From an Eigen isometry (its linear part through from_matrix).
  explicit Transform(const Eigen::Transform<T, 3, Eigen::Isometry>& iso)
      : Transform(UnitQuaternion<T>::from_matrix(Matrix3<T>(iso.linear())),
                  Vector3<T>(iso.translation())) {}
  /// From an Eigen isometry (its linear part through from_matrix), as the explicit
  /// constructor.
  [[nodiscard]] static Transform from_eigen(const Eigen::Transform<T, 3, Eigen::Isometry>& iso) {
    return Transform(iso);
  }
  /// To an Eigen isometry: linear part the rotation's to_matrix(), the same translation.
  [[nodiscard]] Eigen::Transform<T, 3, Eigen::Isometry> to_eigen() const {
    Eigen::Transform<T, 3, Eigen::Isometry> iso =
        Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
    iso.linear() = r_.to_matrix().to_eigen();
    iso.translation() = t_.to_eigen();
    return iso;
  }
  /// Deprecated: to_eigen().
  [[deprecated("use to_eigen()")]] [[nodiscard]] Eigen::Transform<T, 3, Eigen::Isometry>
  to_isometry() const {
    return to_eigen();
  }

  /// The rotation R.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const UnitQuaternion<T>& rotation() const noexcept {
    return r_;
  }
  /// The translation t.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Vector3<T>& translation() const noexcept {
    return t_;
  }

  /// Deprecated: act(x, p), or x * p.
  [[deprecated("use act(x, p) or x * p")]] [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T>
  apply_to_point(const Vector3<T>& p) const noexcept {
    return act(*this, p);
  }
  /// R d: directions (differences of points) are not translated.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> apply_to_direction(
      const Vector3<T>& d) const noexcept {
    return r_.rotate(d);
  }
  /// The inverse motion p -> R^-1 (p - t).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform inverse() const noexcept {
    const UnitQuaternion<T> ri = r_.inverse();
    return {ri, -ri.rotate(t_)};
  }
  /// [R t; 0 0 0 1].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix4<T> to_matrix() const noexcept {
    const Matrix3<T> r = r_.to_matrix();
    Matrix4<T> m = Matrix4<T>::identity();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = r(i, j);
      m(i, 3) = t_[i];
    }
    return m;
  }

  /// Composition: (a * b)(p) == a(b(p)).
  HAMILTON_HOST_DEVICE friend constexpr Transform operator*(const Transform& a,
                                                            const Transform& b) noexcept {
    return {a.r_ * b.r_, a.r_.rotate(b.t_) + a.t_};
  }
  /// The motion applied to a point: R p + t.
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> act(const Transform& x,
                                                       const Vector3<T>& p) noexcept {
    return x.r_.rotate(p) + x.t_;
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> act(const Transform& x, const Eigen::MatrixBase<Derived>& p) {
    return act(x, Vector3<T>(p)).to_eigen();
  }
  /// Applies the transform to a point: act(x, p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const Transform& x,
                                                             const Vector3<T>& p) noexcept {
    return act(x, p);
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const Transform& x, const Eigen::MatrixBase<Derived>& p) {
    return act(x, p);
  }
  /// Exact component-wise equality of rotation and translation (the rotations q and -q compare
  /// unequal).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Transform& a,
                                                        const Transform& b) noexcept {
    return a.r_ == b.r_ && a.t_ == b.t_;
  }

 private:
  UnitQuaternion<T> r_{};
  Vector3<T> t_{};
};

using Transformf = Transform<float>;
using Transformd = Transform<double>;

}  // namespace hamilton

#endif  // HAMILTON_TRANSFORM_HPP
