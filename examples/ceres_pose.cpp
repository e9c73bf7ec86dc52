// A rotation from point correspondences with Ceres Solver (built when Ceres is found): the
// cost functor and the problem between the markers are docs/ceres.md's code, verbatim
// (CTest's example_ceres_page_matches checks it). main() makes 50 noisy correspondences
// b = R a + noise for a rotation R of 2.5 rad, solves, and checks the result twice: against
// the closed-form least-squares optimum of the same cost (align_vectors, Davenport's
// q-method), and against the truth. It exits non-zero if either check fails.
#include <cmath>
#include <cstdio>
#include <random>
#include <span>

// docs/ceres.md begin
#include <array>
#include <vector>

#include <ceres/ceres.h>

#include <hamilton/ceres.hpp>
#include <hamilton/hamilton.hpp>

using hamilton::UnitQuaternion;
using hamilton::Vector3;

// One correspondence: the residual R a - b, for the rotation R in the parameter block. The
// block holds x, y, z, w (hamilton's and Eigen's order), read by from_storage.
struct PointError {
  Vector3<double> a, b;
  template <class T>  // double, or ceres::Jet for the derivatives
  bool operator()(const T* q, T* residual) const {
    const UnitQuaternion<T> R = UnitQuaternion<T>::from_storage(q);
    const Vector3<T> aT{T(a.x()), T(a.y()), T(a.z())};
    const Vector3<T> bT{T(b.x()), T(b.y()), T(b.z())};
    (R * aT - bT).to_storage(residual);  // R * aT rotates aT, as q p q^-1
    return true;
  }
};

// The rotation R that minimises sum |R a_i - b_i|^2, started from the identity.
UnitQuaternion<double> estimate_rotation(const std::vector<Vector3<double>>& a,
                                         const std::vector<Vector3<double>>& b) {
  std::array<double, 4> q{};  // the parameter block: x, y, z, w
  UnitQuaternion<double>::identity().to_storage(q);
  ceres::Problem problem;  // owns the cost functions and the manifold
  for (std::size_t i = 0; i < a.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PointError, 3, 4>(new PointError{a[i], b[i]}), nullptr,
        q.data());
  }
  // hamilton's manifold keeps the block unit; not ceres::QuaternionManifold (w first).
  problem.SetManifold(q.data(), new hamilton::UnitQuaternionManifold);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return UnitQuaternion<double>::from_storage(q);
}
// docs/ceres.md end

int main() {
  const auto truth = UnitQuaternion<double>::from_axis_angle(Vector3<double>{1, -2, 0.5}, 2.5);
  constexpr double sigma = 0.01;  // per component
  std::mt19937_64 g(20260123);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Vector3<double>> a, b;
  for (int i = 0; i < 50; ++i) {
    const double x = u(g), y = u(g), z = u(g);  // in this order on every compiler
    a.emplace_back(x, y, z);
    b.push_back(truth * a.back() + Vector3<double>{noise(g), noise(g), noise(g)});
  }

  const UnitQuaternion<double> R = estimate_rotation(a, b);
  // The same cost's optimum in closed form: align_vectors(b, a) takes a to b.
  const UnitQuaternion<double> best = hamilton::align_vectors(std::span<const Vector3<double>>(b),
                                                              std::span<const Vector3<double>>(a))
                                          .rotation;
  const double to_best = hamilton::so3::minus(R, best).norm();
  const double to_truth = hamilton::so3::minus(R, truth).norm();
  std::printf("estimated rotation %.4f rad from the truth, %.2e rad from the closed-form optimum\n",
              to_truth, to_best);
  // The optimum: the solver stops at relative changes of 1e-14 (8e-11 rad from it here);
  // 1e-6 rad is far more than that, and far less than a misread block (a cost functor
  // using ceres::QuaternionRotatePoint on this x, y, z, w block ends 2.5 rad away). The
  // truth: the optimum's error per axis has standard deviation about
  // sigma / sqrt(sum of (|a|^2 - a_k^2)) = 0.01 / sqrt(50 * 2/3) = 1.7e-3 rad (3.3e-3 rad
  // in length here); 0.02 rad is about 6 times the expected length.
  const bool ok = to_best <= 1e-6 && to_truth <= 0.02;
  std::printf("%s\n", ok ? "recovered" : "FAILED: not the optimum, or too far from the truth");
  return ok ? 0 : 1;
}
