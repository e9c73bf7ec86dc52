// hamilton_bench: the context lines (flags, contenders) and Google Benchmark's main.
#include <string>

#include "common.hpp"

int main(int argc, char** argv) {
  benchmark::AddCustomContext("hamilton_flags", HAMILTON_BENCH_FLAGS);
  std::string contenders = "hamilton, Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                           std::to_string(EIGEN_MAJOR_VERSION) + "." +
                           std::to_string(EIGEN_MINOR_VERSION);
#if HAMILTON_BENCH_GLM
  contenders += ", glm " + std::to_string(GLM_VERSION_MAJOR) + "." +
                std::to_string(GLM_VERSION_MINOR) + "." + std::to_string(GLM_VERSION_PATCH);
#else
  contenders += ", glm not found";
#endif
#if HAMILTON_BENCH_QVM
  contenders += ", Boost.QVM " + std::to_string(BOOST_VERSION / 100000) + "." +
                std::to_string(BOOST_VERSION / 100 % 1000);
#else
  contenders += ", Boost.QVM not found";
#endif
  benchmark::AddCustomContext("contenders", contenders);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
