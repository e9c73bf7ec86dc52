// slerp, slerp_long, nlerp, angular_distance, average, squad and random rotations,
// against long-double closed forms, the pow form (b a^-1)^t a, Eigen's eigensolver and a
// statistical test of uniformity.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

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
    CHECK(norm_error_ulps(q) <= 2);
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
// and b (where 1/(d e) would overflow in float), and a finite t whose t theta overflows.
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
    CHECK(norm_error_ulps(m) <= 3);  // normalized(): divisions, not slerp's Newton step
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

TEMPLATE_TEST_CASE("average is Markley's eigenvector and ignores signs", "[interpolation]", float,
                   double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(64);
  std::uniform_real_distribution<T> wdist(T(0.1), T(2));
  for (int n = 0; n < 300; ++n) {
    const U centre = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    std::vector<U> qs;
    std::vector<T> ws;
    const int count = 2 + n % 30;
    for (int i = 0; i < count; ++i) {
      U q = centre *
            from_rotation_vector<T>(Vector3<T>{wdist(g) - 1, wdist(g) - 1, wdist(g) - 1} * T(0.5));
      if (i % 3 == 0) q = -q;  // signs must not matter
      qs.push_back(q);
      ws.push_back(wdist(g));
    }
    const U avg = hamilton::average<T>(qs, ws);
    // Reference: Eigen's self-adjoint eigensolver on M = sum w q q^T, in long double.
    Eigen::Matrix<long double, 4, 4> m = Eigen::Matrix<long double, 4, 4>::Zero();
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const Eigen::Matrix<long double, 4, 1> v(qs[i].w(), qs[i].x(), qs[i].y(), qs[i].z());
      m += static_cast<long double>(ws[i]) * v * v.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<long double, 4, 4>> es(m);
    const Eigen::Matrix<long double, 4, 1> top = es.eigenvectors().col(3);
    const U want = U::from_wxyz(static_cast<T>(top(0)), static_cast<T>(top(1)),
                                static_cast<T>(top(2)), static_cast<T>(top(3)));
    CHECK(rotation_diff(avg, want) <= 64 * test::eps<T>);
    CHECK(avg.w() >= 0);
    // Flipping every sign changes nothing.
    std::vector<U> flipped;
    for (const U& q : qs) flipped.push_back(-q);
    CHECK(rotation_diff(hamilton::average<T>(flipped, ws), avg) <= 8 * test::eps<T>);
  }
  // Closed forms: one rotation; two rotations average to slerp's midpoint (the chordal
  // mean of two is the normalised sum); equal weights == no weights.
  const U a = test::random_unit_quaternion<UnitQuaternion<T>>(g),
          b = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  const std::array<U, 1> one{a};
  CHECK(rotation_diff(hamilton::average<T>(one), a) <= 2 * test::eps<T>);
  const std::array<U, 2> two{a, b};
  CHECK(rotation_diff(hamilton::average<T>(two), hamilton::slerp(a, b, T(0.5))) <=
        16 * test::eps<T>);
  const std::array<T, 2> w2{T(3), T(3)};
  CHECK(rotation_diff(hamilton::average<T>(two, w2), hamilton::average<T>(two)) <=
        8 * test::eps<T>);
  const std::array<T, 2> w10{T(1), T(0)};
  CHECK(rotation_diff(hamilton::average<T>(two, w10), a) <= 4 * test::eps<T>);
  CHECK(hamilton::average<T>(std::span<const U>{}) == U::identity());  // documented
  const std::array<T, 2> w00{T(0), T(0)};
  CHECK(hamilton::average<T>(two, w00) == U::identity());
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

// batch::slerp is slerp, element for element and bit for bit (this target is built with
// -ffp-contract=off, as the header's comment requires for that), over a length that is
// no multiple of any register width, with every input the vector kernel hands back to
// slerp mixed in at random positions: the ends, t outside [0, 1], NaN t, b = a, b = -a,
// gaps too small for the plain norm, NaN components.
TEMPLATE_TEST_CASE("batch::slerp equals slerp bit for bit, special inputs included",
                   "[interpolation][batch]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(70);
  std::uniform_real_distribution<double> tdist(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 15);
  const std::size_t n = 1037;
  std::vector<U> a(n), b(n), out(n);
  std::vector<T> t(n);
  int special = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    b[i] = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    t[i] = static_cast<T>(tdist(g));
    switch (kind(g)) {
      case 0:
        t[i] = T(0);
        break;
      case 1:
        t[i] = T(1);
        break;
      case 2:
        t[i] = T(-0.5);
        break;
      case 3:
        t[i] = T(1.5);
        break;
      case 4:
        t[i] = std::numeric_limits<T>::quiet_NaN();
        break;
      case 5:
        b[i] = a[i];
        break;
      case 6:
        b[i] = -a[i];
        break;
      case 7:
        b[i] = a[i] * U::from_axis_angle(Vector3<T>{0, 0, 1}, static_cast<T>(1e-30L));
        break;
      case 8:
        b[i] = U::unchecked(Quaternion<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0});
        break;
      default:
        continue;
    }
    ++special;
  }
  hamilton::batch::slerp<T>(a, b, t, out);
  int mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const U want = hamilton::slerp(a[i], b[i], t[i]);
    const bool same = std::memcmp(&want, &out[i], sizeof want) == 0;
    if (!same) {
      ++mismatches;
      INFO("element " << i << ": a " << a[i] << " b " << b[i] << " t " << t[i] << " batch "
                      << out[i] << " slerp " << want);
      CHECK(same);
    }
  }
  CHECK(mismatches == 0);
  CHECK(special > 100);  // the special inputs really were exercised
  // In place: out may be a (or b).
  std::vector<U> in_place = a;
  hamilton::batch::slerp<T>(in_place, b, t, in_place);
  CHECK(std::memcmp(in_place.data(), out.data(), n * sizeof(U)) == 0);
  // Spans of different lengths: only the common length is written.
  std::vector<U> short_out(5, U{});
  hamilton::batch::slerp<T>(a, b, std::span<const T>(t).first(3), short_out);
  CHECK(std::memcmp(short_out.data(), out.data(), 3 * sizeof(U)) == 0);
  CHECK(short_out[3] == U{});
  CHECK(short_out[4] == U{});
}

// slerp at compile time against run time. For float and double with 0 < t < 1 slerp is
// pure arithmetic (the polynomial kernel; its square roots are correctly rounded on both
// sides), so without fused multiply-adds (this target: -ffp-contract=off) the two agree
// bit for bit. Elsewhere (t outside [0, 1], slerp_long, long double) constant evaluation uses
// math.hpp's own atan2, sin and cos, and run time std::'s, each within 1 ulp of the exact
// value: theta may differ by 2 ulp <= 4 eps (theta <= pi), the phase t theta by 4 |t| eps,
// and cos and sin by 1 ulp each, so the components by at most 4 (1 + |t|) eps.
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
      if constexpr (std::is_same_v<T, long double>) {  // no polynomial kernel: trigonometry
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
