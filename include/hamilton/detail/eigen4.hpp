// SPDX-License-Identifier: MIT
// hamilton/detail/eigen4.hpp - the eigenvector of the largest eigenvalue of a symmetric
// 4x4 matrix, for average.hpp (and the q-method of later alignment functions).
#ifndef HAMILTON_DETAIL_EIGEN4_HPP
#define HAMILTON_DETAIL_EIGEN4_HPP

#include <cstddef>

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"

namespace hamilton::detail {

// Eigenvector of the largest eigenvalue of a symmetric 4x4 matrix, by cyclic Jacobi
// rotations (no trigonometry: t = sign(z) / (|z| + sqrt(z^2 + 1))), to convergence.
// Each rotation updates only the entries it changes, using the symmetry (Rutishauser's
// form: m_pp - t m_pq, m_qq + t m_pq, and rows p, q of the rest). The sweeps stop when
// every off-diagonal entry is below eps / 4 of the mean size of its two diagonal entries:
// one more sweep could move an eigenvector by about that much over the eigenvalue gap,
// which is within the rounding the sweeps themselves leave. Deterministic and the same
// at compile time and at run time.
template <class T>
HAMILTON_HOST_DEVICE constexpr Quaternion<T> largest_eigenvector4(T (&m)[4][4]) noexcept {
  T v[4][4] = {};
  for (int i = 0; i < 4; ++i) v[i][i] = T(1);
  const T eps = math::constants<T>::epsilon();
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool converged = true;
    for (int p = 0; p < 3 && converged; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        // NaN is never converged: it runs the 50 sweeps and comes out as NaN.
        if (!(math::abs(m[p][q]) <= eps / T(8) * (math::abs(m[p][p]) + math::abs(m[q][q])))) {
          converged = false;
          break;
        }
      }
    }
    if (converged) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        const T apq = m[p][q];
        if (math::detail::exactly_equal(apq, T(0))) continue;
        // An off-diagonal entry below eps^2 of its diagonal no longer changes anything:
        // drop it (which also bounds |z| by about 1/eps^2, so z^2 cannot overflow).
        if (math::abs(apq) <= eps * eps * (math::abs(m[p][p]) + math::abs(m[q][q]))) {
          m[p][q] = m[q][p] = T(0);
          continue;
        }
        const T z = (m[q][q] - m[p][p]) / (T(2) * apq);
        const T t = (z >= T(0) ? T(1) : T(-1)) / (math::abs(z) + math::sqrt(z * z + T(1)));
        const T c = T(1) / math::sqrt(t * t + T(1));
        const T s = t * c;
        m[p][p] -= t * apq;
        m[q][q] += t * apq;
        m[p][q] = m[q][p] = T(0);  // what the rotation was chosen to achieve
        for (int r = 0; r < 4; ++r) {
          if (r == p || r == q) continue;
          const T mrp = m[r][p], mrq = m[r][q];
          m[r][p] = m[p][r] = c * mrp - s * mrq;
          m[r][q] = m[q][r] = s * mrp + c * mrq;
        }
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

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_EIGEN4_HPP
