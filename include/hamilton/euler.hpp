// SPDX-License-Identifier: MIT
// hamilton/euler.hpp - Euler and fixed (Tait-Bryan) angles: all 12 axis sequences,
// intrinsic and extrinsic.
//
// Conventions, exactly SciPy's Rotation.from_euler / as_euler: angles[i] belongs to the
// i-th letter of the sequence. Intrinsic rotations are about the moving axes, extrinsic
// about the fixed ones: intrinsic XYZ (a, b, c) is R = Rx(a) Ry(b) Rz(c); extrinsic XYZ
// (a, b, c) is R = Rz(c) Ry(b) Rx(a) (so intrinsic ABC (a, b, c) equals extrinsic CBA
// (c, b, a)). Canonical ranges: first and third angles in (-pi, pi]; the middle angle in
// [-pi/2, pi/2] for Tait-Bryan sequences (three different axes) and [0, pi] for proper
// Euler sequences (first axis == third axis). At exact gimbal lock (middle angle at an end
// of its range) only the sum or difference of the outer angles is defined: as SciPy, the
// third angle is 0 and the first takes the whole coupled rotation.
//
// to_euler is the direct quaternion method of Bernardes and Viollet (PLoS ONE 17(11),
// 2022): the middle angle is 2 atan2(hypot(c, d), hypot(a, b)) and the outer angles are the
// half-sum and half-difference atan2(b, a), atan2(d, c), so no acos or asin appears and,
// unlike SciPy (which treats anything within 1e-7 rad of the lock as locked), only the
// lock to rounding (one component pair within eps, relative, of zero) is treated as
// locked: from_euler(to_euler(q)) == q to a few ulp arbitrarily close to it.
#ifndef HAMILTON_EULER_HPP
#define HAMILTON_EULER_HPP

#include <array>
#include <limits>
#include <type_traits>

#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The twelve axis sequences: six Tait-Bryan (three different axes), six proper Euler.
enum class EulerAxes : int { XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ };

/// Intrinsic: about the moving (body) axes. Extrinsic: about the fixed (world) axes.
enum class EulerFrame : int { intrinsic, extrinsic };

namespace detail {
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> euler_to_quaternion(const Vector3<T>& angles,
                                                                     EulerAxes seq,
                                                                     EulerFrame frame) noexcept;
template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> quaternion_to_euler(const UnitQuaternion<T>& q,
                                                              EulerAxes seq,
                                                              EulerFrame frame) noexcept;
}  // namespace detail

/// The rotation with the given Euler or fixed angles, in SciPy's conventions:
/// intrinsic XYZ (a, b, c) is Rx(a) Ry(b) Rz(c), extrinsic XYZ (a, b, c) is
/// Rz(c) Ry(b) Rx(a); angles[i] belongs to the i-th letter. Any finite angles; NaN gives
/// NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_euler(const Vector3<T>& angles, EulerAxes seq,
                                                            EulerFrame frame) noexcept {
  return detail::euler_to_quaternion(angles, seq, frame);
}

/// from_euler of an Eigen 3-vector expression of angles (the scalar is deduced from it).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto from_euler(const E& angles, EulerAxes seq, EulerFrame frame) noexcept {
  return from_euler(Vector3(angles), seq, frame);
}

/// The canonical Euler angles of q: first and third in (-pi, pi], middle in
/// [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler); at exact gimbal lock the third is
/// 0. from_euler(to_euler(q)) is q (or -q) to a few ulp for every q, also near the lock.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> to_euler(const UnitQuaternion<T>& q,
                                                                 EulerAxes seq,
                                                                 EulerFrame frame) noexcept {
  return detail::quaternion_to_euler(q, seq, frame);
}

/// The rotation with Davenport angles about the axes n1, n2, n3 (need not be unit; they are
/// normalised): intrinsic (a, b, c) is R_n1(a) R_n2(b) R_n3(c), extrinsic (a, b, c) is
/// R_n3(c) R_n2(b) R_n1(a), as from_euler (which is the case of coordinate axes). The
/// product is defined for any axes, so from_davenport does not check perpendicularity
/// (to_davenport needs it). A zero axis contributes the identity; NaN gives all NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_davenport(
    const Vector3<T>& angles, const std::array<Vector3<T>, 3>& axes, EulerFrame frame) noexcept {
  const auto q1 = UnitQuaternion<T>::from_axis_angle(axes[0], angles[0]);
  const auto q2 = UnitQuaternion<T>::from_axis_angle(axes[1], angles[1]);
  const auto q3 = UnitQuaternion<T>::from_axis_angle(axes[2], angles[2]);
  const UnitQuaternion<T> q = frame == EulerFrame::intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
  return UnitQuaternion<T>(q.quaternion());
}

/// from_davenport of an Eigen 3-vector expression of angles (the scalar is deduced from it;
/// the axes may be Eigen vectors too: `{n1, n2, n3}` converts).
template <class E>
requires hamilton::detail::EigenVector3Args<E>
[[nodiscard]] auto from_davenport(const E& angles,
                                  const std::array<Vector3<typename E::Scalar>, 3>& axes,
                                  EulerFrame frame) noexcept {
  return from_davenport(Vector3(angles), axes, frame);
}

// The conversions: the axes of each sequence, the elementary rotations, and the method of
// Bernardes and Viollet.
namespace detail {

struct AxisTriple {
  int first, second, third;  // 0 = x, 1 = y, 2 = z, in the order of the sequence's letters
};

HAMILTON_HOST_DEVICE constexpr AxisTriple axes_of(EulerAxes seq) noexcept {
  switch (seq) {
    case EulerAxes::XYZ:
      return {0, 1, 2};
    case EulerAxes::XZY:
      return {0, 2, 1};
    case EulerAxes::YXZ:
      return {1, 0, 2};
    case EulerAxes::YZX:
      return {1, 2, 0};
    case EulerAxes::ZXY:
      return {2, 0, 1};
    case EulerAxes::ZYX:
      return {2, 1, 0};
    case EulerAxes::XYX:
      return {0, 1, 0};
    case EulerAxes::XZX:
      return {0, 2, 0};
    case EulerAxes::YXY:
      return {1, 0, 1};
    case EulerAxes::YZY:
      return {1, 2, 1};
    case EulerAxes::ZXZ:
      return {2, 0, 2};
    case EulerAxes::ZYZ:
      return {2, 1, 2};
  }
  return {0, 1, 2};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> elementary(int axis, T angle) noexcept {
  const auto sc = math::sin_cos(angle / T(2));
  Vector3<T> v;
  v[static_cast<std::size_t>(axis)] = sc.sin;
  return UnitQuaternion<T>::unchecked(Quaternion<T>{sc.cos, v});
}

// Into (-pi, pi]: atan2 sums and differences lie in [-2 pi, 2 pi].
template <class T>
HAMILTON_HOST_DEVICE constexpr T wrap_angle(T a) noexcept {
  const T pi = math::constants<T>::pi();
  const T two_pi = T(2) * math::constants<T>::pi();
  if (a > pi) a -= two_pi;
  if (a <= -pi) a += two_pi;
  return a;
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T hypot2(T a, T b) noexcept {
  return Vector3<T>{a, b, T(0)}.norm();
}

template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> euler_to_quaternion(const Vector3<T>& angles,
                                                                     EulerAxes seq,
                                                                     EulerFrame frame) noexcept {
  const detail::AxisTriple ax = detail::axes_of(seq);
  const UnitQuaternion<T> q1 = detail::elementary(ax.first, angles[0]);
  const UnitQuaternion<T> q2 = detail::elementary(ax.second, angles[1]);
  const UnitQuaternion<T> q3 = detail::elementary(ax.third, angles[2]);
  // Intrinsic: R = R1 R2 R3 (each later rotation about the already moved axes);
  // extrinsic: R = R3 R2 R1 (the first rotation is applied first, about fixed axes).
  const UnitQuaternion<T> q = frame == EulerFrame::intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
  return UnitQuaternion<T>(q.quaternion());
}

// The outer angles of the proper sequence (x, y, x) whose quaternion in the rotated frame
// is (a, b, c, d), with r_ab = |(a, b)| and r_cd = |(c, d)|: the extrinsic first and third
// angles half_sum -+ half_diff, from atan2(b, a) and atan2(d, c). At the lock one of the
// pairs vanishes. Within eps of it (relative), the other pair carries the whole rotation to
// rounding, so it is treated as locked: the result then matches SciPy's convention for
// rotations built at the lock in floating point, and the round trip is still q to rounding.
// Locked, only first + third (or third - first) is defined: SciPy's choice, the user's
// third angle 0 (the extrinsic third, or the intrinsic form's extrinsic first).
template <class T>
struct OuterAngles {
  T first, third;
  bool locked;
};
template <class T>
HAMILTON_HOST_DEVICE constexpr OuterAngles<T> outer_angles(T a, T b, T c, T d, T r_ab, T r_cd,
                                                           bool extrinsic) noexcept {
  const T half_sum = math::atan2(b, a);
  const T half_diff = math::atan2(d, c);
  const T eps = math::constants<T>::epsilon();
  const bool locked_sum = r_cd <= eps * r_ab;   // middle at 0 (proper) / -pi/2 (TB)
  const bool locked_diff = r_ab <= eps * r_cd;  // middle at pi (proper) / +pi/2 (TB)
  if (!(locked_sum || locked_diff)) return {half_sum - half_diff, half_sum + half_diff, false};
  const T coupled = locked_sum ? T(2) * half_sum : T(2) * half_diff;
  if (extrinsic) return {locked_sum ? coupled : -coupled, T(0), true};
  return {T(0), coupled, true};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr Vector3<T> quaternion_to_euler(const UnitQuaternion<T>& q,
                                                              EulerAxes seq,
                                                              EulerFrame frame) noexcept {
  const detail::AxisTriple ax = detail::axes_of(seq);
  const bool extrinsic = frame == EulerFrame::extrinsic;
  // Work on the extrinsic form: intrinsic (a1, a2, a3) with angles (x, y, z) is extrinsic
  // (a3, a2, a1) with angles (z, y, x).
  const int i = extrinsic ? ax.first : ax.third;
  const int j = ax.second;
  const bool proper = ax.first == ax.third;
  const int k = proper ? 3 - i - j : (extrinsic ? ax.third : ax.first);
  const int parity = (i - j) * (j - k) * (k - i) / 2;  // exact: the product is +-2
  const T sign = static_cast<T>(parity);               // +1 cyclic, -1 not
  const T qw = q.w();
  const T qi = q.data()[i];
  const T qj = q.data()[j];
  const T qk = q.data()[k] * sign;
  T a, b, c, d;
  if (proper) {
    a = qw;
    b = qi;
    c = qj;
    d = qk;
  } else {
    // Rotating the frame turns the Tait-Bryan sequence into a proper one whose middle
    // angle is larger by pi/2 (Bernardes and Viollet, section 2.2).
    a = qw - qj;
    b = qi + qk;
    c = qj + qw;
    d = qk - qi;
  }
  const T r_ab = detail::hypot2(a, b);
  const T r_cd = detail::hypot2(c, d);
  T middle;
  if (proper) {
    middle = T(2) * math::atan2(r_cd, r_ab);  // in [0, pi]
  } else {
    // 2 atan2(r_cd, r_ab) - pi/2 = atan2(r_cd^2 - r_ab^2, 2 r_ab r_cd), and
    // r_cd^2 - r_ab^2 = 4 (qw qj - qi qk): no cancellation for small middle angles.
    middle = math::atan2(T(2) * detail::diff_of_products(qw, qj, qi, qk), r_ab * r_cd);
  }
  const OuterAngles<T> outer = outer_angles(a, b, c, d, r_ab, r_cd, extrinsic);
  T e1 = outer.first, e3 = outer.third;  // the extrinsic first and third angles
  if (!proper) e3 *= sign;
  e1 = detail::wrap_angle(e1);
  e3 = detail::wrap_angle(e3);
  return extrinsic ? Vector3<T>{e1, middle, e3} : Vector3<T>{e3, middle, e1};
}

}  // namespace detail

/// The canonical Davenport angles of q about the axes n1, n2, n3 (normalised here), which
/// must satisfy n1 _|_ n2 and n2 _|_ n3 to 16 eps (HAMILTON_ASSERT; past it, all NaN, as for
/// a zero, infinite or NaN axis). With lambda in (-pi, pi] the angle about n2 from n1 to n3
/// (for intrinsic sequences the axes are taken in reverse, n3 to n1): the first and third
/// angles are in (-pi, pi] and the middle angle in [lambda, lambda + pi] for lambda <= 0,
/// [lambda - pi, lambda] for lambda > 0 (the half-length-pi interval that holds 0), which
/// for coordinate axes is to_euler's [0, pi] (proper) or [-pi/2, pi/2] (Tait-Bryan). At
/// gimbal lock (middle angle at an end of its range, to rounding) the third angle is 0, as
/// to_euler. The middle angle is accurate to a few eps absolute (to_euler's Tait-Bryan
/// middle angle is accurate to a few eps relative, which near 0 is better).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> to_davenport(
    const UnitQuaternion<T>& q, const std::type_identity_t<std::array<Vector3<T>, 3>>& axes,
    EulerFrame frame) noexcept {
  const bool extrinsic = frame == EulerFrame::extrinsic;
  // The extrinsic form: intrinsic (n1, n2, n3) with angles (a, b, c) is extrinsic
  // (n3, n2, n1) with angles (c, b, a).
  const Vector3<T> e1 = (extrinsic ? axes[0] : axes[2]).normalized();
  const Vector3<T> e2 = axes[1].normalized();
  const Vector3<T> e3 = (extrinsic ? axes[2] : axes[0]).normalized();
  const T tol = T(16) * math::constants<T>::epsilon();
  const bool valid = e1.squared_norm() > T(0.5) && e2.squared_norm() > T(0.5) &&
                     e3.squared_norm() > T(0.5) && math::abs(e1.dot(e2)) <= tol &&
                     math::abs(e2.dot(e3)) <= tol;
  HAMILTON_ASSERT(valid, "to_davenport: the axes must be nonzero with n1 _|_ n2 and n2 _|_ n3");
  if (!valid || math::detail::is_nan(q.w())) {
    const T nan = math::constants<T>::quiet_nan();
    return {nan, nan, nan};
  }
  const Vector3<T> e12 = e1.cross(e2);
  // e3 = R_e2(lambda) e1, lambda in (-pi, pi]: atan2 gives -pi for n3 = -n1 with a -0
  // sine, which is taken as pi so that the range does not depend on the sign of a zero.
  T lambda = math::atan2(-e12.dot(e3), e1.dot(e3));
  if (!(lambda > -math::constants<T>::pi())) lambda = math::constants<T>::pi();
  // q' = R_e2(-lambda) q, in the frame (e1, e2, e1 x e2): the proper sequence (x, y, x).
  const auto half = math::sin_cos(lambda / T(2));
  const Quaternion<T> p = Quaternion<T>{half.cos, e2 * (-half.sin)} * q.quaternion();
  const Vector3<T> pv = p.vec();
  const T a = p.w(), b = pv.dot(e1), c = pv.dot(e2), d = pv.dot(e12);
  const T r_ab = detail::hypot2(a, b);
  const T r_cd = detail::hypot2(c, d);
  const T beta = T(2) * math::atan2(r_cd, r_ab);  // in [0, pi]
  // The lock rule of to_euler. The outer half turns of the lambda > 0 form below do not
  // change a locked coupled angle, so they are added only when not locked.
  const detail::OuterAngles<T> outer = detail::outer_angles(a, b, c, d, r_ab, r_cd, extrinsic);
  T x1 = outer.first, x3 = outer.third;  // the extrinsic first and third angles
  T middle = beta + lambda;
  if (lambda > T(0)) {
    // The other solution: R_e1(x3 + pi) R_e2(-beta) R_e1(x1 + pi) is the same rotation
    // (the half turn about e1 reverses e2), with the middle angle lambda - beta.
    middle = lambda - beta;
    if (!outer.locked) {
      x1 += math::constants<T>::pi();
      x3 += math::constants<T>::pi();
    }
  }
  x1 = detail::wrap_angle(detail::wrap_angle(x1));
  x3 = detail::wrap_angle(detail::wrap_angle(x3));
  return extrinsic ? Vector3<T>{x1, middle, x3} : Vector3<T>{x3, middle, x1};
}

}  // namespace hamilton

#endif  // HAMILTON_EULER_HPP
