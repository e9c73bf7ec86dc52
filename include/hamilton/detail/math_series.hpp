// SPDX-License-Identifier: MIT
// hamilton/detail/math_series.hpp - the constant-evaluation sin, cos, atan2, exp and log: series in
// dd<long double> on reduced arguments, rounded once to the result type.
#ifndef HAMILTON_DETAIL_MATH_SERIES_HPP
#define HAMILTON_DETAIL_MATH_SERIES_HPP

#include "hamilton/config.hpp"
#include "hamilton/detail/math_dd.hpp"
#include "hamilton/detail/math_reduce.hpp"
#include "hamilton/scalar.hpp"

namespace hamilton::math::detail {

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

// ---------------------------------------------------------------------------------------
// The short path of sin and cos for has_short_ce_path types (float, double) and |x| below
// 2^20: all in long double, each result rounded once to T. x = n pi/2 + r with |r| <= pi/4
// (to rounding of n) by Cody and Waite with four 24-bit pieces of pi/2, every n * piece exact
// (n < 2^20), and the rest of pi/2 as one long double: the first two subtractions are exact
// (they fit 64 bits), each later one rounds relative to its result, and the rest's error is
// below 2^-116 absolute, so r carries about 2^-62 relative error even for the closest
// approaches of these arguments to a multiple of pi/2. Then the Taylor polynomials to
// r^21 (sin) and r^20 (cos), whose truncation errors are below 2^-77 for |r| <= pi/4.
// The long double result is within about 2^-62 relative (a few ulp of the x87 format; the
// polynomials' truncation bounds it for wider formats), so rounding it to T is within
// 1/2 + 2^-9 ulp of the exact value.
inline constexpr L short_reduction_limit = pow2_small<L>(20);
inline constexpr L half_pi_rest = [] {
  L sum = L(0);
  for (int i = 10; i >= 4; --i) sum += half_pi_pieces[i];
  return sum;
}();

// 1/n! for n <= 21, rounded to long double (each a few long double ulp off).
inline constexpr auto inverse_factorials = [] {
  struct table {
    L v[22];
  } t{};
  L f = L(1);
  for (int n = 0; n < 22; ++n) {
    if (n > 0) f /= static_cast<L>(n);
    t.v[n] = f;
  }
  return t;
}();

HAMILTON_HOST_DEVICE constexpr L sin_taylor(L r) noexcept {
  const L* c = inverse_factorials.v;
  const L z = r * r;
  return r +
         (r * z) *
             (-c[3] +
              z * (c[5] +
                   z * (-c[7] +
                        z * (c[9] +
                             z * (-c[11] +
                                  z * (c[13] +
                                       z * (-c[15] + z * (c[17] + z * (-c[19] + z * c[21])))))))));
}

HAMILTON_HOST_DEVICE constexpr L cos_taylor(L r) noexcept {
  const L* c = inverse_factorials.v;
  const L z = r * r;
  return L(1) +
         z * (-c[2] +
              z * (c[4] +
                   z * (-c[6] +
                        z * (c[8] +
                             z * (-c[10] +
                                  z * (c[12] +
                                       z * (-c[14] + z * (c[16] + z * (-c[18] + z * c[20])))))))));
}

struct reduced_short {
  int quadrant;
  L r;
};

HAMILTON_HOST_DEVICE constexpr reduced_short reduce_short(L ax) noexcept {  // 0 <= ax < 2^20
  if (ax <= quarter_pi_dd.hi) return {0, ax};
  constexpr L two_over_pi = L(1) / half_pi_dd.hi;
  const auto n = static_cast<std::uint32_t>(ax * two_over_pi + L(0.5));
  const L nl = static_cast<L>(n);
  const L r = ((((ax - nl * half_pi_pieces[0]) - nl * half_pi_pieces[1]) - nl * half_pi_pieces[2]) -
               nl * half_pi_pieces[3]) -
              nl * half_pi_rest;
  return {static_cast<int>(n & 3u), r};
}

// {sin, cos} of |x| in long double, quadrant applied; x finite, |x| < 2^20.
HAMILTON_HOST_DEVICE constexpr SinCos<L> sin_cos_short(L ax) noexcept {
  const reduced_short red = reduce_short(ax);
  const L s = sin_taylor(red.r);
  const L c = cos_taylor(red.r);
  switch (red.quadrant) {
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    case 3:
      return {-c, s};
    default:
      return {s, c};
  }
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
  if constexpr (has_short_ce_path<T>) {
    const L ax = neg ? -static_cast<L>(x) : static_cast<L>(x);
    if (ax < short_reduction_limit) {
      const L s = sin_cos_short(ax).sin;
      return static_cast<T>(neg ? -s : s);
    }
  }
  const dd<L> s = sin_of_reduced(reduce_any(neg ? -static_cast<L>(x) : static_cast<L>(x)));
  return static_cast<T>(neg ? -s.hi : s.hi);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T cos_ce(T x) noexcept {
  if (is_nan(x) || is_inf(x)) return quiet_nan<T>();
  if constexpr (has_short_ce_path<T>) {
    const L ax = x < T(0) ? -static_cast<L>(x) : static_cast<L>(x);
    if (ax < short_reduction_limit) return static_cast<T>(sin_cos_short(ax).cos);
  }
  reduced red = reduce_any(x < T(0) ? -static_cast<L>(x) : static_cast<L>(x));
  red.quadrant = (red.quadrant + 1) & 3;
  return static_cast<T>(sin_of_reduced(red).hi);
}

// Both at once: one reduction, and each series once.
template <class T>
HAMILTON_HOST_DEVICE constexpr SinCos<T> sin_cos_ce(T x) noexcept {
  if (is_nan(x) || is_inf(x)) return {quiet_nan<T>(), quiet_nan<T>()};
  if (exactly_equal(x, T(0))) return {x, T(1)};
  const bool neg = x < T(0);
  if constexpr (has_short_ce_path<T>) {
    const L ax = neg ? -static_cast<L>(x) : static_cast<L>(x);
    if (ax < short_reduction_limit) {
      const SinCos<L> sc = sin_cos_short(ax);
      return {static_cast<T>(neg ? -sc.sin : sc.sin), static_cast<T>(sc.cos)};
    }
  }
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
  if (exactly_equal(y, T(0))) {
    const bool toward_negative_x = x < T(0) || (exactly_equal(x, T(0)) && sign_bit(x));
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
  if (exactly_equal(x, T(0)) || is_inf(y)) return copysign_ce(half_pi, y);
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
  if (exactly_equal(x, infinity<T>())) return x;
  if (exactly_equal(x, -infinity<T>())) return T(0);
  constexpr int max_e = std::numeric_limits<T>::max_exponent;
  constexpr int min_e = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const L xl = static_cast<L>(x);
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
  if (exactly_equal(x, T(0))) return -infinity<T>();
  if (exactly_equal(x, infinity<T>())) return x;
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

}  // namespace hamilton::math::detail

#endif  // HAMILTON_DETAIL_MATH_SERIES_HPP
