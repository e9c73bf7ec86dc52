// Vector2<T> and Matrix2<T>: components, storage order, arithmetic against hand-computed
// values, and the Eigen face (conversions, Map over data(), casts).
#include <Eigen/Core>
#include <hamilton/vector2.hpp>

#include "support.hpp"

using hamilton::Matrix2;
using hamilton::Vector2;

TEMPLATE_TEST_CASE("Vector2 and Matrix2 against hand-computed values", "[vector2]", float, double,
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
  const Matrix2<T> m{1, 2, 3, 4};  // reading order
  CHECK(m(0, 1) == 2);
  CHECK(m(1, 0) == 3);
  CHECK(m.data()[1] == 3);  // column-major: m00, m10, m01, m11
  CHECK(m.data()[2] == 2);
  CHECK(m * Matrix2<T>{0, 1, 1, 0} == Matrix2<T>{2, 1, 4, 3});
  CHECK(m * Vector2<T>{1, -1} == Vector2<T>{-1, -1});
}

TEST_CASE("Vector2 and Matrix2 and Eigen", "[vector2][eigen]") {
  const Eigen::Vector2d e(1.5, -2);
  const Vector2<double> v = e;
  CHECK(v == Vector2<double>{1.5, -2});
  const Eigen::Vector2d back = v;
  CHECK(back == e);
  const Vector2<double> sum = e + e;
  CHECK(sum == Vector2<double>{3, -4});
  const Matrix2<double> m{1, 2, 3, 4};
  const Eigen::Map<const Eigen::Matrix2d> view(m.data());
  CHECK(view(0, 1) == 2);
  CHECK(view(1, 0) == 3);
  Eigen::Matrix2d em;
  em << 5, 6, 7, 8;
  CHECK(Matrix2<double>(em) == Matrix2<double>{5, 6, 7, 8});
  CHECK(v.cast<float>() == Vector2<float>{1.5f, -2.0f});
  CHECK(Vector2<float>(Vector2<double>{0.1, 0.2}) == Vector2<float>{0.1f, 0.2f});
  CHECK(Matrix2<float>(m) == Matrix2<float>{1, 2, 3, 4});
}
