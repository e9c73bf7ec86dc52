// Compose two rotations, rotate some points, and print the rotation matrix.
//
// A camera is first turned 90 degrees to the left (yaw about z), then tilted 30 degrees
// down (pitch about its new y axis). Where do the points in front of it end up?
#include <cstdio>
#include <iostream>

#include <Eigen/Core>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

int main() {
  using hamilton::Matrix3d;
  using hamilton::UnitQuaterniond;
  using hamilton::Vector3d;
  constexpr double pi = hamilton::math::pi<double>;

  // All of this is evaluated by the compiler: the results are constants.
  constexpr auto yaw = UnitQuaterniond::from_axis_angle(Vector3d::unit_z(), pi / 2);
  constexpr auto pitch = UnitQuaterniond::from_axis_angle(Vector3d::unit_y(), pi / 6);
  // (a * b) applies b first: yaw, then pitch about the turned y axis = yaw * pitch
  // (intrinsic), which equals pitch' * yaw with pitch' the pitch about the world's axis.
  constexpr auto camera = yaw * pitch;
  constexpr Matrix3d r = camera.to_matrix();

  std::cout << "camera orientation  " << camera << '\n';
  std::cout << "rotation angle      " << camera.angle() * 180 / pi << " degrees about "
            << camera.axis() << '\n';
  std::cout << "rotation matrix     " << r << '\n';

  // Rotating points: with the quaternion directly, or with the matrix (cheaper when
  // many points share one rotation).
  const Vector3d points[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, -1, 0.5}};
  for (const Vector3d& p : points) {
    const Vector3d by_quaternion = camera * p;
    const Vector3d by_matrix = r * p;
    std::cout << p << " -> " << by_quaternion << "   (matrix: " << by_matrix << ")\n";
  }

  // The same calls take and return Eigen types at run time.
  const Eigen::Vector3d forward(1, 0, 0);
  const Eigen::Vector3d seen = camera * forward;
  std::printf("Eigen: forward -> [%.6f %.6f %.6f]\n", seen.x(), seen.y(), seen.z());

  // And back: the matrix gives the rotation again (q or -q: the same rotation).
  const auto again = UnitQuaterniond::from_matrix(r);
  std::cout << "from the matrix     " << again << '\n';
  return 0;
}
