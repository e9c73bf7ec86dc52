// SPDX-License-Identifier: MIT
// hamilton/matrix3.hpp - Matrix3<T>: the 3x3 alias of Matrix<T, R, C>, which lives with every
// other fixed-size matrix in hamilton/matrix.hpp. This header includes that one, so code that
// includes matrix3.hpp keeps compiling; new code includes matrix.hpp.
#ifndef HAMILTON_MATRIX3_HPP
#define HAMILTON_MATRIX3_HPP

#include "hamilton/matrix.hpp"

#endif  // HAMILTON_MATRIX3_HPP
