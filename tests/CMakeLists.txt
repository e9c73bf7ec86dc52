# Catch2's main. Debian's libCatch2WithMain.a is compiled for the build machine, so a cross
# build (the aarch64 preset) compiles its own from the header, taken from a copy of the
# catch2 directory alone (-isystem /usr/include would shadow the cross compiler's libc).
if(CMAKE_CROSSCOMPILING)
  find_path(HAMILTON_CATCH2_INCLUDE catch2/catch.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH
            REQUIRED)
  file(COPY "${HAMILTON_CATCH2_INCLUDE}/catch2"
       DESTINATION "${CMAKE_CURRENT_BINARY_DIR}/catch2-include")
  add_library(hamilton_catch_main STATIC catch_main.cpp)
  target_include_directories(hamilton_catch_main SYSTEM
                             PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/catch2-include")
  set(HAMILTON_CATCH_MAIN hamilton_catch_main)
else()
  find_package(Catch2 2.13 REQUIRED)
  set(HAMILTON_CATCH_MAIN Catch2::Catch2WithMain)
endif()

# Compile-only: a library of static_asserts over the constexpr surface and the layout.
# Building it is the test, with every compiler CI uses; the second copy is compiled with
# -mavx2 -mfma (compile only, nothing runs) to show that the layout does not change with
# the flags, as Eigen's Quaterniond alignment does.
add_library(hamilton_constexpr_test OBJECT static/constexpr_test.cpp)
target_link_libraries(hamilton_constexpr_test PRIVATE hamilton::hamilton)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_library(hamilton_constexpr_test_avx OBJECT static/constexpr_test.cpp)
  target_link_libraries(hamilton_constexpr_test_avx PRIVATE hamilton::hamilton)
  target_compile_options(hamilton_constexpr_test_avx PRIVATE -mavx2 -mfma)
endif()
# Compile-only: the storage guarantees behind the container overloads (docs/reference.md,
# "Layout"), Eigen's included, and which containers are accepted; also with -mavx2 -mfma.
add_library(hamilton_layout_test OBJECT static/layout_test.cpp)
target_link_libraries(hamilton_layout_test PRIVATE hamilton::hamilton)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_library(hamilton_layout_test_avx OBJECT static/layout_test.cpp)
  target_link_libraries(hamilton_layout_test_avx PRIVATE hamilton::hamilton)
  target_compile_options(hamilton_layout_test_avx PRIVATE -mavx2 -mfma)
endif()

# Compile-only: constant tables of 4096 from_axis_angle and slerp results, each a single
# constant expression within the compilers' default evaluation limits (none is raised here).
add_library(hamilton_constexpr_tables_test OBJECT static/constexpr_tables_test.cpp)
target_link_libraries(hamilton_constexpr_tables_test PRIVATE hamilton::hamilton)

# One executable per public header (tests/<header>_test.cpp), and eigen (Eigen interop
# across types) and autodiff. The math tests call the constexpr implementations at run time
# and compare them bit for bit with compile-time results, which needs the compiler not to
# fuse multiplications and additions (-ffp-contract=off; hamilton itself needs no flag).
#
# Built with -ffast-math (the fast-math preset), the tests run on finite inputs only: the
# degenerate-input rows ([bad_input]), the constexpr/run-time and batch/per-element bit
# equalities ([constexpr], [ieee]) and the checks under test::ieee (tests/support.hpp) are
# left out, as docs/accuracy.md's "Under -ffast-math" says. math_test is left out whole: it
# runs the constant-evaluation algorithms at run time, which hamilton never does.
set(HAMILTON_TEST_AREAS math vector2 vector3 matrix vocabulary quaternion unit_quaternion rotation_vector mrp gibbs batch eigen
    euler transform rotation2d orthonormalize interpolation average config autodiff so3 kinematics se3 so2 se2
    dual_quaternion alignment rotation_spline checked se23 sim3 lie_spline)
set(HAMILTON_TEST_FILTER)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type}}" MATCHES "-ffast-math|-Ofast")
  list(REMOVE_ITEM HAMILTON_TEST_AREAS math vector3)  # vector3_test has only [bad_input] rows
  set(HAMILTON_TEST_FILTER "~[bad_input]~[constexpr]~[ieee]")
endif()
foreach(area IN LISTS HAMILTON_TEST_AREAS)
  add_executable(${area}_test ${area}_test.cpp)
  target_link_libraries(${area}_test PRIVATE hamilton::hamilton ${HAMILTON_CATCH_MAIN})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${area}_test PRIVATE -ffp-contract=off)
  endif()
  add_test(NAME ${area} COMMAND ${area}_test ${HAMILTON_TEST_FILTER})
endforeach()

# Checks of the sources, the docs and the build that do not depend on the target machine:
# in native builds only.
if(NOT CMAKE_CROSSCOMPILING)
  # The README's example is examples/readme.cpp's marked region, verbatim.
  add_test(NAME readme_example_matches
    COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
            "-DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/readme.cpp"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_example.cmake")
  # docs/ceres.md's first C++ block is examples/ceres_pose.cpp's marked region, verbatim
  # (compiled and run as example.ceres_pose where Ceres is found).
  add_test(NAME example_ceres_page_matches
    COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/docs/ceres.md"
            "-DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/ceres_pose.cpp" -DMARKER=docs/ceres.md
            -DEXACT=ON -P "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_example.cmake")

  # Every C++ block of every docs/*.md page compiles (tests/check_doc_snippets.cmake: whole
  # programs as they stand, the other blocks each in a namespace of its own; a floor on the
  # count of compiled blocks).
  get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET _eigen_includes 0 _eigen_include)
  add_test(NAME doc_snippets_compile
    COMMAND "${CMAKE_COMMAND}" "-DDOCS=${PROJECT_SOURCE_DIR}/docs"
            "-DCXX=${CMAKE_CXX_COMPILER}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
            "-DEIGEN=${_eigen_include}" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/doc_snippets"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_doc_snippets.cmake")

  # Every row of the degenerate-input table (docs/degenerate-input.md) has its test in one
  # of tests/*_test.cpp (named and tagged by the row's id), and every such test its row.
  add_test(NAME bad_input_table_matches
    COMMAND "${CMAKE_COMMAND}" "-DTABLE=${PROJECT_SOURCE_DIR}/docs/degenerate-input.md"
            "-DTESTS=${CMAKE_CURRENT_SOURCE_DIR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input_table.cmake")

  # The docs' quotes of the headers: every signature in a "signature (from the headers"
  # table is in a header, and every count of the degenerate-input table the docs quote is
  # its row count.
  add_test(NAME doc_signatures_match
    COMMAND "${CMAKE_COMMAND}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
            "-DDOCS=${PROJECT_SOURCE_DIR}/docs" "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_doc_signatures.cmake")

  # README.md stays a five-minute read: at most 250 lines.
  add_test(NAME readme_length
    COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/README.md" -DMAX_LINES=250
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_readme_length.cmake")

  # Every relative link in README.md and docs/*.md names an existing file of the repository.
  add_test(NAME docs_links
    COMMAND "${CMAKE_COMMAND}" "-DROOT=${PROJECT_SOURCE_DIR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.cmake")

  # The headers' shape: every header in a layer, includes only downwards, no cycle.
  add_test(NAME include_graph
    COMMAND "${CMAKE_COMMAND}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_include_graph.cmake")

  # A class template named with a scalar that is not hamilton::Real does not compile, and
  # the compiler's message names the concept; the same file with double compiles.
  foreach(_case 1 2 3 4)
    add_test(NAME compile_fail.scalar_${_case}
      COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}"
              "-DINCLUDE=${PROJECT_SOURCE_DIR}/include" "-DEIGEN=${_eigen_include}"
              "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/scalar.cpp" -DCASE=${_case}
              "-DEXPECT=Real[<']" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_compile_fail.cmake")
  endforeach()

  # Every header starts with its SPDX licence line, so a vendored copy keeps the notice.
  add_test(NAME spdx_headers
    COMMAND "${CMAKE_COMMAND}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake")

  # A vendored include/ (-I, not a system directory) compiles with no warning under the
  # strictest flags (tests/check_strict_warnings.cmake), with this build's compiler: the gcc
  # preset runs it with GCC, the clang preset with Clang. Not repeated in the sanitizer and
  # -ffast-math builds, whose flags it does not use.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND
     NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=|-ffast-math")
    add_test(NAME strict_warnings
      COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}" "-DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID}"
              "-DINCLUDE=${PROJECT_SOURCE_DIR}/include" "-DEIGEN=${_eigen_include}"
              "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/lint/warnings.cpp"
              "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/strict_warnings.o"
              -P "${CMAKE_CURRENT_SOURCE_DIR}/check_strict_warnings.cmake")
  endif()

  add_subdirectory(consumer)
endif()

# In the sanitizer presets: a program with undefined behaviour that must be caught, so
# that a clean sanitized run means something.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  add_executable(sanitizer_canary sanitizer/canary.cpp)
  add_test(NAME sanitizer_canary COMMAND sanitizer_canary 4 2147483647)
  # Exit with an error code rather than abort (the presets' ASAN_OPTIONS say abort), so
  # that WILL_FAIL can count the caught error as the expected outcome.
  set_tests_properties(sanitizer_canary PROPERTIES WILL_FAIL TRUE
    ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0:exitcode=23;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()

# Where nvcc exists: hamilton's constexpr core compiles as CUDA device code
# (HAMILTON_HOST_DEVICE), float and double, warnings as errors. Compile only: CI machines
# have no GPU. --expt-relaxed-constexpr lets device code call the standard library's
# constexpr functions (std::numeric_limits, std::is_constant_evaluated); 20012 and 20208
# are nvcc's notes on Eigen's defaulted members and on long double, which is double in
# device code.
find_program(HAMILTON_NVCC nvcc PATHS /usr/local/cuda/bin)
if(HAMILTON_NVCC AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME cuda_device_compile
    COMMAND "${HAMILTON_NVCC}" -std=c++20 --expt-relaxed-constexpr -Werror all-warnings
            -diag-suppress 20012,20208 "-I${PROJECT_SOURCE_DIR}/include" "-I${_eigen_include}"
            -c "${CMAKE_CURRENT_SOURCE_DIR}/cuda/device_test.cu"
            -o "${CMAKE_CURRENT_BINARY_DIR}/cuda_device_test.o")
else()
  message(STATUS "hamilton: nvcc not found, the CUDA device-code compile test is skipped")
endif()

# A failed HAMILTON_ASSERT (the default one) prints its message's text and aborts: a program
# whose index check fails, run by a script that checks its exit and its stderr. Native builds
# only: the script runs the program itself, not through the cross build's emulator.
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(assert_message_program assert_message/program.cpp)
  target_link_libraries(assert_message_program PRIVATE hamilton::hamilton)
  add_test(NAME assert_message
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:assert_message_program>"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/assert_message/run.cmake")
endif()

# Printing: operator<< always; fmt::format through hamilton/fmt.hpp when {fmt} is found.
add_executable(io_test print/io_test.cpp)
target_link_libraries(io_test PRIVATE hamilton::hamilton ${HAMILTON_CATCH_MAIN})
if(NOT CMAKE_CROSSCOMPILING)  # {fmt} is a compiled library of the build machine
  find_package(fmt QUIET)
endif()
if(fmt_FOUND)
  target_link_libraries(io_test PRIVATE fmt::fmt)
  target_compile_definitions(io_test PRIVATE HAMILTON_TEST_FMT)
else()
  message(STATUS "hamilton: {fmt} not found, hamilton/fmt.hpp is not tested")
endif()
add_test(NAME io COMMAND io_test)

# hamilton/ceres.hpp and hamilton's functions on ceres::Jet, when Ceres is found.
if(HAMILTON_CERES_FOUND)
  add_executable(ceres_test ceres_test.cpp)
  target_link_libraries(ceres_test PRIVATE hamilton::hamilton hamilton_ceres ${HAMILTON_CATCH_MAIN})
  add_test(NAME ceres COMMAND ceres_test ${HAMILTON_TEST_FILTER})
endif()

# std::format through io.hpp's std::formatter: Debian 12's only <format> is libc++ 16's
# (with -fexperimental-library), so a separate program built with clang++-16 -stdlib=libc++.
find_program(HAMILTON_CLANG16 clang++-16)
if(HAMILTON_CLANG16 AND NOT CMAKE_CROSSCOMPILING AND EXISTS /usr/lib/llvm-16/include/c++/v1/format)
  add_test(NAME std_format
    COMMAND "${CMAKE_COMMAND}" "-DCXX=${HAMILTON_CLANG16}" "-DINCLUDE=${PROJECT_SOURCE_DIR}/include"
            "-DEIGEN=${_eigen_include}" "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/print/std_format_test.cpp"
            "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/std_format_test"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/print/run_std_format.cmake")
else()
  message(STATUS "hamilton: libc++ 16 not found, std::formatter is not tested")
endif()

# The translation unit scripts/lint gives clang-tidy and cppcheck: every class template
# explicitly instantiated. Compiling it here keeps it valid.
add_library(hamilton_lint_instantiate OBJECT lint/instantiate.cpp)
target_link_libraries(hamilton_lint_instantiate PRIVATE hamilton::hamilton)
