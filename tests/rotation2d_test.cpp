// hamilton/rotation2d.hpp and vector2.hpp: Rotation2D (unit complex numbers), Vector2,
// Matrix2, and the degenerate input (rows of docs/degenerate-input.md).
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix2;
using hamilton::Rotation2D;
using hamilton::Vector2;

template class hamilton::Rotation2D<float>;
template class hamilton::Rotation2D<double>;
template class hamilton::Rotation2D<long double>;
template class hamilton::Vector2<float>;
template class hamilton::Vector2<double>;
template class hamilton::Vector2<long double>;
template class hamilton::Matrix<float, 2, 2>;
template class hamilton::Matrix<double, 2, 2>;
template class hamilton::Matrix<long double, 2, 2>;

namespace {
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
    CHECK(std::fabs(id.real() - 1) / test::eps<T> <= (test::ieee ? 2 : 3));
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
  if (test::ieee) {  // both decided by the sign of a zero, which -ffast-math does not keep
    CHECK((a.inverse() * b).angle() == 3.141592653589793);  // pi, not -pi
    const R m = hamilton::interpolate(a, b, 0.5);
    CHECK(std::fabs(m.real() + 1) <= 2 * test::eps<double>);  // through (-1, 0)
  }
  if (test::ieee) {  // magnitudes whose squares overflow: outside -ffast-math's range
    CHECK(std::fabs(R::from_matrix(Matrix2<double>{1e308, -1e308, 1e308, 1e308}).angle() -
                    0.7853981633974483) <= 2 * test::eps<double>);  // huge entries: no overflow
  }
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

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE(
    "B69: Rotation2D from a zero complex number or a matrix with no rotational part is 1",
    "[bad_input][B69]", float, double) {
  using T = TestType;
  using R = Rotation2D<T>;
  using M2 = Matrix2<T>;
  CHECK(R::from_complex(0, 0) == R::identity());
  CHECK(R::from_complex(-T(0), -T(0)) == R::identity());
  CHECK(R::from_matrix(M2{}) == R::identity());
  CHECK(R::from_matrix(M2{1, 0, 0, -1}) == R::identity());  // a mirror
  CHECK(R::from_matrix(M2{0, 1, 1, 0}) == R::identity());   // a mirror
  STATIC_REQUIRE(R::from_matrix(M2{}) == R::identity());
  // Singular with a rotational part: the nearest rotation.
  CHECK(R::from_matrix(M2{1, 0, 0, 0}) == R::identity());
  CHECK(R::from_matrix(M2{0, -1, 0, 0}) == R::unchecked(0, 1));
}

TEMPLATE_TEST_CASE("B70: Rotation2D from a NaN or infinite complex number or matrix is NaN",
                   "[bad_input][B70]", float, double) {
  using T = TestType;
  using R = Rotation2D<T>;
  using M2 = Matrix2<T>;
  const T nan = nan_v<T>(), inf = inf_v<T>();
  // A NaN real part beside a zero imaginary one: NaN (it was the identity: the larger of
  // |re| and |im| is taken by a comparison that is false for NaN, which gave m = 0).
  CHECK(all_nan(R::from_complex(nan, 0)));
  CHECK(all_nan(R::from_complex(nan, -T(0))));
  CHECK(all_nan(R::from_matrix(M2{nan, 0, 0, 1})));
  // Every other NaN or infinite input: NaN.
  CHECK(all_nan(R::from_complex(0, nan)));
  CHECK(all_nan(R::from_complex(nan, 1)));
  CHECK(all_nan(R::from_complex(1, nan)));
  CHECK(all_nan(R::from_complex(inf, 0)));
  CHECK(all_nan(R::from_complex(0, -inf)));
  CHECK(all_nan(R::from_complex(nan, inf)));
  CHECK(all_nan(R::from_matrix(M2{1, nan, 0, 1})));
  CHECK(all_nan(R::from_matrix(M2{1, 0, inf, 1})));
}

TEMPLATE_TEST_CASE("B71: Rotation2D from huge or denormal complex numbers and matrices is unit",
                   "[bad_input][B71]", float, double) {
  using T = TestType;
  using R = Rotation2D<T>;
  using M2 = Matrix2<T>;
  const T g = huge<T>();
  const R a = R::from_complex(g, g);
  CHECK(std::fabs(a.real() - h_l) <= eps<T>);
  CHECK(std::fabs(a.imag() - h_l) <= eps<T>);
  const T s = small_pow2<T>();
  CHECK(R::from_complex(3 * s, 4 * s) == R::unchecked(T(3) / T(5), T(4) / T(5)));
  CHECK(R::from_complex(-3 * s, 4 * s) == R::unchecked(-T(3) / T(5), T(4) / T(5)));
  CHECK(R::from_matrix(M2{max_v<T>, 0, 0, max_v<T>}) == R::identity());  // halved first
  CHECK(R::from_matrix(M2{0, -max_v<T>, max_v<T>, 0}) == R::unchecked(0, 1));
  CHECK(R::from_matrix(M2{0, -2, 2, 0}) == R::unchecked(0, 1));
}

TEMPLATE_TEST_CASE(
    "B72: Rotation2D from_angle and interpolate with NaN or inf are NaN; opposite turns ccw",
    "[bad_input][B72]", float, double) {
  using T = TestType;
  using R = Rotation2D<T>;
  CHECK(all_nan(R::from_angle(nan_v<T>())));
  CHECK(all_nan(R::from_angle(inf_v<T>())));
  CHECK(all_nan(hamilton::interpolate(R::identity(), R::from_angle(1), nan_v<T>())));
  CHECK(all_nan(hamilton::interpolate(R::identity(), R::from_angle(1), inf_v<T>())));
  // Exactly opposite: counter-clockwise, through i at t = 1/2.
  const R half = hamilton::interpolate(R::identity(), R::unchecked(-1, 0), T(0.5));
  CHECK(std::fabs(half.real()) <= eps<T>);
  CHECK(half.imag() == 1);
}
