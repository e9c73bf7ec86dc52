// SPDX-License-Identifier: MIT
// hamilton/detail/lie_random.hpp - the draws behind every group's `random`: uniform and
// standard normal numbers from any uniform random bit generator, computed with hamilton's
// own math (not <random>'s distributions, whose algorithms differ between standard
// libraries), so that a seed gives the same elements with libstdc++ and libc++.
#ifndef HAMILTON_DETAIL_LIE_RANDOM_HPP
#define HAMILTON_DETAIL_LIE_RANDOM_HPP

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"

namespace hamilton::detail::lie {

// A number in (0, 1]: (k + 1) / (range + 1) for one draw k of g, in long double (exact for
// a generator of up to 64 bits where long double has a 64-bit significand).
template <class URBG>
constexpr long double uniform_open0(URBG& g) {
  const auto k = g() - URBG::min();
  const long double range = static_cast<long double>(URBG::max() - URBG::min()) + 1.0L;
  return (static_cast<long double>(k) + 1.0L) / range;
}

// Two independent standard normal numbers (Box and Muller, 1958): sqrt(-2 ln u1) times the
// cosine and sine of 2 pi u2, u1 and u2 uniform in (0, 1].
template <class T>
struct NormalPair {
  T a, b;
};
template <class T, class URBG>
constexpr NormalPair<T> standard_normal_pair(URBG& g) {
  const long double u1 = uniform_open0(g);
  const long double u2 = uniform_open0(g);
  const long double r = math::sqrt(-2.0L * math::log(u1));
  const auto sc = math::sin_cos(2.0L * math::pi<long double> * u2);
  return {static_cast<T>(r * sc.cos), static_cast<T>(r * sc.sin)};
}

}  // namespace hamilton::detail::lie

#endif  // HAMILTON_DETAIL_LIE_RANDOM_HPP
