// SPDX-License-Identifier: MIT
// hamilton/detail/math_reduce.hpp - exact argument reduction modulo pi/2 for the
// constant-evaluation sin and cos: Cody and Waite for moderate arguments, Payne and Hanek for all
// others.
#ifndef HAMILTON_DETAIL_MATH_REDUCE_HPP
#define HAMILTON_DETAIL_MATH_REDUCE_HPP

#include <cstdint>

#include "hamilton/config.hpp"
#include "hamilton/detail/math_dd.hpp"
#include "hamilton/detail/two_over_pi.hpp"

namespace hamilton::math::detail {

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
      const std::uint64_t t = std::uint64_t{~chunk[j]} + carry;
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

}  // namespace hamilton::math::detail

#endif  // HAMILTON_DETAIL_MATH_REDUCE_HPP
