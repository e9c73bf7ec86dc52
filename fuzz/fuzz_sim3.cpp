// Sim(3) exp/log, Jacobians and adjoint. Every decoded input (NaN, infinities and huge
// values included) goes through exp, log, both right Jacobians and the adjoint, which must
// return (the sanitizers and -timeout catch a crash or a hang). For finite tau with
// |sigma| <= 20, theta^5 and theta^2 e^|sigma| below max / 16, and |upsilon| <= 1e6: Exp and Jr
// are finite, Jr = Jl(-tau) bit for bit and Jr tau = tau (ad tau annihilates tau). For |omega| <=
// 3, |sigma| <= 4 and |upsilon| <= 1e3: Jr Jr^-1 = I, Log(Exp tau) = tau, and the adjoint identity
// X Exp(tau) X^-1 = Exp(Ad(X) tau) for X from raw quaternion components, the translation
// upsilon and the scale e^sigma. Exp(Log X) = X for every such X with |t| <= 1e6, and Log's
// rotation part is in the ball |omega| <= pi.
#include <hamilton/sim3.hpp>

#include "common.hpp"

namespace {
template <class T>
long double norm_l(const hamilton::Vector3<T>& v) {
  return std::sqrt((long double)v[0] * v[0] + (long double)v[1] * v[1] + (long double)v[2] * v[2]);
}
template <class T>
bool finite(const hamilton::sim3::Jacobian<T>& m) {
  for (std::size_t i = 0; i < 49; ++i) {
    if (!std::isfinite(m.data()[i])) return false;
  }
  return true;
}
template <class T>
bool finite(const hamilton::Similarity<T>& x) {
  return fuzz::finite(x.rotation()) && fuzz::finite(x.translation()) && std::isfinite(x.scale());
}
// max |a_k - b_k| over the 7 components
template <class T>
long double max_diff(const hamilton::sim3::Tangent<T>& a, const hamilton::sim3::Tangent<T>& b) {
  long double w = 0;
  for (std::size_t k = 0; k < 7; ++k) w = std::fmax(w, std::fabs((long double)a[k] - b[k]));
  return w;
}

template <class T>
void one(fuzz::Bytes& in) {
  namespace sim3 = hamilton::sim3;
  using V = hamilton::Vector3<T>;
  using J = sim3::Jacobian<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const V ups{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const V om{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const T sigma = in.scalar<T>();
  const sim3::Tangent<T> tau{ups, om, sigma};
  const hamilton::UnitQuaternion<T> q(fuzz::quaternion<T>(in));

  // Degenerate inputs: every call returns, whatever the values. The Jacobians are computed
  // once here and reused below (each runs the coupling block's halving loop).
  const hamilton::Similarity<T> any{q, ups, sigma};
  static_cast<void>(sim3::exp(tau));
  static_cast<void>(sim3::log(any));
  static_cast<void>(sim3::adjoint(any));
  const J jr = sim3::right_jacobian(tau);
  const J jri = sim3::right_jacobian_inverse(tau);

  const bool finite_tau = fuzz::finite(ups) && fuzz::finite(om) && std::isfinite(sigma);
  const long double th = norm_l(om), u = norm_l(ups), s = std::fabs((long double)sigma);
  // theta^2 below max / 16 (beyond, NaN as B79). W forms no theta^5 and no theta^2 e^sigma
  // (rows B157 and B158: both overflowed float, found here).
  const long double lim = (long double)std::numeric_limits<T>::max() / 16;
  if (finite_tau && th * th < lim && s <= 20 && u <= 1e6L) {
    FUZZ_CHECK(finite(sim3::exp(tau)), 0);
    FUZZ_CHECK(finite(jr), 0);
    FUZZ_CHECK(jr == sim3::left_jacobian(-tau), 0);
    // Jr tau = tau: the error is that of a 7x7 product with entries up to
    // |Jr| <= (1 + |upsilon|) e^|sigma| (1 + theta), relative to |tau|.
    const long double fixed = max_diff(jr * tau, tau);
    const long double scale = (1 + u) * std::exp(s) * (1 + th) * (1 + th + s);
    FUZZ_CHECK(fixed <= 64 * eps * scale, fixed / (eps * scale));
  }
  if (finite_tau && th <= 3 && s <= 4 && u <= 1e3L) {
    const J p = jr * jri;
    long double w = 0;
    for (std::size_t r = 0; r < 7; ++r) {
      for (std::size_t c = 0; c < 7; ++c) {
        w = std::fmax(w, std::fabs((long double)p(r, c) - (r == c ? 1 : 0)));
      }
    }
    const long double scale = (1 + u) * std::exp(2 * s);
    FUZZ_CHECK(w <= 64 * eps * scale, w / (eps * scale));
    const sim3::Tangent<T> back = sim3::log(sim3::exp(tau));
    const long double d = max_diff(back, tau);
    // Log's condition near theta = 3: 1 / (pi - theta) <= 7.1 (as fuzz_lie).
    FUZZ_CHECK(d <= 256 * eps * (1 + u), d / (eps * (1 + u)));
    if (fuzz::finite(q)) {
      const hamilton::Similarity<T> x{q, ups, std::exp(sigma)};
      const hamilton::Similarity<T> lhs = x * sim3::exp(tau) * x.inverse();
      const hamilton::Similarity<T> rhs = sim3::exp(sim3::adjoint(x) * tau);
      const long double da = fuzz::angle_between(lhs.rotation(), rhs.rotation());
      FUZZ_CHECK(da <= 32 * eps, da / eps);
      const long double ds = std::fabs((long double)lhs.scale() - rhs.scale()) / lhs.scale();
      FUZZ_CHECK(ds <= 16 * eps, ds / eps);
      const long double dt = norm_l(lhs.translation() - rhs.translation());
      const long double ts = (1 + u) * (1 + u) * std::exp(2 * s);
      FUZZ_CHECK(dt <= 256 * eps * ts, dt / (eps * ts));
    }
  }
  // Exp(Log X) for a rotation from raw components, the translation upsilon, scale e^sigma.
  if (fuzz::finite(q) && finite_tau && u <= 1e6L && s <= 20) {
    const hamilton::Similarity<T> x{q, ups, std::exp(sigma)};
    const sim3::Tangent<T> xi = sim3::log(x);
    FUZZ_CHECK(norm_l(xi.angular) <= hamilton::math::pi<long double> * (1 + 4 * eps),
               norm_l(xi.angular));
    const hamilton::Similarity<T> y = sim3::exp(xi);
    const long double da = fuzz::angle_between(y.rotation(), q);
    FUZZ_CHECK(da <= 16 * eps, da / eps);
    const long double ds = std::fabs((long double)y.scale() - x.scale()) / x.scale();
    FUZZ_CHECK(ds <= 64 * eps * (1 + s), ds / eps);
    const long double dt = norm_l(y.translation() - ups);
    FUZZ_CHECK(dt <= 256 * eps * (1 + u), dt / (eps * (1 + u)));
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
