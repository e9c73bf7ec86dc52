# Consumer tests: hamilton used the three ways users use it, each a separate CMake
# project that CTest configures, builds and runs with the compiler of this build.
set(_staging "${CMAKE_CURRENT_BINARY_DIR}/staging")
set(_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=Release")
# The strict warning flags of this build go to the consumers that see hamilton's headers
# as their own (add_subdirectory, vendored): hamilton must not add warnings to them.
set(_strict "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}")

if(NOT HAMILTON_INSTALL)
  message(STATUS "hamilton: HAMILTON_INSTALL is OFF, so the install consumer tests are skipped")
endif()

if(HAMILTON_INSTALL)
# 1. Install into a staging prefix: the fixture the others need.
add_test(NAME consumer.install
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${_staging}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/install_staging.cmake")
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP hamilton_staging
                     RESOURCE_LOCK hamilton_install_rules)

# 2. find_package(hamilton 0.1 CONFIG REQUIRED) against the staged install.
add_test(NAME consumer.find_package
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
          "${CMAKE_CURRENT_SOURCE_DIR}/find_package" "${CMAKE_CURRENT_BINARY_DIR}/find_package"
          --build-generator "${CMAKE_GENERATOR}"
          --build-options ${_options} "-DCMAKE_PREFIX_PATH=${_staging}"
          --test-command consumer)
set_tests_properties(consumer.find_package PROPERTIES FIXTURES_REQUIRED hamilton_staging)

# 2b. The version file accepts 0.1 and rejects 0.2 and 1.0 (SameMinorVersion), and the
#     package still works from a moved copy of the installed tree.
add_test(NAME consumer.package_versions
  COMMAND "${CMAKE_COMMAND}" "-DPREFIX=${_staging}" "-DMOVED=${CMAKE_CURRENT_BINARY_DIR}/moved_cmake"
          "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package"
          "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_versions"
          "-DGENERATOR=${CMAKE_GENERATOR}" "-DCXX=${CMAKE_CXX_COMPILER}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_package_versions.cmake")
set_tests_properties(consumer.package_versions PROPERTIES FIXTURES_REQUIRED hamilton_staging)
endif()

# 3. add_subdirectory of the source tree.
add_test(NAME consumer.add_subdirectory
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
          "${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory"
          "${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory"
          --build-generator "${CMAKE_GENERATOR}"
          --build-options ${_options} "${_strict}" "-DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
          --test-command consumer)

# 4. Vendored: a copy of include/ alone, no CMake package, nothing generated.
add_test(NAME consumer.vendored
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test
          "${CMAKE_CURRENT_SOURCE_DIR}/vendored" "${CMAKE_CURRENT_BINARY_DIR}/vendored"
          --build-generator "${CMAKE_GENERATOR}"
          --build-options ${_options} "${_strict}" "-DHAMILTON_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
          --test-command consumer)

if(HAMILTON_INSTALL)
# 5. pkg-config: the staged hamilton.pc gives working flags, also after the installed
#    tree is moved elsewhere (the file is relocatable).
find_program(HAMILTON_PKG_CONFIG pkg-config)
if(HAMILTON_PKG_CONFIG)
  add_test(NAME consumer.pkg_config
    COMMAND "${CMAKE_COMMAND}" "-DPKG_CONFIG=${HAMILTON_PKG_CONFIG}" "-DPREFIX=${_staging}"
            "-DMOVED=${CMAKE_CURRENT_BINARY_DIR}/moved" "-DCXX=${CMAKE_CXX_COMPILER}"
            "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/pkg_config"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_pkg_config.cmake")
  set_tests_properties(consumer.pkg_config PROPERTIES FIXTURES_REQUIRED hamilton_staging)
else()
  message(WARNING "pkg-config not found: the hamilton.pc consumer test is not registered")
endif()
endif()

# 6. The Debian package (cmake/package.cmake): cpack -G DEB, its control fields and file
#    list, then a consumer built against the extracted tree with find_package and with
#    pkg-config (tests/consumer/check_deb.cmake). Needs dpkg-deb (Debian and Ubuntu).
#    Installing it with dpkg is scripts/package-check's part (CI, as root).
if(HAMILTON_INSTALL AND PROJECT_IS_TOP_LEVEL)
  find_program(HAMILTON_DPKG_DEB dpkg-deb)
  if(HAMILTON_DPKG_DEB)
    add_test(NAME consumer.deb
      COMMAND "${CMAKE_COMMAND}" "-DCPACK=${CMAKE_CPACK_COMMAND}" "-DDPKG_DEB=${HAMILTON_DPKG_DEB}"
              "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DVERSION=${PROJECT_VERSION}"
              "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/deb"
              "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package"
              "-DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp"
              "-DGENERATOR=${CMAKE_GENERATOR}" "-DCXX=${CMAKE_CXX_COMPILER}"
              "-DPKG_CONFIG=${HAMILTON_PKG_CONFIG}"
              -P "${CMAKE_CURRENT_SOURCE_DIR}/check_deb.cmake")
    # cpack runs the install rules of this build tree, as consumer.install does.
    set_tests_properties(consumer.deb PROPERTIES RESOURCE_LOCK hamilton_install_rules)
    message(STATUS "hamilton: dpkg-deb found, the Debian package is tested (consumer.deb)")
  else()
    message(STATUS "hamilton: dpkg-deb not found, the Debian package test is skipped")
  endif()
endif()
