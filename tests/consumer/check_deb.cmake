# cmake -DCPACK=... -DDPKG_DEB=... -DBUILD_DIR=... -DVERSION=... -DWORK=... -DSOURCE=...
#       -DCONSUMER=... -DGENERATOR=... -DCXX=... [-DPKG_CONFIG=...] -P check_deb.cmake
# The Debian package (cmake/package.cmake): builds it with `cpack -G DEB` from BUILD_DIR,
# checks its control fields (dpkg-deb -f) and its file list (dpkg-deb -c), extracts it into
# WORK/root (dpkg-deb -x), and builds and runs the consumer program against the extracted
# usr/: the find_package project SOURCE with CMAKE_PREFIX_PATH, and CONSUMER (consumer.cpp)
# with the flags from its hamilton.pc (PKG_CONFIG_PATH).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "failed (${rc}): ${command}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
run("${CPACK}" -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK}/package")
set(deb "${WORK}/package/hamilton-dev_${VERSION}_all.deb")
if(NOT EXISTS "${deb}")
  file(GLOB debs "${WORK}/package/*.deb")
  message(FATAL_ERROR "cpack wrote '${debs}', not ${deb}")
endif()

# Control fields: each exactly as cmake/package.cmake states it.
foreach(pair "Package=hamilton-dev" "Version=${VERSION}" "Architecture=all"
             "Section=libdevel" "Priority=optional" "Depends=libeigen3-dev (>= 3.4)")
  string(FIND "${pair}" "=" at)
  string(SUBSTRING "${pair}" 0 ${at} field)
  math(EXPR at "${at} + 1")
  string(SUBSTRING "${pair}" ${at} -1 want)
  run("${DPKG_DEB}" -f "${deb}" "${field}")
  string(STRIP "${out}" got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${field}: '${got}', expected '${want}'")
  endif()
endforeach()
run("${DPKG_DEB}" -f "${deb}" Maintainer)
if(NOT out MATCHES "^[^<\n]+ <[^>@\n]+@[^>\n]+>\n?$")
  message(FATAL_ERROR "Maintainer '${out}' is not 'name <address>'")
endif()
run("${DPKG_DEB}" -f "${deb}" Description)
if(NOT out MATCHES "^[^\n]+\n( [^\n]+\n)+$")
  message(FATAL_ERROR "Description: no synopsis and indented extended description:\n${out}")
endif()

# Contents: every path under usr/, the headers, the CMake package, the .pc file and the
# licence in both places; nothing built for one architecture.
run("${DPKG_DEB}" -c "${deb}")
set(listing "${out}")
foreach(f usr/include/hamilton/hamilton.hpp usr/include/hamilton/detail/math_dd.hpp
          usr/share/cmake/hamilton/hamiltonConfig.cmake
          usr/share/cmake/hamilton/hamiltonConfigVersion.cmake
          usr/share/cmake/hamilton/hamiltonTargets.cmake usr/share/pkgconfig/hamilton.pc
          usr/share/doc/hamilton/LICENSE usr/share/doc/hamilton-dev/copyright)
  string(FIND "${listing}" " ./${f}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "not in the package: /${f}\n${listing}")
  endif()
endforeach()
string(REGEX MATCHALL " \\./[^\n]*" paths "${listing}")
foreach(p IN LISTS paths)
  if(NOT p MATCHES "^ \\./usr/")
    message(FATAL_ERROR "outside /usr:${p}")
  endif()
  if(p MATCHES "\\.(so|a|o)$|/lib/")
    message(FATAL_ERROR "architecture-dependent file:${p}")
  endif()
endforeach()

run("${DPKG_DEB}" -x "${deb}" "${WORK}/root")
set(usr "${WORK}/root/usr")
file(READ "${usr}/share/doc/hamilton-dev/copyright" copyright)
if(NOT copyright MATCHES "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"
   OR NOT copyright MATCHES "\nLicense: Expat\n Permission is hereby granted")
  message(FATAL_ERROR "copyright is not the DEP-5 form of LICENSE:\n${copyright}")
endif()

# find_package(hamilton) with the extracted usr/ as the prefix; the package found must be
# the extracted one (not an installed hamilton-dev).
run("${CMAKE_CTEST_COMMAND}" --build-and-test "${SOURCE}" "${WORK}/find_package"
    --build-generator "${GENERATOR}"
    --build-options "-DCMAKE_CXX_COMPILER=${CXX}" -DCMAKE_BUILD_TYPE=Release
                    "-DCMAKE_PREFIX_PATH=${usr}"
    --test-command consumer)
message(STATUS "find_package consumer: ${out}")
file(STRINGS "${WORK}/find_package/CMakeCache.txt" found REGEX "^hamilton_DIR:")
file(REAL_PATH "${usr}/share/cmake/hamilton" want)
string(REGEX REPLACE "^hamilton_DIR:[A-Z]+=" "" found "${found}")
file(REAL_PATH "${found}" found)
if(NOT found STREQUAL want)
  message(FATAL_ERROR "find_package found hamilton in ${found}, not in ${want}")
endif()

# pkg-config with the extracted .pc file (relocatable: its prefix is its own place).
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} "${usr}/share/pkgconfig")
  run("${PKG_CONFIG}" --cflags hamilton)
  string(STRIP "${out}" cflags)
  separate_arguments(flags UNIX_COMMAND "${cflags}")
  file(REAL_PATH "${usr}/include" want)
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
    message(FATAL_ERROR "pkg-config --cflags hamilton gave '${cflags}', which does not name ${want}")
  endif()
  run("${CXX}" -std=c++20 ${flags} "${CONSUMER}" -o "${WORK}/consumer_pkg_config")
  run("${WORK}/consumer_pkg_config")
  message(STATUS "pkg-config consumer (${cflags}): ${out}")
else()
  message(STATUS "pkg-config not found: the .pc file of the package is not compiled against")
endif()
