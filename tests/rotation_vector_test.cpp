// hamilton/rotation_vector.hpp: the representation properties of rotation vectors
// (tests/representation_properties.hpp).
#include <hamilton/hamilton.hpp>

#include "representation_properties.hpp"
#include "support.hpp"

using hamilton::UnitQuaternion;
using hamilton::Vector3;

TEMPLATE_TEST_CASE("the rotation vector has the properties of a representation",
                   "[rotation_vector][properties]", float, double, long double) {
  using T = TestType;
  test::check_representation_properties<T>(
      "rotation vector", [](const UnitQuaternion<T>& q) { return hamilton::to_rotation_vector(q); },
      [](const Vector3<T>& v) { return hamilton::from_rotation_vector(v); }, {4, 2, 0, true}, 802);
}
