// The typed property suite every Lie group of hamilton passes, in float, double and long
// double. A group's test file instantiates it in one line:
//
//   HAMILTON_LIE_GROUP_PROPERTIES(se3, hamilton::Vector3, 3, 3)
//
// (the group's namespace, its point type, and where its rotation part starts in the
// tangent and how many coordinates it has). The group must have the shape of
// docs/adding-a-group.md: a `Group` descriptor and the free functions of its namespace.
//
// Independent truths only:
// - Exp against a long-double matrix exponential of hat (scaling and squaring of a Taylor
//   series, written here on Eigen);
// - every Jacobian against long-double central differences of its own operation (Richardson
//   extrapolated: O(h^4), about 1e-14 at h = 2e-4), at 0, at generic tangents, and with
//   rotation angles within 1e-8 of pi (1e-5 in float, whose spacing at pi is 2.4e-7);
// - group identities: exp(log x) = x, log(exp tau) = tau, vee(hat tau) = tau,
//   X Exp(tau) X^-1 = Exp(Ad(X) tau), Ad(a b) = Ad(a) Ad(b), the plus/minus inverses,
//   between(a, b) = a^-1 b, interpolation's ends, and the mean of two elements at the
//   geodesic's midpoint.
// Seeds come from test::rng (printed; fixed in CI).
#ifndef HAMILTON_TESTS_LIE_GROUP_PROPERTIES_HPP
#define HAMILTON_TESTS_LIE_GROUP_PROPERTIES_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "support.hpp"

namespace lie_test {

using L = long double;

template <class Ops>
using Grp = typename Ops::G;
template <class Ops, class T>
using Elem = typename Grp<Ops>::template Element<T>;
template <class Ops, class T>
using Tan = typename Grp<Ops>::template Tangent<T>;
template <class Ops>
constexpr int dof = int(Grp<Ops>::dof);
template <class Ops>
using VL = Eigen::Matrix<L, dof<Ops>, 1>;
template <class Ops>
using ML = Eigen::Matrix<L, dof<Ops>, dof<Ops>>;

template <class Ops, class T>
VL<Ops> coords(const Tan<Ops, T>& t) {
  return t.to_eigen().template cast<L>();
}
template <class Ops, class T>
Tan<Ops, T> tangent(const VL<Ops>& v) {
  return Tan<Ops, T>::from_eigen(v.template cast<T>().eval());
}
template <class Ops, class T>
Elem<Ops, L> to_l(const Elem<Ops, T>& x) {
  return x.template cast<L>();
}
template <class Ops, class T>
Tan<Ops, L> to_l(const Tan<Ops, T>& t) {
  return tangent<Ops, L>(coords<Ops, T>(t));
}

// [v]x in long double, for the tests' own references.
inline Eigen::Matrix<L, 3, 3> skew(L x, L y, L z) {
  Eigen::Matrix<L, 3, 3> m;
  m << 0, -z, y, z, 0, -x, -y, x, 0;
  return m;
}
inline Eigen::Matrix<L, 3, 3> skew(const Eigen::Matrix<L, 3, 1>& v) {
  return skew(v[0], v[1], v[2]);
}

// Any hamilton matrix (or Eigen matrix) as an Eigen long-double matrix.
template <class M>
auto to_eigen_l(const M& m) {
  if constexpr (requires { m.to_eigen(); }) {
    return m.to_eigen().template cast<L>().eval();
  } else {
    return m.template cast<L>().eval();
  }
}

// The largest |entry| of a - b, and of a.
template <class A, class B>
L max_diff(const A& a, const B& b) {
  return (to_eigen_l(a) - to_eigen_l(b)).cwiseAbs().maxCoeff();
}
template <class A>
L max_abs(const A& a) {
  return to_eigen_l(a).cwiseAbs().maxCoeff();
}

// The rotation angle of a tangent (the norm of its rotation part).
template <class Ops>
L angle(const VL<Ops>& v) {
  return v.template segment<Ops::rot_size>(Ops::rot_begin).norm();
}

// The distance of two elements: |Log(b^-1 a)| in long double.
template <class Ops, class T>
L distance(const Elem<Ops, T>& a, const Elem<Ops, T>& b) {
  return coords<Ops, L>(Grp<Ops>::minus(to_l<Ops, T>(a), to_l<Ops, T>(b))).norm();
}

// exp(A) in long double by scaling and squaring of the Taylor series (30 terms after
// scaling to norm <= 1/16, so the first dropped term is below 1e-60).
template <class M>
M expm(const M& a) {
  const L n = a.cwiseAbs().rowwise().sum().maxCoeff();
  int s = 0;
  while (std::ldexp(n, -s) > L(1) / 16) ++s;
  const M b = a / std::ldexp(L(1), s);
  M term = M::Identity();
  M sum = M::Identity();
  for (int k = 1; k < 30; ++k) {
    term = (term * b / L(k)).eval();
    sum += term;
  }
  for (int i = 0; i < s; ++i) sum = (sum * sum).eval();
  return sum;
}

// Tangents in three regions of the rotation angle: near 0 (1e-9 .. 0.25, the series),
// generic (0.25 .. pi - 1e-3), and within `near_pi<T>` of pi; plus exact 0. The other
// coordinates are standard normal.
template <class T>
constexpr L near_pi = std::is_same_v<T, float> ? L(1e-5) : L(1e-8);

template <class Ops, class T>
std::vector<Tan<Ops, T>> sample_tangents(std::mt19937_64& g, int n) {
  std::vector<Tan<Ops, T>> out;
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  out.push_back(Tan<Ops, T>{});
  for (int i = 0; i < n; ++i) {
    VL<Ops> v;
    for (int k = 0; k < dof<Ops>; ++k) v[k] = L(normal(g));
    L theta;
    if (i % 3 == 0) {
      theta = std::pow(L(10), L(-9) + L(8.4) * L(u(g)));
    } else if (i % 3 == 1) {
      theta = L(0.25) + (test::pi_l - L(1e-3) - L(0.25)) * L(u(g));
    } else {
      theta = test::pi_l - near_pi<T> * (L(0.5) + L(0.5) * L(u(g)));
    }
    auto r = v.template segment<Ops::rot_size>(Ops::rot_begin);
    if constexpr (Ops::rot_size == 1) {
      r[0] = (r[0] < 0 ? -theta : theta);
    } else {
      r *= theta / r.norm();
    }
    out.push_back(tangent<Ops, T>(v));
  }
  return out;
}

// The step for central differences at a tangent of angle theta: 2e-4 (Richardson-
// extrapolated, an O(h^4) error of about 1e-14), or a quarter of the distance to pi, so that
// no perturbed evaluation crosses the branch cut of Log.
inline L step_at(L theta) { return std::min(L(2e-4), (test::pi_l - theta) / 4); }

// The Jacobian of f: R^n -> R^m (as Eigen long-double vectors) at 0 by Richardson-
// extrapolated central differences with step h.
template <int M, int N, class F>
Eigen::Matrix<L, M, N> numeric_jacobian(const F& f, L h) {
  Eigen::Matrix<L, M, N> j;
  for (int c = 0; c < N; ++c) {
    const auto d = [&](L s) {
      Eigen::Matrix<L, N, 1> e = Eigen::Matrix<L, N, 1>::Zero();
      e[c] = s;
      Eigen::Matrix<L, N, 1> me = -e;
      return Eigen::Matrix<L, M, 1>((f(e) - f(me)) / (2 * s));
    };
    j.col(c) = (4 * d(h / 2) - d(h)) / 3;
  }
  return j;
}

// The tolerance for a Jacobian computed in T against its long-double numeric reference:
// 64 eps of T, relative to the larger of 1 and the reference's largest entry, but never
// below the reference's own error (1e-12 at the generic step, 1e-8 near pi, where the
// step is at most 2.5e-9 and the rounding of long double is 1e-19 / h).
template <class T>
L jac_tol(L scale, L h) {
  const L ref = h < L(1e-4) ? L(1e-8) : L(1e-12);
  return std::max(L(64) * L(test::eps<T>), ref) * std::max(L(1), scale);
}

template <class T>
L tol(int n) {
  return L(n) * L(test::eps<T>);
}

// --- The properties ------------------------------------------------------------------

template <class Ops, class T>
void check_exp_log(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  for (const auto& tau : sample_tangents<Ops, T>(g, 90)) {
    const VL<Ops> v = coords<Ops, T>(tau);
    const L theta = angle<Ops>(v);
    INFO(Ops::name << " tau = " << v.transpose() << ", angle " << double(theta));
    const auto x = G::exp(tau);
    // Exp against the long-double matrix exponential of hat(tau).
    const auto ref = expm(to_eigen_l(G::hat(to_l<Ops, T>(tau))));
    // The reference's own error: about 2^s rounding steps of long double for s squarings
    // (s <= 7 here), which matters only when T is long double itself.
    const L ref_err = L(64) * L(test::eps<L>) * (L(1) + v.norm()) * (L(1) + v.norm());
    CHECK(max_diff(x.to_matrix(), ref) <=
          (tol<T>(16) * (L(1) + v.norm()) + ref_err) * (L(1) + max_abs(ref)));
    // hat and vee.
    CHECK(G::vee(G::hat(tau)) == tau);
    // log(exp(tau)) = tau (the angle below pi, where log is the principal branch).
    CHECK((coords<Ops, T>(G::log(x)) - v).norm() <= tol<T>(16) * (L(1) + v.norm()));
    // exp(log(x)) = x.
    CHECK(distance<Ops, T>(G::exp(G::log(x)), x) <= tol<T>(16) * (L(1) + v.norm()));
  }
  // Exactness at 0.
  CHECK(G::exp(Tan<Ops, T>{}) == Elem<Ops, T>::identity());
  CHECK(G::log(Elem<Ops, T>::identity()) == Tan<Ops, T>{});
}

template <class Ops, class T>
void check_adjoint(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  for (int i = 0; i < 40; ++i) {
    const auto x = Ops::template random<T>(g);
    const auto y = Ops::template random<T>(g);
    const auto taus = sample_tangents<Ops, T>(g, 3);
    const auto& tau = taus[std::size_t(1 + i % 3)];
    const L scale = L(1) + max_abs(G::adjoint(x));
    // X Exp(tau) X^-1 = Exp(Ad(X) tau).
    CHECK(distance<Ops, T>(x * G::exp(tau) * x.inverse(), G::exp(G::adjoint(x) * tau)) <=
          tol<T>(64) * scale * (L(1) + coords<Ops, T>(tau).norm()));
    // Ad(x y) = Ad(x) Ad(y).
    CHECK(max_diff(G::adjoint(x * y), G::adjoint(x) * G::adjoint(y)) <=
          tol<T>(32) * scale * (L(1) + max_abs(G::adjoint(y))));
  }
}

template <class Ops, class T>
void check_plus_minus(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  for (const auto& tau : sample_tangents<Ops, T>(g, 60)) {
    const VL<Ops> v = coords<Ops, T>(tau);
    if (angle<Ops>(v) > test::pi_l - L(1e-3)) continue;  // minus is ill-conditioned at pi
    const auto x = Ops::template random<T>(g);
    const auto y = Ops::template random<T>(g);
    const L s = (L(1) + v.norm()) * (L(1) + max_abs(G::adjoint(x)));
    CHECK((coords<Ops, T>(G::minus(G::plus(x, tau), x)) - v).norm() <= tol<T>(64) * s);
    CHECK((coords<Ops, T>(Ops::lminus(Ops::lplus(x, tau), x)) - v).norm() <= tol<T>(64) * s);
    CHECK(distance<Ops, T>(G::plus(y, G::minus(x, y)), x) <=
          tol<T>(64) * s * (L(1) + max_abs(G::adjoint(y))));
    CHECK(distance<Ops, T>(Ops::lplus(y, Ops::lminus(x, y)), x) <=
          tol<T>(64) * s * (L(1) + max_abs(G::adjoint(y))));
    // between(a, b) = a^-1 b, and minus(b, a) = log(between(a, b)), exactly as computed
    // where arithmetic is IEEE (under -ffast-math two call sites may compile differently).
    if constexpr (test::ieee) {
      CHECK(Ops::between(x, y) == x.inverse() * y);
      CHECK(G::minus(y, x) == G::log(Ops::between(x, y)));
    }
    CHECK(distance<Ops, T>(Ops::between(x, y), x.inverse() * y) <= tol<T>(16) * s);
    CHECK((coords<Ops, T>(G::minus(y, x)) - coords<Ops, T>(G::log(Ops::between(x, y)))).norm() <=
          tol<T>(16) * s);
  }
}

template <class Ops, class T>
void check_interpolation_and_mean(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  for (int i = 0; i < 30; ++i) {
    const auto a = Ops::template random<T>(g);
    // b at a generic distance from a (rotation angle below 3), so the geodesic is unique.
    const auto taus = sample_tangents<Ops, T>(g, 2);
    const auto b = G::plus(a, taus[std::size_t(1 + i % 2)]);
    const L s = (L(1) + coords<Ops, T>(taus[1]).norm()) * (L(1) + max_abs(G::adjoint(a)));
    CHECK(distance<Ops, T>(hamilton::interpolate(a, b, T(0)), a) <= tol<T>(16) * s);
    CHECK(distance<Ops, T>(hamilton::interpolate(a, b, T(1)), b) <= tol<T>(64) * s);
    // The mean of two is the geodesic's midpoint.
    const std::array<Elem<Ops, T>, 2> ab{a, b};
    const auto mid = hamilton::interpolate(a, b, T(0.5));
    CHECK(distance<Ops, T>(Ops::average(std::span<const Elem<Ops, T>>(ab)), mid) <=
          tol<T>(256) * s);
    // Weights: 3:1 gives the point a quarter of the way from a.
    const std::array<T, 2> w{T(3), T(1)};
    CHECK(distance<Ops, T>(Ops::average(std::span<const Elem<Ops, T>>(ab), std::span<const T>(w)),
                           hamilton::interpolate(a, b, T(0.25))) <= tol<T>(256) * s);
  }
}

// Every Jacobian against long-double central differences of its own operation.
template <class Ops, class T>
void check_jacobians(std::uint64_t salt) {
  using G = Grp<Ops>;
  using GL = typename Ops::G;
  constexpr int N = dof<Ops>;
  using V = VL<Ops>;
  auto g = test::rng(salt);
  const auto rperturb = [](const Elem<Ops, L>& x, const V& d) {
    return GL::plus(x, tangent<Ops, L>(d));
  };
  const auto rdiff = [](const Elem<Ops, L>& a, const Elem<Ops, L>& b) {
    return coords<Ops, L>(GL::minus(a, b));
  };
  for (const auto& tau : sample_tangents<Ops, T>(g, 45)) {
    const V v = coords<Ops, T>(tau);
    const L theta = angle<Ops>(v);
    INFO(Ops::name << " tau = " << v.transpose() << ", angle " << double(theta));
    const auto x = Ops::template random<T>(g);
    const auto xl = to_l<Ops, T>(x);
    const auto taul = to_l<Ops, T>(tau);
    const L h0 = step_at(theta);

    // Exp and Log: the right and left Jacobians and their inverses.
    {
      const auto e = GL::exp(taul);
      const ML<Ops> jr = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(GL::exp(tangent<Ops, L>(coords<Ops, L>(taul) + d)), e); },
          h0);
      CHECK(max_diff(G::right_jacobian(tau), jr) <= jac_tol<T>(max_abs(jr), h0));
      const ML<Ops> jl = numeric_jacobian<N, N>(
          [&](const V& d) {
            return coords<Ops, L>(
                Ops::lminus(GL::exp(tangent<Ops, L>(coords<Ops, L>(taul) + d)), e));
          },
          h0);
      CHECK(max_diff(G::left_jacobian(tau), jl) <= jac_tol<T>(max_abs(jl), h0));
      const ML<Ops> jri = numeric_jacobian<N, N>(
          [&](const V& d) {
            return V(coords<Ops, L>(GL::log(rperturb(e, d))) - coords<Ops, L>(taul));
          },
          h0);
      CHECK(max_diff(G::right_jacobian_inverse(tau), jri) <= jac_tol<T>(max_abs(jri), h0));
      const ML<Ops> jli = numeric_jacobian<N, N>(
          [&](const V& d) {
            return V(coords<Ops, L>(GL::log(Ops::lplus(e, tangent<Ops, L>(d)))) -
                     coords<Ops, L>(taul));
          },
          h0);
      CHECK(max_diff(G::left_jacobian_inverse(tau), jli) <= jac_tol<T>(max_abs(jli), h0));
    }
    // plus and lplus, with respect to the element and the tangent.
    {
      const auto pj = Ops::plus_jacobians(x, tau);
      const auto y = GL::plus(xl, taul);
      const ML<Ops> jx = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(GL::plus(rperturb(xl, d), taul), y); }, h0);
      const ML<Ops> jt = numeric_jacobian<N, N>(
          [&](const V& d) {
            return rdiff(GL::plus(xl, tangent<Ops, L>(coords<Ops, L>(taul) + d)), y);
          },
          h0);
      CHECK(max_diff(pj.x, jx) <= jac_tol<T>(max_abs(jx), h0));
      CHECK(max_diff(pj.tau, jt) <= jac_tol<T>(max_abs(jt), h0));
      const auto lj = Ops::lplus_jacobians(x, tau);
      const auto yl = Ops::lplus(xl, taul);
      const ML<Ops> lx = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(Ops::lplus(rperturb(xl, d), taul), yl); }, h0);
      const ML<Ops> lt = numeric_jacobian<N, N>(
          [&](const V& d) {
            return rdiff(Ops::lplus(xl, tangent<Ops, L>(coords<Ops, L>(taul) + d)), yl);
          },
          h0);
      CHECK(max_diff(lj.x, lx) <= jac_tol<T>(max_abs(lx), h0));
      CHECK(max_diff(lj.tau, lt) <= jac_tol<T>(max_abs(lt), h0));
    }
    // minus and lminus at b = x Exp(-tau) (so minus(x, b) = tau) and b' = Exp(-tau) x.
    {
      const auto b = G::plus(x, -tau);
      const auto bl = to_l<Ops, T>(b);
      const V m0 = coords<Ops, L>(GL::minus(xl, bl));
      const L h = step_at(angle<Ops>(m0));
      const auto mj = Ops::minus_jacobians(x, b);
      const ML<Ops> ja = numeric_jacobian<N, N>(
          [&](const V& d) { return V(coords<Ops, L>(GL::minus(rperturb(xl, d), bl)) - m0); }, h);
      const ML<Ops> jb = numeric_jacobian<N, N>(
          [&](const V& d) { return V(coords<Ops, L>(GL::minus(xl, rperturb(bl, d))) - m0); }, h);
      CHECK(max_diff(mj.a, ja) <= jac_tol<T>(max_abs(ja), h));
      CHECK(max_diff(mj.b, jb) <= jac_tol<T>(max_abs(jb), h));
      const auto c = Ops::lplus(x, -tau);
      const auto cl = to_l<Ops, T>(c);
      const V l0 = coords<Ops, L>(Ops::lminus(xl, cl));
      const L hl = step_at(angle<Ops>(l0));
      const auto lj = Ops::lminus_jacobians(x, c);
      const ML<Ops> la = numeric_jacobian<N, N>(
          [&](const V& d) { return V(coords<Ops, L>(Ops::lminus(rperturb(xl, d), cl)) - l0); }, hl);
      const ML<Ops> lb = numeric_jacobian<N, N>(
          [&](const V& d) { return V(coords<Ops, L>(Ops::lminus(xl, rperturb(cl, d))) - l0); }, hl);
      CHECK(max_diff(lj.a, la) <= jac_tol<T>(max_abs(la), hl));
      CHECK(max_diff(lj.b, lb) <= jac_tol<T>(max_abs(lb), hl));
    }
    // compose, between, inverse and act (no Log branch: the generic step).
    {
      const L h = L(2e-4);
      const auto y = Ops::template random<T>(g);
      const auto yl = to_l<Ops, T>(y);
      const auto cj = Ops::compose_jacobians(x, y);
      const auto xy = xl * yl;
      const ML<Ops> ca =
          numeric_jacobian<N, N>([&](const V& d) { return rdiff(rperturb(xl, d) * yl, xy); }, h);
      const ML<Ops> cb =
          numeric_jacobian<N, N>([&](const V& d) { return rdiff(xl * rperturb(yl, d), xy); }, h);
      CHECK(max_diff(cj.a, ca) <= jac_tol<T>(max_abs(ca), h));
      CHECK(max_diff(cj.b, cb) <= jac_tol<T>(max_abs(cb), h));
      const auto bj = Ops::between_jacobians(x, y);
      const auto bt = Ops::between(xl, yl);
      const ML<Ops> ba = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(Ops::between(rperturb(xl, d), yl), bt); }, h);
      const ML<Ops> bb = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(Ops::between(xl, rperturb(yl, d)), bt); }, h);
      CHECK(max_diff(bj.a, ba) <= jac_tol<T>(max_abs(ba), h));
      CHECK(max_diff(bj.b, bb) <= jac_tol<T>(max_abs(bb), h));
      const auto xi = xl.inverse();
      const ML<Ops> ji = numeric_jacobian<N, N>(
          [&](const V& d) { return rdiff(rperturb(xl, d).inverse(), xi); }, h);
      CHECK(max_diff(Ops::inverse_jacobian(x), ji) <= jac_tol<T>(max_abs(ji), h));

      using P = typename Ops::template Point<T>;
      using PL = typename Ops::template Point<L>;
      constexpr int D = int(decltype(P{}.to_eigen())::RowsAtCompileTime);
      using PV = Eigen::Matrix<L, D, 1>;
      std::normal_distribution<double> normal(0, 1);
      PV pv;
      for (int k = 0; k < D; ++k) pv[k] = L(normal(g));
      const P p = P::from_eigen(pv.template cast<T>().eval());
      const PL pl = PL::from_eigen(p.to_eigen().template cast<L>().eval());
      const PV q0 = (xl * pl).to_eigen();
      const auto aj = Ops::act_jacobians(x, p);
      const Eigen::Matrix<L, D, N> ax = numeric_jacobian<D, N>(
          [&](const V& d) { return PV((rperturb(xl, d) * pl).to_eigen() - q0); }, h);
      const Eigen::Matrix<L, D, D> ap = numeric_jacobian<D, D>(
          [&](const PV& d) { return PV((xl * PL::from_eigen(pl.to_eigen() + d)).to_eigen() - q0); },
          h);
      CHECK(max_diff(aj.x, ax) <= jac_tol<T>(max_abs(ax), h));
      CHECK(max_diff(aj.p, ap) <= jac_tol<T>(max_abs(ap), h));
    }
  }
}

}  // namespace lie_test

// The adapter the suite calls: the group's descriptor, its point type, and its free
// functions by their namespace (ADL cannot find them: the elements of so3 and se3 live in
// namespace hamilton).
#define HAMILTON_LIE_GROUP_OPS(NS, POINT, ROT_BEGIN, ROT_SIZE)                                \
  struct NS##_lie_ops {                                                                       \
    using G = hamilton::NS::Group;                                                            \
    template <class T>                                                                        \
    using Point = POINT<T>;                                                                   \
    static constexpr int rot_begin = ROT_BEGIN;                                               \
    static constexpr int rot_size = ROT_SIZE;                                                 \
    static constexpr const char* name = #NS;                                                  \
    template <class T, class R>                                                               \
    static auto random(R& g) {                                                                \
      return hamilton::NS::random<T>(g);                                                      \
    }                                                                                         \
    static auto lplus(const auto& x, const auto& t) { return hamilton::NS::lplus(x, t); }     \
    static auto lminus(const auto& a, const auto& b) { return hamilton::NS::lminus(a, b); }   \
    static auto between(const auto& a, const auto& b) { return hamilton::NS::between(a, b); } \
    static auto plus_jacobians(const auto& x, const auto& t) {                                \
      return hamilton::NS::plus_jacobians(x, t);                                              \
    }                                                                                         \
    static auto minus_jacobians(const auto& a, const auto& b) {                               \
      return hamilton::NS::minus_jacobians(a, b);                                             \
    }                                                                                         \
    static auto lplus_jacobians(const auto& x, const auto& t) {                               \
      return hamilton::NS::lplus_jacobians(x, t);                                             \
    }                                                                                         \
    static auto lminus_jacobians(const auto& a, const auto& b) {                              \
      return hamilton::NS::lminus_jacobians(a, b);                                            \
    }                                                                                         \
    static auto between_jacobians(const auto& a, const auto& b) {                             \
      return hamilton::NS::between_jacobians(a, b);                                           \
    }                                                                                         \
    static auto compose_jacobians(const auto& a, const auto& b) {                             \
      return hamilton::NS::compose_jacobians(a, b);                                           \
    }                                                                                         \
    static auto inverse_jacobian(const auto& x) { return hamilton::NS::inverse_jacobian(x); } \
    static auto act_jacobians(const auto& x, const auto& p) {                                 \
      return hamilton::NS::act_jacobians(x, p);                                               \
    }                                                                                         \
    template <class E, class... W>                                                            \
    static auto average(std::span<const E> xs, W... w) {                                      \
      return hamilton::NS::average(xs, w...);                                                 \
    }                                                                                         \
  };

// The suite for one group: five test cases, each in float, double and long double.
#define HAMILTON_LIE_GROUP_PROPERTIES(NS, POINT, ROT_BEGIN, ROT_SIZE)                           \
  namespace {                                                                                   \
  HAMILTON_LIE_GROUP_OPS(NS, POINT, ROT_BEGIN, ROT_SIZE)                                        \
  }                                                                                             \
  TEMPLATE_TEST_CASE(#NS                                                                        \
                     " properties: Exp against the matrix exponential, exp and log, hat "       \
                     "and vee",                                                                 \
                     "[" #NS "][lie]", float, double, long double) {                            \
    lie_test::check_exp_log<NS##_lie_ops, TestType>(101);                                       \
  }                                                                                             \
  TEMPLATE_TEST_CASE(#NS " properties: the adjoint", "[" #NS "][lie]", float, double,           \
                     long double) {                                                             \
    lie_test::check_adjoint<NS##_lie_ops, TestType>(102);                                       \
  }                                                                                             \
  TEMPLATE_TEST_CASE(#NS " properties: plus and minus, left and right, and between",            \
                     "[" #NS "][lie]", float, double, long double) {                            \
    lie_test::check_plus_minus<NS##_lie_ops, TestType>(103);                                    \
  }                                                                                             \
  TEMPLATE_TEST_CASE(#NS " properties: interpolation's ends and the mean of two",               \
                     "[" #NS "][lie]", float, double, long double) {                            \
    lie_test::check_interpolation_and_mean<NS##_lie_ops, TestType>(104);                        \
  }                                                                                             \
  TEMPLATE_TEST_CASE(#NS " properties: every Jacobian against long-double central differences", \
                     "[" #NS "][lie]", float, double, long double) {                            \
    lie_test::check_jacobians<NS##_lie_ops, TestType>(105);                                     \
  }

#endif  // HAMILTON_TESTS_LIE_GROUP_PROPERTIES_HPP
