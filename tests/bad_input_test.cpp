// Degenerate and invalid input: one test per row of the table in docs/degenerate-input.md,
// named by the row's id (B1, B2, ...) and tagged with it
// ([bad_input][B<n>]); tests/check_bad_input_table.cmake checks that every row has its
// test and every test its row. Expected values are derived by hand (the identity, exact
// half-turns, Pythagorean triples, exactly representable products of halves, NaN through
// std::isnan) or computed independently in long double or with std::; tolerances are a
// few eps of the result. Inputs that are NaN or infinite, and inputs a compiler could
// fold, are made at run time (through volatile): in constant evaluation NaN and overflow
// are compile errors.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace {
int assert_failures = 0;
std::string assert_last;
}  // namespace

// Count failed preconditions instead of aborting (rows B75, B76), as a user may.
#define HAMILTON_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)       \
               : static_cast<void>((++assert_failures, assert_last = (message))))

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::EulerAxes;
using hamilton::EulerFrame;
using hamilton::Matrix2;
using hamilton::Matrix3;
using hamilton::Matrix4;
using hamilton::Orthonormalization;
using hamilton::Quaternion;
using hamilton::Rotation2D;
using hamilton::Transform;
using hamilton::UnitQuaternion;
using hamilton::Vector2;
using hamilton::Vector3;
using test::pi_l;
using test::rotation_diff;

namespace {

using L = long double;

// A value the compiler cannot fold.
template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
template <class T>
T nan_v() {
  return runtime(std::numeric_limits<T>::quiet_NaN());
}
template <class T>
T inf_v() {
  return runtime(std::numeric_limits<T>::infinity());
}
template <class T>
constexpr T max_v = std::numeric_limits<T>::max();
template <class T>
constexpr T denorm_v = std::numeric_limits<T>::denorm_min();
template <class T>
constexpr L eps = test::eps<T>;

// "Huge" and "denormal" for each type: 1e300 / 1e-310 for double, 1e30 / 1e-40 for float
// (their squares overflow or vanish).
template <class T>
T huge() {
  if constexpr (std::is_same_v<T, float>) {
    return runtime(1e30f);
  } else {
    return runtime(T(1e300));
  }
}
template <class T>
T denormal() {
  if constexpr (std::is_same_v<T, float>) {
    return runtime(1e-40f);
  } else {
    return runtime(T(1e-310));
  }
}
// Powers of two whose 3-4-5 multiples have overflowing / vanishing squares: 2^1000 and
// 2^-1070 for double, 2^104 and 2^-145 for float.
template <class T>
T big_pow2() {
  return runtime(std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 24));
}
template <class T>
T small_pow2() {
  return runtime(
      std::ldexp(T(1), std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 4));
}

template <class T>
bool all_nan(const Quaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}
template <class T>
bool all_nan(const UnitQuaternion<T>& q) {
  return all_nan(q.quaternion());
}
template <class T>
bool all_nan(const Vector3<T>& v) {
  return std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2]);
}
template <class T>
bool all_nan(const Matrix3<T>& m) {
  for (std::size_t i = 0; i < 9; ++i) {
    if (!std::isnan(m.data()[i])) return false;
  }
  return true;
}
template <class T>
bool all_nan(const Rotation2D<T>& r) {
  return std::isnan(r.real()) && std::isnan(r.imag());
}
template <class T>
bool all_finite(const Matrix3<T>& m) {
  for (std::size_t i = 0; i < 9; ++i) {
    if (!std::isfinite(m.data()[i])) return false;
  }
  return true;
}

// Largest component difference from the expected (w, x, y, z), in long double.
template <class T>
L qdiff(const Quaternion<T>& q, L w, L x, L y, L z) {
  return std::fmax(std::fmax(std::fabs(q.w() - w), std::fabs(q.x() - x)),
                   std::fmax(std::fabs(q.y() - y), std::fabs(q.z() - z)));
}
template <class T>
L qdiff(const UnitQuaternion<T>& q, L w, L x, L y, L z) {
  return qdiff(q.quaternion(), w, x, y, z);
}
template <class T>
L qdiff(const UnitQuaternion<T>& q, const UnitQuaternion<T>& want) {
  return qdiff(q.quaternion(), want.w(), want.x(), want.y(), want.z());
}
// |got - want| in ulps of T at want's magnitude (the ulp of the binade want lies in, fixed in
// the subnormals); a zero want needs got == +-0.
template <class T>
L ulps_from(T got, L want) {
  if (want == 0) return got == 0 ? 0 : INFINITY;
  int e = 0;
  std::frexp(want, &e);
  if (e < std::numeric_limits<T>::min_exponent) e = std::numeric_limits<T>::min_exponent;
  return std::fabs(got - want) / std::ldexp(1.0L, e - std::numeric_limits<T>::digits);
}
// The largest of the four component errors in ulps, against (w, x, y, z).
template <class T>
L qulps(const UnitQuaternion<T>& q, L w, L x, L y, L z) {
  return std::fmax(std::fmax(ulps_from(q.w(), w), ulps_from(q.x(), x)),
                   std::fmax(ulps_from(q.y(), y), ulps_from(q.z(), z)));
}
template <class T>
L qulps(const UnitQuaternion<T>& q, const UnitQuaternion<T>& want) {
  return qulps(q, want.w(), want.x(), want.y(), want.z());
}
template <class T>
L vdiff(const Vector3<T>& v, L x, L y, L z) {
  return std::fmax(std::fabs(v[0] - x), std::fmax(std::fabs(v[1] - y), std::fabs(v[2] - z)));
}
// Against entries given in reading order.
template <class T>
L mdiff(const Matrix3<T>& m, std::initializer_list<L> rows) {
  L d = 0;
  std::size_t i = 0;
  for (const L e : rows) {
    d = std::fmax(d, std::fabs(m(i / 3, i % 3) - e));
    ++i;
  }
  return d;
}
// |q| - 1 in long double.
template <class T>
L unit_error(const UnitQuaternion<T>& q) {
  const L n = std::sqrt(static_cast<L>(q.w()) * q.w() + static_cast<L>(q.x()) * q.x() +
                        static_cast<L>(q.y()) * q.y() + static_cast<L>(q.z()) * q.z());
  return std::fabs(n - 1);
}

const L h_l = std::sqrt(0.5L);  // cos 45 degrees

// The 90-degree turn about z, (cos 45, 0, 0, sin 45), from its components.
template <class T>
UnitQuaternion<T> rz90() {
  return UnitQuaternion<T>::from_wxyz(1, 0, 0, 1);
}
// An arbitrary rotation with no special structure.
template <class T>
UnitQuaternion<T> some_rotation() {
  return UnitQuaternion<T>::from_wxyz(T(0.9), T(0.1), T(-0.3), T(0.2));
}

template <class F>
int failures_of(F f) {
  assert_failures = 0;
  assert_last.clear();
  f();
  return assert_failures;
}

constexpr EulerAxes tait_bryan[] = {EulerAxes::XYZ, EulerAxes::XZY, EulerAxes::YXZ,
                                    EulerAxes::YZX, EulerAxes::ZXY, EulerAxes::ZYX};
constexpr EulerAxes proper_euler[] = {EulerAxes::XYX, EulerAxes::XZX, EulerAxes::YXY,
                                      EulerAxes::YZY, EulerAxes::ZXZ, EulerAxes::ZYZ};
constexpr EulerFrame frames[] = {EulerFrame::intrinsic, EulerFrame::extrinsic};

}  // namespace

// ---------------------------------------------------------------------------------------
// Quaternion: zero, NaN, infinite, huge and denormal components.

TEMPLATE_TEST_CASE("B1: the zero quaternion normalises to the identity and has norm 0",
                   "[bad_input][B1]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  using U = UnitQuaternion<T>;
  CHECK(Q{}.normalized() == U::identity());
  CHECK(Q{-T(0), -T(0), -T(0), -T(0)}.normalized() == U::identity());
  CHECK(U::from_wxyz(0, 0, 0, 0) == U::identity());
  CHECK(U::from_xyzw(0, 0, 0, 0) == U::identity());
  CHECK(Q{}.norm() == 0);
  CHECK(Q{}.squared_norm() == 0);
  STATIC_REQUIRE(Q{}.normalized() == U::identity());
}

TEMPLATE_TEST_CASE("B2: the zero quaternion's inverse is all NaN", "[bad_input][B2]", float,
                   double) {
  using T = TestType;
  using Q = Quaternion<T>;
  CHECK(all_nan(Q{runtime(T(0)), 0, 0, 0}.inverse()));
  CHECK(all_nan(Q{-T(0), T(0), -T(0), T(0)}.inverse()));
}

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

TEMPLATE_TEST_CASE("B5: a NaN component gives NaN from norm, normalized and inverse",
                   "[bad_input][B5]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  for (std::size_t i = 0; i < 4; ++i) {
    T c[4] = {T(0.5), T(-1), T(2), T(0.25)};
    c[i] = nan_v<T>();
    const Q q = Q::from_wxyz(c[0], c[1], c[2], c[3]);
    INFO("NaN in component " << i);
    CHECK(std::isnan(q.norm()));
    CHECK(all_nan(q.normalized()));
    CHECK(all_nan(q.inverse()));
    // NaN wins over an infinite component in the norm.
    c[(i + 1) % 4] = inf_v<T>();
    CHECK(std::isnan(Q::from_wxyz(c[0], c[1], c[2], c[3]).norm()));
  }
}

TEMPLATE_TEST_CASE("B6: an infinite component: norm +inf, normalized and inverse all NaN",
                   "[bad_input][B6]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  for (std::size_t i = 0; i < 4; ++i) {
    for (const T s : {T(1), T(-1)}) {
      T c[4] = {T(0.5), T(-1), T(2), T(0)};
      c[i] = s * inf_v<T>();
      const Q q = Q::from_wxyz(c[0], c[1], c[2], c[3]);
      INFO("infinity of sign " << s << " in component " << i);
      CHECK(q.norm() == std::numeric_limits<T>::infinity());
      CHECK(all_nan(q.normalized()));
      CHECK(all_nan(q.inverse()));
    }
  }
}

TEMPLATE_TEST_CASE(
    "B7: huge components: norm, normalized and inverse neither overflow nor lose bits",
    "[bad_input][B7]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T g = huge<T>();
  const Q q{g, g, g, g};  // |q| = 2g, q/|q| = (1/2, 1/2, 1/2, 1/2), q^-1 = conj(q) / (4 g^2)
  CHECK(q.norm() == 2 * g);
  CHECK(q.normalized() == UnitQuaternion<T>::unchecked(Q{T(0.5), T(0.5), T(0.5), T(0.5)}));
  const T inv = T(0.25) / g;
  CHECK(q.inverse() == Q{inv, -inv, -inv, -inv});
  // A Pythagorean triple beyond the range of the squares: exact results.
  const T s = big_pow2<T>();
  const Q p{3 * s, 4 * s, 0, 0};
  CHECK(p.norm() == 5 * s);
  CHECK(p.normalized() == UnitQuaternion<T>::unchecked(Q{T(3) / T(5), T(4) / T(5), 0, 0}));
  // The largest finite value: the norm reaches max exactly.
  const T m2 = max_v<T> / 2;
  CHECK(Q{m2, m2, m2, m2}.norm() == max_v<T>);
  // Vector3 norm and normalized likewise.
  CHECK(Vector3<T>{3 * s, 0, 4 * s}.norm() == 5 * s);
  CHECK(Vector3<T>{3 * s, 0, 4 * s}.normalized() == Vector3<T>{T(3) / T(5), 0, T(4) / T(5)});
  CHECK(Vector3<T>{g, g, 0}.normalized() == Vector3<T>{1, 1, 0}.normalized());
}

TEMPLATE_TEST_CASE("B8: denormal components: norm and normalized do not underflow",
                   "[bad_input][B8]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T d = denormal<T>();
  REQUIRE(std::fpclassify(d) == FP_SUBNORMAL);
  const Q q{d, d, d, d};
  CHECK(q.norm() == 2 * d);
  CHECK(q.normalized() == UnitQuaternion<T>::unchecked(Q{T(0.5), T(0.5), T(0.5), T(0.5)}));
  const T s = small_pow2<T>();
  REQUIRE(std::fpclassify(5 * s) == FP_SUBNORMAL);
  const Q p{0, 0, 3 * s, 4 * s};
  CHECK(p.norm() == 5 * s);
  CHECK(p.normalized() == UnitQuaternion<T>::unchecked(Q{0, 0, T(3) / T(5), T(4) / T(5)}));
  CHECK(Q{denorm_v<T>, 0, 0, 0}.normalized() == UnitQuaternion<T>::identity());
  CHECK(Vector3<T>{0, 3 * s, 4 * s}.norm() == 5 * s);
  CHECK(Vector3<T>{0, 3 * s, 4 * s}.normalized() == Vector3<T>{0, T(3) / T(5), T(4) / T(5)});
  CHECK(Vector3<T>{-denorm_v<T>, 0, 0}.normalized() == Vector3<T>{-1, 0, 0});
}

TEMPLATE_TEST_CASE("B9: inverse of a tiny quaternion: exact in range, +-inf where 1/|q| overflows",
                   "[bad_input][B9]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  // In range: 1/w for w = 1e-300 (1e-35 for float), whose square vanishes.
  const T w = runtime(std::is_same_v<T, float> ? T(1e-35f) : T(1e-300));
  CHECK(Q{w, 0, 0, 0}.inverse() == Q{T(1) / w, -T(0), -T(0), -T(0)});
  // Out of range: |q^-1| = 1/(2d) > max, so each nonzero component overflows, with the
  // sign of the conjugate; zero components stay zero.
  const T d = denormal<T>();
  const Q qi = Q{d, d, d, d}.inverse();
  const T inf = std::numeric_limits<T>::infinity();
  CHECK(qi == Q{inf, -inf, -inf, -inf});
  const T s = small_pow2<T>();
  CHECK(Q{3 * s, 4 * s, 0, 0}.inverse() == Q{inf, -inf, -T(0), -T(0)});
}

TEMPLATE_TEST_CASE("B10: Vector3 normalized: zero stays zero, NaN or inf gives all NaN",
                   "[bad_input][B10]", float, double) {
  using T = TestType;
  using V = Vector3<T>;
  CHECK(V{}.normalized() == V{});
  STATIC_REQUIRE(V{}.normalized() == V{});
  CHECK(V{}.norm() == 0);
  for (std::size_t i = 0; i < 3; ++i) {
    V n{T(1), T(2), T(3)};
    n[i] = nan_v<T>();
    V f{T(1), T(2), T(3)};
    f[i] = -inf_v<T>();
    INFO("component " << i);
    CHECK(all_nan(n.normalized()));
    CHECK(std::isnan(n.norm()));
    CHECK(all_nan(f.normalized()));
    CHECK(f.norm() == std::numeric_limits<T>::infinity());
  }
}

// ---------------------------------------------------------------------------------------
// from_axis_angle.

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

// ---------------------------------------------------------------------------------------
// rotate and to_matrix.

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

// ---------------------------------------------------------------------------------------
// from_matrix.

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

// ---------------------------------------------------------------------------------------
// orthonormalize.

TEMPLATE_TEST_CASE("B26: orthonormalize newton_higham of a singular matrix is all NaN",
                   "[bad_input][B26]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  for (const M& m : {M{}, M{1, 0, 0, 0, 1, 0, 0, 0, 0},
                     M::from_columns(Vector3<T>{1, 2, 3}, Vector3<T>{2, 4, 6}, Vector3<T>{})}) {
    INFO(m);
    CHECK(all_nan(orthonormalize(m, Orthonormalization::newton_higham)));
  }
}

TEMPLATE_TEST_CASE(
    "B27: orthonormalize gram_schmidt of a singular matrix is an orthonormal completion",
    "[bad_input][B27]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  CHECK(orthonormalize(M{}, Orthonormalization::gram_schmidt) == M::identity());
  CHECK(orthonormalize(M{1, 0, 0, 0, 1, 0, 0, 0, 0}, Orthonormalization::gram_schmidt) ==
        M::identity());
  CHECK(orthonormalize(M{2, 0, 0, 0, 0, 0, 0, 0, 0}, Orthonormalization::gram_schmidt) ==
        M::identity());
  // Rank 1, columns (1, 2, 3), (2, 4, 6), 0: a rotation whose first column is (1, 2, 3)/sqrt 14.
  const M r =
      orthonormalize(M::from_columns(Vector3<T>{1, 2, 3}, Vector3<T>{2, 4, 6}, Vector3<T>{}),
                     Orthonormalization::gram_schmidt);
  const L s14 = std::sqrt(14.0L);
  CHECK(vdiff(r.col(0), 1 / s14, 2 / s14, 3 / s14) <= 2 * eps<T>);
  CHECK(hamilton::orthogonality_error(r) <= 8 * eps<T>);
  CHECK(std::fabs(r.determinant() - 1) <= 8 * eps<T>);
}

TEMPLATE_TEST_CASE(
    "B28: orthonormalize nearest of a singular matrix is a rotation (the identity here)",
    "[bad_input][B28]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  const std::initializer_list<L> id = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  CHECK(mdiff(orthonormalize(M{}, Orthonormalization::nearest), id) <= 4 * eps<T>);
  CHECK(mdiff(orthonormalize(M{1, 0, 0, 0, 1, 0, 0, 0, 0}, Orthonormalization::nearest), id) <=
        4 * eps<T>);
  CHECK(mdiff(orthonormalize(M{3, 0, 0, 0, 0, 0, 0, 0, 0}, Orthonormalization::nearest), id) <=
        4 * eps<T>);
}

TEMPLATE_TEST_CASE(
    "B29: orthonormalize first_order of a singular matrix is the formula, not orthonormal",
    "[bad_input][B29]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  CHECK(orthonormalize(M{}, Orthonormalization::first_order) == M{});
  // diag(1, 1, 0) (3 I - diag(1, 1, 0)) / 2 = diag(1, 1, 0).
  CHECK(orthonormalize(M{1, 0, 0, 0, 1, 0, 0, 0, 0}, Orthonormalization::first_order) ==
        M{1, 0, 0, 0, 1, 0, 0, 0, 0});
}

TEMPLATE_TEST_CASE(
    "B30: orthonormalize of a reflection: a rotation, except newton_higham's reflection",
    "[bad_input][B30]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  const M m{3, 0, 0, 0, 2, 0, 0, 0, -1};  // det < 0, least stretch along z
  // The nearest rotation flips the direction of least stretch: the identity.
  CHECK(mdiff(orthonormalize(m, Orthonormalization::nearest), {1, 0, 0, 0, 1, 0, 0, 0, 1}) <=
        4 * eps<T>);
  // The orthogonal polar factor: diag(1, 1, -1), a reflection.
  CHECK(mdiff(orthonormalize(m, Orthonormalization::newton_higham), {1, 0, 0, 0, 1, 0, 0, 0, -1}) <=
        4 * eps<T>);
  // Gram-Schmidt takes the third column as c0 x c1: always a rotation.
  CHECK(orthonormalize(m, Orthonormalization::gram_schmidt) == M::identity());
  // One first-order step: m (3 I - m^T m) / 2 = diag(-9, -1, -1).
  CHECK(orthonormalize(m, Orthonormalization::first_order) == M{-9, 0, 0, 0, -1, 0, 0, 0, -1});
}

TEMPLATE_TEST_CASE("B31: orthonormalize of a scaled rotation: the rotation, except first_order",
                   "[bad_input][B31]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  const std::initializer_list<L> rz = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  const M m2{0, -2, 0, 2, 0, 0, 0, 0, 2};  // 2 Rz(90 degrees)
  CHECK(mdiff(orthonormalize(m2, Orthonormalization::gram_schmidt), rz) <= 2 * eps<T>);
  CHECK(mdiff(orthonormalize(m2, Orthonormalization::nearest), rz) <= 4 * eps<T>);
  CHECK(mdiff(orthonormalize(m2, Orthonormalization::newton_higham), rz) <= 4 * eps<T>);
  // s (3 - s^2) / 2 R = -R for s = 2: a reflection.
  CHECK(orthonormalize(m2, Orthonormalization::first_order) == M{0, 1, 0, -1, 0, 0, 0, 0, -1});
  const T g = huge<T>();
  const M mg{g, 0, 0, 0, g, 0, 0, 0, g};
  const std::initializer_list<L> id = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  CHECK(mdiff(orthonormalize(mg, Orthonormalization::gram_schmidt), id) == 0);
  CHECK(mdiff(orthonormalize(mg, Orthonormalization::nearest), id) <= 4 * eps<T>);
  CHECK(mdiff(orthonormalize(mg, Orthonormalization::newton_higham), id) <= 4 * eps<T>);
  // first_order squares the entries: -inf on the diagonal, NaN (0 * inf) elsewhere.
  const M fo = orthonormalize(mg, Orthonormalization::first_order);
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (r == c) {
        CHECK(fo(r, c) == -std::numeric_limits<T>::infinity());
      } else {
        CHECK(std::isnan(fo(r, c)));
      }
    }
  }
}

TEMPLATE_TEST_CASE(
    "B32: orthonormalize with a NaN or infinite entry: NaN (gram_schmidt reads columns 0 and 1)",
    "[bad_input][B32]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  for (std::size_t i = 0; i < 9; ++i) {
    for (const T bad : {nan_v<T>(), inf_v<T>()}) {
      M m = M::identity();
      const std::size_t r = i / 3, c = i % 3;
      m(r, c) = bad;
      INFO("entry (" << r << ", " << c << ") = " << bad);
      CHECK(all_nan(orthonormalize(m, Orthonormalization::newton_higham)));
      const M fo = orthonormalize(m, Orthonormalization::first_order);
      if (std::isnan(bad)) {
        CHECK(all_nan(fo));
      } else {
        for (std::size_t k = 0; k < 9; ++k)
          CHECK_FALSE(std::isfinite(fo.data()[k]));  // NaN or -inf
      }
      const M gs = orthonormalize(m, Orthonormalization::gram_schmidt);
      if (c == 0) {
        CHECK(all_nan(gs));
      } else if (c == 1) {
        // Column 0 is kept (normalised); columns 1 and 2 = c0 x c1 are NaN.
        CHECK(gs.col(0) == Vector3<T>{1, 0, 0});
        CHECK(all_nan(gs.col(1)));
        CHECK(all_nan(gs.col(2)));
      } else {
        CHECK(gs == M::identity());  // column 2 is not read
      }
    }
  }
}

// Eigen's JacobiSVD returns early with info() == InvalidInput for a non-finite matrix and
// leaves U and V uninitialised, so the entries are checked before it: NaN, as
// newton_higham and first_order give. Without that check U and V are read uninitialised:
// undefined behaviour that gives all NaN at -O0 and the identity at -O1, so this test
// catches a missing check only in optimised builds (the clang preset, RelWithDebInfo);
// valgrind reports the read in any build.
TEMPLATE_TEST_CASE("B33: orthonormalize nearest with a NaN or infinite entry is all NaN",
                   "[bad_input][B33]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  for (const T bad : {nan_v<T>(), inf_v<T>()}) {
    M m = M::identity();
    m(1, 2) = bad;
    CHECK(all_nan(orthonormalize(m, Orthonormalization::nearest)));
  }
}

// ---------------------------------------------------------------------------------------
// Euler angles.

TEMPLATE_TEST_CASE(
    "B34: to_euler at gimbal lock, Tait-Bryan: third angle 0, the first takes the coupled rotation",
    "[bad_input][B34]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const L half_pi = pi_l / 2;
  // Rz(pi/2) Ry(pi/2) = (1/2, -1/2, 1/2, 1/2): intrinsic ZYX (a, pi/2, c) is
  // Rz(a - c) Ry(pi/2), so with c = 0 the yaw is pi/2; as extrinsic XYZ (x, pi/2, z) it is
  // Rz(z - x) Ry(pi/2), so with z = 0, x = -pi/2.
  const U up = U::unchecked({T(0.5), T(-0.5), T(0.5), T(0.5)});
  const Vector3<T> zyx = to_euler(up, EulerAxes::ZYX, EulerFrame::intrinsic);
  CHECK(vdiff(zyx, half_pi, half_pi, 0) <= eps<T>);
  CHECK(zyx[2] == 0);
  const Vector3<T> xyz = to_euler(up, EulerAxes::XYZ, EulerFrame::extrinsic);
  CHECK(vdiff(xyz, -half_pi, half_pi, 0) <= eps<T>);
  CHECK(xyz[2] == 0);
  // Rz(pi/2) Ry(-pi/2) = (1/2, 1/2, -1/2, 1/2): Rz(a + c) Ry(-pi/2), yaw pi/2.
  const U down = U::unchecked({T(0.5), T(0.5), T(-0.5), T(0.5)});
  const Vector3<T> zyx_down = to_euler(down, EulerAxes::ZYX, EulerFrame::intrinsic);
  CHECK(vdiff(zyx_down, half_pi, -half_pi, 0) <= eps<T>);
  CHECK(zyx_down[2] == 0);
  // Every Tait-Bryan sequence and frame, locked in floating point (middle angle the
  // rounded pi/2): third angle exactly 0, middle at the lock, and the angles give back q.
  for (const EulerAxes seq : tait_bryan) {
    for (const EulerFrame frame : frames) {
      for (const T sign : {T(1), T(-1)}) {
        const T middle = sign * static_cast<T>(half_pi);
        const U q = from_euler<T>(Vector3<T>{T(0.7), middle, T(-0.4)}, seq, frame);
        const Vector3<T> e = to_euler(q, seq, frame);
        INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame) << ": "
                         << e);
        CHECK(e[2] == 0);
        CHECK(std::fabs(e[1] - sign * half_pi) <= 2 * eps<T>);
        CHECK(rotation_diff(from_euler<T>(e, seq, frame), q) <= 8 * eps<T>);
      }
    }
  }
}

TEMPLATE_TEST_CASE("B35: to_euler at gimbal lock, proper Euler (middle 0 or pi): third angle 0",
                   "[bad_input][B35]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const L half_pi = pi_l / 2;
  const T h = static_cast<T>(h_l);
  // Rz(pi/2): ZYZ (pi/2, 0, 0) in both frames.
  const U z90 = U::unchecked({h, 0, 0, h});
  CHECK(vdiff(to_euler(z90, EulerAxes::ZYZ, EulerFrame::intrinsic), half_pi, 0, 0) <= eps<T>);
  CHECK(vdiff(to_euler(z90, EulerAxes::ZYZ, EulerFrame::extrinsic), half_pi, 0, 0) <= eps<T>);
  CHECK(to_euler(U::identity(), EulerAxes::ZYZ, EulerFrame::intrinsic) == Vector3<T>{});
  CHECK(to_euler(U::identity(), EulerAxes::ZYX, EulerFrame::extrinsic) == Vector3<T>{});
  // Rz(pi/2) Ry(pi) = (0, -h, h, 0): intrinsic ZYZ (a, pi, c) = Rz(a - c) Ry(pi), so
  // (pi/2, pi, 0); extrinsic ZYZ (a, pi, c) = Rz(c - a) Ry(pi), so (-pi/2, pi, 0).
  const U flip = U::unchecked({0, -h, h, 0});
  const Vector3<T> in = to_euler(flip, EulerAxes::ZYZ, EulerFrame::intrinsic);
  const Vector3<T> ex = to_euler(flip, EulerAxes::ZYZ, EulerFrame::extrinsic);
  CHECK(vdiff(in, half_pi, pi_l, 0) <= 2 * eps<T>);
  CHECK(vdiff(ex, -half_pi, pi_l, 0) <= 2 * eps<T>);
  CHECK(in[2] == 0);
  CHECK(ex[2] == 0);
  for (const EulerAxes seq : proper_euler) {
    for (const EulerFrame frame : frames) {
      for (const L middle : {0.0L, pi_l}) {
        const U q = from_euler<T>(Vector3<T>{T(0.7), static_cast<T>(middle), T(-0.4)}, seq, frame);
        const Vector3<T> e = to_euler(q, seq, frame);
        INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame) << ": "
                         << e);
        CHECK(e[2] == 0);
        CHECK(std::fabs(e[1] - middle) <= 2 * eps<T>);
        CHECK(rotation_diff(from_euler<T>(e, seq, frame), q) <= 8 * eps<T>);
      }
    }
  }
}

TEMPLATE_TEST_CASE(
    "B36: Euler angles with NaN: to_euler of NaN and from_euler of NaN or inf are all NaN",
    "[bad_input][B36]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U nan_q = U::from_wxyz(nan_v<T>(), 0, 0, 0);
  for (const EulerAxes seq :
       {EulerAxes::XYZ, EulerAxes::ZYX, EulerAxes::YZX, EulerAxes::ZYZ, EulerAxes::XZX}) {
    for (const EulerFrame frame : frames) {
      INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame));
      CHECK(all_nan(to_euler(nan_q, seq, frame)));
      for (std::size_t i = 0; i < 3; ++i) {
        for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
          Vector3<T> angles{T(0.1), T(0.2), T(0.3)};
          angles[i] = bad;
          CHECK(all_nan(from_euler<T>(angles, seq, frame)));
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("B37: from_euler with a huge angle reduces it exactly", "[bad_input][B37]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T a = huge<T>();
  // cos and sin of a / 2 (exact) in long double rounded to T, as in B14; the other two
  // factors are the identity, so the product adds no rounding.
  const L half = static_cast<L>(a) / 2;
  const T c = static_cast<T>(std::cos(half)), s = static_cast<T>(std::sin(half));
  const U yaw = from_euler<T>(Vector3<T>{a, 0, 0}, EulerAxes::ZYX, EulerFrame::intrinsic);
  INFO("Rz(huge) " << yaw << ", want w " << c << ", z " << s);
  CHECK(test::ulp_distance(yaw.w(), c) <= 1);
  CHECK(yaw.x() == 0);
  CHECK(yaw.y() == 0);
  CHECK(test::ulp_distance(yaw.z(), s) <= 1);
  const U roll = from_euler<T>(Vector3<T>{0, 0, a}, EulerAxes::ZYX, EulerFrame::intrinsic);
  INFO("Rx(huge) " << roll << ", want w " << c << ", x " << s);
  CHECK(test::ulp_distance(roll.w(), c) <= 1);
  CHECK(test::ulp_distance(roll.x(), s) <= 1);
  CHECK(roll.y() == 0);
  CHECK(roll.z() == 0);
}

// ---------------------------------------------------------------------------------------
// Rotation vectors.

TEMPLATE_TEST_CASE(
    "B38: from_rotation_vector of zero is the identity, of a denormal (1, v/2) exactly",
    "[bad_input][B38]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(from_rotation_vector<T>(Vector3<T>{runtime(T(0)), 0, 0}) == U::identity());
  CHECK(from_rotation_vector<T>(Vector3<T>{-T(0), T(0), -T(0)}) == U::identity());
  STATIC_REQUIRE(from_rotation_vector<T>(Vector3<T>{}) == U::identity());
  const T s = small_pow2<T>() * 8;
  CHECK(from_rotation_vector<T>(Vector3<T>{0, s, 0}) == U::unchecked({1, 0, s / 2, 0}));
  CHECK(from_rotation_vector<T>(Vector3<T>{-s, 0, s}) == U::unchecked({1, -s / 2, 0, s / 2}));
}

TEMPLATE_TEST_CASE("B39: from_rotation_vector whose length overflows is unit, 2 |v/2| about v/|v|",
                   "[bad_input][B39]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // v = (3s, 4s, 0) with s = 1.75 2^(max_exponent - 3): 4s < max but |v| = 5s > max.
  // |v/2| = 2.5 s exactly, the axis (3/5, 4/5, 0): q = (cos 2.5s, sin 2.5s (3/5, 4/5, 0)).
  const T s = runtime(std::ldexp(T(1.75), std::numeric_limits<T>::max_exponent - 3));
  REQUIRE(std::isfinite(4 * s));
  REQUIRE(std::isinf(5 * s));
  const U q = from_rotation_vector<T>(Vector3<T>{3 * s, 4 * s, 0});
  const T half = T(2.5) * s;
  const L c = std::cos(half), sn = std::sin(half);
  CHECK(qdiff(q, c, sn * 3 / 5, sn * 4 / 5, 0) <= 2 * eps<T>);
  CHECK(unit_error(q) <= 2 * eps<T>);
  // Three equal components: the axis (1, 1, 1) / sqrt 3, unit.
  const T c3 = runtime(max_v<T> * T(0.9));
  const U q3 = from_rotation_vector<T>(Vector3<T>{c3, c3, c3});
  CHECK(unit_error(q3) <= 2 * eps<T>);
  CHECK(q3.x() == q3.y());
  CHECK(q3.y() == q3.z());
}

TEMPLATE_TEST_CASE("B40: from_rotation_vector with a NaN or infinite component is all NaN",
                   "[bad_input][B40]", float, double) {
  using T = TestType;
  for (std::size_t i = 0; i < 3; ++i) {
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
      Vector3<T> v{T(0.1), T(0.2), T(0.3)};
      v[i] = bad;
      INFO(v);
      CHECK(all_nan(from_rotation_vector<T>(v)));
    }
  }
}

TEMPLATE_TEST_CASE("B41: to_rotation_vector: zero for +-1, length pi for half-turns, NaN for NaN",
                   "[bad_input][B41]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(to_rotation_vector(U::identity()) == Vector3<T>{});
  CHECK(to_rotation_vector(-U::identity()) == Vector3<T>{});
  CHECK(vdiff(to_rotation_vector(U::unchecked({0, 0, 0, 1})), 0, 0, pi_l) <= 2 * eps<T>);
  CHECK(vdiff(to_rotation_vector(U::unchecked({0, 0, 0, -1})), 0, 0, -pi_l) <= 2 * eps<T>);
  CHECK(vdiff(to_rotation_vector(U::unchecked({-T(0), 1, 0, 0})), pi_l, 0, 0) <= 2 * eps<T>);
  CHECK(all_nan(to_rotation_vector(U::from_wxyz(nan_v<T>(), 0, 0, 0))));
}

// ---------------------------------------------------------------------------------------
// exp, log, pow, swing_twist.

TEMPLATE_TEST_CASE("B42: exp with NaN or infinite components", "[bad_input][B42]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T nan = nan_v<T>(), inf = inf_v<T>();
  // NaN in w: only w is NaN, zero components stay zero.
  const Q en = hamilton::exp(Q{nan, 0, 0, 0});
  CHECK(std::isnan(en.w()));
  CHECK(en.vec() == Vector3<T>{});
  for (std::size_t i = 0; i < 3; ++i) {
    Vector3<T> v{};
    v[i] = nan;
    CHECK(all_nan(hamilton::exp(Q{0, v})));
    v[i] = inf;
    CHECK(all_nan(hamilton::exp(Q{0, v})));
  }
  CHECK(hamilton::exp(Q{inf, 0, 0, 0}) == Q{inf, 0, 0, 0});
  CHECK(hamilton::exp(Q{inf, 1, 0, 0}) == Q{inf, inf, 0, 0});  // e^inf (cos 1, sin 1)
  CHECK(hamilton::exp(Q{-inf, 1, -2, 3}) == Q{0, 0, 0, 0});
}

TEMPLATE_TEST_CASE("B43: exp beyond ln(max): a component overflows only when its own value does",
                   "[bad_input][B43]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  // w just beyond ln(max): e^w overflows, e^w cos 1.5 does not, e^w sin 1.5 does.
  const T w = runtime(std::is_same_v<T, float> ? T(89) : T(710));
  const Q e = hamilton::exp(Q{w, T(1.5), 0, 0});
  const L want_w = std::exp(static_cast<L>(w) + std::log(std::cos(1.5L)));  // e^w cos 1.5
  REQUIRE(want_w < max_v<T>);
  CHECK(std::fabs(e.w() - want_w) <= 4 * eps<T> * want_w);
  CHECK(e.x() == std::numeric_limits<T>::infinity());
  CHECK(e.y() == 0);
  CHECK(e.z() == 0);
  // A huge vector part: cos and sin with exact argument reduction, against long double's
  // (as in B14: g is exact in long double, rounded to T after).
  const T g = huge<T>();
  const T c = static_cast<T>(std::cos(static_cast<L>(g)));
  const T s = static_cast<T>(std::sin(static_cast<L>(g)));
  const Q h = hamilton::exp(Q{0, 0, g, 0});
  INFO("exp(" << g << " j) = " << h << ", want w " << c << ", y " << s);
  CHECK(test::ulp_distance(h.w(), c) <= 1);
  CHECK(h.x() == 0);
  CHECK(test::ulp_distance(h.y(), s) <= 1);
  CHECK(h.z() == 0);
}

TEMPLATE_TEST_CASE("B44: log of zero is (-inf, 0, 0, 0)", "[bad_input][B44]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T inf = std::numeric_limits<T>::infinity();
  CHECK(hamilton::log(Q{runtime(T(0)), 0, 0, 0}) == Q{-inf, 0, 0, 0});
  CHECK(hamilton::log(Q{-T(0), -T(0), 0, -T(0)}) == Q{-inf, 0, 0, 0});
}

TEMPLATE_TEST_CASE("B45: log of a negative real is log|w| + pi i; of +-inf, (inf, 0 or pi, 0, 0)",
                   "[bad_input][B45]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const Q l = hamilton::log(Q{-2, 0, 0, 0});
  CHECK(qdiff(l, std::log(2.0L), pi_l, 0, 0) <= eps<T>);
  const T inf = inf_v<T>();
  const Q lp = hamilton::log(Q{inf, 0, 0, 0});
  CHECK(lp == Q{inf, 0, 0, 0});
  const Q ln = hamilton::log(Q{-inf, 0, 0, 0});
  CHECK(ln.w() == inf);
  CHECK(std::fabs(ln.x() - pi_l) <= eps<T>);
  CHECK(ln.y() == 0);
  CHECK(ln.z() == 0);
}

TEMPLATE_TEST_CASE("B46: log of NaN is all NaN; of an infinite vector component (inf, NaN, ...)",
                   "[bad_input][B46]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  for (std::size_t i = 0; i < 4; ++i) {
    T c[4] = {T(0.5), T(-1), T(2), T(0.25)};
    c[i] = nan_v<T>();
    INFO("NaN in component " << i);
    CHECK(all_nan(hamilton::log(Q::from_wxyz(c[0], c[1], c[2], c[3]))));
  }
  // (0, inf, 0, 0): |q| = inf, angle atan2(inf, 0) = pi/2, the factor pi/2 / inf = 0,
  // and inf * 0 is NaN; zero components stay zero.
  const Q l = hamilton::log(Q{0, inf_v<T>(), 0, 0});
  CHECK(l.w() == std::numeric_limits<T>::infinity());
  CHECK(std::isnan(l.x()));
  CHECK(l.y() == 0);
  CHECK(l.z() == 0);
}

TEMPLATE_TEST_CASE("B47: log of huge quaternions is exact to rounding", "[bad_input][B47]", float,
                   double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T g = huge<T>();
  // log(g (1 + i)) = log(sqrt(2) g) + (pi/4) i.
  const Q l = hamilton::log(Q{g, g, 0, 0});
  const L want_w = std::log(std::sqrt(2.0L) * static_cast<L>(g));
  CHECK(std::fabs(l.w() - want_w) <= 2 * eps<T> * want_w);
  CHECK(std::fabs(l.x() - pi_l / 4) <= eps<T>);
  CHECK(l.y() == 0);
  CHECK(l.z() == 0);
  const Q lm = hamilton::log(Q{max_v<T>, 0, 0, 0});
  CHECK(std::fabs(lm.w() - std::log(static_cast<L>(max_v<T>))) <= 2 * eps<T> * lm.w());
  CHECK(lm.vec() == Vector3<T>{});
}

TEMPLATE_TEST_CASE("B48: log of tiny quaternions is finite: the axis is normalised by scaling",
                   "[bad_input][B48]", float, double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T d = denormal<T>();
  // A positive real below 1/max: (log d, 0, 0, 0) (the old v * (1 / w) was 0 * inf = NaN).
  const Q lr = hamilton::log(Q{d, 0, 0, 0});
  CHECK(std::fabs(lr.w() - std::log(static_cast<L>(d))) <= 2 * eps<T> * std::fabs(lr.w()));
  CHECK(lr.vec() == Vector3<T>{});
  // d (1 + i): (log(sqrt(2) d), pi/4, 0, 0) (the old factor (pi/4) / d overflowed:
  // inf, NaN, NaN).
  const Q lc = hamilton::log(Q{d, d, 0, 0});
  CHECK(std::fabs(lc.w() - std::log(std::sqrt(2.0L) * static_cast<L>(d))) <=
        2 * eps<T> * std::fabs(lc.w()));
  CHECK(std::fabs(lc.x() - pi_l / 4) <= 2 * eps<T>);
  CHECK(lc.y() == T(0));
  CHECK(lc.z() == T(0));
  // A subnormal vector part beside w = 1: the angle atan2(n, 1) = n, along the axis.
  const Q ls = hamilton::log(Q{1, 0, 0, -d});
  CHECK(ls.w() == T(0));
  CHECK(ls.z() == -d);
  CHECK(ls.x() == T(0));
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

// ---------------------------------------------------------------------------------------
// Interpolation and distances.

namespace {
// Values of t in (0, 1), sorted: dyadic ones (k/64), every power of two down to
// denorm_min (near 0), 1 - 2^-j up to 1 - eps/2, the largest below 1 (near 1), and 800
// random ones: about 1000 for float, 2000 for double.
template <class T>
std::vector<T> interior_ts() {
  std::vector<T> ts;
  for (int k = 1; k < 64; ++k) ts.push_back(T(k) / T(64));
  for (T p = T(0.5); p > 0; p /= 2) ts.push_back(p);  // down to denorm_min
  for (int j = 1; j <= std::numeric_limits<T>::digits; ++j) ts.push_back(1 - std::ldexp(T(1), -j));
  ts.push_back(std::numeric_limits<T>::min());
  ts.push_back(std::numeric_limits<T>::epsilon());
  auto g = test::rng(5100);
  std::uniform_real_distribution<T> u(T(0), T(1));
  for (int n = 0; n < 800; ++n) {
    const T t = u(g);
    if (t > 0 && t < 1) ts.push_back(t);  // (0, 1) open: float may round up to 1
  }
  std::sort(ts.begin(), ts.end());
  return ts;
}
}  // namespace

TEMPLATE_TEST_CASE("B51: interpolating between identical rotations gives that rotation for every t",
                   "[bad_input][B51]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const std::vector<T> inside = interior_ts<T>();
  REQUIRE(inside.front() == denorm_v<T>);
  REQUIRE(inside.back() == 1 - eps<T> / 2);
  auto g = test::rng(5101);
  std::uniform_real_distribution<T> wide(T(-1000), T(1000)), unit(T(-1), T(1));
  L worst_slerp = 0, worst_long = 0, worst_nlerp = 0;
  for (int n = 0; n < 20; ++n) {
    const U a = n == 0 ? some_rotation<T>() : test::random_unit_quaternion<U>(g);
    INFO("a = " << a);
    // slerp for 0 < t < 1: a itself, bit for bit.
    std::size_t inexact = 0;
    for (const T t : inside) inexact += !(hamilton::slerp(a, a, t) == a);
    CHECK(inexact == 0);
    // Elsewhere, and slerp_long everywhere: 2 ulp of each component; nlerp for |t| <= 1:
    // 4 ulp.
    std::vector<T> ts = {T(-1), T(-0.5), T(1.5), T(2), T(-7), T(1e6), T(-1e6)};
    for (int k = 0; k < 50; ++k) ts.push_back(wide(g));
    for (const T t : ts) worst_slerp = std::fmax(worst_slerp, qulps(hamilton::slerp(a, a, t), a));
    for (int k = 0; k < 50; ++k) ts.push_back(unit(g));
    for (std::size_t k = 0; k < inside.size(); k += 10) ts.push_back(inside[k]);
    for (const T t : ts) {
      worst_long = std::fmax(worst_long, qulps(hamilton::slerp_long(a, a, t), a));
      if (std::fabs(t) <= 1)
        worst_nlerp = std::fmax(worst_nlerp, qulps(hamilton::nlerp(a, a, t), a));
      // nlerp's chord (1 - t) a + t a cancels: an error of about |t| eps for |t| > 1.
      INFO("t = " << t);
      CHECK(qdiff(hamilton::nlerp(a, a, t), a) <= eps<T> * std::fmax(1, std::fabs(t)));
    }
    CHECK(qdiff(hamilton::nlerp(a, a, T(1e6)), a) > 1e3 * eps<T>);  // the cancellation is real
    CHECK(hamilton::angular_distance(a, a) == 0);
  }
  INFO("worst ulps: slerp outside (0, 1) " << worst_slerp << ", slerp_long " << worst_long
                                           << ", nlerp for |t| <= 1 " << worst_nlerp);
  CHECK(worst_slerp <= 2);
  CHECK(worst_long <= 2);
  CHECK(worst_nlerp <= 4);
}

TEMPLATE_TEST_CASE("B52: slerp and nlerp of a and -a give a for every t but 1, -a at t = 1",
                   "[bad_input][B52]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U a = some_rotation<T>();
  for (const T t : {T(0.3), T(0.5), T(-1), T(2)}) {
    INFO("t = " << t);
    CHECK(qdiff(hamilton::slerp(a, -a, t), a) <= eps<T>);
    CHECK(qdiff(hamilton::nlerp(a, -a, t), a) <= eps<T>);
  }
  // 0 <= t < 1: a itself, bit for bit, for a and for random rotations.
  auto g = test::rng(5200);
  std::vector<T> ts = interior_ts<T>();
  ts.push_back(T(0));
  for (int n = 0; n < 20; ++n) {
    const U q = n == 0 ? a : test::random_unit_quaternion<U>(g);
    std::size_t inexact = 0;
    for (const T t : ts) inexact += !(hamilton::slerp(q, -q, t) == q);
    INFO("q = " << q);
    CHECK(inexact == 0);
  }
  CHECK(hamilton::slerp(a, -a, T(1)) == -a);
  CHECK(hamilton::nlerp(a, -a, T(1)) == -a);
  CHECK(hamilton::angular_distance(a, -a) == 0);
}

TEMPLATE_TEST_CASE("B53: slerp_long of a and -a follows the arc through a i", "[bad_input][B53]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // From 1 to -1: cos(t pi) + i sin(t pi).
  CHECK(qdiff(hamilton::slerp_long(U::identity(), -U::identity(), T(0.5)), 0, 1, 0, 0) <= eps<T>);
  CHECK(qdiff(hamilton::slerp_long(U::identity(), -U::identity(), T(0.25)), h_l, h_l, 0, 0) <=
        eps<T>);
  // From a: a (cos(t pi) + i sin(t pi)), at t = 1/2 the product a i.
  const U a = some_rotation<T>();
  const Quaternion<T> ai = a.quaternion() * Quaternion<T>{0, 1, 0, 0};
  CHECK(qdiff(hamilton::slerp_long(a, -a, T(0.5)), ai.w(), ai.x(), ai.y(), ai.z()) <= 2 * eps<T>);
  CHECK(hamilton::slerp_long(a, -a, T(1)) == -a);
}

TEMPLATE_TEST_CASE(
    "B54: t outside [0, 1] extrapolates: slerp along the great circle, nlerp along the chord",
    "[bad_input][B54]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U one = U::identity(), z90 = rz90<T>();
  // slerp(1, Rz(90), t) = Rz(90 t): t = 2 a half-turn, t = -1 Rz(-90).
  CHECK(qdiff(hamilton::slerp(one, z90, T(2)), 0, 0, 0, 1) <= 2 * eps<T>);
  CHECK(qdiff(hamilton::slerp(one, z90, T(-1)), h_l, 0, 0, -h_l) <= 2 * eps<T>);
  CHECK(qdiff(hamilton::slerp_long(one, z90, T(3)), -h_l, 0, 0, h_l) <= 2 * eps<T>);
  // nlerp: ((1 - t) 1 + t Rz(90)) normalised.
  for (const L t : {2.0L, -1.0L}) {
    const L w = (1 - t) + t * h_l, z = t * h_l, n = std::sqrt(w * w + z * z);
    INFO("t = " << static_cast<double>(t));
    CHECK(qdiff(hamilton::nlerp(one, z90, static_cast<T>(t)), w / n, 0, 0, z / n) <= 2 * eps<T>);
  }
}

TEMPLATE_TEST_CASE(
    "B55: slerp with a huge finite t (also t theta overflowing) stays unit on the circle",
    "[bad_input][B55]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U one = U::identity(), z90 = rz90<T>();
  for (const T t : {T(1e30), T(-1e30), max_v<T>, -max_v<T> / 3}) {
    INFO("t = " << t);
    for (const U& q : {hamilton::slerp(one, z90, t), hamilton::slerp_long(one, z90, t)}) {
      CHECK(unit_error(q) <= 4 * eps<T>);
      CHECK(q.x() == 0);
      CHECK(q.y() == 0);
    }
  }
  // t theta overflowing (theta > 1, |t| > max / theta): the phase is t mod 2 pi / theta.
  // Exactly known: from 1 to i, theta = atan2(1, 0) = pi/2 rounded, so the period is 4 in
  // T as in fact, and slerp_long from 1 to -1, theta = pi, period 2. Every t this large is
  // a multiple of 4, a whole number of periods: the result is 1.
  const U i = U::unchecked({0, 1, 0, 0});
  for (const T t : {max_v<T>, -max_v<T>, max_v<T> / T(1.25)}) {
    INFO("t = " << t);
    CHECK(hamilton::slerp(one, i, t) == one);
    CHECK(hamilton::slerp_long(one, i, t) == one);
    CHECK(hamilton::slerp_long(one, -one, t) == one);
  }
  // Other angles, from 1 to b = (cos phi, 0, 0, sin phi): slerp's theta is
  // atan2(sin phi, cos phi) of b's components as stored (its p is exactly (0, 0, 0, sin
  // phi) for a = 1), taken here from std::atan2 in T, because at this size the last bit of
  // the period P = 2 pi / theta decides the phase. The reference: r = fmod(t, P), exact,
  // and cos, sin of r theta in long double. slerp rounds r theta (< 2 pi) to T, 2 eps of
  // phase at most; cos, sin, the quotient by sin phi and the normalisation 3 eps more.
  const T two_pi = static_cast<T>(2 * pi_l);
  for (const L phi : {1.2L, 1.4L, 1.5L, 2.0L, 2.5L, 3.0L}) {
    const U b = U::unchecked({static_cast<T>(std::cos(phi)), 0, 0, static_cast<T>(std::sin(phi))});
    const T theta = std::atan2(b.z(), b.w());
    const T period = two_pi / theta;
    for (const T t : {max_v<T>, -max_v<T>, static_cast<T>(0.9L * max_v<T>),
                      static_cast<T>(-0.95L * max_v<T>)}) {
      REQUIRE(std::fabs(static_cast<L>(t) * theta) > max_v<T>);  // t theta overflows
      const L x = static_cast<L>(std::fmod(t, period)) * theta;
      const U q = phi < pi_l / 2 ? hamilton::slerp(one, b, t) : hamilton::slerp_long(one, b, t);
      INFO("phi " << static_cast<double>(phi) << ", t " << t << ": " << q << ", want phase "
                  << static_cast<double>(x));
      CHECK(qdiff(q, std::cos(x), 0, 0, std::sin(x)) <= 5 * eps<T>);
    }
  }
}

TEMPLATE_TEST_CASE("B56: slerp of rotations a subnormal distance apart is the normalised chord",
                   "[bad_input][B56]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // |b - a|^2 below min/eps: a + t (b - a), normalised; here (1, t tiny, 0, 0).
  const T tiny = runtime(std::is_same_v<T, float> ? T(1e-20f) : T(1e-160));
  const U a = U::identity(), b = U::unchecked({1, tiny, 0, 0});
  for (const T t : {T(0.25), T(0.5), T(0.9)}) {
    INFO("t = " << t);
    const U q = hamilton::slerp(a, b, t);
    CHECK(q.w() == 1);
    CHECK(std::fabs(q.x() - static_cast<L>(t) * tiny) <= eps<T> * t * tiny);
    CHECK(q.y() == 0);
    CHECK(q.z() == 0);
  }
}

TEMPLATE_TEST_CASE("B57: slerp, slerp_long and nlerp with a NaN or infinite t are all NaN",
                   "[bad_input][B57]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U a = some_rotation<T>(), b = rz90<T>();
  for (const T t : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
    INFO("t = " << t);
    for (const U& other : {b, a, -a}) {
      CHECK(all_nan(hamilton::slerp(a, other, t)));
      CHECK(all_nan(hamilton::slerp_long(a, other, t)));
      CHECK(all_nan(hamilton::nlerp(a, other, t)));
    }
  }
}

TEMPLATE_TEST_CASE("B58: interpolating with a NaN rotation is NaN, except at t = 0 and 1",
                   "[bad_input][B58]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U a = rz90<T>(), n = U::from_wxyz(nan_v<T>(), 0, 0, 0);
  for (const T t : {T(0.5), T(2), T(-0.5)}) {
    INFO("t = " << t);
    CHECK(all_nan(hamilton::slerp(a, n, t)));
    CHECK(all_nan(hamilton::slerp(n, a, t)));
    CHECK(all_nan(hamilton::slerp_long(a, n, t)));
    CHECK(all_nan(hamilton::nlerp(n, a, t)));
  }
  // The ends return the inputs as given, without looking at the other one.
  CHECK(hamilton::slerp(a, n, T(0)) == a);
  CHECK(hamilton::slerp(n, a, T(1)) == a);
  CHECK(hamilton::nlerp(a, n, T(0)) == a);
  CHECK(hamilton::slerp_long(n, a, T(1)) == a);
  CHECK(std::isnan(hamilton::angular_distance(a, n)));
  CHECK_FALSE(hamilton::is_same_rotation(a, n));
  CHECK_FALSE(hamilton::is_same_rotation(n, n));
}

// ---------------------------------------------------------------------------------------
// average.

TEMPLATE_TEST_CASE("B59: average of no rotations, or with all weights zero, is the identity",
                   "[bad_input][B59]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(hamilton::average(std::span<const U>{}) == U::identity());
  const U qs[] = {some_rotation<T>(), rz90<T>()};
  const T zeros[] = {0, 0};
  CHECK(hamilton::average<T>(qs, zeros) == U::identity());
  STATIC_REQUIRE(hamilton::average(std::span<const U>{}) == U::identity());
}

TEMPLATE_TEST_CASE("B60: average with a NaN rotation is all NaN (the iteration is bounded)",
                   "[bad_input][B60]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U qs[] = {some_rotation<T>(), U::from_wxyz(nan_v<T>(), 0, 0, 0), rz90<T>()};
  CHECK(all_nan(hamilton::average<T>(qs)));
  const T w[] = {1, 2, 3};
  CHECK(all_nan(hamilton::average<T>(qs, w)));
}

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

TEMPLATE_TEST_CASE("B62: average with huge or denormal weights is scale-free", "[bad_input][B62]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U qs[] = {some_rotation<T>(), rz90<T>()};
  const T w21[] = {2, 1};
  const U want = hamilton::average<T>(qs, w21);
  // Weights are divided by the largest: {max, max/2} and {2 d, d} are {1, 1/2} exactly.
  const T big[] = {max_v<T>, max_v<T> / 2};
  const T tiny[] = {2 * denorm_v<T>, denorm_v<T>};
  CHECK(hamilton::average<T>(qs, big) == want);
  CHECK(hamilton::average<T>(qs, tiny) == want);
  // Equal huge weights: for two rotations q1, q2 with q1.q2 > 0 the eigenvector is
  // (q1 + q2) / |q1 + q2|; for 1 and Rz(90) that is Rz(45) = (cos 22.5, 0, 0, sin 22.5).
  const U za[] = {U::identity(), rz90<T>()};
  const T eq[] = {huge<T>(), huge<T>()};
  const L c = std::cos(pi_l / 8), s = std::sin(pi_l / 8);
  CHECK(qdiff(hamilton::average<T>(za, eq), c, 0, 0, s) <= 4 * eps<T>);
}

TEMPLATE_TEST_CASE(
    "B63: average counts q and -q as the same, returns w >= 0, and picks one of several",
    "[bad_input][B63]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U a = some_rotation<T>();
  const U one[] = {-a};
  CHECK(qdiff(hamilton::average<T>(one), a) <= 2 * eps<T>);
  const U both[] = {a, -a};
  CHECK(qdiff(hamilton::average<T>(both), a) <= 2 * eps<T>);
  // 1 and a half-turn about x, equally weighted: M = diag(1/2, 1/2, 0, 0) has a double
  // largest eigenvalue; the first (w) eigenvector is returned, the identity.
  const U pair[] = {U::identity(), U::unchecked({0, 1, 0, 0})};
  CHECK(hamilton::average<T>(pair) == U::identity());
  const U swapped[] = {U::unchecked({0, 1, 0, 0}), U::identity()};
  CHECK(hamilton::average<T>(swapped) == U::identity());
}

// ---------------------------------------------------------------------------------------
// from_two_vectors.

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
// Rotation2D.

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

// ---------------------------------------------------------------------------------------
// Transform.

TEMPLATE_TEST_CASE(
    "B73: Transform::from_matrix of a non-rigid 4x4 matrix: from_matrix of the block, t as given",
    "[bad_input][B73]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M4 = Matrix4<T>;
  // 2 Rz(90) with a projective bottom row (5, 0, 0, 7): Rz(90), t = (1, 2, 3).
  M4 m;
  m(0, 1) = -2;
  m(1, 0) = 2;
  m(2, 2) = 2;
  m(0, 3) = 1;
  m(1, 3) = 2;
  m(2, 3) = 3;
  m(3, 0) = 5;
  m(3, 3) = 7;
  const Transform<T> t = Transform<T>::from_matrix(m);
  CHECK(qdiff(t.rotation(), h_l, 0, 0, h_l) <= 2 * eps<T>);
  CHECK(t.translation() == Vector3<T>{1, 2, 3});
  // The zero matrix: identity rotation, zero translation.
  CHECK(Transform<T>::from_matrix(M4{}) == Transform<T>::identity());
  // A reflected block: the rotation of -M (here diag(1, 1, -1) -> Rz(pi)).
  M4 r = M4::identity();
  r(2, 2) = -1;
  CHECK(rotation_diff(Transform<T>::from_matrix(r).rotation(), U::unchecked({0, 0, 0, 1})) == 0);
  // NaN in the block: NaN rotation, the translation still as given.
  M4 n = M4::identity();
  n(1, 1) = nan_v<T>();
  n(0, 3) = 5;
  const Transform<T> tn = Transform<T>::from_matrix(n);
  CHECK(all_nan(tn.rotation()));
  CHECK(tn.translation() == Vector3<T>{5, 0, 0});
}

// ---------------------------------------------------------------------------------------
// squad_spline.

TEMPLATE_TEST_CASE("B74: squad_spline with no keys is 1; u outside [0, n - 1] or NaN is clamped",
                   "[bad_input][B74]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  CHECK(hamilton::squad_spline(std::span<const U>{}, T(0.5)) == U::identity());
  // The sheets: keys[0] . keys[1] < 0, so the path takes -keys[1] = Rz(90); then
  // Rz(90) . keys[2] = -1.4 cos 45 < 0, so it arrives at -keys[2] = (0.6, 0, 0, 0.8), although
  // keys[1] . keys[2] > 0 (a sign taken pairwise, not along the chain, would be wrong).
  const U keys[] = {some_rotation<T>(), -rz90<T>(), U::unchecked({T(-0.6), 0, 0, T(-0.8)})};
  CHECK(hamilton::squad_spline<T>(keys, T(-3)) == keys[0]);
  CHECK(hamilton::squad_spline<T>(keys, -inf_v<T>()) == keys[0]);
  CHECK(hamilton::squad_spline<T>(keys, T(0)) == keys[0]);
  CHECK(hamilton::squad_spline<T>(keys, nan_v<T>()) == keys[0]);  // !(u > 0)
  // From u = n - 1 on: the last key, on the sheet the path arrives on, and next to the
  // path just before the end.
  const U last = hamilton::squad_spline<T>(keys, T(7));
  CHECK(last == -keys[2]);
  CHECK(hamilton::squad_spline<T>(keys, T(2)) == last);
  CHECK(hamilton::squad_spline<T>(keys, inf_v<T>()) == last);
  const U before = hamilton::squad_spline<T>(keys, T(2) - T(1) / T(64));
  INFO("the path at u = 2 - 1/64: " << before);
  CHECK(hamilton::dot(before, last) > T(0.99));
  const U one[] = {rz90<T>()};
  CHECK(hamilton::squad_spline<T>(one, T(0.5)) == one[0]);
}

// ---------------------------------------------------------------------------------------
// Documented preconditions (HAMILTON_ASSERT, counted here instead of aborting).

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
  CHECK(assert_last == "Matrix3 index out of range");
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
  CHECK(assert_last == "Matrix2 index out of range");
  CHECK(got == 2);
  Matrix4<double> m4 = Matrix4<double>::identity();
  CHECK(failures_of([&] { got = m4(4, 0); }) == 1);
  CHECK(assert_last == "Matrix4 index out of range");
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
