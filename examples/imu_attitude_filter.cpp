// An attitude filter (error-state Kalman filter) driven by an IMU: gyro samples at 100 Hz
// propagate the attitude with the fourth-order integrate_body step; an accelerometer at
// 10 Hz, read as the direction of gravity in the body frame, corrects roll and pitch.
// Heading is not observable from gravity. The error is kept in the world frame,
// truth = Exp(eta) q, so that the unobservable direction is the fixed vertical: with the
// body-frame error truth = q Exp(e) it moves with every correction, and the filter
// becomes overconfident about heading (the known inconsistency of that form; a first
// version of this example showed it, a mean normalised error of 0.28 instead of 3).
// The Jacobians come from so3.hpp: the noise enters through Ad(q+) Jr(phi) (adjoint and
// plus_jacobians), the measurement through the chain act_jacobians(q^-1, g).x
// inverse_jacobian(q) Ad(q)^T. The program checks that the estimate is within its own
// uncertainty and that tilt stays small, and exits non-zero otherwise.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include <Eigen/Dense>

#include <hamilton/hamilton.hpp>

using hamilton::Matrix3;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

namespace {
// The true body rate, rad/s: a slow wobble about a steady turn.
Vector3<double> true_rate(double t) { return {0.3 * std::sin(t), 0.2 * std::cos(0.7 * t), 0.1}; }

Matrix3<double> inverse(const Matrix3<double>& m) {
  const Eigen::Matrix3d inv = m.to_eigen().inverse();
  return inv;
}
struct Run {
  double nees;        // mean of e^T P^-1 e over the last 30 s
  double worst_tilt;  // rad, over the last 30 s
  double heading_sd;  // rad, at the end
};

// One 60 s run: the truth starts at the identity, the filter at an error drawn from its
// initial covariance (0.1 rad per axis).
Run run(std::uint64_t seed) {
  constexpr double dt = 0.01;              // gyro period, s
  constexpr int steps = 6000;              // 60 s
  constexpr int accel_every = 10;          // 10 Hz
  constexpr double sigma_gyro = 2e-3;      // rad/s per sample
  constexpr double sigma_accel = 0.02;     // of the unit gravity direction, per axis
  const Vector3<double> g_world{0, 0, 1};  // "up" as the accelerometer sees it at rest

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  auto noise = [&](double s) { return Vector3<double>{n01(rng), n01(rng), n01(rng)} * s; };

  UnitQuaternion<double> truth;                               // body to world
  UnitQuaternion<double> q = so3::exp(noise(0.1)).inverse();  // truth = Exp(eta) q, eta ~ N(0, P)
  Matrix3<double> p = Matrix3<double>::identity() * (0.1 * 0.1);
  const Matrix3<double> q_gyro = Matrix3<double>::identity() * (sigma_gyro * sigma_gyro);
  const Matrix3<double> r_accel = Matrix3<double>::identity() * (sigma_accel * sigma_accel);

  Vector3<double> w_prev = true_rate(0) + noise(sigma_gyro);
  double nees_sum = 0, worst_tilt = 0;
  int nees_count = 0;
  for (int k = 1; k <= steps; ++k) {
    const double t0 = (k - 1) * dt, t1 = k * dt;
    truth = hamilton::integrate_body(truth, true_rate(t0), true_rate(t1), dt);  // fine enough
    const Vector3<double> w = true_rate(t1) + noise(sigma_gyro);

    // Propagate with the fourth-order step, q <- q Exp(phi), phi its rotation vector. With
    // truth = Exp(eta) q, the world error keeps its value and gains the integrated gyro noise
    // n through Ad(q+) Jr(phi): eta+ = eta - Ad(q+) Jr n.
    const Vector3<double> phi =
        (w_prev + w) * (dt / 2) + hamilton::cross(w_prev, w) * (dt * dt / 12);
    const Matrix3<double> jr = so3::plus_jacobians(q, phi).tau;
    q = hamilton::integrate_body(q, w_prev, w, dt);
    const Matrix3<double> g_noise = so3::adjoint(q) * jr;
    p = p + g_noise * (q_gyro * (dt * dt)) * g_noise.transpose();
    w_prev = w;

    if (k % accel_every == 0) {
      // Measure z = truth^-1 g (gravity in the body frame), predicted h = q^-1 g. Its
      // Jacobian with respect to a body-frame perturbation of q is
      // d(q^-1 g)/d(q^-1) d(q^-1)/dq; a world-frame one is Ad(q) times a body one.
      const Vector3<double> z = (truth.inverse() * g_world + noise(sigma_accel)).normalized();
      const Vector3<double> h = q.inverse() * g_world;
      const Matrix3<double> hj = so3::act_jacobians(q.inverse(), g_world).x *
                                 so3::inverse_jacobian(q) * so3::adjoint(q).transpose();
      const Matrix3<double> s = hj * p * hj.transpose() + r_accel;
      const Matrix3<double> gain = p * hj.transpose() * inverse(s);
      const Vector3<double> d = gain * (z - h);
      q = so3::exp(d) * q;  // the world-frame correction
      p = (Matrix3<double>::identity() - gain * hj) * p;
      p = (p + p.transpose()) * 0.5;
    }

    // The filter's own consistency: e^T P^-1 e for the world error e = Log(truth q^-1),
    // chi-square with 3 degrees of freedom (mean 3) when the filter is right, over the
    // last 30 s; and the tilt error, the angle between the true and estimated "up".
    if (k > steps / 2) {
      const Vector3<double> e = so3::log(truth * q.inverse());
      nees_sum += hamilton::dot(e, inverse(p) * e);
      ++nees_count;
      const Vector3<double> up_true = truth.inverse() * g_world, up_est = q.inverse() * g_world;
      worst_tilt = std::max(worst_tilt, std::atan2(hamilton::cross(up_true, up_est).norm(),
                                                   hamilton::dot(up_true, up_est)));
    }
  }
  return {nees_sum / nees_count, worst_tilt, std::sqrt(p(2, 2))};
}
}  // namespace

int main() {
  // Monte Carlo over 20 runs: a consistent filter has a mean normalised error of 3 (the
  // chi-square mean for 3 degrees of freedom); the mean over 20 runs of 3 000 correlated
  // samples each is within [2, 4] for it (measured spread over master seeds: see
  // docs/lie-groups.md), and an overconfident or overcautious one falls outside.
  constexpr int runs = 20;
  double nees = 0, worst_tilt = 0, heading_sd = 0;
  for (int r = 0; r < runs; ++r) {
    const Run x = run(20261222 + std::uint64_t(r));
    nees += x.nees / runs;
    worst_tilt = std::max(worst_tilt, x.worst_tilt);
    heading_sd = x.heading_sd;
  }
  std::printf(
      "%d runs of 60 s: mean normalised error %.2f (3 if consistent), worst tilt error %.4f rad, "
      "heading standard deviation %.3f rad (unobservable: it only grows)\n",
      runs, nees, worst_tilt, heading_sd);
  const bool ok = nees > 2 && nees < 4 && worst_tilt < 0.005 && heading_sd >= 0.1;
  std::printf("%s\n", ok ? "consistent" : "FAILED: the filter is not consistent");
  return ok ? 0 : 1;
}
