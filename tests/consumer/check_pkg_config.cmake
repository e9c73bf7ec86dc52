# cmake -DPKG_CONFIG=... -DPREFIX=... -DMOVED=... -DCXX=... -DSOURCE=... -DWORK=...
#       -P check_pkg_config.cmake
# Asks pkg-config for hamilton's flags from the staged prefix and from a moved copy of
# it, checks they name the right include directory, and compiles and runs the consumer
# program with them.
function(check prefix tag)
  set(ENV{PKG_CONFIG_PATH} "${prefix}/share/pkgconfig")
  execute_process(COMMAND "${PKG_CONFIG}" --cflags hamilton
                  OUTPUT_VARIABLE cflags OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags hamilton failed (${tag})")
  endif()
  execute_process(COMMAND "${PKG_CONFIG}" --modversion hamilton
                  OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
  message(STATUS "${tag}: version ${version}, cflags ${cflags}")
  file(REAL_PATH "${prefix}/include" want)
  separate_arguments(flags UNIX_COMMAND "${cflags}")
  set(found FALSE)
  foreach(flag IN LISTS flags)
    if(flag MATCHES "^-I(.*)$")
      file(REAL_PATH "${CMAKE_MATCH_1}" dir)
      if(dir STREQUAL want)
        set(found TRUE)
      endif()
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "${tag}: cflags '${cflags}' do not name ${want}")
  endif()
  if(NOT flags MATCHES "eigen3")
    message(FATAL_ERROR "${tag}: cflags '${cflags}' do not bring Eigen (Requires: eigen3)")
  endif()
  file(MAKE_DIRECTORY "${WORK}")
  execute_process(COMMAND "${CXX}" -std=c++20 ${flags} "${SOURCE}" -o "${WORK}/consumer_${tag}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${tag}: compiling with the pkg-config flags failed")
  endif()
  execute_process(COMMAND "${WORK}/consumer_${tag}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${tag}: the consumer program failed (${rc})")
  endif()
endfunction()

check("${PREFIX}" staged)
file(REMOVE_RECURSE "${MOVED}")
file(COPY "${PREFIX}/" DESTINATION "${MOVED}")
check("${MOVED}" moved)
