// hamilton/detail/print.hpp - the printed form of every hamilton type, written once and
// shared by operator<< (io.hpp), std::formatter (io.hpp, where <format> exists) and
// fmt::formatter (fmt.hpp). A sink has text(const char*) and value(T); each function
// below sends the labelled, order-explicit form of one value to it:
//   Vector2     (x=…, y=…)                 Vector3     (x=…, y=…, z=…)
//   Quaternion  (w=…, x=…, y=…, z=…)       UnitQuaternion  the same
//   Rotation2D  (re=…, im=…)               Matrix2/3/4 [[row 0], [row 1], …]
//   Transform   {rotation=(w=…, …), translation=(x=…, …)}
#ifndef HAMILTON_DETAIL_PRINT_HPP
#define HAMILTON_DETAIL_PRINT_HPP

#include <cstddef>

#include "hamilton/matrix3.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation2d.hpp"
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

// Rows in brackets, entries by m(r, c).
template <std::size_t N, class Sink, class M>
void print_rows_to(Sink& s, const M& m) {
  s.text("[");
  for (std::size_t r = 0; r < N; ++r) {
    s.text(r == 0 ? "[" : ", [");
    for (std::size_t c = 0; c < N; ++c) {
      if (c != 0) s.text(", ");
      s.value(m(r, c));
    }
    s.text("]");
  }
  s.text("]");
}

template <class Sink, class T>
void print_to(Sink& s, const Matrix2<T>& m) {
  print_rows_to<2>(s, m);
}
template <class Sink, class T>
void print_to(Sink& s, const Matrix3<T>& m) {
  print_rows_to<3>(s, m);
}
template <class Sink, class T>
void print_to(Sink& s, const Matrix4<T>& m) {
  print_rows_to<4>(s, m);
}

template <class Sink, class T>
void print_to(Sink& s, const Transform<T>& t) {
  s.text("{rotation=");
  print_to(s, t.rotation());
  s.text(", translation=");
  print_to(s, t.translation());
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
