// hamilton_bench: hamilton against its peers, measured in the same run.
//
// So far (issue 4): Slerp. Each iteration interpolates all N = 1024 prepared pairs of
// random rotations, each at its own random t in [0, 1] (the data fits L1), into an output
// array, so the numbers are throughput per slerp; items_per_second is the figure to
// compare. The same seeded data for every contender. DoNotOptimize on the output's address
// and ClobberMemory after the loop keep the stores (and so the work) alive: without them
// Clang deletes the whole Eigen loop, whose output is never read.
#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <hamilton/hamilton.hpp>

namespace {

constexpr std::size_t n_pairs = 1024;

template <class T>
struct SlerpData {
  std::vector<hamilton::UnitQuaternion<T>> a, b;
  std::vector<Eigen::Quaternion<T>> ea, eb;
  std::vector<T> t;
  SlerpData() {
    std::mt19937_64 g(20261213);
    std::uniform_real_distribution<T> u(T(0), T(1));
    for (std::size_t i = 0; i < n_pairs; ++i) {
      a.push_back(hamilton::UnitQuaternion<T>::random(g));
      b.push_back(hamilton::UnitQuaternion<T>::random(g));
      ea.push_back(a.back().to_eigen());
      eb.push_back(b.back().to_eigen());
      t.push_back(u(g));
    }
  }
};

template <class T>
const SlerpData<T>& slerp_data() {
  static const SlerpData<T> data;
  return data;
}

template <class T>
void Slerp_Hamilton(benchmark::State& state) {
  const auto& d = slerp_data<T>();
  std::vector<hamilton::UnitQuaternion<T>> out(n_pairs);
  for (auto _ : state) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n_pairs; ++i) out[i] = hamilton::slerp(d.a[i], d.b[i], d.t[i]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n_pairs));
}

template <class T>
void Slerp_HamiltonBatch(benchmark::State& state) {
  const auto& d = slerp_data<T>();
  std::vector<hamilton::UnitQuaternion<T>> out(n_pairs);
  for (auto _ : state) {
    benchmark::DoNotOptimize(out.data());
    hamilton::batch::slerp<T>(d.a, d.b, d.t, out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n_pairs));
}

template <class T>
void Slerp_Eigen(benchmark::State& state) {
  const auto& d = slerp_data<T>();
  std::vector<Eigen::Quaternion<T>> out(n_pairs);
  for (auto _ : state) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n_pairs; ++i) out[i] = d.ea[i].slerp(d.t[i], d.eb[i]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n_pairs));
}

BENCHMARK_TEMPLATE(Slerp_Hamilton, float);
BENCHMARK_TEMPLATE(Slerp_HamiltonBatch, float);
BENCHMARK_TEMPLATE(Slerp_Eigen, float);
BENCHMARK_TEMPLATE(Slerp_Hamilton, double);
BENCHMARK_TEMPLATE(Slerp_HamiltonBatch, double);
BENCHMARK_TEMPLATE(Slerp_Eigen, double);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("hamilton_flags", HAMILTON_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
