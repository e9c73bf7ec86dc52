// SPDX-License-Identifier: MIT
// hamilton/unit_quaternion.hpp - UnitQuaternion<T>, a rotation of 3-space.
//
// Active rotations in right-handed frames: q rotates a point p as p' = q (0, p) conj(q),
// and (q2 * q1) applies q1 first, so to_matrix(q2 * q1) == to_matrix(q2) * to_matrix(q1).
// Unit quaternions are the double cover of SO(3): q and -q are the same rotation (and
// compare unequal with ==, which compares components).
#ifndef HAMILTON_UNIT_QUATERNION_HPP
#define HAMILTON_UNIT_QUATERNION_HPP

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include <Eigen/Geometry>

#include "hamilton/detail/kernels.hpp"
#include "hamilton/detail/rotation_kernels.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// A unit quaternion, used as a rotation. Invariant: |q| = 1 to rounding, established by
/// every factory (which normalise, or compute unit components directly) except unchecked(); NaN
/// input yields NaN components, which is the one documented way to leave the invariant. The inverse
/// is the conjugate. A default-constructed UnitQuaternion is the identity. Layout: exactly four T
/// in the order x, y, z, w, like Quaternion<T>.
template <Real T>
class UnitQuaternion {
 public:
  using Scalar = T;  ///< The component type.

  /// The identity rotation 1 + 0i + 0j + 0k.
  constexpr UnitQuaternion() noexcept = default;
  /// The same rotation in scalar U: the components converted with static_cast and
  /// normalised again in U, so that the result is unit to U's rounding (a float rotation
  /// widened to double is unit to float's rounding only, before the normalisation);
  /// cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion<U> cast() const noexcept {
    return UnitQuaternion<U>(*this);
  }
  /// From a rotation of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit UnitQuaternion(const UnitQuaternion<U>& o) noexcept
      : q_(Quaternion<T>(o.quaternion()).normalized()) {}
  /// The identity rotation.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion identity() noexcept { return {}; }
  /// q / |q| as a rotation (Quaternion::normalized): the zero quaternion gives the
  /// identity, a NaN or infinite component all NaN.
  HAMILTON_HOST_DEVICE constexpr explicit UnitQuaternion(const Quaternion<T>& q) noexcept
      : q_(q.normalized()) {}

  /// w + xi + yj + zk divided by its norm (see Quaternion::normalized for zero and NaN).
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_wxyz(T w, T x, T y, T z) noexcept {
    return UnitQuaternion(Quaternion<T>{w, x, y, z});
  }
  /// From four components in a span, scalar first, normalised as from_wxyz(w, x, y, z).
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_wxyz(
      std::span<const T, 4> wxyz) noexcept {
    return UnitQuaternion(Quaternion<T>::from_wxyz(wxyz));
  }
  /// xi + yj + zk + w (components listed scalar last) divided by its norm, as from_wxyz.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_xyzw(T x, T y, T z, T w) noexcept {
    return UnitQuaternion(Quaternion<T>{w, x, y, z});
  }
  /// From four components in a span, scalar last (Eigen's storage order), normalised.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_xyzw(
      std::span<const T, 4> xyzw) noexcept {
    return UnitQuaternion(Quaternion<T>::from_xyzw(xyzw));
  }
  /// Wraps q without normalising. Precondition (not checked): |q| = 1 to rounding.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion unchecked(const Quaternion<T>& q) noexcept {
    return UnitQuaternion(Adopt{}, q);
  }
  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 4;
  /// The rotation stored as four T at `xyzw`, in the order x, y, z, w, wrapped as they are
  /// (no normalisation, as unchecked()). This is hamilton's storage order and Eigen's:
  /// Eigen::Map<const Eigen::Quaternion<T>>(xyzw) reads the same buffer as the same
  /// quaternion. It is not the order of Ceres' ceres/rotation.h or ceres::QuaternionManifold,
  /// which are w first. Precondition (not checked): the four have norm 1 to rounding, as a
  /// Ceres parameter block kept unit by UnitQuaternionManifold and a buffer written by
  /// to_storage() have. For components read from outside, from_xyzw normalises them and
  /// checked_from_xyzw (hamilton/checked.hpp) says whether they are a rotation.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_storage(const T* xyzw) noexcept {
    return UnitQuaternion(Adopt{}, Quaternion<T>{xyzw[3], xyzw[0], xyzw[1], xyzw[2]});
  }
  /// from_storage(xyzw.data()): the four components x, y, z, w of a span, wrapped as they are.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_storage(
      std::span<const T, 4> xyzw) noexcept {
    return from_storage(xyzw.data());
  }
  /// Writes the components to four T at `xyzw` in the order x, y, z, w (Eigen's order, read
  /// back by from_storage() and by Eigen::Map<Eigen::Quaternion<T>>(xyzw)).
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* xyzw) const noexcept {
    xyzw[0] = x();
    xyzw[1] = y();
    xyzw[2] = z();
    xyzw[3] = w();
  }
  /// to_storage(xyzw.data()): writes x, y, z, w to a span of four.
  HAMILTON_HOST_DEVICE constexpr void to_storage(std::span<T, 4> xyzw) const noexcept {
    to_storage(xyzw.data());
  }

  /// The rotation by `angle` radians about `axis` (right-hand rule). The axis need not be
  /// unit: it is normalised here, without overflow or underflow for any finite length. A
  /// zero axis gives the identity (for every angle); NaN in either argument, or an
  /// infinite axis component, gives all NaN.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_axis_angle(const Vector3<T>& axis,
                                                                       T angle) noexcept {
    const Vector3<T> u = axis.normalized();
    if (math::detail::is_nan(u[0]) || math::detail::is_nan(angle)) {  // NaN before zero
      return unchecked(detail::nan_quaternion<T>());
    }
    if (u == Vector3<T>{}) return {};
    const auto sc = math::sin_cos(angle / T(2));
    return unchecked(Quaternion<T>{sc.cos, u * sc.sin});
  }

  /// The rotation of a rotation matrix, by Shepperd's pivot method (J. Guidance and
  /// Control 1(3), 1978), made scale-aware: with s = |M|_F / sqrt(3), the four values
  /// s + m00 + m11 + m22, s + m00 - m11 - m22, ... are 4sw^2, 4sx^2, 4sy^2, 4sz^2 for M = sR;
  /// one of at least s (w's where the trace is >= 0, else that of the largest diagonal entry)
  /// heads a row of the symmetric 4x4 matrix proportional to (w, x, y, z), which is
  /// normalised. Hence:
  /// - a rotation, or a uniformly scaled one s R with s > 0, gives q exactly to rounding;
  /// - a perturbed rotation gives a nearby rotation; any finite matrix gives a unit result
  ///   (entries are rescaled first when they are huge or tiny);
  /// - a matrix with det < 0 (a reflection; -R for an improper orthogonal matrix) gives
  ///   the rotation of -M; the zero matrix gives the identity; NaN or inf entries give NaN.
  /// The sign is that of the pivot, which comes out positive (q or -q: the same rotation;
  /// see canonical()). A matrix within about sqrt(eps) of a rotation in Frobenius norm pays
  /// one square root and one division; other matrices one more square root.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_matrix(const Matrix3<T>& m) noexcept {
    if (!std::is_constant_evaluated()) {  // the common case, small enough to inline
      const T n2 = detail::squared_frobenius(m);
      if (detail::matrix_scale_is_safe(n2)) return from_safe_matrix(m, n2);
    }
    return from_any_matrix(m);
  }

 private:
  // The rest of from_matrix: huge, tiny, zero, NaN and inf entries, and constant
  // evaluation (where GCC allows no overflow, not even on the way).
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_any_matrix(
      const Matrix3<T>& m_in) noexcept {
    Matrix3<T> r = m_in;
    bool plain = true;
    if (std::is_constant_evaluated()) {
      const T m = detail::max_abs_entry(r);
      // m * m is formed only where it cannot overflow (m <= 1, or m itself in the safe
      // range), since GCC rejects an overflow in constant evaluation.
      plain =
          math::detail::exactly_equal(m, T(0)) ||
          ((m <= T(1) || detail::matrix_scale_is_safe(m)) && detail::matrix_scale_is_safe(m * m));
    }
    T n2 = plain ? detail::squared_frobenius(r) : T(0);
    if (!plain || !detail::matrix_scale_is_safe(n2)) {
      const T m = detail::max_abs_entry(r);
      if (math::detail::is_nan(m) ||
          math::detail::exactly_equal(m, math::constants<T>::infinity())) {
        return unchecked(detail::nan_quaternion<T>());
      }
      if (math::detail::exactly_equal(m, T(0))) return {};
      for (std::size_t c = 0; c < 3; ++c) {
        for (std::size_t i = 0; i < 3; ++i) r(i, c) /= m;
      }
      n2 = detail::squared_frobenius(r);
    }
    return from_safe_matrix(r, n2);
  }

  // from_matrix for entries in the safe range, n2 = |M|_F^2.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_safe_matrix(const Matrix3<T>& m_in,
                                                                        T n2) noexcept {
    Matrix3<T> r = m_in;
    if (r.determinant() < T(0)) r = -r;
    // s = |M|_F / sqrt(3), the scale of s R. For a rotation to within rounding (n2 = 3 (1 + e)
    // with |e| <= sqrt(eps)) its Taylor polynomial 1 + 3 e / 6 is exact to eps/8 (the
    // remainder is e^2/8), and the common case pays no square root for it.
    const T dev = n2 - T(3);
    const T s = math::abs(dev) <= T(detail::unit_scale_band<T>) ? T(1) + dev * (T(1) / T(6))
                                                                : math::sqrt(n2 * (T(1) / T(3)));
    const T m00 = r(0, 0), m11 = r(1, 1), m22 = r(2, 2);
    const T tw = s + m00 + m11 + m22;  // 4 s w^2
    const T tx = s + m00 - m11 - m22;  // 4 s x^2
    const T ty = s - m00 + m11 - m22;  // 4 s y^2
    const T tz = s - m00 - m11 + m22;  // 4 s z^2
    T w, x, y, z;
    // A pivot of at least s (a component of at least 1/2 for a rotation, so nothing cancels),
    // chosen on the diagonal alone so that the choice does not wait for s: w where the trace
    // is >= 0 (tw >= s; a rotation by at most 120 degrees, the likelier branch for arbitrary
    // rotations), else the largest diagonal entry (then tx - s = 2 m00 - trace >= -trace/3 > 0
    // for x, and likewise for y and z).
    if (m00 + m11 + m22 >= T(0)) {  // 4 s w (w, x, y, z)
      w = tw, x = r(2, 1) - r(1, 2), y = r(0, 2) - r(2, 0), z = r(1, 0) - r(0, 1);
    } else if (m00 >= m11 && m00 >= m22) {  // 4 s x (w, x, y, z)
      w = r(2, 1) - r(1, 2), x = tx, y = r(0, 1) + r(1, 0), z = r(0, 2) + r(2, 0);
    } else if (m11 >= m22) {  // 4 s y (w, x, y, z)
      w = r(0, 2) - r(2, 0), x = r(0, 1) + r(1, 0), y = ty, z = r(1, 2) + r(2, 1);
    } else {  // 4 s z (w, x, y, z)
      w = r(1, 0) - r(0, 1), x = r(0, 2) + r(2, 0), y = r(1, 2) + r(2, 1), z = tz;
    }
    // The pivot is at least s > 0 and the entries are in the safe range, so the plain norm neither
    // vanishes nor overflows: one division, then products.
    const T inv = T(1) / math::sqrt(w * w + x * x + y * y + z * z);
    return unchecked(Quaternion<T>{w * inv, x * inv, y * inv, z * inv});
  }

 public:
  /// The smallest rotation taking the direction of a to the direction of b (any lengths):
  /// axis a x b, angle atan2(|a x b|, a.b). With a and b scaled by powers of two (exactly)
  /// it is (|a||b| + a.b, a x b) normalised for a.b >= 0 and (|a x b|^2 / (|a||b| - a.b),
  /// a x b) for a.b < 0, using (|a||b| + a.b)(|a||b| - a.b) = |a x b|^2, with a x b from
  /// exact products: nothing cancels, so near-antiparallel inputs b = -a + e p rotate a onto
  /// b to a few ulp for every e down to 0. Parallel inputs (b an exact positive multiple of
  /// a) give the identity exactly;
  /// exactly antiparallel ones a half-turn about the axis a x e_k / |a x e_k|, e_k the
  /// coordinate axis least aligned with a. A zero vector gives the identity; NaN gives NaN.
  HAMILTON_HOST_DEVICE static constexpr UnitQuaternion from_two_vectors(
      const Vector3<T>& a, const Vector3<T>& b) noexcept {
    // Scaled by powers of two only (exact), so that parallel inputs have an exactly zero
    // cross product and every product below is in range.
    const Vector3<T> as = detail::scale_to_unit_binade(a);
    const Vector3<T> bs = detail::scale_to_unit_binade(b);
    if (math::detail::is_nan(as[0]) || math::detail::is_nan(bs[0])) {  // NaN before zero
      return unchecked(detail::nan_quaternion<T>());
    }
    if (as == Vector3<T>{} || bs == Vector3<T>{}) return {};
    Vector3<T> c = detail::accurate_cross(as, bs);
    // |a x b| this small, with |a| and |b| near 1, is sin(angle) far below rounding (< 3e-16
    // for float, 1e-146 for double), and its components have lost their relative precision
    // in the subnormals (their direction could give a half-turn about an axis not
    // perpendicular to a). Such inputs are parallel or antiparallel.
    if (!(c.squared_norm() >= detail::lowest_safe_squared_norm<T>())) c = Vector3<T>{};
    const T d = as.dot(bs);
    const T nn = as.norm() * bs.norm();
    if (d >= T(0)) return UnitQuaternion(Quaternion<T>{nn + d, c});
    if (c == Vector3<T>{}) {
      return unchecked(Quaternion<T>{T(0), detail::perpendicular(as.normalized())});
    }
    return UnitQuaternion(Quaternion<T>{c.squared_norm() / (nn - d), c});
  }

  /// A rotation drawn uniformly from SO(3) (Haar measure) with any standard uniform
  /// random bit generator, by Shoemake's method ("Uniform random rotations", Graphics
  /// Gems III, 1992): for u1, u2, u3 uniform in [0, 1), (sqrt(1-u1) sin 2pi u2,
  /// sqrt(1-u1) cos 2pi u2, sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3) as (x, y, z, w) is
  /// uniform on the unit 3-sphere. Three uniforms per rotation, drawn the same way on
  /// every standard library, so a seeded generator gives the same rotations everywhere.
  template <class URBG>
  static UnitQuaternion random(URBG& g) {
    const T u1 = detail::uniform01<T>(g);
    const T u2 = detail::uniform01<T>(g);
    const T u3 = detail::uniform01<T>(g);
    const T two_pi = T(2) * math::constants<T>::pi();
    const T r1 = math::sqrt(T(1) - u1), r2 = math::sqrt(u1);
    const auto a = math::sin_cos(two_pi * u2);
    const auto b = math::sin_cos(two_pi * u3);
    return UnitQuaternion(Quaternion<T>{r2 * b.cos, r1 * a.sin, r1 * a.cos, r2 * b.sin});
  }

  /// The same rotation with w >= 0 (and, when w == 0, the first nonzero of x, y, z
  /// positive): one representative of {q, -q}, so canonical forms compare with ==.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion canonical() const noexcept {
    const T w = q_.w(), x = q_.x(), y = q_.y(), z = q_.z();
    bool flip = w < T(0);
    if (math::detail::exactly_equal(w, T(0)))
      flip = x < T(0) || (math::detail::exactly_equal(x, T(0)) &&
                          (y < T(0) || (math::detail::exactly_equal(y, T(0)) && z < T(0))));
    return flip ? -*this : *this;
  }

  /// From an Eigen quaternion (or a Map of one), normalised as from_wxyz does.
  template <class Derived>
  explicit UnitQuaternion(const Eigen::QuaternionBase<Derived>& q)
      : UnitQuaternion(Quaternion<T>(q)) {}
  /// From an Eigen quaternion (or a Map of one), normalised: the same as the explicit
  /// constructor, the one way an Eigen quaternion becomes a rotation.
  template <class Derived>
  [[nodiscard]] static UnitQuaternion from_eigen(const Eigen::QuaternionBase<Derived>& q) {
    return UnitQuaternion(q);
  }
  /// To an Eigen quaternion with the same components (not renormalised).
  [[nodiscard]] Eigen::Quaternion<T> to_eigen() const { return q_.to_eigen(); }
  /// From an Eigen angle-axis pair (the axis is normalised here, as from_axis_angle does).
  explicit UnitQuaternion(const Eigen::AngleAxis<T>& aa)
      : UnitQuaternion(from_axis_angle(Vector3<T>(aa.axis()), aa.angle())) {}
  /// To an Eigen angle-axis pair with angle in [0, pi] and axis() as documented there.
  [[nodiscard]] Eigen::AngleAxis<T> to_angle_axis() const {
    return Eigen::AngleAxis<T>(angle(), axis().to_eigen());
  }

  /// The w (scalar) component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& w() const noexcept { return q_.w(); }
  /// The x (i) component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& x() const noexcept { return q_.x(); }
  /// The y (j) component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& y() const noexcept { return q_.y(); }
  /// The z (k) component.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T& z() const noexcept { return q_.z(); }
  /// The vector part (x, y, z).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> vec() const noexcept { return q_.vec(); }
  /// Pointer to the storage x, y, z, w (read only: writing could break the invariant).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const T* data() const noexcept { return q_.data(); }
  /// The same four components as a general quaternion.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr const Quaternion<T>& quaternion() const noexcept {
    return q_;
  }
  /// The same four components as a general quaternion (implicit; as quaternion()).
  HAMILTON_HOST_DEVICE constexpr operator const Quaternion<T>&()
      const noexcept {  // NOLINT(google-explicit-constructor)
    return q_;
  }

  /// The inverse rotation; for a unit quaternion the conjugate is the inverse.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion conjugate() const noexcept {
    return unchecked(q_.conjugate());
  }
  /// The inverse rotation: conjugate(), no division.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr UnitQuaternion inverse() const noexcept {
    return conjugate();
  }

  /// p' = q (0, p) conj(q), in the form p + 2w (v x p) + 2 v x (v x p) with
  /// t = 2 (v x p): 18 multiplications and 12 additions (Rodrigues' formula, the cheap way;
  /// Eigen's t = u + u is 15 and 15, the same 30 operations).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> rotate(
      const Vector3<T>& p) const noexcept {
    const auto r = detail::rotate_point<T>(q_.w(), q_.x(), q_.y(), q_.z(), p[0], p[1], p[2]);
    return {r.x, r.y, r.z};
  }
  /// Rotates an Eigen 3-vector expression; returns an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  [[nodiscard]] Eigen::Matrix<T, 3, 1> rotate(const Eigen::MatrixBase<Derived>& p) const {
    return rotate(Vector3<T>(p)).to_eigen();
  }

  /// The rotation angle in [0, pi], as 2 atan2(|v|, |w|): accurate for tiny angles and
  /// near pi, where acos(w) is not.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T angle() const noexcept {
    return T(2) * math::atan2(q_.vec().norm(), math::abs(q_.w()));
  }
  /// The unit rotation axis that goes with angle() (the sign of v flipped when w < 0, so
  /// that the angle is in [0, pi]). The identity has no axis: it gives (1, 0, 0), as
  /// Eigen's AngleAxis does. NaN gives NaN.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector3<T> axis() const noexcept {
    const Vector3<T> u = q_.vec().normalized();
    if (u == Vector3<T>{}) return Vector3<T>::unit_x();
    return q_.w() < T(0) ? -u : u;
  }

  /// The rotation matrix R with R p == rotate(p):
  /// R = I + 2w [v]x + 2 [v]x^2 (the unit form; assumes |q| = 1).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix3<T> to_matrix() const noexcept {
    const T w = q_.w(), x = q_.x(), y = q_.y(), z = q_.z();
    const T x2 = x + x, y2 = y + y, z2 = z + z;
    const T xx = x * x2, yy = y * y2, zz = z * z2;
    const T xy = x * y2, xz = x * z2, yz = y * z2;
    const T wx = w * x2, wy = w * y2, wz = w * z2;
    return {T(1) - (yy + zz), xy - wz, xz + wy, xy + wz,         T(1) - (xx + zz),
            yz - wx,          xz - wy, yz + wx, T(1) - (xx + yy)};
  }

  /// Composition: (a * b) applies b first, then a.
  HAMILTON_HOST_DEVICE friend constexpr UnitQuaternion operator*(const UnitQuaternion& a,
                                                                 const UnitQuaternion& b) noexcept {
    return unchecked(a.q_ * b.q_);
  }
  /// *this = *this * b: b is applied first, then the previous *this.
  HAMILTON_HOST_DEVICE constexpr UnitQuaternion& operator*=(const UnitQuaternion& b) noexcept {
    return *this = *this * b;
  }
  /// The rotation applied to a point: q.rotate(p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> act(const UnitQuaternion& q,
                                                       const Vector3<T>& p) noexcept {
    return q.rotate(p);
  }
  /// act(q, p) of an Eigen 3-vector expression, as an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> act(const UnitQuaternion& q, const Eigen::MatrixBase<Derived>& p) {
    return q.rotate(p);
  }
  /// Rotates p: q.rotate(p).
  HAMILTON_HOST_DEVICE friend constexpr Vector3<T> operator*(const UnitQuaternion& q,
                                                             const Vector3<T>& p) noexcept {
    return q.rotate(p);
  }
  /// Rotates an Eigen 3-vector expression: q.rotate(p), an Eigen vector.
  template <class Derived>
  requires EigenVector3<Derived, T>
  friend Eigen::Matrix<T, 3, 1> operator*(const UnitQuaternion& q,
                                          const Eigen::MatrixBase<Derived>& p) {
    return q.rotate(p);
  }
  /// -q: the same rotation, the other sheet of the double cover.
  HAMILTON_HOST_DEVICE friend constexpr UnitQuaternion operator-(const UnitQuaternion& a) noexcept {
    return unchecked(-a.q_);
  }
  // Arithmetic that leaves the unit sphere gives a general Quaternion.
  /// Component-wise sum, as a general Quaternion. Deprecated: a rotation type offers no
  /// sum (a Lie-group user reads a - b as the group minus); the algebra is Quaternion's.
  [[deprecated(
      "use a.quaternion() + b.quaternion(); for the rotation from b to a, so3::minus(a, "
      "b)")]] HAMILTON_HOST_DEVICE friend constexpr Quaternion<T>
  operator+(const UnitQuaternion& a, const UnitQuaternion& b) noexcept {
    return a.q_ + b.q_;
  }
  /// Component-wise difference, as a general Quaternion. Deprecated as operator+.
  [[deprecated(
      "use a.quaternion() - b.quaternion(); for the rotation from b to a, so3::minus(a, "
      "b)")]] HAMILTON_HOST_DEVICE friend constexpr Quaternion<T>
  operator-(const UnitQuaternion& a, const UnitQuaternion& b) noexcept {
    return a.q_ - b.q_;
  }
  /// Each component times s, as a general Quaternion.
  HAMILTON_HOST_DEVICE friend constexpr Quaternion<T> operator*(const UnitQuaternion& a,
                                                                T s) noexcept {
    return a.q_ * s;
  }
  /// Each component times s, as a general Quaternion.
  HAMILTON_HOST_DEVICE friend constexpr Quaternion<T> operator*(T s,
                                                                const UnitQuaternion& a) noexcept {
    return s * a.q_;
  }
  /// Each component divided by s, as a general Quaternion.
  HAMILTON_HOST_DEVICE friend constexpr Quaternion<T> operator/(const UnitQuaternion& a,
                                                                T s) noexcept {
    return a.q_ / s;
  }
  /// Exact component-wise equality: q != -q although both are the same rotation.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const UnitQuaternion& a,
                                                        const UnitQuaternion& b) noexcept {
    return a.q_ == b.q_;
  }

 private:
  struct Adopt {};
  // Wraps q as it is: the factories' results are unit by construction.
  HAMILTON_HOST_DEVICE constexpr UnitQuaternion(Adopt /*tag*/, const Quaternion<T>& q) noexcept
      : q_(q) {}

  Quaternion<T> q_{T(1), T(0), T(0), T(0)};
};

template <class T>
HAMILTON_HOST_DEVICE constexpr T dot(const UnitQuaternion<T>& a,
                                     const UnitQuaternion<T>& b) noexcept {
  return dot(a.quaternion(), b.quaternion());
}

/// True when a and b are the same rotation to within `tolerance` radians: the angle of
/// a^-1 b, from atan2 (so q and -q are the same rotation). NaN gives false.
template <class T>
HAMILTON_HOST_DEVICE constexpr bool is_same_rotation(
    const UnitQuaternion<T>& a, const UnitQuaternion<T>& b,
    std::type_identity_t<T> tolerance = T(8) * math::constants<T>::epsilon()) noexcept {
  return (a.conjugate() * b).angle() <= tolerance;
}

/// The result of swing_twist: q = swing * twist.
template <Real T>
struct SwingTwist {
  UnitQuaternion<T> swing;  ///< a rotation about an axis perpendicular to the twist axis
  UnitQuaternion<T> twist;  ///< a rotation about the twist axis
};

/// Splits q = swing * twist, twist a rotation about `axis` (any length) and swing about an
/// axis perpendicular to it: twist = (w, (v.n) n) normalised. When q has no component
/// about the axis at all (w = 0 and v perpendicular to n: q is a half-turn about an axis
/// perpendicular to n) the twist is undefined and the identity is returned, so swing = q;
/// a zero axis gives the same.
template <class T>
HAMILTON_HOST_DEVICE constexpr SwingTwist<T> swing_twist(
    const UnitQuaternion<T>& q, const std::type_identity_t<Vector3<T>>& axis) noexcept {
  const Vector3<T> n = axis.normalized();
  if (n == Vector3<T>{}) return {q, UnitQuaternion<T>{}};
  const Vector3<T> p = n * q.vec().dot(n);
  const Quaternion<T> t{q.w(), p};
  if (t == Quaternion<T>{}) return {q, UnitQuaternion<T>{}};
  const UnitQuaternion<T> twist(t);
  return {q * twist.conjugate(), twist};
}

/// q^t = cos(t theta) + u sin(t theta) for q = cos(theta) + u sin(theta), theta in
/// [0, pi] taken from q itself (not from the shorter of q and -q), so that pow(q, 1/2)^2
/// == q for every q, w < 0 included; pow(q, t) rotates by t times q's rotation angle
/// when w >= 0. Any real t, negative and above 1 included. The identity (and -1, where
/// the axis is undefined) keeps its axis-free form: pow(1, t) = 1, pow(-1, t) =
/// cos(t pi) + i sin(t pi), with the x axis as documented for axis().
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> pow(const UnitQuaternion<T>& q,
                                                     std::type_identity_t<T> t) noexcept {
  const Vector3<T> v = q.vec();
  const T n = v.norm();
  const T theta = math::atan2(n, q.w());  // in [0, pi]
  const Vector3<T> u = math::detail::exactly_equal(n, T(0)) ? Vector3<T>::unit_x() : v / n;
  const auto sc = math::sin_cos(t * theta);
  return UnitQuaternion(Quaternion<T>{sc.cos, u * sc.sin});
}

using UnitQuaternionf = UnitQuaternion<float>;
using UnitQuaterniond = UnitQuaternion<double>;
using UnitQuaternionld = UnitQuaternion<long double>;

}  // namespace hamilton

#endif  // HAMILTON_UNIT_QUATERNION_HPP
