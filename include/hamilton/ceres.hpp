// SPDX-License-Identifier: MIT
// hamilton/ceres.hpp - a Ceres Solver manifold for every Lie group's element storage
// (LieGroupManifold<G>: Rotation2DManifold, UnitQuaternionManifold, Transform2DManifold,
// TransformManifold, SimilarityManifold, ExtendedPoseManifold), opt-in like fmt.hpp: include
// it only where Ceres is; hamilton itself needs Eigen alone. Every manifold has hamilton's
// tangent space (right perturbations, Plus(x, d) = x Exp(d), Minus(y, x) = Log(x^-1 y)) and
// the storage layout of its element's from_storage / to_storage (docs/ceres.md has the
// table).
//
// For SO(3), the parameter block holds (x, y, z, w), UnitQuaternion's storage order and Eigen's
// (read and written by UnitQuaternion::from_storage and to_storage); ceres/rotation.h's functions
// and ceres::QuaternionManifold take (w, x, y, z) instead (docs/ceres.md). The tangent
// space is hamilton's (docs/lie-groups.md): a right perturbation by a rotation vector of
// the full angle, Plus(q, d) = q Exp(d), Minus(p, q) = Log(q^-1 p). Ceres' own
// EigenQuaternionManifold perturbs on the left by half the angle, Exp(2 d') q; the two
// agree for d = 2 R(q)^T d' (tests/ceres_test.cpp checks this). Minus differs in one more
// way: Ceres' is not always the short way (for x^-1 y with w < 0 its angle is between pi
// and 2 pi), hamilton's is (|Minus| <= pi), so the two give the same rotation but can differ
// by a full turn as vectors.
#ifndef HAMILTON_CERES_HPP
#define HAMILTON_CERES_HPP

#include <cstddef>

#include <ceres/manifold.h>

#include <Eigen/Core>

#include "hamilton/extended_pose.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/se2.hpp"
#include "hamilton/se23.hpp"
#include "hamilton/se3.hpp"
#include "hamilton/sim3.hpp"
#include "hamilton/similarity.hpp"
#include "hamilton/so2.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/transform2d.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

namespace detail::ceres_manifold {

// Row-major dense blocks: j has `cols` columns; the helpers write one entry or one block.
inline void put(double* j, int cols, int r, int c, double v) noexcept { j[r * cols + c] = v; }
// The 3x3 block m (m(i, k) scaled by s) at (r, c).
inline void put3(double* j, int cols, int r, int c, const Matrix3<double>& m, double s,
                 bool transpose) noexcept {
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      put(j, cols, r + int(i), c + int(k), s * (transpose ? m(k, i) : m(i, k)));
    }
  }
}
// P(q) = d(q Exp(d))/dd at d = 0 = [w I + [v]x; -v^T] / 2 (4x3, rows x, y, z, w) at (r, c),
// with q = (v, w) stored x, y, z, w at q.
inline void put_quaternion_plus(double* j, int cols, int r, int c, const double* q) noexcept {
  const double vx = q[0], vy = q[1], vz = q[2], w = q[3];
  const double p[12] = {w, -vz, vy, vz, w, -vx, -vy, vx, w, -vx, -vy, -vz};
  for (int i = 0; i < 12; ++i) put(j, cols, r + i / 3, c + i % 3, 0.5 * p[i]);
}
// M(q) = d Log(q^-1 p)/dp at p = q = 2 [w I - [v]x, -v] (3x4) at (r, c); M(q) P(q) = I for
// unit q (P^T P = I / 4 and M = 4 P^T).
inline void put_quaternion_minus(double* j, int cols, int r, int c, const double* q) noexcept {
  const double vx = q[0], vy = q[1], vz = q[2], w = q[3];
  const double m[12] = {w, vz, -vy, -vx, -vz, w, vx, -vy, vy, -vx, w, -vz};
  for (int i = 0; i < 12; ++i) put(j, cols, r + i / 4, c + i % 4, 2 * m[i]);
}

/// The analytic Jacobians of LieGroupManifold for one element type E: plus(x, j) writes
/// d storage(x Exp(d))/dd at d = 0 (row-major, E::storage_size x dof), minus(x, j) writes
/// d Log(x^-1 y)/d storage(y) at y = x (dof x E::storage_size). Both are the chain rule
/// through the first-order terms: x Exp(d) = x (I + hat(d)) + O(d^2) (the right Jacobian
/// Jr(0) = I), and Log(x^-1 y) = Jr^-1(0) (x^-1 y - I)^vee + O(|y - x|^2) with Jr^-1(0) =
/// I. Every formula holds for x a group element (a unit rotation part); at other x it is the
/// same expression evaluated there (docs/ceres.md).
template <class E>
struct Jacobians;

/// SO(2), storage (c, s) = (re, im), tangent theta: x Exp(d) = (c - s d, s + c d) to first
/// order, so Plus: [-s; c]; Log(x^-1 y) = atan2(c y_s - s y_c, c y_c + s y_s), so Minus:
/// [-s, c].
template <>
struct Jacobians<Rotation2D<double>> {
  /// [-s; c] (2x1).
  static void plus(const double* x, double* j) noexcept {
    j[0] = -x[1];
    j[1] = x[0];
  }
  /// [-s, c] (1x2).
  static void minus(const double* x, double* j) noexcept {
    j[0] = -x[1];
    j[1] = x[0];
  }
};

/// SO(3), storage (x, y, z, w), tangent a rotation vector: Plus P(q) = [w I + [v]x; -v^T] / 2
/// (4x3), Minus M(q) = 2 [w I - [v]x, -v] (3x4).
template <>
struct Jacobians<UnitQuaternion<double>> {
  /// P(q), 4x3.
  static void plus(const double* x, double* j) noexcept { put_quaternion_plus(j, 3, 0, 0, x); }
  /// M(q), 3x4.
  static void minus(const double* x, double* j) noexcept { put_quaternion_minus(j, 4, 0, 0, x); }
};

/// SE(2), storage (c, s, tx, ty), tangent (v_x, v_y, theta) (Sophus' order): x Exp(d) =
/// (z (1 + i theta), R v + t) to first order, so Plus = [0 0 -s; 0 0 c; R 0] (4x3); the
/// translation of x^-1 y is R^T (t_y - t_x) and the tangent's v is V(theta)^-1 of it with
/// V(0) = I, so Minus = [0 R^T; -s c 0 0] (3x4), R = [c -s; s c].
template <>
struct Jacobians<Transform2D<double>> {
  /// Plus, 4x3.
  static void plus(const double* x, double* j) noexcept {
    const double c = x[0], s = x[1];
    const double m[12] = {0, 0, -s, 0, 0, c, c, -s, 0, s, c, 0};
    for (int i = 0; i < 12; ++i) j[i] = m[i];
  }
  /// Minus, 3x4.
  static void minus(const double* x, double* j) noexcept {
    const double c = x[0], s = x[1];
    const double m[12] = {0, 0, c, s, 0, 0, -s, c, -s, c, 0, 0};
    for (int i = 0; i < 12; ++i) j[i] = m[i];
  }
};

/// SE(3), storage (q, t) = (qx, qy, qz, qw, tx, ty, tz), tangent (rho, theta): x Exp(d) =
/// (q Exp(theta), R rho + t) to first order, so Plus = [0 P(q); R 0] (7x6); Log(x^-1 y)
/// has rho = R^T (t_y - t_x) and theta = Log(q_x^-1 q_y) to first order, so Minus =
/// [0 R^T; M(q) 0] (6x7).
template <>
struct Jacobians<Transform<double>> {
  /// Plus, 7x6.
  static void plus(const double* x, double* j) noexcept {
    for (int i = 0; i < 42; ++i) j[i] = 0;
    put_quaternion_plus(j, 6, 0, 3, x);
    put3(j, 6, 4, 0, UnitQuaternion<double>::from_storage(x).to_matrix(), 1, false);
  }
  /// Minus, 6x7.
  static void minus(const double* x, double* j) noexcept {
    for (int i = 0; i < 42; ++i) j[i] = 0;
    put3(j, 7, 0, 4, UnitQuaternion<double>::from_storage(x).to_matrix(), 1, true);
    put_quaternion_minus(j, 7, 3, 0, x);
  }
};

/// Sim(3), storage (q, t, s) = (qx, qy, qz, qw, tx, ty, tz, s), tangent (upsilon, omega,
/// sigma) (Sophus' order): x Exp(d) = (q Exp(omega), s R upsilon + t, s (1 + sigma)) to
/// first order, so Plus = [0 P(q) 0; s R 0 0; 0 0 s] (8x7); x^-1 y = (q_x^-1 q_y,
/// R^T (t_y - t_x) / s, s_y / s) and Log near the identity is (t', Log q', log s') to first
/// order, so Minus = [0 R^T / s 0; M(q) 0 0; 0 0 1 / s] (7x8).
template <>
struct Jacobians<Similarity<double>> {
  /// Plus, 8x7.
  static void plus(const double* x, double* j) noexcept {
    for (int i = 0; i < 56; ++i) j[i] = 0;
    put_quaternion_plus(j, 7, 0, 3, x);
    put3(j, 7, 4, 0, UnitQuaternion<double>::from_storage(x).to_matrix(), x[7], false);
    put(j, 7, 7, 6, x[7]);
  }
  /// Minus, 7x8.
  static void minus(const double* x, double* j) noexcept {
    for (int i = 0; i < 56; ++i) j[i] = 0;
    const double inv = 1 / x[7];
    put3(j, 8, 0, 4, UnitQuaternion<double>::from_storage(x).to_matrix(), inv, true);
    put_quaternion_minus(j, 8, 3, 0, x);
    put(j, 8, 6, 7, inv);
  }
};

/// SE_2(3), storage (p, q, v) = (px, py, pz, qx, qy, qz, qw, vx, vy, vz) (manif's layout),
/// tangent (rho, theta, nu) (manif's order; Exp turns rho into the position, nu into the
/// velocity): x Exp(d) = (R rho + p, q Exp(theta), R nu + v) to first order, so Plus =
/// [R 0 0; 0 P(q) 0; 0 0 R] (10x9) and Minus = [R^T 0 0; 0 M(q) 0; 0 0 R^T] (9x10).
template <>
struct Jacobians<ExtendedPose<double>> {
  /// Plus, 10x9.
  static void plus(const double* x, double* j) noexcept {
    for (int i = 0; i < 90; ++i) j[i] = 0;
    const Matrix3<double> r = UnitQuaternion<double>::from_storage(x + 3).to_matrix();
    put3(j, 9, 0, 0, r, 1, false);
    put_quaternion_plus(j, 9, 3, 3, x + 3);
    put3(j, 9, 7, 6, r, 1, false);
  }
  /// Minus, 9x10.
  static void minus(const double* x, double* j) noexcept {
    for (int i = 0; i < 90; ++i) j[i] = 0;
    const Matrix3<double> r = UnitQuaternion<double>::from_storage(x + 3).to_matrix();
    put3(j, 10, 0, 0, r, 1, true);
    put_quaternion_minus(j, 10, 3, 3, x + 3);
    put3(j, 10, 6, 7, r, 1, true);
  }
};

}  // namespace detail::ceres_manifold

/// The Plus and Minus of LieGroupManifold<G> on any scalar (double, or ceres::Jet for
/// ceres::AutoDiffManifold<LieGroupPlusMinus<G>, storage_size, G::dof>): x and the results
/// are elements in the storage layout of G::Element<T>::from_storage / to_storage, delta
/// and the difference tangents in the order of G::Tangent's operator[].
template <class G>
struct LieGroupPlusMinus {
  /// x_plus_delta = x Exp(delta) (G::plus).
  template <class T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    using E = typename G::template Element<T>;
    using Tau = typename G::template Tangent<T>;
    G::template plus<T>(E::from_storage(x),
                        Tau::from_eigen(Eigen::Map<const Eigen::Matrix<T, int(G::dof), 1>>(delta)))
        .to_storage(x_plus_delta);
    return true;
  }
  /// y_minus_x = Log(x^-1 y) (G::minus), the rotation part of length at most pi.
  template <class T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    using E = typename G::template Element<T>;
    const auto tau = G::template minus<T>(E::from_storage(y), E::from_storage(x));
    for (std::size_t i = 0; i < G::dof; ++i) y_minus_x[i] = tau[i];
    return true;
  }
};

/// A ceres::Manifold for the group G (a Group descriptor: so2::Group, so3::Group, ...):
/// the parameter block is G::Element<double>'s storage (AmbientSize = storage_size), the
/// tangent space hamilton's (TangentSize = G::dof, right perturbations): Plus(x, d) =
/// x Exp(d), Minus(y, x) = Log(x^-1 y). PlusJacobian and MinusJacobian are analytic
/// (row-major; the formulas of each group are in detail::ceres_manifold::Jacobians and in
/// docs/ceres.md), MinusJacobian(x) * PlusJacobian(x) = I at every element x.
template <class G>
class LieGroupManifold final : public ceres::Manifold {
 public:
  /// The element type of the parameter block.
  using Element = typename G::template Element<double>;
  /// The number of doubles in the parameter block.
  static constexpr int ambient_size = int(Element::storage_size);
  /// The number of tangent components.
  static constexpr int tangent_size = int(G::dof);

  /// Element::storage_size.
  int AmbientSize() const override { return ambient_size; }
  /// G::dof.
  int TangentSize() const override { return tangent_size; }
  /// x_plus_delta = x Exp(delta).
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    return LieGroupPlusMinus<G>{}.Plus(x, delta, x_plus_delta);
  }
  /// d(x Exp(d))/dd at d = 0, ambient_size x tangent_size, row-major.
  bool PlusJacobian(const double* x, double* jacobian) const override {
    detail::ceres_manifold::Jacobians<Element>::plus(x, jacobian);
    return true;
  }
  /// y_minus_x = Log(x^-1 y).
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    return LieGroupPlusMinus<G>{}.Minus(y, x, y_minus_x);
  }
  /// d Log(x^-1 y)/dy at y = x, tangent_size x ambient_size, row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override {
    detail::ceres_manifold::Jacobians<Element>::minus(x, jacobian);
    return true;
  }
};

/// SO(2) on a Rotation2D stored (re, im); tangent the angle.
using Rotation2DManifold = LieGroupManifold<so2::Group>;
/// SO(3) on a UnitQuaternion stored (x, y, z, w); tangent a rotation vector (full angle).
using UnitQuaternionManifold = LieGroupManifold<so3::Group>;
/// SE(2) on a Transform2D stored (re, im, tx, ty); tangent (v_x, v_y, theta).
using Transform2DManifold = LieGroupManifold<se2::Group>;
/// SE(3) on a Transform stored (qx, qy, qz, qw, tx, ty, tz); tangent (rho, theta).
using TransformManifold = LieGroupManifold<se3::Group>;
/// Sim(3) on a Similarity stored (qx, qy, qz, qw, tx, ty, tz, s); tangent (upsilon, omega,
/// sigma).
using SimilarityManifold = LieGroupManifold<sim3::Group>;
/// SE_2(3) on an ExtendedPose stored (px, py, pz, qx, qy, qz, qw, vx, vy, vz); tangent
/// (rho, theta, nu).
using ExtendedPoseManifold = LieGroupManifold<se23::Group>;

/// The functor of Rotation2DManifold, for ceres::AutoDiffManifold<..., 2, 1>.
using Rotation2DPlusMinus = LieGroupPlusMinus<so2::Group>;
/// The functor of UnitQuaternionManifold, for ceres::AutoDiffManifold<..., 4, 3>.
using UnitQuaternionPlusMinus = LieGroupPlusMinus<so3::Group>;
/// The functor of Transform2DManifold, for ceres::AutoDiffManifold<..., 4, 3>.
using Transform2DPlusMinus = LieGroupPlusMinus<se2::Group>;
/// The functor of TransformManifold, for ceres::AutoDiffManifold<..., 7, 6>.
using TransformPlusMinus = LieGroupPlusMinus<se3::Group>;
/// The functor of SimilarityManifold, for ceres::AutoDiffManifold<..., 8, 7>.
using SimilarityPlusMinus = LieGroupPlusMinus<sim3::Group>;
/// The functor of ExtendedPoseManifold, for ceres::AutoDiffManifold<..., 10, 9>.
using ExtendedPosePlusMinus = LieGroupPlusMinus<se23::Group>;

}  // namespace hamilton

#endif  // HAMILTON_CERES_HPP
