// Rotation vectors and exp/log: from_rotation_vector of any finite vector is unit;
// to_rotation_vector of any unit quaternion is finite, of length at most pi, and maps back
// to the same rotation; exp(log q) = q for finite nonzero q.
#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  using U = hamilton::UnitQuaternion<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const hamilton::Vector3<T> v{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const U q = from_rotation_vector<T>(v);
  if (fuzz::finite(v)) {
    FUZZ_CHECK(fuzz::finite(q), 0);
    FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
  }
  const hamilton::Quaternion<T> raw = fuzz::quaternion<T>(in);
  for (const U& r : {U(raw), q}) {
    if (!fuzz::finite(r)) continue;
    const hamilton::Vector3<T> w = to_rotation_vector(r);
    FUZZ_CHECK(fuzz::finite(w), 0);
    const long double len =
        std::sqrt((long double)w[0] * w[0] + (long double)w[1] * w[1] + (long double)w[2] * w[2]);
    FUZZ_CHECK(len <= 3.14159265358979323846L * (1 + 4 * eps), len);
    const long double angle = fuzz::angle_between(from_rotation_vector<T>(w), r);
    FUZZ_CHECK(angle <= 16 * eps, angle);
  }
  // exp(log q) for a quaternion of moderate norm (|log| stays where exp is accurate).
  const hamilton::Quaternion<T> p = raw;
  const long double n = std::sqrt((long double)p.w() * p.w() + (long double)p.x() * p.x() +
                                  (long double)p.y() * p.y() + (long double)p.z() * p.z());
  if (std::isfinite(n) && n > 1e-3L && n < 1e3L) {
    const hamilton::Quaternion<T> e = hamilton::exp(hamilton::log(p));
    long double worst = 0;
    for (int i = 0; i < 4; ++i)
      worst = std::fmax(worst, std::fabs((long double)e.data()[i] - p.data()[i]));
    FUZZ_CHECK(worst <= 64 * eps * n, worst / (eps * n));
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
