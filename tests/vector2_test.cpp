// Vector2<T>: components, storage order, arithmetic against hand-computed values, and the
// Eigen face (conversions, casts); Matrix2 with the other matrices in matrix_test.
#include <Eigen/Core>
#include <hamilton/vector2.hpp>

#include "support.hpp"

using hamilton::Vector2;

TEMPLATE_TEST_CASE("Vector2 against hand-computed values", "[vector2]", float, double,
                   long double) {
  using T = TestType;
  const Vector2<T> a{3, -4};
  CHECK(a.x() == 3);
  CHECK(a[1] == -4);
  CHECK(a.data()[0] == 3);
  CHECK(a.dot(Vector2<T>{2, 1}) == 2);
  CHECK(a + Vector2<T>{1, 1} == Vector2<T>{4, -3});
  CHECK(a - Vector2<T>{1, 1} == Vector2<T>{2, -5});
  CHECK(T(2) * a == Vector2<T>{6, -8});
  CHECK(Vector2<T>{} == Vector2<T>{0, 0});
}

TEST_CASE("Vector2 and Eigen", "[vector2][eigen]") {
  const Eigen::Vector2d e(1.5, -2);
  const Vector2<double> v = e;
  CHECK(v == Vector2<double>{1.5, -2});
  const Eigen::Vector2d back = v;
  CHECK(back == e);
  const Vector2<double> sum = e + e;
  CHECK(sum == Vector2<double>{3, -4});
  CHECK(v.cast<float>() == Vector2<float>{1.5f, -2.0f});
  CHECK(Vector2<float>(Vector2<double>{0.1, 0.2}) == Vector2<float>{0.1f, 0.2f});
}
