// The example at the top of README.md, verbatim between the markers, so it is compiled
// and run by CI and the README cannot drift from the code.
#include <cmath>
#include <cstdio>
#include <limits>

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
  // By hand: the pitch Ry(30 deg) takes (1, 0, 0) to (cos 30, 0, -sin 30) and keeps
  // (0, 1, 0); the yaw Rz(90 deg) takes (x, y, z) to (-y, x, z). So p = (0, sqrt(3)/2, -1/2)
  // and q (0, 1, 0) = (-1, 0, 0), also through R. 4 eps covers the rounding of q's
  // components and of the rotation.
  const double tol = 4 * std::numeric_limits<double>::epsilon();
  const auto near = [tol](double got, double want) { return std::fabs(got - want) <= tol; };
  const Vector3d r = R * Vector3d{1, 0, 0};
  const bool ok = near(p.x(), 0) && near(p.y(), std::sqrt(3.0) / 2) && near(p.z(), -0.5) &&
                  near(e.x(), -1) && near(e.y(), 0) && near(e.z(), 0) && near(r.x(), 0) &&
                  near(r.y(), std::sqrt(3.0) / 2) && near(r.z(), -0.5);
  if (!ok)
    std::printf("off: want p = (0, %.17g, -0.5) and q*(0,1,0) = (-1, 0, 0)\n", std::sqrt(3.0) / 2);
  return ok ? 0 : 1;
}
