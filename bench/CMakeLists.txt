# Benchmarks (Google Benchmark). Families are named <Operation>_<Implementation> so that
# compare.py can put any two side by side. Build in Release: the flags are printed by the
# benchmark itself (see the context lines of its output).
find_package(benchmark REQUIRED)
add_executable(hamilton_bench bench.cpp)
target_link_libraries(hamilton_bench PRIVATE hamilton::hamilton benchmark::benchmark)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hamilton_bt)
if(NOT _hamilton_bt STREQUAL "RELEASE")
  message(WARNING "hamilton_bench is built as '${CMAKE_BUILD_TYPE}': use Release for numbers")
endif()
target_compile_definitions(hamilton_bench PRIVATE
  "HAMILTON_BENCH_FLAGS=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_hamilton_bt}}\"")
