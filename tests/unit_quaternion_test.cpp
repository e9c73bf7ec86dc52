// hamilton/unit_quaternion.hpp: rotate, compose, to/from matrix, axis-angle, against a
// long-double reference written from the definitions, the classical matrix formulas,
// Eigen::Quaternion, and hand-derived values; and the representation properties of the
// rotation matrix.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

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
template class hamilton::Matrix3<float>;
template class hamilton::Matrix3<double>;
template class hamilton::Matrix3<long double>;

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
                      UnitQuaternion<T>::from_wxyz(0, 1, 0, 0)) == 0);
  const Matrix3<T> ry_pi{-1, 0, 0, 0, 1, 0, 0, 0, -1};
  CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(ry_pi),
                      UnitQuaternion<T>::from_wxyz(0, 0, 1, 0)) == 0);
  const Matrix3<T> rz_pi{-1, 0, 0, 0, -1, 0, 0, 0, 1};
  CHECK(rotation_diff(UnitQuaternion<T>::from_matrix(rz_pi),
                      UnitQuaternion<T>::from_wxyz(0, 0, 0, 1)) == 0);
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
  Matrix3<T> nan_m = Matrix3<T>::identity();
  nan_m(1, 2) = std::numeric_limits<T>::quiet_NaN();
  CHECK(std::isnan(UnitQuaternion<T>::from_matrix(nan_m).w()));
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
    const U r = U::from_axis_angle(Vector3<T>{0, 0, len}, T(pi_l / 2));
    INFO("axis length " << len);
    CHECK(rotation_diff(r, q) <= 2 * test::eps<T>);
  }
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
  const U inf_axis = U::from_axis_angle(Vector3<T>{std::numeric_limits<T>::infinity(), 0, 0}, T(1));
  CHECK(std::isnan(inf_axis.w()));
  CHECK(std::isnan(inf_axis.x()));
  CHECK(U::from_axis_angle(Vector3<T>{}, T(1)) == U::identity());
  CHECK(std::isnan(
      U::from_axis_angle(Vector3<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0}, T(1)).w()));
  CHECK(std::isnan(
      U::from_axis_angle(Vector3<T>::unit_x(), std::numeric_limits<T>::quiet_NaN()).w()));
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
    CHECK(q.axis() == Vector3<T>::unit_y());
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
