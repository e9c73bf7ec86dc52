// SPDX-License-Identifier: MIT
// hamilton/detail/containers.hpp - the one adapter through which the functions over many
// values (batch::rotate, batch::slerp, align_vectors, average, make_continuous,
// RotationSpline) accept containers: contiguous ranges of hamilton values, contiguous
// ranges of Eigen fixed-size 3-vectors or Eigen quaternions, and Eigen matrices of 3 (or
// 4) rows whose columns are the values. view_of turns any of them into a view with
// size(), operator[] (the value, as a hamilton type) and, when writable, store().
//
// What is relied on (docs/reference.md, "Layout"; tests/static/layout_test.cpp checks it):
// - A range of hamilton values is viewed as a std::span of them: no other type is involved.
// - A range of Eigen elements (std::vector<Eigen::Vector3d>, std::array, std::span, C arrays
//   of them) is read and written element by element, through that element's own scalar
//   array (Matrix::data(), Quaternion::coeffs().data(): 3 or 4 T in the order x, y, z(, w)),
//   so no pointer crosses from one element into the next and no object is accessed as
//   another class type.
// - An Eigen matrix is one array of T (its own, or the memory a Map or Ref refers to):
//   column i starts at data() + i * outerStride(), its rows are consecutive (inner stride
//   1, column-major), and is read and written as T.
// batch::slerp's vector kernel copies whole elements with std::memcpy, 4 T from and to
// each element's scalar array (or a UnitQuaternion object, trivially copyable and exactly
// 4 T in the order x, y, z, w), never more than one element per copy.
#ifndef HAMILTON_DETAIL_CONTAINERS_HPP
#define HAMILTON_DETAIL_CONTAINERS_HPP

#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/config.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::detail {

// The element types a range may hold: their scalar, their number of scalars (3 for a
// point, 4 for a rotation), whether they are hamilton's own, and (Eigen's) the pointer to
// the element's scalar array.
template <class E>
struct ElementTraits {};
template <class T>
struct ElementTraits<Vector3<T>> {
  using Scalar = T;
  static constexpr int size = 3;
  static constexpr bool eigen = false;
};
template <class T>
struct ElementTraits<UnitQuaternion<T>> {
  using Scalar = T;
  static constexpr int size = 4;
  static constexpr bool eigen = false;
};
template <Real T, int Options>
struct ElementTraits<Eigen::Matrix<T, 3, 1, Options, 3, 1>> {
  using Scalar = T;
  static constexpr int size = 3;
  static constexpr bool eigen = true;
  template <class E>
  static auto* scalars(E& e) noexcept {
    return e.data();
  }
};
template <Real T, int Options>
struct ElementTraits<Eigen::Quaternion<T, Options>> {
  using Scalar = T;
  static constexpr int size = 4;
  static constexpr bool eigen = true;
  template <class E>
  static auto* scalars(E& e) noexcept {
    return e.coeffs().data();  // x, y, z, w
  }
};

// The element type of a contiguous range (with its const), from std::data.
template <class R>
using range_element_t = std::remove_reference_t<decltype(*std::data(std::declval<R&>()))>;
template <class R>
using element_traits_t = ElementTraits<std::remove_cv_t<range_element_t<R>>>;

// R is a contiguous range (std::data and std::size) of N-scalar elements.
template <class R, int N>
concept ElementRange = requires(R& r) {
  std::data(r);
  std::size(r);
  element_traits_t<R>::size;
}
&&element_traits_t<R>::size == N;

// R is an Eigen matrix (or Map, Ref, block) of N rows whose columns are the values: direct
// access to one array of scalars, column-major with consecutive rows, a real scalar.
// Single fixed columns (a Vector3d) are not containers.
template <class R, int N>
concept EigenColumns =
    std::is_base_of_v<Eigen::DenseBase<std::remove_cv_t<R>>, std::remove_cv_t<R>> &&
        std::remove_cv_t<R>::RowsAtCompileTime == N&& std::remove_cv_t<R>::ColsAtCompileTime != 1 &&
    (int(std::remove_cv_t<R>::Flags) & Eigen::DirectAccessBit) != 0 &&
    !std::remove_cv_t<R>::IsRowMajor && std::remove_cv_t<R>::InnerStrideAtCompileTime == 1 &&
    Real<typename std::remove_cv_t<R>::Scalar>;

template <class R, int N>
concept ContainerOf = ElementRange<R, N> || EigenColumns<R, N>;

// The scalar of a container.
// (Empty for anything else, so that a signature naming it fails deduction softly.)
template <class R>
struct container_scalar {};
template <class R>
requires requires { typename element_traits_t<R>::Scalar; }
struct container_scalar<R> {
  using type = typename element_traits_t<R>::Scalar;
};
template <class R>
requires EigenColumns<R, 3> || EigenColumns<R, 4>
struct container_scalar<R> {
  using type = typename std::remove_cv_t<R>::Scalar;
};
template <class R>
using container_scalar_t = typename container_scalar<R>::type;

// Whether a container's values can be written through it (R with its const: a const
// std::vector, a Map<const ...> or a Ref<const ...> cannot).
template <class R>
constexpr bool is_writable_container() noexcept {
  if constexpr (requires { element_traits_t<R>::size; }) {
    return !std::is_const_v<range_element_t<R>>;
  } else {
    return !std::is_const_v<std::remove_pointer_t<decltype(std::declval<R&>().data())>>;
  }
}
template <class R>
inline constexpr bool writable_container = is_writable_container<R>();

/// Containers of 3-vectors: contiguous ranges of hamilton::Vector3 or Eigen 3-vectors, or
/// Eigen matrices of 3 rows (docs/reference.md, "Containers").
template <class R>
concept Points = ContainerOf<R, 3>;
/// Points whose values can be written (not const).
template <class R>
concept WritablePoints = Points<R> && writable_container<R>;
/// Containers of rotations: contiguous ranges of hamilton::UnitQuaternion or
/// Eigen::Quaternion, or Eigen matrices of 4 rows (x, y, z, w, as Quaternion::coeffs()).
template <class R>
concept Rotations = ContainerOf<R, 4>;
/// Rotations whose values can be written (not const).
template <class R>
concept WritableRotations = Rotations<R> && writable_container<R>;

// The value of N scalars s[0..N): a Vector3, or the unit quaternion with those components
// as they are (x, y, z, w; not renormalised).
template <int N, class T>
HAMILTON_HOST_DEVICE constexpr auto load_value(const T* s) noexcept {
  if constexpr (N == 3) {
    return Vector3<T>{s[0], s[1], s[2]};
  } else {
    return UnitQuaternion<T>::unchecked(Quaternion<T>{s[3], s[0], s[1], s[2]});
  }
}
template <class T>
HAMILTON_HOST_DEVICE constexpr void store_value(T* s, const Vector3<T>& v) noexcept {
  s[0] = v[0], s[1] = v[1], s[2] = v[2];
}
template <class T>
HAMILTON_HOST_DEVICE constexpr void store_value(T* s, const UnitQuaternion<T>& q) noexcept {
  s[0] = q.x(), s[1] = q.y(), s[2] = q.z(), s[3] = q.w();
}

// A view of an array of Eigen elements E (const for read-only), element by element.
template <class E>
struct EigenElements {
  using Traits = ElementTraits<std::remove_cv_t<E>>;
  using T = typename Traits::Scalar;
  E* elements;
  std::size_t count;
  [[nodiscard]] std::size_t size() const noexcept { return count; }
  // A value, not a reference: writes go through store().
  [[nodiscard]] auto operator[](std::size_t i) const noexcept {
    return load_value<Traits::size, T>(Traits::scalars(elements[i]));
  }
  [[nodiscard]] auto* scalars(std::size_t i) const noexcept { return Traits::scalars(elements[i]); }
};

// A view of the columns of one array of T (const for read-only): value i is the N scalars
// from data + i * stride.
template <class S, int N>
struct Columns {
  using T = std::remove_const_t<S>;
  S* data;
  std::size_t count;
  std::size_t stride;
  [[nodiscard]] std::size_t size() const noexcept { return count; }
  // A value, not a reference: writes go through store().
  [[nodiscard]] auto operator[](std::size_t i) const noexcept {
    return load_value<N, T>(data + i * stride);
  }
  [[nodiscard]] S* scalars(std::size_t i) const noexcept { return data + i * stride; }
};

/// The view of a container (Points or Rotations; R with its const): a std::span of the
/// hamilton values, or EigenElements, or Columns.
template <class R>
constexpr auto view_of(R& r) noexcept {
  if constexpr (EigenColumns<R, 3> || EigenColumns<R, 4>) {
    using S = std::remove_pointer_t<decltype(r.data())>;
    return Columns<S, std::remove_cv_t<R>::RowsAtCompileTime>{
        r.data(), static_cast<std::size_t>(r.cols()), static_cast<std::size_t>(r.outerStride())};
  } else if constexpr (element_traits_t<R>::eigen) {
    return EigenElements<range_element_t<R>>{std::data(r), std::size(r)};
  } else {
    return std::span<range_element_t<R>>(std::data(r), std::size(r));
  }
}

// view[i] = v, for every kind of writable view.
template <class E, class V>
HAMILTON_HOST_DEVICE constexpr void store(std::span<E> s, std::size_t i, const V& v) noexcept {
  s[i] = v;
}
template <class E, class V>
void store(const EigenElements<E>& s, std::size_t i, const V& v) noexcept {
  store_value(s.scalars(i), v);
}
template <class S, int N, class V>
void store(const Columns<S, N>& s, std::size_t i, const V& v) noexcept {
  store_value(s.scalars(i), v);
}

// The address of element i's storage, for byte copies of one element (batch::slerp's lanes).
template <class E>
auto* lane_address(std::span<E> s, std::size_t i) noexcept {
  return &s[i];
}
template <class V>
auto* lane_address(const V& s, std::size_t i) noexcept {
  return s.scalars(i);
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_CONTAINERS_HPP
