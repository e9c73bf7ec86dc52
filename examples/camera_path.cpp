// Interpolate a camera path through four key orientations, smoothly (squad_spline, C1
// through the keys) and piecewise (slerp between neighbouring keys), and print both.
//
// The camera pans left, tilts down, rolls a little, then turns back. The spline passes
// through every key exactly; between keys it differs from the piecewise slerp by a few
// degrees, which is what removes the jerk at the keys.
#include <cstdio>
#include <span>

#include <hamilton/hamilton.hpp>

int main() {
  using hamilton::UnitQuaterniond;
  using hamilton::Vector3d;
  constexpr double deg = hamilton::math::pi<double> / 180;
  const UnitQuaterniond keys[] = {
      UnitQuaterniond{},
      UnitQuaterniond::from_axis_angle(Vector3d::unit_z(), 60 * deg),
      UnitQuaterniond::from_axis_angle(Vector3d::unit_z(), 60 * deg) *
          UnitQuaterniond::from_axis_angle(Vector3d::unit_y(), 25 * deg),
      UnitQuaterniond::from_axis_angle(Vector3d{1, 0, 0}, 10 * deg),
  };
  const std::span<const UnitQuaterniond> path(keys);

  std::printf("  u    spline angle   slerp angle   spline vs slerp (deg)\n");
  int bad = 0;
  for (int i = 0; i <= 12; ++i) {
    const double u = 0.25 * i;  // key k at u = k
    const auto k = static_cast<std::size_t>(u < 3 ? u : 2.999);
    const UnitQuaterniond smooth = hamilton::squad_spline<double>(path, u);
    const UnitQuaterniond piecewise = hamilton::slerp(keys[k], keys[k + 1], u - double(k));
    const double apart = hamilton::angular_distance(smooth, piecewise) / deg;
    std::printf("%5.2f   %9.3f    %9.3f     %9.4f\n", u, smooth.angle() / deg,
                piecewise.angle() / deg, apart);
    // At the keys both curves are the key itself.
    if (i % 4 == 0 &&
        hamilton::angular_distance(smooth, keys[static_cast<std::size_t>(i / 4)]) > 1e-12)
      ++bad;
  }
  std::printf(bad == 0 ? "the spline passes through every key\n" : "the spline missed a key\n");
  return bad == 0 ? 0 : 1;
}
