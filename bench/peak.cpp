// hamilton_bench: FmaPeak: the machine's multiply-add rate, for the fractions of peak (see
// bench/common.hpp for the conventions of every family).
#include "common.hpp"

namespace hamilton_bench {
namespace {

// ---- FmaPeak: the multiply-add slots this build can issue per second ----
// 12 independent chains acc = acc * a + b on registers of the batch paths' width
// (hamilton::detail::soa_width: 4 floats or 2 doubles with SSE2, 8 or 4 with AVX). With
// FMA in the build each is one fused multiply-add; without, one multiply and one add (on
// x86 the multiplications then bound the rate, as they bound a product's). 12 chains
// cover the latency of either form on the two pipes current x86 cores have. items =
// lane-slots; Compose's peak is this rate / 16 (its 16 multiplications, each one slot; its
// 12 additions fuse into them, or go to the separate add pipes).
template <class T>
void FmaPeak(benchmark::State& s) {
  constexpr std::size_t w = hamilton::detail::soa_width<T>;
#if HAMILTON_SIMD
  using V = hamilton::detail::Vec<T, w>;
#else
  using V = T;
#endif
  constexpr int chains = 12, rounds = 256;
  V acc[chains];
  for (int j = 0; j < chains; ++j) acc[j] = V{} + T(1) + T(j) / T(64);
  V a = V{} + T(0.999), b = V{} + T(0.001);
  for (auto _ : s) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    for (int k = 0; k < rounds; ++k) {
      for (int j = 0; j < chains; ++j) acc[j] = acc[j] * a + b;
    }
    for (int j = 0; j < chains; ++j) benchmark::DoNotOptimize(acc[j]);
  }
  s.SetItemsProcessed(s.iterations() * chains * rounds * i64(w));
  s.counters["lanes"] = double(w);
#ifdef __FMA__
  s.counters["fma"] = 1;
#else
  s.counters["fma"] = 0;
#endif
}
HAMILTON_BENCH_BOTH(FmaPeak);

}  // namespace
}  // namespace hamilton_bench
