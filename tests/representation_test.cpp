// Rotation vectors and powers of unit quaternions (part of issue 3), against long-double
// references written from the definitions and against the algebra (q^1/2 q^1/2 = q).
#include <cmath>
#include <limits>
#include <random>

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {

constexpr long double pi_l = 3.141592653589793238462643383279502884L;

template <class T>
long double rotation_diff(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  long double plus = 0, minus = 0;
  for (int i = 0; i < 4; ++i) {
    plus = std::fmax(plus, std::fabs(static_cast<long double>(a.data()[i]) - b.data()[i]));
    minus = std::fmax(minus, std::fabs(static_cast<long double>(a.data()[i]) + b.data()[i]));
  }
  return std::fmin(plus, minus);
}

template <class T>
long double component_diff(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  long double m = 0;
  for (int i = 0; i < 4; ++i) {
    m = std::fmax(m, std::fabs(static_cast<long double>(a.data()[i]) - b.data()[i]));
  }
  return m;
}

// exp of the pure quaternion v/2, in long double from the definition.
template <class T>
test::RefQuat ref_from_rotation_vector(const Vector3<T>& v) {
  const long double x = v[0], y = v[1], z = v[2];
  const long double theta = std::sqrt(x * x + y * y + z * z);
  if (theta == 0) return {1, 0, 0, 0};
  const long double f = std::sin(theta / 2) / theta;
  return {std::cos(theta / 2), x * f, y * f, z * f};
}

template <class T>
long double diff_to_ref(const UnitQuaternion<T>& q, const test::RefQuat& r) {
  return std::fmax(std::fmax(std::fabs(q.w() - r.w), std::fabs(q.x() - r.x)),
                   std::fmax(std::fabs(q.y() - r.y), std::fabs(q.z() - r.z)));
}

template <class T>
Vector3<T> random_unit(std::mt19937_64& g) {
  const auto r = test::random_ref_rotation(g);
  return Vector3<T>{static_cast<T>(r.x), static_cast<T>(r.y), static_cast<T>(r.z)}.normalized();
}

}  // namespace

TEMPLATE_TEST_CASE("from_rotation_vector is exp of v/2 for every length, on both sides of the series threshold",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(30);
  std::uniform_real_distribution<long double> len(0.0L, 20.0L);
  for (int n = 0; n < 10000; ++n) {
    const long double l = len(g);
    const Vector3<T> v = random_unit<T>(g) * static_cast<T>(l);
    const U q = U::from_rotation_vector(v);
    // |v| is rounded once, an absolute error of about eps |v| / 2 in the half angle.
    CHECK(diff_to_ref(q, ref_from_rotation_vector(v)) <= 4 * test::eps<T> * std::fmax(1.0L, l / 2));
  }
  // The series threshold is h = |v|/2 = eps^(1/4); test just below and above it, and far
  // below, where the result must still carry v/2 to full relative accuracy.
  const long double h = std::sqrt(std::sqrt(static_cast<long double>(test::eps<T>)));
  for (const long double f : {0.5L, 0.99L, 0.999999L, 1.000001L, 1.01L, 2.0L}) {
    const Vector3<T> v = random_unit<T>(g) * static_cast<T>(2 * h * f);
    INFO("|v|/2 = " << f << " * threshold");
    CHECK(diff_to_ref(U::from_rotation_vector(v), ref_from_rotation_vector(v)) <= 2 * test::eps<T>);
  }
  for (const long double tiny : {1e-6L, 1e-12L, 1e-20L, 1e-30L}) {
    const Vector3<T> v{0, static_cast<T>(tiny), 0};
    const U q = U::from_rotation_vector(v);
    const test::RefQuat want = ref_from_rotation_vector(v);  // sin(tiny/2), not tiny/2
    CHECK(std::fabs(q.w() - want.w) <= test::eps<T>);
    CHECK(std::fabs(q.y() - want.y) <= 2 * test::eps<T> * want.y);  // relative accuracy
    CHECK(q.x() == 0);
  }
  CHECK(U::from_rotation_vector(Vector3<T>{}) == U::identity());
}

TEMPLATE_TEST_CASE("to_rotation_vector inverts from_rotation_vector and returns the short vector",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(31);
  std::uniform_real_distribution<long double> ang(0.0L, pi_l);
  for (int n = 0; n < 10000; ++n) {
    const Vector3<T> axis = random_unit<T>(g);
    const long double a = ang(g);
    const Vector3<T> v = axis * static_cast<T>(a);
    const U q = U::from_rotation_vector(v);
    const Vector3<T> back = q.to_rotation_vector();
    CHECK((back - v).norm() <= 8 * test::eps<T> * std::fmax(1.0L, a));
    CHECK(rotation_diff(U::from_rotation_vector(back), q) <= 4 * test::eps<T>);
    // -q is the same rotation and gives the same (short) vector.
    CHECK(((-q).to_rotation_vector() - back).norm() <= 2 * test::eps<T> * std::fmax(1.0L, a));
    CHECK(back.norm() <= static_cast<T>(pi_l) * (1 + 2 * test::eps<T>));
  }
  // The long way round (3 pi / 2 about z, w < 0) comes back as pi / 2 about -z.
  const U long_way = U::from_axis_angle(Vector3<T>::unit_z(), static_cast<T>(3 * pi_l / 2));
  CHECK(long_way.w() < 0);
  const Vector3<T> rv = long_way.to_rotation_vector();
  CHECK(std::fabs(rv[2] + static_cast<T>(pi_l / 2)) <= 8 * test::eps<T>);
  CHECK(rv[0] == 0);
  // Near and at pi, and tiny angles.
  for (const long double off : {0.0L, 1e-9L, 1e-6L}) {
    const U q = U::from_axis_angle(Vector3<T>{1, 2, 3}, static_cast<T>(pi_l - off));
    CHECK(rotation_diff(U::from_rotation_vector(q.to_rotation_vector()), q) <= 4 * test::eps<T>);
  }
  const U tiny = U::from_rotation_vector(Vector3<T>{static_cast<T>(1e-25L), 0, 0});
  CHECK(std::fabs(tiny.to_rotation_vector()[0] - static_cast<T>(1e-25L)) <=
        4 * test::eps<T> * static_cast<T>(1e-25L));
  CHECK(U::identity().to_rotation_vector() == Vector3<T>{});
}

TEMPLATE_TEST_CASE("pow follows q^t = cos(t theta) + u sin(t theta) and pow(q, 1/2)^2 = q for every q",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(32);
  std::uniform_real_distribution<long double> tdist(-3.0L, 3.0L);
  for (int n = 0; n < 10000; ++n) {
    const auto r = test::random_ref_rotation(g);  // w of both signs
    const U q = U::from_wxyz(static_cast<T>(r.w), static_cast<T>(r.x), static_cast<T>(r.y),
                             static_cast<T>(r.z));
    const U half = hamilton::pow(q, T(0.5));
    CHECK(component_diff(half * half, q) <= 8 * test::eps<T>);  // q itself, not -q
    const long double t = tdist(g);
    // The seed's formula in long double on q's own components.
    const long double nv = std::sqrt(static_cast<long double>(q.x()) * q.x() +
                                     static_cast<long double>(q.y()) * q.y() +
                                     static_cast<long double>(q.z()) * q.z());
    const long double theta = std::atan2(nv, static_cast<long double>(q.w()));
    const long double s = std::sin(t * theta) / nv;
    const test::RefQuat want{std::cos(t * theta), q.x() * s, q.y() * s, q.z() * s};
    CHECK(diff_to_ref(hamilton::pow(q, static_cast<T>(t)), want) <= 16 * test::eps<T>);
  }
  // w < -cos(1/2): the case where taking the shorter of q and -q first breaks the identity.
  const U q = U::from_wxyz(T(-0.95), T(0.1), T(-0.2), std::sqrt(T(1) - T(0.95) * T(0.95) - T(0.05)));
  const U h = hamilton::pow(q, T(0.5));
  CHECK(component_diff(h * h, q) <= 8 * test::eps<T>);
  CHECK(component_diff(hamilton::pow(q, T(1)), q) <= 4 * test::eps<T>);
  CHECK(component_diff(hamilton::pow(q, T(2)), q * q) <= 8 * test::eps<T>);
  CHECK(component_diff(hamilton::pow(q, T(-1)), q.inverse()) <= 4 * test::eps<T>);
  CHECK(hamilton::pow(q, T(0)) == U::identity());
  CHECK(hamilton::pow(U::identity(), T(0.3)) == U::identity());
  const U minus_one = U::from_wxyz(-1, 0, 0, 0);
  const U root = hamilton::pow(minus_one, T(0.5));  // documented: about x
  CHECK(component_diff(root * root, minus_one) <= 4 * test::eps<T>);
  CHECK(std::fabs(root.x() - 1) <= test::eps<T>);
  // For w >= 0, pow(q, t) rotates by t times the angle.
  const U r = U::from_axis_angle(Vector3<T>{0, 1, 1}, T(1.2));
  CHECK(std::fabs(hamilton::pow(r, T(0.25)).angle() - T(0.3)) <= 4 * test::eps<T>);
}
