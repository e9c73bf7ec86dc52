// The example at the top of README.md, verbatim between the markers, so it is compiled
// and run by CI and the README cannot drift from the code.
#include <cstdio>

// The README shows the next region as it is: clang-format leaves it alone.
// clang-format off
// README begin
#include <hamilton/hamilton.hpp>
using namespace hamilton;

constexpr auto yaw   = UnitQuaterniond::from_axis_angle(Vector3d{0, 0, 1}, math::pi<double> / 2);
constexpr auto pitch = UnitQuaterniond::from_axis_angle(Vector3d{0, 1, 0}, math::pi<double> / 6);
constexpr auto q = yaw * pitch;                       // pitch first, then yaw
constexpr Vector3d p = q * Vector3d{1, 0, 0};         // p' = q p q̄, at compile time
constexpr Matrix3d R = q.to_matrix();                 // R * v == q * v
static_assert(UnitQuaterniond::from_matrix(R).angle() > 0);
// README end
// clang-format on

int main() {
  Eigen::Vector3d e = q * Eigen::Vector3d(0, 1, 0);  // Eigen in, Eigen out
  std::printf("p = (%.6f, %.6f, %.6f), q*(0,1,0) = (%.6f, %.6f, %.6f)\n", p.x(), p.y(), p.z(),
              e.x(), e.y(), e.z());
  return 0;
}
