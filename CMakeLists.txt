cmake_minimum_required(VERSION 3.25)

# The version is written once, in include/hamilton/version.hpp.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/hamilton/version.hpp" _hamilton_version_lines
     REGEX "^#define HAMILTON_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "HAMILTON_VERSION_${_part} ([0-9]+)" _ "${_hamilton_version_lines}")
  set(_hamilton_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(hamilton
  VERSION ${_hamilton_MAJOR}.${_hamilton_MINOR}.${_hamilton_PATCH}
  DESCRIPTION "constexpr quaternions and rotations on Eigen"
  LANGUAGES CXX)

option(HAMILTON_BUILD_TESTS "Build hamilton's tests" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_EXAMPLES "Build hamilton's examples" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_BUILD_BENCHMARKS "Build hamilton's benchmarks (needs Google Benchmark)" OFF)
option(HAMILTON_BUILD_FUZZERS "Build hamilton's libFuzzer targets (needs Clang)" OFF)
option(HAMILTON_INSTALL "Generate hamilton's install rules" ${PROJECT_IS_TOP_LEVEL})
option(HAMILTON_WITH_CERES
       "Build the Ceres Solver test, example and benchmark (hamilton/ceres.hpp) when Ceres is found" ON)

# Eigen 3.4.0's version file rejects version ranges and Eigen 5's rejects a plain "3.4",
# so find it without a version and check the version here.
# A parent project that already provides Eigen3::Eigen (Eigen added as a subdirectory,
# say) is used as it is.
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 REQUIRED NO_MODULE)
  if(Eigen3_VERSION VERSION_LESS 3.4)
    message(FATAL_ERROR "hamilton needs Eigen 3.4 or later; found ${Eigen3_VERSION}")
  endif()
endif()

# One INTERFACE target; the header file set puts include/ on the include path in the
# build tree and the installed include directory in the exported target.
add_library(hamilton INTERFACE)
add_library(hamilton::hamilton ALIAS hamilton)
target_link_libraries(hamilton INTERFACE Eigen3::Eigen)
target_compile_features(hamilton INTERFACE cxx_std_20)
file(GLOB_RECURSE _hamilton_headers CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/include/hamilton/*.hpp")
target_sources(hamilton INTERFACE
  FILE_SET HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include" FILES ${_hamilton_headers})

if(HAMILTON_INSTALL)
  include(cmake/install.cmake)
  # The Debian package (cpack -G DEB), for hamilton's own build only: a parent project's
  # CPack configuration is its own.
  if(PROJECT_IS_TOP_LEVEL)
    include(cmake/package.cmake)
  endif()
endif()

if(HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_EXAMPLES)
  enable_testing()
endif()
# Ceres Solver, for hamilton/ceres.hpp's test, example and benchmark only (Debian:
# libceres-dev); the library itself needs Eigen alone. Found by its header and libraries
# rather than by find_package(Ceres): on Debian 12, Ceres' package needs glog's, and glog's
# needs libunwind-dev, which conflicts with the libunwind-16-dev that libc++-16-dev (the
# std::format test) depends on. Ceres 2.1 or later (ceres::Manifold).
set(HAMILTON_CERES_FOUND OFF)
if(HAMILTON_WITH_CERES AND NOT CMAKE_CROSSCOMPILING AND
   (HAMILTON_BUILD_TESTS OR HAMILTON_BUILD_EXAMPLES OR HAMILTON_BUILD_BENCHMARKS))
  find_path(HAMILTON_CERES_INCLUDE_DIR ceres/manifold.h)
  find_library(HAMILTON_CERES_LIBRARY ceres)
  find_library(HAMILTON_GLOG_LIBRARY glog)
  if(HAMILTON_CERES_INCLUDE_DIR AND HAMILTON_CERES_LIBRARY AND HAMILTON_GLOG_LIBRARY)
    file(STRINGS "${HAMILTON_CERES_INCLUDE_DIR}/ceres/version.h" _ceres_version
         REGEX "^#define CERES_VERSION_(MAJOR|MINOR) [0-9]+")
    string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*" "\\1.\\2" _ceres_version "${_ceres_version}")
    if(_ceres_version VERSION_GREATER_EQUAL 2.1)
      set(HAMILTON_CERES_FOUND ON)
      add_library(hamilton_ceres INTERFACE)
      target_include_directories(hamilton_ceres SYSTEM INTERFACE "${HAMILTON_CERES_INCLUDE_DIR}")
      target_link_libraries(hamilton_ceres INTERFACE "${HAMILTON_CERES_LIBRARY}" "${HAMILTON_GLOG_LIBRARY}"
                                                     Eigen3::Eigen)
      message(STATUS "hamilton: Ceres ${_ceres_version} found, hamilton/ceres.hpp is tested")
    else()
      message(STATUS "hamilton: Ceres ${_ceres_version} is older than 2.1, hamilton/ceres.hpp is not tested")
    endif()
  else()
    message(STATUS "hamilton: Ceres not found (libceres-dev), hamilton/ceres.hpp is not tested")
  endif()
endif()
if(HAMILTON_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HAMILTON_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HAMILTON_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HAMILTON_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
