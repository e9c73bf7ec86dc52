// SPDX-License-Identifier: MIT
// hamilton/ceres.hpp - a Ceres Solver manifold for a UnitQuaternion's storage (opt-in, like
// fmt.hpp: include it only where Ceres is; hamilton itself needs Eigen alone).
//
// The parameter block holds (x, y, z, w), UnitQuaternion's storage order and Eigen's (read
// and written by UnitQuaternion::from_storage and to_storage); ceres/rotation.h's functions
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

#include <ceres/manifold.h>

#include "hamilton/so3.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The Plus and Minus of UnitQuaternionManifold on any scalar (double, or ceres::Jet for
/// ceres::AutoDiffManifold<UnitQuaternionPlusMinus, 4, 3>): x and the results are (x, y,
/// z, w), x unit (not checked), delta and the difference rotation vectors.
struct UnitQuaternionPlusMinus {
  /// x_plus_delta = x Exp(delta).
  template <class T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    const UnitQuaternion<T> r =
        so3::plus(UnitQuaternion<T>::from_storage(x), Vector3<T>::from_storage(delta));
    r.to_storage(x_plus_delta);
    return true;
  }
  /// y_minus_x = Log(x^-1 y), of length at most pi.
  template <class T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    so3::minus(UnitQuaternion<T>::from_storage(y), UnitQuaternion<T>::from_storage(x))
        .to_storage(y_minus_x);
    return true;
  }
};

/// A ceres::Manifold for a unit quaternion stored as (x, y, z, w), with hamilton's tangent
/// space (right perturbations, full-angle rotation vectors) and analytic Jacobians:
/// PlusJacobian(x) = d(x Exp(d))/dd at d = 0 = [w I + [v]x; -v^T] / 2 (4x3, row-major,
/// rows x, y, z, w) and MinusJacobian(x) = d Log(x^-1 y)/dy at y = x = 2 [w I - [v]x, -v]
/// (3x4), with v = (x, y, z); MinusJacobian * PlusJacobian = I for unit x.
class UnitQuaternionManifold final : public ceres::Manifold {
 public:
  /// 4: (x, y, z, w).
  int AmbientSize() const override { return 4; }
  /// 3: a rotation vector.
  int TangentSize() const override { return 3; }
  /// x_plus_delta = x Exp(delta).
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    return UnitQuaternionPlusMinus{}.Plus(x, delta, x_plus_delta);
  }
  /// The 4x3 Jacobian of Plus at delta = 0, row-major.
  bool PlusJacobian(const double* x, double* jacobian) const override {
    const double vx = x[0], vy = x[1], vz = x[2], w = x[3];
    const double j[12] = {w,   -vz, vy,   //
                          vz,  w,   -vx,  //
                          -vy, vx,  w,    //
                          -vx, -vy, -vz};
    for (int i = 0; i < 12; ++i) jacobian[i] = 0.5 * j[i];
    return true;
  }
  /// y_minus_x = Log(x^-1 y).
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    return UnitQuaternionPlusMinus{}.Minus(y, x, y_minus_x);
  }
  /// The 3x4 Jacobian of Minus(y, x) with respect to y at y = x, row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override {
    const double vx = x[0], vy = x[1], vz = x[2], w = x[3];
    const double j[12] = {w,   vz,  -vy, -vx,  //
                          -vz, w,   vx,  -vy,  //
                          vy,  -vx, w,   -vz};
    for (int i = 0; i < 12; ++i) jacobian[i] = 2 * j[i];
    return true;
  }
};

}  // namespace hamilton

#endif  // HAMILTON_CERES_HPP
