// hamilton/unit_quaternion.hpp: rotate, compose, to/from matrix, axis-angle, pow,
// from_two_vectors, swing_twist, is_same_rotation and canonical, against a long-double
// reference written from the definitions, the classical matrix formulas, Eigen::Quaternion,
// and hand-derived values; the representation properties of the rotation matrix; and the
// degenerate input (rows of docs/degenerate-input.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "representation_properties.hpp"
#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

template class hamilton::UnitQuaternion<float>;
template class hamilton::UnitQuaternion<double>;
template class hamilton::UnitQuaternion<long double>;
template class hamilton::Vector3<float>;
template class hamilton::Vector3<double>;
template class hamilton::Vector3<long double>;
template class hamilton::Matrix<float, 3, 3>;
template class hamilton::Matrix<double, 3, 3>;
template class hamilton::Matrix<long double, 3, 3>;

namespace {

template <class T>
test::RefQuat to_ref(const UnitQuaternion<T>& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

template <class T>
long double max_abs_diff(const Matrix3<T>& a, const Matrix3<T>& b) {
  return test::max_abs_diff_3x3(a, b);
}

template <class T>
long double max_abs_diff(const Vector3<T>& a, const long double (&b)[3]) {
  return std::fmax(std::fabs(a[0] - b[0]),
                   std::fmax(std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])));
}

template <class T>
Vector3<T> random_point(std::mt19937_64& g) {
  std::uniform_real_distribution<T> d(T(-10), T(10));
  return {d(g), d(g), d(g)};
}

using test::pi_l;

using test::rotation_diff;

using test::diff_to_ref;
using test::qdiff;
using test::random_unit;

template <class T>
long double component_diff(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  long double m = 0;
  for (int i = 0; i < 4; ++i) {
    m = std::fmax(m, std::fabs(static_cast<long double>(a.data()[i]) - b.data()[i]));
  }
  return m;
}
}  // namespace

TEMPLATE_TEST_CASE("rotate equals q (0,p) conj(q) computed from the definition in long double",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(20);
  for (int n = 0; n < 10000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const auto p = random_point<T>(g);
    const long double pl[3] = {p[0], p[1], p[2]};
    long double want[3];
    test::ref_rotate(to_ref(q), pl, want);
    const Vector3<T> got = q * p;
    CHECK(max_abs_diff(got, want) <= 8 * test::eps<T> * 10);
  }
}

TEMPLATE_TEST_CASE("to_matrix matches the seed's unit-form and homogeneous-form formulas",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(21);
  for (int n = 0; n < 10000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    // q = a + bi + cj + dk, formulas evaluated in long double on q's own components.
    const long double a = q.w(), b = q.x(), c = q.y(), d = q.z();
    const long double unit[3][3] = {
        {1 - 2 * c * c - 2 * d * d, 2 * b * c - 2 * a * d, 2 * b * d + 2 * a * c},
        {2 * b * c + 2 * a * d, 1 - 2 * b * b - 2 * d * d, 2 * c * d - 2 * a * b},
        {2 * b * d - 2 * a * c, 2 * c * d + 2 * a * b, 1 - 2 * b * b - 2 * c * c}};
    const long double homogeneous[3][3] = {
        {a * a + b * b - c * c - d * d, 2 * b * c - 2 * a * d, 2 * b * d + 2 * a * c},
        {2 * b * c + 2 * a * d, a * a - b * b + c * c - d * d, 2 * c * d - 2 * a * b},
        {2 * b * d - 2 * a * c, 2 * c * d + 2 * a * b, a * a - b * b - c * c + d * d}};
    const Matrix3<T> r = q.to_matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        CHECK(std::fabs(r(i, j) - unit[i][j]) <= 4 * test::eps<T>);
        // |q| = 1 only to rounding, so the two forms differ by O(eps).
        CHECK(std::fabs(r(i, j) - homogeneous[i][j]) <= 8 * test::eps<T>);
      }
    }
    // R p == q p conj(q)
    const auto p = random_point<T>(g);
    CHECK(max_abs_diff(r * p, {(q * p)[0], (q * p)[1], (q * p)[2]}) <= 16 * test::eps<T> * 10);
  }
}

TEMPLATE_TEST_CASE("to_matrix(q2 * q1) == to_matrix(q2) * to_matrix(q1): q1 is applied first",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(22);
  for (int n = 0; n < 10000; ++n) {
    const auto q1 = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const auto q2 = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    CHECK(max_abs_diff((q2 * q1).to_matrix(), q2.to_matrix() * q1.to_matrix()) <=
          12 * test::eps<T>);
    const auto p = random_point<T>(g);
    const Vector3<T> seq = q2 * (q1 * p);
    const Vector3<T> comp = (q2 * q1) * p;
    CHECK(max_abs_diff(comp, {seq[0], seq[1], seq[2]}) <= 16 * test::eps<T> * 10);
  }
  // A hand case: 90 degrees about z, then 90 degrees about x, takes x to z.
  const auto rz = UnitQuaternion<T>::from_axis_angle(Vector3<T>::unit_z(), T(pi_l / 2));
  const auto rx = UnitQuaternion<T>::from_axis_angle(Vector3<T>::unit_x(), T(pi_l / 2));
  const Vector3<T> p = (rx * rz) * Vector3<T>::unit_x();
  CHECK(max_abs_diff(p, {0.0L, 0.0L, 1.0L}) <= 4 * test::eps<T>);
}

TEMPLATE_TEST_CASE("rotation, composition and matrices agree with Eigen::Quaternion on 10000 cases",
                   "[rotation]", float, double) {
  using T = TestType;
  auto g = test::rng(23);
  for (int n = 0; n < 10000; ++n) {
    const auto q1 = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const auto q2 = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const Eigen::Quaternion<T> e1 = q1.to_eigen(), e2 = q2.to_eigen();
    const Eigen::Matrix<T, 3, 1> p = random_point<T>(g);
    const Eigen::Matrix<T, 3, 1> mine = q1 * p;
    const Eigen::Matrix<T, 3, 1> theirs = e1 * p;
    CHECK((mine - theirs).norm() <= 16 * test::eps<T> * 10);
    const Eigen::Matrix<T, 3, 3> m1 = q1.to_matrix();
    CHECK((m1 - e1.toRotationMatrix()).norm() <= 8 * test::eps<T>);
    const UnitQuaternion<T> comp(e2 * e1);
    CHECK(rotation_diff(q2 * q1, comp) <= 8 * test::eps<T>);
    const UnitQuaternion<T> back(Eigen::Quaternion<T>(e1.toRotationMatrix()));
    CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(e1.toRotationMatrix()), back) <=
          8 * test::eps<T>);
  }
}

TEMPLATE_TEST_CASE("from_matrix inverts to_matrix, also at and near pi about each axis",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(24);
  for (int n = 0; n < 10000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const auto back = UnitQuaternion<T>::from_matrix(q.to_matrix());
    CHECK(rotation_diff(back, q) <= 8 * test::eps<T>);
    CHECK(std::fabs(back.quaternion().norm() - 1) <= 2 * test::eps<T>);
  }
  const Vector3<T> axes[] = {Vector3<T>::unit_x(), Vector3<T>::unit_y(), Vector3<T>::unit_z(),
                             Vector3<T>{1, 1, 1}, Vector3<T>{-1, 2, T(0.5)}};
  const long double offsets[] = {0.0L, 1e-3L, 1e-6L, 1e-9L, 1e-12L, 1e-15L};
  for (const auto& axis : axes) {
    for (const long double off : offsets) {
      for (const long double angle : {pi_l - off, pi_l + off, off}) {
        const auto q = UnitQuaternion<T>::from_axis_angle(axis, static_cast<T>(angle));
        const auto back = UnitQuaternion<T>::from_matrix(q.to_matrix());
        INFO("axis " << axis << " angle " << static_cast<double>(angle));
        CHECK(rotation_diff(back, q) <= 8 * test::eps<T>);
      }
    }
  }
  // Exact rotations by pi: the quaternion is a pure unit vector.
  const Matrix3<T> rx_pi{1, 0, 0, 0, -1, 0, 0, 0, -1};
  CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(rx_pi),
                      UnitQuaternion<T>::from_wxyz(0, 1, 0, 0)) <= test::exact_or_eps<T>(1));
  const Matrix3<T> ry_pi{-1, 0, 0, 0, 1, 0, 0, 0, -1};
  CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(ry_pi),
                      UnitQuaternion<T>::from_wxyz(0, 0, 1, 0)) <= test::exact_or_eps<T>(1));
  const Matrix3<T> rz_pi{-1, 0, 0, 0, -1, 0, 0, 0, 1};
  CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(rz_pi),
                      UnitQuaternion<T>::from_wxyz(0, 0, 0, 1)) <= test::exact_or_eps<T>(1));
  CHECK(UnitQuaternion<T>::from_matrix(Matrix3<T>::identity()) == UnitQuaternion<T>{});
}

TEMPLATE_TEST_CASE("from_matrix gives a unit result for matrices that are not rotations",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(25);
  std::uniform_real_distribution<T> noise(T(-1e-3), T(1e-3));
  for (int n = 0; n < 1000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    Matrix3<T> m = q.to_matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) m(i, j) += noise(g);
    }
    const auto p = UnitQuaternion<T>::from_matrix(m);
    CHECK(std::fabs(p.quaternion().norm() - 1) <= 2 * test::eps<T>);
    CHECK(rotation_diff(p, q) <= T(3e-3));  // a nearby rotation
    const auto s = UnitQuaternion<T>::from_matrix(T(3) * q.to_matrix());
    CHECK(std::fabs(s.quaternion().norm() - 1) <= 2 * test::eps<T>);
  }
  CHECK(UnitQuaternion<T>::from_matrix(Matrix3<T>{}) == UnitQuaternion<T>{});  // documented
  if (test::ieee) {
    Matrix3<T> nan_m = Matrix3<T>::identity();
    nan_m(1, 2) = std::numeric_limits<T>::quiet_NaN();
    CHECK(std::isnan(UnitQuaternion<T>::from_matrix(nan_m).w()));
  }
}

TEMPLATE_TEST_CASE("from_axis_angle normalises the axis and treats a zero axis as no rotation",
                   "[rotation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T h = static_cast<T>(std::sqrt(0.5L));
  // 90 degrees about z: (cos 45, 0, 0, sin 45); takes x to y.
  const U q = U::from_axis_angle(Vector3<T>{0, 0, 2}, T(pi_l / 2));
  CHECK(std::fabs(q.w() - h) <= test::eps<T>);
  CHECK(std::fabs(q.z() - h) <= test::eps<T>);
  CHECK(q.x() == 0);
  CHECK(max_abs_diff(q * Vector3<T>::unit_x(), {0.0L, 1.0L, 0.0L}) <= 2 * test::eps<T>);
  for (const T len :
       {std::numeric_limits<T>::max() / 2, std::numeric_limits<T>::denorm_min(), T(1e-30), T(3)}) {
    if (!test::ieee && len != T(3)) continue;  // -ffast-math: moderate lengths only
    const U r = U::from_axis_angle(Vector3<T>{0, 0, len}, T(pi_l / 2));
    INFO("axis length " << len);
    CHECK(rotation_diff(r, q) <= 2 * test::eps<T>);
  }
  if (test::ieee) {
    // Several extreme components at once: the norm must not overflow, and denormal
    // components must not lose the direction.
    const T mx = std::numeric_limits<T>::max();
    const T dn = std::numeric_limits<T>::denorm_min();
    const T sub = std::numeric_limits<T>::min() / T(1024);  // subnormal with 13+ bits
    const U diag = U::from_axis_angle(Vector3<T>{1, 1, 1}, T(2));
    const U diag2 = U::from_axis_angle(Vector3<T>{1, 1, 0}, T(2));
    for (const Vector3<T>& axis :
         {Vector3<T>{mx, mx, mx}, Vector3<T>{mx / 2, mx / 2, mx / 2}, Vector3<T>{sub, sub, sub}}) {
      const U r = U::from_axis_angle(axis, T(2));
      INFO("axis " << axis);
      CHECK(std::fabs(r.quaternion().norm() - 1) <= 2 * test::eps<T>);
      CHECK(rotation_diff(r, diag) <= 4 * test::eps<T>);
    }
    const U dd2 = U::from_axis_angle(Vector3<T>{dn, dn, 0}, T(2));
    CHECK(std::fabs(dd2.quaternion().norm() - 1) <= 2 * test::eps<T>);
    CHECK(rotation_diff(dd2, diag2) <= 4 * test::eps<T>);
    const U inf_axis =
        U::from_axis_angle(Vector3<T>{std::numeric_limits<T>::infinity(), 0, 0}, T(1));
    CHECK(std::isnan(inf_axis.w()));
    CHECK(std::isnan(inf_axis.x()));
  }
  CHECK(U::from_axis_angle(Vector3<T>{}, T(1)) == U::identity());
  if (test::ieee) {
    CHECK(std::isnan(
        U::from_axis_angle(Vector3<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0}, T(1)).w()));
    CHECK(std::isnan(
        U::from_axis_angle(Vector3<T>::unit_x(), std::numeric_limits<T>::quiet_NaN()).w()));
  }
}

TEMPLATE_TEST_CASE("angle and axis recover the axis-angle pair, angle in [0, pi]", "[rotation]",
                   float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(26);
  std::uniform_real_distribution<long double> ang(0.0L, pi_l);
  for (int n = 0; n < 10000; ++n) {
    const test::RefQuat d = test::random_ref_rotation(g);
    const Vector3<T> axis =
        Vector3<T>{static_cast<T>(d.x), static_cast<T>(d.y), static_cast<T>(d.z)}.normalized();
    const long double a = ang(g);
    const U q = U::from_axis_angle(axis, static_cast<T>(a));
    CHECK(std::fabs(q.angle() - a) <= 8 * test::eps<T>);
    CHECK(max_abs_diff(q.axis(), {axis[0], axis[1], axis[2]}) <= 8 * test::eps<T>);
    // The same rotation the long way round (2 pi - a about -axis) reports a about axis.
    const U r = U::from_axis_angle(-axis, static_cast<T>(2 * pi_l - a));
    CHECK(std::fabs(r.angle() - a) <= 16 * test::eps<T>);
    CHECK((-q).angle() == q.angle());
  }
  // Tiny angles are not lost (acos(w) would return 0 below about 1e-8 in double).
  for (const long double tiny : {1e-10L, 1e-20L, 1e-30L}) {
    const U q = U::from_axis_angle(Vector3<T>::unit_y(), static_cast<T>(tiny));
    CHECK(std::fabs(q.angle() - tiny) <= 2 * test::eps<T> * tiny);
    if (test::ieee) {
      CHECK(q.axis() == Vector3<T>::unit_y());
    }
  }
  // A rotation by an angle so small that v is subnormal still has a unit axis.
  const U very_small = U::unchecked(Quaternion<T>{1, 0, std::numeric_limits<T>::denorm_min(),
                                                  std::numeric_limits<T>::denorm_min()});
  CHECK(std::fabs(very_small.axis().norm() - 1) <= 2 * test::eps<T>);
  CHECK(U::identity().angle() == 0);
  CHECK(U::identity().axis() == Vector3<T>::unit_x());  // the documented choice
  const U half_turn = U::from_wxyz(0, 0, 0, 1);
  CHECK(std::fabs(half_turn.angle() - static_cast<T>(pi_l)) <= test::eps<T>);
  CHECK(half_turn.axis() == Vector3<T>::unit_z());
}

TEMPLATE_TEST_CASE("the inverse undoes the rotation, and -q is the same rotation", "[rotation]",
                   float, double, long double) {
  using T = TestType;
  auto g = test::rng(27);
  for (int n = 0; n < 1000; ++n) {
    const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    CHECK(q.inverse() == q.conjugate());
    CHECK(rotation_diff(q * q.inverse(), UnitQuaternion<T>{}) <= 2 * test::eps<T>);
    const auto p = random_point<T>(g);
    const Vector3<T> back = q.inverse() * (q * p);
    CHECK(max_abs_diff(back, {p[0], p[1], p[2]}) <= 32 * test::eps<T> * 10);
    CHECK(max_abs_diff((-q).to_matrix(), q.to_matrix()) == 0);
    CHECK(-q != q);
  }
  CHECK(UnitQuaternion<T>{}.quaternion() == Quaternion<T>{1, 0, 0, 0});
}

namespace {
constexpr double probe_angles[] = {0.0, 1e-9, 0.3, 1.0, 2.0, 3.0, 3.141592653589793, 5.5};
}

TEST_CASE("constexpr rotations equal the run-time ones to within 1 ulp", "[rotation]") {
  using U = UnitQuaternion<double>;
  const auto& angles = probe_angles;
  constexpr auto compile_time = [] {
    std::array<double, 8 * 6> out{};
    for (std::size_t i = 0; i < 8; ++i) {
      const U q = U::from_axis_angle(Vector3<double>{1, -2, 0.5}, probe_angles[i]);
      const auto back = U::from_matrix(q.to_matrix());
      out[6 * i + 0] = q.w();
      out[6 * i + 1] = q.x();
      out[6 * i + 2] = q.angle();
      out[6 * i + 3] = q.to_matrix()(0, 1);
      out[6 * i + 4] = back.w();
      out[6 * i + 5] = (q * Vector3<double>{1, 2, 3}).z();
    }
    return out;
  }();
  for (std::size_t i = 0; i < 8; ++i) {
    const U q = U::from_axis_angle(Vector3<double>{1, -2, 0.5}, angles[i]);
    const auto back = U::from_matrix(q.to_matrix());
    INFO("angle " << angles[i]);
    CHECK(test::ulp_distance(compile_time[6 * i + 0], q.w()) <= 1);
    CHECK(test::ulp_distance(compile_time[6 * i + 1], q.x()) <= 1);
    CHECK(test::ulp_distance(compile_time[6 * i + 2], q.angle()) <= 1);
    // Entries computed from the (<= 1 ulp) components: a few ulp of the entry's scale.
    CHECK(std::fabs(compile_time[6 * i + 3] - q.to_matrix()(0, 1)) <= 4 * test::eps<double>);
    CHECK(std::fabs(compile_time[6 * i + 4] - back.w()) <= 4 * test::eps<double>);
    CHECK(std::fabs(compile_time[6 * i + 5] - (q * Vector3<double>{1, 2, 3}).z()) <=
          16 * test::eps<double>);
  }
}

TEST_CASE("rotations, vectors and matrices print labelled", "[rotation]") {
  std::ostringstream os;
  os << UnitQuaternion<double>{} << ' ' << Vector3<double>{1, 2, 3} << ' '
     << Matrix3<double>::identity();
  CHECK(os.str() == "(w=1, x=0, y=0, z=0) (x=1, y=2, z=3) [[1, 0, 0], [0, 1, 0], [0, 0, 1]]");
}

// The shared property suite (representation_properties.hpp) for each representation.
TEMPLATE_TEST_CASE("the rotation matrix has the properties of a representation",
                   "[rotation][properties]", float, double, long double) {
  using T = TestType;
  test::check_representation_properties<T>(
      "matrix", [](const UnitQuaternion<T>& q) { return q.to_matrix(); },
      [](const Matrix3<T>& m) { return UnitQuaternion<T>::from_matrix(m); }, {4, 2, 0}, 801);
}

// ---------------------------------------------------------------------------------------
// pow, from_matrix, from_two_vectors, equality of rotations, swing-twist, Eigen's AngleAxis.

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
  if (test::ieee) {
    CHECK(hamilton::pow(q, T(0)) == U::identity());
    CHECK(hamilton::pow(U::identity(), T(0.3)) == U::identity());
  } else {  // within an eps under -ffast-math
    CHECK(component_diff(hamilton::pow(q, T(0)), U::identity()) <= test::eps<T>);
    CHECK(component_diff(hamilton::pow(U::identity(), T(0.3)), U::identity()) <= test::eps<T>);
  }
  const U minus_one = U::from_wxyz(-1, 0, 0, 0);
  const U root = hamilton::pow(minus_one, T(0.5));  // documented: about x
  CHECK(component_diff(root * root, minus_one) <= 4 * test::eps<T>);
  CHECK(std::fabs(root.x() - 1) <= test::eps<T>);
  // For w >= 0, pow(q, t) rotates by t times the angle.
  const U r = U::from_axis_angle(Vector3<T>{0, 1, 1}, T(1.2));
  CHECK(std::fabs(hamilton::pow(r, T(0.25)).angle() - T(0.3)) <= 4 * test::eps<T>);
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
    // Under -ffast-math, not the extreme scales max/8 and min*8 (test::ieee): their squares
    // or reciprocals are subnormal, which -ffast-math flushes to zero.
    for (const T s :
         {T(1), T(1e-3), T(3), T(1e20), test::ieee ? big : T(2), test::ieee ? small : T(0.5)}) {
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
  if (test::ieee) {
    Matrix3<T> inf_m = Matrix3<T>::identity();
    inf_m(0, 0) = std::numeric_limits<T>::infinity();
    CHECK(std::isnan(U::from_matrix(inf_m).w()));
  }
  // diag(1, 1, -1), a mirror: the rotation of -M = diag(-1, -1, 1), pi about z.
  CHECK(rotation_diff(U::from_matrix(Matrix3<T>{1, 0, 0, 0, 1, 0, 0, 0, -1}),
                      U::from_wxyz(0, 0, 0, 1)) <= test::exact_or_eps<T>(1));
}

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
    if (i == 37 && !std::is_same_v<T, long double> && test::ieee) {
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

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE("B3: the zero quaternion as a rotation: identity matrix, axis x, angle 0",
                   "[bad_input][B3]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  using U = UnitQuaternion<T>;
  // The only path from the zero quaternion to a rotation: normalized() gives the identity.
  CHECK(UnitQuaternion<T>(Q{}).to_matrix() == Matrix3<T>::identity());
  // unchecked() breaks its precondition |q| = 1 here; the unit-form formulas then give:
  const U z = U::unchecked(Q{});
  CHECK(z.to_matrix() == Matrix3<T>::identity());
  const Vector3<T> p{T(1.5), T(-2), T(0.25)};
  CHECK(z.rotate(p) == p);
  CHECK(z.axis() == Vector3<T>::unit_x());
  CHECK(z.angle() == 0);
  CHECK(all_nan(to_rotation_vector(z)));  // 0 * (2 / 0)
}

TEMPLATE_TEST_CASE("B4: axis() of the identity (and of -1) is the x axis, angle 0",
                   "[bad_input][B4]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(U::identity().axis() == Vector3<T>::unit_x());
  CHECK((-U::identity()).axis() == Vector3<T>::unit_x());
  CHECK(U::identity().angle() == 0);
  CHECK((-U::identity()).angle() == 0);
  const auto aa = U::identity().to_angle_axis();
  CHECK(aa.angle() == 0);
  CHECK(aa.axis() == Eigen::Matrix<T, 3, 1>(1, 0, 0));
  STATIC_REQUIRE(U::identity().axis() == Vector3<T>::unit_x());
}

TEMPLATE_TEST_CASE(
    "B11: from_axis_angle with a zero axis gives the identity for every angle but NaN",
    "[bad_input][B11]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  for (const T angle : {T(0), T(1), T(-7), huge<T>(), inf_v<T>(), -inf_v<T>()}) {
    INFO("angle " << angle);
    CHECK(U::from_axis_angle(Vector3<T>{}, angle) == U::identity());
    CHECK(U::from_axis_angle(Vector3<T>{-T(0), T(0), -T(0)}, angle) == U::identity());
  }
  // NaN is tested before zero: a NaN angle gives NaN also with a zero axis.
  CHECK(all_nan(U::from_axis_angle(Vector3<T>{}, nan_v<T>())));
  STATIC_REQUIRE(U::from_axis_angle(Vector3<T>{}, T(2)) == U::identity());
}

TEMPLATE_TEST_CASE("B12: from_axis_angle with a denormal or huge axis normalises it exactly",
                   "[bad_input][B12]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T angle = T(1);
  const L c = std::cos(0.5L), s = std::sin(0.5L);
  // Each component to 1 ulp of its own magnitude; the zero ones exactly 0.
  for (const T len : {denorm_v<T>, denormal<T>(), T(1), huge<T>(), max_v<T>}) {
    INFO("axis length " << len);
    CHECK(qulps(U::from_axis_angle(Vector3<T>{0, len, 0}, angle), c, 0, s, 0) <= 1);
    CHECK(qulps(U::from_axis_angle(Vector3<T>{-len, 0, 0}, angle), c, -s, 0, 0) <= 1);
  }
  // Several extreme components at once: (1, 1, 1) / sqrt(3).
  const L s3 = s / std::sqrt(3.0L);
  for (const T len : {denorm_v<T>, denormal<T>(), huge<T>(), max_v<T>}) {
    INFO("components " << len);
    CHECK(qulps(U::from_axis_angle(Vector3<T>{len, len, len}, angle), c, s3, s3, s3) <= 1);
    CHECK(qulps(U::from_axis_angle(Vector3<T>{len, -len, len}, angle), c, s3, -s3, s3) <= 1);
  }
}

TEMPLATE_TEST_CASE(
    "B13: from_axis_angle with NaN, an infinite axis component or an infinite angle is all NaN",
    "[bad_input][B13]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  for (std::size_t i = 0; i < 3; ++i) {
    Vector3<T> n{0, 0, 1}, f{0, 0, 1};
    n[i] = nan_v<T>();
    f[i] = inf_v<T>();
    INFO("component " << i);
    CHECK(all_nan(U::from_axis_angle(n, T(1))));
    CHECK(all_nan(U::from_axis_angle(f, T(1))));
  }
  CHECK(all_nan(U::from_axis_angle(Vector3<T>{0, 0, 1}, nan_v<T>())));
  CHECK(all_nan(U::from_axis_angle(Vector3<T>{0, 0, 1}, inf_v<T>())));
  CHECK(all_nan(U::from_axis_angle(Vector3<T>{0, 0, 1}, -inf_v<T>())));
}

TEMPLATE_TEST_CASE("B14: from_axis_angle with a huge angle reduces it exactly", "[bad_input][B14]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T angle = huge<T>();
  // cos and sin of the half angle (exact in T and in long double) in long double, whose
  // C library reduces its argument exactly and carries 11 bits more than double, rounded
  // to T: independent of the functions of T that from_axis_angle calls. An inexact
  // reduction of 1e300 (1e30) would give unrelated values; 1 ulp is the rounding of cos
  // and sin in T.
  const L half = static_cast<L>(angle) / 2;
  const T c = static_cast<T>(std::cos(half)), s = static_cast<T>(std::sin(half));
  for (const T sign : {T(1), T(-1)}) {
    const U q = U::from_axis_angle(Vector3<T>{0, 0, 2}, sign * angle);
    INFO("angle " << sign * angle << ": " << q << ", want w " << c << ", z " << sign * s);
    CHECK(test::ulp_distance(q.w(), c) <= 1);
    CHECK(q.x() == 0);
    CHECK(q.y() == 0);
    CHECK(test::ulp_distance(q.z(), sign * s) <= 1);
  }
}

TEMPLATE_TEST_CASE("B15: rotate with NaN in the rotation or in any point component gives all NaN",
                   "[bad_input][B15]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U nan_q = U::from_wxyz(nan_v<T>(), 0, 0, 0);
  CHECK(all_nan(nan_q.rotate(Vector3<T>{1, 0, 0})));
  CHECK(all_nan(nan_q * Vector3<T>{0, 0, 0}));
  for (std::size_t i = 0; i < 3; ++i) {
    Vector3<T> p{0, 0, 0};
    p[i] = nan_v<T>();
    INFO("NaN in component " << i);
    CHECK(all_nan(U::identity().rotate(p)));  // also the identity spreads the NaN
    CHECK(all_nan(rz90<T>().rotate(p)));
  }
}

TEMPLATE_TEST_CASE("B16: rotate of a point with an infinite component gives all NaN",
                   "[bad_input][B16]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  for (std::size_t i = 0; i < 3; ++i) {
    for (const T s : {T(1), T(-1)}) {
      Vector3<T> p{0, 0, 0};
      p[i] = s * inf_v<T>();
      INFO(p);
      CHECK(all_nan(U::identity().rotate(p)));
      CHECK(all_nan(rz90<T>().rotate(p)));
    }
  }
}

TEMPLATE_TEST_CASE("B17: rotate of huge points: exact to rounding up to 1e300, overflow near max",
                   "[bad_input][B17]", float, double) {
  using T = TestType;
  const UnitQuaternion<T> q = rz90<T>();  // x -> y
  const T g = huge<T>();
  const Vector3<T> r = q.rotate(Vector3<T>{g, 0, 0});
  CHECK(vdiff(r, 0, g, 0) <= 4 * eps<T> * g);
  // Near max the intermediate 2 v x p (|v| = sin 45) overflows although the result
  // (0, p, 0) is finite: no scaling in rotate. The matrix product stays finite.
  const T big = runtime(max_v<T> * T(0.95));
  const Vector3<T> o = q.rotate(Vector3<T>{big, 0, 0});
  CHECK(o[0] == -std::numeric_limits<T>::infinity());
  CHECK(o[1] == std::numeric_limits<T>::infinity());
  CHECK(std::isnan(o[2]));
  const Vector3<T> m = q.to_matrix() * Vector3<T>{big, 0, 0};
  CHECK(vdiff(m, 0, big, 0) <= 4 * eps<T> * big);
}

TEMPLATE_TEST_CASE("B18: rotate of a denormal point does not flush it to zero", "[bad_input][B18]",
                   float, double) {
  using T = TestType;
  const UnitQuaternion<T> q = rz90<T>();
  CHECK(q.rotate(Vector3<T>{denorm_v<T>, 0, 0}) == Vector3<T>{0, denorm_v<T>, 0});
  const T s = small_pow2<T>();  // subnormal, with a few bits
  const Vector3<T> r = q.rotate(Vector3<T>{0, 5 * s, 0});
  CHECK(vdiff(r, -5 * static_cast<L>(s), 0, 0) <= 2 * static_cast<L>(denorm_v<T>));
}

TEMPLATE_TEST_CASE("B19: to_matrix of a NaN rotation (also from an infinite component) is all NaN",
                   "[bad_input][B19]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(all_nan(U::from_wxyz(nan_v<T>(), 0, 0, 0).to_matrix()));
  CHECK(all_nan(U::from_wxyz(0, 0, inf_v<T>(), 0).to_matrix()));
  CHECK(all_nan(U::from_wxyz(1, -inf_v<T>(), nan_v<T>(), 0).to_matrix()));
}

TEMPLATE_TEST_CASE("B20: from_matrix of a reflection (det < 0) is the rotation of -M",
                   "[bad_input][B20]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  CHECK(U::from_matrix(M{-1, 0, 0, 0, -1, 0, 0, 0, -1}) == U::identity());
  // -diag(1, 1, -1) = Rz(pi), -diag(-1, 1, 1) = Rx(pi): pure unit quaternions.
  CHECK(rotation_diff(U::from_matrix(M{1, 0, 0, 0, 1, 0, 0, 0, -1}), U::unchecked({0, 0, 0, 1})) ==
        0);
  CHECK(rotation_diff(U::from_matrix(M{-1, 0, 0, 0, 1, 0, 0, 0, 1}), U::unchecked({0, 1, 0, 0})) ==
        0);
  // -R of a general rotation R.
  const U q = some_rotation<T>();
  CHECK(rotation_diff(U::from_matrix(-q.to_matrix()), q) <= 4 * eps<T>);
}

TEMPLATE_TEST_CASE("B21: from_matrix of a uniformly scaled rotation s R is R's rotation, any s > 0",
                   "[bad_input][B21]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const Matrix3<T> rz{0, -1, 0, 1, 0, 0, 0, 0, 1};  // 90 degrees about z
  const U q = some_rotation<T>();
  for (const T s : {T(3), T(1e-3), huge<T>(), max_v<T> / 4, denormal<T>(), denorm_v<T> * 64}) {
    INFO("scale " << s);
    CHECK(qdiff(U::from_matrix(s * rz), h_l, 0, 0, h_l) <= 2 * eps<T>);
  }
  // Random R for s >= min: each entry of s R is then within s eps / 2 of s times R's
  // entry (the subnormal ones too: their spacing, denorm_min = min eps, is at most s eps),
  // so s R holds R as precisely as R itself. Below min it does not (a denormal s loses
  // bits of R's entries; Rz(90)'s entries are 0 and +-1, which it keeps).
  const T min = std::numeric_limits<T>::min();
  auto g = test::rng(2101);
  for (const T s : {T(3), T(1e-3), huge<T>(), max_v<T> / 4, min * 4, min}) {
    L worst = 0;
    U worst_q = q;
    for (int n = 0; n < 1000; ++n) {
      const U r = n == 0 ? q : test::random_unit_quaternion<U>(g);
      const L d = rotation_diff(U::from_matrix(s * r.to_matrix()), r);
      if (d > worst) worst = d, worst_q = r;
    }
    INFO("scale " << s << ": worst " << worst / eps<T> << " eps, for R of " << worst_q);
    CHECK(worst <= 8 * eps<T>);
  }
}

TEMPLATE_TEST_CASE(
    "B22: from_matrix of a non-orthonormal matrix is Shepperd's normalised pivot row",
    "[bad_input][B22]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  // Any positive diagonal: the identity (w = t * (1/t) rounded, so to 1 ulp).
  CHECK(qdiff(U::from_matrix(M{1, 0, 0, 0, 2, 0, 0, 0, 3}), 1, 0, 0, 0) <= eps<T>);
  CHECK(qdiff(U::from_matrix(M{T(1e-3), 0, 0, 0, 1, 0, 0, 0, T(1e3)}), 1, 0, 0, 0) <= eps<T>);
  // A shear [1 k 0; 0 1 0; 0 0 1]: s = |M|_F / sqrt 3 = sqrt((3 + k^2) / 3); the w row of
  // the doc comment is (s + trace, m21 - m12, m02 - m20, m10 - m01) = (s + 3, 0, 0, -k).
  const T k = T(0.5);
  const L s = std::sqrt((3 + static_cast<L>(k) * k) / 3);
  const L n = std::sqrt((s + 3) * (s + 3) + static_cast<L>(k) * k);
  const U got = U::from_matrix(M{1, k, 0, 0, 1, 0, 0, 0, 1});
  CHECK(qdiff(got, (s + 3) / n, 0, 0, -k / n) <= 2 * eps<T>);
  CHECK(unit_error(got) <= 2 * eps<T>);
}

TEMPLATE_TEST_CASE("B23: from_matrix of a singular matrix is a unit quaternion from the pivot",
                   "[bad_input][B23]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  // The w pivot with a zero vector part: the identity (to 1 ulp: w = t * (1/t)).
  CHECK(qdiff(U::from_matrix(M{1, 0, 0, 0, 1, 0, 0, 0, 0}), 1, 0, 0, 0) <= eps<T>);  // rank 2
  CHECK(qdiff(U::from_matrix(M{1, 0, 0, 0, 0, 0, 0, 0, 0}), 1, 0, 0, 0) <= eps<T>);  // rank 1
  CHECK(qdiff(U::from_matrix(M{1, 1, 1, 1, 1, 1, 1, 1, 1}), 1, 0, 0, 0) <= eps<T>);  // rank 1
  // diag(-1, 0, 0): the y pivot, a half-turn about y (diag(-1, 1, -1)).
  CHECK(qdiff(U::from_matrix(M{-1, 0, 0, 0, 0, 0, 0, 0, 0}), 0, 0, 1, 0) <= eps<T>);
}

TEMPLATE_TEST_CASE("B24: from_matrix of the zero matrix is the identity", "[bad_input][B24]", float,
                   double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  CHECK(U::from_matrix(M{runtime(T(0)), 0, 0, 0, 0, 0, 0, 0, 0}) == U::identity());
  CHECK(U::from_matrix(-M{}) == U::identity());
  STATIC_REQUIRE(U::from_matrix(M{}) == U::identity());
}

TEMPLATE_TEST_CASE("B25: from_matrix with a NaN or infinite entry is all NaN", "[bad_input][B25]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  for (std::size_t i = 0; i < 9; ++i) {
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
      Matrix3<T> m = Matrix3<T>::identity();
      m(i / 3, i % 3) = bad;
      INFO("entry " << i << " = " << bad);
      CHECK(all_nan(U::from_matrix(m)));
    }
  }
}

TEMPLATE_TEST_CASE(
    "B49: pow with NaN or infinite t, or of NaN, is all NaN; pow of -1 uses the x axis",
    "[bad_input][B49]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  for (const T t : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
    INFO("t = " << t);
    CHECK(all_nan(hamilton::pow(rz90<T>(), t)));
    CHECK(all_nan(hamilton::pow(U::identity(), t)));
  }
  CHECK(all_nan(hamilton::pow(U::from_wxyz(nan_v<T>(), 0, 0, 0), T(0.5))));
  // pow(-1, t) = cos(t pi) + i sin(t pi).
  CHECK(qdiff(hamilton::pow(-U::identity(), T(0.5)), 0, 1, 0, 0) <= eps<T>);
  CHECK(qdiff(hamilton::pow(-U::identity(), T(0.25)), h_l, h_l, 0, 0) <= eps<T>);
  CHECK(hamilton::pow(U::identity(), T(0.3)) == U::identity());
}

TEMPLATE_TEST_CASE(
    "B50: swing_twist with no twist component or a zero axis: twist identity, swing q",
    "[bad_input][B50]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // A half-turn about x has no component about z.
  const U qx = U::unchecked({0, 1, 0, 0});
  const auto st = hamilton::swing_twist(qx, Vector3<T>{0, 0, 5});
  CHECK(st.twist == U::identity());
  CHECK(st.swing == qx);
  const U q = some_rotation<T>();
  const auto sz = hamilton::swing_twist(q, Vector3<T>{});
  CHECK(sz.twist == U::identity());
  CHECK(sz.swing == q);
  // A NaN axis: both NaN.
  const auto sn = hamilton::swing_twist(q, Vector3<T>{nan_v<T>(), 0, 1});
  CHECK(all_nan(sn.twist));
  CHECK(all_nan(sn.swing));
}

TEMPLATE_TEST_CASE("B64: from_two_vectors with a zero vector (the other finite) is the identity",
                   "[bad_input][B64]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using V = Vector3<T>;
  CHECK(U::from_two_vectors(V{}, V{1, 2, 3}) == U::identity());
  CHECK(U::from_two_vectors(V{1, 2, 3}, V{}) == U::identity());
  CHECK(U::from_two_vectors(V{}, V{}) == U::identity());
  CHECK(U::from_two_vectors(V{-T(0), 0, 0}, V{0, 1, 0}) == U::identity());
  CHECK(U::from_two_vectors(V{}, V{max_v<T>, denorm_v<T>, 0}) == U::identity());
  STATIC_REQUIRE(U::from_two_vectors(V{}, V{1, 0, 0}) == U::identity());
}

TEMPLATE_TEST_CASE(
    "B65: from_two_vectors: parallel gives exactly 1, antiparallel a half-turn about a x e_k",
    "[bad_input][B65]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using V = Vector3<T>;
  CHECK(U::from_two_vectors(V{1, 2, 3}, V{2, 4, 6}) == U::identity());
  CHECK(U::from_two_vectors(V{T(0.1), T(-0.7), T(0.3)}, V{T(0.1), T(-0.7), T(0.3)}) ==
        U::identity());
  CHECK(U::from_two_vectors(V{huge<T>(), 0, 0}, V{denormal<T>(), 0, 0}) == U::identity());
  // e_k is the coordinate axis least aligned with a (the first of ties).
  CHECK(U::from_two_vectors(V{1, 0, 0}, V{-3, 0, 0}) ==
        U::unchecked({0, 0, 0, 1}));  // x cross y = z
  CHECK(U::from_two_vectors(V{0, 2, 0}, V{0, -1, 0}) ==
        U::unchecked({0, 0, 0, -1}));  // y cross x = -z
  CHECK(U::from_two_vectors(V{0, 0, 1}, V{0, 0, -1}) ==
        U::unchecked({0, 0, 1, 0}));  // z cross x = y
  // (1, 1, 1) cross x = (0, 1, -1).
  CHECK(qdiff(U::from_two_vectors(V{1, 1, 1}, V{-1, -1, -1}), 0, 0, h_l, -h_l) <= eps<T>);
}

TEMPLATE_TEST_CASE(
    "B66: from_two_vectors of nearly antiparallel vectors with a subnormal cross product",
    "[bad_input][B66]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using V = Vector3<T>;
  // b = -a + tiny e_y: the true rotation is by pi - tiny about z, i.e. (tiny/2, 0, 0, 1)
  // to rounding; |a x b|^2 < min/eps, so it is treated as antiparallel: exactly (0, 0, 0, 1).
  const T tiny = runtime(std::is_same_v<T, float> ? T(1e-20f) : T(1e-150));
  CHECK(U::from_two_vectors(V{1, 0, 0}, V{-1, tiny, 0}) == U::unchecked({0, 0, 0, 1}));
}

TEMPLATE_TEST_CASE(
    "B67: from_two_vectors with a NaN or infinite component is all NaN, even against zero",
    "[bad_input][B67]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using V = Vector3<T>;
  for (std::size_t i = 0; i < 3; ++i) {
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
      V v{1, 0, 0};
      v[i] = bad;
      INFO(v);
      CHECK(all_nan(U::from_two_vectors(v, V{0, 1, 0})));
      CHECK(all_nan(U::from_two_vectors(V{0, 1, 0}, v)));
      // NaN is tested before zero.
      CHECK(all_nan(U::from_two_vectors(v, V{})));
      CHECK(all_nan(U::from_two_vectors(V{}, v)));
    }
  }
}

TEMPLATE_TEST_CASE(
    "B68: from_two_vectors of huge or denormal vectors is the rotation of their directions",
    "[bad_input][B68]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using V = Vector3<T>;
  CHECK(qdiff(U::from_two_vectors(V{huge<T>(), 0, 0}, V{0, denormal<T>(), 0}), h_l, 0, 0, h_l) <=
        eps<T>);
  CHECK(qdiff(U::from_two_vectors(V{denorm_v<T>, 0, 0}, V{0, denorm_v<T>, 0}), h_l, 0, 0, h_l) <=
        eps<T>);
  CHECK(qdiff(U::from_two_vectors(V{max_v<T>, 0, 0}, V{0, 0, max_v<T>}), h_l, 0, -h_l, 0) <=
        eps<T>);
}

// ---------------------------------------------------------------------------------------
// The operations built from arithmetic and square roots give the same bits at compile time
// as at run time (this target is built with -ffp-contract=off; the run-time paths may use
// other instructions, never other roundings): the product, rotate, to_matrix, from_matrix
// (rotations, scaled rotations, reflections, perturbed and far-from-orthogonal matrices),
// Quaternion::normalized and the normalising constructor. The inputs come from a linear
// congruential generator run in both worlds.

namespace {
template <class T>
struct ArithmeticProbe {
  static constexpr std::size_t n = 48;
  struct Out {
    std::array<Quaternion<T>, n> product, normalized, from_matrix, from_scaled, from_reflection,
        from_perturbed, from_general;
    std::array<Vector3<T>, n> rotated;
    std::array<Matrix3<T>, n> matrix;
    std::array<UnitQuaternion<T>, n> constructed;
  };
  // Components in [-1, 1), from a 64-bit LCG (Knuth's MMIX constants).
  static constexpr T next(std::uint64_t& s) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<T>(static_cast<double>(s >> 11) * 0x1p-52 - 1.0);
  }
  static constexpr Out compute() {
    Out o{};
    std::uint64_t s = 20261216;
    for (std::size_t i = 0; i < n; ++i) {
      const Quaternion<T> qa{next(s), next(s), next(s), next(s)};
      const Quaternion<T> qb{next(s), next(s), next(s), next(s)};
      const UnitQuaternion<T> a(qa), b(qb);
      const Vector3<T> p{next(s), next(s), next(s)};
      o.product[i] = (a * b).quaternion();
      o.normalized[i] = (qa * T(3.5)).normalized();
      o.constructed[i] = UnitQuaternion<T>(qb * T(0.25));
      o.rotated[i] = a.rotate(p);
      const Matrix3<T> m = a.to_matrix();
      o.matrix[i] = m;
      o.from_matrix[i] = UnitQuaternion<T>::from_matrix(m).quaternion();
      o.from_scaled[i] = UnitQuaternion<T>::from_matrix(m * T(2.75)).quaternion();
      o.from_reflection[i] = UnitQuaternion<T>::from_matrix(-m).quaternion();
      Matrix3<T> e = m;
      e(0, 1) += T(1e-3) * next(s);
      e(2, 0) += T(1e-3) * next(s);
      o.from_perturbed[i] = UnitQuaternion<T>::from_matrix(e).quaternion();
      Matrix3<T> g{};
      for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) g(r, c) = next(s);
      o.from_general[i] = UnitQuaternion<T>::from_matrix(g).quaternion();
    }
    return o;
  }
  static constexpr Out at_compile_time = compute();
};

template <class X>
bool same_bits(const X& a, const X& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
}  // namespace

TEMPLATE_TEST_CASE(
    "product, rotate, the matrix conversions and normalisation: compile time "
    "equals run time bit for bit",
    "[rotation][constexpr]", float, double) {
  using T = TestType;
  using P = ArithmeticProbe<T>;
  const auto& ct = P::at_compile_time;
  const auto rt = P::compute();
  for (std::size_t i = 0; i < P::n; ++i) {
    INFO("probe " << i << " (LCG seed 20261216)");
    CHECK(same_bits(ct.product[i], rt.product[i]));
    CHECK(same_bits(ct.normalized[i], rt.normalized[i]));
    CHECK(same_bits(ct.constructed[i], rt.constructed[i]));
    CHECK(same_bits(ct.rotated[i], rt.rotated[i]));
    CHECK(same_bits(ct.matrix[i], rt.matrix[i]));
    CHECK(same_bits(ct.from_matrix[i], rt.from_matrix[i]));
    CHECK(same_bits(ct.from_scaled[i], rt.from_scaled[i]));
    CHECK(same_bits(ct.from_reflection[i], rt.from_reflection[i]));
    CHECK(same_bits(ct.from_perturbed[i], rt.from_perturbed[i]));
    CHECK(same_bits(ct.from_general[i], rt.from_general[i]));
  }
}

TEMPLATE_TEST_CASE("from_storage and to_storage read and write x, y, z, w as Eigen::Map does",
                   "[rotation][storage]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // Distinct components show the order; from_storage wraps them as they are (no
  // normalisation), so even this non-unit buffer comes back component for component.
  const std::array<T, 4> raw{T(2), T(3), T(5), T(7)};
  const U a = U::from_storage(raw.data());
  CHECK((a.x() == 2 && a.y() == 3 && a.z() == 5 && a.w() == 7));
  CHECK(U::from_storage(std::span<const T, 4>(raw)) == a);
  // Eigen's quaternion over the same buffer sees the same x, y, z, w (Eigen stores scalar last).
  const Eigen::Map<const Eigen::Quaternion<T>> m(raw.data());
  CHECK((m.x() == a.x() && m.y() == a.y() && m.z() == a.z() && m.w() == a.w()));

  auto g = test::rng(2317);
  for (int n = 0; n < 1000; ++n) {
    const U q = test::random_unit_quaternion<U>(g);
    // Round trip through a buffer, bit for bit, through both overloads.
    std::array<T, 4> buf{};
    q.to_storage(buf.data());
    CHECK((buf[0] == q.x() && buf[1] == q.y() && buf[2] == q.z() && buf[3] == q.w()));
    CHECK(U::from_storage(buf.data()) == q);
    std::array<T, 4> buf2{};
    q.to_storage(std::span<T, 4>(buf2));
    CHECK(buf2 == buf);
    CHECK(U::from_storage(buf2) == q);
    // The rotation Eigen reads from the buffer hamilton wrote is the same rotation.
    const Eigen::Map<const Eigen::Quaternion<T>> e(buf.data());
    const Eigen::Matrix<T, 3, 1> p = random_point<T>(g);
    const Eigen::Matrix<T, 3, 1> mine = q * p;
    const Eigen::Matrix<T, 3, 1> theirs = e * p;
    CHECK((mine - theirs).norm() <= 16 * test::eps<T> * 10);
    // And what Eigen writes, from_storage reads back as the same components.
    std::array<T, 4> ebuf{};
    Eigen::Map<Eigen::Quaternion<T>>(ebuf.data()) = q.to_eigen();
    CHECK(U::from_storage(ebuf) == q);
  }
}

TEMPLATE_TEST_CASE("B114: from_storage wraps non-unit, zero and NaN storage as stored",
                   "[bad_input][B114]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T raw[4] = {T(2), T(3), T(5), T(7)};
  const U a = U::from_storage(raw);
  CHECK((a.x() == 2 && a.y() == 3 && a.z() == 5 && a.w() == 7));  // not normalised
  CHECK(a.quaternion() == Quaternion<T>{7, 2, 3, 5});
  const T zero[4] = {};
  CHECK(U::from_storage(zero) == U::unchecked(Quaternion<T>{}));  // B3's broken precondition
  CHECK(U::from_storage(zero).to_matrix() == Matrix3<T>::identity());
  const T with_nan[4] = {T(0), nan_v<T>(), T(0), T(1)};
  const U n = U::from_storage(std::span<const T, 4>(with_nan));
  CHECK((n.x() == 0 && std::isnan(n.y()) && n.z() == 0 && n.w() == 1));
  T out[4] = {T(-1), T(-1), T(-1), T(-1)};
  n.to_storage(out);
  CHECK(std::memcmp(out, with_nan, sizeof out) == 0);  // bit for bit, NaN included
  a.to_storage(out);
  CHECK(std::memcmp(out, raw, sizeof out) == 0);
}
