// SPDX-License-Identifier: MIT
// hamilton/gibbs.hpp - the Gibbs vector (classical Rodrigues parameters).
//
// Convention: g = v / w = tan(theta / 2) u for the unit quaternion q = (w, v), the rotation by
// theta about the unit axis u (Shuster, "A survey of attitude representations", J. Astronaut.
// Sci. 41(4), 1993, section 6). q and -q give the same g. A half turn (w = 0) is at infinity.
#ifndef HAMILTON_GIBBS_HPP
#define HAMILTON_GIBBS_HPP

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The Gibbs vector v / w of q, the same for q and -q. At a half turn (w = +-0) the division
/// is IEEE's: a nonzero component becomes an infinity (its sign that of v_i / w, so it
/// depends on the sign of the zero), a zero component NaN (0 / 0). NaN gives NaN.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> to_gibbs(
    const UnitQuaternion<T>& q) noexcept {
  return q.vec() / q.w();
}

/// The rotation with Gibbs vector g: (1, g) / sqrt(1 + |g|^2), with w > 0, for any finite
/// g (the norm is overflow-safe, so a huge g gives a rotation near the half turn about g).
/// An infinite or NaN component gives all NaN (Quaternion::normalized): an infinite g has
/// no direction left to give the half turn's axis.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_gibbs(const Vector3<T>& g) noexcept {
  return UnitQuaternion<T>(Quaternion<T>{T(1), g});
}

/// from_gibbs of an Eigen 3-vector expression (g; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto from_gibbs(const E& g) noexcept { return from_gibbs(Vector3(g)); }

}  // namespace hamilton

#endif  // HAMILTON_GIBBS_HPP
