# Benchmarks (Google Benchmark). Families are named <Operation>_<Implementation> so that
# compare.py can put any two side by side. Build in Release: the flags are printed by the
# benchmark itself (see the context lines of its output).
find_package(benchmark REQUIRED)
add_executable(hamilton_bench bench.cpp)
target_link_libraries(hamilton_bench PRIVATE hamilton::hamilton benchmark::benchmark)
target_compile_definitions(hamilton_bench PRIVATE
  "HAMILTON_BENCH_FLAGS=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}\"")
