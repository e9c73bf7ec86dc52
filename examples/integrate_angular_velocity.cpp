// Integrate a body's angular velocity into its orientation with the exponential map:
// q(t + dt) = q(t) * exp(omega dt / 2), i.e. q * from_rotation_vector(omega dt), with
// omega in body coordinates. For a constant omega the exact answer is one rotation by
// |omega| t about omega, so the integration error can be read off.
#include <cstdio>

#include <hamilton/hamilton.hpp>

int main() {
  using hamilton::UnitQuaterniond;
  using hamilton::Vector3d;
  const Vector3d omega{0.3, -0.2, 1.1};  // rad/s, body frame
  const double dt = 1e-3;                // 1 kHz, as an IMU
  const int steps = 60000;               // one minute

  UnitQuaterniond q;  // the identity
  const UnitQuaterniond step = from_rotation_vector<double>(omega * dt);
  for (int i = 0; i < steps; ++i) {
    q = q * step;
    if (i % 1000 == 999) q = UnitQuaterniond(q.quaternion());  // renormalise once a second
  }
  const UnitQuaterniond exact = from_rotation_vector<double>(omega * (dt * steps));
  const double error = hamilton::angular_distance(q, exact);
  std::printf("after %d steps of %g s: rotated %.6f rad, error against the closed form %.3g rad\n",
              steps, dt, q.angle(), error);
  std::printf("|q| - 1 = %.3g\n", q.quaternion().norm() - 1);
  return error < 1e-9 ? 0 : 1;
}
