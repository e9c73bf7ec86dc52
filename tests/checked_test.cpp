// hamilton/checked.hpp: the checked factories accept rotations to within the tolerance,
// report the first failed check otherwise, and always return the unchecked factory's value.
// Expected values are hand-derived (unit quaternions with components 0, +-1/2, +-1;
// matrices whose M^T M - I is written out) or the unchecked factory's own result, which
// tests/unit_quaternion_test.cpp checks against independent references.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <hamilton/checked.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Checked;
using hamilton::checked_from_eigen;
using hamilton::checked_from_matrix;
using hamilton::checked_from_wxyz;
using hamilton::checked_from_xyzw;
using hamilton::InputError;
using namespace bad_input;

namespace {
template <class T>
using CheckedRotation = Checked<UnitQuaternion<T>>;

// Every way of reading the quaternion w + xi + yj + zk, which must agree on value and error.
template <class T>
std::array<CheckedRotation<T>, 6> all_readings(T w, T x, T y, T z, T tolerance) {
  const std::array<T, 4> xyzw{x, y, z, w};
  const std::array<T, 4> wxyz{w, x, y, z};
  return {checked_from_xyzw(x, y, z, w, tolerance),
          checked_from_wxyz(w, x, y, z, tolerance),
          checked_from_xyzw<T>(xyzw, tolerance),
          checked_from_wxyz(std::span<const T, 4>(wxyz), tolerance),
          checked_from_eigen(Eigen::Quaternion<T>(w, x, y, z), tolerance),
          checked_from_eigen(Eigen::Map<const Eigen::Quaternion<T>>(xyzw.data()), tolerance)};
}
template <class T>
std::array<CheckedRotation<T>, 6> all_readings(T w, T x, T y, T z) {
  return all_readings(w, x, y, z, T(hamilton::default_input_tolerance<T>));
}

// checked_from_matrix of a hamilton matrix and of the same Eigen matrix.
template <class T>
std::array<CheckedRotation<T>, 2> both_matrices(const Matrix3<T>& m, T tolerance) {
  return {checked_from_matrix(m, tolerance), checked_from_matrix(m.to_eigen(), tolerance)};
}
template <class T>
std::array<CheckedRotation<T>, 2> both_matrices(const Matrix3<T>& m) {
  return both_matrices(m, T(hamilton::default_input_tolerance<T>));
}

template <class T>
bool same_bits_or_both_nan(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  for (std::size_t i = 0; i < 4; ++i) {
    const T u = a.quaternion().data()[i], v = b.quaternion().data()[i];
    if (!(u == v) && !(std::isnan(u) && std::isnan(v))) return false;
  }
  return true;
}
}  // namespace

// The checked value against the unchecked factory's: the same call inside, so bit for bit
// where arithmetic is IEEE; under -ffast-math the two call sites may round differently.
template <class T>
bool same_value(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
  if (test::ieee) return a == b;
  return (a.quaternion() - b.quaternion()).norm() <= 4 * test::eps<T>;
}

TEMPLATE_TEST_CASE("checked_from_xyzw and the other readings accept a rotation in its own order",
                   "[checked]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // (w, x, y, z) = (1/2, 1/2, -1/2, 1/2) is unit exactly.
  for (const auto& r : all_readings<T>(T(0.5), T(0.5), T(-0.5), T(0.5))) {
    CHECK(r.ok());
    CHECK(static_cast<bool>(r));
    CHECK(r.error == InputError::none);
    // the value is from_wxyz's: bit for bit where arithmetic is IEEE (under -ffast-math the
    // two call sites may round differently), within 2 eps always
    if (test::ieee) CHECK(r.value == U::from_wxyz(T(0.5), T(0.5), T(-0.5), T(0.5)));
    CHECK((r.value.quaternion() - U::from_wxyz(T(0.5), T(0.5), T(-0.5), T(0.5)).quaternion())
              .norm() <= 2 * test::eps<T>);
  }
  // The order is in the name: xyzw (0, 0, 1, 0) is the half-turn about z, wxyz the one about y.
  CHECK(same_value(checked_from_xyzw<T>(0, 0, 1, 0).value, U::unchecked({0, 0, 0, 1})));
  CHECK(same_value(checked_from_wxyz<T>(0, 0, 1, 0).value, U::unchecked({0, 0, 1, 0})));
  CHECK(same_value(checked_from_xyzw<T>(0, 0, 0, 1).value, U::identity()));
}

TEST_CASE("Checked converts to bool only explicitly, and is usable in an if", "[checked]") {
  STATIC_REQUIRE(std::is_constructible_v<bool, CheckedRotation<double>>);
  STATIC_REQUIRE_FALSE(std::is_convertible_v<CheckedRotation<double>, bool>);
  int accepted = 0;
  if (auto r = checked_from_xyzw<double>(0, 0, 0, 1))
    accepted += r.value == UnitQuaternion<double>{};
  if (auto r = checked_from_xyzw<double>(0, 0, 0, 2)) accepted += 10;
  CHECK(accepted == 1);
}

TEST_CASE("the tolerance does not take part in deduction: float components, double tolerance",
          "[checked]") {
  const float x = 0, y = 0, z = 0, w = 1.0005f;
  STATIC_REQUIRE(
      std::is_same_v<decltype(checked_from_xyzw(x, y, z, w, 0.25)), CheckedRotation<float>>);
  // A double the float holds exactly (a double that it rounds is accepted too, with
  // -Wfloat-conversion's warning, as any float parameter would give).
  CHECK(checked_from_xyzw(x, y, z, w, 0.0009765625).ok());  // |q| - 1 = 5e-4 <= 2^-10
  CHECK(checked_from_xyzw(x, y, z, w, 0.00006103515625).error == InputError::not_unit);  // 2^-14
  CHECK(checked_from_xyzw(x, y, z, w).error == InputError::not_unit);  // the default, 1e-5
  const Eigen::Matrix3f r = Eigen::Matrix3f::Identity();
  STATIC_REQUIRE(std::is_same_v<decltype(checked_from_matrix(r, 0.5)), CheckedRotation<float>>);
  STATIC_REQUIRE(std::is_same_v<decltype(checked_from_matrix(r * r)), CheckedRotation<float>>);
}

TEMPLATE_TEST_CASE("the default tolerance is 1e-5 on | |q| - 1 |, on both sides of it", "[checked]",
                   float, double) {
  using T = TestType;
  CHECK(T(hamilton::default_input_tolerance<T>) == T(1e-5));
  // q = (w, 0, 0, 0) has |q| = |w| exactly.
  for (const auto& r : all_readings<T>(T(1 + 0.9e-5), 0, 0, 0)) CHECK(r.ok());
  for (const auto& r : all_readings<T>(T(1 - 0.9e-5), 0, 0, 0)) CHECK(r.ok());
  for (const auto& r : all_readings<T>(T(1 + 1.1e-5), 0, 0, 0))
    CHECK(r.error == InputError::not_unit);
  for (const auto& r : all_readings<T>(T(1 - 1.1e-5), 0, 0, 0))
    CHECK(r.error == InputError::not_unit);
  // An explicit tolerance replaces it; zero accepts exactly unit quaternions only.
  CHECK(checked_from_wxyz<T>(T(1 + 1.1e-5), 0, 0, 0, T(2e-5)).ok());
  CHECK(checked_from_wxyz<T>(1, 0, 0, 0, 0).ok());
  CHECK(checked_from_wxyz<T>(0.5, -0.5, 0.5, 0.5, 0).ok());
  CHECK(same_value(checked_from_wxyz<T>(1, 0, 0, 0, 0).value, UnitQuaternion<T>{}));
}

TEST_CASE("the default tolerance accepts rotations stored in float or printed to six digits",
          "[checked]") {
  // Unit in float, read as double: | |q| - 1 | is a few float epsilons.
  auto g = test::rng(2301);
  int accepted = 0;
  for (int n = 0; n < 10000; ++n) {
    const auto qf = test::random_unit_quaternion<UnitQuaternion<float>>(g);
    accepted += checked_from_wxyz<double>(qf.w(), qf.x(), qf.y(), qf.z()).ok();
  }
  CHECK(accepted == 10000);
  // Rz(90 deg) and a general rotation printed with six significant digits.
  CHECK(checked_from_xyzw(0.0, 0.0, 0.707107, 0.707107).ok());             // |q| - 1 = 3.0e-7
  CHECK(checked_from_xyzw(0.102598, -0.307794, 0.205196, 0.923381).ok());  // 6.8e-7
  // ... but not to two digits: (0.71, 0.71) has |q| - 1 = 4.1e-3.
  CHECK(checked_from_xyzw(0.0, 0.0, 0.71, 0.71).error == InputError::not_unit);
}

TEMPLATE_TEST_CASE("checked_from_matrix accepts rotation matrices and gives from_matrix's value",
                   "[checked]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(2302);
  for (int n = 0; n < 1000; ++n) {
    const U q = test::random_unit_quaternion<U>(g);
    const Matrix3<T> m = q.to_matrix();
    for (const auto& r : both_matrices(m)) {
      CHECK(r.ok());
      CHECK(same_value(r.value, U::from_matrix(m)));
    }
  }
  // An Eigen expression, evaluated once: Rz(90)^2 = Rz(180).
  Eigen::Matrix<T, 3, 3> rz;
  rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const auto r = checked_from_matrix(rz * rz);
  CHECK(r.ok());
  CHECK(rotation_diff(r.value, U::unchecked({0, 0, 0, 1})) == 0);
}

TEMPLATE_TEST_CASE("checked_from_matrix bounds the largest entry of M^T M - I, not its norm",
                   "[checked]", float, double) {
  using T = TestType;
  using M = Matrix3<T>;
  // diag(1, 1, 1 + d): M^T M - I = diag(0, 0, 2d + d^2).
  CHECK(checked_from_matrix(M{1, 0, 0, 0, 1, 0, 0, 0, T(1 + 0.45e-5)}).ok());
  CHECK(checked_from_matrix(M{1, 0, 0, 0, 1, 0, 0, 0, T(1 + 0.55e-5)}).error ==
        InputError::not_orthonormal);
  // Columns (1, 0, 0) and (e, 1, 0): M^T M - I has e off the diagonal (twice) and e^2, so
  // its largest entry is e and its Frobenius norm sqrt(2) e.
  const T e = T(0.9e-5);  // sqrt(2) e = 1.27e-5 would fail a Frobenius bound of 1e-5
  CHECK(checked_from_matrix(M{1, e, 0, 0, 1, 0, 0, 0, 1}).ok());
  CHECK(checked_from_matrix(M{1, T(1.1e-5), 0, 0, 1, 0, 0, 0, 1}).error ==
        InputError::not_orthonormal);
  CHECK(checked_from_matrix(M{1, T(1.1e-5), 0, 0, 1, 0, 0, 0, 1}, T(2e-5)).ok());
}

// The degenerate-input rows of hamilton/checked.hpp (docs/degenerate-input.md).

TEMPLATE_TEST_CASE("B106: the zero quaternion is not_unit, with the identity as its value",
                   "[bad_input][B106]", float, double) {
  using T = TestType;
  const T z = runtime(T(0));
  for (const auto& r : all_readings<T>(z, z, z, z)) {
    CHECK(r.error == InputError::not_unit);
    CHECK(r.value == UnitQuaternion<T>::identity());
  }
  for (const auto& r : all_readings<T>(-z, -z, z, -z)) CHECK(r.error == InputError::not_unit);
  // not_unit for every tolerance below 1 (| |0| - 1 | = 1), accepted from 1 on.
  CHECK(checked_from_xyzw<T>(0, 0, 0, 0, T(0.999)).error == InputError::not_unit);
  CHECK(checked_from_xyzw<T>(0, 0, 0, 0, T(1)).ok());
}

TEMPLATE_TEST_CASE("B107: a NaN or infinite component is not_finite, with all NaN as its value",
                   "[bad_input][B107]", float, double) {
  using T = TestType;
  for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
    for (int i = 0; i < 4; ++i) {
      T c[4] = {T(0.5), T(0.5), T(0.5), T(0.5)};
      c[i] = bad;
      for (const auto& r : all_readings<T>(c[0], c[1], c[2], c[3])) {
        CHECK(r.error == InputError::not_finite);
        CHECK(all_nan(r.value));
      }
      // Even the most lenient tolerance does not accept it.
      CHECK(checked_from_wxyz(c[0], c[1], c[2], c[3], inf_v<T>()).error == InputError::not_finite);
    }
  }
}

TEMPLATE_TEST_CASE(
    "B108: a norm off by more than the tolerance is not_unit, huge and tiny ones included",
    "[bad_input][B108]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  // (1/2, 1/2, 1/2, 1/2) times s has norm s; the value is the normalised quaternion.
  for (const T s :
       {T(2), T(0.5), T(1 + 2e-5), huge<T>(), max_v<T>, denormal<T>(), denorm_v<T> * 4}) {
    INFO("scale " << s);
    const T h = runtime(T(0.5)) * s;
    for (const auto& r : all_readings<T>(h, h, h, h)) {
      CHECK(r.error == InputError::not_unit);
      CHECK(qdiff(r.value, 0.5L, 0.5L, 0.5L, 0.5L) <= eps<T>);
    }
  }
  // The value is from_wxyz's also for a general quaternion.
  const auto r = checked_from_wxyz<T>(3, 0, 4, 0);
  CHECK(r.error == InputError::not_unit);
  CHECK(r.value == U::from_wxyz(3, 0, 4, 0));
  CHECK(qdiff(r.value, 0.6L, 0, 0.8L, 0) <= eps<T>);
}

TEMPLATE_TEST_CASE(
    "B109: a NaN or negative tolerance is bad_tolerance for every checked factory; +inf "
    "accepts every finite input",
    "[bad_input][B109]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const Matrix3<T> i3 = Matrix3<T>::identity();
  for (const T bad : {nan_v<T>(), T(-1e-5), -inf_v<T>(), -denorm_v<T>}) {
    INFO("tolerance " << bad);
    for (const auto& r : all_readings<T>(1, 0, 0, 0, bad)) {
      CHECK(r.error == InputError::bad_tolerance);
      CHECK(r.value == U::identity());  // the value is still computed
    }
    for (const auto& r : both_matrices(i3, bad)) {
      CHECK(r.error == InputError::bad_tolerance);
      CHECK(r.value == U::identity());
    }
    // The tolerance is checked first: a NaN input with a bad tolerance reports the tolerance.
    CHECK(checked_from_wxyz(nan_v<T>(), T(0), T(0), T(0), bad).error == InputError::bad_tolerance);
  }
  // -0 is zero, a valid tolerance.
  CHECK(checked_from_wxyz<T>(1, 0, 0, 0, -T(0)).ok());
  CHECK(checked_from_matrix(i3, -T(0)).ok());
  // +inf: any finite quaternion or matrix passes (the zero ones, and max, included).
  const T inf = inf_v<T>();
  for (const auto& r : all_readings<T>(0, 0, 0, 0, inf)) CHECK(r.ok());
  for (const auto& r : all_readings<T>(max_v<T>, max_v<T>, 0, 0, inf)) CHECK(r.ok());
  for (const auto& r : both_matrices(Matrix3<T>{}, inf)) CHECK(r.error == InputError::not_proper);
  for (const auto& r : both_matrices(i3 * max_v<T>, inf)) CHECK(r.ok());
}

TEMPLATE_TEST_CASE("B110: a matrix with a NaN or infinite entry is not_finite, value all NaN",
                   "[bad_input][B110]", float, double) {
  using T = TestType;
  for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
    for (std::size_t i = 0; i < 9; ++i) {
      Matrix3<T> m = Matrix3<T>::identity();
      m.data()[i] = bad;
      for (const auto& r : both_matrices(m)) {
        CHECK(r.error == InputError::not_finite);
        CHECK(all_nan(r.value));
      }
      CHECK(checked_from_matrix(m, inf_v<T>()).error == InputError::not_finite);
    }
  }
}

TEMPLATE_TEST_CASE("B111: a reflection (det -1) is not_proper, with the rotation of -M as value",
                   "[bad_input][B111]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  for (const auto& r : both_matrices(M{-1, 0, 0, 0, -1, 0, 0, 0, -1})) {
    CHECK(r.error == InputError::not_proper);
    CHECK(r.value == U::identity());
  }
  // diag(1, 1, -1): -M = Rz(180).
  for (const auto& r : both_matrices(M{1, 0, 0, 0, 1, 0, 0, 0, -1})) {
    CHECK(r.error == InputError::not_proper);
    CHECK(rotation_diff(r.value, U::unchecked({0, 0, 0, 1})) == 0);
  }
  // -R for a general rotation R (orthonormal to rounding).
  const U q = some_rotation<T>();
  for (const auto& r : both_matrices(-q.to_matrix())) {
    CHECK(r.error == InputError::not_proper);
    CHECK(rotation_diff(r.value, q) <= 4 * eps<T>);
  }
  // A reflection that is not orthonormal either reports not_orthonormal (checked first).
  CHECK(checked_from_matrix(M{2, 0, 0, 0, 1, 0, 0, 0, -1}).error == InputError::not_orthonormal);
}

TEMPLATE_TEST_CASE(
    "B112: a scaled, sheared, singular or zero matrix is not_orthonormal, value from_matrix's",
    "[bad_input][B112]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  const U q = some_rotation<T>();
  const M cases[] = {
      q.to_matrix() * T(1.01),  // a uniformly scaled rotation: from_matrix gives q
      M{1, 0, 0, 0, 2, 0, 0, 0, 3},
      M{1, T(0.5), 0, 0, 1, 0, 0, 0, 1},  // a shear
      M{1, 0, 0, 0, 1, 0, 0, 0, 0},       // rank 2
      M{1, 1, 1, 1, 1, 1, 1, 1, 1},       // rank 1
      M{},                                // zero
      M::identity() * denormal<T>(),
  };
  for (const M& m : cases) {
    for (const auto& r : both_matrices(m)) {
      CHECK(r.error == InputError::not_orthonormal);
      CHECK(same_value(r.value, U::from_matrix(m)));
    }
  }
  CHECK(rotation_diff(checked_from_matrix(q.to_matrix() * T(1.01)).value, q) <= 4 * eps<T>);
}

TEMPLATE_TEST_CASE(
    "B113: huge entries, up to max, are not_orthonormal without overflow; with a tolerance of "
    "+inf they pass",
    "[bad_input][B113]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U q = some_rotation<T>();
  const Matrix3<T> rz{0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (const T s : {T(3), huge<T>(), max_v<T> / 2, max_v<T>}) {
    INFO("scale " << s);
    for (const auto& r : both_matrices(rz * s)) {
      CHECK(r.error == InputError::not_orthonormal);
      CHECK(qdiff(r.value, h_l, 0, 0, h_l) <= 2 * eps<T>);
    }
    // +inf accepts s R however large; -s R is still improper.
    CHECK(checked_from_matrix(q.to_matrix() * s, inf_v<T>()).ok());
    CHECK(checked_from_matrix(q.to_matrix() * -s, inf_v<T>()).error == InputError::not_proper);
  }
  // The bound scales with the entries: 3 R has M^T M - I = 8 I.
  CHECK(checked_from_matrix(rz * T(3), T(8)).ok());
  CHECK(checked_from_matrix(rz * T(3), T(7.99)).error == InputError::not_orthonormal);
  // A single huge entry in an otherwise orthonormal matrix.
  Matrix3<T> m = Matrix3<T>::identity();
  m(0, 1) = max_v<T>;
  CHECK(checked_from_matrix(m).error == InputError::not_orthonormal);
}
