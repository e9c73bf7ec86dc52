// hamilton/rotation_spline.hpp: RotationSpline against SciPy 1.10 (tests/data/: its default
// solve, and its own method run to the fixed point), its knots, the continuity of rate and
// acceleration at the knots, the rate and acceleration against long-double central
// differences of the values, and the degenerate input (rows of docs/degenerate-input.md).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <type_traits>
#include <vector>

#include <hamilton/rotation_spline.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::RotationSpline;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

namespace {
using L = long double;

struct SplineCase {
  int n;
  double t[8];
  double q[8][4];
  int m;
  double te[24];
  double value[24][4];
  double rate[24][3];
  double accel[24][3];
};
const SplineCase scipy_default[] = {
#include "data/scipy_spline_cases.inc"
};
const SplineCase scipy_converged[] = {
#include "data/scipy_spline_converged_cases.inc"
};

template <class T>
RotationSpline<T> make(const SplineCase& c) {
  std::vector<T> t;
  std::vector<UnitQuaternion<T>> q;
  for (int i = 0; i < c.n; ++i) {
    t.push_back(T(c.t[i]));
    q.push_back(
        UnitQuaternion<T>::from_wxyz(T(c.q[i][0]), T(c.q[i][1]), T(c.q[i][2]), T(c.q[i][3])));
  }
  return RotationSpline<T>(t, q);
}

struct Gaps {
  L value = 0, rate = 0, accel = 0;
};
template <class T>
Gaps compare(const SplineCase& c) {
  const RotationSpline<T> s = make<T>(c);
  Gaps g;
  for (int j = 0; j < c.m; ++j) {
    const T t = T(c.te[j]);
    const auto ref = UnitQuaternion<T>::from_wxyz(T(c.value[j][0]), T(c.value[j][1]),
                                                  T(c.value[j][2]), T(c.value[j][3]));
    g.value = std::fmax(g.value, so3::log(ref.inverse() * s(t)).norm());
    const Vector3<T> r = s.angular_rate(t), a = s.angular_acceleration(t);
    for (std::size_t k = 0; k < 3; ++k) {
      g.rate = std::fmax(g.rate, std::fabs(r[k] - c.rate[j][k]));
      g.accel = std::fmax(g.accel, std::fabs(a[k] - c.accel[j][k]));
    }
  }
  return g;
}

template <class T>
std::vector<Vector3<T>> random_steps(std::mt19937_64& g, std::size_t n, T max_step) {
  std::uniform_real_distribution<double> len(0.2, 1.0);
  std::vector<Vector3<T>> v;
  for (std::size_t i = 0; i < n; ++i)
    v.push_back(test::random_unit_vector<Vector3<T>>(g) * (max_step * T(len(g))));
  return v;
}
}  // namespace

TEST_CASE("RotationSpline agrees with SciPy 1.10, to its solver's tolerance",
          "[rotation_spline][scipy]") {
  Gaps worst_small, worst_large;
  for (const auto& c : scipy_default) {
    const Gaps g = compare<double>(c);
    // The fifth case has steps of 1 to 2 rad per knot, where SciPy's 10 iterations stop short.
    Gaps& w = &c == &scipy_default[4] ? worst_large : worst_small;
    w.value = std::fmax(w.value, g.value);
    w.rate = std::fmax(w.rate, g.rate);
    w.accel = std::fmax(w.accel, g.accel);
  }
  std::printf(
      "RotationSpline vs SciPy 1.10 (default solve): value %.2Lg rad, rate %.2Lg, acceleration "
      "%.2Lg; "
      "large steps: %.2Lg, %.2Lg, %.2Lg\n",
      worst_small.value, worst_small.rate, worst_small.accel, worst_large.value, worst_large.rate,
      worst_large.accel);
  CHECK(worst_small.value <= 1e-9);
  CHECK(worst_small.rate <= 1e-9);
  CHECK(worst_small.accel <= 1e-8);
  // SciPy's own error there: its converged values differ from its default by as much.
  CHECK(worst_large.value <= 5e-9);
  CHECK(worst_large.rate <= 2e-8);
  CHECK(worst_large.accel <= 1e-7);
}

TEMPLATE_TEST_CASE("RotationSpline agrees with SciPy's method solved to its fixed point",
                   "[rotation_spline][scipy]", float, double, long double) {
  using T = TestType;
  Gaps worst;
  for (const auto& c : scipy_converged) {
    const Gaps g = compare<T>(c);
    worst.value = std::fmax(worst.value, g.value);
    worst.rate = std::fmax(worst.rate, g.rate);
    worst.accel = std::fmax(worst.accel, g.accel);
  }
  std::printf(
      "RotationSpline vs SciPy converged, sizeof %zu: value %.2Lg rad, rate %.2Lg, acceleration "
      "%.2Lg\n",
      sizeof(T), worst.value, worst.rate, worst.accel);
  // The data are double; float's own rounding is the limit there (the knot solve and the
  // rate scale about 1 rad/s, the accelerations up to about 5).
  const L e = std::fmax(L(test::eps<T>), L(test::eps<double>));
  CHECK(worst.value <= 16 * e);
  CHECK(worst.rate <= 32 * e);
  CHECK(worst.accel <= 256 * e);
}

TEMPLATE_TEST_CASE("RotationSpline passes through its knots with continuous rate and acceleration",
                   "[rotation_spline]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(81);
  std::uniform_real_distribution<double> step(0.2, 2.0);
  L worst_knot = 0, worst_rate = 0, worst_acc = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 8);
    std::vector<T> t{T(step(g)) - T(1)};
    std::vector<UnitQuaternion<T>> q{test::random_unit_quaternion<UnitQuaternion<T>>(g)};
    for (const auto& v : random_steps<T>(g, n - 1, T(1.2))) {
      t.push_back(t.back() + T(step(g)));
      const UnitQuaternion<T> next = q.back() * so3::exp(v);
      q.push_back(trial % 2 ? next : -next);  // signs need not match
    }
    const RotationSpline<T> s(t, q);
    REQUIRE(s.valid());
    for (std::size_t i = 0; i < n; ++i)
      worst_knot = std::fmax(worst_knot, test::rotation_diff(s(t[i]), q[i]));
    // At each interior knot the segment before, at its end, meets the segment after.
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const T before = std::nextafter(t[i], t[i - 1]);
      const Vector3<T> r0 = s.angular_rate(before), r1 = s.angular_rate(t[i]);
      const Vector3<T> a0 = s.angular_acceleration(before), a1 = s.angular_acceleration(t[i]);
      worst_rate = std::fmax(worst_rate, (r0 - r1).norm() / (1 + r1.norm()));
      worst_acc = std::fmax(worst_acc, (a0 - a1).norm() / (1 + a1.norm()));
    }
  }
  std::printf(
      "RotationSpline, sizeof %zu: knots %.2Lg eps, rate jump %.2Lg eps, acceleration jump %.2Lg "
      "eps\n",
      sizeof(T), worst_knot / e, worst_rate / e, worst_acc / e);
  CHECK(worst_knot <= 16 * e);
  CHECK(worst_rate <= 64 * e);
  CHECK(worst_acc <= 1024 * e);
}

TEMPLATE_TEST_CASE("RotationSpline's rate and acceleration are the derivatives of its values",
                   "[rotation_spline]", double, long double) {
  using T = TestType;
  auto g = test::rng(82);
  std::vector<T> t{0};
  std::vector<UnitQuaternion<T>> q{test::random_unit_quaternion<UnitQuaternion<T>>(g)};
  for (const auto& v : random_steps<T>(g, 6, T(1.5))) {
    t.push_back(t.back() + T(0.5) + T(t.size() % 3) * T(0.4));
    q.push_back(q.back() * so3::exp(v));
  }
  const RotationSpline<T> s(t, q);
  std::uniform_real_distribution<double> u(0.0, static_cast<double>(t.back()));
  L worst_rate = 0, worst_acc = 0;
  for (int i = 0; i < 200; ++i) {
    const T x = T(u(g));
    const T h = T(1e-4);
    // Central differences of the body rate R^T dR/dt, from the values.
    const auto r0 = s(x);
    const Vector3<T> num_rate =
        (so3::log(r0.inverse() * s(x + h)) - so3::log(r0.inverse() * s(x - h))) / (2 * h);
    worst_rate = std::fmax(worst_rate, (num_rate - s.angular_rate(x)).norm());
    const Vector3<T> num_acc = (s.angular_rate(x + h) - s.angular_rate(x - h)) / (2 * h);
    worst_acc = std::fmax(worst_acc, (num_acc - s.angular_acceleration(x)).norm());
  }
  std::printf(
      "RotationSpline, sizeof %zu: rate vs differences %.2Lg, acceleration %.2Lg (h = 1e-4)\n",
      sizeof(T), worst_rate, worst_acc);
  CHECK(worst_rate <= 1e-6);  // O(h^2) with third derivatives of order 10
  CHECK(worst_acc <= 1e-6);
}

using namespace bad_input;

TEMPLATE_TEST_CASE("B103: RotationSpline with no rotation, one rotation, and NaN",
                   "[bad_input][B103]", float, double) {
  using T = TestType;
  const RotationSpline<T> none;
  CHECK(none(T(1)) == UnitQuaternion<T>{});
  CHECK(none.angular_rate(T(1)) == Vector3<T>{});
  CHECK(none.angular_acceleration(T(1)) == Vector3<T>{});
  const T t1[] = {2};
  const UnitQuaternion<T> q1[] = {some_rotation<T>()};
  const RotationSpline<T> one(t1, q1);
  CHECK(one(T(-5)) == q1[0]);
  CHECK(one(T(7)) == q1[0]);
  CHECK(one.angular_rate(T(3)) == Vector3<T>{});
  CHECK(one.angular_acceleration(T(3)) == Vector3<T>{});
  CHECK(all_nan(one(nan_v<T>())));
  CHECK(all_nan(one.angular_rate(nan_v<T>())));
  // A NaN rotation: NaN on the segments its solve reaches (here all).
  const T t3[] = {0, 1, 2};
  const UnitQuaternion<T> q3[] = {
      UnitQuaternion<T>{}, UnitQuaternion<T>::unchecked({nan_v<T>(), 0, 0, 0}), some_rotation<T>()};
  const RotationSpline<T> bad(t3, q3);
  CHECK(all_nan(bad.angular_rate(T(0.5))));
}

TEMPLATE_TEST_CASE("B104: RotationSpline outside its knots extrapolates the end segments",
                   "[bad_input][B104]", float, double) {
  using T = TestType;
  // Two keys: one segment at constant rate, so the extrapolation continues that rotation.
  const T t[] = {1, 3};
  const UnitQuaternion<T> q[] = {UnitQuaternion<T>{},
                                 UnitQuaternion<T>::from_axis_angle({0, 0, 1}, T(1))};
  const RotationSpline<T> s(t, q);
  const T e = test::eps<T>;
  CHECK(rotation_diff(s(T(5)), UnitQuaternion<T>::from_axis_angle({0, 0, 1}, T(2))) <= 4 * e);
  CHECK(rotation_diff(s(T(0)), UnitQuaternion<T>::from_axis_angle({0, 0, 1}, T(-0.5))) <= 4 * e);
  CHECK((s.angular_rate(T(-3)) - Vector3<T>{0, 0, T(0.5)}).norm() <= 4 * e);
  CHECK(s.angular_acceleration(T(9)).norm() <= 4 * e);
}

// Containers (docs/reference.md, "Containers"): a spline through Eigen quaternions (a
// std::vector, std::array or 4 x N matrix of them; the scalar deduced) is the spline
// through the same values as hamilton quaternions, bit for bit.
TEMPLATE_TEST_CASE("RotationSpline from Eigen containers equals the span form, bit for bit",
                   "[rotation_spline][containers][ieee]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using EQ = Eigen::Quaternion<T>;
  auto g = test::rng(310);
  constexpr std::size_t n = 6;
  std::vector<U> qs(n);
  std::vector<T> times(n);
  std::vector<EQ> eq(n);
  std::array<EQ, n> aq{};
  Eigen::Matrix<T, 4, Eigen::Dynamic> mq(4, Eigen::Index{n});
  for (std::size_t i = 0; i < n; ++i) {
    qs[i] = test::random_unit_quaternion<U>(g);
    times[i] = T(0.5) * T(i) + T(0.1) * T(i * i);
    eq[i] = aq[i] = qs[i].to_eigen();
    mq.col(Eigen::Index(i)) = eq[i].coeffs();
  }
  const RotationSpline<T> want(times, std::span<const U>(qs));
  const RotationSpline from_vector(times, eq);  // RotationSpline<T> deduced
  static_assert(std::is_same_v<decltype(from_vector), const RotationSpline<T>>);
  const RotationSpline<T> from_array(times, aq);
  const RotationSpline<T> from_matrix(times, mq);
  const RotationSpline<T> from_hamilton(times, qs);
  CHECK(want.iterations() > 0);
  for (const RotationSpline<T>* s : {&from_vector, &from_array, &from_matrix, &from_hamilton}) {
    REQUIRE(s->valid());
    CHECK(s->iterations() == want.iterations());
    for (int k = -2; k <= 40; ++k) {
      const T t = T(k) * T(0.1);
      const U a = (*s)(t), b = want(t);
      const Vector3<T> ra = s->angular_rate(t), rb = want.angular_rate(t);
      const Vector3<T> aa = s->angular_acceleration(t), ab = want.angular_acceleration(t);
      CHECK(std::memcmp(a.data(), b.data(), 4 * sizeof(T)) == 0);
      CHECK(std::memcmp(ra.data(), rb.data(), 3 * sizeof(T)) == 0);
      CHECK(std::memcmp(aa.data(), ab.data(), 3 * sizeof(T)) == 0);
    }
  }
  // Through the knots, as the span form is (independent of the comparison above).
  CHECK(test::rotation_diff(from_vector(times[2]), qs[2]) <= 64 * test::eps<T>);
}
