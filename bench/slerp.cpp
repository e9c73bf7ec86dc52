// hamilton_bench: Slerp: interpolation (see bench/common.hpp for the
// conventions of every family).
#include "common.hpp"

namespace hamilton_bench {
namespace {

// ---- Slerp: each pair (q[i], r[i]) at its own t[i] ----
template <class T>
void Slerp_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return hamilton::slerp(d.q[i], d.r[i], d.t[i]); });
}
HAMILTON_BENCH_BOTH(Slerp_Hamilton);
template <class T>
void Slerp_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  std::vector<UnitQuaternion<T>> out(d.size());
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    hamilton::batch::slerp<T>(d.q, d.r, d.t, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, d.size(), ops::not_counted);
}
HAMILTON_BENCH_BOTH(Slerp_HamiltonBatch);
template <class T>
void Slerp_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return d.eq[i].slerp(d.t[i], d.er[i]); });
}
HAMILTON_BENCH_BOTH(Slerp_Eigen);
#if HAMILTON_BENCH_GLM
template <class T>
void Slerp_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(),
                          [&](std::size_t i) { return glm::slerp(d.gq[i], d.gr[i], d.t[i]); });
}
HAMILTON_BENCH_BOTH(Slerp_Glm);
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Slerp_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(
      s, d.size(), [&](std::size_t i) { return boost::qvm::slerp(d.vq[i], d.vr[i], d.t[i]); });
}
HAMILTON_BENCH_BOTH(Slerp_Qvm);
#endif

}  // namespace
}  // namespace hamilton_bench
