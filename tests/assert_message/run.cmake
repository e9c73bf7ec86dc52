# cmake -DPROGRAM=<tests/assert_message/program.cpp built> -P run.cmake
# Runs the program, whose index check fails, and requires that it stops with an error and
# that stderr holds the message's text in the form "hamilton: <file>:<line>: <message>".
execute_process(COMMAND "${PROGRAM}" RESULT_VARIABLE result ERROR_VARIABLE err
                OUTPUT_VARIABLE out)
set(expected "hamilton: [^\n]*config\\.hpp:[0-9]+: Vector3 index out of range\n")
if(result EQUAL 0)
  message(FATAL_ERROR "the failed check did not stop the program (exit 0); stderr:\n${err}")
endif()
if(NOT err MATCHES "${expected}")
  message(FATAL_ERROR "stderr does not name the message; got:\n${err}")
endif()
message(STATUS "failed check reported as: ${err}")
