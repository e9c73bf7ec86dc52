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
// PlusJac_<group>_* and MinusJac_<group>_* do the same for every group's manifold (below).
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

// Every group's manifold: Plus + PlusJacobian and Minus + MinusJacobian per call, over 1024
// random elements of the group (its random()) and N(0, 0.1) tangents, hamilton's analytic
// LieGroupManifold<G> against ceres::AutoDiffManifold of the same functor
// (LieGroupPlusMinus<G>). The SO(3) rows also run Ceres' EigenQuaternionManifold.
template <class G>
struct Inputs {
  static constexpr int A = hamilton::LieGroupManifold<G>::ambient_size;
  static constexpr int N = hamilton::LieGroupManifold<G>::tangent_size;
  std::vector<std::array<double, A>> x, y;
  std::vector<std::array<double, N>> d;
  template <class Draw>
  explicit Inputs(Draw draw) {
    std::mt19937_64 g(11);
    std::normal_distribution<double> n(0, 0.1);
    for (int i = 0; i < 1024; ++i) {
      draw(g).to_storage(x.emplace_back().data());
      auto& di = d.emplace_back();
      for (double& v : di) v = n(g);
      y.emplace_back();
      hamilton::LieGroupManifold<G>{}.Plus(x.back().data(), di.data(), y.back().data());
    }
  }
};
template <class G, class Draw>
void group_plus(benchmark::State& s, const ceres::Manifold& m, Draw draw) {
  const Inputs<G> in(draw);
  std::vector<std::array<double, Inputs<G>::A*(Inputs<G>::N + 1)>> out(in.x.size());
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < in.x.size(); ++i) {
      m.Plus(in.x[i].data(), in.d[i].data(), out[i].data());
      m.PlusJacobian(in.x[i].data(), out[i].data() + Inputs<G>::A);
    }
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(std::int64_t(s.iterations()) * std::int64_t(in.x.size()));
}
template <class G, class Draw>
void group_minus(benchmark::State& s, const ceres::Manifold& m, Draw draw) {
  const Inputs<G> in(draw);
  std::vector<std::array<double, Inputs<G>::N*(Inputs<G>::A + 1)>> out(in.x.size());
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < in.x.size(); ++i) {
      m.Minus(in.y[i].data(), in.x[i].data(), out[i].data());
      m.MinusJacobian(in.x[i].data(), out[i].data() + Inputs<G>::N);
    }
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(std::int64_t(s.iterations()) * std::int64_t(in.x.size()));
}
template <class G>
using AutoDiffOf =
    ceres::AutoDiffManifold<hamilton::LieGroupPlusMinus<G>, Inputs<G>::A, Inputs<G>::N>;

#define HAMILTON_BENCH_GROUP(NAME, NS)                                                             \
  void PlusJac_##NAME##_Hamilton(benchmark::State& s) {                                            \
    group_plus<hamilton::NS::Group>(                                                               \
        s, hamilton::LieGroupManifold<hamilton::NS::Group>{},                                      \
        [](std::mt19937_64& g) { return hamilton::NS::random<double>(g); });                       \
  }                                                                                                \
  void PlusJac_##NAME##_AutoDiff(benchmark::State& s) {                                            \
    group_plus<hamilton::NS::Group>(s, AutoDiffOf<hamilton::NS::Group>{}, [](std::mt19937_64& g) { \
      return hamilton::NS::random<double>(g);                                                      \
    });                                                                                            \
  }                                                                                                \
  void MinusJac_##NAME##_Hamilton(benchmark::State& s) {                                           \
    group_minus<hamilton::NS::Group>(                                                              \
        s, hamilton::LieGroupManifold<hamilton::NS::Group>{},                                      \
        [](std::mt19937_64& g) { return hamilton::NS::random<double>(g); });                       \
  }                                                                                                \
  void MinusJac_##NAME##_AutoDiff(benchmark::State& s) {                                           \
    group_minus<hamilton::NS::Group>(                                                              \
        s, AutoDiffOf<hamilton::NS::Group>{},                                                      \
        [](std::mt19937_64& g) { return hamilton::NS::random<double>(g); });                       \
  }                                                                                                \
  BENCHMARK(PlusJac_##NAME##_Hamilton);                                                            \
  BENCHMARK(PlusJac_##NAME##_AutoDiff);                                                            \
  BENCHMARK(MinusJac_##NAME##_Hamilton);                                                           \
  BENCHMARK(MinusJac_##NAME##_AutoDiff)

HAMILTON_BENCH_GROUP(SO2, so2);
HAMILTON_BENCH_GROUP(SO3, so3);
HAMILTON_BENCH_GROUP(SE2, se2);
HAMILTON_BENCH_GROUP(SE3, se3);
HAMILTON_BENCH_GROUP(Sim3, sim3);
HAMILTON_BENCH_GROUP(SE23, se23);

// Ceres' own SO(3) manifold on the same inputs (its tangent differs: left, half angle; the
// cost per call is what is compared).
void PlusJac_SO3_Ceres(benchmark::State& s) {
  group_plus<so3::Group>(s, ceres::EigenQuaternionManifold{},
                         [](std::mt19937_64& g) { return so3::random<double>(g); });
}
void MinusJac_SO3_Ceres(benchmark::State& s) {
  group_minus<so3::Group>(s, ceres::EigenQuaternionManifold{},
                          [](std::mt19937_64& g) { return so3::random<double>(g); });
}
BENCHMARK(PlusJac_SO3_Ceres);
BENCHMARK(MinusJac_SO3_Ceres);

}  // namespace

BENCHMARK_MAIN();
