// Rotation2D (unit complex numbers), Transform (rigid motions, 4x4 matrices, Isometry3)
// and the re-orthonormalisation of drifted rotation matrices.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::Matrix2;
using hamilton::Matrix3;
using hamilton::Matrix4;
using hamilton::Orthonormalization;
using hamilton::Rotation2D;
using hamilton::Transform;
using hamilton::UnitQuaternion;
using hamilton::Vector2;
using hamilton::Vector3;

template class hamilton::Rotation2D<float>;
template class hamilton::Rotation2D<double>;
template class hamilton::Rotation2D<long double>;
template class hamilton::Transform<float>;
template class hamilton::Transform<double>;
template class hamilton::Transform<long double>;
template class hamilton::Vector2<float>;
template class hamilton::Vector2<double>;
template class hamilton::Vector2<long double>;
template class hamilton::Matrix2<float>;
template class hamilton::Matrix2<double>;
template class hamilton::Matrix2<long double>;
template class hamilton::Matrix4<float>;
template class hamilton::Matrix4<double>;
template class hamilton::Matrix4<long double>;

namespace {
using test::max_abs_diff_3x3;
using test::pi_l;
}  // namespace

TEMPLATE_TEST_CASE("Rotation2D composes by the complex product and matches its matrix",
                   "[rotation2d]", float, double, long double) {
  using T = TestType;
  using R = Rotation2D<T>;
  auto g = test::rng(50);
  std::uniform_real_distribution<long double> ang(-pi_l, pi_l);
  for (int n = 0; n < 10000; ++n) {
    const long double a = ang(g), b = ang(g);
    const R ra = R::from_angle(static_cast<T>(a)), rb = R::from_angle(static_cast<T>(b));
    const R c = ra * rb;
    // Angles add (modulo 2 pi), from atan2 in (-pi, pi].
    long double sum = a + b;
    if (sum > pi_l) sum -= 2 * pi_l;
    if (sum <= -pi_l) sum += 2 * pi_l;
    CHECK(std::fabs(std::remainder(c.angle() - sum, 2 * pi_l)) <= 8 * test::eps<T>);
    CHECK(c.angle() > -static_cast<T>(pi_l));  // (-pi, pi]
    CHECK(c.angle() <= static_cast<T>(pi_l));
    const Vector2<T> p{T(1.5), T(-0.5)};
    const Vector2<T> by_matrix = c.to_matrix() * p;
    const Vector2<T> by_complex = c * p;
    CHECK(std::fabs(by_matrix[0] - by_complex[0]) <= 4 * test::eps<T>);
    CHECK(std::fabs(by_matrix[1] - by_complex[1]) <= 4 * test::eps<T>);
    // cos and sin of the sum, independently in long double.
    CHECK(std::fabs(c.real() - std::cos(a + b)) <= 4 * test::eps<T>);
    CHECK(std::fabs(c.imag() - std::sin(a + b)) <= 4 * test::eps<T>);
    // Inverse, matrix round trip (also from a scaled matrix).
    const R id = c * c.inverse();
    CHECK(std::fabs(id.real() - 1) <= 2 * test::eps<T>);
    CHECK(std::fabs(id.imag()) <= 2 * test::eps<T>);
    const Matrix2<T> m = c.to_matrix();
    const Matrix2<T> m3{T(3) * m(0, 0), T(3) * m(0, 1), T(3) * m(1, 0), T(3) * m(1, 1)};
    const R back = R::from_matrix(m3);
    CHECK(std::fabs(back.real() - c.real()) <= 2 * test::eps<T>);
    CHECK(std::fabs(back.imag() - c.imag()) <= 2 * test::eps<T>);
  }
  CHECK(R{} == R::identity());
  CHECK(R{}.angle() == 0);
  CHECK(R::from_complex(0, 0) == R::identity());  // documented
  CHECK(R::from_complex(0, 5).imag() == 1);
  CHECK(R::from_matrix(Matrix2<T>{1, 0, 0, -1}) == R::identity());  // a mirror: no rotation part
  CHECK(R::from_complex(-1, 0).angle() == static_cast<T>(pi_l));    // pi, not -pi
}

TEMPLATE_TEST_CASE("Rotation2D interpolation moves at constant speed along the shorter arc",
                   "[rotation2d]", float, double, long double) {
  using T = TestType;
  using R = Rotation2D<T>;
  const R a = R::from_angle(T(3)), b = R::from_angle(T(-3));  // 2 pi - 6 apart via pi
  CHECK(hamilton::interpolate(a, b, T(0)) == a);
  CHECK(hamilton::interpolate(a, b, T(1)) == b);
  const long double gap = 2 * pi_l - 6;  // the shorter arc, counter-clockwise through pi
  for (const long double t : {0.25L, 0.5L, 0.75L, 2.0L, -1.0L}) {
    const R m = hamilton::interpolate(a, b, static_cast<T>(t));
    CHECK(std::fabs(std::remainder((a.inverse() * m).angle() - t * gap, 2 * pi_l)) <=
          16 * test::eps<T>);
  }
}

TEST_CASE("Rotation2D interpolation between opposite rotations turns counter-clockwise",
          "[rotation2d]") {
  using R = Rotation2D<double>;
  const R a = R::from_complex(0, 1), b = R::from_complex(0, -1);  // exactly pi apart
  CHECK((a.inverse() * b).angle() == 3.141592653589793);          // pi, not -pi
  const R m = hamilton::interpolate(a, b, 0.5);
  CHECK(std::fabs(m.real() + 1) <= 2 * test::eps<double>);  // through (-1, 0)
  CHECK(std::fabs(R::from_matrix(Matrix2<double>{1e308, -1e308, 1e308, 1e308}).angle() -
                  0.7853981633974483) <= 2 * test::eps<double>);  // huge entries: no overflow
}

TEST_CASE("Rotation2D converts to and from Eigen", "[rotation2d]") {
  const Rotation2D<double> r = Rotation2D<double>::from_angle(0.7);
  const Eigen::Rotation2Dd e = r.to_eigen();
  CHECK(std::fabs(e.angle() - 0.7) <= 2 * test::eps<double>);
  const Rotation2D<double> back(e);
  CHECK(std::fabs(back.real() - r.real()) <= 2 * test::eps<double>);
  const Eigen::Vector2d p = (r * Vector2<double>(Eigen::Vector2d(1, 0))).to_eigen();
  CHECK((p - e * Eigen::Vector2d(1, 0)).norm() <= 4 * test::eps<double>);
  const Eigen::Matrix2d m = r.to_matrix();
  CHECK((m - e.toRotationMatrix()).norm() <= 4 * test::eps<double>);
}

TEMPLATE_TEST_CASE("Transform composes, inverts and matches its homogeneous matrix", "[transform]",
                   float, double, long double) {
  using T = TestType;
  using X = Transform<T>;
  auto g = test::rng(51);
  std::uniform_real_distribution<T> d(T(-5), T(5));
  for (int n = 0; n < 10000; ++n) {
    const X a{test::random_unit_quaternion<UnitQuaternion<T>>(g), Vector3<T>{d(g), d(g), d(g)}};
    const X b{test::random_unit_quaternion<UnitQuaternion<T>>(g), Vector3<T>{d(g), d(g), d(g)}};
    const Vector3<T> p{d(g), d(g), d(g)};
    // (a * b)(p) == a(b(p)) and the 4x4 product agrees.
    const Vector3<T> seq = a * (b * p);
    const Vector3<T> comp = (a * b) * p;
    CHECK((seq - comp).norm() <= 64 * test::eps<T>);
    const Matrix4<T> mab = a.to_matrix() * b.to_matrix();
    const Matrix4<T> ab = (a * b).to_matrix();
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j)
        CHECK(std::fabs(mab(i, j) - ab(i, j)) <= 64 * test::eps<T>);
    }
    // Homogeneous application: [R t; 0 1] [p; 1].
    const Matrix4<T> ma = a.to_matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      const T hp = ma(i, 0) * p[0] + ma(i, 1) * p[1] + ma(i, 2) * p[2] + ma(i, 3);
      CHECK(std::fabs(hp - (a * p)[i]) <= 32 * test::eps<T>);
    }
    CHECK(ma(3, 0) == 0);
    CHECK(ma(3, 3) == 1);
    // Inverse; points translate, directions do not.
    CHECK((a.inverse() * (a * p) - p).norm() <= 64 * test::eps<T>);
    CHECK((a.apply_to_point(p) - a.apply_to_direction(p) - a.translation()).norm() <=
          16 * test::eps<T>);
    const X back = X::from_matrix(a.to_matrix());
    CHECK((back * p - a * p).norm() <= 64 * test::eps<T>);
  }
  CHECK(X{} == X::identity());
  CHECK(X{}.to_matrix() == Matrix4<T>::identity());
}

TEST_CASE("Transform converts to and from Eigen::Isometry3", "[transform]") {
  auto g = test::rng(52);
  for (int n = 0; n < 10000; ++n) {
    const Transform<double> t{test::random_unit_quaternion<UnitQuaternion<double>>(g),
                              Vector3<double>{1.0, -2.0, 0.5 * n}};
    const Eigen::Isometry3d iso = t.to_isometry();
    const Eigen::Vector3d p(0.3, 0.2, -0.9);
    const double scale = 1 + 0.5 * n;
    CHECK((iso * p - (t * Vector3<double>(p)).to_eigen()).norm() <= 32 * test::eps<double> * scale);
    const Transform<double> back(iso);
    CHECK((back * Vector3<double>(p) - t * Vector3<double>(p)).norm() <=
          32 * test::eps<double> * scale);
    const Eigen::Matrix4d m = t.to_matrix();
    CHECK((m - iso.matrix()).norm() <= 8 * test::eps<double> * scale);
  }
}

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
