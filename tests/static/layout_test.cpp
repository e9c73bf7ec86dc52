// SPDX-License-Identifier: MIT
// Compile-only: the storage guarantees that let the functions over many values
// (batch::rotate, batch::slerp, align_vectors, average, make_continuous, RotationSpline)
// read and write hamilton and Eigen containers where they are (docs/reference.md, "Layout"
// and "Containers"), and which containers detail/containers.hpp accepts. CMake compiles
// it a second time with -mavx2 -mfma, where Eigen's alignment changes but none of this may.
#include <array>
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <hamilton/alignment.hpp>
#include <hamilton/average.hpp>
#include <hamilton/batch.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/rotation_spline.hpp>

namespace {

using namespace hamilton;

// hamilton's values: plain arrays of scalars, in Eigen's component order (Vector3 x, y, z
// as a 3 x 1 column; UnitQuaternion and Quaternion x, y, z, w as Quaternion::coeffs()).
template <class T>
constexpr bool hamilton_layout() {
  using Q = Quaternion<T>;
  using U = UnitQuaternion<T>;
  static_assert(std::is_standard_layout_v<Vector3<T>> && std::is_standard_layout_v<Q> &&
                std::is_standard_layout_v<U>);
  static_assert(std::is_trivially_copyable_v<Vector3<T>> && std::is_trivially_copyable_v<Q> &&
                std::is_trivially_copyable_v<U>);
  static_assert(sizeof(Vector3<T>) == 3 * sizeof(T) && sizeof(Q) == 4 * sizeof(T) &&
                sizeof(U) == 4 * sizeof(T));
  static_assert(alignof(Vector3<T>) == alignof(T) && alignof(Q) == alignof(T) &&
                alignof(U) == alignof(T));
  const Vector3<T> v{T(1), T(2), T(3)};
  const Q q{T(4), T(1), T(2), T(3)};  // w, x, y, z
  const U u = U::unchecked(q);
  const bool vector_order = v.data()[0] == 1 && v.data()[1] == 2 && v.data()[2] == 3;
  const bool quaternion_order =
      q.data()[0] == 1 && q.data()[1] == 2 && q.data()[2] == 3 && q.data()[3] == 4;
  const bool unit_order =
      u.data()[0] == 1 && u.data()[1] == 2 && u.data()[2] == 3 && u.data()[3] == 4;
  // The adapter's reading of raw storage gives the same values.
  const T raw[4] = {T(1), T(2), T(3), T(4)};
  const bool loads = detail::load_value<3>(raw) == v && detail::load_value<4>(raw) == u;
  return vector_order && quaternion_order && unit_order && loads;
}
static_assert(hamilton_layout<float>() && hamilton_layout<double>() &&
              hamilton_layout<long double>());

// Eigen's elements: exactly 3 or 4 scalars with no padding, whatever the flags, so a
// contiguous range of them is a sequence of their scalar arrays. Eigen's types are standard
// layout but not trivially copyable (user-provided copies), which is why hamilton reads and
// writes them only through data() and coeffs().data(), never as objects of another type.
template <class T>
constexpr bool eigen_layout() {
  static_assert(sizeof(Eigen::Matrix<T, 3, 1>) == 3 * sizeof(T));
  static_assert(sizeof(Eigen::Matrix<T, 3, 1, Eigen::DontAlign>) == 3 * sizeof(T));
  static_assert(sizeof(Eigen::Quaternion<T>) == 4 * sizeof(T));
  static_assert(sizeof(Eigen::Quaternion<T, Eigen::DontAlign>) == 4 * sizeof(T));
  static_assert(std::is_standard_layout_v<Eigen::Matrix<T, 3, 1>> &&
                std::is_standard_layout_v<Eigen::Quaternion<T>>);
  // Column-major 3 x N storage: column i at data() + 3 i.
  static_assert(!Eigen::Matrix<T, 3, Eigen::Dynamic>::IsRowMajor);
  return true;
}
static_assert(eigen_layout<float>() && eigen_layout<double>() && eigen_layout<long double>());

// The containers accepted, read-only and writable.
using E3 = Eigen::Vector3d;
using EQ = Eigen::Quaterniond;
using M3X = Eigen::Matrix3Xd;
static_assert(detail::WritablePoints<std::vector<E3>> &&
              detail::WritablePoints<std::array<E3, 5>> && detail::WritablePoints<std::span<E3>> &&
              detail::WritablePoints<E3[4]> && detail::WritablePoints<std::vector<Vector3d>>);
static_assert(detail::Points<const std::vector<E3>> &&
              !detail::WritablePoints<const std::vector<E3>> &&
              detail::Points<std::span<const E3>> && !detail::WritablePoints<std::span<const E3>>);
static_assert(detail::WritablePoints<M3X> && detail::WritablePoints<Eigen::Map<M3X>> &&
              detail::WritablePoints<Eigen::Ref<M3X>> &&
              detail::WritablePoints<Eigen::Matrix<double, 3, 8>> &&
              detail::WritablePoints<decltype(std::declval<M3X&>().leftCols(2))>);
static_assert(detail::Points<const M3X> && !detail::WritablePoints<const M3X> &&
              detail::Points<Eigen::Map<const M3X>> &&
              !detail::WritablePoints<Eigen::Map<const M3X>> &&
              detail::Points<Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>> &&
              !detail::WritablePoints<Eigen::Ref<const Eigen::Matrix<double, 3, Eigen::Dynamic>>>);
// Rows of a taller matrix: a column stride of 6, still consecutive rows.
static_assert(detail::WritablePoints<
              decltype(std::declval<Eigen::Matrix<double, 6, Eigen::Dynamic>&>().topRows<3>())>);
// Not containers of points: one vector, row-major or strided rows, integers, other shapes,
// plain scalars, quaternions.
static_assert(!detail::Points<E3> && !detail::Points<Vector3d> &&
              !detail::Points<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> &&
              !detail::Points<Eigen::Map<M3X, 0, Eigen::Stride<Eigen::Dynamic, 2>>> &&
              !detail::Points<Eigen::Matrix<int, 3, Eigen::Dynamic>> &&
              !detail::Points<Eigen::Matrix4Xd> && !detail::Points<std::vector<double>> &&
              !detail::Points<std::vector<EQ>> && !detail::Points<std::vector<Eigen::Vector4d>>);
static_assert(detail::WritableRotations<std::vector<EQ>> &&
              detail::WritableRotations<std::array<EQ, 3>> &&
              detail::WritableRotations<std::vector<UnitQuaterniond>> &&
              detail::WritableRotations<Eigen::Matrix4Xd> &&
              detail::Rotations<std::span<const EQ>> &&
              !detail::WritableRotations<std::span<const EQ>> &&
              !detail::Rotations<std::vector<Quaterniond>> && !detail::Rotations<std::vector<E3>> &&
              !detail::Rotations<M3X>);
static_assert(
    std::is_same_v<detail::container_scalar_t<std::vector<Eigen::Vector3f>>, float> &&
    std::is_same_v<detail::container_scalar_t<Eigen::Matrix3Xf>, float> &&
    std::is_same_v<detail::container_scalar_t<std::vector<Eigen::Quaternionf>>, float> &&
    std::is_same_v<detail::container_scalar_t<std::span<const UnitQuaternion<long double>>>,
                   long double>);

}  // namespace
