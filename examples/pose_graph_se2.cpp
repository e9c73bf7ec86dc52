// A pose graph on SE(2) with Ceres Solver (built when Ceres is found): 40 poses of a robot
// driving a circle, recovered from noisy relative poses (the odometry chain, closing the
// loop, and 20 loop closures). Every pose is a hamilton::Transform2D block on
// hamilton::Transform2DManifold (storage re, im, tx, ty, as Sophus' SE2); the residuals are
// Log(Z^-1 X_i^-1 X_j) with hamilton's se2 functions on ceres::Jet (tangent order
// (v_x, v_y, theta)). The program checks its own result against the truth it generated and
// exits non-zero if the check fails.
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <ceres/ceres.h>

#include <hamilton/ceres.hpp>
#include <hamilton/hamilton.hpp>

using hamilton::Rotation2D;
using hamilton::Transform2D;
using hamilton::Vector2;
namespace se2 = hamilton::se2;

namespace {

// r = Log(Z^-1 X_i^-1 X_j) / sigma: the error of the measured relative pose Z, in units of
// the noise.
struct RelativePoseError {
  Transform2D<double> z;
  double sigma;
  template <class T>
  bool operator()(const T* xi, const T* xj, T* r) const {
    const auto a = Transform2D<T>::from_storage(xi);
    const auto b = Transform2D<T>::from_storage(xj);
    const se2::Tangent<T> e = se2::minus(se2::between(a, b), z.template cast<T>());
    for (std::size_t k = 0; k < 3; ++k) r[k] = e[k] / T(sigma);
    return true;
  }
};

struct Edge {
  int i, j;
  Transform2D<double> z;
};

double tangent_norm(const se2::Tangent<double>& t) { return std::sqrt(t.squared_norm()); }

}  // namespace

int main() {
  constexpr int n = 40;
  constexpr double sigma = 0.01;
  std::mt19937_64 g(20261225);
  std::normal_distribution<double> noise(0, sigma);

  // The truth: a circle of radius 5, the heading along the tangent.
  std::vector<Transform2D<double>> truth;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / n;
    truth.push_back({Rotation2D<double>::from_angle(a + 3.14159265358979323846 / 2),
                     Vector2<double>{5 * std::cos(a), 5 * std::sin(a)}});
  }
  // Measurements: Z = X_i^-1 X_j Exp(noise), the chain (with the edge that closes the loop)
  // and 20 closures across the loop.
  std::vector<Edge> edges;
  const auto measure = [&](int i, int j) {
    const se2::Tangent<double> e{Vector2<double>{noise(g), noise(g)}, noise(g)};
    edges.push_back(
        {i, j, se2::plus(se2::between(truth[std::size_t(i)], truth[std::size_t(j)]), e)});
  };
  for (int k = 0; k < n; ++k) measure(k, (k + 1) % n);
  for (int k = 0; k < n; k += 2) measure(k, (k + n / 2) % n);

  // Start from dead reckoning along the chain.
  std::vector<std::array<double, 4>> x(n);
  Transform2D<double> pose = truth[0];
  for (int k = 0; k < n; ++k) {
    if (k > 0) pose = pose * edges[std::size_t(k - 1)].z;
    pose.to_storage(x[std::size_t(k)].data());
  }
  const auto worst_error = [&] {
    double worst = 0;
    for (int k = 0; k < n; ++k) {
      const auto xk = Transform2D<double>::from_storage(x[std::size_t(k)].data());
      worst = std::max(worst, tangent_norm(se2::minus(xk, truth[std::size_t(k)])));
    }
    return worst;
  };
  const double worst0 = worst_error();

  ceres::Problem::Options options;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(options);
  hamilton::Transform2DManifold manifold;
  for (const Edge& e : edges) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RelativePoseError, 3, 4, 4>(
                                 new RelativePoseError{e.z, sigma}),
                             nullptr, x[std::size_t(e.i)].data(), x[std::size_t(e.j)].data());
  }
  for (auto& p : x) problem.SetManifold(p.data(), &manifold);
  problem.SetParameterBlockConstant(x[0].data());  // the gauge: pose 0 at the truth

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  const double worst = worst_error();
  // 2 cost: chi-square with 3 (edges - (n - 1)) degrees of freedom at the optimum.
  const double chi2 = 2 * summary.final_cost;
  const double dof = 3.0 * (double(edges.size()) - (n - 1));
  std::printf("%d poses, %zu relative poses (sigma %.3f), %d iterations\n", n, edges.size(), sigma,
              int(summary.iterations.size()) - 1);
  std::printf("worst error against the truth: dead reckoning %.4f, solved %.4f\n", worst0, worst);
  std::printf("chi-square %.1f for %.0f degrees of freedom\n", chi2, dof);

  // Within the noise: the chi-square within 5 standard deviations of its mean, and every
  // pose within 0.2 of the truth (its Log: rotation and translation errors together; the
  // translation error grows with the lever arm of the 5 m radius; measured 0.027), and
  // better than dead reckoning.
  bool ok = summary.IsSolutionUsable() && std::abs(chi2 - dof) <= 5 * std::sqrt(2 * dof);
  ok = ok && worst <= 0.2 && worst < worst0;
  // The blocks stay on the manifold: unit complex numbers.
  for (const auto& p : x) ok = ok && std::abs(p[0] * p[0] + p[1] * p[1] - 1) <= 1e-12;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
