# Benchmarks (Google Benchmark). Families are named <Operation>_<Implementation> so that
# compare.py can put any two side by side. Build in Release: the flags are printed by the
# benchmark itself (see the context lines of its output).
find_package(benchmark REQUIRED)
add_executable(hamilton_bench main.cpp compose.cpp rotate.cpp convert.cpp slerp.cpp peak.cpp lie.cpp lie_groups.cpp alignment.cpp)
target_link_libraries(hamilton_bench PRIVATE hamilton::hamilton benchmark::benchmark)

# The optional contenders, compiled in when their headers are found (Debian: libglm-dev,
# libboost-dev). Both are header-only.
find_package(glm CONFIG QUIET)
if(glm_FOUND AND TARGET glm::glm)
  target_link_libraries(hamilton_bench PRIVATE glm::glm)
  target_compile_definitions(hamilton_bench PRIVATE HAMILTON_BENCH_GLM=1)
  message(STATUS "hamilton_bench: glm ${glm_VERSION} found, Glm contenders compiled in")
else()
  message(STATUS "hamilton_bench: glm not found (libglm-dev), Glm contenders left out")
endif()
find_path(HAMILTON_QVM_INCLUDE_DIR boost/qvm/quat_operations.hpp)
if(HAMILTON_QVM_INCLUDE_DIR)
  target_include_directories(hamilton_bench SYSTEM PRIVATE "${HAMILTON_QVM_INCLUDE_DIR}")
  target_compile_definitions(hamilton_bench PRIVATE HAMILTON_BENCH_QVM=1)
  message(STATUS "hamilton_bench: Boost.QVM found in ${HAMILTON_QVM_INCLUDE_DIR}, Qvm contenders compiled in")
else()
  message(STATUS "hamilton_bench: Boost.QVM not found (libboost-dev), Qvm contenders left out")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hamilton_bt)
if(NOT _hamilton_bt STREQUAL "RELEASE")
  message(WARNING "hamilton_bench is built as '${CMAKE_BUILD_TYPE}': use Release for numbers")
endif()
target_compile_definitions(hamilton_bench PRIVATE
  "HAMILTON_BENCH_FLAGS=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_hamilton_bt}}\"")

# The drift study (see the header of drift.cpp).
add_executable(hamilton_drift drift.cpp)
target_link_libraries(hamilton_drift PRIVATE hamilton::hamilton)
target_compile_definitions(hamilton_drift PRIVATE
  "HAMILTON_BENCH_FLAGS=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_hamilton_bt}}\"")
# The convergence of the attitude integrators against the step size (convergence.cpp).
add_executable(hamilton_convergence convergence.cpp)
target_link_libraries(hamilton_convergence PRIVATE hamilton::hamilton)
# RotationSpline against squad_spline through the same keys (splines.cpp).
add_executable(hamilton_splines splines.cpp)
target_link_libraries(hamilton_splines PRIVATE hamilton::hamilton)
if(HAMILTON_BUILD_TESTS)
  # The reference arithmetic against independent truth, and a short run of the whole study.
  add_test(NAME drift_self_check COMMAND hamilton_drift --self-check)
  add_test(NAME drift_short_run COMMAND hamilton_drift --max-steps 1000)
  set_tests_properties(drift_short_run PROPERTIES
    PASS_REGULAR_EXPRESSION "double,constant_axis,quaternion_normalize,100,1000,")
endif()

# The Ceres manifolds on one rotation-averaging problem (see the header of ceres.cpp).
if(HAMILTON_CERES_FOUND)
  add_executable(hamilton_bench_ceres ceres.cpp)
  target_link_libraries(hamilton_bench_ceres PRIVATE hamilton::hamilton hamilton_ceres benchmark::benchmark)
endif()
