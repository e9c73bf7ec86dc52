// hamilton_bench: hamilton against its peers, measured in the same run.
//
// Families (more to come with issue 5): Compose, ComposeChain, Rotate, ToMatrix,
// FromMatrix, Normalize and Slerp, each for float and double.
//
// Compose, Rotate, ToMatrix, FromMatrix, Normalize: each iteration applies the operation
// to all N = 1024 prepared random inputs (fits L1) and writes the results to an array;
// items_per_second is per operation. ComposeChain: one dependent chain of N products (the
// latency of one product). Hamilton = hamilton's quaternion, HamiltonMatrix = its Matrix3,
// Eigen = Eigen::Quaternion, EigenMatrix = Eigen::Matrix3.
//
// Slerp: Each iteration interpolates all N = 1024 prepared pairs of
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

// The same random rotations in every form, and a random point per rotation.
template <class T>
struct RotationData {
  std::vector<hamilton::UnitQuaternion<T>> q, r;
  std::vector<hamilton::Matrix3<T>> m, n;
  std::vector<Eigen::Quaternion<T>> eq, er;
  std::vector<Eigen::Matrix<T, 3, 3>> em, en;
  std::vector<hamilton::Vector3<T>> p;
  std::vector<Eigen::Matrix<T, 3, 1>> ep;
  std::vector<hamilton::Quaternion<T>> raw;  // unnormalised, for Normalize
  std::vector<Eigen::Quaternion<T>> eraw;
  RotationData() {
    std::mt19937_64 g(20261214);
    std::uniform_real_distribution<T> u(T(-1), T(1));
    for (std::size_t i = 0; i < n_pairs; ++i) {
      q.push_back(hamilton::UnitQuaternion<T>::random(g));
      r.push_back(hamilton::UnitQuaternion<T>::random(g));
      m.push_back(q.back().to_matrix());
      n.push_back(r.back().to_matrix());
      eq.push_back(q.back().to_eigen());
      er.push_back(r.back().to_eigen());
      em.push_back(eq.back().toRotationMatrix());
      en.push_back(er.back().toRotationMatrix());
      p.push_back(hamilton::Vector3<T>{u(g), u(g), u(g)});
      ep.push_back(p.back().to_eigen());
      raw.push_back(hamilton::Quaternion<T>{u(g), u(g), u(g), u(g)} * T(3));
      eraw.push_back(Eigen::Quaternion<T>(raw.back().w(), raw.back().x(), raw.back().y(), raw.back().z()));
    }
  }
};

template <class T>
const RotationData<T>& rotation_data() {
  static const RotationData<T> data;
  return data;
}

// Runs out[i] = f(i) over all N inputs per iteration, the output kept alive.
template <class Out, class F>
void over_array(benchmark::State& state, F f) {
  std::vector<Out> out(n_pairs);
  for (auto _ : state) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n_pairs; ++i) out[i] = f(i);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n_pairs));
}

// A dependent chain: acc = acc * x[i] over all N inputs per iteration.
template <class Acc, class X>
void chain(benchmark::State& state, const std::vector<X>& x, Acc acc) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < n_pairs; ++i) acc = acc * x[i];
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n_pairs));
}

template <class T>
void Compose_Hamilton(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::UnitQuaternion<T>>(s, [&](std::size_t i) { return d.q[i] * d.r[i]; });
}
template <class T>
void Compose_HamiltonMatrix(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::Matrix3<T>>(s, [&](std::size_t i) { return d.m[i] * d.n[i]; });
}
template <class T>
void Compose_Eigen(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Quaternion<T>>(s, [&](std::size_t i) { return d.eq[i] * d.er[i]; });
}
template <class T>
void Compose_EigenMatrix(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Matrix<T, 3, 3>>(s, [&](std::size_t i) -> Eigen::Matrix<T, 3, 3> { return d.em[i] * d.en[i]; });
}
template <class T>
void ComposeChain_Hamilton(benchmark::State& s) {
  chain(s, rotation_data<T>().q, hamilton::UnitQuaternion<T>{});
}
template <class T>
void ComposeChain_HamiltonMatrix(benchmark::State& s) {
  chain(s, rotation_data<T>().m, hamilton::Matrix3<T>::identity());
}
template <class T>
void ComposeChain_Eigen(benchmark::State& s) {
  chain(s, rotation_data<T>().eq, Eigen::Quaternion<T>::Identity());
}
template <class T>
void ComposeChain_EigenMatrix(benchmark::State& s) {
  chain(s, rotation_data<T>().em, Eigen::Matrix<T, 3, 3>(Eigen::Matrix<T, 3, 3>::Identity()));
}
template <class T>
void Rotate_Hamilton(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::Vector3<T>>(s, [&](std::size_t i) { return d.q[i].rotate(d.p[i]); });
}
template <class T>
void Rotate_HamiltonMatrix(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::Vector3<T>>(s, [&](std::size_t i) { return d.m[i] * d.p[i]; });
}
template <class T>
void Rotate_Eigen(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Matrix<T, 3, 1>>(s, [&](std::size_t i) -> Eigen::Matrix<T, 3, 1> { return d.eq[i] * d.ep[i]; });
}
template <class T>
void Rotate_EigenMatrix(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Matrix<T, 3, 1>>(s, [&](std::size_t i) -> Eigen::Matrix<T, 3, 1> { return d.em[i] * d.ep[i]; });
}
template <class T>
void ToMatrix_Hamilton(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::Matrix3<T>>(s, [&](std::size_t i) { return d.q[i].to_matrix(); });
}
template <class T>
void ToMatrix_Eigen(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Matrix<T, 3, 3>>(s, [&](std::size_t i) -> Eigen::Matrix<T, 3, 3> { return d.eq[i].toRotationMatrix(); });
}
template <class T>
void FromMatrix_Hamilton(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::UnitQuaternion<T>>(s, [&](std::size_t i) { return hamilton::UnitQuaternion<T>::from_matrix(d.m[i]); });
}
template <class T>
void FromMatrix_Eigen(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Quaternion<T>>(s, [&](std::size_t i) { return Eigen::Quaternion<T>(d.em[i]); });
}
template <class T>
void Normalize_Hamilton(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<hamilton::UnitQuaternion<T>>(s, [&](std::size_t i) { return d.raw[i].normalized(); });
}
template <class T>
void Normalize_Eigen(benchmark::State& s) {
  const auto& d = rotation_data<T>();
  over_array<Eigen::Quaternion<T>>(s, [&](std::size_t i) { return d.eraw[i].normalized(); });
}

#define HAMILTON_BENCH_BOTH(f) \
  BENCHMARK_TEMPLATE(f, float);  \
  BENCHMARK_TEMPLATE(f, double)
HAMILTON_BENCH_BOTH(Compose_Hamilton);
HAMILTON_BENCH_BOTH(Compose_HamiltonMatrix);
HAMILTON_BENCH_BOTH(Compose_Eigen);
HAMILTON_BENCH_BOTH(Compose_EigenMatrix);
HAMILTON_BENCH_BOTH(ComposeChain_Hamilton);
HAMILTON_BENCH_BOTH(ComposeChain_HamiltonMatrix);
HAMILTON_BENCH_BOTH(ComposeChain_Eigen);
HAMILTON_BENCH_BOTH(ComposeChain_EigenMatrix);
HAMILTON_BENCH_BOTH(Rotate_Hamilton);
HAMILTON_BENCH_BOTH(Rotate_HamiltonMatrix);
HAMILTON_BENCH_BOTH(Rotate_Eigen);
HAMILTON_BENCH_BOTH(Rotate_EigenMatrix);
HAMILTON_BENCH_BOTH(ToMatrix_Hamilton);
HAMILTON_BENCH_BOTH(ToMatrix_Eigen);
HAMILTON_BENCH_BOTH(FromMatrix_Hamilton);
HAMILTON_BENCH_BOTH(FromMatrix_Eigen);
HAMILTON_BENCH_BOTH(Normalize_Hamilton);
HAMILTON_BENCH_BOTH(Normalize_Eigen);

template <class T>
void Slerp_Hamilton(benchmark::State& state) {
  const auto& d = slerp_data<T>();
  over_array<hamilton::UnitQuaternion<T>>(state, [&](std::size_t i) { return hamilton::slerp(d.a[i], d.b[i], d.t[i]); });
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
  over_array<Eigen::Quaternion<T>>(state, [&](std::size_t i) { return d.ea[i].slerp(d.t[i], d.eb[i]); });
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
