// hamilton_bench_ceres (built when Ceres is found): one rotation-averaging problem solved
// with three manifolds for the orientations, measured in the same run:
//   Solve_HamiltonManifold   hamilton::UnitQuaternionManifold (analytic Jacobians),
//   Solve_CeresManifold      ceres::EigenQuaternionManifold (Ceres' own, analytic),
//   Solve_AutoDiffManifold   ceres::AutoDiffManifold over hamilton::UnitQuaternionPlusMinus.
// The problem: 200 orientations, a chain of relative measurements and 100 loop closures,
// noise 0.02 rad; residuals Log(Z^-1 R_i^-1 R_j) with hamilton's so3 on ceres::Jet
// (autodiff cost functions, the same for all three). Each iteration restarts from the same
// dead-reckoning initial values and solves to convergence; counters give the iterations
// and the final cost. Plus_* time one Plus and its Jacobian per call, over 1024 inputs.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ceres/autodiff_manifold.h>
#include <ceres/ceres.h>

#include <hamilton/ceres.hpp>
#include <hamilton/hamilton.hpp>

namespace {

using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

struct RelativeError {
  UnitQuaternion<double> z;
  template <class T>
  bool operator()(const T* qi, const T* qj, T* r) const {
    const auto ri = UnitQuaternion<T>::from_storage(qi);
    const auto rj = UnitQuaternion<T>::from_storage(qj);
    const auto zt =
        UnitQuaternion<T>::unchecked(Quaternion<T>{T(z.w()), T(z.x()), T(z.y()), T(z.z())});
    const Vector3<T> e = so3::minus(ri.inverse() * rj, zt);
    for (std::size_t k = 0; k < 3; ++k) r[k] = e[k] / T(0.02);
    return true;
  }
};

struct Graph {
  std::vector<std::pair<int, int>> edges;
  std::vector<UnitQuaternion<double>> z;
  std::vector<std::array<double, 4>> start;
  Graph() {
    constexpr int n = 200;
    std::mt19937_64 g(20261223);
    std::normal_distribution<double> noise(0, 0.02), step(0, 0.1);
    std::uniform_int_distribution<int> node(0, n - 1);
    std::vector<UnitQuaternion<double>> truth(n);
    for (int k = 1; k < n; ++k) {
      truth[std::size_t(k)] =
          truth[std::size_t(k - 1)] * so3::exp(Vector3<double>{step(g), step(g), step(g)});
    }
    auto measure = [&](int i, int j) {
      edges.emplace_back(i, j);
      z.push_back(truth[std::size_t(i)].inverse() * truth[std::size_t(j)] *
                  so3::exp(Vector3<double>{noise(g), noise(g), noise(g)}));
    };
    for (int k = 0; k + 1 < n; ++k) measure(k, k + 1);
    while (edges.size() < std::size_t(n - 1 + 100)) {
      const int i = node(g), j = node(g);
      if (std::abs(i - j) > 5) measure(i, j);
    }
    UnitQuaternion<double> q;
    for (int k = 0; k < n; ++k) {
      if (k > 0) q = q * z[std::size_t(k - 1)];
      q.to_storage(start.emplace_back());
    }
  }
};
const Graph& graph() {
  static const Graph g;
  return g;
}

void solve(benchmark::State& s, ceres::Manifold& manifold) {
  const Graph& gr = graph();
  double iterations = 0, cost = 0;
  for (auto _ : s) {
    s.PauseTiming();
    std::vector<std::array<double, 4>> x = gr.start;
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (std::size_t e = 0; e < gr.edges.size(); ++e) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<RelativeError, 3, 4, 4>(new RelativeError{gr.z[e]}),
          nullptr, x[std::size_t(gr.edges[e].first)].data(),
          x[std::size_t(gr.edges[e].second)].data());
    }
    for (auto& p : x) problem.SetManifold(p.data(), &manifold);
    problem.SetParameterBlockConstant(x[0].data());
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.function_tolerance = 1e-10;
    so.num_threads = 1;
    ceres::Solver::Summary summary;
    s.ResumeTiming();
    ceres::Solve(so, &problem, &summary);
    benchmark::DoNotOptimize(x.data());
    iterations = double(summary.iterations.size() - 1);
    cost = summary.final_cost;
  }
  s.counters["iterations"] = iterations;
  s.counters["final_cost"] = cost;
}

void Solve_HamiltonManifold(benchmark::State& s) {
  hamilton::UnitQuaternionManifold m;
  solve(s, m);
}
void Solve_CeresManifold(benchmark::State& s) {
  ceres::EigenQuaternionManifold m;
  solve(s, m);
}
void Solve_AutoDiffManifold(benchmark::State& s) {
  ceres::AutoDiffManifold<hamilton::UnitQuaternionPlusMinus, 4, 3> m;
  solve(s, m);
}
BENCHMARK(Solve_HamiltonManifold)->Unit(benchmark::kMillisecond);
BENCHMARK(Solve_CeresManifold)->Unit(benchmark::kMillisecond);
BENCHMARK(Solve_AutoDiffManifold)->Unit(benchmark::kMillisecond);

// Plus and PlusJacobian, the two calls the solver makes per parameter block and step.
void plus(benchmark::State& s, const ceres::Manifold& manifold) {
  std::mt19937_64 g(7);
  std::normal_distribution<double> n(0, 0.1);
  std::vector<std::array<double, 4>> x;
  std::vector<std::array<double, 3>> d;
  for (int i = 0; i < 1024; ++i) {
    const auto q = UnitQuaternion<double>::random(g);
    q.to_storage(x.emplace_back());
    d.push_back({n(g), n(g), n(g)});
  }
  std::vector<std::array<double, 16>> out(x.size());
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      manifold.Plus(x[i].data(), d[i].data(), out[i].data());
      manifold.PlusJacobian(x[i].data(), out[i].data() + 4);
    }
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(std::int64_t(s.iterations()) * std::int64_t(x.size()));
}
void Plus_HamiltonManifold(benchmark::State& s) { plus(s, hamilton::UnitQuaternionManifold{}); }
void Plus_CeresManifold(benchmark::State& s) { plus(s, ceres::EigenQuaternionManifold{}); }
void Plus_AutoDiffManifold(benchmark::State& s) {
  plus(s, ceres::AutoDiffManifold<hamilton::UnitQuaternionPlusMinus, 4, 3>{});
}
BENCHMARK(Plus_HamiltonManifold);
BENCHMARK(Plus_CeresManifold);
BENCHMARK(Plus_AutoDiffManifold);

}  // namespace

BENCHMARK_MAIN();
