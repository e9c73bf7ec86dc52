// hamilton/unit_quaternion.hpp - UnitQuaternion<T>, a rotation of 3-space.
//
// Active rotations in right-handed frames: q rotates a point p as p' = q (0, p) conj(q),
// and (q2 * q1) applies q1 first, so to_matrix(q2 * q1) == to_matrix(q2) * to_matrix(q1).
// Unit quaternions are the double cover of SO(3): q and -q are the same rotation (and
// compare unequal with ==, which compares components).
#ifndef HAMILTON_UNIT_QUATERNION_HPP
#define HAMILTON_UNIT_QUATERNION_HPP

#include <limits>
#include <span>

#include <Eigen/Geometry>

#include "hamilton/math.hpp"
#include "hamilton/matrix3.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// A unit quaternion, used as a rotation. Invariant: |q| = 1 to rounding, established by
/// every factory (which normalise) except unchecked(); NaN input yields NaN components,
/// which is the one documented way to leave the invariant. The inverse is the conjugate.
/// A default-constructed UnitQuaternion is the identity.
/// Layout: exactly four T in the order x, y, z, w, like Quaternion<T>.
template <class T>
class UnitQuaternion {
 public:
  using Scalar = T;

  /// The identity rotation 1 + 0i + 0j + 0k.
  constexpr UnitQuaternion() noexcept = default;
  static constexpr UnitQuaternion identity() noexcept { return {}; }

  /// w + xi + yj + zk divided by its norm (see Quaternion::normalized for zero and NaN).
  static constexpr UnitQuaternion from_wxyz(T w, T x, T y, T z) noexcept {
    return Quaternion<T>{w, x, y, z}.normalized();
  }
  static constexpr UnitQuaternion from_wxyz(std::span<const T, 4> wxyz) noexcept {
    return Quaternion<T>::from_wxyz(wxyz).normalized();
  }
  static constexpr UnitQuaternion from_xyzw(T x, T y, T z, T w) noexcept {
    return Quaternion<T>{w, x, y, z}.normalized();
  }
  static constexpr UnitQuaternion from_xyzw(std::span<const T, 4> xyzw) noexcept {
    return Quaternion<T>::from_xyzw(xyzw).normalized();
  }
  /// Wraps q without normalising. Precondition (not checked): |q| = 1 to rounding.
  static constexpr UnitQuaternion unchecked(const Quaternion<T>& q) noexcept {
    return UnitQuaternion(q);
  }

  /// The rotation by `angle` radians about `axis` (right-hand rule). The axis need not be
  /// unit: it is normalised here, without overflow or underflow for any finite length. A
  /// zero axis gives the identity (for every angle); NaN in either argument, or an
  /// infinite axis component, gives all NaN.
  static constexpr UnitQuaternion from_axis_angle(const Vector3<T>& axis, T angle) noexcept {
    const Vector3<T> u = axis.normalized();
    if (u == Vector3<T>{}) return {};
    if (!(u[0] == u[0]) || !(angle == angle)) {
      const T nan = std::numeric_limits<T>::quiet_NaN();
      return UnitQuaternion(Quaternion<T>{nan, nan, nan, nan});
    }
    const auto sc = math::sin_cos(angle / T(2));
    return UnitQuaternion(Quaternion<T>{sc.cos, u * sc.sin});
  }

  /// The rotation by |v| radians about v/|v| (the exponential map of so(3)); v of any
  /// length, the zero vector gives the identity. Below a threshold the factor
  /// sin(|v|/2)/|v| comes from its Taylor series 1/2 (1 - h^2/6 + h^4/120), h = |v|/2: the
  /// threshold h < eps^(1/4) keeps the dropped term h^6/5040 below eps^1.5/5040, and the
  /// series keeps derivatives right for automatic differentiation at and near zero.
  static constexpr UnitQuaternion from_rotation_vector(const Vector3<T>& v) noexcept {
    const T theta = v.norm();
    const T half = theta / T(2);
    const T h2 = half * half;
    T factor;  // sin(theta/2) / theta
    T c;       // cos(theta/2)
    if (half < series_threshold()) {
      factor = T(0.5) * (T(1) - h2 / T(6) * (T(1) - h2 / T(20)));
      c = T(1) - h2 / T(2) * (T(1) - h2 / T(12));
    } else {
      const auto sc = math::sin_cos(half);
      factor = sc.sin / theta;
      c = sc.cos;
    }
    return Quaternion<T>{c, v * factor}.normalized();
  }

  /// The rotation vector axis * angle with angle in [0, pi]: for w < 0 the equivalent -q
  /// is used, so the short vector is returned. The identity gives the zero vector.
  [[nodiscard]] constexpr Vector3<T> to_rotation_vector() const noexcept {
    const Vector3<T> v = q_.w() < T(0) ? -q_.vec() : q_.vec();
    const T w = math::abs(q_.w());
    const T n = v.norm();
    if (n == T(0)) return {};
    // 2 atan2(n, w) / n, well conditioned for every n > 0 (no cancellation).
    return v * (T(2) * math::atan2(n, w) / n);
  }

  /// The rotation closest to R when R is a rotation matrix, by Shepperd's largest-pivot
  /// method (J. Guidance and Control 1(3), 1978): of 4w^2, 4x^2, 4y^2, 4z^2, which sum to
  /// 4 for every matrix, the largest is found from the diagonal (so it is >= 1 and nothing
  /// is divided by a small number), and the row of the symmetric 4x4 product matrix it
  /// heads is normalised. Input that is not orthonormal still gives a unit result; the zero
  /// matrix gives the identity; NaN entries give NaN. The sign is that of the pivot (the
  /// result is q or -q: both are the rotation).
  static constexpr UnitQuaternion from_matrix(const Matrix3<T>& r) noexcept {
    const T m00 = r(0, 0), m11 = r(1, 1), m22 = r(2, 2);
    const T tw = T(1) + m00 + m11 + m22;  // 4w^2
    const T tx = T(1) + m00 - m11 - m22;  // 4x^2
    const T ty = T(1) - m00 + m11 - m22;  // 4y^2
    const T tz = T(1) - m00 - m11 + m22;  // 4z^2
    Quaternion<T> q;
    if (tw >= tx && tw >= ty && tw >= tz) {  // 4w * (w, x, y, z)
      q = {tw, r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)};
    } else if (tx >= ty && tx >= tz) {  // 4x * (w, x, y, z)
      q = {r(2, 1) - r(1, 2), tx, r(0, 1) + r(1, 0), r(0, 2) + r(2, 0)};
    } else if (ty >= tz) {  // 4y * (w, x, y, z)
      q = {r(0, 2) - r(2, 0), r(0, 1) + r(1, 0), ty, r(1, 2) + r(2, 1)};
    } else {  // 4z * (w, x, y, z)
      q = {r(1, 0) - r(0, 1), r(0, 2) + r(2, 0), r(1, 2) + r(2, 1), tz};
    }
    return q.normalized();
  }

  /// From an Eigen quaternion (or a Map of one), normalised as from_wxyz does.
  template <class Derived>
  explicit UnitQuaternion(const Eigen::QuaternionBase<Derived>& q)
      : UnitQuaternion(Quaternion<T>(q).normalized()) {}
  [[nodiscard]] Eigen::Quaternion<T> to_eigen() const { return q_.to_eigen(); }

  [[nodiscard]] constexpr const T& w() const noexcept { return q_.w(); }
  [[nodiscard]] constexpr const T& x() const noexcept { return q_.x(); }
  [[nodiscard]] constexpr const T& y() const noexcept { return q_.y(); }
  [[nodiscard]] constexpr const T& z() const noexcept { return q_.z(); }
  [[nodiscard]] constexpr Vector3<T> vec() const noexcept { return q_.vec(); }
  /// Pointer to the storage x, y, z, w (read only: writing could break the invariant).
  [[nodiscard]] constexpr const T* data() const noexcept { return q_.data(); }
  /// The same four components as a general quaternion.
  [[nodiscard]] constexpr const Quaternion<T>& quaternion() const noexcept { return q_; }
  constexpr operator const Quaternion<T>&() const noexcept {  // NOLINT(google-explicit-constructor)
    return q_;
  }

  /// The inverse rotation; for a unit quaternion the conjugate is the inverse.
  [[nodiscard]] constexpr UnitQuaternion conjugate() const noexcept {
    return UnitQuaternion(q_.conjugate());
  }
  [[nodiscard]] constexpr UnitQuaternion inverse() const noexcept { return conjugate(); }

  /// p' = q (0, p) conj(q), in the form p + 2w (v x p) + 2 v x (v x p) with
  /// t = 2 (v x p): 15 multiplications and 15 additions (Rodrigues' formula, the cheap way).
  [[nodiscard]] constexpr Vector3<T> rotate(const Vector3<T>& p) const noexcept {
    const Vector3<T> v = q_.vec();
    const Vector3<T> t = T(2) * v.cross(p);
    return p + q_.w() * t + v.cross(t);
  }
  /// Rotates an Eigen 3-vector expression; returns an Eigen vector.
  template <class Derived>
    requires EigenVector3<Derived, T>
  [[nodiscard]] Eigen::Matrix<T, 3, 1> rotate(const Eigen::MatrixBase<Derived>& p) const {
    return rotate(Vector3<T>(p)).to_eigen();
  }

  /// The rotation angle in [0, pi], as 2 atan2(|v|, |w|): accurate for tiny angles and
  /// near pi, where acos(w) is not.
  [[nodiscard]] constexpr T angle() const noexcept {
    return T(2) * math::atan2(q_.vec().norm(), math::abs(q_.w()));
  }
  /// The unit rotation axis that goes with angle() (the sign of v flipped when w < 0, so
  /// that the angle is in [0, pi]). The identity has no axis: it gives (1, 0, 0), as
  /// Eigen's AngleAxis does. NaN gives NaN.
  [[nodiscard]] constexpr Vector3<T> axis() const noexcept {
    const Vector3<T> u = q_.vec().normalized();
    if (u == Vector3<T>{}) return Vector3<T>::unit_x();
    return q_.w() < T(0) ? -u : u;
  }

  /// The rotation matrix R with R p == rotate(p):
  /// R = I + 2w [v]x + 2 [v]x^2 (the unit form; assumes |q| = 1).
  [[nodiscard]] constexpr Matrix3<T> to_matrix() const noexcept {
    const T w = q_.w(), x = q_.x(), y = q_.y(), z = q_.z();
    const T x2 = x + x, y2 = y + y, z2 = z + z;
    const T xx = x * x2, yy = y * y2, zz = z * z2;
    const T xy = x * y2, xz = x * z2, yz = y * z2;
    const T wx = w * x2, wy = w * y2, wz = w * z2;
    return {T(1) - (yy + zz), xy - wz,           xz + wy,
            xy + wz,           T(1) - (xx + zz), yz - wx,
            xz - wy,           yz + wx,           T(1) - (xx + yy)};
  }

  /// Composition: (a * b) applies b first, then a.
  friend constexpr UnitQuaternion operator*(const UnitQuaternion& a,
                                            const UnitQuaternion& b) noexcept {
    return UnitQuaternion(a.q_ * b.q_);
  }
  constexpr UnitQuaternion& operator*=(const UnitQuaternion& b) noexcept {
    return *this = *this * b;
  }
  friend constexpr Vector3<T> operator*(const UnitQuaternion& q, const Vector3<T>& p) noexcept {
    return q.rotate(p);
  }
  template <class Derived>
    requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const UnitQuaternion& q,
                                          const Eigen::MatrixBase<Derived>& p) {
    return q.rotate(p);
  }
  /// -q: the same rotation, the other sheet of the double cover.
  friend constexpr UnitQuaternion operator-(const UnitQuaternion& a) noexcept {
    return UnitQuaternion(-a.q_);
  }
  // Arithmetic that leaves the unit sphere gives a general Quaternion.
  friend constexpr Quaternion<T> operator+(const UnitQuaternion& a,
                                           const UnitQuaternion& b) noexcept {
    return a.q_ + b.q_;
  }
  friend constexpr Quaternion<T> operator-(const UnitQuaternion& a,
                                           const UnitQuaternion& b) noexcept {
    return a.q_ - b.q_;
  }
  friend constexpr Quaternion<T> operator*(const UnitQuaternion& a, T s) noexcept {
    return a.q_ * s;
  }
  friend constexpr Quaternion<T> operator*(T s, const UnitQuaternion& a) noexcept {
    return s * a.q_;
  }
  friend constexpr Quaternion<T> operator/(const UnitQuaternion& a, T s) noexcept {
    return a.q_ / s;
  }
  /// Exact component-wise equality: q != -q although both are the same rotation.
  friend constexpr bool operator==(const UnitQuaternion& a, const UnitQuaternion& b) noexcept {
    return a.q_ == b.q_;
  }

 private:
  constexpr explicit UnitQuaternion(const Quaternion<T>& q) noexcept : q_(q) {}
  friend class Quaternion<T>;

  static constexpr T series_threshold() noexcept {
    if constexpr (math::StandardFloat<T>) {
      return math::sqrt(math::sqrt(std::numeric_limits<T>::epsilon()));
    } else {
      return T(1e-4);
    }
  }

  Quaternion<T> q_{T(1), T(0), T(0), T(0)};
};

template <class T>
constexpr T dot(const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) noexcept {
  return dot(a.quaternion(), b.quaternion());
}

template <class T>
constexpr UnitQuaternion<T> Quaternion<T>::normalized() const noexcept {
  const T n2 = squared_norm();
  if (detail::squared_norm_is_safe(n2)) return UnitQuaternion<T>(*this / math::sqrt(n2));
  const T m = detail::max_abs(c_);
  if (m == T(0)) return UnitQuaternion<T>{};
  if (!(m == m) || m == std::numeric_limits<T>::infinity()) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return UnitQuaternion<T>(Quaternion{nan, nan, nan, nan});
  }
  const Quaternion s = *this / m;
  return UnitQuaternion<T>(s / math::sqrt(s.squared_norm()));
}

/// q^t = cos(t theta) + u sin(t theta) for q = cos(theta) + u sin(theta), theta in
/// [0, pi] taken from q itself (not from the shorter of q and -q), so that pow(q, 1/2)^2
/// == q for every q, w < 0 included; pow(q, t) rotates by t times q's rotation angle
/// when w >= 0. Any real t, negative and above 1 included. The identity (and -1, where
/// the axis is undefined) keeps its axis-free form: pow(1, t) = 1, pow(-1, t) =
/// cos(t pi) + i sin(t pi), with the x axis as documented for axis().
template <class T>
constexpr UnitQuaternion<T> pow(const UnitQuaternion<T>& q, T t) noexcept {
  const Vector3<T> v = q.vec();
  const T n = v.norm();
  const T theta = math::atan2(n, q.w());  // in [0, pi]
  const Vector3<T> u = n == T(0) ? Vector3<T>::unit_x() : v / n;
  const auto sc = math::sin_cos(t * theta);
  return Quaternion<T>{sc.cos, u * sc.sin}.normalized();
}

using UnitQuaternionf = UnitQuaternion<float>;
using UnitQuaterniond = UnitQuaternion<double>;
using UnitQuaternionld = UnitQuaternion<long double>;

}  // namespace hamilton

#endif  // HAMILTON_UNIT_QUATERNION_HPP
