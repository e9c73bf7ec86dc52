// SPDX-License-Identifier: MIT
// hamilton/io.hpp - printing hamilton's types: operator<< everywhere, and std::formatter
// where the standard library has <format> (GCC 12's libstdc++ has none; libc++ 16 has it
// with -fexperimental-library). Kept out of the core headers so that including hamilton
// never pulls in <ostream>.
//
// Every printed form names its components, so the (w, x, y, z) / [x, y, z, w] order
// question never has to be guessed: "(w=1, x=0, y=0, z=0)". The forms are listed in
// hamilton/detail/print.hpp. With std::format (and fmt, hamilton/fmt.hpp) a format
// specification applies to every scalar: std::format("{:.3f}", q) gives
// "(w=1.000, x=0.000, y=0.000, z=0.000)".
#ifndef HAMILTON_IO_HPP
#define HAMILTON_IO_HPP

#include <cstddef>
#include <ostream>
#include <version>

#include "hamilton/detail/print.hpp"

// HAMILTON_HAS_STD_FORMAT: 1 when std::formatter specialisations are provided. Defined
// from the library's feature macro, or for libc++ when its (then incomplete) <format> is
// enabled; define it to 0 before including io.hpp to leave them out.
#ifndef HAMILTON_HAS_STD_FORMAT
#if defined(__cpp_lib_format) && __cpp_lib_format >= 201907L
#define HAMILTON_HAS_STD_FORMAT 1
#elif defined(_LIBCPP_VERSION) && _LIBCPP_VERSION >= 16000 && \
    !defined(_LIBCPP_HAS_NO_INCOMPLETE_FORMAT) && __has_include(<format>)
#define HAMILTON_HAS_STD_FORMAT 1
#else
#define HAMILTON_HAS_STD_FORMAT 0
#endif
#endif

#if HAMILTON_HAS_STD_FORMAT
#include <format>
#include <string_view>
#endif

namespace hamilton {

namespace detail {
struct OstreamSink {
  std::ostream& os;
  void text(const char* s) { os << s; }
  template <class T>
  void value(const T& v) {
    os << v;
  }
};
}  // namespace detail

template <class T>
std::ostream& operator<<(std::ostream& os, const Vector2<T>& v) {
  detail::OstreamSink s{os};
  detail::print_to(s, v);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Vector3<T>& v) {
  detail::OstreamSink s{os};
  detail::print_to(s, v);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Quaternion<T>& q) {
  detail::OstreamSink s{os};
  detail::print_to(s, q);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const UnitQuaternion<T>& q) {
  detail::OstreamSink s{os};
  detail::print_to(s, q);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Rotation2D<T>& r) {
  detail::OstreamSink s{os};
  detail::print_to(s, r);
  return os;
}
/// Rows in brackets, e.g. [[m00, m01], [m10, m11]] for a Matrix2 (R rows of C entries).
template <class T, std::size_t R, std::size_t C>
std::ostream& operator<<(std::ostream& os, const Matrix<T, R, C>& m) {
  detail::OstreamSink s{os};
  detail::print_to(s, m);
  return os;
}
template <class T>
std::ostream& operator<<(std::ostream& os, const Transform<T>& t) {
  detail::OstreamSink s{os};
  detail::print_to(s, t);
  return os;
}
/// {real=(w=…, x=…, y=…, z=…), dual=(w=…, x=…, y=…, z=…)}: the parts r and d of r + eps d.
template <class T>
std::ostream& operator<<(std::ostream& os, const UnitDualQuaternion<T>& x) {
  detail::OstreamSink s{os};
  detail::print_to(s, x);
  return os;
}
/// {swing=(w=…, …), twist=(w=…, …)}.
template <class T>
std::ostream& operator<<(std::ostream& os, const SwingTwist<T>& x) {
  detail::OstreamSink s{os};
  detail::print_to(s, x);
  return os;
}
/// {rotation=(w=…, …), rssd=…, sensitivity=[[…], […], […]]}.
template <class T>
std::ostream& operator<<(std::ostream& os, const Alignment<T>& x) {
  detail::OstreamSink s{os};
  detail::print_to(s, x);
  return os;
}
/// {value=…, error=…}: the value in its own form, the InputError by name.
template <class V>
std::ostream& operator<<(std::ostream& os, const Checked<V>& x) {
  detail::OstreamSink s{os};
  detail::print_to(s, x);
  return os;
}
/// The enumerator's name: XYZ, ZYZ, ...
inline std::ostream& operator<<(std::ostream& os, EulerAxes e) { return os << detail::name_of(e); }
/// intrinsic or extrinsic.
inline std::ostream& operator<<(std::ostream& os, EulerFrame e) { return os << detail::name_of(e); }
/// gram_schmidt, nearest, newton_higham or first_order.
inline std::ostream& operator<<(std::ostream& os, Orthonormalization e) {
  return os << detail::name_of(e);
}
/// none, bad_tolerance, not_finite, not_unit, not_orthonormal or not_proper.
inline std::ostream& operator<<(std::ostream& os, InputError e) { return os << detail::name_of(e); }

}  // namespace hamilton

// se3's types, in their own namespace (where argument-dependent lookup finds them).
namespace hamilton::se3 {
/// {linear=(x=…, y=…, z=…), angular=(x=…, y=…, z=…)}.
template <class T>
std::ostream& operator<<(std::ostream& os, const Twist<T>& x) {
  hamilton::detail::OstreamSink s{os};
  hamilton::detail::print_to(s, x);
  return os;
}
}  // namespace hamilton::se3

#if HAMILTON_HAS_STD_FORMAT
namespace hamilton::detail {

// A std::formatter of the scalar type parses the specification once; every scalar of
// the value is formatted with it.
template <class T, class Value>
struct StdFormatter : std::formatter<T, char> {
  template <class Context>
  auto format(const Value& v, Context& ctx) const {
    return format_with<T>(static_cast<const std::formatter<T, char>&>(*this), v, ctx);
  }
};

// An enumeration formats as its name, with a string's specification.
template <class E>
struct StdEnumFormatter : std::formatter<std::string_view, char> {
  template <class Context>
  auto format(E e, Context& ctx) const {
    return std::formatter<std::string_view, char>::format(std::string_view(name_of(e)), ctx);
  }
};

}  // namespace hamilton::detail

// The specialisations, one per type (described in the file comment; hidden from the
// reference, where Doxygen cannot place them).
/// \cond
template <class T>
struct std::formatter<hamilton::Vector2<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Vector2<T>> {};
template <class T>
struct std::formatter<hamilton::Vector3<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Vector3<T>> {};
template <class T>
struct std::formatter<hamilton::Quaternion<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Quaternion<T>> {};
template <class T>
struct std::formatter<hamilton::UnitQuaternion<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::UnitQuaternion<T>> {};
template <class T>
struct std::formatter<hamilton::Rotation2D<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Rotation2D<T>> {};
template <class T>
struct std::formatter<hamilton::Transform<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Transform<T>> {};
template <class T, std::size_t R, std::size_t C>
struct std::formatter<hamilton::Matrix<T, R, C>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Matrix<T, R, C>> {};
template <class T>
struct std::formatter<hamilton::se3::Twist<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::se3::Twist<T>> {};
template <class T>
struct std::formatter<hamilton::UnitDualQuaternion<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::UnitDualQuaternion<T>> {};
template <class T>
struct std::formatter<hamilton::SwingTwist<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::SwingTwist<T>> {};
template <class T>
struct std::formatter<hamilton::Alignment<T>, char>
    : hamilton::detail::StdFormatter<T, hamilton::Alignment<T>> {};
template <class V>
struct std::formatter<hamilton::Checked<V>, char>
    : hamilton::detail::StdFormatter<typename V::Scalar, hamilton::Checked<V>> {};
template <>
struct std::formatter<hamilton::EulerAxes, char>
    : hamilton::detail::StdEnumFormatter<hamilton::EulerAxes> {};
template <>
struct std::formatter<hamilton::EulerFrame, char>
    : hamilton::detail::StdEnumFormatter<hamilton::EulerFrame> {};
template <>
struct std::formatter<hamilton::Orthonormalization, char>
    : hamilton::detail::StdEnumFormatter<hamilton::Orthonormalization> {};
template <>
struct std::formatter<hamilton::InputError, char>
    : hamilton::detail::StdEnumFormatter<hamilton::InputError> {};
/// \endcond
#endif  // HAMILTON_HAS_STD_FORMAT

#endif  // HAMILTON_IO_HPP
