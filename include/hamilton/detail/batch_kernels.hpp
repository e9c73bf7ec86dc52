// SPDX-License-Identifier: MIT
// hamilton/detail/batch_kernels.hpp - the SIMD machinery of batch.hpp: registers of
// several scalars with their transposition, the slerp tables broadcast to
// registers, slerp over the lanes of a register, and the structure-of-arrays loop.
#ifndef HAMILTON_DETAIL_BATCH_KERNELS_HPP
#define HAMILTON_DETAIL_BATCH_KERNELS_HPP

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>

#include "hamilton/detail/simd.hpp"
#include "hamilton/detail/slerp_kernel.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton::detail {

#if HAMILTON_SIMD

// One SIMD register of T, its integer mask type, and the
// transposition between `width` quaternions in storage order and one register per
// component (c[0] the x components, ..., c[3] the w components). Floats use 4 lanes
// (SSE, also under AVX: the 8-lane transposition costs more than it gains here);
// doubles 2 (SSE2) or 4 (AVX).
template <class T>
struct Pack {
#if defined(__AVX__)
  static constexpr std::size_t width = 4;
#else
  static constexpr std::size_t width = sizeof(T) == sizeof(float) ? 4 : 2;
#endif
  using V = Vec<T, width>;
  using I = std::conditional_t<sizeof(T) == sizeof(int), int, long long>;
  using M = Vec<I, width>;
  static_assert(sizeof(I) == sizeof(T));

  // With 4 lanes a 4 x 4 transposition (its own inverse); with 2 lanes each quaternion
  // fills two registers, (x, y) and (z, w).
  static void transpose(const V (&r)[4], V (&c)[4]) noexcept {
    if constexpr (width == 4) {
      const V t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 1, 5);  // x0 x1 y0 y1
      const V t1 = __builtin_shufflevector(r[2], r[3], 0, 4, 1, 5);  // x2 x3 y2 y3
      const V t2 = __builtin_shufflevector(r[0], r[1], 2, 6, 3, 7);  // z0 z1 w0 w1
      const V t3 = __builtin_shufflevector(r[2], r[3], 2, 6, 3, 7);  // z2 z3 w2 w3
      c[0] = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);
      c[1] = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);
      c[2] = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);
      c[3] = __builtin_shufflevector(t2, t3, 2, 3, 6, 7);
    } else {  // r: x0 y0 | z0 w0 | x1 y1 | z1 w1
      c[0] = __builtin_shufflevector(r[0], r[2], 0, 2);
      c[1] = __builtin_shufflevector(r[0], r[2], 1, 3);
      c[2] = __builtin_shufflevector(r[1], r[3], 0, 2);
      c[3] = __builtin_shufflevector(r[1], r[3], 1, 3);
    }
  }
  static void untranspose(const V (&c)[4], V (&r)[4]) noexcept {
    if constexpr (width == 4) {
      transpose(c, r);
    } else {
      r[0] = __builtin_shufflevector(c[0], c[1], 0, 2);
      r[1] = __builtin_shufflevector(c[2], c[3], 0, 2);
      r[2] = __builtin_shufflevector(c[0], c[1], 1, 3);
      r[3] = __builtin_shufflevector(c[2], c[3], 1, 3);
    }
  }
  static void load(const void* p, V (&c)[4]) noexcept {
    V r[4];
    std::memcpy(r, p, sizeof r);
    transpose(r, c);
  }
  static void store(void* p, const V (&c)[4]) noexcept {
    V r[4];
    untranspose(c, r);
    std::memcpy(p, r, sizeof r);
  }
};

// SlerpPolys<T> broadcast to registers, at compile time.
template <class T>
struct SplatPolys {
  using V = typename Pack<T>::V;
  template <std::size_t N>
  static constexpr std::array<V, N> splat(const T (&c)[N]) noexcept {
    std::array<V, N> r{};
    // cppcheck-suppress constStatement ; an assignment (cppcheck 2.10 misreads V{} + c[i])
    for (std::size_t i = 0; i < N; ++i) r[i] = V{} + c[i];
    return r;
  }
  decltype(splat(SlerpPolys<T>::angle2)) angle2 = splat(SlerpPolys<T>::angle2);
  decltype(splat(SlerpPolys<T>::inv_sinc)) inv_sinc = splat(SlerpPolys<T>::inv_sinc);
  decltype(splat(SlerpPolys<T>::sinc)) sinc = splat(SlerpPolys<T>::sinc);
  decltype(splat(SlerpPolys<T>::cos)) cos = splat(SlerpPolys<T>::cos);
};

// slerp over the lanes: av, bv (one register per component, as Pack::transpose gives
// them) and tv to q, by slerp_poly_core, one element per lane. Lanes where that is not
// what slerp does (t not in (0, 1)) are for the caller to redo with slerp_lane.
template <class T>
inline void slerp_lanes_core(const typename Pack<T>::V (&av)[4], const typename Pack<T>::V (&bv)[4],
                             typename Pack<T>::V tv, typename Pack<T>::V (&q)[4]) noexcept {
  using P = Pack<T>;
  using V = typename P::V;
  using M = typename P::M;
  static constexpr SplatPolys<T> tables{};
  // Read through a pointer the optimiser cannot see through (an empty asm, which emits no
  // instruction), so that GCC uses the tables as memory operands instead of rebuilding
  // each uniform constant from a scalar (movsd + unpcklpd per coefficient).
  const SplatPolys<T>* polys = &tables;
  __asm__("" : "+r"(polys));
  // The side of the double cover: b' = -b where a.b < 0 (dot()'s order), by flipping
  // sign bits.
  const V ab = av[3] * bv[3] + av[0] * bv[0] + av[1] * bv[1] + av[2] * bv[2];
  const M flip = (ab < T(0)) & (M{} + std::numeric_limits<typename P::I>::min());
  V dv[4];
  for (int i = 0; i < 4; ++i)
    dv[i] = reinterpret_cast<V>(reinterpret_cast<M>(bv[i]) ^ flip) - av[i];
  const V w = (dv[0] * dv[0] + dv[1] * dv[1]) + (dv[2] * dv[2] + dv[3] * dv[3]);
  slerp_poly_core<T>(
      av, dv, w, tv, *polys,
      // c: a lane mask of the comparison's own integer type (GCC's long, M's long long).
      [](auto c, V x, V y) {
        const M m = reinterpret_cast<M>(c);
        return reinterpret_cast<V>((m & reinterpret_cast<M>(x)) | (~m & reinterpret_cast<M>(y)));
      },
      q);
}

// Whether lane l is outside slerp_lanes_core's domain, and slerp itself for that lane.
template <class T>
inline bool slerp_lane_redo(typename Pack<T>::V tv, std::size_t l) noexcept {
  return !(tv[l] > T(0) && tv[l] < T(1));
}
template <class T>
inline UnitQuaternion<T> slerp_lane(const typename Pack<T>::V (&av)[4],
                                    const typename Pack<T>::V (&bv)[4], typename Pack<T>::V tv,
                                    std::size_t l) noexcept {
  return slerp(UnitQuaternion<T>::unchecked(Quaternion<T>{av[3][l], av[0][l], av[1][l], av[2][l]}),
               UnitQuaternion<T>::unchecked(Quaternion<T>{bv[3][l], bv[0][l], bv[1][l], bv[2][l]}),
               tv[l]);
}

// slerp(a[i], b[i], t[i]) for the `width` elements from i, over arrays of UnitQuaternion.
template <class T>
inline void slerp_lanes(const UnitQuaternion<T>* a, const UnitQuaternion<T>* b, const T* t,
                        UnitQuaternion<T>* out) noexcept {
  static_assert(sizeof(UnitQuaternion<T>) == 4 * sizeof(T) &&
                std::is_trivially_copyable_v<UnitQuaternion<T>>);
  using P = Pack<T>;
  using V = typename P::V;
  V av[4], bv[4], tv, q[4];
  P::load(a, av);
  P::load(b, bv);
  std::memcpy(&tv, t, sizeof tv);
  slerp_lanes_core<T>(av, bv, tv, q);
  P::store(out, q);
  // The rare lanes outside the kernel's domain, after the store (so that out may be a).
  for (std::size_t l = 0; l < P::width; ++l) {
    if (slerp_lane_redo<T>(tv, l)) out[l] = slerp_lane<T>(av, bv, tv, l);
  }
}

// The same with each lane's element at its own address: 4 T (x, y, z, w) copied from a[l]
// and b[l] and to out[l] (an element's scalar array, or a UnitQuaternion object). out[l]
// may be a[l] or b[l].
template <class T>
inline void slerp_lanes_at(const void* const (&a)[Pack<T>::width],
                           const void* const (&b)[Pack<T>::width], const T* t,
                           void* const (&out)[Pack<T>::width]) noexcept {
  using P = Pack<T>;
  using V = typename P::V;
  constexpr std::size_t bytes = 4 * sizeof(T);  // one quaternion
  V ra[4], rb[4], av[4], bv[4], tv, q[4];
  for (std::size_t l = 0; l < P::width; ++l) {
    std::memcpy(reinterpret_cast<unsigned char*>(ra) + l * bytes, a[l], bytes);
    std::memcpy(reinterpret_cast<unsigned char*>(rb) + l * bytes, b[l], bytes);
  }
  P::transpose(ra, av);
  P::transpose(rb, bv);
  std::memcpy(&tv, t, sizeof tv);
  slerp_lanes_core<T>(av, bv, tv, q);
  P::untranspose(q, ra);
  for (std::size_t l = 0; l < P::width; ++l) {
    if (slerp_lane_redo<T>(tv, l)) {
      const UnitQuaternion<T> s = slerp_lane<T>(av, bv, tv, l);
      std::memcpy(out[l], s.data(), bytes);
    } else {
      std::memcpy(out[l], reinterpret_cast<const unsigned char*>(ra) + l * bytes, bytes);
    }
  }
}
#endif

// The SIMD width for structure-of-arrays loops: a whole register of T (8 floats or 4
// doubles with AVX, 4 or 2 with SSE2); 1 without SIMD.
template <class T>
inline constexpr std::size_t soa_width =
#if HAMILTON_SIMD && defined(__AVX__)
    (std::is_same_v<T, float> || std::is_same_v<T, double>) ? 32 / sizeof(T) : 1;
#elif HAMILTON_SIMD
    (std::is_same_v<T, float> || std::is_same_v<T, double>) ? 16 / sizeof(T) : 1;
#else
    1;
#endif

// Calls f.template operator()<U>(i) for i = 0, W, 2W, ... with U a register of W lanes of T,
// then for the remaining i one at a time with U = T (and for all i in constant evaluation).
template <class T, class F>
constexpr void soa_loop(std::size_t n, F&& f) {
  std::size_t i = 0;
#if HAMILTON_SIMD
  if constexpr (soa_width < T >> 1) {
    if (!std::is_constant_evaluated()) {
      constexpr std::size_t w = soa_width<T>;
      for (; i + w <= n; i += w) f.template operator()<Vec<T, w>>(i);
    }
  }
#endif
  for (; i < n; ++i) f.template operator()<T>(i);
}

// U from p[i] (U = T: the element; U a register: the lanes from i, unaligned).
template <class U, class T>
constexpr U soa_load(const T* p, std::size_t i) noexcept {
  if constexpr (std::is_same_v<U, std::remove_const_t<T>>) {
    return p[i];
  } else {
    U u;
    std::memcpy(&u, p + i, sizeof u);
    return u;
  }
}
template <class U, class T>
constexpr void soa_store(T* p, std::size_t i, const U& u) noexcept {
  if constexpr (std::is_same_v<U, T>) {
    p[i] = u;
  } else {
    std::memcpy(p + i, &u, sizeof u);
  }
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_BATCH_KERNELS_HPP
