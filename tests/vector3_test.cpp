// hamilton/vector3.hpp: Vector3's degenerate input (rows of docs/degenerate-input.md; its
// arithmetic is exercised by every rotation test).
#include <cmath>
#include <limits>

#include <hamilton/vector3.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Vector3;

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE("B10: Vector3 normalized: zero stays zero, NaN or inf gives all NaN",
                   "[bad_input][B10]", float, double) {
  using T = TestType;
  using V = Vector3<T>;
  CHECK(V{}.normalized() == V{});
  STATIC_REQUIRE(V{}.normalized() == V{});
  CHECK(V{}.norm() == 0);
  for (std::size_t i = 0; i < 3; ++i) {
    V n{T(1), T(2), T(3)};
    n[i] = nan_v<T>();
    V f{T(1), T(2), T(3)};
    f[i] = -inf_v<T>();
    INFO("component " << i);
    CHECK(all_nan(n.normalized()));
    CHECK(std::isnan(n.norm()));
    CHECK(all_nan(f.normalized()));
    CHECK(f.norm() == std::numeric_limits<T>::infinity());
  }
}

TEMPLATE_TEST_CASE("Vector3 from_storage and to_storage read and write x, y, z as Eigen::Map does",
                   "[storage]", float, double, long double) {
  using T = TestType;
  using V = Vector3<T>;
  const T raw[3] = {T(2), T(3), T(5)};
  const V a = V::from_storage(raw);
  CHECK((a.x() == 2 && a.y() == 3 && a.z() == 5));
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> m(raw);
  CHECK((m(0) == a.x() && m(1) == a.y() && m(2) == a.z()));
  // Round trip, bit for bit, of values that are not exact in binary.
  const V b{T(0.1), T(-1) / T(3), T(1e-30)};
  T buf[3] = {};
  b.to_storage(buf);
  CHECK((buf[0] == b.x() && buf[1] == b.y() && buf[2] == b.z()));
  CHECK(V::from_storage(buf) == b);
  CHECK(V(Eigen::Map<const Eigen::Matrix<T, 3, 1>>(buf)) == b);
}
