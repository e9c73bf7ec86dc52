// SPDX-License-Identifier: MIT
// hamilton/similarity.hpp - Similarity<T>, a similarity transform p -> s R p + t of 3-space
// (rotation R, translation t, scale s > 0); its homogeneous form is a Matrix4<T>
// [sR t; 0 1] (matrix.hpp). The calculus of Sim(3) is in sim3.hpp.
#ifndef HAMILTON_SIMILARITY_HPP
#define HAMILTON_SIMILARITY_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// A similarity transform of 3-space: p -> s R p + t, R a rotation (UnitQuaternion), t a
/// translation, s a scale. Default: the identity (s = 1). (a * b) applies b first.
///
/// The scale is meant to be positive; it is stored as given and never checked. A scale of
/// 0 gives a map that is not invertible (inverse() has scale +inf and a NaN or infinite
/// translation), a negative scale gives s R, a point reflection composed with R (not an
/// element of Sim(3); sim3::log then has a NaN sigma), and a NaN scale propagates to every
/// point the transform is applied to (docs/degenerate-input.md).
template <Real T>
class Similarity {
 public:
  using Scalar = T;  ///< The scalar type.

  constexpr Similarity() noexcept = default;
  /// The same transform in scalar U: the rotation as UnitQuaternion::cast (normalised
  /// again in U), translation and scale converted with static_cast; cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity<U> cast() const noexcept {
    return Similarity<U>(*this);
  }
  /// From a transform of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Similarity(const Similarity<U>& o) noexcept
      : r_(o.rotation()), t_(o.translation()), s_(static_cast<T>(o.scale())) {}
  /// p -> scale rotation p + translation.
  HAMILTON_HOST_DEVICE constexpr Similarity(const UnitQuaternion<T>& rotation,
                                            const Vector3<T>& translation,
                                            std::type_identity_t<T> scale) noexcept
      : r_(rotation), t_(translation), s_(scale) {}
  /// The identity: no rotation, zero translation, scale 1.
  HAMILTON_HOST_DEVICE static constexpr Similarity identity() noexcept { return {}; }

  /// From a homogeneous matrix [sR t; 0 1]: s is the root mean square of the three column
  /// norms of the 3x3 block, sqrt(|block|_F^2 / 3) (exact for s R), R is
  /// UnitQuaternion::from_matrix(block / s) (so a block that is not quite s times a
  /// rotation gives the nearby rotation), t the last column. The bottom row is not read. A
  /// zero block gives s = 0 and a NaN rotation.
  HAMILTON_HOST_DEVICE static constexpr Similarity from_matrix(const Matrix4<T>& m) noexcept {
    T f2 = T(0);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) f2 += m(i, j) * m(i, j);
    }
    const T s = math::sqrt(f2 / T(3));
    const Matrix3<T> r{m(0, 0) / s, m(0, 1) / s, m(0, 2) / s, m(1, 0) / s, m(1, 1) / s,
                       m(1, 2) / s, m(2, 0) / s, m(2, 1) / s, m(2, 2) / s};
    return {UnitQuaternion<T>::from_matrix(r), Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}, s};
  }
  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 8;
  /// From eight values (qx, qy, qz, qw, tx, ty, tz, s): the rotation as
  /// UnitQuaternion::from_storage (scalar last, wrapped as it is, not normalised), the
  /// translation, then the scale, stored as given. Sophus' Sim3 stores seven values instead
  /// (a quaternion whose squared norm is the scale, then the translation); hamilton keeps the
  /// rotation unit and the scale apart, as the element does.
  HAMILTON_HOST_DEVICE static constexpr Similarity from_storage(const T* s) noexcept {
    return {UnitQuaternion<T>::from_storage(s), Vector3<T>{s[4], s[5], s[6]}, s[7]};
  }
  /// Writes (qx, qy, qz, qw, tx, ty, tz, s) to s[0..7], the layout from_storage() reads.
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* s) const noexcept {
    r_.to_storage(s);
    t_.to_storage(s + 4);
    s[7] = s_;
  }
  /// From an Eigen 4x4 homogeneous matrix [sR t; 0 1], as from_matrix. (Eigen has no
  /// similarity type: its counterpart is the homogeneous matrix.)
  [[nodiscard]] static Similarity from_eigen(const Eigen::Matrix<T, 4, 4>& m) {
    Matrix4<T> h;
    for (Eigen::Index i = 0; i < 4; ++i) {
      for (Eigen::Index j = 0; j < 4; ++j) {
        h(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) = m(i, j);
      }
    }
    return from_matrix(h);
  }
  /// To an Eigen 4x4 matrix: the homogeneous matrix to_matrix() (Eigen has no similarity
  /// type; Eigen::Transform<T, 3, Affine> would not keep the scale apart).
  [[nodiscard]] Eigen::Matrix<T, 4, 4> to_eigen() const {
    const Matrix4<T> h = to_matrix();
    Eigen::Matrix<T, 4, 4> m;
    for (Eigen::Index i = 0; i < 4; ++i) {
      for (Eigen::Index j = 0; j < 4; ++j) {
        m(i, j) = h(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
      }
    }
    return m;
  }

  /// The rotation R.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const UnitQuaternion<T>& rotation() const noexcept {
    return r_;
  }
  /// The translation t.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Vector3<T>& translation() const noexcept {
    return t_;
  }
  /// The scale s.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T scale() const noexcept { return s_; }

  /// The inverse p -> R^-1 (p - t) / s: rotation R^-1, scale 1 / s, translation
  /// -R^-1 t / s.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Similarity inverse() const noexcept {
    const UnitQuaternion<T> ri = r_.inverse();
    const T si = T(1) / s_;
    return {ri, -(ri.rotate(t_) * si), si};
  }
  /// [sR t; 0 0 0 1].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix4<T> to_matrix() const noexcept {
    const Matrix3<T> r = r_.to_matrix();
    Matrix4<T> m = Matrix4<T>::identity();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) = s_ * r(i, j);
      m(i, 3) = t_[i];
    }
    return m;
  }

  /// Composition: (a * b)(p) == a(b(p)); rotation Ra Rb, scale sa sb, translation
  /// sa Ra tb + ta.
  HAMILTON_HOST_DEVICE friend constexpr Similarity operator*(const Similarity& a,
                                                             const Similarity& b) noexcept {
    return {a.r_ * b.r_, a.r_.rotate(b.t_) * a.s_ + a.t_, a.s_ * b.s_};
  }
  /// The transform applied to a point: s R p + t.
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> act(const Similarity& x,
                                                       const Vector3<T>& p) noexcept {
    return x.r_.rotate(p) * x.s_ + x.t_;
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> act(const Similarity& x, const Eigen::MatrixBase<Derived>& p) {
    return act(x, Vector3<T>(p)).to_eigen();
  }
  /// Applies the transform to a point: act(x, p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const Similarity& x,
                                                             const Vector3<T>& p) noexcept {
    return act(x, p);
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const Similarity& x,
                                          const Eigen::MatrixBase<Derived>& p) {
    return act(x, p);
  }
  /// Exact component-wise equality of rotation, translation and scale (the rotations q and
  /// -q compare unequal).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Similarity& a,
                                                        const Similarity& b) noexcept {
    return a.r_ == b.r_ && a.t_ == b.t_ && a.s_ == b.s_;
  }

 private:
  UnitQuaternion<T> r_{};
  Vector3<T> t_{};
  T s_{1};
};

using Similarityf = Similarity<float>;   ///< Similarity<float>
using Similarityd = Similarity<double>;  ///< Similarity<double>

}  // namespace hamilton

#endif  // HAMILTON_SIMILARITY_HPP
