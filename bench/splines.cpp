// hamilton_splines: RotationSpline and squad_spline through the same keys, for the
// comparison plot in docs/interpolation.md (bench/report.py writes splines.md and
// splines.png from this output).
//
// Eight keys at t = 0, 1, ..., 7 (unit spacing, squad_spline's parameter), built by
// composing turns about changing axes, with one sharp reversal between keys 4 and 5 so that
// overshoot shows. Both splines are sampled at 1401 times (every 0.005); for each: the body angular
// rate |w| (RotationSpline::angular_rate and squad_spline_angular_rate, both exact), the angular
// acceleration |dw/dt| (RotationSpline::angular_acceleration; for squad, a central
// difference of its exact rate with h = 1e-5, since squad_spline has no acceleration
// function), and the deviation: the angle from the spline to the slerp polyline through
// the keys at the same t. Output: CSV lines method,t,rate,acceleration,deviation.
#include <array>
#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include <hamilton/interpolation.hpp>
#include <hamilton/rotation_spline.hpp>

namespace {
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using V = Vector3<double>;
using U = UnitQuaternion<double>;

std::vector<U> keys() {
  const std::array<V, 7> turns = {V{0.6, 0.1, 0.0},  V{0.5, 0.4, 0.1},   V{0.2, 0.7, -0.2},
                                  V{-0.1, 0.6, 0.3}, V{-0.9, -0.8, 0.4}, V{0.3, 0.2, 0.6},
                                  V{0.4, -0.1, 0.5}};
  std::vector<U> k{U{}};
  for (const V& t : turns) k.push_back(k.back() * hamilton::so3::exp(t));
  return k;
}
}  // namespace

int main() {
  const std::vector<U> k = keys();
  std::vector<double> times;
  for (std::size_t i = 0; i < k.size(); ++i) times.push_back(static_cast<double>(i));
  const hamilton::RotationSpline<double> spline{std::span<const double>(times),
                                                std::span<const U>(k)};
  const std::span<const U> ks(k);
  const double last = times.back();
  std::printf("method,t,rate,acceleration,deviation\n");
  const int samples = 1400;
  for (int i = 0; i <= samples; ++i) {
    const double t = last * i / samples;
    auto seg = static_cast<std::size_t>(t);
    if (seg + 1 >= k.size()) seg = k.size() - 2;
    const U poly = hamilton::slerp(k[seg], k[seg + 1], t - static_cast<double>(seg));
    const U r = spline(t);
    std::printf("rotation_spline,%.6f,%.9g,%.9g,%.9g\n", t, spline.angular_rate(t).norm(),
                spline.angular_acceleration(t).norm(), hamilton::angular_distance(r, poly));
    const U s = hamilton::squad_spline(ks, t);
    const double h = 1e-5;
    const double lo = t - h < 0 ? 0 : t - h, hi = t + h > last ? last : t + h;
    const V acc = (hamilton::squad_spline_angular_rate(ks, hi) -
                   hamilton::squad_spline_angular_rate(ks, lo)) /
                  (hi - lo);
    std::printf("squad_spline,%.6f,%.9g,%.9g,%.9g\n", t,
                hamilton::squad_spline_angular_rate(ks, t).norm(), acc.norm(),
                hamilton::angular_distance(s, poly));
  }
}
