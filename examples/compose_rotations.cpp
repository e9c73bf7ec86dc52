// Compose two rotations, rotate some points, and print the rotation matrix.
//
// A camera is first turned 90 degrees to the left (yaw about z), then tilted 30 degrees
// down (pitch about its new y axis). Where do the points in front of it end up?
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iostream>
#include <limits>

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

  // The results, derived by hand: the pitch Ry(30) takes x to (c, 0, -1/2), keeps y and
  // takes z to (1/2, 0, c), c = cos 30 = sqrt(3)/2; the yaw Rz(90) takes (x, y, z) to
  // (-y, x, z). So the columns of r, the images of x, y, z, are (0, c, -1/2), (-1, 0, 0)
  // and (0, 1/2, c). As a quaternion camera = (cos 45, 0, 0, sin 45)(cos 15, 0, sin 15, 0)
  // has w = cos 45 cos 15 = (1 + sqrt 3) / 4, so its angle is 2 acos((1 + sqrt 3) / 4).
  // The tolerance, 4 eps per unit of size, covers the rounding of the components.
  const double c = std::sqrt(3.0) / 2, eps = std::numeric_limits<double>::epsilon();
  const Vector3d images[] = {{0, c, -0.5}, {-1, 0, 0}, {0, 0.5, c}};
  bool ok = true;
  const auto expect = [&ok](double got, double want, double tol) {
    if (!(std::fabs(got - want) <= tol)) {
      std::printf("off: %.17g, want %.17g\n", got, want);
      ok = false;
    }
  };
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) expect(r(i, j), images[j][i], 4 * eps);
  }
  expect(camera.angle(), 2 * std::acos((1 + std::sqrt(3.0)) / 4), 4 * eps);

  // Rotating points: with the quaternion directly, or with the matrix (cheaper when
  // many points share one rotation).
  const Vector3d points[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, -1, 0.5}};
  for (const Vector3d& p : points) {
    const Vector3d by_quaternion = camera * p;
    const Vector3d by_matrix = r * p;
    std::cout << p << " -> " << by_quaternion << "   (matrix: " << by_matrix << ")\n";
    // By linearity: p0 images[0] + p1 images[1] + p2 images[2].
    for (std::size_t i = 0; i < 3; ++i) {
      const double want = p[0] * images[0][i] + p[1] * images[1][i] + p[2] * images[2][i];
      expect(by_quaternion[i], want, 16 * eps);
      expect(by_matrix[i], want, 16 * eps);
    }
  }

  // The same calls take and return Eigen types at run time.
  const Eigen::Vector3d forward(1, 0, 0);
  const Eigen::Vector3d seen = camera * forward;
  std::printf("Eigen: forward -> [%.6f %.6f %.6f]\n", seen.x(), seen.y(), seen.z());
  for (int i = 0; i < 3; ++i) expect(seen[i], images[0][static_cast<std::size_t>(i)], 4 * eps);

  // And back: the matrix gives the rotation again (q or -q: the same rotation).
  const auto again = UnitQuaterniond::from_matrix(r);
  std::cout << "from the matrix     " << again << '\n';
  const double sign = again.w() < 0 ? -1 : 1;
  for (std::size_t i = 0; i < 4; ++i) expect(sign * again.data()[i], camera.data()[i], 4 * eps);
  return ok ? 0 : 1;
}
