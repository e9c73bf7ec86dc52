// SPDX-License-Identifier: MIT
// hamilton/kinematics.hpp - attitude kinematics: the quaternion derivative of a rotating
// frame, the angular velocity from it, and integrators of the angular velocity.
//
// q maps body coordinates to world coordinates (p_world = q p_body q^-1). The body rate
// omega_b (measured by a gyro fixed to the body) and the world rate omega_w = q omega_b q^-1
// give q' = q (0, omega_b) / 2 = (0, omega_w) q / 2 (Sola, "Quaternion kinematics for the
// error-state Kalman filter", 2017, in the Hamilton convention).
#ifndef HAMILTON_KINEMATICS_HPP
#define HAMILTON_KINEMATICS_HPP

#include <type_traits>

#include "hamilton/quaternion.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// q' = q (0, omega) / 2 for the body-frame angular velocity omega.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Quaternion<T> derivative_body(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& omega) noexcept {
  return q.quaternion() * Quaternion<T>{T(0), omega * T(0.5)};
}

/// q' = (0, omega) q / 2 for the world-frame angular velocity omega.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Quaternion<T> derivative_world(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& omega) noexcept {
  return Quaternion<T>{T(0), omega * T(0.5)} * q.quaternion();
}

/// The body-frame angular velocity 2 vec(q^-1 q') of a derivative q' at q. The scalar part
/// of q^-1 q', zero for a true derivative of a unit quaternion, is dropped: this is the
/// rate whose derivative_body is nearest to q'. Round trip: a few eps of |omega|.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> angular_velocity_body(
    const UnitQuaternion<T>& q, const Quaternion<T>& q_dot) noexcept {
  return (q.quaternion().conjugate() * q_dot).vec() * T(2);
}

/// The world-frame angular velocity 2 vec(q' q^-1) of a derivative q' at q.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> angular_velocity_world(
    const UnitQuaternion<T>& q, const Quaternion<T>& q_dot) noexcept {
  return (q_dot * q.quaternion().conjugate()).vec() * T(2);
}

/// The constant body rate that turns q0 into q1 in time dt: Log(q0^-1 q1) / dt, the
/// shorter way (|omega| dt <= pi). dt = 0 gives inf or NaN components, as the division does.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> angular_velocity_body(
    const UnitQuaternion<T>& q0, const UnitQuaternion<T>& q1, std::type_identity_t<T> dt) noexcept {
  return so3::minus(q1, q0) / dt;
}

/// q Exp(omega dt): exact for a constant body rate omega over the step.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> integrate_body(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& omega,
    std::type_identity_t<T> dt) noexcept {
  return q * so3::exp(omega * dt);
}

/// Exp(omega dt) q: exact for a constant world rate omega over the step.
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> integrate_world(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& omega,
    std::type_identity_t<T> dt) noexcept {
  return so3::exp(omega * dt) * q;
}

/// One step for a body rate that varies linearly from omega0 to omega1 over dt: the Magnus
/// expansion to fourth order, q Exp((omega0 + omega1) dt / 2 + dt^2 / 12 omega0 x omega1).
/// The cross-product term is the coning correction (Savage, "Strapdown inertial navigation
/// integration algorithm design", 1998); without it the step is second order. For a rate
/// that is linear in time the global error is O(dt^4). For any other smooth rate sampled at
/// the step ends it is O(dt^2): the trapezoidal integral of the rate errs by O(dt^3) per
/// step (tests/kinematics_test.cpp measures both orders).
template <class T>
[[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> integrate_body(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& omega0,
    const std::type_identity_t<Vector3<T>>& omega1, std::type_identity_t<T> dt) noexcept {
  const Vector3<T> phi =
      (omega0 + omega1) * (dt / T(2)) + cross(omega0, omega1) * (dt * dt / T(12));
  return q * so3::exp(phi);
}

}  // namespace hamilton

#endif  // HAMILTON_KINEMATICS_HPP
