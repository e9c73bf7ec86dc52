// SPDX-License-Identifier: MIT
// hamilton/dual_quaternion.hpp - UnitDualQuaternion<T>, a rigid motion as r + eps d with
// r a unit quaternion (the rotation) and d = (0, t) r / 2 (t the translation): products,
// inverse, action on points, screw interpolation (interpolate) and dual-quaternion linear
// blending (Kavan, Collins, Zara and O'Sullivan, "Geometric skinning with approximate dual
// quaternion blending", 2008).
#ifndef HAMILTON_DUAL_QUATERNION_HPP
#define HAMILTON_DUAL_QUATERNION_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/se3.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// A unit dual quaternion r + eps d: |r| = 1 and <r, d> = 0 (the invariant every
/// constructor keeps). It stands for the motion p -> R(r) p + t with (0, t) = 2 d r^-1;
/// r + eps d and -r - eps d are the same motion. Default: the identity.
template <Real T>
class UnitDualQuaternion {
 public:
  using Scalar = T;  ///< The scalar type.
  constexpr UnitDualQuaternion() noexcept = default;
  /// The same motion in scalar U, through Transform::cast (the rotation normalised again
  /// in U, the dual part rebuilt from it, so the result is a unit dual quaternion in U);
  /// cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion<U> cast() const noexcept {
    return UnitDualQuaternion<U>(*this);
  }
  /// From a motion of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit UnitDualQuaternion(const UnitDualQuaternion<U>& o) noexcept
      : UnitDualQuaternion(from_transform(Transform<T>(o.to_transform()))) {}

  /// The identity motion.
  HAMILTON_HOST_DEVICE static constexpr UnitDualQuaternion identity() noexcept { return {}; }
  /// The motion p -> rotation p + translation.
  HAMILTON_HOST_DEVICE static constexpr UnitDualQuaternion from_rotation_translation(
      const UnitQuaternion<T>& rotation, const Vector3<T>& translation) noexcept {
    return {rotation, Quaternion<T>{T(0), translation * T(0.5)} * rotation.quaternion()};
  }
  /// The same motion as a Transform.
  HAMILTON_HOST_DEVICE static constexpr UnitDualQuaternion from_transform(
      const Transform<T>& x) noexcept {
    return from_rotation_translation(x.rotation(), x.translation());
  }
  /// From a homogeneous matrix, as Transform::from_matrix reads it.
  HAMILTON_HOST_DEVICE static constexpr UnitDualQuaternion from_matrix(
      const Matrix4<T>& m) noexcept {
    return from_transform(Transform<T>::from_matrix(m));
  }
  /// From a real part and a dual part as they stand; precondition: real unit, <real, dual>
  /// = 0 (not checked).
  HAMILTON_HOST_DEVICE static constexpr UnitDualQuaternion unchecked(
      const UnitQuaternion<T>& real, const Quaternion<T>& dual) noexcept {
    return {real, dual};
  }

  /// The real part r, which is the rotation: the same as rotation(), the name every group
  /// uses; real() and dual() are the dual-quaternion algebra's names for the two parts.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const UnitQuaternion<T>& real() const noexcept {
    return r_;
  }
  /// The dual part d.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Quaternion<T>& dual() const noexcept {
    return d_;
  }
  /// The rotation, r.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const UnitQuaternion<T>& rotation() const noexcept {
    return r_;
  }
  /// The translation, vec(2 d r^-1).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> translation() const noexcept {
    return (d_ * r_.quaternion().conjugate()).vec() * T(2);
  }
  /// The same motion as a Transform.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Transform<T> to_transform() const noexcept {
    return {r_, translation()};
  }
  /// [R t; 0 0 0 1].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix4<T> to_matrix() const noexcept {
    return to_transform().to_matrix();
  }
  /// The inverse motion: the quaternion conjugate of both parts.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion inverse() const noexcept {
    return {r_.conjugate(), d_.conjugate()};
  }
  /// Deprecated: act(x, p), or x * p.
  [[deprecated("use act(x, p) or x * p")]] [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T>
  apply(const Vector3<T>& p) const noexcept {
    return act(*this, p);
  }
  /// From an Eigen isometry, through Transform::from_eigen.
  [[nodiscard]] static UnitDualQuaternion from_eigen(
      const Eigen::Transform<T, 3, Eigen::Isometry>& iso) {
    return from_transform(Transform<T>::from_eigen(iso));
  }
  /// To an Eigen isometry, through to_transform() (Eigen has no dual quaternions).
  [[nodiscard]] Eigen::Transform<T, 3, Eigen::Isometry> to_eigen() const {
    return to_transform().to_eigen();
  }

  /// Composition (a * b applies b first): (ra rb, ra db + da rb).
  HAMILTON_HOST_DEVICE friend constexpr UnitDualQuaternion operator*(
      const UnitDualQuaternion& a, const UnitDualQuaternion& b) noexcept {
    return {a.r_ * b.r_, a.r_.quaternion() * b.d_ + a.d_ * b.r_.quaternion()};
  }
  /// The motion applied to a point: R p + t.
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> act(const UnitDualQuaternion& x,
                                                       const Vector3<T>& p) noexcept {
    return x.r_.rotate(p) + x.translation();
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> act(const UnitDualQuaternion& x,
                                    const Eigen::MatrixBase<Derived>& p) {
    return act(x, Vector3<T>(p)).to_eigen();
  }
  /// Applies the motion to a point: act(x, p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const UnitDualQuaternion& x,
                                                             const Vector3<T>& p) noexcept {
    return act(x, p);
  }
  /// act(x, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const UnitDualQuaternion& x,
                                          const Eigen::MatrixBase<Derived>& p) {
    return act(x, p);
  }
  /// Exact equality of both parts (the two signs of one motion compare unequal).
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const UnitDualQuaternion& a,
                                                        const UnitDualQuaternion& b) noexcept {
    return a.r_ == b.r_ && a.d_ == b.d_;
  }

 private:
  HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion(const UnitQuaternion<T>& r,
                                                    const Quaternion<T>& d) noexcept
      : r_(r), d_(d) {}
  UnitQuaternion<T> r_{};
  Quaternion<T> d_{T(0), T(0), T(0), T(0)};
};

using UnitDualQuaternionf = UnitDualQuaternion<float>;
using UnitDualQuaterniond = UnitDualQuaternion<double>;

/// Screw linear interpolation from a (t = 0) to b (t = 1), the geodesic, under the name
/// every group uses: a Exp(t Log(a^-1 b)), the same motion as interpolate(a, b, t) of
/// Transforms to rounding, with a's sign kept; exactly a at t = 0.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion<T> interpolate(
    const UnitDualQuaternion<T>& a, const UnitDualQuaternion<T>& b,
    std::type_identity_t<T> t) noexcept {
  const se3::Twist<T> xi = se3::minus(b.to_transform(), a.to_transform());
  return a * UnitDualQuaternion<T>::from_transform(se3::exp(xi * t));
}

/// Deprecated: interpolate(a, b, t).
template <class T>
[[deprecated(
    "use interpolate(a, b, t)")]] [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion<T>
sclerp(const UnitDualQuaternion<T>& a, const UnitDualQuaternion<T>& b,
       std::type_identity_t<T> t) noexcept {
  return interpolate(a, b, t);
}

/// Dual-quaternion linear blending: sum of w_i s_i q_i normalised, s_i = +-1 chosen so that
/// each real part has a non-negative dot product with the first one's (antipodality). Uses
/// the first min(size) pairs. The normalisation divides by |sum of real parts| and removes the
/// dual part's component along the real part, so the result is a unit dual quaternion.
/// No pairs, or weights that sum the real parts to zero: the identity. Any NaN: all NaN
/// (docs/degenerate-input.md).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitDualQuaternion<T> blend(
    std::span<const UnitDualQuaternion<T>> q,
    std::type_identity_t<std::span<const T>> weights) noexcept {
  const std::size_t n = q.size() < weights.size() ? q.size() : weights.size();
  Quaternion<T> r{T(0), T(0), T(0), T(0)}, d{T(0), T(0), T(0), T(0)};
  for (std::size_t i = 0; i < n; ++i) {
    const T s =
        dot(q[i].real().quaternion(), q[0].real().quaternion()) < T(0) ? -weights[i] : weights[i];
    r += q[i].real().quaternion() * s;
    d += q[i].dual() * s;
  }
  const T n2 = r.squared_norm();
  if (!(n2 >= T(0))) {  // NaN: a NaN anywhere in the real parts or weights
    const T qn = math::constants<T>::quiet_nan();
    const Quaternion<T> qq{qn, qn, qn, qn};
    return UnitDualQuaternion<T>::unchecked(UnitQuaternion<T>::unchecked(qq), qq);
  }
  if (!(n2 > T(0))) return {};
  const T inv = T(1) / math::sqrt(n2);
  const Quaternion<T> rn = r * inv;
  Quaternion<T> dn = d * inv;
  dn -= rn * dot(rn, dn);  // <r, d> = 0
  return UnitDualQuaternion<T>::unchecked(UnitQuaternion<T>::unchecked(rn), dn);
}

}  // namespace hamilton

#endif  // HAMILTON_DUAL_QUATERNION_HPP
