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

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_EIGEN4_HPP
