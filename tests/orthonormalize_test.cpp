// hamilton/orthonormalize.hpp: the re-orthonormalisation of drifted rotation matrices.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Orthonormalization;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {
using test::max_abs_diff_3x3;
}  // namespace

TEMPLATE_TEST_CASE("orthonormalize brings drifted matrices back, each method as documented",
                   "[orthonormalize]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(53);
  std::uniform_real_distribution<T> noise(T(-1), T(1));
  for (int n = 0; n < 10000; ++n) {
    const UnitQuaternion<T> q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const T e = T(1e-3);
    Matrix3<T> m = q.to_matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) += e * noise(g);
    }
    if (n % 100 == 0) {
      // Any scale: Newton-Higham and the nearest rotation do not depend on it.
      for (const T s : {T(1e-30), T(1e30), std::numeric_limits<T>::min() * T(64),
                        std::numeric_limits<T>::max() / T(64)}) {
        const Matrix3<T> ms = s * m;
        CHECK(hamilton::orthogonality_error(
                  orthonormalize(ms, Orthonormalization::newton_higham)) <= 8 * test::eps<T>);
        CHECK(max_abs_diff_3x3(orthonormalize(ms, Orthonormalization::newton_higham),
                               orthonormalize(m, Orthonormalization::newton_higham)) <=
              16 * test::eps<T>);
      }
    }
    const Matrix3<T> gs = orthonormalize(m, Orthonormalization::gram_schmidt);
    const Matrix3<T> nr = orthonormalize(m, Orthonormalization::nearest);
    const Matrix3<T> nh = orthonormalize(m, Orthonormalization::newton_higham);
    const Matrix3<T> fo = orthonormalize(m, Orthonormalization::first_order);
    CHECK(hamilton::orthogonality_error(m) > T(1e-4));
    CHECK(hamilton::orthogonality_error(gs) <= 8 * test::eps<T>);
    CHECK(hamilton::orthogonality_error(nr) <= 8 * test::eps<T>);
    CHECK(hamilton::orthogonality_error(nh) <= 8 * test::eps<T>);
    // One first-order step leaves an error of order e^2 (here about 1e-6 or less).
    CHECK(hamilton::orthogonality_error(fo) <= T(30) * e * e);
    CHECK(std::fabs(gs.determinant() - 1) <= 8 * test::eps<T>);
    CHECK(std::fabs(nr.determinant() - 1) <= 8 * test::eps<T>);
    // Newton-Higham converges to the same polar factor as the SVD.
    CHECK(max_abs_diff_3x3(nh, nr) <= 16 * test::eps<T>);
    // The nearest rotation is nearer to m (Frobenius) than Gram-Schmidt's.
    const T dn = hamilton::detail::frobenius(nr - m), dg = hamilton::detail::frobenius(gs - m);
    CHECK(dn <= dg + 16 * test::eps<T>);  // distances are rounded to about eps absolute
    // Gram-Schmidt keeps the direction of the first column.
    CHECK((gs.col(0) - m.col(0).normalized()).norm() <= 4 * test::eps<T>);
  }
  // A reflection: Newton gives the orthogonal (improper) factor, nearest a rotation at
  // the least possible distance; diag(1, 1, -1) has nearest rotations at distance 2
  // (e.g. I), while -P = diag(-1, -1, 1) would be at 2 sqrt(3).
  const Matrix3<T> mirror{1, 0, 0, 0, 1, 0, 0, 0, -1};
  CHECK(orthonormalize(mirror, Orthonormalization::newton_higham) == mirror);
  const Matrix3<T> nm = orthonormalize(mirror, Orthonormalization::nearest);
  CHECK(std::fabs(nm.determinant() - 1) <= 4 * test::eps<T>);
  CHECK(std::fabs(hamilton::detail::frobenius(nm - mirror) - 2) <= 8 * test::eps<T>);
  constexpr Matrix3<T> nm_ce =
      orthonormalize(Matrix3<T>{1, 0, 0, 0, 1, 0, 0, 0, -1}, Orthonormalization::nearest);
  CHECK(std::fabs(nm_ce.determinant() - 1) <= 4 * test::eps<T>);
  CHECK(std::fabs(hamilton::detail::frobenius(nm_ce - mirror) - 2) <= 8 * test::eps<T>);
  // A generic improper matrix: the compile-time path finds the same rotation as the SVD.
  constexpr Matrix3<T> improper{T(-1), T(0.1), 0, T(0.05), 1, T(0.2), 0, 0, T(0.9)};
  constexpr Matrix3<T> ni_ce = orthonormalize(improper, Orthonormalization::nearest);
  CHECK(max_abs_diff_3x3(ni_ce, orthonormalize(improper, Orthonormalization::nearest)) <=
        16 * test::eps<T>);
  CHECK(std::isnan(orthonormalize(Matrix3<T>{}, Orthonormalization::newton_higham)(0, 0)));
  CHECK(hamilton::orthogonality_error(Matrix3<T>::identity()) == 0);
  CHECK(std::fabs(hamilton::orthogonality_error(T(2) * Matrix3<T>::identity()) -
                  std::sqrt(T(27))) <= 8 * test::eps<T>);
  // Gram-Schmidt of a rank-1 matrix still gives a rotation.
  const Matrix3<T> rank1 =
      Matrix3<T>::from_columns(Vector3<T>{1, 2, 3}, Vector3<T>{2, 4, 6}, Vector3<T>{});
  const Matrix3<T> gr = orthonormalize(rank1, Orthonormalization::gram_schmidt);
  CHECK(hamilton::orthogonality_error(gr) <= 8 * test::eps<T>);
}
