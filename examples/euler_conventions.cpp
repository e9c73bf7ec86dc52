// Convert one orientation between Euler-angle conventions: aerospace yaw-pitch-roll
// (intrinsic Z-Y'-X''), the same angles read as extrinsic x-y-z (fixed axes, roll
// first), and a proper Euler sequence (intrinsic Z-X'-Z''). Then show gimbal lock: at
// pitch = 90 degrees yaw and roll couple, and only their difference survives.
#include <cmath>
#include <cstdio>

#include <hamilton/hamilton.hpp>

int main() {
  using hamilton::EulerAxes;
  using hamilton::EulerFrame;
  using hamilton::UnitQuaterniond;
  using hamilton::Vector3d;
  constexpr double deg = hamilton::math::pi<double> / 180;

  // yaw 30, pitch 20, roll 10 (degrees), intrinsic z-y-x.
  const Vector3d ypr{30 * deg, 20 * deg, 10 * deg};
  const UnitQuaterniond q = from_euler<double>(ypr, EulerAxes::ZYX, EulerFrame::intrinsic);
  const Vector3d xyz = to_euler(q, EulerAxes::XYZ, EulerFrame::extrinsic);
  const Vector3d zxz = to_euler(q, EulerAxes::ZXZ, EulerFrame::intrinsic);
  std::printf("intrinsic ZYX (yaw, pitch, roll): %8.4f %8.4f %8.4f deg\n", ypr[0] / deg,
              ypr[1] / deg, ypr[2] / deg);
  std::printf("extrinsic XYZ (roll, pitch, yaw): %8.4f %8.4f %8.4f deg\n", xyz[0] / deg,
              xyz[1] / deg, xyz[2] / deg);
  std::printf("intrinsic ZXZ:                    %8.4f %8.4f %8.4f deg\n", zxz[0] / deg,
              zxz[1] / deg, zxz[2] / deg);
  // Intrinsic z-y-x is extrinsic x-y-z with the angles reversed: the same three numbers.
  int bad = 0;
  if (std::fabs(xyz[0] - ypr[2]) > 1e-12 || std::fabs(xyz[2] - ypr[0]) > 1e-12) ++bad;
  // Every conversion comes back to the same rotation.
  const UnitQuaterniond back = from_euler<double>(zxz, EulerAxes::ZXZ, EulerFrame::intrinsic);
  if (hamilton::angular_distance(back, q) > 1e-12) ++bad;

  // Gimbal lock: pitch 90 degrees. Yaw 50, roll 20 gives the same rotation as yaw 30, roll 0.
  const UnitQuaterniond locked = from_euler<double>(Vector3d{50 * deg, 90 * deg, 20 * deg},
                                                    EulerAxes::ZYX, EulerFrame::intrinsic);
  const Vector3d got = to_euler(locked, EulerAxes::ZYX, EulerFrame::intrinsic);
  std::printf(
      "at gimbal lock, (50, 90, 20) comes back as (%.4f, %.4f, %.4f) deg: the same rotation\n",
      got[0] / deg, got[1] / deg, got[2] / deg);
  const UnitQuaterniond again = from_euler<double>(got, EulerAxes::ZYX, EulerFrame::intrinsic);
  if (hamilton::angular_distance(again, locked) > 1e-7) ++bad;
  return bad == 0 ? 0 : 1;
}
