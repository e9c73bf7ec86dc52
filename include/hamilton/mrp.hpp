// SPDX-License-Identifier: MIT
// hamilton/mrp.hpp - modified Rodrigues parameters (MRP).
//
// Convention, SciPy's Rotation.as_mrp / from_mrp: for the unit quaternion q = (w, v) taken
// with w >= 0, p = v / (1 + w) = tan(theta / 4) u for the rotation by theta in [0, pi] about
// the unit axis u, so |p| <= 1. The other set, the shadow -p / |p|^2 (Schaub and Junkins,
// "Analytical Mechanics of Space Systems", section 3.8), describes the same rotation as the
// quaternion -q; both sets meet on the unit sphere |p| = 1, the half turns.
#ifndef HAMILTON_MRP_HPP
#define HAMILTON_MRP_HPP

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The MRP of q with |p| <= 1: v / (1 + w) after q is replaced by -q when w < 0. Relative
/// accuracy near the identity (p = v / 2 to rounding), and exactly p = v at a half turn
/// (w = 0). NaN gives NaN.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> to_mrp(
    const UnitQuaternion<T>& q) noexcept {
  const bool flip = q.w() < T(0);
  const T w = flip ? -q.w() : q.w();
  const Vector3<T> v = flip ? -q.vec() : q.vec();
  return v / (T(1) + w);
}

/// The shadow set -p / |p|^2 of p, the same rotation's other MRP (|p| > 1 for |p| < 1).
/// Computed as -(p / |p|) / |p|, so no |p|^2 overflows. p = 0 (the identity, whose shadow is
/// at infinity) gives all NaN; a p with an infinite component gives the zero vector (the
/// identity's MRP, the limit).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> mrp_shadow(const Vector3<T>& p) noexcept {
  const T r = p.norm();
  if (math::detail::exactly_equal(r, math::constants<T>::infinity())) return {};
  return -(p / r) / r;
}

/// mrp_shadow of an Eigen 3-vector expression (p; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto mrp_shadow(const E& p) noexcept { return mrp_shadow(Vector3(p)); }

namespace detail {
// |p|^2 may round to just above 1 for |p| <= 1 (or |s| <= 1 on the shadow): w = 1 - |p|^2
// is then -eps and is kept at 0, so the result has w >= 0 as documented. NaN passes.
template <class T>
HAMILTON_HOST_DEVICE constexpr T non_negative(const T& x) noexcept {
  return x < T(0) ? T(0) : x;
}
}  // namespace detail

/// The rotation with MRP p, of either set (any |p|): for |p| <= 1,
/// q = (1 - |p|^2, 2 p) / (1 + |p|^2); for |p| > 1 the same formula on the shadow
/// mrp_shadow(p), so the result always has w >= 0 and no |p|^2 overflows. Unit to rounding.
/// An infinite component gives the identity (the limit); NaN gives all NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_mrp(const Vector3<T>& p) noexcept {
  const T r = p.norm();
  if (math::detail::exactly_equal(r, math::constants<T>::infinity())) return {};
  if (!(r <= T(1))) {  // |p| > 1, or NaN (which the shadow passes on)
    const Vector3<T> s = -(p / r) / r;
    const T s2 = s.squared_norm();
    return UnitQuaternion<T>::unchecked(
        Quaternion<T>{detail::non_negative(T(1) - s2) / (T(1) + s2), s * (T(2) / (T(1) + s2))});
  }
  const T p2 = p.squared_norm();
  return UnitQuaternion<T>::unchecked(
      Quaternion<T>{detail::non_negative(T(1) - p2) / (T(1) + p2), p * (T(2) / (T(1) + p2))});
}

/// from_mrp of an Eigen 3-vector expression (p; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto from_mrp(const E& p) noexcept { return from_mrp(Vector3(p)); }

}  // namespace hamilton

#endif  // HAMILTON_MRP_HPP
