// SPDX-License-Identifier: MIT
// hamilton/extended_pose.hpp - ExtendedPose<T>, an element of SE_2(3): a rotation, a
// velocity and a position (the state of IMU preintegration and of invariant Kalman filters);
// its homogeneous form is the 5x5 matrix [R v p; 0 1 0; 0 0 1] (a Matrix<T, 5, 5>,
// matrix.hpp). The calculus of the group is in se23.hpp.
#ifndef HAMILTON_EXTENDED_POSE_HPP
#define HAMILTON_EXTENDED_POSE_HPP

#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// An extended pose, an element of SE_2(3): a rotation R (UnitQuaternion), a velocity v and
/// a position p. As a matrix, X = [R v p; 0 1 0; 0 0 1] (5x5; column 3 the velocity,
/// column 4 the position; manif's SE_2_3 puts the position in column 3 and the velocity in
/// column 4). The product is that of the matrices:
/// (R1, v1, p1) (R2, v2, p2) = (R1 R2, R1 v2 + v1, R1 p2 + p1), so (a * b) applies b first.
/// Default: the identity.
template <Real T>
class ExtendedPose {
 public:
  using Scalar = T;  ///< The scalar type.

  /// The identity.
  constexpr ExtendedPose() noexcept = default;
  /// The same extended pose in scalar U: the rotation as UnitQuaternion::cast (normalised
  /// again in U), velocity and position converted with static_cast; cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose<U> cast() const noexcept {
    return ExtendedPose<U>(*this);
  }
  /// From an extended pose of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit ExtendedPose(const ExtendedPose<U>& o) noexcept
      : r_(o.rotation()), v_(o.velocity()), p_(o.position()) {}
  /// From the rotation R, the velocity v and the position p.
  HAMILTON_HOST_DEVICE constexpr ExtendedPose(const UnitQuaternion<T>& rotation,
                                              const Vector3<T>& velocity,
                                              const Vector3<T>& position) noexcept
      : r_(rotation), v_(velocity), p_(position) {}
  /// The identity: no rotation, zero velocity and position.
  HAMILTON_HOST_DEVICE static constexpr ExtendedPose identity() noexcept { return {}; }

  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 10;
  /// From ten values (px, py, pz, qx, qy, qz, qw, vx, vy, vz), manif's SE_2_3 layout:
  /// the position, the rotation as UnitQuaternion::from_storage (scalar last, wrapped as it
  /// is, not normalised), then the velocity. (Not the constructor's order (R, v, p).)
  HAMILTON_HOST_DEVICE static constexpr ExtendedPose from_storage(const T* s) noexcept {
    return {UnitQuaternion<T>::from_storage(s + 3), Vector3<T>{s[7], s[8], s[9]},
            Vector3<T>{s[0], s[1], s[2]}};
  }
  /// Writes (px, py, pz, qx, qy, qz, qw, vx, vy, vz) to s[0..9], the layout from_storage()
  /// reads.
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* s) const noexcept {
    p_.to_storage(s);
    r_.to_storage(s + 3);
    v_.to_storage(s + 7);
  }

  /// From a matrix [R v p; 0 1 0; 0 0 1]: R through UnitQuaternion::from_matrix (so a block
  /// that is not quite orthonormal gives the nearby rotation), v from column 3, p from
  /// column 4. The last two rows are not read.
  HAMILTON_HOST_DEVICE static constexpr ExtendedPose from_matrix(
      const Matrix<T, 5, 5>& m) noexcept {
    return {UnitQuaternion<T>::from_matrix(m.template block<3, 3>(0, 0)),
            Vector3<T>{m(0, 3), m(1, 3), m(2, 3)}, Vector3<T>{m(0, 4), m(1, 4), m(2, 4)}};
  }
  /// From an Eigen 5x5 expression [R v p; 0 1 0; 0 0 1], as from_matrix. Eigen has no
  /// SE_2(3) type: the homogeneous matrix is the Eigen form.
  template <class Derived>
  requires EigenShape<Derived, T, 5, 5>
  [[nodiscard]] static ExtendedPose from_eigen(const Eigen::MatrixBase<Derived>& m) {
    return from_matrix(Matrix<T, 5, 5>(m));
  }
  /// To an Eigen::Matrix<T, 5, 5>, the homogeneous matrix to_matrix() (Eigen has no SE_2(3)
  /// type).
  [[nodiscard]] Eigen::Matrix<T, 5, 5> to_eigen() const { return to_matrix().to_eigen(); }

  /// The rotation R.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const UnitQuaternion<T>& rotation() const noexcept {
    return r_;
  }
  /// The velocity v.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Vector3<T>& velocity() const noexcept {
    return v_;
  }
  /// The position p.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Vector3<T>& position() const noexcept {
    return p_;
  }

  /// The inverse (R^-1, -R^-1 v, -R^-1 p).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr ExtendedPose inverse() const noexcept {
    const UnitQuaternion<T> ri = r_.inverse();
    return {ri, -ri.rotate(v_), -ri.rotate(p_)};
  }
  /// [R v p; 0 0 0 1 0; 0 0 0 0 1].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix<T, 5, 5> to_matrix() const noexcept {
    Matrix<T, 5, 5> m = Matrix<T, 5, 5>::identity();
    m.set_block(0, 0, r_.to_matrix());
    for (std::size_t i = 0; i < 3; ++i) {
      m(i, 3) = v_[i];
      m(i, 4) = p_[i];
    }
    return m;
  }

  /// The product of the matrices: (R1 R2, R1 v2 + v1, R1 p2 + p1).
  HAMILTON_HOST_DEVICE friend constexpr ExtendedPose operator*(const ExtendedPose& a,
                                                               const ExtendedPose& b) noexcept {
    return {a.r_ * b.r_, a.r_.rotate(b.v_) + a.v_, a.r_.rotate(b.p_) + a.p_};
  }
  /// The pose part applied to a point: R p + position (the velocity does not act; as
  /// manif's SE_2_3::act).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> act(const ExtendedPose& x,
                                                       const Vector3<T>& p) noexcept {
    return x.r_.rotate(p) + x.p_;
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> act(const ExtendedPose& x, const Eigen::MatrixBase<Derived>& p) {
    return act(x, Vector3<T>(p)).to_eigen();
  }
  /// act(x, p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const ExtendedPose& x,
                                                             const Vector3<T>& p) noexcept {
    return act(x, p);
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const ExtendedPose& x,
                                          const Eigen::MatrixBase<Derived>& p) {
    return act(x, p);
  }
  /// Exact component-wise equality of rotation, velocity and position (the rotations q and
  /// -q compare unequal).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const ExtendedPose& a,
                                                        const ExtendedPose& b) noexcept {
    return a.r_ == b.r_ && a.v_ == b.v_ && a.p_ == b.p_;
  }

 private:
  UnitQuaternion<T> r_{};
  Vector3<T> v_{};
  Vector3<T> p_{};
};

using ExtendedPosef = ExtendedPose<float>;   ///< ExtendedPose<float>.
using ExtendedPosed = ExtendedPose<double>;  ///< ExtendedPose<double>.

}  // namespace hamilton

#endif  // HAMILTON_EXTENDED_POSE_HPP
