// hamilton/detail/slerp_kernel.hpp - the slerp kernels: the great-circle arc with
// trigonometric calls (constant evaluation, t outside (0, 1), the longer arc) and the
// polynomial one, written once over a scalar or a SIMD register type so that slerp and
// batch::slerp give the same bits.
#ifndef HAMILTON_DETAIL_SLERP_KERNEL_HPP
#define HAMILTON_DETAIL_SLERP_KERNEL_HPP

#include <array>
#include <bit>
#include <cstddef>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/detail/norm.hpp"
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
  if (s == T(0) && d <= e) {
    // a == b: a itself (p is zero), formed so that autodiff scalars keep the derivative
    // t p' in b, which the angle (|p| has no derivative at 0) cannot carry.
    return UnitQuaternion<T>(a + p * t);
  }
  T theta = math::atan2(s, dot(a, b));
  if (s == T(0)) {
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
  const T k = s == T(0) ? t : sc.sin / s;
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

// The polynomial sum c[i] u^i. U is T, or a SIMD register of T (batch.hpp, which passes
// coefficients already broadcast to registers, as a std::array).
template <class T, std::size_t N, class U>
HAMILTON_HOST_DEVICE constexpr U poly(const T (&c)[N], U u) noexcept {
  static_assert(N >= 2);
  return estrin<0, N>(c, u);
}
template <class V, std::size_t N>
HAMILTON_HOST_DEVICE constexpr V poly(const std::array<V, N>& c, V u) noexcept {
  static_assert(N >= 2);
  return estrin<0, N>(c, u);
}

// The arithmetic of the shorter-arc slerp without trigonometric calls, on components in
// storage order (x, y, z, w), for U = T or a SIMD register of T (the scalar type) (batch.hpp, one
// element per lane, so that both give the same bits). Given a, diff = b' - a (b' on a's side), d =
// |diff| > 0, n2 = the plain sum of squares of diff, t in (0, 1), the polynomial tables and a
// square root: theta = 4 atan(d / (2 + e)) with e = |a + b'| (tan(theta/4) by the half-angle
// formula, at most tan(pi/8)), and sin(t theta), cos(t theta) for t theta in [0, pi/2] from the
// polynomials; q receives the renormalised result.
template <class T, class U, class Polys, class Sqrt>
HAMILTON_HOST_DEVICE constexpr void slerp_poly_core(const U (&a)[4], const U (&diff)[4], U d, U n2,
                                                    U t, const Polys& p, Sqrt sqrt,
                                                    U (&q)[4]) noexcept {
  // |a + b'| from |a + b'|^2 + |b' - a|^2 = 2 |a|^2 + 2 |b'|^2 = 4: at least sqrt(2) on
  // the shorter arc, so the subtraction loses nothing; independent of d's square root.
  const U e = sqrt(T(4) - n2);
  // One division for both quotients: r = d / (2 + e) and 1 / sin(theta) = 2 / (d e).
  const U de = d * e;
  const U inv = T(1) / ((T(2) + e) * de);
  const U r = d * (de * inv);  // de * inv = 1 / (2 + e), about 1/4: no underflow
  const U inv_s = T(2) * (T(2) + e) * inv;
  const U theta = T(4) * r * poly(p.atan, r * r);
  const U x = t * theta;
  const U x2 = x * x;
  const U k = x * poly(p.sinc, x2) * inv_s;  // sin(t theta) / sin(theta)
  const U c = poly(p.cos, x2);
  // The unit direction of b' orthogonal to a, times sin(theta), is diff + a d^2 / 2; d^2
  // from the rounded d (underflow is harmless in this correction term).
  const U h = (d * d) / T(2);
  for (int i = 0; i < 4; ++i) q[i] = a[i] * c + (diff[i] + a[i] * h) * k;
  // |q| = 1 + delta with delta of a few ulp: 1/sqrt(|q|^2) = 3/2 - |q|^2/2 + O(delta^2),
  // so one Newton step from 1 renormalises to rounding without a square root or a
  // division. The sum in storage order, as squared_norm().
  const U f = T(1.5) - T(0.5) * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (U& qi : q) qi = qi * f;
}

// The shorter-arc slerp for 0 < t < 1 and a.b >= 0 without trigonometric calls:
// slerp_poly_core. Below |b' - a|^2 = min/eps (|b' - a| < 3e-16 for float, 1e-146 for
// double) the chord itself, a + t (b' - a), normalised: sin(t theta)/sin(theta) differs
// from t by a relative theta^2/6 < 1e-31 there, far below rounding, and the kernel's
// 1/(d e) would overflow for subnormal d (a 1e-42 gap in float).
// Pure arithmetic, so the same at compile time and at run time when the compiler does
// not fuse multiply-adds (-ffp-contract=off; with contraction the two differ by a few
// ulp).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_short_poly(const Quaternion<T>& a,
                                                                  const Quaternion<T>& b,
                                                                  T t) noexcept {
  const Quaternion<T> diff = b - a;
  const T d = diff.norm();
  if (d == T(0)) return UnitQuaternion<T>::unchecked(a);
  if (!(diff.squared_norm() >= lowest_safe_squared_norm<T>()))
    return UnitQuaternion<T>(a + diff * t);
  const T av[4] = {a.x(), a.y(), a.z(), a.w()};
  const T dv[4] = {diff.x(), diff.y(), diff.z(), diff.w()};
  T q[4];
#if defined(__CUDA_ARCH__)
  // Device code cannot read a host class's static arrays, only copy them in a constant
  // expression: the tables as members of a local constant.
  constexpr SlerpPolysCopy<T> polys{};
#else
  constexpr SlerpPolys<T> polys{};
#endif
  slerp_poly_core<T>(
      av, dv, d, diff.squared_norm(), t, polys, [](T v) { return math::sqrt(v); }, q);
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
