// hamilton/config.hpp's HAMILTON_ASSERT: documented preconditions are checked through the
// one macro, a user's definition replaces the default, and after a failed check every
// function still returns its documented, defined result. This file defines the macro
// before including hamilton, as a user would, to count the failures instead of aborting;
// the degenerate-input rows that count failed preconditions (docs/degenerate-input.md)
// are here for that reason.
#include <cmath>
#include <span>
#include <string>

namespace {
int failures = 0;
std::string last;
}  // namespace

#define HAMILTON_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : static_cast<void>((++failures, last = (message))))

#include <hamilton/hamilton.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix3;
using hamilton::UnitQuaternion;
using hamilton::Vector2;
using hamilton::Vector3;

namespace {
// The failures counted by f(), and the message of the last one.
template <class F>
int failures_of(F f) {
  failures = 0;
  last.clear();
  f();
  return failures;
}
// The degenerate-input rows below (B61, B75, B76) name the last message assert_last.
const std::string& assert_last = last;
}  // namespace

TEST_CASE("indices past the dimension are reported and read the last entry", "[preconditions]") {
  Vector3<double> v{1, 2, 3};
  const Vector3<double>& cv = v;
  double got = 0;
  CHECK(failures_of([&] { got = v[1] + cv[2]; }) == 0);
  CHECK(got == 5);
  CHECK(failures_of([&] { got = cv[3]; }) == 1);
  CHECK(last == "Vector3 index out of range");
  CHECK(got == 3);
  CHECK(failures_of([&] { v[7] = 9; }) == 1);
  CHECK(v == Vector3<double>{1, 2, 9});

  Vector2<float> u{4, 5};
  float gf = 0;
  CHECK(failures_of([&] { gf = u[2]; }) == 1);
  CHECK(last == "Vector2 index out of range");
  CHECK(gf == 5);

  const Matrix3<double> m(1, 2, 3, 4, 5, 6, 7, 8, 9);
  CHECK(failures_of([&] { got = m(2, 1); }) == 0);
  CHECK(got == 8);
  CHECK(failures_of([&] { got = m(3, 0); }) == 1);
  CHECK(last == "Matrix row index out of range");
  CHECK(got == 7);  // row 2
  CHECK(failures_of([&] { got = m(0, 5); }) == 1);
  CHECK(got == 3);  // column 2
  // Rows and columns as vectors: row 2 and column 2 past the end.
  hamilton::Vector3<double> line;
  CHECK(failures_of([&] { line = m.row(4); }) == 1);
  CHECK(line == hamilton::Vector3<double>{7, 8, 9});
  CHECK(failures_of([&] { line = m.col(3); }) == 1);
  CHECK(last == "Matrix column index out of range");
  CHECK(line == hamilton::Vector3<double>{3, 6, 9});
  CHECK(failures_of([&] { line = m.row(1) + m.col(0); }) == 0);
  CHECK(line == hamilton::Vector3<double>{5, 9, 13});

  const hamilton::Matrix2<double> m2(1, 2, 3, 4);
  CHECK(failures_of([&] { got = m2(1, 0); }) == 0);
  CHECK(got == 3);
  CHECK(failures_of([&] { got = m2(2, 0); }) == 1);
  CHECK(last == "Matrix row index out of range");
  CHECK(got == 3);  // row 1

  hamilton::Matrix4<double> m4 = hamilton::Matrix4<double>::identity();
  CHECK(failures_of([&] { m4(0, 3) = 5; }) == 0);
  CHECK(failures_of([&] { got = m4(0, 9); }) == 1);
  CHECK(last == "Matrix column index out of range");
  CHECK(got == 5);                                 // column 3
  CHECK(failures_of([&] { m4(7, 7) = 2; }) == 2);  // each index is checked
  CHECK(m4(3, 3) == 2);
}

TEST_CASE("average reports bad weights and still returns its documented result",
          "[preconditions]") {
  using U = UnitQuaternion<double>;
  const U a = U::from_axis_angle(Vector3<double>{0, 0, 1}, 0.2);
  const U b = U::from_axis_angle(Vector3<double>{0, 0, 1}, 1.0);
  const U qs[] = {a, b};
  const double one[] = {1.0};
  U got;
  // Fewer weights than rotations: reported; the missing weight counts as 1.
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, one); }) == 1);
  CHECK(last == "average: as many weights as rotations");
  CHECK(got == hamilton::average<double>(qs));
  // A negative weight: reported; used as given, the result is still a unit quaternion.
  const double negative[] = {1.0, -0.25};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, negative); }) == 1);
  CHECK(last == "average: negative weight");
  CHECK(std::fabs(got.quaternion().norm() - 1) <= 4 * test::eps<double>);
  // Valid calls report nothing.
  const double two[] = {1.0, 3.0};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, two); }) == 0);
  CHECK(failures_of([&] { got = hamilton::average<double>(std::span<const U>{}); }) == 0);
}

// In constant evaluation a satisfied check costs nothing and the functions stay constexpr
// with the user's macro (which is not itself constexpr when it fires).
static_assert(Vector3<double>{1, 2, 3}[2] == 3);
static_assert(Matrix3<double>::identity()(2, 2) == 1);

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE("B61: average with a NaN or infinite weight is all NaN, and reported",
                   "[bad_input][B61]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U qs[] = {some_rotation<T>(), rz90<T>()};
  for (const T bad : {nan_v<T>(), inf_v<T>()}) {
    const T w[] = {1, bad};
    U got;
    INFO("weight " << bad);
    // Reported once (finite), and NaN: the check is !(w >= 0) && finite, since !(w < 0)
    // holds for NaN.
    CHECK(failures_of([&] { got = hamilton::average<T>(qs, w); }) == 1);
    CHECK(assert_last == "average: weights must be finite");
    CHECK(all_nan(got));
  }
  // -inf is reported twice (negative, not finite) and is NaN too.
  const T w[] = {-inf_v<T>(), 1};
  U got;
  CHECK(failures_of([&] { got = hamilton::average<T>(qs, w); }) == 2);
  CHECK(all_nan(got));
}

TEST_CASE("B75: an index past the dimension fails HAMILTON_ASSERT and reads the last entry",
          "[bad_input][B75]") {
  const Vector3<double> v{1, 2, 3};
  double got = 0;
  CHECK(failures_of([&] { got = v[3]; }) == 1);
  CHECK(assert_last == "Vector3 index out of range");
  CHECK(got == 3);
  const Vector2<float> u{4, 5};
  float gf = 0;
  CHECK(failures_of([&] { gf = u[9]; }) == 1);
  CHECK(assert_last == "Vector2 index out of range");
  CHECK(gf == 5);
  const Matrix3<double> m(1, 2, 3, 4, 5, 6, 7, 8, 9);
  CHECK(failures_of([&] { got = m(5, 0); }) == 1);
  CHECK(assert_last == "Matrix row index out of range");
  CHECK(got == 7);
  CHECK(failures_of([&] { got = m(1, 3); }) == 1);
  CHECK(got == 6);
  Vector3<double> line;
  CHECK(failures_of([&] { line = m.row(3); }) == 1);
  CHECK(line == Vector3<double>{7, 8, 9});
  CHECK(failures_of([&] { line = m.col(8); }) == 1);
  CHECK(line == Vector3<double>{3, 6, 9});
  const Matrix2<double> m2(1, 2, 3, 4);
  CHECK(failures_of([&] { got = m2(0, 2); }) == 1);
  CHECK(assert_last == "Matrix column index out of range");
  CHECK(got == 2);
  Matrix4<double> m4 = Matrix4<double>::identity();
  CHECK(failures_of([&] { got = m4(4, 0); }) == 1);
  CHECK(assert_last == "Matrix row index out of range");
  CHECK(got == 0);                                 // row 3, column 0
  CHECK(failures_of([&] { m4(9, 9) = 6; }) == 2);  // one failure per index
  CHECK(m4(3, 3) == 6);
  // In range: nothing reported.
  CHECK(failures_of([&] { got = v[2] + m(2, 2) + m2(1, 1) + m4(3, 3) + m.row(2)[0]; }) == 0);
  CHECK(got == 3 + 9 + 4 + 6 + 7);
}

TEST_CASE("B76: average with a negative weight or a wrong weight count fails HAMILTON_ASSERT",
          "[bad_input][B76]") {
  using U = UnitQuaternion<double>;
  const U qs[] = {U::from_axis_angle(Vector3<double>{0, 0, 1}, 0.2),
                  U::from_axis_angle(Vector3<double>{0, 0, 1}, 1.0)};
  U got;
  // Too few weights: reported; the missing weight counts as 1.
  const double one[] = {1.0};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, one); }) == 1);
  CHECK(assert_last == "average: as many weights as rotations");
  CHECK(got == hamilton::average<double>(qs));
  // Too many weights: reported once; the extra ones are not read (not even checked).
  const double three[] = {1.0, 3.0, -2.0};
  const double two[] = {1.0, 3.0};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, three); }) == 1);
  CHECK(assert_last == "average: as many weights as rotations");
  CHECK(got == hamilton::average<double>(qs, two));
  const double with_nan[] = {1.0, 3.0, nan_v<double>()};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, with_nan); }) == 1);
  CHECK(got == hamilton::average<double>(qs, two));
  // A negative weight: reported; used as given. For two rotations about z with weights
  // 1 and -1/4 the matrix sum w q q^T has its largest eigenvector about z, unit.
  const double negative[] = {1.0, -0.25};
  CHECK(failures_of([&] { got = hamilton::average<double>(qs, negative); }) == 1);
  CHECK(assert_last == "average: negative weight");
  CHECK(unit_error(got) <= 2 * eps<double>);
  CHECK(got.x() == 0);
  CHECK(got.y() == 0);
}

TEST_CASE("B105: the preconditions of Davenport angles, align_vectors and RotationSpline",
          "[bad_input][B105]") {
  using V = Vector3<double>;
  const V x{1, 0, 0}, y{0, 1, 0};
  const auto q = UnitQuaternion<double>::from_axis_angle(V{1, 2, 3}, 0.5);
  Vector3<double> d;
  // to_davenport: axes not perpendicular, or zero: reported; all NaN.
  CHECK(failures_of([&] {
          d = hamilton::to_davenport(q, {x, V{1, 1, 0}, x}, hamilton::EulerFrame::intrinsic);
        }) == 1);
  CHECK(assert_last == "to_davenport: the axes must be nonzero with n1 _|_ n2 and n2 _|_ n3");
  CHECK(all_nan(d));
  CHECK(failures_of([&] {
          d = hamilton::to_davenport(q, {x, y, V{}}, hamilton::EulerFrame::extrinsic);
        }) == 1);
  CHECK(all_nan(d));
  // align_vectors: a negative weight: reported; all NaN.
  const V a[] = {x, y};
  const V b[] = {y, -x};
  const double negative[] = {1, -1};
  hamilton::Alignment<double> r{};
  CHECK(failures_of([&] { r = hamilton::align_vectors<double>(a, b, negative); }) == 1);
  CHECK(assert_last == "align_vectors: negative weight");
  CHECK(all_nan(r.rotation));
  CHECK(std::isnan(r.rssd));
  // Spans of different lengths: reported; the first min(sizes) pairs, missing weights 1.
  const V b3[] = {y, -x, x};
  CHECK(failures_of([&] { r = hamilton::align_vectors<double>(a, b3); }) == 1);
  CHECK(assert_last == "align_vectors: as many vectors in a as in b");
  CHECK(r.rotation == hamilton::align_vectors<double>(a, b).rotation);
  const double one[] = {1};
  CHECK(failures_of([&] { r = hamilton::align_vectors<double>(a, b, one); }) == 1);
  CHECK(assert_last == "align_vectors: as many weights as pairs");
  CHECK(r.rotation == hamilton::align_vectors<double>(a, b).rotation);
  // RotationSpline: times not strictly increasing, not finite, or not as many as the
  // rotations: reported; not valid, and every evaluation NaN.
  const UnitQuaternion<double> qs[] = {UnitQuaternion<double>{}, q, q};
  const double repeated[] = {0, 1, 1};
  const double with_inf[] = {0, 1, inf_v<double>()};
  const double two[] = {0, 1};
  for (const auto& times : {std::span<const double>(repeated), std::span<const double>(with_inf),
                            std::span<const double>(two)}) {
    hamilton::RotationSpline<double> s;
    CHECK(failures_of([&] { s = hamilton::RotationSpline<double>(times, qs); }) >= 1);
    CHECK(!s.valid());
    CHECK(all_nan(s(0.5)));
    CHECK(all_nan(s.angular_rate(0.5)));
    CHECK(all_nan(s.angular_acceleration(0.5)));
  }
}

TEMPLATE_TEST_CASE(
    "B143: the geodesic mean with a bad weight or weight count fails HAMILTON_ASSERT",
    "[bad_input][B143]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  namespace so3 = hamilton::so3;
  const U qs[] = {U::from_axis_angle(Vector3<T>{0, 0, 1}, T(0.2)),
                  U::from_axis_angle(Vector3<T>{0, 0, 1}, T(1.0))};
  const std::span<const U> xs(qs);
  U got;
  for (const T bad : {nan_v<T>(), inf_v<T>()}) {
    const T w[] = {1, bad};
    INFO("weight " << bad);
    CHECK(failures_of([&] { got = so3::average(xs, std::span<const T>(w)); }) == 1);
    CHECK(assert_last == "mean: weights must be finite and >= 0");
    CHECK(all_nan(got));
  }
  // Too few weights: reported; the missing one counts as 1 (the mean of the angles 0.2, 1).
  const T one[] = {1};
  CHECK(failures_of([&] { got = so3::average(xs, std::span<const T>(one)); }) == 1);
  CHECK(assert_last == "mean: as many weights as elements");
  CHECK(std::abs(so3::log(got)[2] - T(0.6)) <= 4 * eps<T>);
  // Too many: reported once; the extra one is not read.
  const T three[] = {1, 3, nan_v<T>()};
  const T two[] = {1, 3};
  CHECK(failures_of([&] { got = so3::average(xs, std::span<const T>(three)); }) == 1);
  CHECK(got == so3::average(xs, std::span<const T>(two)));
  // A negative weight: reported, used as given: weights 2 and -1 extrapolate to 2 * 0.2 - 1.
  const T negative[] = {2, -1};
  CHECK(failures_of([&] { got = so3::average(xs, std::span<const T>(negative)); }) == 1);
  CHECK(std::abs(so3::log(got)[2] - T(-0.6)) <= 8 * eps<T>);
}
