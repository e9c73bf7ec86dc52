// SPDX-License-Identifier: MIT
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
#include <limits>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/detail/math_series.hpp"
#include "hamilton/scalar.hpp"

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
    // NOLINTNEXTLINE(performance-unnecessary-copy-initialization): x may be an expression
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
  HAMILTON_HOST_DEVICE static constexpr T infinity() noexcept { return T(detail::infinity<R>()); }
  /// A quiet NaN of R, as T.
  HAMILTON_HOST_DEVICE static constexpr T quiet_nan() noexcept { return T(detail::quiet_nan<R>()); }
  /// pi rounded to R, as T.
  HAMILTON_HOST_DEVICE static constexpr T pi() noexcept { return T(math::pi<R>); }
};

}  // namespace hamilton::math

#endif  // HAMILTON_MATH_HPP
