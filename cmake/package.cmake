# The Debian package: `cpack -G DEB` in a configured build directory writes
# hamilton-dev_<version>_all.deb, architecture-independent (header-only), depending on
# libeigen3-dev, with the install rules of cmake/install.cmake under /usr:
#   /usr/include/hamilton/                   the headers
#   /usr/share/cmake/hamilton/               hamiltonConfig.cmake, its version file, targets
#   /usr/share/pkgconfig/hamilton.pc         pkg-config (relocatable, prefix from its place)
#   /usr/share/doc/hamilton/LICENSE          the licence, as every install has it
#   /usr/share/doc/hamilton-dev/copyright    the licence where Debian policy puts it
# tests/consumer/check_deb.cmake (CTest consumer.deb) builds it, checks its control fields
# and contents, and builds a consumer against the extracted tree; scripts/package-check
# installs it with dpkg, builds the consumer with no prefix given and removes it.
set(HAMILTON_PACKAGE_CONTACT "the hamilton authors <hamilton@invalid>"
    CACHE STRING "The Maintainer field of the Debian package (name <address>)")
set(HAMILTON_PACKAGE_HOMEPAGE "" CACHE STRING "The Homepage field of the Debian package, if any")

# Debian's copyright file in the machine-readable format (DEP-5), the licence text from
# LICENSE, each line indented by one space and empty lines as " .". Its own install
# component, left out of a plain `cmake --install` and added to the package below.
file(READ "${PROJECT_SOURCE_DIR}/LICENSE" _hamilton_license)
string(REGEX MATCH "Copyright \\(c\\) ([^\n]*)" _ "${_hamilton_license}")
set(_hamilton_copyright "${CMAKE_MATCH_1}")
string(REGEX REPLACE "^MIT License\n+Copyright[^\n]*\n+" "" _hamilton_license_text
       "${_hamilton_license}")
string(REGEX REPLACE "\n+$" "" _hamilton_license_text "${_hamilton_license_text}")
string(REGEX REPLACE "\n\n" "\n.\n" _hamilton_license_text "${_hamilton_license_text}")
string(REGEX REPLACE "\n" "\n " _hamilton_license_text "${_hamilton_license_text}")
file(WRITE "${PROJECT_BINARY_DIR}/debian/copyright"
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: hamilton

Files: *
Copyright: ${_hamilton_copyright}
License: Expat

License: Expat
 ${_hamilton_license_text}
")
install(FILES "${PROJECT_BINARY_DIR}/debian/copyright"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/hamilton-dev"
        COMPONENT debian EXCLUDE_FROM_ALL)

set(CPACK_PACKAGE_NAME "hamilton-dev")
set(CPACK_PACKAGE_VENDOR "the hamilton authors")
set(CPACK_PACKAGE_CONTACT "${HAMILTON_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
# The default project (ALL: every component but the excluded ones) and the debian component.
set(CPACK_INSTALL_CMAKE_PROJECTS
    "${PROJECT_BINARY_DIR};hamilton;ALL;/" "${PROJECT_BINARY_DIR};hamilton;debian;/")
# The Debian control fields (dpkg-deb -I). The description's synopsis is the summary
# (PROJECT_DESCRIPTION); CPack indents the extended description's lines by one space.
set(CPACK_DEBIAN_PACKAGE_NAME "hamilton-dev")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "all")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
set(CPACK_DEBIAN_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${HAMILTON_PACKAGE_CONTACT}")
if(HAMILTON_PACKAGE_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${HAMILTON_PACKAGE_HOMEPAGE}")
endif()
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"hamilton is a header-only C++20 library of quaternions and rotations on Eigen 3.4:
unit quaternions, rotation matrices, axis-angle, rotation vectors, Euler and Davenport
angles, MRP, interpolation (slerp, squad, a C2 rotation spline), averaging, SO(3) and
SE(3) Jacobians, dual quaternions and batch functions, constexpr with GCC and Clang.
This package holds the headers, the CMake package (find_package(hamilton)) and the
pkg-config file (hamilton.pc).")
# Header-only: no shared libraries, so no shlibs dependencies to compute.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
include(CPack)
