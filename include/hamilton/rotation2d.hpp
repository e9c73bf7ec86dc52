// SPDX-License-Identifier: MIT
// hamilton/rotation2d.hpp - Rotation2D<T>, a plane rotation as a unit complex number.
//
// z = cos(theta) + i sin(theta) rotates the point p = x + iy to z p; composition is the
// complex product (commutative in 2-D), the inverse is the conjugate.
#ifndef HAMILTON_ROTATION2D_HPP
#define HAMILTON_ROTATION2D_HPP

#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Geometry>

#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/vector2.hpp"

namespace hamilton {

/// A rotation of the plane. Invariant: |z| = 1 to rounding (every factory normalises,
/// except unchecked()). Default: the identity. Layout: two T, real part first.
template <Real T>
class Rotation2D {
 public:
  using Scalar = T;  ///< The scalar type.

  constexpr Rotation2D() noexcept = default;
  /// The same rotation in scalar U: the components converted with static_cast and
  /// normalised again in U (from_complex); cast<T>() is a copy.
  template <Real U>
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D<U> cast() const noexcept {
    return Rotation2D<U>(*this);
  }
  /// From a rotation of another scalar, as cast<T>() (explicit).
  template <Real U>
  requires(!std::is_same_v<U, T>) HAMILTON_HOST_DEVICE
      constexpr explicit Rotation2D(const Rotation2D<U>& o) noexcept
      : Rotation2D(from_complex(static_cast<T>(o.real()), static_cast<T>(o.imag()))) {}
  /// The identity rotation (angle 0).
  HAMILTON_HOST_DEVICE static constexpr Rotation2D identity() noexcept { return {}; }
  /// The rotation by `angle` radians (counter-clockwise).
  HAMILTON_HOST_DEVICE static constexpr Rotation2D from_angle(T angle) noexcept {
    const auto sc = math::sin_cos(angle);
    return Rotation2D(sc.cos, sc.sin);
  }
  /// re + i im divided by its modulus (without overflow or underflow); zero gives the
  /// identity; NaN gives NaN.
  HAMILTON_HOST_DEVICE static constexpr Rotation2D from_complex(T re, T im) noexcept {
    if (math::detail::is_nan(re) || math::detail::is_nan(im)) {  // NaN before zero
      const T nan = math::constants<T>::quiet_nan();
      return Rotation2D(nan, nan);
    }
    const T m = math::abs(re) > math::abs(im) ? math::abs(re) : math::abs(im);
    if (math::detail::exactly_equal(m, T(0))) return {};
    if (math::detail::is_nan(m) || math::detail::exactly_equal(m, math::constants<T>::infinity())) {
      const T nan = math::constants<T>::quiet_nan();
      return Rotation2D(nan, nan);
    }
    const T a = re / m, b = im / m;
    const T n = math::sqrt(a * a + b * b);
    return Rotation2D(a / n, b / n);
  }
  /// The rotation nearest (Frobenius) to any 2x2 matrix M: (m00 + m11) + i (m10 - m01),
  /// normalised. Exact for rotations and scaled rotations; a matrix with no rotational
  /// part (m00 = -m11 and m01 = m10, e.g. a reflection) gives the identity.
  HAMILTON_HOST_DEVICE static constexpr Rotation2D from_matrix(const Matrix2<T>& m) noexcept {
    // Halved first when an entry is so large that the sums could overflow.
    const T lim = math::constants<T>::max() / T(4);
    const bool huge = math::abs(m(0, 0)) > lim || math::abs(m(1, 1)) > lim ||
                      math::abs(m(0, 1)) > lim || math::abs(m(1, 0)) > lim;
    const T s = huge ? T(0.5) : T(1);
    return from_complex(s * m(0, 0) + s * m(1, 1), s * m(1, 0) - s * m(0, 1));
  }
  /// Wraps (re, im) without normalising. Precondition: re^2 + im^2 = 1 to rounding.
  HAMILTON_HOST_DEVICE static constexpr Rotation2D unchecked(T re, T im) noexcept {
    return Rotation2D(re, im);
  }

  /// The number of T in the storage layout read by from_storage and written by to_storage.
  static constexpr std::size_t storage_size = 2;
  /// From two values (re, im), the real part first (Sophus' SO2 layout), wrapped as they are
  /// (no normalisation, as unchecked()): for buffers written by to_storage() and for
  /// parameter blocks a manifold keeps unit (hamilton/ceres.hpp).
  HAMILTON_HOST_DEVICE static constexpr Rotation2D from_storage(const T* re_im) noexcept {
    return Rotation2D(re_im[0], re_im[1]);
  }
  /// Writes (re, im) to re_im[0..1], the layout from_storage() reads.
  HAMILTON_HOST_DEVICE constexpr void to_storage(T* re_im) const noexcept {
    re_im[0] = c_[0];
    re_im[1] = c_[1];
  }

  /// From Eigen's Rotation2D (an angle).
  explicit Rotation2D(const Eigen::Rotation2D<T>& r) : Rotation2D(from_angle(r.angle())) {}
  /// From Eigen's Rotation2D, as the explicit constructor.
  [[nodiscard]] static Rotation2D from_eigen(const Eigen::Rotation2D<T>& r) {
    return Rotation2D(r);
  }
  /// To Eigen's Rotation2D, by angle().
  [[nodiscard]] Eigen::Rotation2D<T> to_eigen() const { return Eigen::Rotation2D<T>(angle()); }

  /// The real part (the cosine of the angle).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T real() const noexcept { return c_[0]; }
  /// The imaginary part (the sine of the angle).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T imag() const noexcept { return c_[1]; }
  /// The angle in (-pi, pi], from atan2: never -pi (an imaginary part just below zero
  /// beside a real part -1 has an atan2 that rounds to -pi; it is returned as +pi).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T angle() const noexcept {
    const T a = math::atan2(c_[1] + T(0), c_[0]);  // + 0 turns -0 into +0: pi
    // constants<T>::pi() rather than math::pi<T>: the same value, and it exists for
    // autodiff scalars (ceres::Jet) too.
    const T pi = math::constants<T>::pi();
    return math::detail::exactly_equal(a, -pi) ? pi : a;
  }
  /// The inverse rotation, the conjugate re - i im.
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D inverse() const noexcept {
    return Rotation2D(c_[0], -c_[1]);
  }
  /// re - i im, the same as inverse().
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Rotation2D conjugate() const noexcept {
    return inverse();
  }
  /// The rotation matrix [re -im; im re].
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Matrix2<T> to_matrix() const noexcept {
    return {c_[0], -c_[1], c_[1], c_[0]};
  }
  /// z p: (re x - im y, im x + re y).
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr Vector2<T> rotate(
      const Vector2<T>& p) const noexcept {
    return {c_[0] * p[0] - c_[1] * p[1], c_[1] * p[0] + c_[0] * p[1]};
  }

  /// Composition: the complex product a b (commutative); not renormalised.
  HAMILTON_HOST_DEVICE friend constexpr Rotation2D operator*(const Rotation2D& a,
                                                             const Rotation2D& b) noexcept {
    return Rotation2D(a.c_[0] * b.c_[0] - a.c_[1] * b.c_[1], a.c_[0] * b.c_[1] + a.c_[1] * b.c_[0]);
  }
  /// The rotation applied to a point: r.rotate(p).
  HAMILTON_HOST_DEVICE friend constexpr Vector2<T> act(const Rotation2D& r,
                                                       const Vector2<T>& p) noexcept {
    return r.rotate(p);
  }
  /// Rotates p: r.rotate(p).
  HAMILTON_HOST_DEVICE friend constexpr Vector2<T> operator*(const Rotation2D& r,
                                                             const Vector2<T>& p) noexcept {
    return r.rotate(p);
  }
  /// Exact component-wise equality.
  HAMILTON_HOST_DEVICE friend constexpr bool operator==(const Rotation2D& a,
                                                        const Rotation2D& b) noexcept {
    return a.c_[0] == b.c_[0] && a.c_[1] == b.c_[1];
  }

 private:
  HAMILTON_HOST_DEVICE constexpr Rotation2D(T re, T im) noexcept : c_{re, im} {}
  T c_[2]{T(1), T(0)};
};

/// Interpolation by angle along the shorter arc: a rotated by t times the angle of
/// a^-1 b (in (-pi, pi]); t = 0 gives a, t = 1 gives b to rounding; any real t. For b
/// exactly opposite a (angle pi) the arc is the counter-clockwise one.
template <class T>
HAMILTON_HOST_DEVICE constexpr Rotation2D<T> interpolate(const Rotation2D<T>& a,
                                                         const Rotation2D<T>& b,
                                                         std::type_identity_t<T> t) noexcept {
  if (math::detail::exactly_equal(t, T(0))) return a;
  if (math::detail::exactly_equal(t, T(1))) return b;
  return a * Rotation2D<T>::from_angle(t * (a.inverse() * b).angle());
}

using Rotation2Df = Rotation2D<float>;
using Rotation2Dd = Rotation2D<double>;

}  // namespace hamilton

#endif  // HAMILTON_ROTATION2D_HPP
