// hamilton/average.hpp: average (Markley's eigenvector of the weighted outer products)
// against Eigen's eigensolver, and its degenerate input (rows of docs/degenerate-input.md).
#include <algorithm>
#include <array>
#include <cmath>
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

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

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

// Containers (docs/reference.md, "Containers"): Eigen quaternions in a std::vector,
// std::array or std::span, and a 4 x N matrix of x, y, z, w columns, give the span form's
// average bit for bit, weighted and not.
TEMPLATE_TEST_CASE("average of Eigen containers equals the span form, bit for bit",
                   "[interpolation][containers][ieee]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using EQ = Eigen::Quaternion<T>;
  auto g = test::rng(65);
  std::uniform_real_distribution<T> wdist(T(0.1), T(2));
  constexpr std::size_t n = 17;
  const U centre = test::random_unit_quaternion<U>(g);
  std::vector<U> qs(n);
  std::vector<T> ws(n);
  std::vector<EQ> eq(n);
  std::array<EQ, n> aq{};
  Eigen::Matrix<T, 4, Eigen::Dynamic> mq(4, Eigen::Index{n});
  for (std::size_t i = 0; i < n; ++i) {
    qs[i] = centre *
            from_rotation_vector<T>(Vector3<T>{wdist(g) - 1, wdist(g) - 1, wdist(g) - 1} * T(0.5));
    if (i % 3 == 0) qs[i] = -qs[i];
    ws[i] = wdist(g);
    eq[i] = aq[i] = qs[i].to_eigen();
    mq.col(Eigen::Index(i)) = eq[i].coeffs();
  }
  const U want = hamilton::average<T>(std::span<const U>(qs), std::span<const T>(ws));
  const U want1 = hamilton::average<T>(std::span<const U>(qs));
  const auto same = [](const U& x, const U& y) {
    return std::memcmp(x.data(), y.data(), 4 * sizeof(T)) == 0;
  };
  CHECK(same(hamilton::average(eq, ws), want));
  CHECK(same(hamilton::average(eq), want1));
  CHECK(same(hamilton::average(aq, ws), want));
  CHECK(same(hamilton::average(std::span<const EQ>(eq), ws), want));
  CHECK(same(hamilton::average(mq, ws), want));
  CHECK(same(hamilton::average(Eigen::Map<const Eigen::Matrix<T, 4, Eigen::Dynamic>>(
                 mq.data(), 4, Eigen::Index{n})),
             want1));
  CHECK(same(hamilton::average(qs, ws), want));  // hamilton values, no span written out
  // The average is near the centre the data were drawn around.
  CHECK(rotation_diff(want, centre) < 0.5);
}
