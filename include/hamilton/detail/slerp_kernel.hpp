// SPDX-License-Identifier: MIT
// hamilton/detail/slerp_kernel.hpp - the slerp kernels: the great-circle arc with
// trigonometric calls (constant evaluation, t outside (0, 1), the longer arc) and the
// polynomial one, written once over a scalar or a SIMD register type so that slerp and
// batch::slerp give the same bits.
#ifndef HAMILTON_DETAIL_SLERP_KERNEL_HPP
#define HAMILTON_DETAIL_SLERP_KERNEL_HPP

#include <array>
#include <bit>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "hamilton/config.hpp"
#include "hamilton/detail/simd.hpp"
#include "hamilton/detail/slerp_tables.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton::detail {

// The great-circle arc from a to b (unit 4-vectors, any angle between them), at t.
// With p the part of b orthogonal to a and theta = atan2(|p|, a.b), slerp = cos(t theta) a + sin(t
// theta) p / |p|: nothing cancels for nearby or nearly opposite inputs, nothing divides by a
// vanishing sine (for a == b the result is a; for b == -a there is no arc and a perpendicular one
// is used), and the result is renormalised so that it is unit to rounding.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_arc(const Quaternion<T>& a,
                                                           const Quaternion<T>& b, T t) noexcept {
  const Quaternion<T> diff = b - a;
  const Quaternion<T> sum = a + b;
  const T d = diff.norm();  // scaled: no underflow for tiny angles
  const T e = sum.norm();
  // The direction of b orthogonal to a: the projection of whichever of b - a and b + a
  // is the smaller, v - a (a.v) / (a.a). Its products are small, so nothing cancels near
  // a == b nor near a == -b, and it is orthogonal to a even where |a| and |b| differ from
  // 1 in the last bit (which the identity a.b = 1 - d^2/2 would not forgive there).
  const Quaternion<T>& v = d <= e ? diff : sum;
  Quaternion<T> p = v - a * (dot(a, v) / a.squared_norm());
  T s = p.norm();
  // theta = atan2(|p|, a.b): well conditioned at both ends, also when |a| and |b| are 1
  // only to rounding (2 atan2(d, e) is not, next to b == -a).
  if (math::detail::exactly_equal(s, T(0)) && d <= e) {
    // a == b: a itself (p is zero), formed so that autodiff scalars keep the derivative
    // t p' in b, which the angle (|p| has no derivative at 0) cannot carry.
    return UnitQuaternion<T>(a + p * t);
  }
  T theta = math::atan2(s, dot(a, b));
  if (math::detail::exactly_equal(s, T(0))) {
    // b == -a: every great circle through a and -a is an arc; take the one through
    // a * i, which is perpendicular to a, so the motion is about a's own x axis.
    p = a * Quaternion<T>{T(0), T(1), T(0), T(0)};
    s = T(1);
    theta = math::constants<T>::pi();
  }
  T x = t * theta;
  if constexpr (math::StandardFloat<T>) {
    if (!(math::abs(x) <= math::constants<T>::max()) && math::abs(t) <= math::constants<T>::max() &&
        theta > T(0)) {
      // A finite t so large that t theta overflows (t = -2.6e38 in float, say): the
      // motion is periodic in t with period 2 pi / theta, and fmod is
      // exact. (At that size the ulp of t already spans many periods: any phase is as
      // good as the input.)
      x = std::fmod(t, T(2) * math::constants<T>::pi() / theta) * theta;
    }
  }
  const auto sc = math::sin_cos(x);
  // For s == 0 with a == b the limit sin(t theta) / sin(theta) is t, and p is 0 anyway.
  const T k = math::detail::exactly_equal(s, T(0)) ? t : sc.sin / s;
  return UnitQuaternion<T>(a * sc.cos + p * k);
}

// u^(2^K) by squaring (the same expressions wherever used, so compilers share them).
template <std::size_t K, class U>
HAMILTON_HOST_DEVICE constexpr U pow2k(U u) noexcept {
  if constexpr (K == 0) {
    return u;
  } else {
    const U p = pow2k<K - 1>(u);
    return p * p;
  }
}

// Estrin's scheme for c[Lo] + c[Lo+1] u + ... + c[Lo+Len-1] u^(Len-1): the lower half
// plus u^m times the upper half (m the largest power of two below Len), recursively, so
// the dependency chain is about log2(Len) multiply-adds deep instead of Len. Latency is
// what limits slerp, in the per-element and in the batch form.
template <std::size_t Lo, std::size_t Len, class C, class U>
HAMILTON_HOST_DEVICE constexpr U estrin(const C& c, U u) noexcept {
  if constexpr (Len == 1) {
    return U{} + c[Lo];  // U{} + : a scalar or a broadcast register
  } else {
    constexpr std::size_t m = std::bit_floor(Len - 1);
    constexpr auto k = static_cast<std::size_t>(std::countr_zero(m));
    return estrin<Lo, m>(c, u) + pow2k<k>(u) * estrin<Lo + m, Len - m>(c, u);
  }
}

// The same sums level by level, for constant evaluation: level 0 pairs c[2i] + u c[2i+1],
// level j pairs its inputs with u^(2^j), an odd last input is carried up unchanged. This is
// the tree of estrin() above (its left part at every split is the largest power of two
// below the length, which is what bottom-up pairing gives), with the same operands, powers
// and roundings, the U{} + of its one-coefficient leaves included; but each level is one
// expression, where the recursion costs constant evaluation a call per node (each call
// counts against the step limits).
template <class U, std::size_t N>
struct EstrinRow {  // a plain array: std::array's operator[] would cost a call per access
  U v[N];
};
// Leaves: the inputs are the coefficients, each taken as U{} + c[i] as estrin() takes one
// coefficient (a conditional in the expression, not a call, which would cost a step).
template <bool Leaves, std::size_t N, class C, class U, std::size_t... I>
HAMILTON_HOST_DEVICE constexpr EstrinRow<U, sizeof...(I)> estrin_level(
    const C (&c)[N], U p, std::index_sequence<I...> /*indices*/) noexcept {
  return {{(2 * I + 1 < N ? (Leaves ? U{} + c[2 * I] : U(c[2 * I])) +
                                p * (Leaves ? U{} + c[2 * I + 1 < N ? 2 * I + 1 : 0]
                                            : U(c[2 * I + 1 < N ? 2 * I + 1 : 0]))
                          : (Leaves ? U{} + c[2 * I] : U(c[2 * I])))...}};
}
template <bool Leaves, std::size_t N, class C, class U>
HAMILTON_HOST_DEVICE constexpr U estrin_levels(const C (&c)[N], U p) noexcept {
  if constexpr (N == 1) {
    return c[0];  // reached only from a level's results
  } else if constexpr (N == 2) {
    return (Leaves ? U{} + c[0] : U(c[0])) + p * (Leaves ? U{} + c[1] : U(c[1]));
  } else {
    return estrin_levels<false>(
        estrin_level<Leaves>(c, p, std::make_index_sequence<(N + 1) / 2>{}).v, p * p);
  }
}

// The polynomial sum c[i] u^i. U is T, or a SIMD register of T (batch.hpp, which passes
// coefficients already broadcast to registers, as a std::array).
template <class T, std::size_t N, class U>
HAMILTON_HOST_DEVICE constexpr U poly(const T (&c)[N], U u) noexcept {
  static_assert(N >= 2);
  if (std::is_constant_evaluated()) return estrin_levels<true>(c, u);
  return estrin<0, N>(c, u);
}
template <class V, std::size_t N>
HAMILTON_HOST_DEVICE constexpr V poly(const std::array<V, N>& c, V u) noexcept {
  static_assert(N >= 2);
  return estrin<0, N>(c, u);
}

// The arithmetic of the shorter-arc slerp without trigonometric calls, square roots or
// divisions, on components in storage order (x, y, z, w), for U = T or a SIMD register of T
// (batch.hpp, one element per lane, so that both give the same bits). Given unit a, diff =
// b' - a with b' = +-b on a's side (a.b' >= 0), w = |diff|^2 (the plain sum, pairwise in storage
// order) and t in (0, 1):
// - the angle between a and b' is theta = 2 asin(sqrt(w)/2) in [0, pi/2], and
//   theta^2 = w angle2(w);
// - slerp = a cos(t theta) + (b' - a cos(theta)) sin(t theta) / sin(theta), and since
//   b' - a cos(theta) = diff + a w/2, slerp = a (cos(t theta) + k w/2) + diff k with
//   k = sin(t theta) / sin(theta) = t sinc(t theta) inv_sinc(w).
// Every term is accurate relative to its size: nothing cancels, nothing divides, and near
// a == b' the result is a plus the small step diff k, so that small angles keep their
// relative accuracy (down to subnormal gaps). q receives the result renormalised by one Newton
// step, except for w == 0 (b' == a, or a gap whose squares underflow), where it is a + diff k
// itself: a exactly for b' == a.
template <class T, class U, class Polys, class Select>
HAMILTON_HOST_DEVICE constexpr void slerp_poly_core(const U (&a)[4], const U (&diff)[4], U w, U t,
                                                    const Polys& p, Select select,
                                                    U (&q)[4]) noexcept {
  const U theta2 = w * poly(p.angle2, w);
  const U u = (t * t) * theta2;
  const U k = (t * poly(p.sinc, u)) * poly(p.inv_sinc, w);
  const U g = poly(p.cos, u) + k * (w * T(0.5));
  q[0] = a[0] * g + diff[0] * k;  // written out, not a loop: see estrin_levels
  q[1] = a[1] * g + diff[1] * k;
  q[2] = a[2] * g + diff[2] * k;
  q[3] = a[3] * g + diff[3] * k;
  // |q| = 1 + delta with delta of a few ulp: 1/sqrt(|q|^2) = 3/2 - |q|^2/2 + O(delta^2),
  // so one Newton step from 1 renormalises to rounding without a square root or a
  // division. The sum in storage order, as squared_norm().
  const U f = T(1.5) - T(0.5) * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const U scale = select(math::detail::exactly_equal(w, T(0)), U{} + T(1), f);
  q[0] = q[0] * scale;
  q[1] = q[1] * scale;
  q[2] = q[2] * scale;
  q[3] = q[3] * scale;
}

#if HAMILTON_SIMD
// The tables of slerp_short_poly_simd: angle2 and inv_sinc side by side in the two lanes of a
// register, and sinc and cos.
template <class T>
struct PairedSlerpPolys {
  using V = Vec<T, 2>;
  static_assert(std::size(SlerpPolys<T>::angle2) == std::size(SlerpPolys<T>::inv_sinc));
  static_assert(std::size(SlerpPolys<T>::sinc) == std::size(SlerpPolys<T>::cos));
  static constexpr std::size_t nw = std::size(SlerpPolys<T>::angle2);
  static constexpr std::size_t nu = std::size(SlerpPolys<T>::sinc);
  template <std::size_t N>
  static constexpr std::array<V, N> pair(const T (&lo)[N], const T (&hi)[N]) noexcept {
    std::array<V, N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = V{lo[i], hi[i]};
    return r;
  }
  std::array<V, nw> w = pair(SlerpPolys<T>::angle2, SlerpPolys<T>::inv_sinc);
  std::array<V, nu> u = pair(SlerpPolys<T>::sinc, SlerpPolys<T>::cos);
};

// slerp_short_poly at run time: slerp_poly_core's operations in the same order, so the same
// bits, with the components in one register, each pair of polynomials in the lanes of another,
// and both sides of the double cover formed at once (b - a and -b - a, selected by the sign of
// dot(a, b) when it is known): about half the instructions, and a shorter chain.
template <class T>
inline UnitQuaternion<T> slerp_short_poly_simd(const Quaternion<T>& a, const Quaternion<T>& b,
                                               T t) noexcept {
  using V2 = Vec<T, 2>;
  using V4 = Vec<T, 4>;
  static constexpr PairedSlerpPolys<T> polys{};
  V4 av, bv;
  std::memcpy(&av, a.data(), sizeof av);
  std::memcpy(&bv, b.data(), sizeof bv);
  const V4 ab = av * bv;
  const V4 dm = bv - av, dp = -bv - av;
  const V4 m2 = dm * dm, p2 = dp * dp;
  // Both sums of squares at once, (d0^2 + d1^2) + (d2^2 + d3^2) for each side.
  const V4 h =
      __builtin_shufflevector(m2, p2, 0, 2, 4, 6) + __builtin_shufflevector(m2, p2, 1, 3, 5, 7);
  const bool flip = ab[3] + ab[0] + ab[1] + ab[2] < T(0);  // dot(a, b) < 0
  const V4 diff = flip ? dp : dm;
  const T w = flip ? h[2] + h[3] : h[0] + h[1];
  const V2 pw = poly(polys.w, V2{w, w});
  const T theta2 = w * pw[0];
  const T u = (t * t) * theta2;
  const V2 pu = poly(polys.u, V2{u, u});
  const T k = (t * pu[0]) * pw[1];
  const T g = pu[1] + k * (w * T(0.5));
  V4 q = av * g + diff * k;
  const V4 q2 = q * q;
  const T f = T(1.5) - T(0.5) * (q2[0] + q2[1] + q2[2] + q2[3]);
  q = q * (math::detail::exactly_equal(w, T(0)) ? T(1) : f);
  Quaternion<T> r;
  std::memcpy(r.data(), &q, sizeof q);
  return UnitQuaternion<T>::unchecked(r);
}
#endif

// The shorter-arc slerp for 0 < t < 1 without trigonometric calls: slerp_poly_core, b as
// given (the side of the double cover is chosen here, by dot(a, b) < 0 as everywhere). Pure
// arithmetic, so the same at compile time and at run time when the compiler does not fuse
// multiply-adds (-ffp-contract=off; with contraction the two differ by a few ulp).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_short_poly(const Quaternion<T>& a,
                                                                  const Quaternion<T>& b,
                                                                  T t) noexcept {
#if HAMILTON_SIMD
  if (!std::is_constant_evaluated()) return slerp_short_poly_simd(a, b, t);
#endif
  // The components through data() (x, y, z, w), once: in constant evaluation every
  // accessor call counts against the step limits. The sign test is dot(a, b) < 0, in
  // dot()'s order.
  const T* pa = a.data();
  const T* pb = b.data();
  const T sign =
      pa[3] * pb[3] + pa[0] * pb[0] + pa[1] * pb[1] + pa[2] * pb[2] < T(0) ? T(-1) : T(1);
  const T av[4] = {pa[0], pa[1], pa[2], pa[3]};
  const T dv[4] = {pb[0] * sign - av[0], pb[1] * sign - av[1], pb[2] * sign - av[2],
                   pb[3] * sign - av[3]};
  const T w = (dv[0] * dv[0] + dv[1] * dv[1]) + (dv[2] * dv[2] + dv[3] * dv[3]);
  T q[4];
#if defined(__CUDA_ARCH__)
  // Device code cannot read a host class's static arrays, only copy them in a constant
  // expression: the tables as members of a local constant.
  constexpr SlerpPolysCopy<T> polys{};
#else
  constexpr SlerpPolys<T> polys{};
#endif
  slerp_poly_core<T>(
      av, dv, w, t, polys, [](bool c, T x, T y) { return c ? x : y; }, q);
  return UnitQuaternion<T>::unchecked(Quaternion<T>{q[3], q[0], q[1], q[2]});
}

// q or -q, whichever is on ref's side of the double cover (ref.q >= 0).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> on_side_of(const UnitQuaternion<T>& ref,
                                                            const UnitQuaternion<T>& q) noexcept {
  return dot(ref, q) < T(0) ? -q : q;
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_SLERP_KERNEL_HPP
