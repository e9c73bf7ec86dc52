# Install rules: headers, the exported target hamilton::hamilton, a relocatable CMake
# package (hamiltonConfig.cmake + version file) and a relocatable pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HAMILTON_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/hamilton"
    CACHE STRING "Where hamiltonConfig.cmake is installed, relative to the prefix")
set(HAMILTON_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig"
    CACHE STRING "Where hamilton.pc is installed, relative to the prefix")

install(TARGETS hamilton EXPORT hamiltonTargets FILE_SET HEADERS)
# The licence goes with the headers (share/doc/hamilton/LICENSE).
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
# Installing builds nothing first (a header-only library has nothing to build), so that
# `ninja install` and cpack do not build the tests of a configured build tree.
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
endif()
install(EXPORT hamiltonTargets
  NAMESPACE hamilton::
  DESTINATION "${HAMILTON_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/hamiltonConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake"
  INSTALL_DESTINATION "${HAMILTON_INSTALL_CMAKEDIR}")
# Header-only: the package fits any architecture. SameMinorVersion while the major
# version is 0, since 0.x releases may break the API.
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/hamiltonConfigVersion.cmake"
  DESTINATION "${HAMILTON_INSTALL_CMAKEDIR}")

# pkg-config: prefix computed from the .pc file's own place, so the installed tree can
# be moved. With absolute install directories (distribution packaging) the file names
# them as they are and is not relocatable.
if(IS_ABSOLUTE "${HAMILTON_INSTALL_PKGCONFIGDIR}")
  set(_hamilton_pc_prefix "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _hamilton_pc_to_prefix
       "/prefix/${HAMILTON_INSTALL_PKGCONFIGDIR}" "/prefix")
  string(REGEX REPLACE "/$" "" _hamilton_pc_to_prefix "${_hamilton_pc_to_prefix}")
  set(_hamilton_pc_prefix "\${pcfiledir}/${_hamilton_pc_to_prefix}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(_hamilton_pc_includedir "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(_hamilton_pc_includedir "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/hamilton.pc.in"
               "${CMAKE_CURRENT_BINARY_DIR}/hamilton.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hamilton.pc"
        DESTINATION "${HAMILTON_INSTALL_PKGCONFIGDIR}")
