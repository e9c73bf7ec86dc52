// SPDX-License-Identifier: MIT
// hamilton/scalar.hpp - the scalars hamilton's templates take, and their traits.
//
// Every class template of hamilton is constrained by hamilton::Real: float, double,
// long double, or a real-like class type built on one of them, such as an
// automatic-differentiation scalar (Eigen's AutoDiffScalar, Ceres' Jet). Integers,
// complex numbers and strings are rejected with a message that names the concept.
#ifndef HAMILTON_SCALAR_HPP
#define HAMILTON_SCALAR_HPP

#include <concepts>
#include <type_traits>

namespace hamilton::math {

/// The three standard floating-point types, for which the constexpr paths exist.
template <class T>
concept StandardFloat =
    std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, long double>;

/// The result of sin_cos: sin(x) and cos(x).
template <class T>
struct SinCos {
  T sin;  ///< sin(x).
  T cos;  ///< cos(x).
};

namespace detail {
template <class T>
struct plain_of {
  using type = T;
};
// An autodiff scalar whose derivatives are an Eigen expression (what AutoDiffScalar's
// operators return) stands for the scalar with the evaluated derivative type.
template <template <class> class S, class D>
requires requires { typename std::remove_cvref_t<D>::PlainObject; }
struct plain_of<S<D>> {
  using type = S<typename std::remove_cvref_t<D>::PlainObject>;
};
}  // namespace detail

/// T itself, except for an autodiff scalar holding an expression (Eigen's AutoDiffScalar
/// after arithmetic), which becomes the scalar with evaluated derivatives. The math
/// functions return Plain<T>, so that `math::exp(a / b)` has the scalar type of a and b.
template <class T>
using Plain = typename detail::plain_of<T>::type;

namespace detail {
template <class T>
struct real_of {
  using type = T;
};
template <class T>
requires(!StandardFloat<T>) && requires { typename T::Real; }
struct real_of<T> {
  using type = typename real_of<typename T::Real>::type;
};
template <class T>
requires(!StandardFloat<T>) && (!requires { typename T::Real; }) && requires { typename T::Scalar; }
struct real_of<T> {
  using type = typename real_of<typename T::Scalar>::type;
};
}  // namespace detail

/// The floating type a scalar is built on: T itself for float, double and long double;
/// for other scalars (automatic differentiation: Eigen's AutoDiffScalar has Real, Ceres'
/// Jet has Scalar) that type, recursively (nested autodiff).
template <class T>
using RealOf = typename detail::real_of<T>::type;

}  // namespace hamilton::math

namespace hamilton {

/// A scalar hamilton computes with: float, double or long double, or a class type on one
/// of them (RealOf<T> is that type) that is constructible from it, closed under + - * /
/// and negation, and ordered by <. The autodiff scalars of Eigen and Ceres qualify;
/// integers do not (a rotation's components are irrational in general), nor do complex
/// numbers (no order).
template <class T>
concept Real = math::StandardFloat<T> ||
    (std::is_class_v<T>&& math::StandardFloat<math::RealOf<T>>&& requires(const T a, const T b,
                                                                          const math::RealOf<T> r) {
      T(r);
      T(a + b);
      T(a - b);
      T(a * b);
      T(a / b);
      T(-a);
      { a < b } -> std::convertible_to<bool>;
    });

}  // namespace hamilton

#endif  // HAMILTON_SCALAR_HPP
