// SPDX-License-Identifier: MIT
// hamilton/detail/print.hpp - the printed form of every hamilton type, written once and
// shared by operator<< (io.hpp), std::formatter (io.hpp, where <format> exists) and
// fmt::formatter (fmt.hpp). A sink has text(const char*) and value(T); each function
// below sends the labelled, order-explicit form of one value to it:
//   Vector2     (x=…, y=…)                 Vector3     (x=…, y=…, z=…)
//   Quaternion  (w=…, x=…, y=…, z=…)       UnitQuaternion  the same
//   Rotation2D  (re=…, im=…)               Matrix2/3/4/6/3x6 [[row 0], [row 1], …]
//   Transform   {rotation=(w=…, …), translation=(x=…, …)}
//   se3::Matrix6, se3::Matrix3x6             [[row 0], [row 1], …] (6 or 3 rows of 6)
//   se3::Twist  {linear=(x=…, …), angular=(x=…, …)}
//   UnitDualQuaternion  {real=(w=…, …), dual=(w=…, …)}
//   SwingTwist  {swing=(w=…, …), twist=(w=…, …)}
//   Alignment   {rotation=(w=…, …), rssd=…, sensitivity=[[…], […], […]]}
//   Checked<V>  {value=<V's form>, error=<InputError>}
//   EulerAxes, EulerFrame, Orthonormalization, InputError: the enumerator's name (XYZ,
//               intrinsic, gram_schmidt, not_unit)
// The enumerations go to the sink as text (name_of); with std::format and fmt their
// specification is a string's (width, fill, alignment).
#ifndef HAMILTON_DETAIL_PRINT_HPP
#define HAMILTON_DETAIL_PRINT_HPP

#include <cstddef>
#include <type_traits>

#include "hamilton/alignment.hpp"
#include "hamilton/checked.hpp"
#include "hamilton/dual_quaternion.hpp"
#include "hamilton/euler.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/orthonormalize.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/se3.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector2.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton::detail {

template <class Sink, class T>
void print_to(Sink& s, const Vector2<T>& v) {
  s.text("(x=");
  s.value(v.x());
  s.text(", y=");
  s.value(v.y());
  s.text(")");
}

template <class Sink, class T>
void print_to(Sink& s, const Vector3<T>& v) {
  s.text("(x=");
  s.value(v.x());
  s.text(", y=");
  s.value(v.y());
  s.text(", z=");
  s.value(v.z());
  s.text(")");
}

template <class Sink, class T>
void print_to(Sink& s, const Quaternion<T>& q) {
  s.text("(w=");
  s.value(q.w());
  s.text(", x=");
  s.value(q.x());
  s.text(", y=");
  s.value(q.y());
  s.text(", z=");
  s.value(q.z());
  s.text(")");
}

template <class Sink, class T>
void print_to(Sink& s, const UnitQuaternion<T>& q) {
  print_to(s, q.quaternion());
}

template <class Sink, class T>
void print_to(Sink& s, const Rotation2D<T>& r) {
  s.text("(re=");
  s.value(r.real());
  s.text(", im=");
  s.value(r.imag());
  s.text(")");
}

// Rows in brackets, entries by m(r, c): R rows of C entries.
template <std::size_t R, std::size_t C = R, class Sink, class M>
void print_rows_to(Sink& s, const M& m) {
  s.text("[");
  for (std::size_t r = 0; r < R; ++r) {
    s.text(r == 0 ? "[" : ", [");
    for (std::size_t c = 0; c < C; ++c) {
      if (c != 0) s.text(", ");
      s.value(m(r, c));
    }
    s.text("]");
  }
  s.text("]");
}

template <class Sink, class T, std::size_t R, std::size_t C>
void print_to(Sink& s, const Matrix<T, R, C>& m) {
  print_rows_to<R, C>(s, m);
}

template <class Sink, class T>
void print_to(Sink& s, const Transform<T>& t) {
  s.text("{rotation=");
  print_to(s, t.rotation());
  s.text(", translation=");
  print_to(s, t.translation());
  s.text("}");
}

template <class Sink, class T>
void print_to(Sink& s, const se3::Twist<T>& x) {
  s.text("{linear=");
  print_to(s, x.linear);
  s.text(", angular=");
  print_to(s, x.angular);
  s.text("}");
}

template <class Sink, class T>
void print_to(Sink& s, const UnitDualQuaternion<T>& x) {
  s.text("{real=");
  print_to(s, x.real());
  s.text(", dual=");
  print_to(s, x.dual());
  s.text("}");
}

template <class Sink, class T>
void print_to(Sink& s, const SwingTwist<T>& x) {
  s.text("{swing=");
  print_to(s, x.swing);
  s.text(", twist=");
  print_to(s, x.twist);
  s.text("}");
}

template <class Sink, class T>
void print_to(Sink& s, const Alignment<T>& x) {
  s.text("{rotation=");
  print_to(s, x.rotation);
  s.text(", rssd=");
  s.value(x.rssd);
  s.text(", sensitivity=");
  print_to(s, x.sensitivity);
  s.text("}");
}

// The enumerators' names, as written in the headers.
constexpr const char* name_of(EulerAxes a) noexcept {
  constexpr const char* names[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                   "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  const auto i = static_cast<std::size_t>(a);
  return i < 12 ? names[i] : "EulerAxes(?)";
}
constexpr const char* name_of(EulerFrame f) noexcept {
  switch (f) {
    case EulerFrame::intrinsic:
      return "intrinsic";
    case EulerFrame::extrinsic:
      return "extrinsic";
  }
  return "EulerFrame(?)";
}
constexpr const char* name_of(Orthonormalization m) noexcept {
  switch (m) {
    case Orthonormalization::gram_schmidt:
      return "gram_schmidt";
    case Orthonormalization::nearest:
      return "nearest";
    case Orthonormalization::newton_higham:
      return "newton_higham";
    case Orthonormalization::first_order:
      return "first_order";
  }
  return "Orthonormalization(?)";
}
constexpr const char* name_of(InputError e) noexcept {
  switch (e) {
    case InputError::none:
      return "none";
    case InputError::bad_tolerance:
      return "bad_tolerance";
    case InputError::not_finite:
      return "not_finite";
    case InputError::not_unit:
      return "not_unit";
    case InputError::not_orthonormal:
      return "not_orthonormal";
    case InputError::not_proper:
      return "not_proper";
  }
  return "InputError(?)";
}

// The enumerations hamilton prints by name.
template <class E>
concept PrintedEnum = std::is_same_v<E, EulerAxes> || std::is_same_v<E, EulerFrame> ||
    std::is_same_v<E, Orthonormalization> || std::is_same_v<E, InputError>;

template <class Sink, class E>
requires PrintedEnum<E>
void print_to(Sink& s, E e) { s.text(name_of(e)); }

template <class Sink, class V>
void print_to(Sink& s, const Checked<V>& x) {
  s.text("{value=");
  print_to(s, x.value);
  s.text(", error=");
  s.text(name_of(x.error));
  s.text("}");
}

// The body of std::formatter and fmt::formatter alike: f is the scalar's formatter, which
// has parsed the specification; every scalar of v goes through it, the labels are copied.
template <class T, class Formatter, class Value, class Context>
auto format_with(const Formatter& f, const Value& v, Context& ctx) {
  struct Sink {
    const Formatter& f;
    Context& ctx;
    void text(const char* s) {
      auto out = ctx.out();
      for (; *s != '\0'; ++s) *out++ = *s;
      ctx.advance_to(out);
    }
    void value(const T& x) { ctx.advance_to(f.format(x, ctx)); }
  } sink{f, ctx};
  print_to(sink, v);
  return ctx.out();
}

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_PRINT_HPP
