// Rotation averaging with Ceres Solver (built when Ceres is found): recover 100 absolute
// orientations from 149 noisy relative rotations (a chain and 50 loop closures), as in
// pose-graph SLAM. Residuals are written with hamilton's so3 functions on ceres::Jet;
// every orientation lives on hamilton::UnitQuaternionManifold. The program checks its
// own result against the truth it generated and exits non-zero if the check fails.
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <ceres/ceres.h>

#include <hamilton/ceres.hpp>
#include <hamilton/hamilton.hpp>

using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

namespace {

// r = Log(Z^-1 R_i^-1 R_j) / sigma: the error of the measured relative rotation Z, in units
// of the noise. Parameters: R_i and R_j as (x, y, z, w).
struct RelativeRotationError {
  UnitQuaternion<double> z;
  double sigma;
  template <class T>
  bool operator()(const T* qi, const T* qj, T* r) const {
    const auto ri = UnitQuaternion<T>::from_storage(qi);
    const auto rj = UnitQuaternion<T>::from_storage(qj);
    const auto zt =
        UnitQuaternion<T>::unchecked(Quaternion<T>{T(z.w()), T(z.x()), T(z.y()), T(z.z())});
    const Vector3<T> e = so3::minus(ri.inverse() * rj, zt);
    for (std::size_t k = 0; k < 3; ++k) r[k] = e[k] / T(sigma);
    return true;
  }
};

struct Edge {
  int i, j;
  UnitQuaternion<double> z;
};

double angle(const UnitQuaternion<double>& a, const UnitQuaternion<double>& b) {
  return so3::minus(a, b).norm();
}

}  // namespace

int main() {
  constexpr int n = 100;
  constexpr int closures = 50;
  constexpr double sigma = 0.02;  // rad, per axis
  std::mt19937_64 g(20261222);
  std::normal_distribution<double> noise(0, sigma);
  std::uniform_int_distribution<int> node(0, n - 1);

  // The truth: a smooth path of orientations (a slowly turning body).
  std::vector<UnitQuaternion<double>> truth(n);
  for (int k = 1; k < n; ++k) {
    truth[std::size_t(k)] =
        truth[std::size_t(k - 1)] * so3::exp(Vector3<double>{0.1, 0.05 * std::sin(0.1 * k), 0.03});
  }
  // Measurements Z = R_i^-1 R_j Exp(noise): the chain, then loop closures.
  std::vector<Edge> edges;
  auto measure = [&](int i, int j) {
    const Vector3<double> e{noise(g), noise(g), noise(g)};
    edges.push_back({i, j, truth[std::size_t(i)].inverse() * truth[std::size_t(j)] * so3::exp(e)});
  };
  for (int k = 0; k + 1 < n; ++k) measure(k, k + 1);
  while (int(edges.size()) < n - 1 + closures) {
    const int i = node(g), j = node(g);
    if (std::abs(i - j) > 5) measure(i, j);
  }

  // Start from the chain of measurements (dead reckoning), which drifts.
  std::vector<std::array<double, 4>> x(n);
  UnitQuaternion<double> q = truth[0];
  for (int k = 0; k < n; ++k) {
    if (k > 0) q = q * edges[std::size_t(k - 1)].z;
    q.to_storage(x[std::size_t(k)]);
  }
  auto errors = [&](double& rms, double& worst) {
    double s = 0;
    worst = 0;
    for (int k = 0; k < n; ++k) {
      const auto& p = x[std::size_t(k)];
      const double a = angle(UnitQuaternion<double>::from_storage(p), truth[std::size_t(k)]);
      s += a * a;
      worst = std::max(worst, a);
    }
    rms = std::sqrt(s / n);
  };
  double rms0, worst0;
  errors(rms0, worst0);

  ceres::Problem::Options options;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(options);
  hamilton::UnitQuaternionManifold manifold;
  for (const Edge& e : edges) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RelativeRotationError, 3, 4, 4>(
                                 new RelativeRotationError{e.z, sigma}),
                             nullptr, x[std::size_t(e.i)].data(), x[std::size_t(e.j)].data());
  }
  for (auto& p : x) problem.SetManifold(p.data(), &manifold);
  problem.SetParameterBlockConstant(x[0].data());  // the gauge: node 0 at the truth

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  double rms, worst;
  errors(rms, worst);
  // 2 cost = sum of squared normalised residuals: chi-square with 3 (edges - (n - 1))
  // degrees of freedom at the optimum, mean 150 and standard deviation sqrt(300) = 17.3.
  const double chi2 = 2 * summary.final_cost;
  const double dof = 3.0 * (double(edges.size()) - (n - 1));
  std::printf("%d orientations, %zu relative measurements (sigma %.3f rad), %d iterations\n", n,
              edges.size(), sigma, int(summary.iterations.size()) - 1);
  std::printf(
      "error against the truth: dead reckoning rms %.4f max %.4f rad; solved rms %.4f max %.4f "
      "rad\n",
      rms0, worst0, rms, worst);
  std::printf("chi-square %.1f for %.0f degrees of freedom\n", chi2, dof);

  bool ok = summary.IsSolutionUsable();
  // Within the noise: the chi-square within 5 standard deviations of its mean, and every
  // orientation within 5 sigma sqrt(3 k) of the truth (the bound of a chain of k noisy
  // steps from node 0; the loop closures only tighten it).
  ok = ok && std::abs(chi2 - dof) <= 5 * std::sqrt(2 * dof);
  for (int k = 1; k < n; ++k) {
    const auto& p = x[std::size_t(k)];
    const double a = angle(UnitQuaternion<double>::from_storage(p), truth[std::size_t(k)]);
    ok = ok && a <= 5 * sigma * std::sqrt(3.0 * k);
  }
  ok = ok && rms < rms0 / 2;  // the loop closures undo most of the dead-reckoning drift
  std::printf("%s\n", ok ? "recovered within the noise" : "FAILED: not within the noise");
  return ok ? 0 : 1;
}
