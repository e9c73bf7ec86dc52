// SPDX-License-Identifier: MIT
// hamilton/detail/eigen_shape.hpp - the concepts for "an Eigen expression of this shape",
// used by every constructor and function that accepts Eigen types.
#ifndef HAMILTON_DETAIL_EIGEN_SHAPE_HPP
#define HAMILTON_DETAIL_EIGEN_SHAPE_HPP

#include <type_traits>

#include <Eigen/Core>

#include "hamilton/scalar.hpp"

namespace hamilton {

/// Eigen expressions (matrices, Maps, blocks, products, ...) of shape R x C and scalar T.
template <class Derived, class T, int R, int C>
concept EigenShape =
    std::is_base_of_v<Eigen::MatrixBase<Derived>, Derived> && Derived::RowsAtCompileTime ==
    R&& Derived::ColsAtCompileTime == C&& std::is_same_v<typename Derived::Scalar, T>;

/// Eigen expressions of fixed shape R x C whose scalar is a hamilton::Real. The functions
/// that take a hamilton vector or matrix also take these, and deduce the scalar from them.
template <class Derived, int R, int C>
concept EigenFixed =
    std::is_base_of_v<Eigen::MatrixBase<Derived>, Derived> && Derived::RowsAtCompileTime ==
    R&& Derived::ColsAtCompileTime == C&& Real<typename Derived::Scalar>;

}  // namespace hamilton

#endif  // HAMILTON_DETAIL_EIGEN_SHAPE_HPP
