// SPDX-License-Identifier: MIT
// hamilton/detail/rotation_kernels.hpp - the vector arithmetic behind UnitQuaternion's
// factories: exact cross products, exact power-of-two scaling, a perpendicular, the safe
// range of from_matrix, and the uniform reals of UnitQuaternion::random.
#ifndef HAMILTON_DETAIL_ROTATION_KERNELS_HPP
#define HAMILTON_DETAIL_ROTATION_KERNELS_HPP

#include <cmath>
#include <limits>
#include <type_traits>

#include "hamilton/detail/norm.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

namespace detail {

// A uniform real in [0, 1) from any standard URBG, with the same sequence of values on
// every standard library (std::generate_canonical's is implementation-defined): enough
// calls to fill T's significand, combined in long double, kept below 1.
template <class T, class URBG>
T uniform01(URBG& g) {
  const long double range = static_cast<long double>(URBG::max() - URBG::min()) + 1.0L;
  long double sum = 0.0L, scale = 1.0L;
  const long double needed = std::ldexp(1.0L, std::numeric_limits<T>::digits);
  while (scale < needed) {
    sum += static_cast<long double>(g() - URBG::min()) * scale;
    scale *= range;
  }
  const T u = static_cast<T>(sum / scale);
  return u < T(1) ? u : std::nextafter(T(1), T(0));
}

}  // namespace detail

namespace detail {

// p q - r t: exact products for the standard types, the plain expression for others
// (autodiff scalars), which keeps their derivatives.
template <class T>
HAMILTON_HOST_DEVICE constexpr T diff_of_products(T p, T q, T r, T t) noexcept {
  if constexpr (math::StandardFloat<T>) {
    return math::detail::diff_of_products(p, q, r, t);
  } else {
    return p * q - r * t;
  }
}

// a x b with each component a difference of exact products (Kahan's determinant trick
// with Dekker's product instead of fma), so that it is accurate to a few ulp of its own
// size even when a and b are nearly parallel or antiparallel. Inputs of magnitude <= 1.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> accurate_cross(const Vector3<T>& a,
                                                         const Vector3<T>& b) noexcept {
  return {diff_of_products(a[1], b[2], a[2], b[1]), diff_of_products(a[2], b[0], a[0], b[2]),
          diff_of_products(a[0], b[1], a[1], b[0])};
}

// v * 2^-k with its largest component in [1/2, 1): an exact scaling (components far
// below the largest may lose bits to underflow, a relative change below eps^2). Zero
// stays zero; a NaN or infinite component gives all NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> scale_to_unit_binade(const Vector3<T>& v) noexcept {
  if constexpr (math::StandardFloat<T>) {
    const T m = max_abs<3>(v.data());  // NaN if any component is NaN
    if (math::detail::is_nan(m) || math::detail::exactly_equal(m, math::constants<T>::infinity())) {
      const T nan = math::constants<T>::quiet_nan();
      return {nan, nan, nan};
    }
    if (math::detail::exactly_equal(m, T(0))) return {};
    const int k = math::detail::binade_exponent(m);
    if (std::is_constant_evaluated()) {
      return {math::detail::scale2_any(v[0], -k), math::detail::scale2_any(v[1], -k),
              math::detail::scale2_any(v[2], -k)};
    }
    return {std::ldexp(v[0], -k), std::ldexp(v[1], -k), std::ldexp(v[2], -k)};
  } else {
    return v / v.norm();
  }
}

// A unit vector perpendicular to the unit vector u: u x e_k normalised, e_k the
// coordinate axis least aligned with u.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> perpendicular(const Vector3<T>& u) noexcept {
  const T ax = math::abs(u[0]), ay = math::abs(u[1]), az = math::abs(u[2]);
  Vector3<T> e = Vector3<T>::unit_z();
  if (ax <= ay && ax <= az) {
    e = Vector3<T>::unit_x();
  } else if (ay <= az) {
    e = Vector3<T>::unit_y();
  }
  return u.cross(e).normalized();
}

// Whether |M|_F^2 = n2 is in the range where from_matrix can form the determinant and
// the scale without overflow or underflow (entries within about 2^(+-max_exponent/4)).
template <class T>
HAMILTON_HOST_DEVICE constexpr bool matrix_scale_is_safe(T n2) noexcept {
  if constexpr (math::StandardFloat<T>) {
    constexpr T hi = math::sqrt(math::constants<T>::max());
    constexpr T lo = math::sqrt(math::constants<T>::min());
    return n2 >= lo && n2 <= hi;
  } else {
    return true;
  }
}

}  // namespace detail

}  // namespace hamilton

#endif  // HAMILTON_DETAIL_ROTATION_KERNELS_HPP
