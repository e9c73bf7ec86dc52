// from_two_vectors on any pair: finite input gives a unit quaternion; for nonzero finite
// a and b it rotates the direction of a onto the direction of b.
#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  using U = hamilton::UnitQuaternion<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const hamilton::Vector3<T> a{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const hamilton::Vector3<T> b{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const U q = U::from_two_vectors(a, b);
  if (!fuzz::finite(a) || !fuzz::finite(b)) return;
  FUZZ_CHECK(fuzz::finite(q), 0);
  FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
  // Directions in long double, scaled first so nothing overflows.
  long double ua[3], ub[3];
  const auto unit = [](const hamilton::Vector3<T>& v, long double(&u)[3]) {
    const long double m =
        std::fmax(std::fabs((long double)v[0]),
                  std::fmax(std::fabs((long double)v[1]), std::fabs((long double)v[2])));
    if (m == 0) return false;
    long double s = 0;
    for (std::size_t i = 0; i < 3; ++i) s += (v[i] / m) * (v[i] / m);
    for (std::size_t i = 0; i < 3; ++i) u[i] = (v[i] / m) / std::sqrt(s);
    return true;
  };
  if (!unit(a, ua) || !unit(b, ub)) return;
  const hamilton::Vector3<T> ra = q.rotate(hamilton::Vector3<T>{T(ua[0]), T(ua[1]), T(ua[2])});
  long double worst = 0;
  for (std::size_t i = 0; i < 3; ++i) worst = std::fmax(worst, std::fabs(ra[i] - ub[i]));
  FUZZ_CHECK(worst <= 16 * eps, worst / eps);
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
