// Shared helpers of the degenerate-input tests, the rows B1..B105 of the table in
// docs/degenerate-input.md, each of which lives in the test file of the header it tests
// (named by the row's id and tagged [bad_input][B<n>]; tests/check_bad_input_table.cmake
// checks that every row has its test and every test its row). A file with such tests
// includes this header and says `using namespace bad_input;` before them.
//
// Expected values are derived by hand (the identity, exact half-turns, Pythagorean
// triples, exactly representable products of halves, NaN through std::isnan) or computed
// independently in long double or with std::; tolerances are a few eps of the result.
// Inputs that are NaN or infinite, and inputs a compiler could fold, are made at run time
// (through volatile): in constant evaluation NaN and overflow are compile errors.
#ifndef HAMILTON_TESTS_BAD_INPUT_SUPPORT_HPP
#define HAMILTON_TESTS_BAD_INPUT_SUPPORT_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

namespace bad_input {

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
constexpr EulerAxes tait_bryan[] = {EulerAxes::XYZ, EulerAxes::XZY, EulerAxes::YXZ,
                                    EulerAxes::YZX, EulerAxes::ZXY, EulerAxes::ZYX};
constexpr EulerAxes proper_euler[] = {EulerAxes::XYX, EulerAxes::XZX, EulerAxes::YXY,
                                      EulerAxes::YZY, EulerAxes::ZXZ, EulerAxes::ZYZ};
constexpr EulerFrame frames[] = {EulerFrame::intrinsic, EulerFrame::extrinsic};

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

}  // namespace bad_input

#endif  // HAMILTON_TESTS_BAD_INPUT_SUPPORT_HPP
