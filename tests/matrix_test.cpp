// Matrix<T, R, C>, the one matrix family (Matrix2, Matrix3, Matrix4, Matrix6, Matrix3x6):
// entry order, column-major storage for every shape, products, transpose, trace and
// determinant against hand-computed values, and the Eigen face (conversions, Map over data()
// for each alias, products with Eigen matrices, casts).
#include <type_traits>

#include <Eigen/Core>
#include <hamilton/matrix.hpp>
#include <hamilton/matrix3.hpp>  // the compatibility header: the same type

#include "support.hpp"

using hamilton::Matrix;
using hamilton::Matrix2;
using hamilton::Matrix3;
using hamilton::Matrix3x6;
using hamilton::Matrix4;
using hamilton::Matrix6;
using hamilton::Vector2;
using hamilton::Vector3;

TEMPLATE_TEST_CASE("Matrix3 entries in reading order, stored column-major", "[matrix3]", float,
                   double, long double) {
  using T = TestType;
  const Matrix3<T> m{1, 2, 3, 4, 5, 6, 7, 8, 10};
  CHECK(m(0, 1) == 2);
  CHECK(m(1, 0) == 4);
  CHECK(m(2, 2) == 10);
  const T* d = m.data();
  CHECK(d[0] == 1);  // column 0: 1, 4, 7
  CHECK(d[1] == 4);
  CHECK(d[2] == 7);
  CHECK(d[3] == 2);
  CHECK(m.row(1) == Vector3<T>{4, 5, 6});
  CHECK(m.col(2) == Vector3<T>{3, 6, 10});
  CHECK(Matrix3<T>::from_rows(Vector3<T>{1, 2, 3}, Vector3<T>{4, 5, 6}, Vector3<T>{7, 8, 10}) == m);
  CHECK(Matrix3<T>::from_columns(Vector3<T>{1, 4, 7}, Vector3<T>{2, 5, 8}, Vector3<T>{3, 6, 10}) ==
        m);
  CHECK(m.transpose() == Matrix3<T>{1, 4, 7, 2, 5, 8, 3, 6, 10});
  CHECK(Matrix3<T>{} == Matrix3<T>::zero());
  CHECK(Matrix3<T>::identity() == Matrix3<T>{1, 0, 0, 0, 1, 0, 0, 0, 1});
}

TEMPLATE_TEST_CASE("Matrix3 arithmetic against hand-computed values", "[matrix3]", float, double,
                   long double) {
  using T = TestType;
  const Matrix3<T> a{1, 2, 3, 4, 5, 6, 7, 8, 10};
  const Matrix3<T> b{2, 0, 1, 1, 3, 0, 0, 1, 4};
  // a b by hand: row 0 (1, 2, 3) . columns (2, 1, 0), (0, 3, 1), (1, 0, 4) = 4, 9, 13
  CHECK(a * b == Matrix3<T>{4, 9, 13, 13, 21, 28, 22, 34, 47});
  CHECK(a * Vector3<T>{1, -1, 2} == Vector3<T>{5, 11, 19});
  CHECK(a.trace() == 16);
  // det a = 1 (50 - 48) - 2 (40 - 42) + 3 (32 - 35) = 2 + 4 - 9 = -3
  CHECK(a.determinant() == -3);
  CHECK(b.determinant() == 25);  // 2 (12) - 0 + 1 (1) = 25
  CHECK(a * T(2) == Matrix3<T>{2, 4, 6, 8, 10, 12, 14, 16, 20});
  CHECK(a + b == Matrix3<T>{3, 2, 4, 5, 8, 6, 7, 9, 14});
  CHECK(a - a == Matrix3<T>{});
}

TEST_CASE("Matrix3 and Eigen: conversions, Map, products, deduction, casts", "[matrix3][eigen]") {
  const Matrix3<double> m{1, 2, 3, 4, 5, 6, 7, 8, 10};
  const Eigen::Matrix3d e = m;
  CHECK(e(0, 1) == 2);
  CHECK(e(1, 0) == 4);
  const Eigen::Map<const Eigen::Matrix3d> view(m.data());
  CHECK(view(2, 1) == 8);
  CHECK(view.data() == m.data());
  CHECK(Matrix3<double>(e * e) == m * m);
  Eigen::Matrix<double, 3, Eigen::Dynamic> p(3, 2);
  p << 1, 0, 0, 1, 0, 0;
  const auto mp = m * p;  // Eigen's product, evaluated
  static_assert(
      std::is_same_v<std::remove_const_t<decltype(mp)>, Eigen::Matrix<double, 3, Eigen::Dynamic>>);
  CHECK(mp(0, 0) == 1);
  CHECK(mp(1, 0) == 4);
  CHECK(mp(2, 1) == 8);
  CHECK(m.cast<float>() == Matrix3<float>{1, 2, 3, 4, 5, 6, 7, 8, 10});
  CHECK(Matrix3<float>(Matrix3<double>{0.1, 0, 0, 0, 0, 0, 0, 0, 0})(0, 0) == 0.1f);
}

TEMPLATE_TEST_CASE("Matrix2 against hand-computed values", "[matrix]", float, double, long double) {
  using T = TestType;
  const Matrix2<T> m{1, 2, 3, 4};  // reading order
  CHECK(m(0, 1) == 2);
  CHECK(m(1, 0) == 3);
  CHECK(m.data()[1] == 3);  // column-major: m00, m10, m01, m11
  CHECK(m.data()[2] == 2);
  CHECK(m * Matrix2<T>{0, 1, 1, 0} == Matrix2<T>{2, 1, 4, 3});
  CHECK(m * Vector2<T>{1, -1} == Vector2<T>{-1, -1});
  CHECK(m.determinant() == -2);  // 1 4 - 2 3
  CHECK(m.trace() == 5);
  CHECK(m.transpose() == Matrix2<T>{1, 3, 2, 4});
  CHECK(Matrix2<T>::identity() == Matrix2<T>{1, 0, 0, 1});
}

// The entry (r, c) of a matrix filled as 10 r + c, stored column-major.
template <class M>
M numbered() {
  M m;
  for (std::size_t c = 0; c < M::cols; ++c) {
    for (std::size_t r = 0; r < M::rows; ++r) m(r, c) = typename M::Scalar(10 * r + c);
  }
  return m;
}

template <class M>
void check_map(const M& m) {
  using E = Eigen::Matrix<typename M::Scalar, int(M::rows), int(M::cols)>;
  const Eigen::Map<const E> view(m.data());
  for (std::size_t c = 0; c < M::cols; ++c) {
    for (std::size_t r = 0; r < M::rows; ++r) {
      CHECK(view(Eigen::Index(r), Eigen::Index(c)) == m(r, c));
      CHECK(m.data()[M::rows * c + r] == m(r, c));  // column-major
    }
  }
  const E e = m;
  CHECK(M(e) == m);
  CHECK(M::from_eigen(e) == m);
}

TEST_CASE("every matrix is column-major: Eigen::Map over data() reads it", "[matrix][eigen]") {
  check_map(numbered<Matrix2<double>>());
  check_map(numbered<Matrix3<double>>());
  check_map(numbered<Matrix4<double>>());
  check_map(numbered<Matrix6<double>>());
  check_map(numbered<Matrix3x6<double>>());
  check_map(numbered<Matrix6<float>>());
  static_assert(std::is_same_v<Matrix3<double>, Matrix<double, 3, 3>>);
}

TEST_CASE("products, transposes and blocks across shapes", "[matrix]") {
  // (3x6)(6x6): entry (r, k) = sum_c (10 r + c)(10 c + k), by hand for (1, 2):
  // sum_c (10 + c)(10 c + 2) = sum_c 100 c + 20 + 10 c^2 + 2 c over c = 0..5
  //  = 100 * 15 + 120 + 10 * 55 + 30 = 2200
  const Matrix3x6<double> a = numbered<Matrix3x6<double>>();
  const Matrix6<double> b = numbered<Matrix6<double>>();
  const Matrix3x6<double> p = a * b;
  CHECK(p(1, 2) == 2200);
  const Eigen::Matrix<double, 3, 6> ep = a.to_eigen() * b.to_eigen();
  CHECK(Matrix3x6<double>(ep) == p);
  const Matrix<double, 6, 3> t = a.transpose();
  CHECK(t(5, 2) == 25);  // a(2, 5)
  CHECK(b.block(3, 3) == Matrix3<double>{33, 34, 35, 43, 44, 45, 53, 54, 55});
  Matrix6<double> z;
  z.set_block(0, 3, Matrix3<double>::identity());
  CHECK(z(0, 3) == 1);
  CHECK(z(2, 5) == 1);
  CHECK(z(3, 0) == 0);
  CHECK(Matrix4<double>::identity() * numbered<Matrix4<double>>() == numbered<Matrix4<double>>());
  const Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Ones();
  const Eigen::Matrix<double, 6, 1> bv = b * v;  // row sums: 60 r + 15
  CHECK(bv(4) == 255);
  CHECK(b.trace() == 0 + 11 + 22 + 33 + 44 + 55);
}
