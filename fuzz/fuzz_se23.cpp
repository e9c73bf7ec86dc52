// SE_2(3) exp/log, Jacobians and adjoint. Every decoded input (NaN, infinities and huge
// values included) goes through exp, log, both right Jacobians and the adjoint, which must
// return (the sanitizers and -timeout catch a crash or a hang). For finite tau with theta^5
// below max / 16 and |rho|, |nu| <= 1e15: Exp, Jr and Jl are finite, Jr = Jl(-tau) bit for bit and
// Jr tau = tau (ad tau annihilates tau). For |theta| <= 3 and |rho|, |nu| <= 1e6:
// Jr Jr^-1 = I, Log(Exp tau) = tau, and the adjoint identity X Exp(tau) X^-1 =
// Exp(Ad(X) tau) for X from raw quaternion components, the velocity nu and the position
// rho. Exp(Log X) = X for every such X, and Log's rotation part is in the ball |theta| <= pi.
#include <hamilton/se23.hpp>

#include "common.hpp"

namespace {
template <class T>
long double norm_l(const hamilton::Vector3<T>& v) {
  return std::sqrt((long double)v[0] * v[0] + (long double)v[1] * v[1] + (long double)v[2] * v[2]);
}
template <class T>
bool finite(const hamilton::se23::Jacobian<T>& m) {
  for (std::size_t i = 0; i < 81; ++i) {
    if (!std::isfinite(m.data()[i])) return false;
  }
  return true;
}
template <class T>
bool finite(const hamilton::ExtendedPose<T>& x) {
  return fuzz::finite(x.rotation()) && fuzz::finite(x.velocity()) && fuzz::finite(x.position());
}
// max |a_k - b_k| over the 9 components
template <class T>
long double max_diff(const hamilton::se23::Tangent<T>& a, const hamilton::se23::Tangent<T>& b) {
  long double w = 0;
  for (std::size_t k = 0; k < 9; ++k) w = std::fmax(w, std::fabs((long double)a[k] - b[k]));
  return w;
}

template <class T>
void one(fuzz::Bytes& in) {
  namespace se23 = hamilton::se23;
  using V = hamilton::Vector3<T>;
  using J = se23::Jacobian<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const V rho{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const V theta{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const V nu{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const se23::Tangent<T> tau{rho, theta, nu};
  const hamilton::UnitQuaternion<T> q(fuzz::quaternion<T>(in));

  // Degenerate inputs: every call returns, whatever the values.
  const hamilton::ExtendedPose<T> any{q, nu, rho};
  static_cast<void>(se23::exp(tau));
  static_cast<void>(se23::log(any));
  static_cast<void>(se23::right_jacobian(tau));
  static_cast<void>(se23::right_jacobian_inverse(tau));
  static_cast<void>(se23::adjoint(any));

  const bool finite_tau = fuzz::finite(rho) && fuzz::finite(theta) && fuzz::finite(nu);
  const long double th = norm_l(theta), v = std::fmax(norm_l(rho), norm_l(nu));
  // theta^2 below max / 16 (beyond, B79: NaN). The Q blocks form no higher power of theta
  // (row B157: t^5 overflowed float from t = 5.2e7, found here).
  if (finite_tau && th * th < (long double)std::numeric_limits<T>::max() / 16 && v <= 1e15L) {
    FUZZ_CHECK(finite(se23::exp(tau)), 0);
    const J jr = se23::right_jacobian(tau);
    FUZZ_CHECK(finite(jr), 0);
    FUZZ_CHECK(finite(se23::left_jacobian(tau)), 0);
    FUZZ_CHECK(jr == se23::left_jacobian(-tau), 0);
    // Jr tau = tau: entries of Jr are at most 1 (rotation blocks) and (1 + theta) |rho|
    // (the Q blocks), against components up to theta and |rho|.
    const long double fixed = max_diff(jr * tau, tau);
    const long double scale = (1 + th) * (v + th);
    FUZZ_CHECK(fixed <= 32 * eps * scale, fixed / (eps * scale));
  }
  if (finite_tau && th <= 3 && v <= 1e6L) {
    const J p = se23::right_jacobian(tau) * se23::right_jacobian_inverse(tau);
    long double w = 0;
    for (std::size_t r = 0; r < 9; ++r) {
      for (std::size_t c = 0; c < 9; ++c) {
        w = std::fmax(w, std::fabs((long double)p(r, c) - (r == c ? 1 : 0)));
      }
    }
    FUZZ_CHECK(w <= 64 * eps * (1 + v), w / (eps * (1 + v)));
    const se23::Tangent<T> back = se23::log(se23::exp(tau));
    const long double d = max_diff(back, tau);
    // Log's condition near theta = 3: 1 / (pi - theta) <= 7.1 (as fuzz_lie).
    FUZZ_CHECK(d <= 256 * eps * (1 + v), d / (eps * (1 + v)));
    if (fuzz::finite(q)) {
      const hamilton::ExtendedPose<T> x{q, nu, rho};
      const hamilton::ExtendedPose<T> lhs = x * se23::exp(tau) * x.inverse();
      const hamilton::ExtendedPose<T> rhs = se23::exp(se23::adjoint(x) * tau);
      const long double da = fuzz::angle_between(lhs.rotation(), rhs.rotation());
      FUZZ_CHECK(da <= 32 * eps, da / eps);
      const long double ts = (1 + v) * (1 + v);
      const long double dv = norm_l(lhs.velocity() - rhs.velocity());
      FUZZ_CHECK(dv <= 256 * eps * ts, dv / (eps * ts));
      const long double dp = norm_l(lhs.position() - rhs.position());
      FUZZ_CHECK(dp <= 256 * eps * ts, dp / (eps * ts));
    }
  }
  // Exp(Log X) for a rotation from raw components, the velocity nu and the position rho.
  if (fuzz::finite(q) && finite_tau && v <= 1e6L) {
    const hamilton::ExtendedPose<T> x{q, nu, rho};
    const se23::Tangent<T> xi = se23::log(x);
    FUZZ_CHECK(norm_l(xi.angular) <= hamilton::math::pi<long double> * (1 + 4 * eps),
               norm_l(xi.angular));
    const hamilton::ExtendedPose<T> y = se23::exp(xi);
    const long double da = fuzz::angle_between(y.rotation(), q);
    FUZZ_CHECK(da <= 16 * eps, da / eps);
    const long double dv = norm_l(y.velocity() - nu), dp = norm_l(y.position() - rho);
    FUZZ_CHECK(dv <= 64 * eps * (1 + v), dv / (eps * (1 + v)));
    FUZZ_CHECK(dp <= 64 * eps * (1 + v), dp / (eps * (1 + v)));
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
