// hamilton/interpolation.hpp: slerp, slerp_long, nlerp, angular_distance, squad and
// random rotations, against long-double closed forms, the pow form (b a^-1)^t a and a
// statistical test of uniformity; and the degenerate input (rows of
// docs/degenerate-input.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Eigenvalues>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using test::rotation_diff;

namespace {

using test::pi_l;

// slerp in long double from the textbook formula on the given 4-vectors: cos(t th) a^ +
// sin(t th) p^, th the angle between a and b (from atan2) and p^ the unit direction of
// the part of b orthogonal to a. The inputs are used exactly as given (exact in long
// double): near b == -a the arc is fixed by a + b, which must not be perturbed.
template <class T>
test::RefQuat ref_slerp(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b, long double t,
                        bool shorter) {
  long double av[4] = {a.w(), a.x(), a.y(), a.z()};
  long double bv[4] = {b.w(), b.x(), b.y(), b.z()};
  long double dotab = 0, aa = 0;
  for (int i = 0; i < 4; ++i) {
    dotab += av[i] * bv[i];
    aa += av[i] * av[i];
  }
  if (shorter && dotab < 0) {
    for (long double& c : bv) c = -c;
    dotab = -dotab;
  }
  // The projection v - a (a.v) / (a.a) of v = a + b near b == -a, of v = b otherwise.
  long double v[4], perp[4], av_v = 0, n = 0;
  for (int i = 0; i < 4; ++i) {
    v[i] = dotab < 0 ? av[i] + bv[i] : bv[i];
    av_v += av[i] * v[i];
  }
  for (int i = 0; i < 4; ++i) {
    perp[i] = v[i] - av[i] * (av_v / aa);
    n += perp[i] * perp[i];
  }
  const long double s = std::sqrt(n), na = std::sqrt(aa);
  const long double th = std::atan2(s * na, dotab);
  const long double ca = std::cos(t * th) / na;
  const long double cb = s == 0 ? 0 : std::sin(t * th) / s;
  return {ca * av[0] + cb * perp[0], ca * av[1] + cb * perp[1], ca * av[2] + cb * perp[2],
          ca * av[3] + cb * perp[3]};
}

template <class T>
long double diff_ref(const UnitQuaternion<T>& q, const test::RefQuat& r) {
  return std::fmax(std::fmax(std::fabs(q.w() - r.w), std::fabs(q.x() - r.x)),
                   std::fmax(std::fabs(q.y() - r.y), std::fabs(q.z() - r.z)));
}

// | |q| - 1 | in ulps of T next to 1: eps/2 below 1, eps above.
template <class T>
long double norm_error_ulps(const UnitQuaternion<T>& q) {
  const long double n =
      std::sqrt(static_cast<long double>(q.w()) * q.w() + static_cast<long double>(q.x()) * q.x() +
                static_cast<long double>(q.y()) * q.y() + static_cast<long double>(q.z()) * q.z());
  const long double ulp = n < 1 ? test::eps<T> / 2 : test::eps<T>;
  return std::fabs(n - 1) / ulp;
}

// Kolmogorov-Smirnov distance of rotation angles from the distribution of uniform
// rotations, F(t) = (t - sin t) / pi on [0, pi].
template <class T>
double ks_distance_from_uniform_rotation_angles(std::vector<T> angles) {
  std::sort(angles.begin(), angles.end());
  const double n = static_cast<double>(angles.size());
  double d = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = static_cast<double>(angles[i]);
    const double f = (a - std::sin(a)) / 3.141592653589793;
    d = std::max({d, std::fabs(f - static_cast<double>(i) / n),
                  std::fabs(f - static_cast<double>(i + 1) / n)});
  }
  return d;
}

}  // namespace

TEMPLATE_TEST_CASE(
    "slerp is the long-double textbook formula and (b a^-1)^t a, over the whole angle range",
    "[interpolation]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(60);
  std::uniform_real_distribution<long double> tdist(0.0L, 1.0L);
  long double worst = 0, worst_norm = 0;
  for (int n = 0; n < 20000; ++n) {
    const auto a = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    // Angles between a and b spread over the whole range, not only the typical ones.
    const auto b =
        n % 2 ? test::random_unit_quaternion<UnitQuaternion<T>>(g)
              : a * UnitQuaternion<T>::from_axis_angle(
                        Vector3<T>{1, -2, 3}, static_cast<T>(std::pow(10.0L, -12.0L * tdist(g))));
    const long double t = tdist(g);
    const auto q = hamilton::slerp(a, b, static_cast<T>(t));
    const long double err = diff_ref(q, ref_slerp(a, b, static_cast<T>(t), true));
    worst = std::fmax(worst, err);
    worst_norm = std::fmax(worst_norm, norm_error_ulps(q));
    CHECK(err <= 4 * test::eps<T>);
    // Under -ffast-math the normalisations multiply by a reciprocal: measured up to 2.43.
    CHECK(norm_error_ulps(q) <= (test::ieee ? 2 : 3));
    // The seed's form with hamilton's pow: (b a^-1)^t a, b on a's side.
    const auto bb = hamilton::dot(a, b) < 0 ? -b : b;
    CHECK(rotation_diff(hamilton::pow(bb * a.inverse(), static_cast<T>(t)) * a, q) <=
          16 * test::eps<T>);
  }
  std::printf(
      "slerp %-11s worst component error vs long double: %.3Lf eps, worst |q| - 1: %.3Lf ulp\n",
      std::is_same_v<T, float>    ? "float"
      : std::is_same_v<T, double> ? "double"
                                  : "long double",
      worst / test::eps<T>, worst_norm);
}

TEMPLATE_TEST_CASE("slerp: ends exact, extrapolation on the same circle, q and -q, nearby inputs",
                   "[interpolation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(61);
  for (int n = 0; n < 2000; ++n) {
    const auto a = test::random_unit_quaternion<UnitQuaternion<T>>(g),
               b = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    CHECK(hamilton::slerp(a, b, T(0)) == a);
    CHECK(hamilton::slerp(a, b, T(1)) == b);
    for (const long double t : {-1.0L, -0.25L, 1.5L, 3.0L}) {
      CHECK(diff_ref(hamilton::slerp(a, b, static_cast<T>(t)),
                     ref_slerp(a, b, static_cast<T>(t), true)) <=
            8 * test::eps<T> * std::fabs(t) + 4 * test::eps<T>);
    }
    // a and -a are the same rotation: slerp stays there.
    for (const T t : {T(0.3), T(0.5), T(2)})
      CHECK(rotation_diff(hamilton::slerp(a, -a, t), a) <= 2 * test::eps<T>);
  }
  // Nearly equal inputs: unit to 2 ulp and at the right fraction of the (tiny) angle.
  for (const long double gap : {1e-6L, 1e-9L, 1e-12L, 1e-15L, 1e-20L}) {
    const U a = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const U b = a * U::from_axis_angle(Vector3<T>{0, 1, 0}, static_cast<T>(gap));
    for (const long double t : {0.1L, 0.5L, 0.9L}) {
      const U q = hamilton::slerp(a, b, static_cast<T>(t));
      INFO("gap " << static_cast<double>(gap) << " t " << static_cast<double>(t));
      CHECK(norm_error_ulps(q) <= 2);
      // The position along the arc is right to the resolution of the components (a few
      // eps absolute), whatever the gap: nothing divides by the vanishing sine.
      const long double moved = hamilton::angular_distance(a, q);
      CHECK(std::fabs(moved - t * hamilton::angular_distance(a, b)) <= 8 * test::eps<T>);
      CHECK(rotation_diff(q, a) <= gap + 4 * test::eps<T>);
    }
  }
  // From the identity (components near 0 and 1, the case where tiny differences survive
  // rounding in every type): relative accuracy of the position down to 1e-30 rad.
  for (const long double gap : {1e-6L, 1e-9L, 1e-12L, 1e-20L, 1e-30L}) {
    const U id{};
    const U b = U::from_axis_angle(Vector3<T>{1, 2, 2}, static_cast<T>(gap));
    for (const long double t : {0.1L, 0.5L, 0.9L}) {
      const U q = hamilton::slerp(id, b, static_cast<T>(t));
      INFO("from identity, gap " << static_cast<double>(gap) << " t " << static_cast<double>(t));
      CHECK(norm_error_ulps(q) <= 2);
      const long double want = t * static_cast<long double>(hamilton::angular_distance(id, b));
      CHECK(std::fabs(hamilton::angular_distance(id, q) - want) <= 8 * test::eps<T> * want);
    }
  }
  // Equal steps in t give equal angles: constant angular velocity.
  const U a = test::random_unit_quaternion<UnitQuaternion<T>>(g),
          b = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  const T step =
      hamilton::angular_distance(hamilton::slerp(a, b, T(0)), hamilton::slerp(a, b, T(1) / T(10)));
  for (int i = 1; i < 10; ++i) {
    const T ai = hamilton::angular_distance(hamilton::slerp(a, b, T(i) / T(10)),
                                            hamilton::slerp(a, b, T(i + 1) / T(10)));
    CHECK(std::fabs(ai - step) <= 32 * test::eps<T>);
  }
}

// Seeds in fuzz/corpus/interpolation/regression-*: a subnormal gap of 1.9e-42 between a
// and b (whose squares underflow to zero in float), and a finite t whose t theta overflows.
// Both give unit results; the first the interpolant of the chord to rounding.
TEMPLATE_TEST_CASE(
    "slerp of subnormal gaps and of t so large that t theta overflows is finite and unit",
    "[interpolation]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T tiny = std::numeric_limits<T>::denorm_min() * T(1000);
  const U a = U::unchecked(Quaternion<T>(0, 0, 1, 0));
  const U b = U::unchecked(Quaternion<T>(0, tiny, 1, 0));
  for (const T t : {T(0.009765625), T(0.5), T(0.999)}) {
    const U q = hamilton::slerp(a, b, t);
    INFO("t = " << t << ": " << q);
    CHECK(q.y() == T(1));
    CHECK(q.w() == T(0));
    CHECK(std::fabs(q.x() - t * tiny) <= tiny * T(1e-3) + std::numeric_limits<T>::denorm_min());
  }
  const U c = U::unchecked(Quaternion<T>(0, 0, 0, -1));
  const U d = U::unchecked(Quaternion<T>(0, 0, -1, 0));
  for (const T t : {-std::numeric_limits<T>::max() / T(1.3), std::numeric_limits<T>::max()}) {
    const U q = hamilton::slerp(c, d, t);
    INFO("t = " << t << ": " << q);
    const long double n = std::sqrt((long double)q.w() * q.w() + (long double)q.x() * q.x() +
                                    (long double)q.y() * q.y() + (long double)q.z() * q.z());
    CHECK(std::fabs(n - 1) <= 4 * test::eps<T>);
    // The motion stays on the great circle through c and d.
    CHECK(q.w() == T(0));
    CHECK(q.x() == T(0));
  }
}

TEMPLATE_TEST_CASE("slerp_long follows the arc given; nlerp the same path at uneven speed",
                   "[interpolation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(62);
  for (int n = 0; n < 5000; ++n) {
    const auto a = test::random_unit_quaternion<UnitQuaternion<T>>(g),
               b = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const T t = T(0.37);
    CHECK(diff_ref(hamilton::slerp_long(a, b, t), ref_slerp(a, b, t, false)) <= 8 * test::eps<T>);
    const U m = hamilton::nlerp(a, b, t);
    // normalized(): divisions, not slerp's Newton step; under -ffast-math, measured 3.13.
    CHECK(norm_error_ulps(m) <= (test::ieee ? 3 : 4));
    // nlerp lies on slerp's great circle: in the span of a and b'.
    const auto bb = hamilton::dot(a, b) < 0 ? -b : b;
    const Quaternion<T> c = m.quaternion() - a.quaternion() * hamilton::dot(m, a);
    const Quaternion<T> p = bb.quaternion() - a.quaternion() * hamilton::dot(bb, a);
    const T pn = p.norm();
    if (pn > T(1e-3))
      CHECK((c - p * (hamilton::dot(c, p) / (pn * pn))).norm() <= 16 * test::eps<T>);
    CHECK(hamilton::nlerp(a, b, T(0)) == a);
    CHECK(hamilton::nlerp(a, b, T(1)) == b);
  }
  // Nearly antipodal 4-vectors: slerp_long goes the long way at constant speed, with
  // nothing cancelling in the part of b orthogonal to a.
  for (const long double gap : {1e-4L, 1e-8L}) {
    const U a0 = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const U b0 = U::unchecked(
        -(a0 * U::from_axis_angle(Vector3<T>{0, 0, 1}, static_cast<T>(gap))).quaternion());
    const long double total = 2 * pi_l - gap;           // rotation angle swept by the long arc
    if (b0.quaternion() == -a0.quaternion()) continue;  // the gap rounded away (float, 1e-8)
    for (const long double t : {0.25L, 0.5L}) {
      const U q = hamilton::slerp_long(a0, b0, static_cast<T>(t));
      CHECK(diff_ref(q, ref_slerp(a0, b0, static_cast<T>(t), false)) <= 8 * test::eps<T>);
      const long double swept = t * total;  // as a rotation: angle of a0^-1 q, folded into [0, pi]
      const long double folded = swept > pi_l ? 2 * pi_l - swept : swept;
      CHECK(std::fabs(hamilton::angular_distance(a0, q) - folded) <= 32 * test::eps<T>);
    }
  }
  // Antipodal 4-vectors: the documented arc through a * i.
  const U a = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  const U h = hamilton::slerp_long(a, -a, T(0.5));
  CHECK(rotation_diff(h, U::unchecked(a.quaternion() * Quaternion<T>{0, 1, 0, 0})) <=
        4 * test::eps<T>);
  // The lag of nlerp for a half-turn: 0.142 rad of rotation angle near t = 0.24 (closed
  // form: t pi - 2 atan(t / (1 - t))).
  const U id{};
  const U half = U::from_wxyz(0, 1, 0, 0);
  const T t = T(0.2387);
  const long double lag = hamilton::angular_distance(id, hamilton::slerp(id, half, t)) -
                          hamilton::angular_distance(id, hamilton::nlerp(id, half, t));
  CHECK(std::fabs(lag - (t * pi_l - 2 * std::atan(t / (1 - t)))) <= 16 * test::eps<T>);
  CHECK(std::fabs(lag - 0.142L) <= 0.001L);
}

TEMPLATE_TEST_CASE("angular_distance is the rotation angle of a^-1 b, accurate from 1e-8 rad to pi",
                   "[interpolation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(63);
  for (int n = 0; n < 10000; ++n) {
    const auto a = test::random_unit_quaternion<UnitQuaternion<T>>(g),
               b = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    // Reference: 2 atan2(|v|, |w|) of a^-1 b, in long double from the components.
    const test::RefQuat ra{a.w(), -a.x(), -a.y(), -a.z()}, rb{b.w(), b.x(), b.y(), b.z()};
    const test::RefQuat r = test::ref_mul(ra, rb);
    const long double want =
        2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
    CHECK(std::fabs(hamilton::angular_distance(a, b) - want) <= 16 * test::eps<T>);
    CHECK(hamilton::angular_distance(a, b) == hamilton::angular_distance(a, -b));
  }
  for (const long double ang : {1e-8L, 1e-4L, 1.0L, pi_l - 1e-6L, pi_l}) {
    const U a = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const U b = a * U::from_axis_angle(Vector3<T>{2, -1, 1}, static_cast<T>(ang));
    INFO("angle " << static_cast<double>(ang));
    CHECK(std::fabs(hamilton::angular_distance(a, b) - ang) <=
          8 * test::eps<T> * std::fmax(ang, 1.0L));
    if (ang < 1e-3L)
      CHECK(std::fabs(hamilton::angular_distance(a, b) / ang - 1) <=
            1e-4L + 64 * test::eps<T> / ang);
  }
  for (const long double ang : {1e-8L, 1e-20L, 1e-35L}) {  // from the identity: relative accuracy
    const U b = U::from_axis_angle(Vector3<T>{0, 3, 4}, static_cast<T>(ang));
    CHECK(std::fabs(hamilton::angular_distance(U{}, b) / static_cast<T>(ang) - 1) <=
          4 * test::eps<T>);
  }
  CHECK(hamilton::angular_distance(U{}, U{}) == 0);
}

TEST_CASE("random rotations are uniform: the angle has density (1 - cos t) / pi",
          "[interpolation]") {
  // Kolmogorov-Smirnov against F(t) = (t - sin t) / pi with N = 100000 draws from a fixed
  // seed; the 1% critical value of D is 1.628 / sqrt(N) = 0.00515.
  std::mt19937_64 g(test::seed());
  constexpr int n = 100000;
  std::vector<double> angles;
  angles.reserve(n);
  double mean[4] = {};
  for (int i = 0; i < n; ++i) {
    const auto q = UnitQuaternion<double>::random(g);
    angles.push_back(q.angle());
    for (int k = 0; k < 4; ++k) mean[k] += q.data()[k] / n;
    CHECK(std::fabs(q.quaternion().norm() - 1) <= 2 * test::eps<double>);
  }
  const double d = ks_distance_from_uniform_rotation_angles(angles);
  std::printf(
      "random rotations: KS distance of the angle distribution %.5f (1%% critical 0.00515)\n", d);
  CHECK(d < 1.628 / std::sqrt(static_cast<double>(n)));
  // Components have mean 0 (standard error 1 / (2 sqrt(N)) = 0.0016; 5 sigma).
  for (const double m : mean) CHECK(std::fabs(m) < 0.008);
  // Reproducible: the same seed gives the same rotations.
  std::mt19937_64 g1(7), g2(7);
  for (int i = 0; i < 100; ++i)
    CHECK(UnitQuaternion<double>::random(g1) == UnitQuaternion<double>::random(g2));
  // float, and a generator with an odd range (minstd_rand: [1, 2^31 - 2]), pass the same
  // Kolmogorov-Smirnov test.
  std::minstd_rand small(test::seed() % 2147483647u);
  std::vector<float> fa;
  for (int i = 0; i < n; ++i) fa.push_back(UnitQuaternion<float>::random(small).angle());
  const double df = ks_distance_from_uniform_rotation_angles(fa);
  std::printf("random rotations (float, minstd_rand): KS distance %.5f\n", df);
  CHECK(df < 1.628 / std::sqrt(static_cast<double>(n)));
}

TEMPLATE_TEST_CASE("squad passes through the keys with continuous angular velocity",
                   "[interpolation]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(65);
  std::vector<U> keys;
  for (int i = 0; i < 6; ++i) {
    U k = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    if (i > 0)
      k = keys.back() * from_rotation_vector<T>(Vector3<T>{T(0.4) * T(i % 3), T(-0.3), T(0.5)});
    if (i % 2) k = -k;  // the spline takes the shorter way regardless
    keys.push_back(k);
  }
  const std::span<const U> ks(keys);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    CHECK(rotation_diff(hamilton::squad_spline(ks, static_cast<T>(i)), keys[i]) <=
          8 * test::eps<T>);
  }
  // Angular velocity by central differences on each side of each inner key: the one-sided
  // estimates agree to O(h) (a kink would show as an O(1) jump).
  const T h = std::is_same_v<T, float> ? T(1e-3) : T(1e-5);
  auto omega = [&](T u) {
    const U q1 = hamilton::squad_spline(ks, u - h / 2), q2 = hamilton::squad_spline(ks, u + h / 2);
    const U d = q2 * q1.inverse();
    return to_rotation_vector(dot(q1, q2) < 0 ? -d : d) / h;
  };
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const Vector3<T> before = omega(static_cast<T>(i) - h), after = omega(static_cast<T>(i) + h);
    INFO("key " << i << ": omega before " << before << " after " << after);
    CHECK((before - after).norm() <=
          T(50) * h * std::fmax(T(1), before.norm()) + (std::is_same_v<T, float> ? T(0.02) : T(0)));
  }
  CHECK(hamilton::squad_spline(std::span<const U>{}, T(1)) == U::identity());
  CHECK(hamilton::squad_spline(ks, T(-1)) == keys[0]);
}

// slerp at compile time against run time. For float and double with 0 < t < 1 slerp is
// pure arithmetic (the polynomial kernel: multiplications and additions only; at run time in
// SIMD registers, in the same order), so without fused multiply-adds (this target:
// -ffp-contract=off) the two agree bit for bit. Elsewhere (t outside [0, 1], slerp_long, long
// double) constant evaluation uses math.hpp's own atan2, sin and cos, and run time std::'s, each
// within 1 ulp of the exact value: theta may differ by 2 ulp <= 4 eps (theta <= pi), the phase t
// theta by 4 |t| eps, and cos and sin by 1 ulp each, so the components by at most 4 (1 + |t|) eps.
namespace {
template <class T>
struct CompileTimeSlerp {
  using U = UnitQuaternion<T>;
  static constexpr std::array<T, 9> inside = {T(0.3),   T(0.5),    T(1e-3),
                                              T(0.999), T(0.0625), T(0.7),
                                              T(1e-30), T(0.25),   T(1) - test::eps<T> / 2};
  static constexpr std::array<T, 6> outside = {T(1.7), T(-0.4), T(2.5), T(-3), T(10), T(1e4)};
  static constexpr std::size_t pairs = 6;
  // The pairs: general, b on the other sheet (a.b < 0), 1e-3 apart, 1e-6 apart, nearly
  // opposite 4-vectors (the same rotation nearly), 90 degrees about z from the identity.
  static constexpr std::array<U, pairs> as = {
      U::from_wxyz(T(0.3), T(-0.5), T(0.7), T(0.2)),  U::from_wxyz(T(0.3), T(-0.5), T(0.7), T(0.2)),
      U::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.3)),  U::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.3)),
      U::from_wxyz(T(-0.6), T(0.1), T(0.4), T(-0.2)), U::identity()};
  static constexpr std::array<U, pairs> bs = {U::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.3)),
                                              U::from_wxyz(T(-0.6), T(0.1), T(0.4), T(-0.2)),
                                              U::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.301)),
                                              U::from_wxyz(T(0.1), T(0.9), T(-0.2), T(0.300001)),
                                              U::from_wxyz(T(0.6), T(-0.1), T(-0.4), T(0.21)),
                                              U::from_wxyz(1, 0, 0, 1)};
  // One pair's results. Each pair is its own constant expression (compile_time_pair),
  // which keeps each evaluation within Clang's step limit.
  struct Results {
    std::array<U, inside.size()> slerp_inside;
    std::array<U, outside.size()> slerp_outside, long_outside;
  };
  static constexpr Results compute(std::size_t p) {
    Results r{};
    for (std::size_t i = 0; i < inside.size(); ++i) {
      r.slerp_inside[i] = hamilton::slerp(as[p], bs[p], inside[i]);
    }
    for (std::size_t i = 0; i < outside.size(); ++i) {
      r.slerp_outside[i] = hamilton::slerp(as[p], bs[p], outside[i]);
      r.long_outside[i] = hamilton::slerp_long(as[p], bs[p], outside[i]);
    }
    return r;
  }
};
template <class T, std::size_t P>
constexpr typename CompileTimeSlerp<T>::Results compile_time_pair = CompileTimeSlerp<T>::compute(P);
template <class T>
std::array<typename CompileTimeSlerp<T>::Results, CompileTimeSlerp<T>::pairs> compile_time_pairs() {
  return {compile_time_pair<T, 0>, compile_time_pair<T, 1>, compile_time_pair<T, 2>,
          compile_time_pair<T, 3>, compile_time_pair<T, 4>, compile_time_pair<T, 5>};
}

template <class T>
long double max_component_diff(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  long double d = 0;
  for (int i = 0; i < 4; ++i) {
    d = std::fmax(d, std::fabs(static_cast<long double>(a.data()[i]) - b.data()[i]));
  }
  return d;
}
}  // namespace

TEMPLATE_TEST_CASE("slerp for 0 < t < 1 is the same at compile time as at run time, bit for bit",
                   "[interpolation]", float, double, long double) {
  using T = TestType;
  using C = CompileTimeSlerp<T>;
  static_assert(C::pairs == 6);
  const auto compile_time = compile_time_pairs<T>();
  for (std::size_t p = 0; p < C::pairs; ++p) {
    const typename C::Results run_time = C::compute(p);
    for (std::size_t i = 0; i < C::inside.size(); ++i) {
      const auto& ct = compile_time[p].slerp_inside[i];
      const auto& rt = run_time.slerp_inside[i];
      INFO("pair " << p << ", t = " << C::inside[i] << ": compile time " << ct << ", run time "
                   << rt);
      // Long double has no polynomial kernel (trigonometry), and under -ffast-math the
      // compiler reorders the run-time arithmetic: within the accuracy bound, not bit for bit.
      if (std::is_same_v<T, long double> || !test::ieee) {
        CHECK(max_component_diff(ct, rt) <= 4 * (1 + C::inside[i]) * test::eps<T>);
      } else {
        CHECK(std::memcmp(&ct, &rt, sizeof ct) == 0);
      }
    }
    for (std::size_t i = 0; i < C::outside.size(); ++i) {
      const long double bound = 4 * (1 + std::fabs(C::outside[i])) * test::eps<T>;
      const auto& ct = compile_time[p];
      INFO("pair " << p << ", t = " << C::outside[i] << ": slerp " << ct.slerp_outside[i] << " / "
                   << run_time.slerp_outside[i] << ", slerp_long " << ct.long_outside[i] << " / "
                   << run_time.long_outside[i]);
      CHECK(max_component_diff(ct.slerp_outside[i], run_time.slerp_outside[i]) <= bound);
      CHECK(max_component_diff(ct.long_outside[i], run_time.long_outside[i]) <= bound);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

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
// squad_spline_angular_rate and make_continuous.

TEMPLATE_TEST_CASE("squad_spline_angular_rate is the derivative of squad_spline",
                   "[interpolation][squad]", double, long double) {
  using T = TestType;
  auto g = test::rng(91);
  std::vector<UnitQuaternion<T>> keys{test::random_unit_quaternion<UnitQuaternion<T>>(g)};
  std::uniform_real_distribution<double> ang(0.3, 1.5);
  for (int i = 0; i < 6; ++i) {
    const auto axis = test::random_unit_vector<Vector3<T>>(g);
    const UnitQuaternion<T> next =
        keys.back() * UnitQuaternion<T>::from_axis_angle(axis, T(ang(g)));
    keys.push_back(i % 2 ? next : -next);
  }
  const std::span<const UnitQuaternion<T>> k(keys);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  long double worst = 0, jump = 0;
  for (int i = 0; i < 300; ++i) {
    const T x = T(u(g));
    const T h = T(1e-5);
    const auto q0 = hamilton::squad_spline(k, x);
    const auto lg = [&](const UnitQuaternion<T>& q) {
      return hamilton::so3::log(q0.inverse() * q);
    };
    const Vector3<T> num =
        (lg(hamilton::squad_spline(k, x + h)) - lg(hamilton::squad_spline(k, x - h))) / (2 * h);
    worst = std::fmax(worst, (num - hamilton::squad_spline_angular_rate(k, x)).norm());
  }
  // Continuous at the interior keys (squad is C^1).
  for (int i = 1; i < 6; ++i) {
    const T at = T(i);
    const Vector3<T> before = hamilton::squad_spline_angular_rate(k, std::nextafter(at, T(0)));
    jump = std::fmax(jump, (before - hamilton::squad_spline_angular_rate(k, at)).norm());
  }
  std::printf(
      "squad_spline_angular_rate, sizeof %zu: vs central differences %.2Lg, jump at keys %.2Lg\n",
      sizeof(T), worst, jump);
  CHECK(worst <= 1e-8);
  CHECK(jump <= 1e-12);
}

TEMPLATE_TEST_CASE("make_continuous flips signs so consecutive dot products are >= 0",
                   "[interpolation]", float, double) {
  using T = TestType;
  auto g = test::rng(92);
  std::vector<UnitQuaternion<T>> qs, orig;
  for (int i = 0; i < 200; ++i) {
    qs.push_back(test::random_unit_quaternion<UnitQuaternion<T>>(g));
  }
  orig = qs;
  const std::size_t flips = hamilton::make_continuous(std::span<UnitQuaternion<T>>(qs));
  std::size_t negated = 0;  // positions now holding -orig[i]
  for (std::size_t i = 0; i < qs.size(); ++i) negated += qs[i] == -orig[i] ? 1 : 0;
  CHECK(flips == negated);
  CHECK(flips > 50);  // about half of random neighbours have a negative dot product
  CHECK(qs[0] == orig[0]);
  for (std::size_t i = 1; i < qs.size(); ++i) {
    CHECK(hamilton::dot(qs[i - 1], qs[i]) >= 0);
    CHECK((qs[i] == orig[i] || qs[i] == -orig[i]));
  }
}

using namespace bad_input;

TEMPLATE_TEST_CASE("B101: make_continuous of nothing, one quaternion, and NaN", "[bad_input][B101]",
                   float, double) {
  using T = TestType;
  std::vector<UnitQuaternion<T>> empty;
  CHECK(hamilton::make_continuous(std::span<UnitQuaternion<T>>(empty)) == 0);
  const auto r = some_rotation<T>();
  std::vector<UnitQuaternion<T>> qs{r, UnitQuaternion<T>::unchecked({nan_v<T>(), 0, 0, 0}), -r, -r};
  CHECK(hamilton::make_continuous(std::span<UnitQuaternion<T>>(qs)) == 0);
  CHECK(qs[2] == -r);  // compared with the NaN before it: not flipped
  std::vector<UnitQuaternion<T>> two{r, -r};
  CHECK(hamilton::make_continuous(std::span<UnitQuaternion<T>>(two)) == 1);
  CHECK(two[1] == r);
}

TEMPLATE_TEST_CASE("B102: squad_spline_angular_rate outside the keys, with few keys, NaN",
                   "[bad_input][B102]", float, double) {
  using T = TestType;
  const UnitQuaternion<T> keys[] = {UnitQuaternion<T>{}, some_rotation<T>(),
                                    UnitQuaternion<T>::from_axis_angle({0, 1, 0}, T(0.5))};
  const std::span<const UnitQuaternion<T>> k(keys);
  CHECK(hamilton::squad_spline_angular_rate(k, T(-0.5)) == Vector3<T>{});
  CHECK(hamilton::squad_spline_angular_rate(k, T(2.5)) == Vector3<T>{});
  CHECK(hamilton::squad_spline_angular_rate(k.first(1), T(0.5)) == Vector3<T>{});
  CHECK(hamilton::squad_spline_angular_rate(k.first(0), T(0.5)) == Vector3<T>{});
  CHECK(all_nan(hamilton::squad_spline_angular_rate(k, nan_v<T>())));
  // Two keys: squad with the keys as their own control points is slerp, at the constant
  // rate of the rotation vector between them.
  const Vector3<T> r = hamilton::squad_spline_angular_rate(k.first(2), T(0.3));
  CHECK((r - hamilton::to_rotation_vector(keys[0].inverse() * keys[1])).norm() <=
        16 * test::eps<T>);
}

// Containers (docs/reference.md, "Containers"): make_continuous flips Eigen quaternions in
// a std::vector, std::array or std::span, and the columns of a 4 x N matrix, where they
// are, exactly as the span form flips the same values.
TEMPLATE_TEST_CASE("make_continuous of Eigen containers equals the span form",
                   "[interpolation][containers]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using EQ = Eigen::Quaternion<T>;
  auto g = test::rng(93);
  constexpr std::size_t n = 64;
  std::vector<U> qs(n);
  for (auto& q : qs) q = test::random_unit_quaternion<U>(g);
  std::vector<EQ> eq(n);
  std::array<EQ, n> aq{};
  Eigen::Matrix<T, 4, Eigen::Dynamic> mq(4, Eigen::Index{n});
  for (std::size_t i = 0; i < n; ++i) {
    eq[i] = aq[i] = qs[i].to_eigen();
    mq.col(Eigen::Index(i)) = eq[i].coeffs();
  }
  std::vector<U> want = qs;
  const std::size_t flips = hamilton::make_continuous(std::span<U>(want));
  CHECK(flips > 10);  // random neighbours: about half have a negative dot product
  const auto matches = [&](const auto& coeffs_of) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i)
      bad += std::memcmp(coeffs_of(i), want[i].data(), 4 * sizeof(T)) != 0;
    return bad;
  };
  CHECK(hamilton::make_continuous(eq) == flips);
  CHECK(matches([&](std::size_t i) { return eq[i].coeffs().data(); }) == 0);
  CHECK(hamilton::make_continuous(aq) == flips);
  CHECK(matches([&](std::size_t i) { return aq[i].coeffs().data(); }) == 0);
  CHECK(hamilton::make_continuous(mq) == flips);
  CHECK(matches([&](std::size_t i) { return mq.data() + 4 * i; }) == 0);
  std::vector<EQ> viaspan(qs.size());
  for (std::size_t i = 0; i < n; ++i) viaspan[i] = qs[i].to_eigen();
  CHECK(hamilton::make_continuous(std::span<EQ>(viaspan)) == flips);
  CHECK(matches([&](std::size_t i) { return viaspan[i].coeffs().data(); }) == 0);
  std::vector<U> hv = qs;  // hamilton values, no span written out
  CHECK(hamilton::make_continuous(hv) == flips);
  CHECK(hv == want);
}
