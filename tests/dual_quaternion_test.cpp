// hamilton/dual_quaternion.hpp: conversions, products, inverse and action against
// Transform (itself tested against long-double references), interpolate against the screw
// interpolation, blending against hand-derived results, constant evaluation, and the
// degenerate input (rows of docs/degenerate-input.md).
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <hamilton/dual_quaternion.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix4;
using hamilton::Quaternion;
using hamilton::Transform;
using hamilton::UnitDualQuaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {
template <class T>
T transform_diff(const Transform<T>& a, const Transform<T>& b) {
  return std::max(T(test::rotation_diff(a.rotation(), b.rotation())),
                  (a.translation() - b.translation()).norm());
}
}  // namespace

TEMPLATE_TEST_CASE("dual quaternions: conversions, product, inverse and action match Transform",
                   "[dual_quaternion]", float, double, long double) {
  using T = TestType;
  using D = UnitDualQuaternion<T>;
  auto g = test::rng(1431);
  const T e = test::eps<T>;
  for (int i = 0; i < 200; ++i) {
    const Transform<T> a = test::random_transform<Transform<T>>(g),
                       b = test::random_transform<Transform<T>>(g);
    const D da = D::from_transform(a), db = D::from_transform(b);
    CHECK(da.rotation() == a.rotation());
    // Translations are up to 5.2 long: errors in eps of 1 + |t_a| + |t_b|.
    const T s = 1 + a.translation().norm() + b.translation().norm();
    CHECK(transform_diff(da.to_transform(), a) <= 4 * s * e);
    CHECK(transform_diff(D::from_matrix(a.to_matrix()).to_transform(), a) <= 4 * s * e);
    // The invariant <r, d> = 0.
    CHECK(std::abs(dot(da.real().quaternion(), da.dual())) <= 2 * s * e);
    CHECK(transform_diff((da * db).to_transform(), a * b) <= 8 * s * e);
    CHECK(transform_diff((da * da.inverse()).to_transform(), Transform<T>{}) <= 4 * s * e);
    const Vector3<T> p{T(0.5), T(-2), T(1)};
    CHECK(((da * p) - a * p).norm() <= 4 * s * e);
  }
  // Hand values: a pure translation (0, 0, 2) is 1 + eps (0, 0, 0, 1).
  const D t = D::from_rotation_translation(UnitQuaternion<T>{}, Vector3<T>{0, 0, 2});
  CHECK(t.dual() == Quaternion<T>{0, 0, 0, 1});
  CHECK(t.translation() == Vector3<T>{0, 0, 2});
}

TEMPLATE_TEST_CASE("interpolate of dual quaternions is the screw interpolation",
                   "[dual_quaternion]", float, double) {
  using T = TestType;
  using D = UnitDualQuaternion<T>;
  auto g = test::rng(1432);
  const T e = test::eps<T>;
  T worst = 0;
  for (int i = 0; i < 100; ++i) {
    const Transform<T> a = test::random_transform<Transform<T>>(g),
                       b = test::random_transform<Transform<T>>(g);
    const D da = D::from_transform(a), db = D::from_transform(b);
    if (test::ieee) CHECK(hamilton::interpolate(da, db, T(0)) == da);  // a times the identity
    for (T t : {T(0.25), T(0.5), T(0.9)}) {
      const T d = transform_diff(hamilton::interpolate(da, db, t).to_transform(),
                                 hamilton::interpolate(a, b, t));
      worst = std::max(worst, d / (e * (1 + a.translation().norm() + b.translation().norm())));
    }
    CHECK(transform_diff(hamilton::interpolate(da, db, T(1)).to_transform(), b) <= 64 * e);
  }
  std::printf(
      "dual-quaternion interpolate against Transform interpolate (%s): worst %.2f eps of 1 + |t_a| "
      "+ |t_b|\n",
      sizeof(T) == 4 ? "float" : "double", double(worst));
  CHECK(worst <= 4);
}

TEMPLATE_TEST_CASE("blending: weighted translations, a rotation midpoint, antipodal inputs",
                   "[dual_quaternion]", float, double) {
  using T = TestType;
  using D = UnitDualQuaternion<T>;
  const T e = test::eps<T>;
  // Pure translations blend to the weighted mean translation (exact in exact arithmetic).
  const std::array<D, 3> tr = {D::from_rotation_translation({}, {1, 0, 0}),
                               D::from_rotation_translation({}, {0, 2, 0}),
                               D::from_rotation_translation({}, {0, 0, 4})};
  const std::array<T, 3> w = {T(0.5), T(0.25), T(0.25)};
  const D b = hamilton::blend<T>(tr, w);
  CHECK(test::rotation_diff(b.rotation(), UnitQuaternion<T>{}) <= test::exact_or_eps<T>(2));
  CHECK((b.translation() - Vector3<T>{T(0.5), T(0.5), T(1)}).norm() <= 2 * e);
  // Two rotations about z by 0 and 90 degrees, equal weights: the 45-degree rotation.
  const auto rz = [](T angle) {
    return UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, angle);
  };
  const T pi = hamilton::math::pi<T>;
  const std::array<D, 2> rot = {D::from_rotation_translation(rz(0), {}),
                                D::from_rotation_translation(rz(pi / 2), {})};
  const std::array<T, 2> half = {T(0.5), T(0.5)};
  CHECK(test::rotation_diff(hamilton::blend<T>(rot, half).rotation(), rz(pi / 4)) <= 2 * e);
  // Antipodal: q and -q are one motion; blending them gives the motion, not zero.
  const D q = D::from_rotation_translation(rz(T(0.7)), {1, 2, 3});
  const D neg = D::unchecked(-q.real(), -q.dual());
  const std::array<D, 2> anti = {q, neg};
  const D ba = hamilton::blend<T>(anti, half);
  CHECK(transform_diff(ba.to_transform(), q.to_transform()) <= 8 * e);
  // The result is a unit dual quaternion for random inputs.
  auto g = test::rng(1433);
  std::vector<D> many;
  std::vector<T> ws;
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 5; ++i) {
    many.push_back(D::from_transform(test::random_transform<Transform<T>>(g)));
    ws.push_back(T(u(g)));
  }
  const D bm = hamilton::blend<T>(many, ws);
  CHECK(std::abs(bm.real().quaternion().norm() - 1) <= 2 * e);
  CHECK(std::abs(dot(bm.real().quaternion(), bm.dual())) <= 8 * e);
}

namespace {
template <class T>
constexpr bool constexpr_dual() {
  using D = UnitDualQuaternion<T>;
  constexpr auto hz = UnitQuaternion<T>::from_wxyz(0, 0, 0, 1);  // half turn about z
  constexpr D a = D::from_rotation_translation(hz, Vector3<T>{2, 0, 0});
  // The half turn about z then 2 along x: (1, 0, 0) -> (-1, 0, 0) -> (1, 0, 0).
  static_assert(act(a, Vector3<T>{1, 0, 0}) == Vector3<T>{1, 0, 0});
  static_assert(a.translation() == Vector3<T>{2, 0, 0});
  static_assert((a * a.inverse()).translation() == Vector3<T>{});
  constexpr std::array<D, 2> two = {a, a};
  constexpr std::array<T, 2> w = {T(0.5), T(0.5)};
  static_assert(hamilton::blend<T>(two, w).translation() == Vector3<T>{2, 0, 0});
  return true;
}
static_assert(constexpr_dual<float>() && constexpr_dual<double>() && constexpr_dual<long double>());
}  // namespace

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEMPLATE_TEST_CASE("B85: blending nothing, zero or cancelling weights, NaN, unequal spans",
                   "[bad_input][B85]", float, double) {
  using T = TestType;
  using D = UnitDualQuaternion<T>;
  const D a = D::from_rotation_translation(
      UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 0, 0}, T(0.4)), Vector3<T>{1, 2, 3});
  const D b = D::from_rotation_translation({}, Vector3<T>{-1, 0, 0});
  CHECK(hamilton::blend<T>(std::span<const D>{}, std::span<const T>{}) == D{});
  const std::array<D, 2> ab = {a, b};
  const std::array<T, 2> zero = {T(0), -T(0)};
  CHECK(hamilton::blend<T>(ab, zero) == D{});
  const std::array<D, 2> aa = {a, a};
  const std::array<T, 2> cancel = {T(1), T(-1)};
  CHECK(hamilton::blend<T>(aa, cancel) == D{});
  const std::array<T, 2> nan_w = {T(1), bad_input::nan_v<T>()};
  const D bn = hamilton::blend<T>(ab, nan_w);
  CHECK(std::isnan(bn.real().w()));
  CHECK(std::isnan(bn.translation()[2]));
  // Three weights for two pairs: the third is not read; one weight for two: only a.
  const std::array<T, 3> three = {T(1), T(0), T(5)};
  CHECK(transform_diff(hamilton::blend<T>(ab, three).to_transform(), a.to_transform()) <=
        4 * test::eps<T>);
  const std::array<T, 1> one = {T(2)};
  CHECK(transform_diff(hamilton::blend<T>(ab, one).to_transform(), a.to_transform()) <=
        4 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B86: a half-turn screw turns the way of its stored vector part",
                   "[bad_input][B86]", float, double) {
  using T = TestType;
  using D = UnitDualQuaternion<T>;
  const T pi = hamilton::math::pi<T>;
  const T e = test::eps<T>;
  const auto rz = [](T angle) {
    return UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, angle);
  };
  const D plus_z =
      D::from_rotation_translation(UnitQuaternion<T>::from_wxyz(0, 0, 0, 1), {0, 0, 2});
  const D minus_z =
      D::from_rotation_translation(UnitQuaternion<T>::from_wxyz(0, 0, 0, -1), {0, 0, 2});
  const D m1 = hamilton::interpolate(D{}, plus_z, T(0.5));
  const D m2 = hamilton::interpolate(D{}, minus_z, T(0.5));
  CHECK(test::rotation_diff(m1.rotation(), rz(pi / 2)) <= 2 * e);
  CHECK(test::rotation_diff(m2.rotation(), rz(-pi / 2)) <= 2 * e);
  CHECK((m1.translation() - Vector3<T>{0, 0, 1}).norm() <= 4 * e);
  CHECK((m2.translation() - Vector3<T>{0, 0, 1}).norm() <= 4 * e);
  const Transform<T> s = hamilton::interpolate(Transform<T>{}, plus_z.to_transform(), T(0.5));
  CHECK(test::rotation_diff(s.rotation(), rz(pi / 2)) <= 2 * e);
}
