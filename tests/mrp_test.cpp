// hamilton/mrp.hpp: modified Rodrigues parameters against SciPy 1.10 (tests/data/), against
// tan(theta/4) u in long double, round trips of both sets, the shadow's identities, and the
// degenerate input (rows of docs/degenerate-input.md).
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <hamilton/mrp.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {
using L = long double;

struct MrpCase {
  double w, x, y, z, p0, p1, p2;
};
const MrpCase scipy_mrp[] = {
#include "data/scipy_mrp_cases.inc"
};
struct FromMrpCase {
  double p0, p1, p2, w, x, y, z;
};
const FromMrpCase scipy_from_mrp[] = {
#include "data/scipy_from_mrp_cases.inc"
};

}  // namespace

TEMPLATE_TEST_CASE("to_mrp and from_mrp agree with SciPy 1.10", "[mrp][scipy]", float, double,
                   long double) {
  using T = TestType;
  const T e = test::eps<T>;
  L worst_to = 0, worst_from = 0;
  for (const auto& c : scipy_mrp) {
    const auto q = UnitQuaternion<T>::from_wxyz(T(c.w), T(c.x), T(c.y), T(c.z));
    worst_to = std::fmax(worst_to, bad_input::vdiff(hamilton::to_mrp(q), c.p0, c.p1, c.p2));
  }
  for (const auto& c : scipy_from_mrp) {
    const auto q = hamilton::from_mrp(Vector3<T>{T(c.p0), T(c.p1), T(c.p2)});
    const auto ref = UnitQuaternion<T>::from_wxyz(T(c.w), T(c.x), T(c.y), T(c.z));
    worst_from = std::fmax(worst_from, test::rotation_diff(q, ref));
    CHECK(q.w() >= T(0));  // hamilton returns the w >= 0 sign (SciPy: w < 0 for the shadow set)
  }
  std::printf("SciPy MRP, %s: to_mrp %.2Lg eps, from_mrp %.2Lg eps\n",
              sizeof(T) == 4   ? "float"
              : sizeof(T) == 8 ? "double"
                               : "long double",
              worst_to / e, worst_from / e);
  // The data are double: for long double the comparison is at double's rounding.
  const L tol = sizeof(T) > 8 ? L(8) * test::eps<double> : L(4) * e;
  CHECK(worst_to <= tol);
  CHECK(worst_from <= tol);
}

TEMPLATE_TEST_CASE("MRP against tan(theta/4) u in long double, round trips, the shadow", "[mrp]",
                   float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(41);
  std::uniform_real_distribution<L> angle(0, test::pi_l);
  L worst = 0, worst_rt = 0, worst_shadow = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto u = test::random_unit_vector<Vector3<L>>(g);
    // Angles from 1e-9 to pi, half of them small.
    const L th = i % 2 ? angle(g) : std::pow(L(10), -L(1) - L(8) * angle(g) / test::pi_l);
    const auto q =
        UnitQuaternion<T>::from_wxyz(T(std::cos(th / 2)), T(u[0] * std::sin(th / 2)),
                                     T(u[1] * std::sin(th / 2)), T(u[2] * std::sin(th / 2)));
    // The reference from q's own (rounded) components: p = v / (1 + w) in long double.
    const L w = q.w(), s = L(1) + w;
    const Vector3<T> p = hamilton::to_mrp(q);
    const L scale =
        std::fmax(L(1e-30), std::sqrt(L(q.x()) * q.x() + L(q.y()) * q.y() + L(q.z()) * q.z()) / s);
    worst = std::fmax(worst, bad_input::vdiff(p, q.x() / s, q.y() / s, q.z() / s) / scale);
    CHECK(p.norm() <= T(1) + e);
    worst_rt = std::fmax(worst_rt, test::rotation_diff(hamilton::from_mrp(p), q));
    const Vector3<T> sh = hamilton::mrp_shadow(p);
    if (p.norm() > T(1e-3)) {  // the shadow of a tiny p is huge: its round trip is relative
      worst_shadow = std::fmax(worst_shadow, test::rotation_diff(hamilton::from_mrp(sh), q));
      CHECK(bad_input::vdiff(hamilton::mrp_shadow(sh), p[0], p[1], p[2]) <=
            8 * e * std::fmax(L(1), p.norm()));
    }
  }
  std::printf(
      "MRP, sizeof %zu: to_mrp %.2Lg eps relative, round trip %.2Lg eps, shadow %.2Lg eps\n",
      sizeof(T), worst / e, worst_rt / e, worst_shadow / e);
  CHECK(worst <= 2 * e);
  CHECK(worst_rt <= 4 * e);
  CHECK(worst_shadow <= 8 * e);
  // tan(theta/4) u, by hand, at a quarter turn about z: tan(pi/8) = sqrt(2) - 1.
  const auto q = UnitQuaternion<T>::from_axis_angle({0, 0, 1}, hamilton::math::pi<T> / 2);
  CHECK(bad_input::vdiff(hamilton::to_mrp(q), 0, 0, std::sqrt(L(2)) - 1) <= 2 * e);
}

TEMPLATE_TEST_CASE("MRP conversions are constant expressions", "[mrp][constexpr]", float, double) {
  using T = TestType;
  constexpr Vector3<T> p = hamilton::to_mrp(UnitQuaternion<T>::from_wxyz(0, 0, 1, 0));
  static_assert(p[0] == T(0) && p[1] == T(1) && p[2] == T(0));
  constexpr UnitQuaternion<T> q = hamilton::from_mrp(Vector3<T>{T(0), T(0), T(0.5)});
  // (1 - 1/4, 0, 0, 1) / (1 + 1/4) = (3/5, 0, 0, 4/5).
  static_assert(q.w() == T(0.6) && q.z() == T(0.8));
  constexpr Vector3<T> s = hamilton::mrp_shadow(Vector3<T>{T(0), T(2), T(0)});
  static_assert(s[1] == T(-0.5));
  CHECK(q.w() == T(0.6));
}

using namespace bad_input;

TEMPLATE_TEST_CASE("B88: MRP at the identity and at the half turn", "[bad_input][B88]", float,
                   double, long double) {
  using T = TestType;
  CHECK(hamilton::to_mrp(UnitQuaternion<T>{}) == Vector3<T>{});
  CHECK(hamilton::from_mrp(Vector3<T>{}) == UnitQuaternion<T>{});
  // A half turn (w = 0): p = v exactly, on the unit sphere, where both sets meet.
  const auto h = UnitQuaternion<T>::unchecked({0, T(0.6), 0, T(0.8)});
  CHECK(hamilton::to_mrp(h) == h.vec());
  CHECK(hamilton::to_mrp(-h) == -h.vec());  // w = -0 is not < 0: -v, the antipode
  const auto back = hamilton::from_mrp(Vector3<T>{1, 0, 0});
  CHECK(back.w() == T(0));
  CHECK(back.x() == T(1));
  // Next to the unit sphere |p|^2 can round above 1: w stays >= 0 (as documented).
  auto g = test::rng(44);
  for (int i = 0; i < 2000; ++i) {
    const Vector3<T> u = test::random_unit_vector<Vector3<T>>(g);
    for (T scale : {T(1), T(1) + test::eps<T>, T(1) - test::eps<T> / 2, T(1) + 2 * test::eps<T>}) {
      const auto q = hamilton::from_mrp(u * scale);
      CHECK(q.w() >= T(0));
      CHECK(q.w() <= 8 * test::eps<T>);
    }
  }
  // The shadow of a point on the unit sphere is its antipode, the same half turn.
  CHECK(hamilton::mrp_shadow(Vector3<T>{0, 0, 1}) == Vector3<T>{0, 0, -1});
}

TEMPLATE_TEST_CASE("B89: MRP of zero, infinite and NaN input", "[bad_input][B89]", float, double) {
  using T = TestType;
  CHECK(all_nan(hamilton::mrp_shadow(Vector3<T>{runtime(T(0)), 0, 0})));
  CHECK(hamilton::mrp_shadow(Vector3<T>{inf_v<T>(), 1, 0}) == Vector3<T>{});
  CHECK(hamilton::from_mrp(Vector3<T>{inf_v<T>(), 1, 0}) == UnitQuaternion<T>{});
  // A huge finite p: the shadow path, no overflow: close to the identity.
  const auto big = hamilton::from_mrp(Vector3<T>{huge<T>(), 0, 0});
  CHECK(big.w() == T(1));
  CHECK(all_nan(hamilton::from_mrp(Vector3<T>{nan_v<T>(), 0, 0})));
  CHECK(all_nan(hamilton::to_mrp(UnitQuaternion<T>::unchecked({nan_v<T>(), 0, 0, 0}))));
  CHECK(all_nan(hamilton::mrp_shadow(Vector3<T>{0, nan_v<T>(), 0})));
}
