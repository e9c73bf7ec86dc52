// SPDX-License-Identifier: MIT
// hamilton/rotation_vector.hpp - rotation vectors (axis times angle): the exponential and
// logarithm maps between so(3) and unit quaternions.
//
// v = theta u for the rotation by theta radians about the unit axis u. from_rotation_vector
// takes any v (the zero vector is the identity, |v| beyond pi wraps around);
// to_rotation_vector returns the short vector, |v| in [0, pi].
#ifndef HAMILTON_ROTATION_VECTOR_HPP
#define HAMILTON_ROTATION_VECTOR_HPP

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The rotation by |v| radians about v/|v| (the exponential map of so(3)); v of any
/// length, the zero vector gives the identity. Below a threshold the factor
/// sin(|v|/2)/|v| comes from its Taylor series 1/2 (1 - h^2/6 + h^4/120), h = |v|/2: the
/// threshold h < eps^(1/4) keeps the dropped term h^6/5040 below eps^1.5/5040, and the
/// series keeps derivatives right for automatic differentiation at and near zero.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_rotation_vector(
    const Vector3<T>& v) noexcept {
  const T theta = v.norm();
  const T half = theta / T(2);
  T factor;  // sin(theta/2) / theta
  T c;       // cos(theta/2)
  if (half < detail::series_threshold<T>()) {
    // h^2 from |v|^2, not from |v|: |v| has no derivative at 0 (autodiff would give NaN).
    const T h2 = v.squared_norm() / T(4);
    factor = T(0.5) * (T(1) - h2 / T(6) * (T(1) - h2 / T(20)));
    c = T(1) - h2 / T(2) * (T(1) - h2 / T(12));
  } else {
    const auto sc = math::sin_cos(half);
    factor = sc.sin / theta;
    c = sc.cos;
  }
  // (c, v factor) is unit to rounding as it stands: normalising it again would add
  // rounding with a bias (+0.13 eps in |q| - 1 on average, measured; it makes a product
  // of many such rotations grow in norm linearly).
  if (!(theta <= T(1) / math::constants<T>::epsilon())) {
    // Beyond 1/eps (where the factor can become subnormal, and |v| itself can overflow
    // for finite components), and for NaN: the unit axis times the
    // sine of the half angle |v / 2|, which is finite for every finite v.
    const T h = (v * T(0.5)).norm();
    const auto sc = math::sin_cos(h);
    return UnitQuaternion<T>(Quaternion<T>{sc.cos, v.normalized() * sc.sin});
  }
  return UnitQuaternion<T>::unchecked(Quaternion<T>{c, v * factor});
}

/// from_rotation_vector of an Eigen 3-vector expression (v; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto from_rotation_vector(const E& v) noexcept {
  return from_rotation_vector(Vector3(v));
}

/// The rotation vector axis * angle with angle in [0, pi]: for w < 0 the equivalent -q
/// is used, so the short vector is returned. The identity gives the zero vector.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> to_rotation_vector(
    const UnitQuaternion<T>& q) noexcept {
  const Vector3<T> v = q.w() < T(0) ? -q.vec() : q.vec();
  const T w = math::abs(q.w());
  const T n = v.norm();
  // At n = 0 the factor's limit 2 / w (w = 1 there): the zero vector, and the right
  // derivative for autodiff scalars (|v| itself has none at 0).
  if (math::detail::exactly_equal(n, T(0)))
    return v * (T(2) / w) + Vector3<T>{};  // + 0: no -0 components
  // 2 atan2(n, w) / n, well conditioned for every n > 0 (no cancellation).
  return v * (T(2) * math::atan2(n, w) / n);
}

}  // namespace hamilton

#endif  // HAMILTON_ROTATION_VECTOR_HPP
