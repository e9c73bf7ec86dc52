# cmake -DBUILD_DIR=... -DPREFIX=... -P install_staging.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install into ${PREFIX} failed (${rc})")
endif()
foreach(f include/hamilton/hamilton.hpp share/cmake/hamilton/hamiltonConfig.cmake
          share/cmake/hamilton/hamiltonConfigVersion.cmake share/pkgconfig/hamilton.pc
          share/doc/hamilton/LICENSE)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "missing from the install: ${f}")
  endif()
endforeach()
# The Debian copyright file is the package's alone (component debian, cmake/package.cmake).
if(EXISTS "${PREFIX}/share/doc/hamilton-dev")
  message(FATAL_ERROR "a plain install has share/doc/hamilton-dev, the Debian package's directory")
endif()
