// Compile-only: constant tables of 4096 from_axis_angle rotations and of 4096 slerp results,
// for float and double, each one constant expression, at the compilers' default limits
// (Clang: 2^20 evaluation steps per constant expression, -fconstexpr-steps; GCC: 2^25
// operations, -fconstexpr-ops-limit). Building this file is the test; nothing in the build
// raises those limits. bench/compile_time.py measures how close each table comes to them.
//
// The values are checked against hand-derived ones: the axis (2, 3, 6) has length 7, so
// entry i of the first table is (cos(theta/2), sin(theta/2) (2, 3, 6)/7) with theta =
// 2 pi i/4096; the second interpolates from the identity to the rotation by 2 rad about the
// same axis, so that t = i/4096 gives (cos t, sin t (2, 3, 6)/7).
#include <array>
#include <cstddef>
#include <limits>

#include "hamilton/interpolation.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace {

using hamilton::UnitQuaternion;
using hamilton::Vector3;

constexpr std::size_t entries = 4096;

template <class T>
using Table = std::array<UnitQuaternion<T>, entries>;

template <class T>
constexpr Table<T> axis_angle_table() {
  Table<T> t{};
  for (std::size_t i = 0; i < entries; ++i) {
    t[i] = UnitQuaternion<T>::from_axis_angle(Vector3<T>{T(2), T(3), T(6)},
                                              T(i) * (T(2) * hamilton::math::pi<T>) / T(entries));
  }
  return t;
}

template <class T>
constexpr Table<T> slerp_table() {
  Table<T> t{};
  const UnitQuaternion<T> a{};
  const UnitQuaternion<T> b =
      UnitQuaternion<T>::from_axis_angle(Vector3<T>{T(2), T(3), T(6)}, T(2));
  for (std::size_t i = 0; i < entries; ++i) t[i] = hamilton::slerp(a, b, T(i) / T(entries));
  return t;
}

constexpr auto axis_angle_double = axis_angle_table<double>();
constexpr auto axis_angle_float = axis_angle_table<float>();
constexpr auto slerp_double = slerp_table<double>();
constexpr auto slerp_float = slerp_table<float>();

template <class T>
constexpr bool near(T got, long double want, int eps_count) {
  const long double d = static_cast<long double>(got) - want;
  const long double tol = eps_count * static_cast<long double>(std::numeric_limits<T>::epsilon());
  return d <= tol && d >= -tol;
}

// Entry i against (c, s (2, 3, 6)/7) to within n eps per component.
template <class T>
constexpr bool entry_is(const UnitQuaternion<T>& q, long double c, long double s, int n) {
  return near(q.w(), c, n) && near(q.x(), s * 2 / 7, n) && near(q.y(), s * 3 / 7, n) &&
         near(q.z(), s * 6 / 7, n);
}

template <class T>
constexpr bool all_unit(const Table<T>& t) {
  for (const auto& q : t) {
    if (!near(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z(), 1.0L, 4)) {
      return false;
    }
  }
  return true;
}

// cos and sin of pi/8 and pi/4 (theta/2 at i = 512, 1024 and 1536), and of 1/4 and
// 1/2 (t at i = 1024 and 2048), to 21 digits.
constexpr long double c8 = 0.923879532511286756128L, s8 = 0.382683432365089771728L;
constexpr long double r2 = 0.707106781186547524401L;
constexpr long double c4 = 0.968912421710644784145L, s4 = 0.247403959254522929597L;
constexpr long double c2 = 0.877582561890372716116L, s2 = 0.479425538604203000273L;

static_assert(entry_is(axis_angle_double[0], 1, 0, 0));
static_assert(entry_is(axis_angle_double[512], c8, s8, 2));
static_assert(entry_is(axis_angle_double[1024], r2, r2, 2));
static_assert(entry_is(axis_angle_double[1536], s8, c8, 2));
static_assert(entry_is(axis_angle_double[2048], 0, 1, 2));
static_assert(entry_is(axis_angle_float[512], c8, s8, 2));
static_assert(entry_is(axis_angle_float[1024], r2, r2, 2));
static_assert(entry_is(axis_angle_float[2048], 0, 1, 2));
static_assert(all_unit(axis_angle_double) && all_unit(axis_angle_float));

static_assert(entry_is(slerp_double[0], 1, 0, 0));
static_assert(entry_is(slerp_double[1024], c4, s4, 4));
static_assert(entry_is(slerp_double[2048], c2, s2, 4));
static_assert(entry_is(slerp_float[1024], c4, s4, 4));
static_assert(entry_is(slerp_float[2048], c2, s2, 4));
static_assert(all_unit(slerp_double) && all_unit(slerp_float));

}  // namespace
