// SPDX-License-Identifier: MIT
// hamilton/detail/kernels.hpp - the arithmetic of the Hamilton product and of rotating a
// point, written once on components for U = a scalar or a SIMD register of scalars, so
// that the per-element operators (Quaternion::operator*, UnitQuaternion::rotate) and the
// batch functions (batch::compose, batch::rotate) perform the same operations in the same
// order: under -ffp-contract=off they give the same bits, lane by lane.
#ifndef HAMILTON_DETAIL_KERNELS_HPP
#define HAMILTON_DETAIL_KERNELS_HPP

#include "hamilton/config.hpp"

namespace hamilton::detail {

template <class U>
struct Components4 {
  U w, x, y, z;
};
template <class U>
struct Components3 {
  U x, y, z;
};

// (aw + av)(bw + bv) = aw bw - av.bv + aw bv + bw av + av x bv: 16 multiplications and 12
// additions.
template <class U>
HAMILTON_HOST_DEVICE constexpr Components4<U> hamilton_product(const U& aw, const U& ax,
                                                               const U& ay, const U& az,
                                                               const U& bw, const U& bx,
                                                               const U& by, const U& bz) noexcept {
  return {aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
          aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw};
}

// p' = q p conj(q) for a unit q = (w, v), as p + w t + v x t with t = 2 (v x p)
// (Rodrigues' formula): 18 multiplications and 12 additions. S is the scalar type (the
// factor 2 is an S, broadcast when U is a register).
template <class S, class U>
HAMILTON_HOST_DEVICE constexpr Components3<U> rotate_point(const U& w, const U& x, const U& y,
                                                           const U& z, const U& px, const U& py,
                                                           const U& pz) noexcept {
  const U tx = S(2) * (y * pz - z * py);
  const U ty = S(2) * (z * px - x * pz);
  const U tz = S(2) * (x * py - y * px);
  return {px + w * tx + (y * tz - z * ty), py + w * ty + (z * tx - x * tz),
          pz + w * tz + (x * ty - y * tx)};
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_KERNELS_HPP
