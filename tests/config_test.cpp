// HAMILTON_ASSERT: documented preconditions are checked through the one macro, a user's
// definition replaces the default, and after a failed check every function still returns
// its documented, defined result. This file defines the macro before including hamilton,
// as a user would, to count the failures instead of aborting.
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
  CHECK(last == "Matrix3 index out of range");
  CHECK(got == 7);  // row 2
  CHECK(failures_of([&] { got = m(0, 5); }) == 1);
  CHECK(got == 3);  // column 2
  // Rows and columns as vectors: row 2 and column 2 past the end.
  hamilton::Vector3<double> line;
  CHECK(failures_of([&] { line = m.row(4); }) == 1);
  CHECK(line == hamilton::Vector3<double>{7, 8, 9});
  CHECK(failures_of([&] { line = m.col(3); }) == 1);
  CHECK(last == "Matrix3 index out of range");
  CHECK(line == hamilton::Vector3<double>{3, 6, 9});
  CHECK(failures_of([&] { line = m.row(1) + m.col(0); }) == 0);
  CHECK(line == hamilton::Vector3<double>{5, 9, 13});

  const hamilton::Matrix2<double> m2(1, 2, 3, 4);
  CHECK(failures_of([&] { got = m2(1, 0); }) == 0);
  CHECK(got == 3);
  CHECK(failures_of([&] { got = m2(2, 0); }) == 1);
  CHECK(last == "Matrix2 index out of range");
  CHECK(got == 3);  // row 1

  hamilton::Matrix4<double> m4 = hamilton::Matrix4<double>::identity();
  CHECK(failures_of([&] { m4(0, 3) = 5; }) == 0);
  CHECK(failures_of([&] { got = m4(0, 9); }) == 1);
  CHECK(last == "Matrix4 index out of range");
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
