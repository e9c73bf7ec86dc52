// SO(3) and SE(3) exp/log and Jacobians: for every finite tau with |tau|^2 finite the
// Jacobians are finite, Jr = Jl(-tau) = Jl^T bit for bit, |entries of Jr| <= 1, and
// Jr tau = tau; for |tau| <= 3, Jr Jr^-1 = I. SE(3): Log(Exp xi) = xi for |theta| <= 3 and
// moderate rho, Exp(Log X) = X for every unit rotation and finite translation, and the dual
// quaternion of X gives X back. The geodesic mean of up to four rotations (so3::average):
// it ends within its cap for any input, is unit for finite input, meets its defining
// condition (the weighted residuals sum to zero) when the inputs lie within pi / 4 of the
// first, and the SE(3) mean of poses with one translation is the SO(3) mean bit for bit.
#include <vector>

#include "common.hpp"

namespace {
template <class T>
long double max_abs(const hamilton::Matrix3<T>& m) {
  long double r = 0;
  for (int i = 0; i < 9; ++i) r = std::fmax(r, std::fabs((long double)m.data()[i]));
  return r;
}
template <class T>
long double norm_l(const hamilton::Vector3<T>& v) {
  return std::sqrt((long double)v[0] * v[0] + (long double)v[1] * v[1] + (long double)v[2] * v[2]);
}

template <class T>
void one(fuzz::Bytes& in) {
  namespace so3 = hamilton::so3;
  namespace se3 = hamilton::se3;
  using M = hamilton::Matrix3<T>;
  using V = hamilton::Vector3<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const V tau{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const V rho{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const long double t = norm_l(tau);
  if (fuzz::finite(tau) && t * t < (long double)std::numeric_limits<T>::max() / 4) {
    const M jr = so3::right_jacobian(tau), jl = so3::left_jacobian(tau);
    for (int i = 0; i < 9; ++i) FUZZ_CHECK(std::isfinite(jr.data()[i]), jr.data()[i]);
    FUZZ_CHECK(jr == so3::left_jacobian(-tau), 0);
    FUZZ_CHECK(jr == jl.transpose(), 0);
    FUZZ_CHECK(max_abs(jr) <= 1 + 8 * eps, max_abs(jr));
    const V fixed = jr * tau - tau;
    FUZZ_CHECK(norm_l(fixed) <= 16 * eps * t, norm_l(fixed) / (eps * t));
    if (t <= 3) {
      const M i = jr * so3::right_jacobian_inverse(tau) - M::identity();
      FUZZ_CHECK(max_abs(i) <= 32 * eps, max_abs(i) / eps);
    }
  }
  const long double r = norm_l(rho);
  if (fuzz::finite(tau) && fuzz::finite(rho) && t <= 3 && r <= 1e6L) {
    const se3::Twist<T> xi{rho, tau};
    const hamilton::Transform<T> x = se3::exp(xi);
    FUZZ_CHECK(fuzz::finite(x.rotation()) && fuzz::finite(x.translation()), 0);
    const se3::Twist<T> back = se3::log(x);
    long double worst = 0;
    for (std::size_t k = 0; k < 6; ++k)
      worst = std::fmax(worst, std::fabs((long double)back[k] - xi[k]));
    // Log's condition grows as theta nears pi: 1 / (pi - theta) <= 7.1 for theta <= 3.
    FUZZ_CHECK(worst <= 256 * eps * (1 + r), worst / (eps * (1 + r)));
  }
  // Exp(Log X) for a rotation from raw components and the translation rho.
  const hamilton::UnitQuaternion<T> q(fuzz::quaternion<T>(in));
  if (fuzz::finite(q) && fuzz::finite(rho) && r <= 1e6L) {
    const hamilton::Transform<T> x{q, rho};
    const se3::Twist<T> xi = se3::log(x);
    const hamilton::Transform<T> y = se3::exp(xi);
    FUZZ_CHECK(fuzz::angle_between(y.rotation(), q) <= 16 * eps,
               fuzz::angle_between(y.rotation(), q) / eps);
    const long double dt = norm_l(y.translation() - rho);
    FUZZ_CHECK(dt <= 64 * eps * (1 + r), dt / (eps * (1 + r)));
    const auto d = hamilton::UnitDualQuaternion<T>::from_transform(x);
    const long double dd = norm_l(d.translation() - rho);
    FUZZ_CHECK(dd <= 16 * eps * (1 + r), dd / (eps * (1 + r)));
  }
  // The geodesic mean of 1 to 4 rotations with weights in [1/16, 16].
  const std::size_t n = 1 + in.get<std::uint8_t>() % 4;
  std::vector<hamilton::UnitQuaternion<T>> qs;
  std::vector<hamilton::Transform<T>> xs;
  std::vector<T> ws;
  bool finite_in = fuzz::finite(rho);
  for (std::size_t i = 0; i < n; ++i) {
    qs.emplace_back(fuzz::quaternion<T>(in));
    xs.push_back({qs.back(), rho});
    ws.push_back(std::ldexp(T(1 + in.get<std::uint8_t>() % 16), -4 + int(i)));
    finite_in = finite_in && fuzz::finite(qs.back());
  }
  const auto m = hamilton::detail::lie::iterated_mean<so3::Group, T>(qs, ws);
  FUZZ_CHECK(m.iterations <= hamilton::detail::lie::mean_max_iterations, m.iterations);
  if (finite_in) {
    FUZZ_CHECK(fuzz::finite(m.mean), 0);
    bool close = true;
    for (const auto& qi : qs) close = close && fuzz::angle_between(qi, qs[0]) <= 0.785L;
    if (close) {
      FUZZ_CHECK(m.converged, m.iterations);
      long double s[3] = {0, 0, 0}, total = 0;
      const hamilton::UnitQuaternion<long double> ml = m.mean.template cast<long double>();
      for (std::size_t i = 0; i < n; ++i) {
        const auto d = so3::minus(qs[i].template cast<long double>(), ml);
        for (std::size_t k = 0; k < 3; ++k) s[k] += (long double)ws[i] * d[k];
        total += ws[i];
      }
      const long double res = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) / total;
      FUZZ_CHECK(res <= 64 * eps, res / eps);
      if (norm_l(rho) <= 1e6L) {  // R^T t - R^T t is exactly 0: the translations cancel
        const auto p = hamilton::detail::lie::iterated_mean<se3::Group, T>(xs, ws);
        FUZZ_CHECK(p.mean.rotation() == m.mean, 0);
      }
    }
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
