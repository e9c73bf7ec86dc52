// SPDX-License-Identifier: MIT
// hamilton/fmt.hpp - fmt::formatter for hamilton's types, for projects that use {fmt}
// (opt-in: include it only where fmt is available; hamilton itself never needs fmt).
// The printed forms are io.hpp's (hamilton/detail/print.hpp), and a format
// specification applies to every scalar: fmt::format("{:.3f}", q) gives
// "(w=1.000, x=0.000, y=0.000, z=0.000)".
#ifndef HAMILTON_FMT_HPP
#define HAMILTON_FMT_HPP

#include <cstddef>

#include <fmt/format.h>

#include "hamilton/detail/print.hpp"

namespace hamilton::detail {

template <class T, class Value>
struct FmtFormatter : fmt::formatter<T> {
  template <class Context>
  auto format(const Value& v, Context& ctx) const -> decltype(ctx.out()) {
    return format_with<T>(static_cast<const fmt::formatter<T>&>(*this), v, ctx);
  }
};

// An enumeration formats as its name, with a string's specification.
template <class E>
struct FmtEnumFormatter : fmt::formatter<fmt::string_view> {
  template <class Context>
  auto format(E e, Context& ctx) const -> decltype(ctx.out()) {
    return fmt::formatter<fmt::string_view>::format(fmt::string_view(name_of(e)), ctx);
  }
};

}  // namespace hamilton::detail

// The specialisations, one per type (described in the file comment; hidden from the
// reference, where Doxygen cannot place them).
/// \cond
template <class T>
struct fmt::formatter<hamilton::Vector2<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Vector2<T>> {};
template <class T>
struct fmt::formatter<hamilton::Vector3<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Vector3<T>> {};
template <class T>
struct fmt::formatter<hamilton::Quaternion<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Quaternion<T>> {};
template <class T>
struct fmt::formatter<hamilton::UnitQuaternion<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::UnitQuaternion<T>> {};
template <class T>
struct fmt::formatter<hamilton::Rotation2D<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Rotation2D<T>> {};
template <class T>
struct fmt::formatter<hamilton::Transform<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Transform<T>> {};
template <class T, std::size_t R, std::size_t C>
struct fmt::formatter<hamilton::Matrix<T, R, C>>
    : hamilton::detail::FmtFormatter<T, hamilton::Matrix<T, R, C>> {};
template <class T>
struct fmt::formatter<hamilton::se3::Twist<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::se3::Twist<T>> {};
template <class T>
struct fmt::formatter<hamilton::UnitDualQuaternion<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::UnitDualQuaternion<T>> {};
template <class T>
struct fmt::formatter<hamilton::SwingTwist<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::SwingTwist<T>> {};
template <class T>
struct fmt::formatter<hamilton::Alignment<T>>
    : hamilton::detail::FmtFormatter<T, hamilton::Alignment<T>> {};
template <class V>
struct fmt::formatter<hamilton::Checked<V>>
    : hamilton::detail::FmtFormatter<typename V::Scalar, hamilton::Checked<V>> {};
template <>
struct fmt::formatter<hamilton::EulerAxes>
    : hamilton::detail::FmtEnumFormatter<hamilton::EulerAxes> {};
template <>
struct fmt::formatter<hamilton::EulerFrame>
    : hamilton::detail::FmtEnumFormatter<hamilton::EulerFrame> {};
template <>
struct fmt::formatter<hamilton::Orthonormalization>
    : hamilton::detail::FmtEnumFormatter<hamilton::Orthonormalization> {};
template <>
struct fmt::formatter<hamilton::InputError>
    : hamilton::detail::FmtEnumFormatter<hamilton::InputError> {};

/// \endcond
#endif  // HAMILTON_FMT_HPP
