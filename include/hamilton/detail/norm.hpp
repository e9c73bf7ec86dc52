// SPDX-License-Identifier: MIT
// hamilton/detail/norm.hpp - overflow- and underflow-safe Euclidean norms of short arrays.
#ifndef HAMILTON_DETAIL_NORM_HPP
#define HAMILTON_DETAIL_NORM_HPP

#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "hamilton/math.hpp"

namespace hamilton::detail {

// Below this a sum of squares may have lost relative precision to underflow: squares
// below min/eps can only be wrong by less than denorm_min = eps * min, which is then
// below eps^2 relative to the sum.
template <class T>
HAMILTON_HOST_DEVICE constexpr T lowest_safe_squared_norm() noexcept {
  return math::constants<T>::min() / math::constants<T>::epsilon();
}

template <class T>
inline constexpr T lowest_safe_squared_norm_v = lowest_safe_squared_norm<T>();

// True when a sum of squares n2 was computed without overflow and without losing
// relative precision to underflow (see above). NaN gives false.
template <class T>
HAMILTON_HOST_DEVICE constexpr bool squared_norm_is_safe(T n2) noexcept {
  if constexpr (math::StandardFloat<T>) {
    return n2 >= lowest_safe_squared_norm_v<T> && n2 <= std::numeric_limits<T>::max();
  } else {
    return true;  // non-standard scalars (autodiff): the plain formula, keeps derivatives
  }
}

// Largest |c[i]| of the N values from c; NaN if any is NaN.
template <std::size_t N, class T>
HAMILTON_HOST_DEVICE constexpr T max_abs(const T* c) noexcept {
  T m = math::abs(c[0]);
  bool nan = math::detail::is_nan(c[0]);
  for (std::size_t i = 1; i < N; ++i) {
    const T a = math::abs(c[i]);
    nan = nan || math::detail::is_nan(c[i]);
    if (a > m) m = a;
  }
  return nan ? math::constants<T>::quiet_nan() : m;
}
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr T max_abs(const T (&c)[N]) noexcept {
  return max_abs<N>(&c[0]);
}

// In constant evaluation GCC refuses any operation that overflows, so the plain sum of
// squares may only be formed when no square can overflow: this says whether every |c[i]|
// is small enough for that (and the largest large enough that nothing is lost to
// underflow); NaN gives false. One expression over the components: in constant evaluation
// each statement and each loop iteration counts against the compilers' step limits, and
// this test runs in every normalisation.
// (The bounds are variables, not constexpr locals, which constant evaluation would
// recompute in every call.)
template <class T>
inline constexpr T largest_safe_component = math::sqrt(math::constants<T>::max()) / T(4);
template <class T>
inline constexpr T smallest_safe_component = math::sqrt(lowest_safe_squared_norm_v<T>);
template <class T, std::size_t N, std::size_t... I>
HAMILTON_HOST_DEVICE constexpr bool squares_in_range(
    const T (&c)[N], std::index_sequence<I...> /*indices*/) noexcept {
  constexpr T hi = largest_safe_component<T>;
  constexpr T lo = smallest_safe_component<T>;
  return ((c[I] <= hi && c[I] >= -hi) && ...) && ((c[I] >= lo || c[I] <= -lo) || ...);
}
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr bool squares_in_range(const T (&c)[N]) noexcept {
  if constexpr (math::StandardFloat<T>) {
    return squares_in_range(c, std::make_index_sequence<N>{});
  } else {
    return true;
  }
}

// c[0]^2 + c[1]^2 + ..., summed from the left.
template <class T, std::size_t N, std::size_t... I>
HAMILTON_HOST_DEVICE constexpr T sum_of_squares(const T (&c)[N],
                                                std::index_sequence<I...> /*indices*/) noexcept {
  return (... + (c[I] * c[I]));
}

// The fast path shared by every norm and normalisation: true, with n2 = sum c[i]^2, when
// that plain sum is exact enough to use (in constant evaluation checked on the
// components first, since GCC refuses even forming an overflowing square); false when the
// caller must scale by the largest component instead (huge, tiny, zero, NaN or inf).
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr bool plain_squared_norm(const T (&c)[N], T& n2) noexcept {
  HAMILTON_IF_CONSTANT_EVALUATED(if (!squares_in_range(c)) return false;)
  n2 = sum_of_squares(c, std::make_index_sequence<N>{});
  return squared_norm_is_safe(n2);
}

// sqrt(sum c[i]^2) by scaling with the largest component: exact to rounding for every
// finite input (1e300 and denormal components included); NaN in, NaN out; an infinite
// component gives +inf.
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr T scaled_norm(const T (&c)[N]) noexcept {
  T m = max_abs(c);  // not const: returned as it is (moved, for autodiff scalars)
  if (math::detail::is_nan(m)) return m;
  if (math::detail::exactly_equal(m, T(0))) return T(0);
  if (math::detail::exactly_equal(m, math::constants<T>::infinity())) return m;
  T s2 = T(0);
  for (std::size_t i = 0; i < N; ++i) {
    const T s = c[i] / m;
    s2 += s * s;
  }
  return m * math::sqrt(s2);
}

// c / |c| by scaling with the largest component first: unit to rounding for every finite
// nonzero input, huge and denormal components included. The normalisation of every type
// for the inputs plain_squared_norm refuses. Writes `out` only for ScaledUnit::unit; the
// caller gives zero (ScaledUnit::zero) and NaN or infinite components
// (ScaledUnit::invalid) their documented results.
enum class ScaledUnit { unit, zero, invalid };
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr ScaledUnit scaled_unit(const T (&c)[N], T (&out)[N]) noexcept {
  const T m = max_abs(c);
  if (math::detail::exactly_equal(m, T(0))) return ScaledUnit::zero;
  if (math::detail::is_nan(m) || math::detail::exactly_equal(m, math::constants<T>::infinity()))
    return ScaledUnit::invalid;
  T s[N]{};
  T s2 = T(0);
  for (std::size_t i = 0; i < N; ++i) {
    s[i] = c[i] / m;
    s2 += s[i] * s[i];
  }
  const T r = math::sqrt(s2);
  for (std::size_t i = 0; i < N; ++i) out[i] = s[i] / r;
  return ScaledUnit::unit;
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_NORM_HPP
