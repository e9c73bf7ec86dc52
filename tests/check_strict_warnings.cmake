# cmake -DCXX=... -DCOMPILER_ID=GNU|Clang -DINCLUDE=... -DEIGEN=... -DSOURCE=... -DOUT=...
#       -P check_strict_warnings.cmake
# A vendored include/ compiles with no warning: SOURCE (tests/lint/warnings.cpp, every class
# template instantiated for float, double and long double) is compiled with INCLUDE as a
# user's own directory (-I, so its warnings are not suppressed as a system header's are),
# Eigen as a system directory, and the strictest flags a user is likely to have, as errors.
set(flags -std=c++20 -O2 -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
          -Wold-style-cast -Wfloat-equal -Wdouble-promotion -Werror)
if(COMPILER_ID STREQUAL "GNU")
  list(APPEND flags -Wuseless-cast)
endif()
execute_process(COMMAND "${CXX}" ${flags} "-I${INCLUDE}" -isystem "${EIGEN}" -c "${SOURCE}"
                        -o "${OUT}"
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "(warning|error): " diagnostics "${err}")
  list(LENGTH diagnostics count)
  list(JOIN flags " " flags)
  message(FATAL_ERROR "${CXX} ${flags}: ${count} diagnostics\n${out}${err}")
endif()
list(JOIN flags " " flags)
message(STATUS "${CXX}: no warning under ${flags}")
