// SO(2) and SE(2) exp/log and Jacobians: for every finite tau with theta^2 finite the
// Jacobians are finite, Jr = Jl(-tau) bit for bit and Jr tau = tau; for |theta| <= 3,
// Jr Jr^-1 = I and Log(Exp tau) = tau; Exp(Log X) = X for every rotation from two raw
// components and every finite translation of moderate size; SO(2) Log is in (-pi, pi].
#include <hamilton/se2.hpp>

#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  namespace so2 = hamilton::so2;
  namespace se2 = hamilton::se2;
  using V = hamilton::Vector2<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const se2::Tangent<T> tau{V{in.scalar<T>(), in.scalar<T>()}, in.scalar<T>()};
  const long double th = std::fabs((long double)tau.angular);
  const long double v = std::hypot((long double)tau.linear[0], (long double)tau.linear[1]);
  const bool finite = std::isfinite(tau[0]) && std::isfinite(tau[1]) && std::isfinite(tau[2]);
  if (finite && th * th < (long double)std::numeric_limits<T>::max() / 4 && v < 1e15L) {
    const se2::Jacobian<T> jr = se2::right_jacobian(tau);
    for (int i = 0; i < 9; ++i) FUZZ_CHECK(std::isfinite(jr.data()[i]), jr.data()[i]);
    FUZZ_CHECK(jr == se2::left_jacobian(-tau), 0);
    const se2::Tangent<T> fixed = jr * tau - tau;
    long double w = 0;
    for (std::size_t k = 0; k < 3; ++k) w = std::fmax(w, std::fabs((long double)fixed[k]));
    FUZZ_CHECK(w <= 16 * eps * (1 + th) * (v + th), w / (eps * (1 + th) * (v + th)));
  }
  if (finite && th <= 3 && v <= 1e6L) {
    const se2::Jacobian<T> p = se2::right_jacobian(tau) * se2::right_jacobian_inverse(tau);
    long double w = 0;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) {
        w = std::fmax(w, std::fabs((long double)p(r, c) - (r == c ? 1 : 0)));
      }
    }
    FUZZ_CHECK(w <= 64 * eps * (1 + v), w / (eps * (1 + v)));
    const se2::Tangent<T> back = se2::log(se2::exp(tau));
    long double d = 0;
    for (std::size_t k = 0; k < 3; ++k) d = std::fmax(d, std::fabs((long double)back[k] - tau[k]));
    FUZZ_CHECK(d <= 16 * eps * (1 + v), d / (eps * (1 + v)));
  }
  // Exp(Log X) for a rotation from raw components and the translation tau.linear.
  const hamilton::Rotation2D<T> r =
      hamilton::Rotation2D<T>::from_complex(in.scalar<T>(), in.scalar<T>());
  if (std::isfinite(r.real()) && finite && v <= 1e6L) {
    const hamilton::Transform2D<T> x{r, tau.linear};
    const hamilton::Transform2D<T> y = se2::exp(se2::log(x));
    const long double dr = std::fabs((long double)y.rotation().real() - r.real()) +
                           std::fabs((long double)y.rotation().imag() - r.imag());
    FUZZ_CHECK(dr <= 8 * eps, dr / eps);
    const long double dt = std::hypot((long double)y.translation()[0] - tau.linear[0],
                                      (long double)y.translation()[1] - tau.linear[1]);
    FUZZ_CHECK(dt <= 32 * eps * (1 + v), dt / (eps * (1 + v)));
    const T a = so2::log(r).angle;
    FUZZ_CHECK(a > -hamilton::math::pi<T> && a <= hamilton::math::pi<T>, a);
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
