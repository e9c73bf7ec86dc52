// hamilton/math.hpp - constexpr scalar functions: sqrt, sin, cos, atan2, exp, log, abs,
// copysign.
//
// Each function calls the standard library at run time and, during constant evaluation,
// an own implementation (std::is_constant_evaluated()). The own implementations work in
// double-long-double ("dd") arithmetic, about twice the precision of long double, so that
// rounding the dd result to float, double or long double is within 1 ulp of the exact
// value; tests/math_test.cpp measures the distance to std:: over wide ranges.
//
// For scalar types that are not float, double or long double (automatic-differentiation
// scalars such as Eigen's AutoDiffScalar or Ceres' Jet) every function forwards to the
// unqualified name found by argument-dependent lookup, so those types keep their own
// derivative rules; they are not usable in constant expressions.
#ifndef HAMILTON_MATH_HPP
#define HAMILTON_MATH_HPP

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/detail/two_over_pi.hpp"

// The constant-evaluation branch of the transcendental functions. nvcc's device pass
// (__CUDA_ARCH__) leaves it out: those paths work in long double with tables that device
// code cannot reach, so device code always calls CUDA's own functions, and sin, cos,
// atan2, exp and log are constant expressions on the host only (sqrt, abs and copysign
// on both sides).
#if defined(__CUDA_ARCH__)
#define HAMILTON_IF_CONSTANT_EVALUATED(statement)
#else
#define HAMILTON_IF_CONSTANT_EVALUATED(statement) \
  if (std::is_constant_evaluated()) statement
#endif

namespace hamilton::math {

/// The three standard floating-point types, for which the constexpr paths exist.
template <class T>
concept StandardFloat =
    std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, long double>;

/// The result of sin_cos: sin(x) and cos(x).
template <class T>
struct SinCos {
  T sin;  ///< sin(x).
  T cos;  ///< cos(x).
};

namespace detail {
template <class T>
struct plain_of {
  using type = T;
};
// An autodiff scalar whose derivatives are an Eigen expression (what AutoDiffScalar's
// operators return) stands for the scalar with the evaluated derivative type.
template <template <class> class S, class D>
requires requires { typename std::remove_cvref_t<D>::PlainObject; }
struct plain_of<S<D>> {
  using type = S<typename std::remove_cvref_t<D>::PlainObject>;
};
}  // namespace detail

/// T itself, except for an autodiff scalar holding an expression (Eigen's AutoDiffScalar
/// after arithmetic), which becomes the scalar with evaluated derivatives. The math
/// functions return Plain<T>, so that `math::exp(a / b)` has the scalar type of a and b.
template <class T>
using Plain = typename detail::plain_of<T>::type;

namespace detail {

using L = long double;

template <class T>
HAMILTON_HOST_DEVICE constexpr T quiet_nan() noexcept {
  return std::numeric_limits<T>::quiet_NaN();
}
template <class T>
HAMILTON_HOST_DEVICE constexpr T infinity() noexcept {
  return std::numeric_limits<T>::infinity();
}
template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_nan(T x) noexcept {
  return x != x;  // NOLINT(misc-redundant-expression): the NaN test that is constexpr
}
template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_inf(T x) noexcept {
  return x == infinity<T>() || x == -infinity<T>();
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

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> two_sum(T a, T b) noexcept {
  const T s = a + b;
  const T bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> quick_two_sum(T a,
                                                   T b) noexcept {  // requires |a| >= |b| or a == 0
  const T s = a + b;
  return {s, b - (s - a)};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> split(T a) noexcept {
  const T c = split_constant<T>() * a;
  const T hi = c - (c - a);
  return {hi, a - hi};
}

// Exact product a*b = p + e (no fma: std::fma is not constexpr on Clang). Requires that
// a*b neither overflows nor underflows, which every caller here guarantees.
template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> two_prod(T a, T b) noexcept {
  const T p = a * b;
  const dd<T> as = split(a);
  const dd<T> bs = split(b);
  const T e = ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo;
  return {p, e};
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
  return (x.hi - y.hi) + (x.lo - y.lo);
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
  if (k > std::numeric_limits<T>::max_exponent || x == T(0)) {
    return x == T(0) ? x : (x > 0 ? infinity<T>() : -infinity<T>());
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

template <class T>
HAMILTON_HOST_DEVICE constexpr T sqrt_ce(T x) noexcept {
  if (is_nan(x)) return x;
  if (x < T(0)) return quiet_nan<T>();
  if (x == T(0) || x == infinity<T>()) return x;  // keeps the sign of -0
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
  const L ml = m;
  L y = (ml + L(1)) / L(2);
  for (int i = 0; i < 64; ++i) {
    const L next = (y + ml / y) / L(2);
    if (!(next < y)) break;
    y = next;
  }
  // Among r and its two neighbours pick the one whose square is nearest m. The residual
  // m - c^2 is exact: c^2 = p + e exactly and m - p is exact by Sterbenz's lemma.
  const T r = static_cast<T>(y);
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const T up = r + (r >= T(2) ? T(2) * eps : eps);
  const T down = r - (r > T(2) ? T(2) * eps : (r > T(1) ? eps : eps / T(2)));
  auto residual = [m](T c) {
    const dd<T> sq = two_prod(c, c);
    const T res = (m - sq.hi) - sq.lo;
    return res < T(0) ? -res : res;
  };
  T best = r;
  T best_res = residual(r);
  if (const T res = residual(up); res < best_res) {
    best = up;
    best_res = res;
  }
  if (const T res = residual(down); res < best_res) best = down;
  return scale2_any(best, k);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> sqrt_dd(dd<T> a) noexcept {  // requires a > 0
  const T y = sqrt_ce(a.hi);
  const dd<T> residual = a - two_prod(y, y);
  return quick_two_sum(y, residual.hi / (T(2) * y));
}

// ---------------------------------------------------------------------------------------
// pi/2 as eleven 24-bit pieces (264 bits, from tools/gen_math_constants.py): each piece is
// exact in any long double format (53 bits or more), and k * piece is exact for integers
// k < 2^(digits - 24), which the moderate-range reduction below relies on. Summed from the
// smallest they give pi/2 in dd<long double> to full dd precision, on every format.
inline constexpr L half_pi_pieces[11] = {
    0xc90fdap-23L,  0xa22168p-47L,  0xc234c4p-71L,  0xc6628bp-95L,  0x80dc1cp-119L, 0xd12902p-143L,
    0x4e088ap-167L, 0x67cc74p-191L, 0x020bbep-215L, 0xa63b13p-239L, 0x9b2251p-263L};

inline constexpr dd<L> half_pi_dd = [] {
  dd<L> sum{L(0), L(0)};
  for (int i = 10; i >= 0; --i) sum = sum + dd<L>{half_pi_pieces[i], L(0)};
  return sum;
}();
inline constexpr dd<L> pi_dd{half_pi_dd.hi * 2, half_pi_dd.lo * 2};
inline constexpr dd<L> quarter_pi_dd{half_pi_dd.hi / 2, half_pi_dd.lo / 2};

// dd divided by an ordinary number (one correction step; cheaper than dd / dd).
template <class T>
HAMILTON_HOST_DEVICE constexpr dd<T> div_scalar(dd<T> a, T b) noexcept {
  const T q1 = a.hi / b;
  const dd<T> p = two_prod(q1, b);
  const T r = ((a.hi - p.hi) - p.lo) + a.lo;
  return quick_two_sum(q1, r / b);
}

// ---------------------------------------------------------------------------------------
// Argument reduction for sin and cos: x = (4n + q) pi/2 + r, |r| <= pi/4, exact for every
// finite x (Payne and Hanek 1983). x = M 2^E with an integer significand M; the product of
// M with a window of the bits of 2/pi gives x 2/pi modulo 4 to more than 250 fractional
// bits, enough for the closest approach of any long double to a multiple of pi/2.

struct reduced {
  int quadrant;
  dd<L> r;
};

HAMILTON_HOST_DEVICE constexpr int two_over_pi_bit(int i) noexcept {  // b(i), i >= 1
  const int word = (i - 1) / 32;
  constexpr int n_words = sizeof(hamilton::detail::two_over_pi_words) / sizeof(std::uint32_t);
  if (word >= n_words) return 0;
  return static_cast<int>((hamilton::detail::two_over_pi_words[word] >> (31 - (i - 1) % 32)) & 1u);
}

HAMILTON_HOST_DEVICE constexpr reduced reduce_half_pi(L ax) noexcept {  // ax finite, ax > pi/4
  constexpr int digits = std::numeric_limits<L>::digits;
  static_assert(digits <= 128, "significands above 128 bits are not supported");
  static_assert(std::numeric_limits<L>::is_iec559 && std::numeric_limits<L>::radix == 2,
                "the constexpr math needs an IEEE binary long double (not IBM double-double)");
  // ax = m 2^E with m an integer in [2^(digits-1), 2^digits).
  const L top = pow2_any<L>(digits);
  const L bottom = pow2_any<L>(digits - 1);
  L m = ax;
  int e = 0;
  while (m >= top * pow2_small<L>(32)) {
    m /= pow2_small<L>(32);
    e += 32;
  }
  while (m >= top) {
    m /= L(2);
    ++e;
  }
  while (m < bottom) {
    m *= L(2);
    --e;
  }
  // The significand as four 32-bit limbs, least significant first.
  std::uint32_t mant[4] = {};
  {
    const L two64 = pow2_small<L>(32) * pow2_small<L>(32);
    std::uint64_t high = 0;
    L rest = m;
    if (rest >= two64) {
      high = static_cast<std::uint64_t>(rest / two64);  // truncates; exact result
      rest -= static_cast<L>(high) * two64;
    }
    const auto low = static_cast<std::uint64_t>(rest);
    mant[0] = static_cast<std::uint32_t>(low);
    mant[1] = static_cast<std::uint32_t>(low >> 32);
    mant[2] = static_cast<std::uint32_t>(high);
    mant[3] = static_cast<std::uint32_t>(high >> 32);
  }
  // Bits b(i) with i <= e - 2 contribute multiples of 4 quadrants: skip them.
  constexpr int n_window = (digits + 256 + 31) / 32;
  constexpr int window_bits = 32 * n_window;
  const int i0 = e - 1 > 1 ? e - 1 : 1;
  const int s = e - i0 + 1;  // value = M * B * 2^(s - window_bits)
  std::uint32_t window[n_window] = {};
  for (int j = 0; j < window_bits; ++j) {
    const int pos = window_bits - 1 - j;
    window[pos / 32] |= static_cast<std::uint32_t>(two_over_pi_bit(i0 + j)) << (pos % 32);
  }
  constexpr int n_prod = n_window + 4;
  std::uint32_t prod[n_prod] = {};
  for (int a = 0; a < 4; ++a) {
    std::uint64_t carry = 0;
    for (int b = 0; b < n_window; ++b) {
      const std::uint64_t t = std::uint64_t{mant[a]} * window[b] + prod[a + b] + carry;
      prod[a + b] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
    for (int c = a + n_window; carry != 0 && c < n_prod; ++c) {
      const std::uint64_t t = std::uint64_t{prod[c]} + carry;
      prod[c] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
  }
  const int frac_bits = window_bits - s;
  auto bit = [&prod](int n) -> std::uint32_t {
    if (n < 0 || n >= 32 * n_prod) return 0;
    return (prod[n / 32] >> (n % 32)) & 1u;
  };
  int quadrant = static_cast<int>(bit(frac_bits) + 2 * bit(frac_bits + 1));
  // The top 256 fractional bits, as eight 32-bit chunks, most significant first.
  std::uint32_t chunk[8] = {};
  for (int j = 0; j < 8; ++j) {
    for (int b = 0; b < 32; ++b) {
      chunk[j] |= bit(frac_bits - 32 * j - 32 + b) << b;
    }
  }
  bool negative = false;
  if ((chunk[0] >> 31) != 0) {  // fraction >= 1/2: take f - 1, exactly in fixed point
    negative = true;
    ++quadrant;
    std::uint64_t carry = 1;
    for (int j = 7; j >= 0; --j) {
      const std::uint64_t t = std::uint64_t{static_cast<std::uint32_t>(~chunk[j])} + carry;
      chunk[j] = static_cast<std::uint32_t>(t);
      carry = t >> 32;
    }
  }
  dd<L> f{L(0), L(0)};
  for (int j = 7; j >= 0; --j) {
    const L part = scale2_any(static_cast<L>(chunk[j]), -32 * (j + 1));
    f = f + dd<L>{part, L(0)};
  }
  dd<L> r = f * half_pi_dd;
  if (negative) r = -r;
  return {quadrant & 3, r};
}

// Reduction for moderate |x| (below 2^(digits - 26)): k = nearest integer to x 2/pi, then
// r = x - k pi/2 with pi/2 in 24-bit pieces, every product k * piece exact (Cody and Waite
// 1980, carried to 264 bits of pi/2). Much cheaper in constant evaluation than the
// general reduction, and as exact for these arguments.
// Capped at 62 so that k fits a uint64_t and 2^bits a pow2_small, whatever the format
// (113-bit long double included).
constexpr int moderate_reduction_bits =
    std::numeric_limits<L>::digits - 26 < 62 ? std::numeric_limits<L>::digits - 26 : 62;

// k may be off by one where 2/pi in 64 bits is not enough (113-bit formats near 2^62);
// r is then up to 3pi/4 and the series still converge, with the quadrant matching r.
HAMILTON_HOST_DEVICE constexpr reduced reduce_half_pi_moderate(
    L ax) noexcept {  // pi/4 < ax < 2^bits
  constexpr L two_over_pi =
      static_cast<L>(0xA2F9836E4E441529ull) / pow2_small<L>(32) / pow2_small<L>(32);
  const auto k = static_cast<std::uint64_t>(ax * two_over_pi + L(0.5));
  const L kl = static_cast<L>(k);
  dd<L> r{ax - kl * half_pi_pieces[0], L(0)};  // exact (Sterbenz)
  for (int i = 1; i < 11; ++i) r = r - dd<L>{kl * half_pi_pieces[i], L(0)};
  return {static_cast<int>(k & 3u), r};
}

// Taylor series in dd; |r| <= pi/4 needs at most about 17 terms each.
HAMILTON_HOST_DEVICE constexpr dd<L> sin_series(const dd<L>& r) noexcept {
  const dd<L> r2 = r * r;
  dd<L> term = r;
  dd<L> sum = r;
  for (int k = 1; k < 40; ++k) {
    term = div_scalar(term * r2, static_cast<L>((2 * k) * (2 * k + 1)));
    sum = (k % 2 != 0) ? sum - term : sum + term;
    const L t = term.hi < 0 ? -term.hi : term.hi;
    const L s = sum.hi < 0 ? -sum.hi : sum.hi;
    if (t <= s * series_tolerance) break;
  }
  return sum;
}

HAMILTON_HOST_DEVICE constexpr dd<L> cos_series(const dd<L>& r) noexcept {
  const dd<L> r2 = r * r;
  dd<L> term{L(1), L(0)};
  dd<L> sum{L(1), L(0)};
  for (int k = 1; k < 40; ++k) {
    term = div_scalar(term * r2, static_cast<L>((2 * k - 1) * (2 * k)));
    sum = (k % 2 != 0) ? sum - term : sum + term;
    const L t = term.hi < 0 ? -term.hi : term.hi;
    if (t <= series_tolerance) break;
  }
  return sum;
}

HAMILTON_HOST_DEVICE constexpr reduced reduce_any(L ax) noexcept {  // ax finite, >= 0
  if (ax <= quarter_pi_dd.hi) return {0, {ax, L(0)}};
  if (ax < pow2_small<L>(moderate_reduction_bits)) return reduce_half_pi_moderate(ax);
  return reduce_half_pi(ax);
}

// Which series to sum and with which sign: sin(x) = s(r), c(r), -s(r), -c(r) for
// quadrants 0..3; cos(x) is sin shifted by one quadrant.
HAMILTON_HOST_DEVICE constexpr dd<L> sin_of_reduced(const reduced& red) noexcept {
  switch (red.quadrant) {
    case 1:
      return cos_series(red.r);
    case 2:
      return -sin_series(red.r);
    case 3:
      return -cos_series(red.r);
    default:
      return sin_series(red.r);
  }
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T sin_ce(T x) noexcept {
  if (is_nan(x) || is_inf(x)) return quiet_nan<T>();
  if (x == T(0)) return x;  // keeps the sign of zero
  const bool neg = x < T(0);
  const dd<L> s = sin_of_reduced(reduce_any(neg ? -static_cast<L>(x) : static_cast<L>(x)));
  return static_cast<T>(neg ? -s.hi : s.hi);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T cos_ce(T x) noexcept {
  if (is_nan(x) || is_inf(x)) return quiet_nan<T>();
  reduced red = reduce_any(x < T(0) ? -static_cast<L>(x) : static_cast<L>(x));
  red.quadrant = (red.quadrant + 1) & 3;
  return static_cast<T>(sin_of_reduced(red).hi);
}

// Both at once: one reduction, and each series once.
template <class T>
HAMILTON_HOST_DEVICE constexpr SinCos<T> sin_cos_ce(T x) noexcept {
  if (is_nan(x) || is_inf(x)) return {quiet_nan<T>(), quiet_nan<T>()};
  if (x == T(0)) return {x, T(1)};
  const bool neg = x < T(0);
  const reduced red = reduce_any(neg ? -static_cast<L>(x) : static_cast<L>(x));
  const dd<L> s = sin_series(red.r);
  const dd<L> c = cos_series(red.r);
  L sv = s.hi, cv = c.hi;
  switch (red.quadrant) {
    case 1:
      sv = c.hi;
      cv = -s.hi;
      break;
    case 2:
      sv = -s.hi;
      cv = -c.hi;
      break;
    case 3:
      sv = -c.hi;
      cv = s.hi;
      break;
    default:
      break;
  }
  return {static_cast<T>(neg ? -sv : sv), static_cast<T>(cv)};
}

// atan(t) for t in [0, 1] in dd: three argument halvings
// atan(t) = 2 atan(t / (1 + sqrt(1 + t^2))) bring t below 0.1, then the Taylor series.
HAMILTON_HOST_DEVICE constexpr dd<L> atan_unit(dd<L> t) noexcept {
  int halvings = 0;
  const dd<L> one{L(1), L(0)};
  while (t.hi > L(0.1)) {
    t = t / (one + sqrt_dd(one + t * t));
    ++halvings;
  }
  const dd<L> t2 = t * t;
  dd<L> power = t;
  dd<L> sum = t;
  for (int k = 1; k < 60; ++k) {
    power = power * t2;
    const dd<L> term = power / dd<L>{static_cast<L>(2 * k + 1), L(0)};
    sum = (k % 2 != 0) ? sum - term : sum + term;
    if (term.hi <= sum.hi * series_tolerance) break;
  }
  const L scale = pow2_small<L>(halvings);
  return {sum.hi * scale, sum.lo * scale};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T atan2_ce(T y, T x) noexcept {
  if (is_nan(x) || is_nan(y)) return x + y;
  const T pi = static_cast<T>(pi_dd.hi);
  const T half_pi = static_cast<T>(half_pi_dd.hi);
  if (y == T(0)) {
    const bool toward_negative_x = x < T(0) || (x == T(0) && sign_bit(x));
    return toward_negative_x ? copysign_ce(pi, y) : y;
  }
  if (is_inf(x)) {
    if (is_inf(y)) {
      const T q = static_cast<T>(quarter_pi_dd.hi);
      const T three_q = static_cast<T>((pi_dd - quarter_pi_dd).hi);
      return copysign_ce(x > T(0) ? q : three_q, y);
    }
    return copysign_ce(x > T(0) ? T(0) : pi, y);
  }
  if (x == T(0) || is_inf(y)) return copysign_ce(half_pi, y);
  const L ax = x < T(0) ? -static_cast<L>(x) : static_cast<L>(x);
  const L ay = y < T(0) ? -static_cast<L>(y) : static_cast<L>(y);
  const bool swap = ay > ax;
  L num_l = swap ? ax : ay;
  L den_l = swap ? ay : ax;
  // Scale both by the same power of two so that den is near 1: the dd division then
  // cannot overflow inside Dekker's split (only reachable with long double extremes).
  while (den_l > pow2_small<L>(32)) {
    den_l /= pow2_small<L>(32);
    num_l /= pow2_small<L>(32);
  }
  while (den_l < L(1) / pow2_small<L>(32)) {
    den_l *= pow2_small<L>(32);
    num_l *= pow2_small<L>(32);
  }
  const dd<L> num{num_l, L(0)};
  const dd<L> den{den_l, L(0)};
  dd<L> a = atan_unit(num / den);
  if (swap) a = half_pi_dd - a;
  if (x < T(0)) a = pi_dd - a;
  const T result = static_cast<T>(a.hi);
  return y < T(0) ? -result : result;
}

// ---------------------------------------------------------------------------------------
// exp and log in dd. ln 2 as eleven 24-bit pieces (tools/gen_math_constants.py), exact in
// every long double format; k * piece is exact for |k| < 2^(digits - 24).
inline constexpr L ln2_pieces[11] = {0xb17217p-24L,  0xf7d1cfp-48L,  0x79abc9p-72L,  0xe3b398p-96L,
                                     0x03f2f6p-120L, 0xaf40f3p-144L, 0x432672p-168L, 0x98b62dp-192L,
                                     0x8a0d17p-216L, 0x5b8baap-240L, 0xfa2be7p-264L};

inline constexpr dd<L> ln2_dd = [] {
  dd<L> sum{L(0), L(0)};
  for (int i = 10; i >= 0; --i) sum = sum + dd<L>{ln2_pieces[i], L(0)};
  return sum;
}();

template <class T>
HAMILTON_HOST_DEVICE constexpr T exp_ce(T x) noexcept {
  if (is_nan(x)) return x;
  if (x == infinity<T>()) return x;
  if (x == -infinity<T>()) return T(0);
  constexpr int max_e = std::numeric_limits<T>::max_exponent;
  constexpr int min_e = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const L xl = x;
  // Far outside the range: no reduction needed (and k would not fit its exactness bound).
  if (xl > L(max_e + 1) * L(0.6931471805599453)) return infinity<T>();
  if (xl < L(min_e - 2) * L(0.6931471805599453)) return T(0);
  // x = k ln2 + r, |r| <= ln2/2; then exp(r) = exp(r / 256)^256.
  const L kf = xl / ln2_dd.hi;
  const int k = static_cast<int>(kf < 0 ? kf - L(0.5) : kf + L(0.5));
  const L kl = static_cast<L>(k);
  dd<L> r{xl - kl * ln2_pieces[0], L(0)};
  for (int i = 1; i < 11; ++i) r = r - dd<L>{kl * ln2_pieces[i], L(0)};
  r = {r.hi / L(256), r.lo / L(256)};
  dd<L> term{L(1), L(0)};
  dd<L> sum{L(1), L(0)};
  for (int n = 1; n < 30; ++n) {
    term = div_scalar(term * r, static_cast<L>(n));
    sum = sum + term;
    const L t = term.hi < 0 ? -term.hi : term.hi;
    if (t <= series_tolerance) break;
  }
  for (int i = 0; i < 8; ++i) sum = sum * sum;
  // sum.hi is in [0.7, 1.5): one rounding into L's subnormal range at most (scale2_any),
  // and the conversion to a narrower T rounds once more only for T's subnormals.
  constexpr int max_el = std::numeric_limits<L>::max_exponent;
  if (k > max_el + 1) return infinity<T>();
  L scaled;
  if (k >= max_el - 1) {  // near L's overflow: test on half the value, which is normal
    const L half = scale2_any(sum.hi, k - 1);
    if (half > std::numeric_limits<L>::max() / L(2)) return infinity<T>();
    scaled = half * L(2);
  } else {
    scaled = scale2_any(sum.hi, k);
  }
  if constexpr (!std::is_same_v<T, L>) {
    // Beyond T's largest value plus half an ulp the conversion would be undefined.
    constexpr L overflow_at = static_cast<L>(std::numeric_limits<T>::max()) *
                              (L(1) + L(std::numeric_limits<T>::epsilon()) / L(2));
    if (scaled >= overflow_at) return infinity<T>();
  }
  return static_cast<T>(scaled);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T log_ce(T x) noexcept {
  if (is_nan(x)) return x;
  if (x < T(0)) return quiet_nan<T>();
  if (x == T(0)) return -infinity<T>();
  if (x == infinity<T>()) return x;
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)); exact power-of-two scalings.
  int e = binade_exponent(static_cast<L>(x));
  L m = scale2_any(static_cast<L>(x), -e);  // in [1/2, 1)
  constexpr L sqrt2 = 1.41421356237309504880168872420969808L;
  if (m < sqrt2 / L(2)) {
    m *= L(2);
    --e;
  }
  // log m = 2 atanh(u), u = (m - 1) / (m + 1), |u| < 0.172: m - 1 is exact (Sterbenz),
  // m + 1 exact as a dd.
  const dd<L> u = dd<L>{m - L(1), L(0)} / two_sum(m, L(1));
  const dd<L> u2 = u * u;
  dd<L> power = u;
  dd<L> sum = u;
  for (int k = 1; k < 60; ++k) {
    power = power * u2;
    const dd<L> term = div_scalar(power, static_cast<L>(2 * k + 1));
    sum = sum + term;
    const L t = term.hi < 0 ? -term.hi : term.hi;
    const L sabs = sum.hi < 0 ? -sum.hi : sum.hi;
    if (t <= sabs * series_tolerance) break;
  }
  sum = {sum.hi * 2, sum.lo * 2};
  const L el = static_cast<L>(e);
  dd<L> result = sum;
  for (int i = 10; i >= 0; --i) result = result + dd<L>{el * ln2_pieces[i], L(0)};
  return static_cast<T>(result.hi);
}

}  // namespace detail

/// |x|. Constexpr for the standard floating types; abs(-0) is +0.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> abs(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    if (std::is_constant_evaluated()) return detail::copysign_ce(x, T(1));
    return std::fabs(x);
  } else {
    using std::abs;
    return Plain<T>(abs(Plain<T>(x)));
  }
}

/// The magnitude of `magnitude` with the sign of `sign` (zeros and NaNs included).
template <StandardFloat T>
HAMILTON_HOST_DEVICE constexpr T copysign(T magnitude, T sign) noexcept {
  if (std::is_constant_evaluated()) return detail::copysign_ce(magnitude, sign);
  return std::copysign(magnitude, sign);
}

/// Square root; correctly rounded in constant evaluation (tests/math_test.cpp).
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> sqrt(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    if (std::is_constant_evaluated()) return detail::sqrt_ce(x);
    return std::sqrt(x);
  } else {
    using std::sqrt;
    return Plain<T>(sqrt(Plain<T>(x)));
  }
}

/// Sine of x radians; in constant evaluation exact argument reduction for every finite x.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> sin(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::sin_ce(x);)
    return std::sin(x);
  } else {
    using std::sin;
    return Plain<T>(sin(Plain<T>(x)));
  }
}

/// Cosine of x radians; in constant evaluation exact argument reduction for every finite x.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> cos(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::cos_ce(x);)
    return std::cos(x);
  } else {
    using std::cos;
    return Plain<T>(cos(Plain<T>(x)));
  }
}

/// sin(x) and cos(x) together ({sin, cos}); in constant evaluation one argument reduction.
template <class T>
HAMILTON_HOST_DEVICE constexpr SinCos<Plain<T>> sin_cos(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::sin_cos_ce(x);)
    return {std::sin(x), std::cos(x)};
  } else {
    using std::cos;
    using std::sin;
    const Plain<T> p(x);
    return {Plain<T>(sin(p)), Plain<T>(cos(p))};
  }
}

/// e^x; in constant evaluation exact argument reduction, overflow to +inf and underflow
/// to 0 as std::exp.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> exp(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::exp_ce(x);)
    return std::exp(x);
  } else {
    using std::exp;
    return Plain<T>(exp(Plain<T>(x)));
  }
}

/// Natural logarithm; log(0) = -inf, log(x < 0) = NaN, as std::log.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> log(T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::log_ce(x);)
    return std::log(x);
  } else {
    using std::log;
    return Plain<T>(log(Plain<T>(x)));
  }
}

/// Angle of the point (x, y) in (-pi, pi], with the C standard's rules for zeros and
/// infinities.
template <class T>
HAMILTON_HOST_DEVICE constexpr Plain<T> atan2(T y, T x) noexcept {
  if constexpr (StandardFloat<T>) {
    HAMILTON_IF_CONSTANT_EVALUATED(return detail::atan2_ce(y, x);)
    return std::atan2(y, x);
  } else {
    using std::atan2;
    return Plain<T>(atan2(Plain<T>(y), Plain<T>(x)));
  }
}

/// pi rounded to T (float, double or long double; for other scalars see constants<T>).
template <class T>
inline constexpr T pi = static_cast<T>(detail::pi_dd.hi);

namespace detail {
template <class T>
struct real_of {
  using type = T;
};
template <class T>
requires(!StandardFloat<T>) && requires { typename T::Real; }
struct real_of<T> {
  using type = typename real_of<typename T::Real>::type;
};
template <class T>
requires(!StandardFloat<T>) && (!requires { typename T::Real; }) && requires { typename T::Scalar; }
struct real_of<T> {
  using type = typename real_of<typename T::Scalar>::type;
};
}  // namespace detail

/// The floating type a scalar is built on: T itself for float, double and long double;
/// for other scalars (automatic differentiation: Eigen's AutoDiffScalar has Real, Ceres'
/// Jet has Scalar) that type, recursively (nested autodiff).
template <class T>
using RealOf = typename detail::real_of<T>::type;

/// The constants hamilton's algorithms need, as T: std::numeric_limits of RealOf<T>, and
/// pi. For the standard floating types these are constant expressions; for autodiff
/// scalars they are values with zero derivatives.
template <class T>
struct constants {
  using R = RealOf<T>;  ///< The floating type the values are taken from.
  /// The machine epsilon of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T epsilon() noexcept {
    return T(std::numeric_limits<R>::epsilon());
  }
  /// The smallest positive normal value of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T min() noexcept {
    return T(std::numeric_limits<R>::min());
  }
  /// The largest finite value of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T max() noexcept {
    return T(std::numeric_limits<R>::max());
  }
  /// Positive infinity of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T infinity() noexcept {
    return T(std::numeric_limits<R>::infinity());
  }
  /// A quiet NaN of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T quiet_nan() noexcept {
    return T(std::numeric_limits<R>::quiet_NaN());
  }
  /// pi rounded to R, as T.
  HAMILTON_HOST_DEVICE static constexpr T pi() noexcept { return T(math::pi<R>); }
};

}  // namespace hamilton::math

#endif  // HAMILTON_MATH_HPP
