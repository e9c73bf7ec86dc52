# cmake -DCXX=... -DINCLUDE=... -DEIGEN=... -DSOURCE=... -DCASE=n -DEXPECT=regex -P check_compile_fail.cmake
# SOURCE with -DHAMILTON_CASE=n must fail to compile with a diagnostic matching EXPECT,
# and the same file with -DHAMILTON_CONTROL (the scalar double) must compile. A bare
# WILL_FAIL test would pass on any error, a typo included; this one checks the reason.
cmake_minimum_required(VERSION 3.25)
set(flags -std=c++20 -fsyntax-only "-I${INCLUDE}" "-I${EIGEN}" "-DHAMILTON_CASE=${CASE}")
execute_process(COMMAND "${CXX}" ${flags} -DHAMILTON_CONTROL "${SOURCE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the control (double) of case ${CASE} does not compile:\n${err}")
endif()
execute_process(COMMAND "${CXX}" ${flags} "${SOURCE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "case ${CASE} compiled, but its scalar is not Real")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "case ${CASE} failed without naming the requirement (${EXPECT}):\n${err}")
endif()
string(REGEX MATCHALL "error:" errors "${err}")
list(LENGTH errors n)
message(STATUS "case ${CASE} is rejected as it should be (${n} error line(s)):")
string(REGEX MATCH "[^\n]*error:[^\n]*" first "${err}")
message(STATUS "${first}")
