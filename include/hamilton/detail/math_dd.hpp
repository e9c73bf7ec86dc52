// SPDX-License-Identifier: MIT
// hamilton/detail/math_dd.hpp - the arithmetic under math.hpp's constant-evaluation paths: NaN and
// infinity tests, exact power-of-two scaling, Dekker's double-T ("dd") arithmetic and the
// correctly rounded square root.
#ifndef HAMILTON_DETAIL_MATH_DD_HPP
#define HAMILTON_DETAIL_MATH_DD_HPP

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "hamilton/config.hpp"

namespace hamilton::math::detail {

using L = long double;

// The one source of NaN and infinity in hamilton, for the standard floating types
// (math::constants<T> converts them for other scalars).
template <class T>
HAMILTON_HOST_DEVICE constexpr T quiet_nan() noexcept {
  return std::numeric_limits<T>::quiet_NaN();
}
template <class T>
HAMILTON_HOST_DEVICE constexpr T infinity() noexcept {
  return std::numeric_limits<T>::infinity();
}
// a == b, exactly. hamilton's exact floating-point comparisons are deliberate (a zero or an
// infinity that selects a limit, a parameter at an end point, operator== of the value
// types), so they are written with this function, and -Wfloat-equal, which flags every
// == on floating point, is silenced here alone rather than in users' builds. The result is
// a == b's own type: bool for scalars, a lane mask for SIMD registers (slerp_kernel.hpp).
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
template <class A, class B>
HAMILTON_HOST_DEVICE constexpr auto exactly_equal(const A& a, const B& b) noexcept {
  return a == b;
}
template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_nan(T x) noexcept {
  return x != x;  // NOLINT(misc-redundant-expression): the NaN test that is constexpr
}
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic pop
#endif
template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_inf(T x) noexcept {
  return exactly_equal(x, infinity<T>()) || exactly_equal(x, -infinity<T>());
}

// copysign in constant evaluation. GCC and Clang both evaluate __builtin_copysign* at
// compile time; it is the only portable way to read the sign of a zero in a constant
// expression (std::bit_cast of an x87 long double is rejected by Clang).
template <class T>
HAMILTON_HOST_DEVICE constexpr T copysign_ce(T magnitude, T sign) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    return __builtin_copysignf(magnitude, sign);
  } else if constexpr (std::is_same_v<T, double>) {
    return __builtin_copysign(magnitude, sign);
  } else {
    return __builtin_copysignl(magnitude, sign);
  }
}

template <class T>
HAMILTON_HOST_DEVICE constexpr bool sign_bit(T x) noexcept {
  return copysign_ce(T(1), x) < T(0);
}

// 2^k for 0 <= k < 64, exactly.
template <class T>
HAMILTON_HOST_DEVICE constexpr T pow2_small(int k) noexcept {
  return static_cast<T>(std::uint64_t{1} << k);
}

// Veltkamp's splitting constant 2^ceil(p/2) + 1 for a p-bit significand.
template <class T>
HAMILTON_HOST_DEVICE constexpr T split_constant() noexcept {
  constexpr int p = std::numeric_limits<T>::digits;
  return pow2_small<T>((p + 1) / 2) + T(1);
}

// ---------------------------------------------------------------------------------------
// Error-free transformations and double-T arithmetic (Dekker 1971; Knuth TAOCP 4.2.2).
// A dd value is hi + lo with |lo| <= ulp(hi)/2.

template <class T>
struct dd {
  T hi;
  T lo;
};

// HAMILTON_OPAQUE(x) is x, with its value hidden from the optimiser at run time in builds
// that let the compiler reassociate (-ffast-math defines __FAST_MATH__; GCC's
// -fassociative-math alone defines __ASSOCIATIVE_MATH__). Reassociation turns (a + b) - a
// into b and so every error term below into zero; an empty asm statement that reads and
// writes x forces each rounding to happen where it is written. x is a float or a double
// (kept in a register) or a long double (x87: through memory); class types (autodiff
// scalars) pass through. In other builds the macro is x itself: no code, and no
// evaluation steps in constant expressions.
#if (defined(__FAST_MATH__) || defined(__ASSOCIATIVE_MATH__)) && !defined(__CUDA_ARCH__) && \
    defined(__GNUC__)
template <class T>
constexpr T opaque(T x) noexcept {
  if (!std::is_constant_evaluated()) {
    if constexpr (std::is_class_v<T>) {
      // nothing to hide: no error-free transformation runs on these
    } else if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
#if defined(__x86_64__)
      asm("" : "+x"(x));  // an SSE register
#elif defined(__aarch64__)
      asm("" : "+w"(x));  // a SIMD/FP register
#else
      asm("" : "+m"(x));
#endif
    } else {
      asm("" : "+m"(x));
    }
  }
  return x;
}
#define HAMILTON_OPAQUE(x) ::hamilton::math::detail::opaque(x)
#else
#define HAMILTON_OPAQUE(x) (x)
#endif

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> two_sum(T a, T b) noexcept {
  const T s = HAMILTON_OPAQUE(a + b);
  const T bb = HAMILTON_OPAQUE(s - a);
  return {s, HAMILTON_OPAQUE(a - HAMILTON_OPAQUE(s - bb)) + HAMILTON_OPAQUE(b - bb)};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> quick_two_sum(T a,
                                                   T b) noexcept {  // requires |a| >= |b| or a == 0
  const T s = HAMILTON_OPAQUE(a + b);
  return {s, b - HAMILTON_OPAQUE(s - a)};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> split(T a) noexcept {
  const T c = HAMILTON_OPAQUE(split_constant<T>() * a);
  const T hi = HAMILTON_OPAQUE(c - HAMILTON_OPAQUE(c - a));
  return {hi, a - hi};
}

// Exact product a*b = p + e (no fma: std::fma is not constexpr on Clang). Requires that
// a*b neither overflows nor underflows, which every caller here guarantees.
template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> two_prod(T a, T b) noexcept {
  const T p = HAMILTON_OPAQUE(a * b);
  const dd<T> as = split(a);
  const dd<T> bs = split(b);
  const T e1 = HAMILTON_OPAQUE(HAMILTON_OPAQUE(as.hi * bs.hi) - p);
  const T e2 = HAMILTON_OPAQUE(e1 + HAMILTON_OPAQUE(as.hi * bs.lo));
  const T e3 = HAMILTON_OPAQUE(e2 + HAMILTON_OPAQUE(as.lo * bs.hi));
  return {p, e3 + HAMILTON_OPAQUE(as.lo * bs.lo)};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> operator-(dd<T> a) noexcept {
  return {-a.hi, -a.lo};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> operator+(dd<T> a, dd<T> b) noexcept {
  dd<T> s = two_sum(a.hi, b.hi);
  const dd<T> t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return quick_two_sum(s.hi, s.lo);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> operator-(dd<T> a, dd<T> b) noexcept {
  return a + (-b);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> operator*(dd<T> a, dd<T> b) noexcept {
  dd<T> p = two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return quick_two_sum(p.hi, p.lo);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> operator/(dd<T> a, dd<T> b) noexcept {
  // Three quotient digits, each corrected against the exact remainder.
  const T q1 = a.hi / b.hi;
  dd<T> r = a - b * dd<T>{q1, T(0)};
  const T q2 = r.hi / b.hi;
  r = r - b * dd<T>{q2, T(0)};
  const T q3 = r.hi / b.hi;
  const dd<T> q = quick_two_sum(q1, q2);
  return q + dd<T>{q3, T(0)};
}

// p q - r t with exact products (Kahan's determinant trick with Dekker's product in place
// of fma): accurate to a few ulp of the result even when the two products nearly cancel.
template <class T>
HAMILTON_HOST_DEVICE constexpr T diff_of_products(T p, T q, T r, T t) noexcept {
  const dd<T> x = two_prod(p, q);
  const dd<T> y = two_prod(r, t);
  return HAMILTON_OPAQUE(x.hi - y.hi) + HAMILTON_OPAQUE(x.lo - y.lo);
}

// ---------------------------------------------------------------------------------------
// sqrt: Newton's iteration in long double on the significand, then the correctly rounded
// neighbour chosen by exact residuals in T.

// 2^k exactly, for any k from min_exponent - digits to max_exponent - 1.
template <class T>
HAMILTON_HOST_DEVICE constexpr T pow2_any(int k) noexcept {
  T p = T(1);
  while (k >= 30) {
    p *= pow2_small<T>(30);
    k -= 30;
  }
  while (k <= -30) {
    p /= pow2_small<T>(30);  // exact: powers of two down to denorm_min are representable
    k += 30;
  }
  return k >= 0 ? p * pow2_small<T>(k) : p / pow2_small<T>(-k);
}

// The exponent k with m in [2^(k-1), 2^k) for finite m > 0 (as std::frexp).
template <class T>
HAMILTON_HOST_DEVICE constexpr int binade_exponent(T m) noexcept {
  if (!std::is_constant_evaluated()) {
    int k = 0;
    std::frexp(m, &k);
    return k;
  }
  int k = 0;
  while (m >= pow2_small<T>(30)) {
    m /= pow2_small<T>(30);
    k += 30;
  }
  while (m < T(1) / pow2_small<T>(30)) {
    m *= pow2_small<T>(30);
    k -= 30;
  }
  while (m >= T(1)) {
    m /= T(2);
    ++k;
  }
  while (m < T(0.5)) {
    m *= T(2);
    --k;
  }
  return k;
}

// x * 2^k for any k with a single rounding (as std::ldexp): exact power-of-two steps
// while the value stays normal, then one multiplication by an exact power of two.
template <class T>
HAMILTON_HOST_DEVICE constexpr T scale2_any(T x, int k) noexcept {
  constexpr T big = pow2_small<T>(30);
  while (k > 30 &&
         (x < std::numeric_limits<T>::max() / big && x > -std::numeric_limits<T>::max() / big)) {
    x *= big;
    k -= 30;
  }
  const T floor_normal = std::numeric_limits<T>::min() * big;
  while (k < -30 && (x >= floor_normal || x <= -floor_normal)) {
    x /= big;
    k += 30;
  }
  if (k > std::numeric_limits<T>::max_exponent || exactly_equal(x, T(0))) {
    return exactly_equal(x, T(0)) ? x : (x > 0 ? infinity<T>() : -infinity<T>());
  }
  constexpr int lowest = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  if (k < lowest - 1) {  // the remaining factor is not representable: two steps
    x *= pow2_any<T>(lowest);
    k -= lowest;
    if (k < lowest) return x * T(0);
  }
  return x * pow2_any<T>(k);
}

// Where the dd series stop: a term below 2^-130 of the sum (or of 1) no longer changes
// a dd result (about 2^-128 relative).
inline constexpr L series_tolerance = pow2_any<L>(-130);

// The short constant-evaluation paths of float and double (sqrt here, sin and cos in
// math_series.hpp) work in long double and need it to carry at least 11 more bits than T,
// so that rounding the long double result to T is correct but for results within 2^-11
// ulp of a midpoint, and an IEEE long double (not IBM's double-double). Their point is the cost of
// a constant expression: a few dozen evaluation steps where the general paths take thousands
// (Clang's default limit is 2^20 steps per constant expression, GCC's 2^25 operations).
template <class T>
inline constexpr bool has_short_ce_path = [] {
  using TL = std::numeric_limits<T>;
  using LL = std::numeric_limits<L>;
  const bool narrow = std::is_same_v<T, float> || std::is_same_v<T, double>;
  return narrow && TL::is_iec559 && LL::is_iec559 && LL::digits >= TL::digits + 11;
}();

// The correctly rounded square root of m in [1, 4) from y, its long double approximation to
// within a few long double ulp (the general path below): among r = y rounded to T and its two
// neighbours, the one whose square is nearest m. The residual m - c^2 is exact: c^2 = p + e
// exactly, and m - p is exact by Sterbenz's lemma.
template <class T>
HAMILTON_HOST_DEVICE constexpr T nearest_root(T m, L y) noexcept {
  const T r = static_cast<T>(y);
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const T up = r + (r >= T(2) ? T(2) * eps : eps);
  const T down = r - (r > T(2) ? T(2) * eps : (r > T(1) ? eps : eps / T(2)));
  auto residual = [m](T c) {
    const dd<T> sq = two_prod(c, c);
    const T res = (m - sq.hi) - sq.lo;
    return res < T(0) ? -res : res;
  };
  const T res_r = residual(r), res_up = residual(up), res_down = residual(down);
  const T best = res_up < res_r ? up : r;
  return res_down < (res_up < res_r ? res_up : res_r) ? down : best;
}

#if !defined(__CUDA_ARCH__)
// sqrt of a finite x > 0 for has_short_ce_path types: the exponent and the significand
// from the bits, m = x 4^-k in [1, 4) (subnormal x scaled by 2^64 first), four Newton steps
// in long double from the chord (2 + m)/3 (relative errors 5.7e-2, 1.5e-3, 1.1e-6, 6e-13,
// then below 1e-24), and the exact scaling by 2^k. The last step leaves y within 2^-62 of
// sqrt(m) (that error plus two roundings of a 64-bit or wider long double), so y rounded
// to T is correctly rounded unless y lies within 2^-60 of the midpoint between two T
// values; only then is the side of the midpoint decided exactly, by the sign of m - mid^2
// (mid^2 as an exact long double pair, m - its high part exact by Sterbenz's lemma; mid^2
// never equals m, as it has more significant bits than T).
template <class T>
HAMILTON_HOST_DEVICE constexpr T sqrt_short(T x) noexcept {
  using U = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(U) == sizeof(T));
  constexpr int stored = std::numeric_limits<T>::digits - 1;
  constexpr int bias = std::numeric_limits<T>::max_exponent - 1;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const bool subnormal = x < std::numeric_limits<T>::min();
  const U bits = __builtin_bit_cast(U, subnormal ? x * (pow2_small<T>(32) * pow2_small<T>(32)) : x);
  const int e = static_cast<int>(bits >> stored) - bias;  // x (scaled) = 1.f 2^e
  const int k = (e - (e & 1)) / 2;                        // floor(e / 2)
  const T m = __builtin_bit_cast(
      T, (bits & ((U{1} << stored) - 1)) | (static_cast<U>(bias + e - 2 * k) << stored));
  const L ml = static_cast<L>(m);
  L y = (L(2) + ml) / L(3);
  y = (y + ml / y) / L(2);
  y = (y + ml / y) / L(2);
  y = (y + ml / y) / L(2);
  y = (y + ml / y) / L(2);
  T r = static_cast<T>(y);  // in [1, 2]
  const L above = static_cast<L>(r) + L(r >= T(2) ? eps : eps / T(2));
  const L below = static_cast<L>(r) - L(r > T(2) ? eps : (r > T(1) ? eps / T(2) : eps / T(4)));
  const L mid = y > static_cast<L>(r) ? above : below;
  const L gap = y > mid ? y - mid : mid - y;
  if (gap <= L(1) / (pow2_small<L>(60))) {
    const dd<L> sq = two_prod(mid, mid);
    const L beyond = (ml - sq.hi) - sq.lo;  // > 0: sqrt(m) > mid
    if (exactly_equal(mid, above) && beyond > L(0)) r += r >= T(2) ? T(2) * eps : eps;
    if (exactly_equal(mid, below) && beyond < L(0))
      r -= r > T(2) ? T(2) * eps : (r > T(1) ? eps : eps / T(2));
  }
  return r * __builtin_bit_cast(T, static_cast<U>(bias + (subnormal ? k - 32 : k)) << stored);
}
#endif

template <class T>
HAMILTON_HOST_DEVICE constexpr T sqrt_ce(T x) noexcept {
  if (is_nan(x)) return x;
  if (x < T(0)) return quiet_nan<T>();
  if (exactly_equal(x, T(0)) || exactly_equal(x, infinity<T>())) return x;  // keeps the sign of -0
#if !defined(__CUDA_ARCH__)
  if constexpr (has_short_ce_path<T>) return sqrt_short(x);
#endif
  // x = m * 4^k with m in [1, 4); every step is an exact power-of-two scaling.
  T m = x;
  int k = 0;
  const T big = pow2_small<T>(32) * pow2_small<T>(32);  // 2^64
  while (m >= big) {
    m /= big;
    k += 32;
  }
  while (m < T(1) / big) {
    m *= big;
    k -= 32;
  }
  while (m >= T(4)) {
    m /= T(4);
    ++k;
  }
  while (m < T(1)) {
    m *= T(4);
    --k;
  }
  // Newton from above converges monotonically; stop when it no longer decreases.
  const L ml = static_cast<L>(m);
  L y = (ml + L(1)) / L(2);
  for (int i = 0; i < 64; ++i) {
    const L next = (y + ml / y) / L(2);
    if (!(next < y)) break;
    y = next;
  }
  return scale2_any(nearest_root(m, y), k);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> sqrt_dd(dd<T> a) noexcept {  // requires a > 0
  const T y = sqrt_ce(a.hi);
  const dd<T> residual = a - two_prod(y, y);
  return quick_two_sum(y, residual.hi / (T(2) * y));
}

}  // namespace hamilton::math::detail

#endif  // HAMILTON_DETAIL_MATH_DD_HPP
