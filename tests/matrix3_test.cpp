// Matrix3<T>: entry order, storage, products, transpose, trace and determinant against
// hand-computed values, and the Eigen face (conversions, Map over data(), products with
// Eigen matrices, casts).
#include <type_traits>

#include <Eigen/Core>
#include <hamilton/matrix3.hpp>

#include "support.hpp"

using hamilton::Matrix3;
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
  static_assert(std::is_same_v<decltype(hamilton::Matrix3(e)), Matrix3<double>>);
  CHECK(m.cast<float>() == Matrix3<float>{1, 2, 3, 4, 5, 6, 7, 8, 10});
  CHECK(Matrix3<float>(Matrix3<double>{0.1, 0, 0, 0, 0, 0, 0, 0, 0})(0, 0) == 0.1f);
}
