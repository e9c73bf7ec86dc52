// hamilton/average.hpp - the average of rotations (Markley et al. 2007), with its
// symmetric 4x4 eigensolver.
#ifndef HAMILTON_AVERAGE_HPP
#define HAMILTON_AVERAGE_HPP

#include <cstddef>
#include <span>

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton {

namespace detail {

// Eigenvector of the largest eigenvalue of a symmetric 4x4 matrix, by cyclic Jacobi
// rotations (no trigonometry: t = sign(z) / (|z| + sqrt(z^2 + 1))), to convergence.
// Deterministic and the same at compile time and at run time.
template <class T>
HAMILTON_HOST_DEVICE constexpr Quaternion<T> largest_eigenvector4(T (&m)[4][4]) noexcept {
  T v[4][4] = {};
  for (int i = 0; i < 4; ++i) v[i][i] = T(1);
  for (int sweep = 0; sweep < 50; ++sweep) {
    T off = T(0);
    for (int p = 0; p < 4; ++p) {
      for (int q = p + 1; q < 4; ++q) off += m[p][q] * m[p][q];
    }
    if (off == T(0)) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (m[p][q] == T(0)) continue;
        // An off-diagonal entry below eps^2 of its diagonal no longer changes anything:
        // drop it (which also bounds |z| by about 1/eps^2, so z^2 cannot overflow).
        const T eps = math::constants<T>::epsilon();
        if (math::abs(m[p][q]) <= eps * eps * (math::abs(m[p][p]) + math::abs(m[q][q]))) {
          m[p][q] = m[q][p] = T(0);
          continue;
        }
        const T z = (m[q][q] - m[p][p]) / (T(2) * m[p][q]);
        const T t = (z >= T(0) ? T(1) : T(-1)) / (math::abs(z) + math::sqrt(z * z + T(1)));
        const T c = T(1) / math::sqrt(t * t + T(1));
        const T s = t * c;
        for (auto& row : m) {  // columns p, q of m
          const T mkp = row[p], mkq = row[q];
          row[p] = c * mkp - s * mkq;
          row[q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < 4; ++k) {  // rows p, q of m
          const T mpk = m[p][k], mqk = m[q][k];
          m[p][k] = c * mpk - s * mqk;
          m[q][k] = s * mpk + c * mqk;
        }
        m[p][q] = m[q][p] = T(0);  // what the rotation was chosen to achieve
        for (auto& row : v) {
          const T vkp = row[p], vkq = row[q];
          row[p] = c * vkp - s * vkq;
          row[q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (m[i][i] > m[best][best]) best = i;
  }
  // Rows of v are the components w, x, y, z.
  return {v[0][best], v[1][best], v[2][best], v[3][best]};
}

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
    if (wgt == T(0)) continue;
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

/// The unweighted average (all weights 1).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(
    std::span<const UnitQuaternion<T>> qs) noexcept {
  return average(qs, std::span<const T>{});
}

}  // namespace hamilton

#endif  // HAMILTON_AVERAGE_HPP
