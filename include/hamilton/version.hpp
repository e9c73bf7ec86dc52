// SPDX-License-Identifier: MIT
// hamilton/version.hpp - the library version, the single place it is written.
// CMakeLists.txt reads these three lines, so keep their form.
#ifndef HAMILTON_VERSION_HPP
#define HAMILTON_VERSION_HPP

#define HAMILTON_VERSION_MAJOR 0
#define HAMILTON_VERSION_MINOR 1
#define HAMILTON_VERSION_PATCH 0

/// The version as one number, major * 10000 + minor * 100 + patch.
#define HAMILTON_VERSION \
  (HAMILTON_VERSION_MAJOR * 10000 + HAMILTON_VERSION_MINOR * 100 + HAMILTON_VERSION_PATCH)

#endif  // HAMILTON_VERSION_HPP
