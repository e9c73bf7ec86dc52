// Rotation vectors and powers of unit quaternions, against long-double
// references written from the definitions and against the algebra (q^1/2 q^1/2 = q).
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {

using test::pi_l;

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

using test::rotation_diff;
}  // namespace

TEMPLATE_TEST_CASE(
    "from_rotation_vector is exp of v/2 for every length, on both sides of the series threshold",
    "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(30);
  std::uniform_real_distribution<long double> len(0.0L, 20.0L);
  for (int n = 0; n < 10000; ++n) {
    const long double l = len(g);
    const Vector3<T> v = random_unit<T>(g) * static_cast<T>(l);
    const U q = from_rotation_vector<T>(v);
    // |v| is rounded once, an absolute error of about eps |v| / 2 in the half angle.
    CHECK(diff_to_ref(q, ref_from_rotation_vector(v)) <= 4 * test::eps<T> * std::fmax(1.0L, l / 2));
  }
  // The series threshold is h = |v|/2 = eps^(1/4); test just below and above it, and far
  // below, where the result must still carry v/2 to full relative accuracy.
  const long double h = std::sqrt(std::sqrt(static_cast<long double>(test::eps<T>)));
  for (const long double f : {0.5L, 0.99L, 0.999999L, 1.000001L, 1.01L, 2.0L}) {
    const Vector3<T> v = random_unit<T>(g) * static_cast<T>(2 * h * f);
    INFO("|v|/2 = " << f << " * threshold");
    CHECK(diff_to_ref(from_rotation_vector<T>(v), ref_from_rotation_vector(v)) <= 2 * test::eps<T>);
  }
  for (const long double tiny : {1e-6L, 1e-12L, 1e-20L, 1e-30L}) {
    const Vector3<T> v{0, static_cast<T>(tiny), 0};
    const U q = from_rotation_vector<T>(v);
    const test::RefQuat want = ref_from_rotation_vector(v);  // sin(tiny/2), not tiny/2
    CHECK(std::fabs(q.w() - want.w) <= test::eps<T>);
    CHECK(std::fabs(q.y() - want.y) <= 2 * test::eps<T> * want.y);  // relative accuracy
    CHECK(q.x() == 0);
  }
  CHECK(from_rotation_vector<T>(Vector3<T>{}) == U::identity());
}

// |q| - 1 of from_rotation_vector has no bias: a product of n such steps (integrating an
// angular velocity) then drifts in norm like a random walk, sqrt(n), not like n. An extra
// normalisation of the already unit (cos, v sin/|v|), which this once had, left a mean of
// +0.13 eps (measured over the same inputs), and this test fails on it.
TEMPLATE_TEST_CASE("from_rotation_vector's norm error has no bias", "[representation]", float,
                   double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(31);
  for (const double sigma : {0.01, 1.0}) {
    std::normal_distribution<double> n(0.0, sigma);
    long double sum = 0, sum2 = 0;
    constexpr int count = 40000;
    for (int i = 0; i < count; ++i) {
      const U q = from_rotation_vector<T>(Vector3<T>{T(n(g)), T(n(g)), T(n(g))});
      const long double w = q.w(), x = q.x(), y = q.y(), z = q.z();
      const long double e = (std::sqrt(w * w + x * x + y * y + z * z) - 1) / test::eps<T>;
      sum += e;
      sum2 += e * e;
    }
    const long double mean = sum / count, rms = std::sqrt(sum2 / count);
    INFO("sigma " << sigma << ": mean " << mean << " eps, rms " << rms << " eps");
    // Unbiased rounding of four components: rms about 0.15 to 0.25 eps, so the mean of
    // 40000 has a standard error near 0.001 eps; 0.02 leaves room and catches 0.13.
    CHECK(std::fabs(mean) <= 0.02L);
    CHECK(rms <= 0.3L);
  }
}

// Seeds in fuzz/corpus/rotation_vector/regression-*: finite components whose length
// overflows, (-2.45e38, -2.45e38, 0) in float. The rotation is about the direction of v
// by |v| (computed as 2 |v / 2|): unit, and about that axis.
TEMPLATE_TEST_CASE(
    "from_rotation_vector of a vector whose length overflows is unit about its direction",
    "[representation]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T big = std::numeric_limits<T>::max() / T(1.4);
  for (const Vector3<T>& v :
       {Vector3<T>{-big, -big, 0}, Vector3<T>{big, big, big}, Vector3<T>{big, 0, 0}}) {
    const U q = from_rotation_vector<T>(v);
    INFO(q);
    const long double w = q.w(), x = q.x(), y = q.y(), z = q.z();
    CHECK(std::fabs(std::sqrt(w * w + x * x + y * y + z * z) - 1) <= 4 * test::eps<T>);
    // The vector part is parallel to v: its cross product with v/|v| vanishes.
    const long double m = std::fabs((long double)big);
    const long double vx = v[0] / m, vy = v[1] / m, vz = v[2] / m;
    CHECK(std::fabs(y * vz - z * vy) + std::fabs(z * vx - x * vz) + std::fabs(x * vy - y * vx) <=
          8 * test::eps<T>);
  }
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
    const U q = from_rotation_vector<T>(v);
    const Vector3<T> back = to_rotation_vector(q);
    CHECK((back - v).norm() <= 8 * test::eps<T> * std::fmax(1.0L, a));
    CHECK(rotation_diff(from_rotation_vector<T>(back), q) <= 4 * test::eps<T>);
    // -q is the same rotation and gives the same (short) vector.
    CHECK((to_rotation_vector(-q) - back).norm() <= 2 * test::eps<T> * std::fmax(1.0L, a));
    CHECK(back.norm() <= static_cast<T>(pi_l) * (1 + 2 * test::eps<T>));
  }
  // The long way round (3 pi / 2 about z, w < 0) comes back as pi / 2 about -z.
  const U long_way = U::from_axis_angle(Vector3<T>::unit_z(), static_cast<T>(3 * pi_l / 2));
  CHECK(long_way.w() < 0);
  const Vector3<T> rv = to_rotation_vector(long_way);
  CHECK(std::fabs(rv[2] + static_cast<T>(pi_l / 2)) <= 8 * test::eps<T>);
  CHECK(rv[0] == 0);
  // Near and at pi, and tiny angles.
  for (const long double off : {0.0L, 1e-9L, 1e-6L}) {
    const U q = U::from_axis_angle(Vector3<T>{1, 2, 3}, static_cast<T>(pi_l - off));
    CHECK(rotation_diff(from_rotation_vector<T>(to_rotation_vector(q)), q) <= 4 * test::eps<T>);
  }
  const U tiny = from_rotation_vector<T>(Vector3<T>{static_cast<T>(1e-25L), 0, 0});
  CHECK(std::fabs(to_rotation_vector(tiny)[0] - static_cast<T>(1e-25L)) <=
        4 * test::eps<T> * static_cast<T>(1e-25L));
  CHECK(to_rotation_vector(U::identity()) == Vector3<T>{});
}

TEMPLATE_TEST_CASE(
    "pow follows q^t = cos(t theta) + u sin(t theta) and pow(q, 1/2)^2 = q for every q",
    "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(32);
  std::uniform_real_distribution<long double> tdist(-3.0L, 3.0L);
  for (int n = 0; n < 10000; ++n) {
    const U q = test::random_unit_quaternion<UnitQuaternion<T>>(g);  // w of both signs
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
  const U q =
      U::from_wxyz(T(-0.95), T(0.1), T(-0.2), std::sqrt(T(1) - T(0.95) * T(0.95) - T(0.05)));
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

// ---------------------------------------------------------------------------------------
// exp and log of general quaternions.

namespace {
template <class T>
long double qdiff(const Quaternion<T>& a, const Quaternion<T>& b) {
  return std::fmax(std::fmax(std::fabs(static_cast<long double>(a.w()) - b.w()),
                             std::fabs(static_cast<long double>(a.x()) - b.x())),
                   std::fmax(std::fabs(static_cast<long double>(a.y()) - b.y()),
                             std::fabs(static_cast<long double>(a.z()) - b.z())));
}
}  // namespace

TEMPLATE_TEST_CASE("exp and log follow their closed forms and invert each other",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  auto g = test::rng(33);
  std::uniform_real_distribution<long double> d(-2.0L, 2.0L);
  for (int n = 0; n < 10000; ++n) {
    const Q q{static_cast<T>(d(g)), static_cast<T>(d(g)), static_cast<T>(d(g)),
              static_cast<T>(d(g))};
    // e^q = e^w (cos|v| + v sin|v|/|v|), in long double.
    const long double w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const long double nv = std::sqrt(x * x + y * y + z * z);
    const long double ew = std::exp(w), f = ew * std::sin(nv) / nv;
    const Q want{static_cast<T>(ew * std::cos(nv)), static_cast<T>(x * f), static_cast<T>(y * f),
                 static_cast<T>(z * f)};
    const Q e = hamilton::exp(q);
    CHECK(qdiff(e, want) <= 8 * test::eps<T> * ew * std::fmax(1.0L, nv));
    // log(exp(q)) == q while |v| < pi (the principal branch); exp(log(q)) == q always.
    if (nv < 3) CHECK(qdiff(hamilton::log(e), q) <= 16 * test::eps<T> * std::fmax(1.0L, nv));
    CHECK(qdiff(hamilton::exp(hamilton::log(q)), q) <=
          16 * test::eps<T> * std::fmax(T(1), q.norm()));
  }
  // exp of a pure quaternion v/2 is the rotation by v.
  const Vector3<T> v{T(0.3), T(-1.2), T(0.4)};
  const Q ev = hamilton::exp(Q{T(0), v * T(0.5)});
  CHECK(qdiff(ev, from_rotation_vector<T>(v).quaternion()) <= 4 * test::eps<T>);
  // Exact at zero, series just above it.
  CHECK(hamilton::exp(Q{}) == Q{1, 0, 0, 0});
  CHECK(hamilton::log(Q{1, 0, 0, 0}) == Q{});
  const long double h = std::sqrt(std::sqrt(static_cast<long double>(test::eps<T>)));
  for (const long double f : {1e-20L, 0.5L, 0.999L, 1.001L, 2.0L}) {
    const T s = static_cast<T>(h * f);
    const Q e = hamilton::exp(Q{0, s, 0, 0});
    CHECK(std::fabs(e.x() - std::sin(static_cast<long double>(s))) <= 2 * test::eps<T> * s);
    CHECK(std::fabs(e.w() - std::cos(static_cast<long double>(s))) <= test::eps<T>);
  }
  // Large w: components that fit stay finite, zero components stay zero (no 0 * inf).
  const T wbig =
      static_cast<T>(std::log(static_cast<long double>(std::numeric_limits<T>::max())) + 0.1L);
  const Q big = hamilton::exp(Q{wbig, T(1.5), 0, 0});  // e^w overflows, e^w cos 1.5 does not
  CHECK(std::isfinite(big.w()));
  const long double eh = std::exp(static_cast<long double>(wbig) / 2);  // e^w itself overflows
  CHECK(std::fabs(big.w() / (eh * std::cos(1.5L)) / eh - 1) <= 8 * test::eps<T>);
  CHECK(big.y() == 0);
  CHECK(big.z() == 0);
  const Q huge = hamilton::exp(Q{T(4) * wbig, 1, 0, 0});
  CHECK(std::isinf(huge.w()));
  CHECK(huge.y() == 0);
  // Documented special values.
  const Q lm = hamilton::log(Q{-2, 0, 0, 0});
  CHECK(std::fabs(lm.w() - std::log(T(2))) <= test::eps<T>);
  CHECK(lm.x() == static_cast<T>(pi_l));
  CHECK(hamilton::log(Q{}).w() == -std::numeric_limits<T>::infinity());
  CHECK(std::isnan(hamilton::log(Q{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0}).w()));
}

TEMPLATE_TEST_CASE("pow(q, t) equals exp(t log q)", "[representation]", float, double,
                   long double) {
  using T = TestType;
  auto g = test::rng(34);
  std::uniform_real_distribution<long double> tdist(-3.0L, 3.0L);
  for (int n = 0; n < 2000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const T t = static_cast<T>(tdist(g));
    const Quaternion<T> via_exp = hamilton::exp(t * hamilton::log(q.quaternion()));
    CHECK(qdiff(hamilton::pow(q, t).quaternion(), via_exp) <= 16 * test::eps<T>);
  }
}

// ---------------------------------------------------------------------------------------
// from_matrix, hardened.

TEMPLATE_TEST_CASE("from_matrix is exact for scaled rotations and unit for every finite matrix",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(35);
  const T big = std::numeric_limits<T>::max() / T(8);
  const T small = std::numeric_limits<T>::min() * T(8);
  for (int n = 0; n < 2000; ++n) {
    const U q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const Matrix3<T> m = q.to_matrix();
    for (const T s : {T(1), T(1e-3), T(3), T(1e20), big, small}) {
      INFO("scale " << s);
      CHECK(rotation_diff(U::from_matrix(s * m), q) <= 8 * test::eps<T>);
    }
    // A reflection -R gives R back (documented), whatever the scale.
    CHECK(rotation_diff(U::from_matrix(T(-2) * m), q) <= 8 * test::eps<T>);
    // Arbitrary finite matrices, huge entries included: a unit quaternion.
    std::uniform_real_distribution<T> e(T(-1), T(1));
    Matrix3<T> junk;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) junk(i, j) = e(g) * (n % 3 == 0 ? big : T(1));
    }
    CHECK(std::fabs(U::from_matrix(junk).quaternion().norm() - 1) <= 4 * test::eps<T>);
  }
  CHECK(U::from_matrix(Matrix3<T>{}) == U::identity());
  Matrix3<T> inf_m = Matrix3<T>::identity();
  inf_m(0, 0) = std::numeric_limits<T>::infinity();
  CHECK(std::isnan(U::from_matrix(inf_m).w()));
  // diag(1, 1, -1), a mirror: the rotation of -M = diag(-1, -1, 1), pi about z.
  CHECK(rotation_diff(U::from_matrix(Matrix3<T>{1, 0, 0, 0, 1, 0, 0, 0, -1}),
                      U::from_wxyz(0, 0, 0, 1)) == 0);
}

// ---------------------------------------------------------------------------------------
// from_two_vectors.

TEMPLATE_TEST_CASE("from_two_vectors rotates a onto b to a few ulp, antiparallel included",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(36);
  std::uniform_real_distribution<long double> len(-30.0L, 30.0L);
  for (int n = 0; n < 10000; ++n) {
    const Vector3<T> a = random_unit<T>(g) * static_cast<T>(std::pow(10.0L, len(g)));
    const Vector3<T> b = random_unit<T>(g) * static_cast<T>(std::pow(10.0L, len(g)));
    const U q = U::from_two_vectors(a, b);
    CHECK(std::fabs(q.quaternion().norm() - 1) <= 2 * test::eps<T>);
    CHECK((q * a.normalized() - b.normalized()).norm() <= 8 * test::eps<T>);
    // The smallest rotation: its angle is the angle between a and b, its axis normal to both.
    const long double ang =
        std::atan2(static_cast<long double>(a.normalized().cross(b.normalized()).norm()),
                   static_cast<long double>(a.normalized().dot(b.normalized())));
    CHECK(std::fabs(q.angle() - ang) <= 16 * test::eps<T>);
  }
  // b = -a + e p for e down to 0 (Eigen loses 1.8e-5 at e = 1e-5 in double).
  for (int n = 0; n < 200; ++n) {
    const Vector3<T> a = random_unit<T>(g);
    const Vector3<T> p = random_unit<T>(g);
    for (const long double e :
         {1e-1L, 1e-3L, 1e-5L, 1e-7L, 1e-9L, 1e-12L, 1e-15L, 1e-20L, 1e-30L, 0.0L}) {
      const Vector3<T> b = -a + p * static_cast<T>(e);
      const U q = U::from_two_vectors(a, b);
      INFO("e = " << static_cast<double>(e));
      CHECK((q * a - b.normalized()).norm() <= 8 * test::eps<T>);
      CHECK(std::fabs(q.quaternion().norm() - 1) <= 2 * test::eps<T>);
    }
  }
  // One ulp away from exactly antiparallel, in each component.
  for (int n = 0; n < 1000; ++n) {
    const Vector3<T> a = random_unit<T>(g) * T(3);
    for (std::size_t i = 0; i < 3; ++i) {
      Vector3<T> b = -a;
      b[i] = std::nextafter(b[i], n % 2 ? T(10) : T(-10));
      const U q = U::from_two_vectors(a, b);
      CHECK((q * a.normalized() - b.normalized()).norm() <= 8 * test::eps<T>);
    }
  }
  const Vector3<T> a{1, 2, 3};
  CHECK(U::from_two_vectors(a, T(5) * a) == U::identity());  // parallel: exactly the identity
  const U half = U::from_two_vectors(a, -a);
  CHECK(half.w() == 0);
  CHECK(std::fabs(half.vec().dot(a)) <= 4 * test::eps<T>);  // a half-turn about an axis normal to a
  CHECK(U::from_two_vectors(Vector3<T>{}, a) == U::identity());
  CHECK(U::from_two_vectors(a, Vector3<T>{}) == U::identity());
}

// ---------------------------------------------------------------------------------------
// Equality of rotations, swing-twist, Eigen's AngleAxis.

// Seeds in fuzz/corpus/two_vectors/regression-*: b = -14.75 a plus a subnormal
// perpendicular part. The cross product lies in the subnormals, where its direction is
// meaningless; the pair counts as antiparallel (the perpendicular part is 1e-44 of |b|):
// a goes onto -a, by a half-turn about an axis perpendicular to a.
TEST_CASE("from_two_vectors with a subnormal cross product is a half-turn perpendicular to a",
          "[representation]") {
  const Vector3<float> a{2.0f, 0.0078125f, 0.0f};
  const Vector3<float> b{-29.5f, -0.115234375f, 3.57331108e-43f};
  const UnitQuaternion<float> q = UnitQuaternion<float>::from_two_vectors(a, b);
  const Vector3<float> r = q.rotate(a.normalized());
  const Vector3<float> want = -a.normalized();
  INFO(q << " takes a/|a| to " << r);
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::fabs(r[i] - want[i]) <= 4 * test::eps<float>);
}

TEMPLATE_TEST_CASE("q and -q are the same rotation: is_same_rotation and canonical",
                   "[representation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(37);
  for (int n = 0; n < 1000; ++n) {
    const U q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    CHECK(hamilton::is_same_rotation(q, -q));
    CHECK(q.canonical() == (-q).canonical());
    CHECK(q.canonical().w() >= 0);
    const U other = q * U::from_axis_angle(Vector3<T>::unit_x(), T(1e-2));
    CHECK(!hamilton::is_same_rotation(q, other));
    CHECK(hamilton::is_same_rotation(q, other, T(1.1e-2)));
  }
  const U w0 = U::from_wxyz(0, -1, 0, 0);
  CHECK(w0.canonical() == U::from_wxyz(0, 1, 0, 0));
  CHECK(U::from_wxyz(0, 0, -1, 0).canonical() == U::from_wxyz(0, 0, 1, 0));
}

// is_same_rotation's default tolerance is 8 eps of angle. Pairs b = a r, r a turn of
// k eps about a random axis: the true angle between a and b as stored (2 atan2(|v|, |w|) of
// a^-1 b, in long double from the normalised components) is k eps to within the
// rounding of b's components, and the angle is_same_rotation computes adds the rounding of
// a^-1 b (measured: 2.3 to 5.6 eps for k = 4, 30.3 to 33.6 eps for k = 32). So 4 eps apart
// is the same rotation and 32 eps apart is not, on either sheet.
TEMPLATE_TEST_CASE("is_same_rotation's default tolerance: 4 eps apart the same, 32 eps not",
                   "[representation]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(40);
  std::normal_distribution<T> normal(T(0), T(1));
  const auto true_angle = [](const U& a, const U& b) {
    const long double na = std::sqrt(static_cast<long double>(a.quaternion().squared_norm()));
    const long double nb = std::sqrt(static_cast<long double>(b.quaternion().squared_norm()));
    const test::RefQuat c = test::ref_mul({a.w() / na, -a.x() / na, -a.y() / na, -a.z() / na},
                                          {b.w() / nb, b.x() / nb, b.y() / nb, b.z() / nb});
    return 2 * std::atan2(std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z), std::fabs(c.w));
  };
  for (const int k : {4, 32}) {
    long double lo = INFINITY, hi = 0;
    int same = 0;
    const int pairs = 2000;
    for (int n = 0; n < pairs; ++n) {
      const U a = test::random_unit_quaternion<U>(g);
      const Vector3<T> axis{normal(g), normal(g), normal(g)};
      const U b = a * U::from_axis_angle(axis, T(k) * test::eps<T>);
      const long double angle = true_angle(a, b) / test::eps<T>;
      lo = std::fmin(lo, angle);
      hi = std::fmax(hi, angle);
      same += hamilton::is_same_rotation(a, b);
      same += hamilton::is_same_rotation(a, -b);
    }
    INFO(k << " eps apart: true angles from " << lo << " to " << hi << " eps; " << same << " of "
           << 2 * pairs << " the same rotation");
    CHECK(lo >= k - 2);  // the pairs are what they claim to be
    CHECK(hi <= k + 2);
    CHECK(same == (k == 4 ? 2 * pairs : 0));
  }
}

TEMPLATE_TEST_CASE("swing_twist splits q = swing * twist about the given axis", "[representation]",
                   float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(38);
  for (int n = 0; n < 10000; ++n) {
    const U q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const Vector3<T> axis = random_unit<T>(g) * T(3);
    const auto st = hamilton::swing_twist(q, axis);
    CHECK(component_diff(st.swing * st.twist, q) <= 8 * test::eps<T>);
    const Vector3<T> n_hat = axis.normalized();
    CHECK(st.twist.vec().cross(n_hat).norm() <= 4 * test::eps<T>);    // twist about the axis
    CHECK(std::fabs(st.swing.vec().dot(n_hat)) <= 8 * test::eps<T>);  // swing normal to it
  }
  // q entirely a half-turn about x, twist axis z: no twist component, identity twist.
  const U hx = U::from_wxyz(0, 1, 0, 0);
  const auto st = hamilton::swing_twist(hx, Vector3<T>::unit_z());
  CHECK(st.twist == U::identity());
  CHECK(st.swing == hx);
  CHECK(hamilton::swing_twist(hx, Vector3<T>{}).twist == U::identity());
  const U neg = U::from_wxyz(T(-0.8), T(0.6), 0, 0);
  const auto zt = hamilton::swing_twist(neg, Vector3<T>{});
  CHECK(zt.twist == U::identity());  // documented: a zero axis gives no twist
  CHECK(zt.swing == neg);
}

TEMPLATE_TEST_CASE("Eigen's AngleAxis converts both ways", "[representation]", float, double,
                   long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(39);
  std::uniform_real_distribution<T> ang(T(0), static_cast<T>(pi_l));
  for (int n = 0; n < 10000; ++n) {
    const Eigen::Matrix<T, 3, 1> axis = random_unit<T>(g).to_eigen();
    const Eigen::AngleAxis<T> aa(ang(g), axis);
    const U q(aa);
    CHECK(rotation_diff(q, U(Eigen::Quaternion<T>(aa))) <= 4 * test::eps<T>);
    const Eigen::AngleAxis<T> back = q.to_angle_axis();
    CHECK(std::fabs(back.angle() - aa.angle()) <= 8 * test::eps<T>);
    CHECK((back.axis() - aa.axis()).norm() <= 8 * test::eps<T>);
  }
}

// ---------------------------------------------------------------------------------------
// Compile time against run time for every new function (the constexpr math differs from
// std:: by at most 1 ulp, so the results agree to a few ulp of their scale).

namespace {
template <class T>
struct Probe {
  static constexpr std::size_t n = 44;
  static constexpr auto compute = [] {
    std::array<T, n> out{};
    const UnitQuaternion<T> q = UnitQuaternion<T>::from_wxyz(T(0.3), T(-0.5), T(0.7), T(0.2));
    const Vector3<T> e = to_euler(q, hamilton::EulerAxes::YXZ, hamilton::EulerFrame::intrinsic);
    out[0] = e[0];
    out[1] = e[1];
    out[2] = e[2];
    const auto f = from_euler<T>(Vector3<T>{T(2), T(-1), T(0.5)}, hamilton::EulerAxes::ZXZ,
                                 hamilton::EulerFrame::extrinsic);
    out[3] = f.w();
    out[4] = f.x();
    const auto tv =
        UnitQuaternion<T>::from_two_vectors(Vector3<T>{1, 2, 3}, Vector3<T>{-1, T(-2.001), -3});
    out[5] = tv.w();
    out[6] = tv.y();
    const Quaternion<T> ex = hamilton::exp(Quaternion<T>{T(0.2), T(0.4), T(-0.1), T(1.5)});
    out[7] = ex.w();
    out[8] = ex.z();
    const Quaternion<T> lg = hamilton::log(Quaternion<T>{T(-0.2), T(0.4), T(-0.1), T(1.5)});
    out[9] = lg.w();
    out[10] = lg.x();
    out[11] = hamilton::orthonormalize(Matrix3<T>{1, T(0.01), 0, T(0.02), 1, 0, 0, 0, T(1.01)},
                                       hamilton::Orthonormalization::nearest)(0, 1);
    out[12] = hamilton::Rotation2D<T>::from_angle(T(2.5)).angle();
    out[13] = to_rotation_vector(q)[1];
    out[14] = hamilton::pow(q, T(0.3)).x();
    out[15] = UnitQuaternion<T>::from_matrix(T(3) * q.to_matrix()).y();
    out[16] = from_rotation_vector<T>(Vector3<T>{T(0.1), T(2), T(-0.4)}).z();
    out[17] = hamilton::swing_twist(q, Vector3<T>{1, 1, 0}).twist.w();
    out[18] = (-q).canonical().z();
    const hamilton::Transform<T> tf{q, Vector3<T>{1, 2, 3}};
    out[19] = (tf.inverse() * Vector3<T>{T(0.5), -1, 2})[2];
    const Matrix3<T> drift{1, T(0.01), 0, T(0.02), 1, 0, 0, 0, T(1.01)};
    out[20] = hamilton::orthonormalize(drift, hamilton::Orthonormalization::gram_schmidt)(1, 0);
    out[21] = hamilton::orthonormalize(drift, hamilton::Orthonormalization::newton_higham)(1, 0);
    out[22] = hamilton::orthonormalize(drift, hamilton::Orthonormalization::first_order)(1, 0);
    // nearest with det < 0 (constexpr: Newton and the smallest eigenvector; run time: SVD)
    const Matrix3<T> improper{T(-1), T(0.1), 0, T(0.05), 1, T(0.2), 0, 0, T(0.9)};
    out[23] = hamilton::orthonormalize(improper, hamilton::Orthonormalization::nearest)(0, 0);
    out[24] = hamilton::orthonormalize(improper, hamilton::Orthonormalization::nearest)(1, 2);
    const auto r2 = UnitQuaternion<T>::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.3));
    out[37] = hamilton::slerp(q, r2, T(0.3)).w();
    out[38] = hamilton::slerp(q, r2, T(1.7)).x();
    out[39] = hamilton::slerp_long(q, r2, T(0.3)).y();
    out[40] = hamilton::nlerp(q, r2, T(0.3)).z();
    out[41] = hamilton::angular_distance(q, r2);
    const UnitQuaternion<T> three[] = {q, r2, f};
    out[42] = hamilton::average<T>(std::span<const UnitQuaternion<T>>(three)).x();
    out[43] = hamilton::squad_spline<T>(std::span<const UnitQuaternion<T>>(three), T(0.6)).y();
    for (std::size_t i = 0; i < 12; ++i) {
      const auto axes = static_cast<hamilton::EulerAxes>(i);
      out[25 + i] = to_euler(
          q, axes,
          i % 2 ? hamilton::EulerFrame::intrinsic : hamilton::EulerFrame::extrinsic)[i % 3];
    }
    return out;
  };
  static constexpr std::array<T, n> at_compile_time = compute();
};
}  // namespace

TEMPLATE_TEST_CASE("the new functions give the same at compile time as at run time",
                   "[representation]", float, double, long double) {
  using T = TestType;
  const auto runtime = Probe<T>::compute();
  for (std::size_t i = 0; i < Probe<T>::n; ++i) {
    INFO("probe " << i << ": compile time " << Probe<T>::at_compile_time[i] << ", run time "
                  << runtime[i]);
    if (i == 37 && !std::is_same_v<T, long double>) {
      // slerp with 0 < t < 1 in float and double is pure arithmetic: the same bits
      // (interpolation_test.cpp compares more inputs).
      CHECK(Probe<T>::at_compile_time[i] == runtime[i]);
    } else {
      CHECK(std::fabs(Probe<T>::at_compile_time[i] - runtime[i]) <=
            8 * test::eps<T> * std::fmax(T(1), std::fabs(runtime[i])));
    }
  }
}

// ---------------------------------------------------------------------------------------
// Curated rotations through every conversion.

TEMPLATE_TEST_CASE("curated rotations survive every conversion", "[representation]", float, double,
                   long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T h = static_cast<T>(std::sqrt(0.5L));
  const U cases[] = {U::identity(),
                     U::from_wxyz(0, 1, 0, 0),
                     U::from_wxyz(0, 0, 1, 0),
                     U::from_wxyz(0, 0, 0, 1),
                     U::from_axis_angle(Vector3<T>{1, 2, 3}, T(1e-8)),
                     U::from_axis_angle(Vector3<T>{-1, 0, 2}, static_cast<T>(pi_l) - T(1e-8)),
                     U::from_axis_angle(Vector3<T>{3, -1, 1}, static_cast<T>(pi_l) - T(1e-9)),
                     U::from_wxyz(0, T(0.6), T(-0.8), 0),
                     U::from_wxyz(T(-0.9), T(0.1), T(0.3), T(-0.2)),
                     U::from_wxyz(h, h, 0, 0),
                     U::from_wxyz(T(-1), 0, 0, 0)};
  for (const U& q : cases) {
    INFO("q = " << q);
    CHECK(rotation_diff(U::from_matrix(q.to_matrix()), q) <= 8 * test::eps<T>);
    CHECK(rotation_diff(U::from_matrix(T(7) * q.to_matrix()), q) <= 8 * test::eps<T>);
    CHECK(rotation_diff(from_rotation_vector<T>(to_rotation_vector(q)), q) <= 8 * test::eps<T>);
    CHECK(rotation_diff(U::from_axis_angle(q.axis(), q.angle()), q) <= 8 * test::eps<T>);
    CHECK(rotation_diff(U(hamilton::exp(hamilton::log(q.quaternion()))), q) <= 8 * test::eps<T>);
    const auto half = hamilton::pow(q, T(0.5));
    CHECK(test::rotation_diff(half * half, q) <= 8 * test::eps<T>);
    const Vector3<T> p{T(0.3), T(-1), T(2)};
    CHECK((U::from_two_vectors(p, q * p) * p - q * p).norm() <= 16 * test::eps<T> * p.norm());
    const auto st = hamilton::swing_twist(q, Vector3<T>{0, 1, 1});
    CHECK(rotation_diff(st.swing * st.twist, q) <= 8 * test::eps<T>);
    CHECK(q.canonical().w() >= 0);
    CHECK(hamilton::is_same_rotation(q.canonical(), q));
  }
}

TEMPLATE_TEST_CASE(
    "exp of a real quaternion is std::exp of its w, and log/to_rotation_vector give +0",
    "[representation]", float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  auto g = test::rng(77);
  std::uniform_real_distribution<long double> d(-80.0L, 80.0L);
  for (int n = 0; n < 2000; ++n) {
    const T w = static_cast<T>(d(g));
    const Q e = hamilton::exp(Q{w, 0, 0, 0});
    // Bit for bit: one correctly rounded exponential, not e^(w/2) squared (1 ulp off for
    // about half of all w).
    REQUIRE(e.w() == std::exp(w));
    REQUIRE((e.x() == T(0) && e.y() == T(0) && e.z() == T(0)));
  }
  // Beyond ln max: +inf, and no NaN in the zero components.
  const T huge = std::log(std::numeric_limits<T>::max()) * T(1.5);
  const Q big = hamilton::exp(Q{huge, 0, 0, 0});
  CHECK(big.w() == std::numeric_limits<T>::infinity());
  CHECK((big.x() == T(0) && big.y() == T(0) && big.z() == T(0)));
  // Zero vector parts come out as +0, whatever the sign of the input's zeros.
  const Q l = hamilton::log(Q{2, -T(0), -T(0), -T(0)});
  CHECK((!std::signbit(l.x()) && !std::signbit(l.y()) && !std::signbit(l.z())));
  const auto r = to_rotation_vector(-UnitQuaternion<T>::identity());
  CHECK((!std::signbit(r.x()) && !std::signbit(r.y()) && !std::signbit(r.z())));
}
