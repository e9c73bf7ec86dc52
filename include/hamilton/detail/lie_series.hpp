// SPDX-License-Identifier: MIT
// hamilton/detail/lie_series.hpp - the series and half-angle machinery that the Jacobians of
// every Lie group share: the functions of theta = |tau| (sin t / t, (1 - cos t) / t^2, ...)
// evaluated from theta^2 by Taylor series below theta^2 = 1/16 and by half-angle closed
// forms above, which neither cancel near 0 nor lose accuracy near pi; and c0 I + c1 [v]x +
// c2 v v^T, the form of every SO(3) Jacobian block.
#ifndef HAMILTON_DETAIL_LIE_SERIES_HPP
#define HAMILTON_DETAIL_LIE_SERIES_HPP

#include <cstddef>
#include <limits>

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::detail::lie {

// sum_k c[k] x^k over the first n coefficients by Horner's rule, for the series in theta^2.
template <class T, std::size_t N>
HAMILTON_HOST_DEVICE constexpr T horner_n(const long double (&c)[N], std::size_t n,
                                          const T& x) noexcept {
  T s = T(static_cast<math::RealOf<T>>(c[n - 1]));
  for (std::size_t i = n - 1; i-- > 0;) s = s * x + T(static_cast<math::RealOf<T>>(c[i]));
  return s;
}

// The Taylor coefficients in theta^2: 1 / n! for the series sum_k (-1)^k t2^k / (2k + m)!,
// and the Bernoulli numbers |B_2n| / (2n)! for the inverse Jacobians' coefficient. The
// series use their first series_terms<T>() terms: 8 where long double is at most the x87
// format (the first dropped term is below 1e-21 relative, and below 1e-22 for e and g up
// to t^2 = 1/4), 14 for binary128 (below 1e-36).
inline constexpr long double inverse_factorial[32] = {1.0L / 1.0L,
                                                      1.0L / 1.0L,
                                                      1.0L / 2.0L,
                                                      1.0L / 6.0L,
                                                      1.0L / 24.0L,
                                                      1.0L / 120.0L,
                                                      1.0L / 720.0L,
                                                      1.0L / 5040.0L,
                                                      1.0L / 40320.0L,
                                                      1.0L / 362880.0L,
                                                      1.0L / 3628800.0L,
                                                      1.0L / 39916800.0L,
                                                      1.0L / 479001600.0L,
                                                      1.0L / 6227020800.0L,
                                                      1.0L / 87178291200.0L,
                                                      1.0L / 1307674368000.0L,
                                                      1.0L / 20922789888000.0L,
                                                      1.0L / 355687428096000.0L,
                                                      1.0L / 6402373705728000.0L,
                                                      1.0L / 121645100408832000.0L,
                                                      1.0L / 2432902008176640000.0L,
                                                      1.0L / 51090942171709440000.0L,
                                                      1.0L / 1124000727777607680000.0L,
                                                      1.0L / 25852016738884976640000.0L,
                                                      1.0L / 620448401733239439360000.0L,
                                                      1.0L / 15511210043330985984000000.0L,
                                                      1.0L / 403291461126605635584000000.0L,
                                                      1.0L / 10888869450418352160768000000.0L,
                                                      1.0L / 304888344611713860501504000000.0L,
                                                      1.0L / 8841761993739701954543616000000.0L,
                                                      1.0L / 265252859812191058636308480000000.0L,
                                                      1.0L / 8222838654177922817725562880000000.0L};
inline constexpr long double c_series[14] = {  // (1 - (t/2) cot(t/2)) / t^2
    1.0L / 6.0L / 2.0L,
    1.0L / 30.0L / 24.0L,
    1.0L / 42.0L / 720.0L,
    1.0L / 30.0L / 40320.0L,
    5.0L / 66.0L / 3628800.0L,
    691.0L / 2730.0L / 479001600.0L,
    7.0L / 6.0L / 87178291200.0L,
    3617.0L / 510.0L / 20922789888000.0L,
    43867.0L / 798.0L / 6402373705728000.0L,
    174611.0L / 330.0L / 2432902008176640000.0L,
    854513.0L / 138.0L / 1124000727777607680000.0L,
    236364091.0L / 2730.0L / 620448401733239439360000.0L,
    8553103.0L / 6.0L / 403291461126605635584000000.0L,
    23749461029.0L / 870.0L / 304888344611713860501504000000.0L};
template <class T>
HAMILTON_HOST_DEVICE constexpr std::size_t series_terms() noexcept {
  return std::numeric_limits<math::RealOf<T>>::digits > 64 ? 14 : 8;
}

// sum_k (-1)^k x^k / (2k + m)! over the first series_terms<T>() terms, negated when
// `negate`: sin t / t (m = 1), (1 - cos t) / t^2 (2), (t - sin t) / t^3 (3),
// (cos t - 1 + t^2/2) / t^4 (4) and, negated, (t - sin t - t^3/6) / t^5 (5).
template <class T>
HAMILTON_HOST_DEVICE constexpr T factorial_series(std::size_t m, bool negate, const T& x) noexcept {
  const auto c = [&](std::size_t k) {
    const long double v = inverse_factorial[2 * k + m];
    return T(static_cast<math::RealOf<T>>((k % 2 == 0) != negate ? v : -v));
  };
  const std::size_t n = series_terms<T>();
  T s = c(n - 1);
  for (std::size_t i = n - 1; i-- > 0;) s = s * x + c(i);
  return s;
}

// The coefficients of the Jacobians as functions of t = |tau|, from t^2.
template <class T>
struct Coefficients {
  T sinc;  // sin t / t
  T a;     // (1 - cos t) / t^2
  T b;     // (t - sin t) / t^3
};
template <class T>
struct InverseCoefficients {
  T d;  // (t/2) cot(t/2) = 1 - t^2 c
  T c;  // (1 - (t/2) cot(t/2)) / t^2
};

template <class T>
HAMILTON_HOST_DEVICE constexpr bool use_series(const T& t2) noexcept {
  return t2 < T(0.0625);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr Coefficients<T> coefficients(const T& t2) noexcept {
  if (use_series(t2))
    return {factorial_series(1, false, t2), factorial_series(2, false, t2),
            factorial_series(3, false, t2)};
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T sinc_h = h.sin / (t / T(2));
  const T sinc = sinc_h * h.cos;  // sin t / t = sin(t/2) cos(t/2) / (t/2)
  return {sinc, sinc_h * sinc_h / T(2), (T(1) - sinc) / t2};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr InverseCoefficients<T> inverse_coefficients(const T& t2) noexcept {
  if (use_series(t2)) {
    const T c = horner_n(c_series, series_terms<T>(), t2);
    return {T(1) - t2 * c, c};
  }
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T d = (t / T(2)) * h.cos / h.sin;
  return {d, (T(1) - d) / t2};
}

// Every coefficient the SE(3), Sim(3) and SE_2(3) Jacobians need, with one square root and one
// sin_cos: those of coefficients() (and of inverse_coefficients() when Inverse, else d = c = 0),
// and e = (cos t - 1 + t^2/2) / t^4 and g = (t - sin t - t^3/6) / t^5 for the Q block. The same
// arithmetic as coefficients() and inverse_coefficients(), so the SO(3) blocks of the SE(3)
// Jacobians equal the SO(3) Jacobians bit for bit.
template <class T>
struct RotationCoefficients {
  T sinc, a, b, d, c, e, g;
  T f;  // (e + 3 g) / 2 = (2t - 3 sin t + t cos t) / (2 t^5)
};
template <bool Inverse, class T>
HAMILTON_HOST_DEVICE constexpr RotationCoefficients<T> rotation_coefficients(const T& t2) noexcept {
  RotationCoefficients<T> k{T(0), T(0), T(0), T(0), T(0), T(0), T(0), T(0)};
  // e and g by their series up to t^2 = 1/4 (the first dropped term is below 1e-22
  // relative): the closed form of g cancels as t^5 / 120 against t, which costs 2000 eps
  // relative at t = 1/2.
  if (t2 < T(0.25)) {
    k.e = factorial_series(4, false, t2);
    k.g = factorial_series(5, true, t2);
    k.f = (k.e + T(3) * k.g) / T(2);
  }
  if (use_series(t2)) {
    k.sinc = factorial_series(1, false, t2);
    k.a = factorial_series(2, false, t2);
    k.b = factorial_series(3, false, t2);
    if constexpr (Inverse) {
      k.c = horner_n(c_series, series_terms<T>(), t2);
      k.d = T(1) - t2 * k.c;
    }
    return k;
  }
  const T t = math::sqrt(t2);
  const auto h = math::sin_cos(t / T(2));
  const T sinc_h = h.sin / (t / T(2));
  k.sinc = sinc_h * h.cos;
  k.a = sinc_h * sinc_h / T(2);
  k.b = (T(1) - k.sinc) / t2;
  if constexpr (Inverse) {
    k.d = (t / T(2)) * h.cos / h.sin;
    k.c = (T(1) - k.d) / t2;
  }
  if (!(t2 < T(0.25))) {
    // e = (1/2 - a) / t^2 and g = (b - 1/6) / t^2, from a and b above: no power of t
    // beyond t^2 is formed (t^5 overflows float from t = 5.2e7), and the cancellation is
    // 12 / t^2 and 20 / t^2 (48 and 80 at t = 1/2), less than (t - sin t - t^3/6)'s 120 / t^4.
    k.e = (T(0.5) - k.a) / t2;
    k.g = (k.b - T(1) / T(6)) / t2;
    // f = (3b - a) / (2 t^2), not (e + 3g) / 2: e and 3g cancel to O(1/t^4) for large t,
    // which would leave f with an error of eps / t^2 (row B157).
    k.f = (T(3) * k.b - k.a) / (T(2) * t2);
  }
  return k;
}

// c0 I + c1 [v]x + c2 v v^T.
template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> combine(const T& c0, const T& c1, const T& c2,
                                                  const Vector3<T>& v) noexcept {
  const T& x = v[0];
  const T& y = v[1];
  const T& z = v[2];
  return {c0 + c2 * x * x,     c2 * x * y - c1 * z, c2 * x * z + c1 * y,
          c2 * x * y + c1 * z, c0 + c2 * y * y,     c2 * y * z - c1 * x,
          c2 * x * z - c1 * y, c2 * y * z + c1 * x, c0 + c2 * z * z};
}

}  // namespace hamilton::detail::lie

#endif  // HAMILTON_DETAIL_LIE_SERIES_HPP
