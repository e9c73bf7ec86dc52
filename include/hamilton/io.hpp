// hamilton/io.hpp - operator<< for hamilton's types, kept out of the core headers so that
// including hamilton never pulls in <ostream>.
//
// Every printed form names its components, so the (w, x, y, z) / [x, y, z, w] order
// question never has to be guessed: "(w=1, x=0, y=0, z=0)".
#ifndef HAMILTON_IO_HPP
#define HAMILTON_IO_HPP

#include <ostream>

#include "hamilton/matrix3.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/vector2.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

template <class T>
std::ostream& operator<<(std::ostream& os, const Vector3<T>& v) {
  return os << "(x=" << v.x() << ", y=" << v.y() << ", z=" << v.z() << ')';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Quaternion<T>& q) {
  return os << "(w=" << q.w() << ", x=" << q.x() << ", y=" << q.y() << ", z=" << q.z()
            << ')';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const UnitQuaternion<T>& q) {
  return os << q.quaternion();
}

/// Three rows in brackets: [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]].
template <class T>
std::ostream& operator<<(std::ostream& os, const Matrix3<T>& m) {
  os << '[';
  for (std::size_t r = 0; r < 3; ++r) {
    os << (r == 0 ? "[" : ", [") << m(r, 0) << ", " << m(r, 1) << ", " << m(r, 2) << ']';
  }
  return os << ']';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Vector2<T>& v) {
  return os << "(x=" << v.x() << ", y=" << v.y() << ')';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Rotation2D<T>& r) {
  return os << "(re=" << r.real() << ", im=" << r.imag() << ')';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Transform<T>& t) {
  return os << "{rotation=" << t.rotation() << ", translation=" << t.translation() << '}';
}

}  // namespace hamilton

#endif  // HAMILTON_IO_HPP
