// hamilton/detail/eigen_shape.hpp - the one concept for "an Eigen expression of this
// shape and scalar", used by every constructor that accepts Eigen types.
#ifndef HAMILTON_DETAIL_EIGEN_SHAPE_HPP
#define HAMILTON_DETAIL_EIGEN_SHAPE_HPP

#include <type_traits>

#include <Eigen/Core>

namespace hamilton {

/// Eigen expressions (matrices, Maps, blocks, products, ...) of shape R x C and scalar T.
template <class Derived, class T, int R, int C>
concept EigenShape =
    std::is_base_of_v<Eigen::MatrixBase<Derived>, Derived> && Derived::RowsAtCompileTime ==
    R&& Derived::ColsAtCompileTime == C&& std::is_same_v<typename Derived::Scalar, T>;

}  // namespace hamilton

#endif  // HAMILTON_DETAIL_EIGEN_SHAPE_HPP
