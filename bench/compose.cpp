// hamilton_bench: Compose and ComposeChain: products of rotations, quaternion against 3x3 matrix
// (see bench/common.hpp for the conventions of every family).
#include "common.hpp"

namespace hamilton_bench {
namespace {

// ---- Compose: independent products (throughput) ----
template <class T>
void Compose_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return d.q[i] * d.r[i]; }, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(Compose_Hamilton);
template <class T>
void Compose_HamiltonMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<Matrix3<T>>(
      s, d.size(), [&](std::size_t i) { return d.m[i] * d.n[i]; }, ops::matrix_product);
}
HAMILTON_BENCH_SIZES(Compose_HamiltonMatrix);
template <class T>
void Compose_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  const std::size_t n = d.size();
  std::vector<T> w(n), x(n), y(n), z(n);
  const hamilton::batch::QuaternionArrays<const T> a{d.qw.data(), d.qx.data(), d.qy.data(),
                                                     d.qz.data(), n};
  const hamilton::batch::QuaternionArrays<const T> b{d.rw.data(), d.rx.data(), d.ry.data(),
                                                     d.rz.data(), n};
  const hamilton::batch::QuaternionArrays<T> out{w.data(), x.data(), y.data(), z.data(), n};
  for (auto _ : s) {
    benchmark::DoNotOptimize(w.data());
    hamilton::batch::compose<T>(a, b, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(Compose_HamiltonBatch);
template <class T>
void Compose_Eigen(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<Eigen::Quaternion<T>>(
      s, d.size(), [&](std::size_t i) { return d.eq[i] * d.er[i]; }, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(Compose_Eigen);
template <class T>
void Compose_EigenMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<EMat<T>>(
      s, d.size(), [&](std::size_t i) -> EMat<T> { return d.em[i] * d.en[i]; },
      ops::matrix_product);
}
HAMILTON_BENCH_SIZES(Compose_EigenMatrix);
#if HAMILTON_BENCH_GLM
template <class T>
void Compose_Glm(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<glm::qua<T>>(
      s, d.size(), [&](std::size_t i) { return d.gq[i] * d.gr[i]; }, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(Compose_Glm);
template <class T>
void Compose_GlmMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<glm::mat<3, 3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gm[i] * d.gn[i]; }, ops::matrix_product);
}
HAMILTON_BENCH_SIZES(Compose_GlmMatrix);
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Compose_Qvm(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<boost::qvm::quat<T>>(
      s, d.size(), [&](std::size_t i) { return d.vq[i] * d.vr[i]; }, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(Compose_Qvm);
#endif

// ---- ComposeChain: one dependent chain (latency) ----
template <class T>
void ComposeChain_Hamilton(benchmark::State& s) {
  chain(s, data<T>(arg(s)).q, UnitQuaternion<T>{}, ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_Hamilton);
template <class T>
void ComposeChain_HamiltonMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).m, Matrix3<T>::identity(), ops::matrix_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_HamiltonMatrix);
template <class T>
void ComposeChain_Eigen(benchmark::State& s) {
  chain(s, data<T>(arg(s)).eq, Eigen::Quaternion<T>::Identity(), ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_Eigen);
template <class T>
void ComposeChain_EigenMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).em, EMat<T>(EMat<T>::Identity()), ops::matrix_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_EigenMatrix);
#if HAMILTON_BENCH_GLM
template <class T>
void ComposeChain_Glm(benchmark::State& s) {
  chain(s, data<T>(arg(s)).gq, glm::qua<T>(T(1), T(0), T(0), T(0)), ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_Glm);
template <class T>
void ComposeChain_GlmMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).gm, glm::mat<3, 3, T>(T(1)), ops::matrix_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_GlmMatrix);
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void ComposeChain_Qvm(benchmark::State& s) {
  chain(s, data<T>(arg(s)).vq, boost::qvm::quat<T>{{T(1), T(0), T(0), T(0)}},
        ops::quaternion_product);
}
HAMILTON_BENCH_SIZES(ComposeChain_Qvm);
#endif

}  // namespace
}  // namespace hamilton_bench
