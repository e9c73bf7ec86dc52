// SPDX-License-Identifier: MIT
// hamilton/average.hpp - the average of rotations (Markley et al. 2007); its symmetric 4x4
// eigensolver is detail/eigen4.hpp.
#ifndef HAMILTON_AVERAGE_HPP
#define HAMILTON_AVERAGE_HPP

#include <cstddef>
#include <span>

#include "hamilton/config.hpp"
#include "hamilton/detail/containers.hpp"
#include "hamilton/detail/eigen4.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton {

namespace detail {
template <class T, class Q>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average_of(const Q& qs,
                                                            std::span<const T> weights) noexcept;
}  // namespace detail

/// The average rotation of Markley, Cheng, Crassidis and Oshman ("Averaging
/// Quaternions", JGCD 30(4), 2007): the unit eigenvector of the largest eigenvalue of
/// M = sum w_i q_i q_i^T, which minimises the weighted sum of squared chordal distances
/// |R - R_i|_F^2. q and -q count as the same rotation (q q^T does not see the sign).
/// Weights must be finite, >= 0 and as many as the rotations (HAMILTON_ASSERT; past it,
/// missing weights count as 1, negative ones are used as given, and a NaN or infinite one
/// gives all NaN); unweighted means all 1. Empty input,
/// or all weights zero, gives the identity. The result is returned with w >= 0
/// (canonical()); when the largest eigenvalue is not unique (rotations spread so evenly
/// that no average is defined) one of its eigenvectors is returned.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(std::span<const UnitQuaternion<T>> qs,
                                                         std::span<const T> weights) noexcept {
  return detail::average_of<T>(qs, weights);
}

namespace detail {
// average over any view of rotations (detail/containers.hpp): a span of UnitQuaternion,
// or Eigen quaternions or columns read as unit.
template <class T, class Q>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average_of(const Q& qs,
                                                            std::span<const T> weights) noexcept {
  HAMILTON_ASSERT(weights.empty() || weights.size() == qs.size(),
                  "average: as many weights as rotations");
  T m[4][4] = {};
  T total = T(0);
  T wmax = T(0);  // weights are divided by the largest, so no sum can overflow
  bool finite = true;
  for (std::size_t n = 0; n < weights.size() && n < qs.size(); ++n) {  // the weights used
    HAMILTON_ASSERT(!(weights[n] < T(0)), "average: negative weight");
    HAMILTON_ASSERT(math::abs(weights[n]) <= math::constants<T>::max(),
                    "average: weights must be finite");
    finite = finite && math::abs(weights[n]) <= math::constants<T>::max();
  }
  if (!finite) {  // a NaN or infinite weight: NaN (reported above)
    const T nan = math::constants<T>::quiet_nan();
    return UnitQuaternion<T>::unchecked(Quaternion<T>{nan, nan, nan, nan});
  }
  for (std::size_t n = 0; n < qs.size(); ++n) {
    const T wgt = n < weights.size() ? weights[n] : T(1);
    wmax = wgt > wmax ? wgt : wmax;
  }
  if (!(wmax > T(0))) return {};
  for (std::size_t n = 0; n < qs.size(); ++n) {
    const T wgt = (n < weights.size() ? weights[n] : T(1)) / wmax;
    if (math::detail::exactly_equal(wgt, T(0))) continue;
    const T c[4] = {qs[n].w(), qs[n].x(), qs[n].y(), qs[n].z()};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] += wgt * c[i] * c[j];
    }
    total += wgt;
  }
  if (!(total > T(0))) return {};
  for (auto& row : m) {
    for (T& e : row) e /= total;  // scale-free, and keeps the Jacobi sums in range
  }
  return UnitQuaternion<T>(detail::largest_eigenvector4(m)).canonical();
}
}  // namespace detail

/// average over any container of rotations (docs/reference.md, "Containers"): contiguous
/// ranges of UnitQuaternion or of Eigen::Quaternion (std::vector<Eigen::Quaterniond>,
/// std::array, std::span; taken as unit, as stored), or Eigen matrices of 4 rows (x, y, z,
/// w), without a copy; the scalar is theirs. The same result, bit for bit, as the span
/// overload. Weights as there (none: all 1).
template <class Q>
requires detail::Rotations<const Q>
[[nodiscard]] constexpr UnitQuaternion<detail::container_scalar_t<Q>> average(
    const Q& qs,
    std::type_identity_t<std::span<const detail::container_scalar_t<Q>>> weights = {}) noexcept {
  return detail::average_of<detail::container_scalar_t<Q>>(detail::view_of(qs), weights);
}

/// The unweighted average (all weights 1).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(
    std::span<const UnitQuaternion<T>> qs) noexcept {
  return average(qs, std::span<const T>{});
}

}  // namespace hamilton

#endif  // HAMILTON_AVERAGE_HPP
