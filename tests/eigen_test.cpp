// The Eigen face: conversions, expressions accepted where hamilton types are taken,
// zero-copy Map views, and the layout guarantees that make them possible.
#include <cstring>
#include <type_traits>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>

#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

TEST_CASE("Eigen vectors, matrices and expressions convert to hamilton's value types", "[eigen]") {
  const Eigen::Vector3d e(1, 2, 3);
  const Vector3<double> v = e;
  CHECK(v == Vector3<double>{1, 2, 3});
  const Vector3<double> sum = e + Eigen::Vector3d(1, 1, 1);  // an expression
  CHECK(sum == Vector3<double>{2, 3, 4});
  Eigen::Matrix<double, 5, 1> longer;
  longer << 9, 8, 7, 6, 5;
  const Vector3<double> seg = longer.segment<3>(1);  // a block
  CHECK(seg == Vector3<double>{8, 7, 6});
  const Eigen::Vector3d back = v;
  CHECK(back == e);

  Eigen::Matrix3d m;
  m << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  const Matrix3<double> h = m;
  CHECK(h == Matrix3<double>{1, 2, 3, 4, 5, 6, 7, 8, 10});
  CHECK(h(0, 1) == 2);
  CHECK(h(1, 0) == 4);
  const Eigen::Matrix3d mm = h * h;
  CHECK(mm.isApprox(m * m, 0));
  const Matrix3<double> prod = m * m;  // a product expression
  CHECK(prod == h * h);
  CHECK(h.transpose() == Matrix3<double>(m.transpose()));
  CHECK(Vector3<double>(h * v) == Vector3<double>(m * e));
  CHECK(h.determinant() == m.determinant());
}

TEST_CASE("a rotation takes and returns Eigen types at run time", "[eigen]") {
  const Eigen::Quaterniond e(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()));
  const UnitQuaternion<double> q(e);
  CHECK(q.w() == e.w());
  CHECK(q.x() == e.x());
  const Eigen::Vector3d p(0.5, -1, 2);
  const Eigen::Vector3d r = q * p;  // Eigen in, Eigen out
  static_assert(std::is_same_v<decltype(q * p), Eigen::Matrix<double, 3, 1>>);
  CHECK((r - e * p).norm() <= 8 * test::eps<double>);
  CHECK((q.rotate(p + p) - e * (p + p)).norm() <= 16 * test::eps<double>);
  CHECK(q.to_eigen().coeffs() == e.coeffs());
  const Eigen::Matrix3d rm = q.to_matrix();
  CHECK((rm - e.toRotationMatrix()).norm() <= 8 * test::eps<double>);
  const auto from_eigen_matrix = UnitQuaternion<double>::from_matrix(e.toRotationMatrix());
  CHECK(std::fabs(std::fabs(dot(from_eigen_matrix, q)) - 1) <= 4 * test::eps<double>);
  // A non-unit Eigen quaternion is normalised on the way in.
  const UnitQuaternion<double> n(Eigen::Quaterniond(2, 0, 0, 0));
  CHECK(n == UnitQuaternion<double>{});
  // Float too.
  const UnitQuaternion<float> qf(Eigen::Quaternionf(1, 1, 0, 0));
  const Eigen::Vector3f rf = qf * Eigen::Vector3f(0, 1, 0);
  CHECK((rf - Eigen::Vector3f(0, 0, 1)).norm() <= 4 * test::eps<float>);
}

TEST_CASE("Eigen::Map reads hamilton's storage without a copy", "[eigen]") {
  const Quaternion<double> a{1, 2, 3, 4};
  const Eigen::Map<const Eigen::Quaterniond> ma(a.data());
  CHECK(ma.w() == 1);
  CHECK(ma.x() == 2);
  CHECK(ma.z() == 4);
  CHECK(ma.coeffs().data() == a.data());  // a view, not a copy
  const auto u = UnitQuaternion<float>::from_axis_angle(Vector3<float>{0, 1, 0}, 1.0f);
  const Eigen::Map<const Eigen::Quaternionf> mu(u.data());
  CHECK(mu.y() == u.y());
  CHECK(mu.w() == u.w());
  const UnitQuaternion<float> from_map(mu);  // and back, from a Map
  if (test::ieee) {
    CHECK(from_map == u);  // a unit input is kept as it is
  } else {
    CHECK((from_map.quaternion() - u.quaternion()).norm() <= 2 * test::eps<float>);
  }
  const Matrix3<double> m{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Eigen::Map<const Eigen::Matrix3d> mm(m.data());
  CHECK(mm(0, 2) == 3);
  CHECK(mm(2, 0) == 7);
  Vector3<double> v{1, 2, 3};
  Eigen::Map<Eigen::Vector3d> mv(v.data());
  mv *= 2;
  CHECK(v == Vector3<double>{2, 4, 6});
}

TEST_CASE("the value types are plain arrays of scalars whatever the flags", "[eigen]") {
  // The layout static_asserts are in tests/static/constexpr_test.cpp (compiled twice, the
  // second time with -mavx2 -mfma); here what they allow: a memcpy round trip.
  const auto q = UnitQuaternion<double>::from_axis_angle(Vector3<double>{1, 0, 0}, 0.5);
  unsigned char bytes[sizeof q];
  std::memcpy(bytes, &q, sizeof q);
  UnitQuaternion<double> copy;
  std::memcpy(&copy, bytes, sizeof q);
  CHECK(copy == q);
  CHECK(reinterpret_cast<const double*>(&q) == q.data());  // the storage starts the object
}

// ---------------------------------------------------------------------------------------
// Eigen arguments everywhere (issue 23): every free function that takes a hamilton vector
// or matrix also takes the Eigen type, a Map, a block and an expression, and deduces the
// scalar from it. The Eigen overloads convert and call the hamilton overload, so the truth
// each is checked against is that overload's result on the same numbers, bit for bit
// (to 2 eps under -ffast-math, where the two call sites may be compiled differently).

namespace {

template <class A>
bool same_value(const A& a, const A& b) {
  if (test::ieee) return a == b;
  if constexpr (std::is_same_v<A, UnitQuaternion<double>>) {
    return (a.quaternion() - b.quaternion()).norm() <= 2 * test::eps<double>;
  } else if constexpr (std::is_same_v<A, Vector3<double>>) {
    return (a - b).norm() <= 2 * test::eps<double> * (1 + a.norm());
  } else {
    return a == b;
  }
}

// f applied to the same vector as a hamilton Vector3, an Eigen vector, a Map, a column
// block and an expression (which evaluates to the same numbers exactly).
template <class F>
void check_vector_forms(F f, const Eigen::Vector3d& e) {
  const auto ref = f(Vector3<double>(e));
  double buf[3] = {e.x(), e.y(), e.z()};
  Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
  block.col(1) = e;
  CHECK(same_value(f(e), ref));
  CHECK(same_value(f(Eigen::Map<const Eigen::Vector3d>(buf)), ref));
  CHECK(same_value(f(block.col(1)), ref));
  CHECK(same_value(f(e + Eigen::Vector3d::Zero()), ref));
  static_assert(std::is_same_v<decltype(f(e)), std::remove_const_t<decltype(ref)>>);
}

}  // namespace

TEST_CASE("free functions take Eigen 3-vectors, Maps, blocks and expressions", "[eigen]") {
  using namespace hamilton;
  const Eigen::Vector3d e(0.3, -0.2, 0.9);
  check_vector_forms([](const auto& v) { return from_rotation_vector(v); }, e);
  check_vector_forms([](const auto& v) { return from_mrp(v); }, e);
  check_vector_forms([](const auto& v) { return mrp_shadow(v); }, e);
  check_vector_forms([](const auto& v) { return from_gibbs(v); }, e);
  check_vector_forms(
      [](const auto& v) { return from_euler(v, EulerAxes::ZYX, EulerFrame::extrinsic); }, e);
  check_vector_forms(
      [](const auto& v) {
        return from_davenport(v, {Vector3d{1, 0, 0}, Vector3d{0, 1, 1}, Vector3d{0, 1, -1}},
                              EulerFrame::intrinsic);
      },
      e);
  check_vector_forms([](const auto& v) { return so3::exp(v); }, e);
  check_vector_forms([](const auto& v) { return so3::hat(v); }, e);
  check_vector_forms([](const auto& v) { return so3::right_jacobian(v); }, e);
  check_vector_forms([](const auto& v) { return so3::left_jacobian(v); }, e);
  check_vector_forms([](const auto& v) { return so3::right_jacobian_inverse(v); }, e);
  check_vector_forms([](const auto& v) { return so3::left_jacobian_inverse(v); }, e);
  const auto q = UnitQuaterniond::from_axis_angle(Vector3d{1, 2, 3}, 0.8);
  check_vector_forms([&](const auto& v) { return so3::plus(q, v); }, e);
  check_vector_forms([&](const auto& v) { return so3::act_jacobians(q, v).x; }, e);
  check_vector_forms([&](const auto& v) { return so3::plus_jacobians(q, v).x; }, e);
  check_vector_forms([&](const auto& v) { return integrate_body(q, v, 0.01); }, e);
  check_vector_forms([&](const auto& v) { return integrate_world(q, v, 0.01); }, e);
  check_vector_forms([&](const auto& v) { return integrate_body(q, v, v, 0.01); }, e);
  check_vector_forms([&](const auto& v) { return derivative_body(q, v); }, e);
  check_vector_forms([&](const auto& v) { return swing_twist(q, v).twist; }, e);
  check_vector_forms([](const auto& v) { return look_at(v, Eigen::Vector3d(0, 1, 0)); }, e);
  check_vector_forms([](const auto& v) { return look_at(Vector3d{0, 0, -1}, v); }, e);
  check_vector_forms(
      [](const auto& v) {
        return from_two_vector_pairs(v, Eigen::Vector3d(1, 0, 0), Vector3d{0, 1, 0},
                                     v.cross(Eigen::Vector3d(0, 0, 1)));
      },
      e);
  check_vector_forms(
      [](const auto& v) {
        return UnitQuaterniond::from_two_vectors(v, Vector3d{0, 0, 1});
      },
      e);
  check_vector_forms([&](const auto& v) { return Transform<double>(q, v); }, e);
  check_vector_forms([&](const auto& v) { return derivative_world(q, v); }, e);
  check_vector_forms([](const auto& v) { return UnitQuaterniond::from_axis_angle(v, 0.5); }, e);
  const Transform<double> x{q, Vector3d{1, 2, 3}};
  check_vector_forms([&](const auto& v) { return act(x, Vector3d(v)); }, e);
  check_vector_forms([&](const auto& v) { return se3::act_jacobians(x, v).p; }, e);
  // to_davenport's axes given as Eigen vectors (they convert inside the braces)
  const Eigen::Vector3d n1(1, 0, 0), n2(0, 1, 1), n3(0, 1, -1);
  CHECK(to_davenport(q, {n1, n2, n3}, EulerFrame::intrinsic) ==
        to_davenport(q, {Vector3d(n1), Vector3d(n2), Vector3d(n3)}, EulerFrame::intrinsic));
}

TEST_CASE("free functions take Eigen 3x3 matrices and expressions", "[eigen][ieee]") {
  using namespace hamilton;
  Eigen::Matrix3d m;
  m << 1.0, 0.1, 0.02, -0.1, 1.0, 0.03, 0.0, -0.03, 1.1;
  const Matrix3d h = m;
  CHECK(so3::vee(m) == so3::vee(h));
  CHECK(so3::vee(m + m) == so3::vee(h + h));
  CHECK(orthogonality_error(m) == orthogonality_error(h));
  CHECK(orthonormalize(m.transpose(), Orthonormalization::nearest) ==
        orthonormalize(h.transpose(), Orthonormalization::nearest));
  CHECK(UnitQuaterniond::from_matrix(m.transpose()) == UnitQuaterniond::from_matrix(h.transpose()));
  static_assert(std::is_same_v<decltype(Vector3(m.col(0))), Vector3d>);
}

TEST_CASE("a hamilton matrix times an Eigen matrix is Eigen's product", "[eigen]") {
  using namespace hamilton;
  const auto q = UnitQuaterniond::from_axis_angle(Vector3d{1, -2, 3}, 2.1);
  Eigen::Matrix3Xd p(3, 7);
  auto rng = test::rng(2301);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    for (Eigen::Index i = 0; i < 3; ++i) p(i, j) = u(rng);
  }
  const Eigen::Matrix3Xd rp = q.to_matrix() * p;
  const Eigen::Matrix3d r = q.to_matrix().to_eigen();
  const Eigen::Matrix3Xd expected = r * p;
  CHECK(rp.cols() == 7);
  CHECK((rp - expected).cwiseAbs().maxCoeff() <= (test::ieee ? 0.0 : 16 * test::eps<double>));
  // column by column, the same as rotating each point (to rounding: a different formula)
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    CHECK((rp.col(j) - q * Eigen::Vector3d(p.col(j))).norm() <= 8 * test::eps<double>);
  }
  // a block of the result is assignable from a hamilton vector through to_eigen()
  Eigen::Matrix3Xd out(3, 2);
  out.col(0) = Vector3d{1, 2, 3}.to_eigen();
  CHECK(out(2, 0) == 3);

  // a 6x6 SE(3) matrix times an Eigen 6-vector, and se3::exp of one
  Eigen::Matrix<double, 6, 1> xi;
  xi << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const auto x = se3::exp(xi);
  if (test::ieee) CHECK(x == se3::exp(se3::Twist<double>::from_eigen(xi)));
  const se3::Matrix6<double> ad = se3::adjoint(x);
  const Eigen::Matrix<double, 6, 1> a = ad * xi;
  const Eigen::Matrix<double, 6, 1> b = ad.to_eigen() * xi;
  CHECK((a - b).cwiseAbs().maxCoeff() <= (test::ieee ? 0.0 : 16 * test::eps<double>));
  if (test::ieee) CHECK(se3::plus(x, xi) == se3::plus(x, se3::Twist<double>::from_eigen(xi)));
  if (test::ieee)
    CHECK(se3::right_jacobian(xi) == se3::right_jacobian(se3::Twist<double>::from_eigen(xi)));
  if (test::ieee) {  // the Eigen overloads call the Twist ones: bit for bit where IEEE
    CHECK(se3::left_jacobian_inverse(xi) ==
          se3::left_jacobian_inverse(se3::Twist<double>::from_eigen(xi)));
  }
}

TEST_CASE("scalars are deduced from the objects, never from a plain number", "[eigen][ieee]") {
  using namespace hamilton;
  const auto qf = UnitQuaternionf::from_axis_angle(Vector3f{0, 0, 1}, 1);  // int angle
  CHECK(qf == UnitQuaternionf::from_axis_angle(Vector3f{0, 0, 1}, 1.0f));
  const auto rf = UnitQuaternionf::from_axis_angle(Vector3f{1, 0, 0}, 2.0f);
  CHECK(slerp(qf, rf, 0.5) == slerp(qf, rf, 0.5f));  // a double literal, float rotations
  CHECK(slerp(qf, rf, 1) == rf);                     // an int: t = 1 is b exactly
  CHECK(slerp(qf, rf, 0) == qf);
  CHECK(nlerp(qf, rf, 1) == rf);
  CHECK(slerp_long(qf, rf, 1) == rf);
  // pow(q, 2) is q q: the angle doubles (q's angle is 1 rad about z)
  CHECK(std::fabs(pow(qf, 2).angle() - 2.0f) <= 4 * test::eps<float>);
  CHECK(is_same_rotation(pow(qf, 2), qf * qf, 0.0009765625));  // 2^-10, a double literal
  const Vector3f wf{0.1f, 0.2f, 0.3f};
  // A double that float cannot hold converts as a float argument would (with -Wconversion
  // the caller is warned, as for any narrowing; the test build has it as an error).
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#endif
  CHECK(integrate_body(qf, wf, 0.01) == integrate_body(qf, wf, 0.01f));
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
  CHECK(integrate_world(qf, wf, 1) == integrate_world(qf, wf, 1.0f));
  const auto s0 = squad_control(qf, rf, qf);
  CHECK(squad(qf, rf, s0, s0, 1) ==
        slerp_long(slerp_long(qf, rf, 1.0f), slerp_long(s0, s0, 1.0f), 0.0f));
  CHECK(interpolate(Rotation2D<float>::from_angle(0.5f), Rotation2D<float>::from_angle(1.5f), 0) ==
        Rotation2D<float>::from_angle(0.5f));
  const Transform<float> xa{qf, wf}, xb{rf, -wf};
  CHECK(interpolate(xa, xb, 0.25) == interpolate(xa, xb, 0.25f));
  CHECK(interpolate_decoupled(xa, xb, 0) == xa);
  const auto da = UnitDualQuaternion<float>::from_transform(xa);
  const auto db = UnitDualQuaternion<float>::from_transform(xb);
  CHECK(interpolate(da, db, 0.5) == interpolate(da, db, 0.5f));
  CHECK(angular_velocity_body(qf, rf, 1) == angular_velocity_body(qf, rf, 1.0f));
}

TEST_CASE("cast<U>() and explicit converting constructors between scalar types", "[eigen]") {
  using namespace hamilton;
  const Vector3d vd{0.1, -2.5, 1e-3};
  const Vector3f vf = vd.cast<float>();
  CHECK(vf == Vector3f{0.1f, -2.5f, 1e-3f});  // each component rounded to nearest
  CHECK(Vector3f(vd) == vf);
  CHECK(vf.cast<double>() == Vector3d{double(0.1f), -2.5, double(1e-3f)});  // exact widening
  CHECK(vd.cast<double>() == vd);
  const Matrix3d md{1, 2, 3, 4, 5, 6, 7, 8, 0.1};
  CHECK(md.cast<float>() == Matrix3f{1, 2, 3, 4, 5, 6, 7, 8, 0.1f});
  CHECK(Matrix3f(md)(2, 2) == 0.1f);
  const Quaternion<double> gd{1, 2, 3, 0.1};
  CHECK(gd.cast<float>() == Quaternion<float>{1, 2, 3, 0.1f});

  // Rotations are normalised again in the target scalar.
  const auto qd = UnitQuaterniond::from_axis_angle(Vector3d{1, 2, 3}, 2.0);
  const UnitQuaternionf qf = qd.cast<float>();
  CHECK(std::fabs(qf.quaternion().norm() - 1) <= 2 * test::eps<float>);
  CHECK(std::fabs(qf.x() - float(qd.x())) <= 2 * test::eps<float>);
  CHECK(UnitQuaternionf(qd) == qf);
  // float -> double: unit to double's rounding, the same rotation to float's
  const UnitQuaterniond back = qf.cast<double>();
  CHECK(std::fabs(back.quaternion().norm() - 1) <= 2 * test::eps<double>);
  CHECK(is_same_rotation(back, qd, 4e-7));
  CHECK(qd.cast<double>() == qd);
  const long double wl = UnitQuaternion<long double>(qd).w();
  CHECK(std::fabs(static_cast<double>(wl) - qd.w()) <= 2 * test::eps<double>);

  const auto r2 = Rotation2D<double>::from_angle(0.3);
  CHECK(std::fabs(r2.cast<float>().angle() - 0.3f) <= 2 * test::eps<float>);
  CHECK(Rotation2D<float>(r2) == r2.cast<float>());
  const Transform<double> xd{qd, vd};
  const Transform<float> xf = xd.cast<float>();
  CHECK(xf.rotation() == qf);
  CHECK(xf.translation() == vf);
  CHECK(Transform<float>(xd) == xf);
  const auto dd = UnitDualQuaternion<double>::from_transform(xd);
  const auto df = dd.cast<float>();
  CHECK(df == UnitDualQuaternion<float>::from_transform(xf));
  const se3::Twist<double> t{vd, -vd};
  CHECK(t.cast<float>() == se3::Twist<float>{vf, -vf});
  const se3::Matrix6<double> a6 = se3::adjoint(xd);
  CHECK(a6.cast<float>()(4, 5) == static_cast<float>(a6(4, 5)));
  CHECK(se3::Matrix6<float>(a6) == a6.cast<float>());
  const Matrix4<double> m4 = xd.to_matrix();
  CHECK(m4.cast<float>()(1, 3) == vf[1]);
  const Vector2<double> v2{0.1, 0.2};
  CHECK(v2.cast<float>() == Vector2<float>{0.1f, 0.2f});
  const Matrix2<double> m2{0.1, 0.2, 0.3, 0.4};
  CHECK(m2.cast<float>() == Matrix2<float>{0.1f, 0.2f, 0.3f, 0.4f});
}
