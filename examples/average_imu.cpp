// Average noisy orientation readings (say, from an IMU held still) into one estimate with
// Markley's method. q and -q are the same rotation, and sensors hand out either; the
// average does not care. Each reading is the true orientation perturbed by a random
// rotation of about 2 degrees.
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include <hamilton/hamilton.hpp>

int main() {
  using hamilton::UnitQuaterniond;
  using hamilton::Vector3d;
  constexpr double deg = hamilton::math::pi<double> / 180;
  const UnitQuaterniond truth = UnitQuaterniond::from_axis_angle(Vector3d{1, 2, 2}, 40 * deg);

  std::mt19937_64 rng(20261213);  // fixed seed: the output is reproducible
  std::normal_distribution<double> noise(0.0, 2 * deg / 1.7320508);  // about 2 deg in all
  std::vector<UnitQuaterniond> readings;
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const Vector3d e{noise(rng), noise(rng), noise(rng)};
    UnitQuaterniond r = truth * from_rotation_vector<double>(e);
    if (i % 2 == 1) r = -r;  // half of them on the other sheet of the double cover
    readings.push_back(r);
    worst = std::max(worst, hamilton::angular_distance(r, truth));
  }
  const UnitQuaterniond mean = hamilton::average<double>(readings);
  const double error = hamilton::angular_distance(mean, truth);
  std::printf("500 readings, worst %.2f deg off; their average is %.3f deg off\n", worst / deg,
              error / deg);
  // With 500 readings of ~2 deg noise the mean is within a fraction of a degree.
  return error < 0.5 * deg ? 0 : 1;
}
