// SPDX-License-Identifier: MIT
// hamilton/interpolation.hpp - slerp, nlerp, squad, the squad spline and its angular rate,
// angular distance and sign continuity (averaging:
// average.hpp; uniform random rotations: UnitQuaternion::random).
#ifndef HAMILTON_INTERPOLATION_HPP
#define HAMILTON_INTERPOLATION_HPP

#include <array>
#include <bit>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/detail/containers.hpp"
#include "hamilton/detail/slerp_kernel.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// Spherical linear interpolation along the shorter arc: b is replaced by -b when
/// a.b < 0 (the same rotation), so the motion is the shortest one from a to b, at
/// constant angular velocity: q(t) = (b a^-1)^t a. t = 0 gives a and t = 1 gives b
/// exactly (b as given, not -b); other t, also outside [0, 1], move along the same great
/// circle. For b = -a (the same rotation as a) every t gives that rotation (a itself
/// for every t but t = 1, which gives b = -a). Unit to rounding.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp(const UnitQuaternion<T>& a,
                                                       const UnitQuaternion<T>& b,
                                                       std::type_identity_t<T> t) noexcept {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (t > T(0) && t < T(1)) return detail::slerp_short_poly(a.quaternion(), b.quaternion(), t);
  }
  if (math::detail::exactly_equal(t, T(0))) return a;
  if (math::detail::exactly_equal(t, T(1))) return b;
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  return detail::slerp_arc(a.quaternion(), qb, t);
}

/// The geodesic from a (t = 0) to b (t = 1), the name every group uses for it: slerp(a, b, t).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> interpolate(const UnitQuaternion<T>& a,
                                                             const UnitQuaternion<T>& b,
                                                             std::type_identity_t<T> t) noexcept {
  return slerp(a, b, t);
}

/// Spherical linear interpolation along the arc actually given, from a to b as 4-vectors
/// (which for a.b < 0 is the longer way round as rotations). For b = -a the arc is the
/// one through a * i (a turn about a's own x axis), documented because it is a choice.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_long(const UnitQuaternion<T>& a,
                                                            const UnitQuaternion<T>& b,
                                                            std::type_identity_t<T> t) noexcept {
  if (math::detail::exactly_equal(t, T(0))) return a;
  if (math::detail::exactly_equal(t, T(1))) return b;
  return detail::slerp_arc(a.quaternion(), b.quaternion(), t);
}

/// Normalised linear interpolation along the shorter arc: ((1 - t) a + t b') / |...|,
/// b' = +-b as in slerp. Cheaper than slerp and the same path, but not at constant angular
/// velocity: for a half-turn between a and b the rotation angle lags slerp's by up to
/// 0.142 rad (8.1 degrees), near t = 0.24.
/// t = 0 and 1 give a and b exactly; b = -a gives a for every t.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> nlerp(const UnitQuaternion<T>& a,
                                                       const UnitQuaternion<T>& b,
                                                       std::type_identity_t<T> t) noexcept {
  if (math::detail::exactly_equal(t, T(0))) return a;
  if (math::detail::exactly_equal(t, T(1))) return b;
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  const Quaternion<T> m = a.quaternion() * (T(1) - t) + qb * t;
  if (m == Quaternion<T>{}) return a;  // only for t = 1/2 between exact opposites
  return UnitQuaternion<T>(m);
}

/// The rotation angle of a^-1 b, in [0, pi]: 4 atan2(|a - b'|, |a + b'|) with b' = +-b on
/// a's side, accurate at 1e-8 rad and at pi, the same for b and -b.
template <class T>
HAMILTON_HOST_DEVICE constexpr T angular_distance(const UnitQuaternion<T>& a,
                                                  const UnitQuaternion<T>& b) noexcept {
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  return T(4) * math::atan2((a.quaternion() - qb).norm(), (a.quaternion() + qb).norm());
}

/// Shoemake's squad control point for key q between its neighbours prev and next:
/// s = q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4), with the neighbours taken on q's
/// side of the double cover.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad_control(
    const UnitQuaternion<T>& prev, const UnitQuaternion<T>& q,
    const UnitQuaternion<T>& next) noexcept {
  const UnitQuaternion<T> p = detail::on_side_of(q, prev);
  const UnitQuaternion<T> n = detail::on_side_of(q, next);
  const UnitQuaternion<T> qi = q.inverse();
  const Quaternion<T> l = log((qi * n).quaternion()) + log((qi * p).quaternion());
  const Quaternion<T> e = exp(l * T(-0.25));
  return UnitQuaternion<T>(q.quaternion() * e);
}

/// Shoemake's spherical quadrangle interpolation between keys q0 and q1 with control
/// points s0 and s1 (from squad_control):
/// slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)). q0 at t = 0, q1 at t = 1.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad(const UnitQuaternion<T>& q0,
                                                       const UnitQuaternion<T>& q1,
                                                       const UnitQuaternion<T>& s0,
                                                       const UnitQuaternion<T>& s1,
                                                       std::type_identity_t<T> t) noexcept {
  const UnitQuaternion<T> outer = slerp_long(q0, q1, t);
  const UnitQuaternion<T> inner = slerp_long(s0, s1, t);
  return slerp_long(outer, inner, T(2) * t * (T(1) - t));
}

namespace detail {

// The rotation vector of the arc the 4-vector q spans from the identity, not the short
// one: 2 atan2(|v|, w) v / |v|, of length up to 2 pi (the motion slerp_long follows).
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> arc_vector(const UnitQuaternion<T>& q) noexcept {
  const Vector3<T> v = q.vec();
  const T n = v.norm();
  if (math::detail::exactly_equal(n, T(0))) {
    // w = 1: the zero vector (the limit 2 v / w, which keeps autodiff derivatives). w = -1:
    // the full turn slerp_long takes for b = -a, through a i, so about x.
    if (q.w() < T(0)) return {T(2) * math::constants<T>::pi(), T(0), T(0)};
    return v * (T(2) / q.w());
  }
  return v * (T(2) * math::atan2(n, q.w()) / n);
}

// The keys and control points of segment seg of a squad spline, on one sheet (walking the
// sign chain from key 0).
template <class T>
struct SquadSegment {
  UnitQuaternion<T> q0, q1, s0, s1;
};
template <class T>
HAMILTON_HOST_DEVICE constexpr SquadSegment<T> squad_segment(
    std::span<const UnitQuaternion<T>> keys, std::size_t seg) noexcept {
  const std::size_t n = keys.size();
  UnitQuaternion<T> chain = keys[0];
  UnitQuaternion<T> k[4] = {};
  for (std::size_t i = 0; i < n && i <= seg + 2; ++i) {
    if (i > 0) chain = on_side_of(chain, keys[i]);
    if (i + 1 >= seg && i <= seg + 2) k[i + 1 - seg] = chain;
  }
  const UnitQuaternion<T> s0 = seg == 0 ? k[1] : squad_control(k[0], k[1], k[2]);
  const UnitQuaternion<T> s1 = seg + 2 >= n ? k[2] : squad_control(k[1], k[2], k[3]);
  return {k[1], k[2], s0, s1};
}

}  // namespace detail

/// The squad spline through keys at u = 0, 1, ..., n - 1 (uniform spacing): segment
/// floor(u) with t = u - floor(u); consecutive keys are taken on the same side of the
/// double cover (each flipped if needed), so the curve takes the shorter way between
/// them. Tangents are continuous at the keys (C^1); at the end keys the control point is
/// the key itself. u is clamped to [0, n - 1]; one key gives that key; no keys the
/// identity. Cost: the sign chain is walked from key 0, O(floor(u)) per call.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad_spline(
    std::span<const UnitQuaternion<T>> keys, std::type_identity_t<T> u) noexcept {
  const std::size_t n = keys.size();
  if (n == 0) return {};
  if (n == 1 || !(u > T(0))) return keys[0];
  if (u >= static_cast<T>(n - 1)) {
    // Same sign as the path arrives: flip along the chain from key 0.
    UnitQuaternion<T> k = keys[0];
    for (std::size_t i = 1; i < n; ++i) k = detail::on_side_of(k, keys[i]);
    return k;
  }
  auto seg = static_cast<std::size_t>(u);  // u in (0, n - 1): floor
  if (seg + 2 > n) seg = n - 2;
  const T left = u - static_cast<T>(seg);
  const detail::SquadSegment<T> k = detail::squad_segment(keys, seg);
  return squad(k.q0, k.q1, k.s0, k.s1, left);
}

/// The angular rate of squad_spline(keys, u) with respect to u, in the body frame
/// (R^T dR/du = [omega]x, RotationSpline's convention), exactly differentiated: with
/// A = slerp_long(q0, q1, t), B = slerp_long(s0, s1, t), D = A^-1 B = Exp(phi) and
/// h = 2 t (1 - t), the curve is A Exp(h phi), so
///   omega = Exp(h phi)^-1 omega_A + Jr(h phi) (h' phi + h Jr(phi)^-1 (omega_B - D^-1 omega_A)),
/// where omega_A and omega_B are the constant rates of the two slerps. For u in [0, n - 1]
/// (u = n - 1 gives the last segment's end; at an interior key the rate is continuous);
/// outside, where squad_spline is clamped, zero; fewer than two keys zero; NaN u or keys
/// NaN. Cost: that of squad_spline and two Jacobians.
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> squad_spline_angular_rate(
    std::span<const UnitQuaternion<T>> keys, std::type_identity_t<T> u) noexcept {
  const std::size_t n = keys.size();
  if (math::detail::is_nan(u)) {
    const T nan = math::constants<T>::quiet_nan();
    return {nan, nan, nan};
  }
  if (n < 2 || u < T(0) || u > static_cast<T>(n - 1)) return {};
  auto seg = static_cast<std::size_t>(u);
  if (seg + 2 > n) seg = n - 2;
  const T t = u - static_cast<T>(seg);
  const detail::SquadSegment<T> k = detail::squad_segment(keys, seg);
  const Vector3<T> wa = detail::arc_vector(k.q0.inverse() * k.q1);
  const Vector3<T> wb = detail::arc_vector(k.s0.inverse() * k.s1);
  const UnitQuaternion<T> a = slerp_long(k.q0, k.q1, t);
  const UnitQuaternion<T> b = slerp_long(k.s0, k.s1, t);
  const UnitQuaternion<T> d = a.inverse() * b;
  const Vector3<T> phi = detail::arc_vector(d);
  const T h = T(2) * t * (T(1) - t);
  const T hd = T(2) - T(4) * t;
  const Vector3<T> wd = wb - d.inverse() * wa;  // the body rate of D
  const Vector3<T> psi = phi * h;
  const Vector3<T> psi_dot = phi * hd + so3::right_jacobian_inverse(phi) * wd * h;
  return so3::exp(psi).inverse() * wa + so3::right_jacobian(psi) * psi_dot;
}

namespace detail {
// make_continuous over any writable view of rotations (detail/containers.hpp).
template <class T, class Q>
HAMILTON_HOST_DEVICE constexpr std::size_t make_continuous_of(const Q& qs) noexcept {
  std::size_t flipped = 0;
  for (std::size_t i = 1; i < qs.size(); ++i) {
    if (dot(qs[i - 1], qs[i]) < T(0)) {
      detail::store(qs, i, -qs[i]);
      ++flipped;
    }
  }
  return flipped;
}
}  // namespace detail

/// Makes a sequence of quaternions continuous in sign, in place: each one is replaced by
/// its negative (the same rotation) where its dot product with the one before (as it is
/// after this pass) is negative, so consecutive quaternions have q_i . q_(i+1) >= 0 and
/// the first is left as it is. Returns how many were flipped. A NaN quaternion is left as
/// it is, and the one after it is compared with it, so not flipped.
template <class T>
HAMILTON_HOST_DEVICE constexpr std::size_t make_continuous(
    std::span<UnitQuaternion<T>> qs) noexcept {
  return detail::make_continuous_of<T>(qs);
}

/// make_continuous over any writable container of rotations (docs/reference.md,
/// "Containers"): contiguous ranges of UnitQuaternion or of Eigen::Quaternion
/// (std::vector<Eigen::Quaterniond>, std::array, std::span), or Eigen matrices of 4 rows
/// (x, y, z, w), flipped where they are. The same flips as the span overload.
template <class Q>
requires detail::WritableRotations<std::remove_reference_t<Q>>
constexpr std::size_t make_continuous(Q&& qs) noexcept {
  return detail::make_continuous_of<detail::container_scalar_t<std::remove_reference_t<Q>>>(
      detail::view_of(qs));
}

}  // namespace hamilton

#endif  // HAMILTON_INTERPOLATION_HPP
