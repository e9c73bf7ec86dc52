# Benchmarks arrive with issue 5 (concatenation cost, rotating many points, drift).
# Until then HAMILTON_BUILD_BENCHMARKS=ON only checks that Google Benchmark is found.
find_package(benchmark REQUIRED)
message(STATUS "hamilton: benchmarks are not written yet; Google Benchmark ${benchmark_VERSION} found")
