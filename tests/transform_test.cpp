// hamilton/transform.hpp: Transform (rigid motions, 4x4 matrices, Eigen::Isometry3), and
// the degenerate input (rows of docs/degenerate-input.md).
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix4;
using hamilton::Transform;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

template class hamilton::Transform<float>;
template class hamilton::Transform<double>;
template class hamilton::Transform<long double>;
template class hamilton::Matrix<float, 4, 4>;
template class hamilton::Matrix<double, 4, 4>;
template class hamilton::Matrix<long double, 4, 4>;

TEMPLATE_TEST_CASE("Transform composes, inverts and matches its homogeneous matrix", "[transform]",
                   float, double, long double) {
  using T = TestType;
  using X = Transform<T>;
  auto g = test::rng(51);
  std::uniform_real_distribution<T> d(T(-5), T(5));
  for (int n = 0; n < 10000; ++n) {
    const X a{test::random_unit_quaternion<UnitQuaternion<T>>(g), Vector3<T>{d(g), d(g), d(g)}};
    const X b{test::random_unit_quaternion<UnitQuaternion<T>>(g), Vector3<T>{d(g), d(g), d(g)}};
    const Vector3<T> p{d(g), d(g), d(g)};
    // (a * b)(p) == a(b(p)) and the 4x4 product agrees.
    const Vector3<T> seq = a * (b * p);
    const Vector3<T> comp = (a * b) * p;
    CHECK((seq - comp).norm() <= 64 * test::eps<T>);
    const Matrix4<T> mab = a.to_matrix() * b.to_matrix();
    const Matrix4<T> ab = (a * b).to_matrix();
    for (std::size_t i = 0; i < 4; ++i) {
      for (std::size_t j = 0; j < 4; ++j)
        CHECK(std::fabs(mab(i, j) - ab(i, j)) <= 64 * test::eps<T>);
    }
    // Homogeneous application: [R t; 0 1] [p; 1].
    const Matrix4<T> ma = a.to_matrix();
    for (std::size_t i = 0; i < 3; ++i) {
      const T hp = ma(i, 0) * p[0] + ma(i, 1) * p[1] + ma(i, 2) * p[2] + ma(i, 3);
      CHECK(std::fabs(hp - (a * p)[i]) <= 32 * test::eps<T>);
    }
    CHECK(ma(3, 0) == 0);
    CHECK(ma(3, 3) == 1);
    // Inverse; points translate, directions do not.
    // Under -ffast-math (test::ieee false) measured up to 67 eps.
    CHECK((a.inverse() * (a * p) - p).norm() / test::eps<T> <= (test::ieee ? 64 : 80));
    CHECK((act(a, p) - a.apply_to_direction(p) - a.translation()).norm() <= 16 * test::eps<T>);
    const X back = X::from_matrix(a.to_matrix());
    CHECK((back * p - a * p).norm() <= 64 * test::eps<T>);
  }
  CHECK(X{} == X::identity());
  CHECK(X{}.to_matrix() == Matrix4<T>::identity());
}

TEST_CASE("Transform converts to and from Eigen::Isometry3", "[transform]") {
  auto g = test::rng(52);
  for (int n = 0; n < 10000; ++n) {
    const Transform<double> t{test::random_unit_quaternion<UnitQuaternion<double>>(g),
                              Vector3<double>{1.0, -2.0, 0.5 * n}};
    const Eigen::Isometry3d iso = t.to_eigen();
    const Eigen::Vector3d p(0.3, 0.2, -0.9);
    const double scale = 1 + 0.5 * n;
    CHECK((iso * p - (t * Vector3<double>(p)).to_eigen()).norm() <= 32 * test::eps<double> * scale);
    const Transform<double> back(iso);
    CHECK((back * Vector3<double>(p) - t * Vector3<double>(p)).norm() <=
          32 * test::eps<double> * scale);
    const Eigen::Matrix4d m = t.to_matrix();
    CHECK((m - iso.matrix()).norm() <= 8 * test::eps<double> * scale);
  }
}

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE(
    "B73: Transform::from_matrix of a non-rigid 4x4 matrix: from_matrix of the block, t as given",
    "[bad_input][B73]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using M4 = Matrix4<T>;
  // 2 Rz(90) with a projective bottom row (5, 0, 0, 7): Rz(90), t = (1, 2, 3).
  M4 m;
  m(0, 1) = -2;
  m(1, 0) = 2;
  m(2, 2) = 2;
  m(0, 3) = 1;
  m(1, 3) = 2;
  m(2, 3) = 3;
  m(3, 0) = 5;
  m(3, 3) = 7;
  const Transform<T> t = Transform<T>::from_matrix(m);
  CHECK(qdiff(t.rotation(), h_l, 0, 0, h_l) <= 2 * eps<T>);
  CHECK(t.translation() == Vector3<T>{1, 2, 3});
  // The zero matrix: identity rotation, zero translation.
  CHECK(Transform<T>::from_matrix(M4{}) == Transform<T>::identity());
  // A reflected block: the rotation of -M (here diag(1, 1, -1) -> Rz(pi)).
  M4 r = M4::identity();
  r(2, 2) = -1;
  CHECK(rotation_diff(Transform<T>::from_matrix(r).rotation(), U::unchecked({0, 0, 0, 1})) == 0);
  // NaN in the block: NaN rotation, the translation still as given.
  M4 n = M4::identity();
  n(1, 1) = nan_v<T>();
  n(0, 3) = 5;
  const Transform<T> tn = Transform<T>::from_matrix(n);
  CHECK(all_nan(tn.rotation()));
  CHECK(tn.translation() == Vector3<T>{5, 0, 0});
}
