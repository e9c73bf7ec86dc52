# Builds tests/print/std_format_test.cpp with libc++ (the one <format> on Debian 12) and
# runs it; fails when either step fails.
execute_process(
  COMMAND "${CXX}" -std=c++20 -stdlib=libc++ -fexperimental-library -Wall -Wextra -Wpedantic
          -Wconversion -Wshadow -Werror "-I${INCLUDE}" -isystem "${EIGEN}" "${SOURCE}" -o "${OUT}"
  RESULT_VARIABLE built)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "std_format_test did not compile")
endif()
execute_process(COMMAND "${OUT}" RESULT_VARIABLE ran)
if(NOT ran EQUAL 0)
  message(FATAL_ERROR "std_format_test: ${ran} mismatches")
endif()
