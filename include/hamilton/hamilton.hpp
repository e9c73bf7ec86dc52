// SPDX-License-Identifier: MIT
// hamilton/hamilton.hpp - the umbrella header: everything except io.hpp and fmt.hpp.
//
// Finer headers, each self-contained, in layers (each includes only its own layer or lower
// ones; tests/check_include_graph.cmake):
//   config.hpp           HAMILTON_ASSERT, HAMILTON_HOST_DEVICE
//   scalar.hpp           the Real concept on every class template; RealOf, Plain
//   math.hpp             constexpr sqrt, sin, cos, sin_cos, atan2, exp, log, abs, copysign
//   vector3.hpp          Vector3<T>
//   matrix.hpp           Matrix<T, R, C>: Matrix2, Matrix3, Matrix4, Matrix6, Matrix3x6
//   quaternion.hpp       Quaternion<T> (the algebra: products, norm, exp, log)
//   unit_quaternion.hpp  UnitQuaternion<T> (rotations: axis-angle, matrices, two-vector
//                        alignment, pow, swing-twist, random)
//   rotation_vector.hpp  from_rotation_vector, to_rotation_vector
//   euler.hpp            from_euler, to_euler (all 12 sequences, both frames);
//                        from_davenport, to_davenport (any three admissible axes)
//   mrp.hpp              to_mrp, from_mrp, mrp_shadow (modified Rodrigues parameters)
//   gibbs.hpp            to_gibbs, from_gibbs (Gibbs vector)
//   rotation2d.hpp       Rotation2D<T> (unit complex numbers), with vector2.hpp
//   transform.hpp        Transform<T> (rigid motions), Matrix4<T>
//   orthonormalize.hpp   orthonormalize, orthogonality_error
//   checked.hpp          checked_from_xyzw, checked_from_wxyz, checked_from_matrix,
//                        checked_from_eigen: Checked<V> {value, InputError} for input from outside
//   interpolation.hpp    slerp, slerp_long, nlerp, squad, squad_spline (and its angular
//                        rate), angular_distance, make_continuous
//   average.hpp          average
//   alignment.hpp        align_vectors (Wahba), from_two_vector_pairs (TRIAD), look_at
//   batch.hpp            batch::slerp, compose, rotate over arrays, vectorised
//   so3.hpp              so3::hat, vee, exp, log, Jacobians, adjoint, plus, minus
//   kinematics.hpp       quaternion derivatives, angular velocities, integrators
//   se3.hpp              se3::Twist, Matrix6, exp, log, Jacobians, adjoint, plus, minus;
//                        interpolate, interpolate_decoupled (poses)
//   dual_quaternion.hpp  UnitDualQuaternion<T>, interpolate (screw), blend
//   rotation_spline.hpp  RotationSpline<T> (C^2 in time, SciPy's method)
//   lie_spline.hpp       LieSpline<G, T>: the cumulative cubic B-spline on any group, with
//                        body velocity and acceleration
//   io.hpp               operator<< and std::formatter (not included here, to keep
//                        <ostream> out)
//   fmt.hpp              fmt::formatter (opt-in, needs {fmt})
#ifndef HAMILTON_HAMILTON_HPP
#define HAMILTON_HAMILTON_HPP

#include "hamilton/alignment.hpp"
#include "hamilton/average.hpp"
#include "hamilton/batch.hpp"
#include "hamilton/checked.hpp"
#include "hamilton/dual_quaternion.hpp"
#include "hamilton/euler.hpp"
#include "hamilton/gibbs.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/kinematics.hpp"
#include "hamilton/lie_spline.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/matrix3.hpp"
#include "hamilton/mrp.hpp"
#include "hamilton/orthonormalize.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation2d.hpp"
#include "hamilton/rotation_spline.hpp"
#include "hamilton/rotation_vector.hpp"
#include "hamilton/se2.hpp"
#include "hamilton/se23.hpp"
#include "hamilton/se3.hpp"
#include "hamilton/sim3.hpp"
#include "hamilton/so2.hpp"
#include "hamilton/so3.hpp"
#include "hamilton/transform.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector2.hpp"
#include "hamilton/vector3.hpp"
#include "hamilton/version.hpp"

#endif  // HAMILTON_HAMILTON_HPP
