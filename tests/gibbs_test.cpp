// hamilton/gibbs.hpp: the Gibbs vector against tan(theta/2) u in long double, round trips,
// and the half turn and invalid input (rows of docs/degenerate-input.md).
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <hamilton/gibbs.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::UnitQuaternion;
using hamilton::Vector3;

TEMPLATE_TEST_CASE("Gibbs vector against tan(theta/2) u in long double, round trips", "[gibbs]",
                   float, double, long double) {
  using T = TestType;
  using L = long double;
  const T e = test::eps<T>;
  auto g = test::rng(43);
  std::uniform_real_distribution<L> angle(0, test::pi_l - L(1e-3));
  L worst = 0, worst_rt = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto u = test::random_unit_vector<Vector3<L>>(g);
    const L th = angle(g);
    const auto q =
        UnitQuaternion<T>::from_wxyz(T(std::cos(th / 2)), T(u[0] * std::sin(th / 2)),
                                     T(u[1] * std::sin(th / 2)), T(u[2] * std::sin(th / 2)));
    const Vector3<T> gv = hamilton::to_gibbs(q);
    const L w = q.w();
    const L ref[3] = {q.x() / w, q.y() / w, q.z() / w};
    const L n = std::sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
    for (std::size_t k = 0; k < 3; ++k)
      worst = std::fmax(worst, std::fabs(gv[k] - ref[k]) / std::fmax(n, L(1e-30)));
    CHECK(hamilton::to_gibbs(-q) == gv);
    worst_rt = std::fmax(worst_rt, test::rotation_diff(hamilton::from_gibbs(gv), q));
  }
  std::printf("Gibbs, sizeof %zu: to_gibbs %.2Lg eps relative, round trip %.2Lg eps\n", sizeof(T),
              worst / e, worst_rt / e);
  CHECK(worst <= 2 * e);
  CHECK(worst_rt <= 4 * e);
  // By hand: a quarter turn about x is g = (tan(pi/4), 0, 0) = (1, 0, 0) to rounding.
  const auto q = UnitQuaternion<T>::from_axis_angle({1, 0, 0}, hamilton::math::pi<T> / 2);
  CHECK(std::fabs(hamilton::to_gibbs(q)[0] - 1) <= 2 * e);
}

TEMPLATE_TEST_CASE("Gibbs conversions are constant expressions", "[gibbs][constexpr]", float,
                   double) {
  using T = TestType;
  constexpr Vector3<T> gv = hamilton::to_gibbs(UnitQuaternion<T>::from_wxyz(T(0.8), T(0.6), 0, 0));
  static_assert(gv[0] == T(0.6) / T(0.8));
  constexpr UnitQuaternion<T> q = hamilton::from_gibbs(Vector3<T>{T(0.75), 0, 0});
  static_assert(q.w() == T(0.8) && q.x() == T(0.6));  // (1, 3/4) / (5/4)
  CHECK(q.w() == T(0.8));
}

using namespace bad_input;

TEMPLATE_TEST_CASE("B90: the Gibbs vector of a half turn is infinite, as IEEE divides",
                   "[bad_input][B90]", float, double) {
  using T = TestType;
  if constexpr (test::ieee) {
    const Vector3<T> gv = hamilton::to_gibbs(UnitQuaternion<T>::from_wxyz(runtime(T(0)), 1, 0, 0));
    CHECK(gv[0] == std::numeric_limits<T>::infinity());
    CHECK(std::isnan(gv[1]));  // 0 / 0
    CHECK(std::isnan(gv[2]));
    const Vector3<T> neg =
        hamilton::to_gibbs(UnitQuaternion<T>::unchecked({runtime(T(-0.0)), 1, 0, 0}));
    CHECK(neg[0] == -std::numeric_limits<T>::infinity());
  }
  // A huge finite g: near the half turn about g, unit.
  const auto q = hamilton::from_gibbs(Vector3<T>{huge<T>(), 0, 0});
  CHECK(q.x() == T(1));
  CHECK(q.w() >= T(0));
  CHECK(q.w() <= test::eps<T>);
}

TEMPLATE_TEST_CASE("B91: from_gibbs of an infinite or NaN vector, to_gibbs of NaN",
                   "[bad_input][B91]", float, double) {
  using T = TestType;
  CHECK(all_nan(hamilton::from_gibbs(Vector3<T>{inf_v<T>(), 0, 0})));
  CHECK(all_nan(hamilton::from_gibbs(Vector3<T>{0, nan_v<T>(), 0})));
  CHECK(all_nan(hamilton::to_gibbs(
      UnitQuaternion<T>::unchecked({nan_v<T>(), nan_v<T>(), nan_v<T>(), nan_v<T>()}))));
}
