// SPDX-License-Identifier: MIT
// hamilton/orthonormalize.hpp - bringing a drifted rotation matrix back to a rotation.
#ifndef HAMILTON_ORTHONORMALIZE_HPP
#define HAMILTON_ORTHONORMALIZE_HPP

#include <limits>
#include <type_traits>

#include <Eigen/Geometry>  // brings Eigen/SVD

#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The classic methods. Costs are for one call on a 3x3 matrix.
enum class Orthonormalization {
  /// Columns in order: c0 normalised, c1 made orthogonal to c0 (two passes) and
  /// normalised, c2 = c0 x c1. About 45 flops and 3 square roots. Exactly orthonormal to rounding
  /// and always a
  /// rotation (det +1), but biased: the first column keeps its direction, so the error is
  /// pushed onto the others.
  gram_schmidt,
  /// The nearest rotation in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T from the SVD
  /// M = U S V^T (Eigen's JacobiSVD at run time; in constant evaluation the Newton
  /// iteration below to convergence, the same matrix for det M > 0). Unbiased and optimal;
  /// the most expensive (an SVD, some hundreds of flops). For det M < 0 the nearest
  /// rotation flips the direction of least stretch; when that direction is not unique
  /// (e.g. an exact mirror) the result is one of the equally near rotations.
  nearest,
  /// Newton's iteration for the orthogonal polar factor, X <- (g X + X^-T / g) / 2 with
  /// Higham's scaling g = sqrt(|X^-1|_F / |X|_F), until it stops changing (quadratic
  /// convergence: 3 to 6 iterations of about 60 flops for a drifted matrix). The result is
  /// the nearest orthogonal matrix: a rotation for det M > 0, a reflection for det M < 0.
  /// M is first scaled by a power of two, so any finite scale works; a singular M gives
  /// NaN.
  newton_higham,
  /// One step R (3 I - R^T R) / 2 (the first-order Newton-Schulz correction): 2 matrix
  /// products, about 90 flops, no square root. Leaves an error of order e^2 from an error e:
  /// for the small drift of repeated products, not for arbitrary matrices.
  first_order
};

namespace detail {

template <class T>
constexpr T frobenius(const Matrix3<T>& m) noexcept {
  return math::sqrt(squared_frobenius(m));
}

// M^-1 = adj(M) / det(M); singular M gives NaN entries.
template <class T>
constexpr Matrix3<T> inverse3(const Matrix3<T>& m) noexcept {
  const Vector3<T> c0 = m.col(0), c1 = m.col(1), c2 = m.col(2);
  const Vector3<T> r0 = c1.cross(c2), r1 = c2.cross(c0), r2 = c0.cross(c1);
  const T det = c0.dot(r0);
  if (math::detail::exactly_equal(det, T(0))) {
    const T nan = math::constants<T>::quiet_nan();
    return Matrix3<T>{nan, nan, nan, nan, nan, nan, nan, nan, nan};
  }
  return Matrix3<T>::from_rows(r0 / det, r1 / det, r2 / det);
}

// m scaled by a power of two (exactly) so that its largest entry is in [1/2, 1): the
// polar factor does not change, and the determinant and inverse cannot overflow or
// underflow for any nonzero finite m.
template <class T>
constexpr Matrix3<T> scaled_to_unit_binade(const Matrix3<T>& m) noexcept {
  if constexpr (math::StandardFloat<T>) {
    const T big = max_abs_entry(m);
    if (!(big > T(0)) || math::detail::exactly_equal(big, math::constants<T>::infinity())) return m;
    const int k = math::detail::binade_exponent(big);
    Matrix3<T> out;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t r = 0; r < 3; ++r) out(r, c) = math::detail::scale2_any(m(r, c), -k);
    }
    return out;
  } else {
    return m;
  }
}

template <class T>
constexpr Matrix3<T> newton_polar(const Matrix3<T>& m) noexcept {
  Matrix3<T> x = scaled_to_unit_binade(m);
  for (int k = 0; k < 100; ++k) {
    const Matrix3<T> xi = inverse3(x);
    if (math::detail::is_nan(xi(0, 0))) return xi;  // singular: NaN
    // Higham's scaling for the early iterations; plain Newton once nearly converged.
    T g = T(1);
    if (k < 4) g = math::sqrt(frobenius(xi) / frobenius(x));
    const Matrix3<T> next = (g * x + xi.transpose() * (T(1) / g)) * T(0.5);
    const T change = frobenius(next - x);
    x = next;
    if (change <= T(4) * math::constants<T>::epsilon() && k >= 1) break;
  }
  return x;
}

// A unit eigenvector for the smallest eigenvalue of the symmetric 3x3 matrix h, in
// closed form (the trigonometric solution of the characteristic cubic, then the largest
// cross product of two rows of h - lambda I). Used only in constant evaluation; when the
// smallest eigenvalue is not unique any unit vector of its eigenspace is as good.
template <class T>
constexpr Vector3<T> smallest_eigenvector(const Matrix3<T>& h) noexcept {
  const T p1 = h(0, 1) * h(0, 1) + h(0, 2) * h(0, 2) + h(1, 2) * h(1, 2);
  const T q = h.trace() / T(3);
  const T p2 = (h(0, 0) - q) * (h(0, 0) - q) + (h(1, 1) - q) * (h(1, 1) - q) +
               (h(2, 2) - q) * (h(2, 2) - q) + T(2) * p1;
  const T p = math::sqrt(p2 / T(6));
  if (math::detail::exactly_equal(p, T(0)))
    return Vector3<T>::unit_z();  // h = q I: every vector is an eigenvector
  const Matrix3<T> b = (h - q * Matrix3<T>::identity()) * (T(1) / p);
  T r = b.determinant() / T(2);
  r = r < T(-1) ? T(-1) : (r > T(1) ? T(1) : r);
  const T phi = math::atan2(math::sqrt(T(1) - r * r), r) / T(3);  // acos(r) / 3
  const T smallest = q + T(2) * p * math::cos(phi + T(2) * math::pi<T> / T(3));
  const Matrix3<T> a = h - smallest * Matrix3<T>::identity();
  const Vector3<T> c01 = a.row(0).cross(a.row(1));
  const Vector3<T> c02 = a.row(0).cross(a.row(2));
  const Vector3<T> c12 = a.row(1).cross(a.row(2));
  Vector3<T> best = c01;
  if (c02.squared_norm() > best.squared_norm()) best = c02;
  if (c12.squared_norm() > best.squared_norm()) best = c12;
  if (best == Vector3<T>{}) return Vector3<T>::unit_z();  // a repeated smallest eigenvalue
  return best.normalized();
}

// U diag(1, 1, det(U V^T)) V^T from Eigen's SVD (run time only: Eigen is not constexpr).
template <class T>
Matrix3<T> nearest_rotation_svd(const Matrix3<T>& m) {
  const Eigen::Matrix<T, 3, 3> e = m.to_eigen();
  // Eigen's SVD returns without computing U and V for NaN or infinite entries (reading
  // them then was undefined behaviour): such input gives NaN, as newton_higham does.
  if (!e.allFinite()) return Matrix3<T>::identity() * math::constants<T>::quiet_nan();
  const Eigen::JacobiSVD<Eigen::Matrix<T, 3, 3>> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<T, 3, 3>& u = svd.matrixU();
  const Eigen::Matrix<T, 3, 3>& v = svd.matrixV();
  const Eigen::Matrix<T, 3, 1> d(T(1), T(1),
                                 (u * v.transpose()).determinant() < T(0) ? T(-1) : T(1));
  // U and V are orthogonal only to some tens of eps; one Newton step (X + X^-T) / 2
  // polishes the product to rounding.
  const Matrix3<T> x(Eigen::Matrix<T, 3, 3>(u * d.asDiagonal() * v.transpose()));
  return (x + inverse3(x).transpose()) * T(0.5);
}

}  // namespace detail

/// |M^T M - I|_F: zero exactly for orthogonal matrices.
template <class T>
constexpr T orthogonality_error(const Matrix3<T>& m) noexcept {
  return detail::frobenius(m.transpose() * m - Matrix3<T>::identity());
}

/// orthogonality_error of an Eigen 3x3 expression (m; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires EigenFixed<E, 3, 3>
[[nodiscard]] auto orthogonality_error(const E& m) noexcept {
  return orthogonality_error(Matrix3<typename E::Scalar>(m));
}

/// M brought back to an orthonormal matrix by the chosen method (see Orthonormalization
/// for cost and error behaviour of each). A zero or rank-deficient M gives NaN for
/// newton_higham and nearest-in-constant-evaluation, and an unspecified orthonormal
/// completion for gram_schmidt (zero columns are replaced by a perpendicular). NaN or
/// infinite entries give all NaN for newton_higham and nearest.
template <class T>
constexpr Matrix3<T> orthonormalize(const Matrix3<T>& m, Orthonormalization method) noexcept {
  switch (method) {
    case Orthonormalization::gram_schmidt: {
      Vector3<T> c0 = m.col(0).normalized();
      if (c0 == Vector3<T>{}) c0 = Vector3<T>::unit_x();  // a zero first column
      Vector3<T> c1 = (m.col(1) - c0 * c0.dot(m.col(1))).normalized();
      // Orthogonalise twice ("twice is enough", Kahan and Parlett): when the second
      // column is nearly parallel to the first, one pass leaves mostly rounding noise.
      c1 = (c1 - c0 * c0.dot(c1)).normalized();
      if (c1 == Vector3<T>{}) {  // c1 parallel to c0 (or zero): any perpendicular
        const Vector3<T> e =
            math::abs(c0[0]) < T(0.5) ? Vector3<T>::unit_x() : Vector3<T>::unit_y();
        c1 = (e - c0 * c0.dot(e)).normalized();
      }
      return Matrix3<T>::from_columns(c0, c1, c0.cross(c1));
    }
    case Orthonormalization::first_order:
      return m * (T(3) * Matrix3<T>::identity() - m.transpose() * m) * T(0.5);
    case Orthonormalization::newton_higham:
      return detail::newton_polar(m);
    case Orthonormalization::nearest:
      break;
  }
  if constexpr (math::StandardFloat<T>) {
    if (!std::is_constant_evaluated()) return detail::nearest_rotation_svd(m);
  }
  // Constant evaluation: the polar factor P by Newton. For det M < 0, P is a reflection
  // and the nearest rotation is P (I - 2 v v^T), v the eigenvector of the smallest
  // eigenvalue of H = P^T M (the direction of least stretch).
  const Matrix3<T> p = detail::newton_polar(m);
  if (!(p.determinant() < T(0))) return p;
  const Vector3<T> v =
      detail::smallest_eigenvector(p.transpose() * detail::scaled_to_unit_binade(m));
  Matrix3<T> householder = Matrix3<T>::identity();
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) householder(r, c) -= T(2) * v[r] * v[c];
  }
  return p * householder;
}

/// orthonormalize of an Eigen 3x3 expression (m; the scalar is deduced from it, and an
/// expression is evaluated once).
template <class E>
requires EigenFixed<E, 3, 3>
[[nodiscard]] auto orthonormalize(const E& m, Orthonormalization method) noexcept {
  return orthonormalize(Matrix3<typename E::Scalar>(m), method);
}

}  // namespace hamilton

#endif  // HAMILTON_ORTHONORMALIZE_HPP
