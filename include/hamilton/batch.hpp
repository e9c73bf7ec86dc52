// hamilton/batch.hpp - operations over many rotations at once, vectorised across
// elements: hamilton::batch::slerp.
//
// The per-element functions (hamilton::slerp, ...) work on one rotation at a time, and
// their cost is the latency of one long chain of dependent operations. Over arrays the
// same arithmetic runs on several elements per SIMD register instead: on x86-64 with
// SSE2 (the baseline) 4 floats or 2 doubles, with AVX (compiled with -mavx or later)
// 8 or 4. Where no such instructions are known (other architectures, or with
// HAMILTON_NO_SIMD defined) and in constant evaluation, the loops call the per-element
// functions.
//
// Results equal the per-element functions' bit for bit when the compiler does not fuse
// multiply-adds (-ffp-contract=off; otherwise both differ from each other by rounding):
// the vector kernels perform the same operations in the same order, and every element
// the kernel does not cover (the ends t = 0 and t = 1, t outside [0, 1], tiny or non-finite
// differences) is redone by the per-element function.
#ifndef HAMILTON_BATCH_HPP
#define HAMILTON_BATCH_HPP

#include <array>
#include <cstddef>
#include <cstring>
#include <limits>
#include <span>
#include <type_traits>

#include "hamilton/interpolation.hpp"
#include "hamilton/unit_quaternion.hpp"

#if !defined(HAMILTON_NO_SIMD) && (defined(__GNUC__) || defined(__clang__)) && \
    (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)
#define HAMILTON_BATCH_SIMD 1
#include <immintrin.h>
#else
#define HAMILTON_BATCH_SIMD 0
#endif

namespace hamilton {

namespace detail {

#if HAMILTON_BATCH_SIMD
// One SIMD register of T (GCC/Clang vector extensions: element-wise operators, scalar
// operands broadcast), its integer mask type, the one operation the extensions do not
// provide, the square root (sqrtps/sqrtpd: correctly rounded, as std::sqrt), and the
// transposition between `width` quaternions in storage order (x, y, z, w each) and one
// register per component. Floats use 4 lanes (SSE, also under AVX: the 8-lane
// transposition costs more than it gains here); doubles 2 (SSE2) or 4 (AVX).
// (One explicit type per case: GCC ignores vector_size on a dependent alias template.)
template <class T, std::size_t N>
struct VecOf;
template <>
struct VecOf<float, 4> {
  using type = float __attribute__((vector_size(16)));
};
template <>
struct VecOf<int, 4> {
  using type = int __attribute__((vector_size(16)));
};
template <>
struct VecOf<double, 2> {
  using type = double __attribute__((vector_size(16)));
};
template <>
struct VecOf<long long, 2> {
  using type = long long __attribute__((vector_size(16)));
};
#if defined(__AVX__)
template <>
struct VecOf<double, 4> {
  using type = double __attribute__((vector_size(32)));
};
template <>
struct VecOf<long long, 4> {
  using type = long long __attribute__((vector_size(32)));
};
#endif
template <class T, std::size_t N>
using Vec = typename VecOf<T, N>::type;

// The 4 x 4 transposition (its own inverse): rows r to columns c.
template <class V>
inline void transpose4(const V& r0, const V& r1, const V& r2, const V& r3, V& c0, V& c1, V& c2, V& c3) noexcept {
  const V t0 = __builtin_shufflevector(r0, r1, 0, 4, 1, 5);  // x0 x1 y0 y1
  const V t1 = __builtin_shufflevector(r2, r3, 0, 4, 1, 5);  // x2 x3 y2 y3
  const V t2 = __builtin_shufflevector(r0, r1, 2, 6, 3, 7);  // z0 z1 w0 w1
  const V t3 = __builtin_shufflevector(r2, r3, 2, 6, 3, 7);  // z2 z3 w2 w3
  c0 = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);
  c1 = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);
  c2 = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);
  c3 = __builtin_shufflevector(t2, t3, 2, 3, 6, 7);
}

template <class T, std::size_t W>
struct PackBase;
template <class T>
struct PackBase<T, 4> {
  using V = Vec<T, 4>;
  static constexpr std::size_t width = 4;
  static void load(const void* p, V& x, V& y, V& z, V& w) noexcept {
    V r[4];
    std::memcpy(r, p, sizeof r);
    transpose4(r[0], r[1], r[2], r[3], x, y, z, w);
  }
  static void store(void* p, const V& x, const V& y, const V& z, const V& w) noexcept {
    V r[4];
    transpose4(x, y, z, w, r[0], r[1], r[2], r[3]);
    std::memcpy(p, r, sizeof r);
  }
};
template <class T>
struct PackBase<T, 2> {
  using V = Vec<T, 2>;
  static constexpr std::size_t width = 2;
  static void load(const void* p, V& x, V& y, V& z, V& w) noexcept {
    V r[4];  // x0 y0 | z0 w0 | x1 y1 | z1 w1
    std::memcpy(r, p, sizeof r);
    x = __builtin_shufflevector(r[0], r[2], 0, 2);
    y = __builtin_shufflevector(r[0], r[2], 1, 3);
    z = __builtin_shufflevector(r[1], r[3], 0, 2);
    w = __builtin_shufflevector(r[1], r[3], 1, 3);
  }
  static void store(void* p, V x, V y, V z, V w) noexcept {
    const V r[4] = {__builtin_shufflevector(x, y, 0, 2), __builtin_shufflevector(z, w, 0, 2),
                    __builtin_shufflevector(x, y, 1, 3), __builtin_shufflevector(z, w, 1, 3)};
    std::memcpy(p, r, sizeof r);
  }
};

template <class T>
struct Pack;
template <>
struct Pack<float> : PackBase<float, 4> {
  using M = Vec<int, 4>;
  using I = int;
  static V sqrt(V v) noexcept { return reinterpret_cast<V>(_mm_sqrt_ps(reinterpret_cast<__m128>(v))); }
};
#if defined(__AVX__)
template <>
struct Pack<double> : PackBase<double, 4> {
  using M = Vec<long long, 4>;
  using I = long long;
  static V sqrt(V v) noexcept { return reinterpret_cast<V>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v))); }
};
#else
template <>
struct Pack<double> : PackBase<double, 2> {
  using M = Vec<long long, 2>;
  using I = long long;
  static V sqrt(V v) noexcept { return reinterpret_cast<V>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v))); }
};
#endif

// The coefficients c broadcast to registers, at compile time (loading and broadcasting
// each scalar inside the kernel costs GCC two instructions per coefficient).
template <class V, class T, std::size_t N>
constexpr std::array<V, N> splat(const T (&c)[N]) noexcept {
  std::array<V, N> r{};
  for (std::size_t i = 0; i < N; ++i) r[i] = V{} + c[i];
  return r;
}

// slerp(a[i], b[i], t[i]) for the `width` elements from i: detail::slerp_short_poly
// with its operations in its order, one element per lane. Lanes where that is not what
// slerp does (t not in (0, 1); |b' - a|^2 outside the range where slerp takes the plain
// norm, which covers zero, tiny, NaN and inf) are redone with slerp itself.
template <class T>
inline void slerp_lanes(const UnitQuaternion<T>* a, const UnitQuaternion<T>* b, const T* t,
                        UnitQuaternion<T>* out) noexcept {
  using P = Pack<T>;
  using V = typename P::V;
  using M = typename P::M;
  using C = SlerpPolys<T>;
  constexpr std::size_t W = P::width;
  static constexpr auto atan_t = splat<V>(C::atan);
  static constexpr auto sinc_t = splat<V>(C::sinc);
  static constexpr auto cos_t = splat<V>(C::cos);
  // Read through pointers the optimiser cannot see through (an empty asm), so that GCC
  // uses the tables as memory operands instead of rebuilding each uniform constant from
  // a scalar (movsd + unpcklpd per coefficient). No instruction is emitted for this.
  const auto* atan_p = &atan_t;
  const auto* sinc_p = &sinc_t;
  const auto* cos_p = &cos_t;
  __asm__("" : "+r"(atan_p), "+r"(sinc_p), "+r"(cos_p));
  const auto& atan_c = *atan_p;
  const auto& sinc_c = *sinc_p;
  const auto& cos_c = *cos_p;
  V ax, ay, az, aw, bx, by, bz, bw, tv;
  P::load(a, ax, ay, az, aw);
  P::load(b, bx, by, bz, bw);
  std::memcpy(&tv, t, sizeof tv);
  // The side of the double cover: b' = -b where a.b < 0, by flipping sign bits.
  const V ab = aw * bw + ax * bx + ay * by + az * bz;
  const M sign_bit = M{} + std::numeric_limits<typename P::I>::min();
  const M flip = (ab < T(0)) & sign_bit;
  const V cw = reinterpret_cast<V>(reinterpret_cast<M>(bw) ^ flip);
  const V cx = reinterpret_cast<V>(reinterpret_cast<M>(bx) ^ flip);
  const V cy = reinterpret_cast<V>(reinterpret_cast<M>(by) ^ flip);
  const V cz = reinterpret_cast<V>(reinterpret_cast<M>(bz) ^ flip);
  const V dw = cw - aw, dx = cx - ax, dy = cy - ay, dz = cz - az;
  const V d2 = dx * dx + dy * dy + dz * dz + dw * dw;  // storage order, as squared_norm()
  const V d = P::sqrt(d2);
  const V e = P::sqrt(T(4) - d2);
  const V de = d * e;
  const V inv = T(1) / ((T(2) + e) * de);
  const V r = d * (de * inv);
  const V inv_s = T(2) * (T(2) + e) * inv;
  const V theta = T(4) * r * poly(atan_c, r * r);
  const V x = tv * theta;
  const V x2 = x * x;
  const V k = x * poly(sinc_c, x2) * inv_s;
  const V c = poly(cos_c, x2);
  const V h = (d * d) / T(2);  // as slerp_short_poly: the square of the rounded norm
  const V qw = aw * c + (dw + aw * h) * k;
  const V qx = ax * c + (dx + ax * h) * k;
  const V qy = ay * c + (dy + ay * h) * k;
  const V qz = az * c + (dz + az * h) * k;
  const V n2 = qx * qx + qy * qy + qz * qz + qw * qw;
  const V f = T(1.5) - T(0.5) * n2;
  constexpr T lowest_safe = std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon();
  const M ok = (tv > T(0)) & (tv < T(1)) & (d2 >= lowest_safe) & (d2 <= std::numeric_limits<T>::max());
  P::store(out, qx * f, qy * f, qz * f, qw * f);
  // The rare lanes outside the kernel's domain, after the store (so that out may be a).
  bool all_ok = true;
  for (std::size_t l = 0; l < W; ++l) all_ok = all_ok && ok[l] != 0;
  if (!all_ok) {
    for (std::size_t l = 0; l < W; ++l) {
      if (ok[l] == 0) {
        out[l] = slerp(UnitQuaternion<T>::unchecked(Quaternion<T>{aw[l], ax[l], ay[l], az[l]}),
                       UnitQuaternion<T>::unchecked(Quaternion<T>{bw[l], bx[l], by[l], bz[l]}), tv[l]);
      }
    }
  }
}
static_assert(sizeof(UnitQuaternion<float>) == 4 * sizeof(float) && std::is_trivially_copyable_v<UnitQuaternion<float>>);
static_assert(sizeof(UnitQuaternion<double>) == 4 * sizeof(double) && std::is_trivially_copyable_v<UnitQuaternion<double>>);
#endif

}  // namespace detail

namespace batch {

/// out[i] = hamilton::slerp(a[i], b[i], t[i]) for every i, vectorised across i (see the
/// top of this header). The four spans have the same length (checked: only the common
/// length is processed). out may alias a or b element for element (out.data() ==
/// a.data()), not with an offset.
template <class T>
constexpr void slerp(std::span<const UnitQuaternion<T>> a, std::span<const UnitQuaternion<T>> b,
                     std::span<const T> t, std::span<UnitQuaternion<T>> out) noexcept {
  std::size_t n = a.size();
  if (b.size() < n) n = b.size();
  if (t.size() < n) n = t.size();
  if (out.size() < n) n = out.size();
  std::size_t i = 0;
#if HAMILTON_BATCH_SIMD
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (!std::is_constant_evaluated()) {
      constexpr std::size_t W = detail::Pack<T>::width;
      for (; i + W <= n; i += W) detail::slerp_lanes(a.data() + i, b.data() + i, t.data() + i, out.data() + i);
    }
  }
#endif
  for (; i < n; ++i) out[i] = hamilton::slerp(a[i], b[i], t[i]);
}

}  // namespace batch

}  // namespace hamilton

#endif  // HAMILTON_BATCH_HPP
