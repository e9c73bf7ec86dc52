// The downstream program every consumer test builds: it uses the constexpr core, the
// Eigen face and the installed version macro, and fails loudly if a result is wrong.
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>

static_assert(HAMILTON_VERSION_MAJOR == 0 && HAMILTON_VERSION_MINOR == 1);

int main() {
  using hamilton::UnitQuaternion;
  using hamilton::Vector3;
  constexpr auto q = UnitQuaternion<double>::from_axis_angle(Vector3<double>{0, 0, 1},
                                                             hamilton::math::pi<double> / 2);
  constexpr Vector3<double> y = q * Vector3<double>{1, 0, 0};
  static_assert(y.y() > 0.999999 && y.y() < 1.000001);
  const Eigen::Vector3d z = q * Eigen::Vector3d(0, 1, 0);
  const bool ok = std::fabs(z.x() + 1) < 1e-15 && std::fabs(y.y() - 1) < 1e-15;
  std::printf("hamilton %d.%d.%d consumer: %s\n", HAMILTON_VERSION_MAJOR, HAMILTON_VERSION_MINOR,
              HAMILTON_VERSION_PATCH, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
