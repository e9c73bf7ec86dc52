// hamilton/sim3.hpp and similarity.hpp: Exp against a long-double matrix exponential of
// the 4x4 hat matrix, the left Jacobian against the long-double matrix function
// phi1(ad tau) (from the exponential of a 14x14 block matrix), every Jacobian against
// long-double central differences of its operation, the adjoint identity, values from
// Sophus' formulas, and the degenerate input (rows B122-B129 of docs/degenerate-input.md).
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <hamilton/sim3.hpp>

#include "support.hpp"

using hamilton::Matrix;
using hamilton::Matrix3;
using hamilton::Matrix4;
using hamilton::Similarity;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using hamilton::sim3::Jacobian;
using hamilton::sim3::Tangent;
namespace sim3 = hamilton::sim3;

namespace {
using L = long double;
using M4L = Eigen::Matrix<L, 4, 4>;
using M7L = Eigen::Matrix<L, 7, 7>;
using M14L = Eigen::Matrix<L, 14, 14>;
constexpr double pi = 3.14159265358979323846;

// Tangents over every region of the coefficient functions: |omega| small (series), generic
// and within 1e-8 of pi; sigma 0, tiny (1e-9), near the series boundary, and large (+-3,
// +-8); upsilon up to length 3.
template <class T>
std::vector<Tangent<T>> sample_tangents(std::mt19937_64& g) {
  std::vector<Tangent<T>> out;
  std::uniform_real_distribution<double> u(0, 1);
  const double sigmas[] = {0, 1e-9, -1e-9, 0.3, -0.45, 0.9, -1.1, 3, -3, 8, -8};
  for (int i = 0; i < 132; ++i) {
    double theta;
    if (i % 3 == 0) {
      theta = std::pow(10.0, -9 + 9 * u(g));
    } else if (i % 3 == 1) {
      theta = 0.25 + (pi - 1e-3 - 0.25) * u(g);
    } else {
      theta = pi - 1e-8 * u(g);
    }
    const double sigma = sigmas[i % 11] * (i % 2 == 0 ? 1 : 0.5 + u(g));
    out.push_back({test::random_unit_vector<Vector3<T>>(g) * T(3 * u(g)),
                   test::random_unit_vector<Vector3<T>>(g) * T(theta), T(sigma)});
  }
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{}, T(0)});
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{}, T(2)});
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{0, 0, T(pi)}, T(0)});
  return out;
}

template <class T>
L eps() {
  return L(std::numeric_limits<T>::epsilon());
}

template <int N>
Eigen::Matrix<L, N, N> ref_expm(Eigen::Matrix<L, N, N> a) {
  int s = 0;
  while (a.cwiseAbs().rowwise().sum().maxCoeff() > 0.25L) {
    a /= 2;
    ++s;
  }
  Eigen::Matrix<L, N, N> e = Eigen::Matrix<L, N, N>::Identity(), term = e;
  for (int k = 1; k < 30; ++k) {
    term = (term * a / L(k)).eval();
    e += term;
  }
  for (int i = 0; i < s; ++i) e = (e * e).eval();
  return e;
}

template <class T>
M4L hat_l(const Tangent<T>& t) {
  M4L a = M4L::Zero();
  const L x = L(t.angular[0]), y = L(t.angular[1]), z = L(t.angular[2]), s = L(t.scale);
  a << s, -z, y, L(t.linear[0]), z, s, -x, L(t.linear[1]), -y, x, s, L(t.linear[2]), 0, 0, 0, 0;
  return a;
}

// ad tau in long double: [[[w]x + s I, [u]x, -u], [0, [w]x, 0], [0, 0, 0]] (the Lie bracket
// [hat(a), hat(b)] = hat(ad_a b), checked below against the matrix commutator).
template <class T>
M7L ad_l(const Tangent<T>& t) {
  M7L a = M7L::Zero();
  const auto skew = [](L x, L y, L z) {
    Eigen::Matrix<L, 3, 3> m;
    m << 0, -z, y, z, 0, -x, -y, x, 0;
    return m;
  };
  const auto w = skew(L(t.angular[0]), L(t.angular[1]), L(t.angular[2]));
  a.block<3, 3>(0, 0) = w + L(t.scale) * Eigen::Matrix<L, 3, 3>::Identity();
  a.block<3, 3>(0, 3) = skew(L(t.linear[0]), L(t.linear[1]), L(t.linear[2]));
  for (int i = 0; i < 3; ++i) a(i, 6) = -L(t.linear[std::size_t(i)]);
  a.block<3, 3>(3, 3) = w;
  return a;
}

// phi1(A) = top-right block of exp([[A, I], [0, 0]]).
M7L ref_phi1(const M7L& a) {
  M14L b = M14L::Zero();
  b.block<7, 7>(0, 0) = a;
  b.block<7, 7>(0, 7) = M7L::Identity();
  return ref_expm<14>(b).block<7, 7>(0, 7);
}

template <class T>
M7L to_l(const Jacobian<T>& m) {
  M7L r;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) r(i, j) = L(m(std::size_t(i), std::size_t(j)));
  }
  return r;
}

template <class T>
Tangent<L> to_l(const Tangent<T>& t) {
  return t.template cast<L>();
}

Tangent<L> unit(int i, L h) {
  L v[7] = {};
  v[i] = h;
  return {Vector3<L>{v[0], v[1], v[2]}, Vector3<L>{v[3], v[4], v[5]}, v[6]};
}

template <class R>
Eigen::Matrix<L, Eigen::Dynamic, 1> as_vec(const R& r) {
  if constexpr (std::is_same_v<R, Tangent<L>>) {
    Eigen::Matrix<L, Eigen::Dynamic, 1> v(7);
    for (int i = 0; i < 7; ++i) v[i] = r[std::size_t(i)];
    return v;
  } else {
    Eigen::Matrix<L, Eigen::Dynamic, 1> v(3);
    for (int i = 0; i < 3; ++i) v[i] = r[std::size_t(i)];
    return v;
  }
}

// Central differences in long double of an operation of a perturbation d (7 components):
// the output difference as a tangent (Log(y0^-1 y) for an element output, y - y0 otherwise).
// Fourth order (h and 2h), h = 1e-4: truncation ~1e-16 h^4 scale, rounding ~1e-19 / 1e-4.
// Log is discontinuous where the rotation angle crosses pi: operations through Log are
// differenced with h below a quarter of the distance of the angle to pi.
template <class F>
Eigen::Matrix<L, Eigen::Dynamic, Eigen::Dynamic> central(F f, int inputs, L h = 1e-4L) {
  Eigen::Matrix<L, Eigen::Dynamic, Eigen::Dynamic> j;
  for (int i = 0; i < inputs; ++i) {
    const Eigen::Matrix<L, Eigen::Dynamic, 1> d1 = f(i, h) - f(i, -h);
    const Eigen::Matrix<L, Eigen::Dynamic, 1> d2 = f(i, 2 * h) - f(i, -2 * h);
    const Eigen::Matrix<L, Eigen::Dynamic, 1> c = (L(8) * d1 - d2) / (L(12) * h);
    if (i == 0) j.resize(c.size(), inputs);
    j.col(i) = c;
  }
  return j;
}

template <class T>
void check_matrix(const M7L& got, const M7L& want, L tol) {
  const L scale = std::max(L(1), want.cwiseAbs().maxCoeff());
  const L err = (got - want).cwiseAbs().maxCoeff() / scale;
  INFO("error " << double(err) << " tolerance " << double(tol));
  CHECK(err <= tol);
}

}  // namespace

TEMPLATE_TEST_CASE("Sim(3) Exp matches the long-double matrix exponential of hat; Log inverts it",
                   "[sim3]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(131);
  L worst = 0, worst_log = 0;
  for (const Tangent<T>& tau : sample_tangents<T>(g)) {
    const M4L want = ref_expm<4>(hat_l(tau));
    const Matrix4<T> m = sim3::exp(tau).to_matrix();
    L err = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        err = std::max(err, std::abs(L(m(std::size_t(i), std::size_t(j))) - want(i, j)));
      }
    }
    // Relative to the largest entry of the matrix (s R and t).
    const L scale = std::max(L(1), want.cwiseAbs().maxCoeff());
    worst = std::max(worst, err / scale);
    // Log: back to tau (away from the half turn, where Log picks the shorter rotation).
    if (tau.angular.norm() < T(3)) {
      const Tangent<T> back = sim3::log(sim3::exp(tau));
      L e2 = 0;
      for (std::size_t i = 0; i < 7; ++i) e2 = std::max(e2, std::abs(L(back[i]) - L(tau[i])));
      worst_log = std::max(worst_log, e2 / std::max(L(1), L(std::sqrt(tau.squared_norm()))));
    }
  }
  INFO("Exp worst " << double(worst / eps<T>()) << " eps; Log worst "
                    << double(worst_log / eps<T>()) << " eps");
  // float, double: 8 eps (measured 3.8, 4.2). long double: the reference itself (up to 7
  // squarings in long double) is only good to ~100 eps_L; measured 77, bound 256.
  CHECK(worst <= (sizeof(T) > 8 ? 256 : 8) * eps<T>());
  CHECK(worst_log <= 8 * eps<T>());
}

TEMPLATE_TEST_CASE("Sim(3) Jl and Jr match phi1(+-ad tau) in long double; the inverses invert",
                   "[sim3]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(132);
  L wl = 0, wr = 0, wil = 0, wir = 0;
  for (const Tangent<T>& tau : sample_tangents<T>(g)) {
    const M7L ad = ad_l(tau);
    const M7L jl = ref_phi1(ad), jr = ref_phi1(-ad);
    const L sl = std::max(L(1), jl.cwiseAbs().maxCoeff());
    const L sr = std::max(L(1), jr.cwiseAbs().maxCoeff());
    wl = std::max(wl, (to_l(sim3::left_jacobian(tau)) - jl).cwiseAbs().maxCoeff() / sl);
    wr = std::max(wr, (to_l(sim3::right_jacobian(tau)) - jr).cwiseAbs().maxCoeff() / sr);
    const M7L jli = jl.inverse(), jri = jr.inverse();
    wil = std::max(wil, (to_l(sim3::left_jacobian_inverse(tau)) - jli).cwiseAbs().maxCoeff() /
                            std::max(L(1), jli.cwiseAbs().maxCoeff()));
    wir = std::max(wir, (to_l(sim3::right_jacobian_inverse(tau)) - jri).cwiseAbs().maxCoeff() /
                            std::max(L(1), jri.cwiseAbs().maxCoeff()));
  }
  INFO("Jl " << double(wl / eps<T>()) << " Jr " << double(wr / eps<T>()) << " Jl^-1 "
             << double(wil / eps<T>()) << " Jr^-1 " << double(wir / eps<T>()) << " eps");
  // float, double: 8 eps (measured at most 4.7). long double: bounded by the reference's
  // own error (the 14x14 exponential with up to 8 squarings): measured 136, bound 400.
  const L k = sizeof(T) > 8 ? 400 : 8;
  CHECK(wl <= k * eps<T>());
  CHECK(wr <= k * eps<T>());
  CHECK(wil <= k * eps<T>());
  CHECK(wir <= k * eps<T>());
}

TEST_CASE("Sim(3) hat, vee, the Lie bracket and the adjoint identity", "[sim3]") {
  auto g = test::rng(133);
  for (const Tangent<double>& a : sample_tangents<double>(g)) {
    CHECK(sim3::vee(sim3::hat(a)) == a);
    const Tangent<double> b{Vector3<double>{0.3, -1, 2}, Vector3<double>{-0.2, 0.1, 0.7}, -0.4};
    // [hat a, hat b] == hat(ad_a b).
    const M4L ha = hat_l(a), hb = hat_l(b);
    const M4L br = ha * hb - hb * ha;
    const Eigen::Matrix<L, 7, 1> adb = ad_l(a) * to_l(b).to_eigen();
    const M4L want = hat_l(Tangent<L>::from_eigen(adb));
    CHECK((br - want).cwiseAbs().maxCoeff() <= 1e-15L * (1 + ha.cwiseAbs().maxCoeff()));
    // x Exp(b) x^-1 == Exp(Ad(x) b), in long double.
    const Similarity<L> x = sim3::exp(to_l(a));
    const M4L lhs = (x * sim3::exp(to_l(b)) * x.inverse()).to_matrix().to_eigen();
    const M4L rhs = sim3::exp(sim3::adjoint(x) * to_l(b)).to_matrix().to_eigen();
    CHECK((lhs - rhs).cwiseAbs().maxCoeff() <= 1e-14L * (1 + lhs.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("every Sim(3) Jacobian matches long-double central differences", "[sim3]") {
  auto g = test::rng(134);
  using S = Similarity<L>;
  const L tol = 1e-9L;
  int which = 0;
  // 1e-9: the truncation (h^4) and rounding (eps_L / h) of the differences at h = 1e-4,
  // measured below 3e-10; the differences with a smaller h through Log near pi add
  // 400 eps_L / h of rounding (measured 6.6e-9 at h = 2.5e-9, bound 1.7e-8).
  const auto check = [&](const Eigen::Matrix<L, Eigen::Dynamic, Eigen::Dynamic>& got,
                         const Eigen::Matrix<L, Eigen::Dynamic, Eigen::Dynamic>& want,
                         L h = 1e-4L) {
    const L t = tol + 400 * std::numeric_limits<L>::epsilon() / h;
    const L scale = std::max(L(1), want.cwiseAbs().maxCoeff());
    const L err = (got - want).cwiseAbs().maxCoeff() / scale;
    ++which;
    INFO("check " << (which - 1) % 19 << " sample " << (which - 1) / 19 << " error "
                  << double(err));
    CHECK(err <= t);
  };
  const auto dyn = [](const auto& m) {
    Eigen::Matrix<L, Eigen::Dynamic, Eigen::Dynamic> r(m.to_eigen());
    return r;
  };
  const std::vector<Tangent<double>> taus = sample_tangents<double>(g);
  for (std::size_t n = 0; n < taus.size(); n += 5) {
    const Tangent<L> tau = to_l(taus[n]);
    const L hl = std::min(1e-4L, (L(pi) - tau.angular.norm()) / 4);
    const S a = sim3::random<L>(g), b = sim3::random<L>(g);
    const Vector3<L> p{L(0.4), L(-1.2), L(2)};
    const auto elem = [](const S& y0, const S& y) { return as_vec(sim3::log(y0.inverse() * y)); };
    // Exp: Jr and Jl.
    check(
        dyn(sim3::right_jacobian(tau)),
        central([&](int i, L h) { return elem(sim3::exp(tau), sim3::exp(tau + unit(i, h))); }, 7));
    check(dyn(sim3::left_jacobian(tau)),
          central(
              [&](int i, L h) {
                return as_vec(sim3::log(sim3::exp(tau + unit(i, h)) * sim3::exp(tau).inverse()));
              },
              7));
    // Log: the inverses.
    check(dyn(sim3::right_jacobian_inverse(tau)),
          central(
              [&](int i, L h) { return as_vec(sim3::log(sim3::exp(tau) * sim3::exp(unit(i, h)))); },
              7, hl),
          hl);
    check(dyn(sim3::left_jacobian_inverse(tau)),
          central(
              [&](int i, L h) { return as_vec(sim3::log(sim3::exp(unit(i, h)) * sim3::exp(tau))); },
              7, hl),
          hl);
    const S x = a;
    const auto pj = sim3::plus_jacobians(x, tau);
    check(dyn(pj.x), central(
                         [&](int i, L h) {
                           return elem(sim3::plus(x, tau),
                                       sim3::plus(sim3::plus(x, unit(i, h)), tau));
                         },
                         7));
    check(dyn(pj.tau),
          central(
              [&](int i, L h) { return elem(sim3::plus(x, tau), sim3::plus(x, tau + unit(i, h))); },
              7));
    const S c = sim3::plus(b, tau);  // minus(c, b) == tau
    const auto mj = sim3::minus_jacobians(c, b);
    check(dyn(mj.a),
          central([&](int i, L h) { return as_vec(sim3::minus(sim3::plus(c, unit(i, h)), b)); }, 7,
                  hl),
          hl);
    check(dyn(mj.b),
          central([&](int i, L h) { return as_vec(sim3::minus(c, sim3::plus(b, unit(i, h)))); }, 7,
                  hl),
          hl);
    const auto lpj = sim3::lplus_jacobians(x, tau);
    check(dyn(lpj.x), central(
                          [&](int i, L h) {
                            return elem(sim3::lplus(x, tau),
                                        sim3::lplus(sim3::plus(x, unit(i, h)), tau));
                          },
                          7));
    check(dyn(lpj.tau),
          central([&](int i,
                      L h) { return elem(sim3::lplus(x, tau), sim3::lplus(x, tau + unit(i, h))); },
                  7));
    const S d = sim3::lplus(b, tau);  // lminus(d, b) == tau
    const auto lmj = sim3::lminus_jacobians(d, b);
    check(dyn(lmj.a),
          central([&](int i, L h) { return as_vec(sim3::lminus(sim3::plus(d, unit(i, h)), b)); }, 7,
                  hl),
          hl);
    check(dyn(lmj.b),
          central([&](int i, L h) { return as_vec(sim3::lminus(d, sim3::plus(b, unit(i, h)))); }, 7,
                  hl),
          hl);
    const auto bj = sim3::between_jacobians(a, b);
    check(dyn(bj.a), central(
                         [&](int i, L h) {
                           return elem(sim3::between(a, b),
                                       sim3::between(sim3::plus(a, unit(i, h)), b));
                         },
                         7));
    check(dyn(bj.b), central(
                         [&](int i, L h) {
                           return elem(sim3::between(a, b),
                                       sim3::between(a, sim3::plus(b, unit(i, h))));
                         },
                         7));
    const auto cj = sim3::compose_jacobians(a, b);
    check(dyn(cj.a),
          central([&](int i, L h) { return elem(a * b, sim3::plus(a, unit(i, h)) * b); }, 7));
    check(dyn(cj.b),
          central([&](int i, L h) { return elem(a * b, a * sim3::plus(b, unit(i, h))); }, 7));
    check(
        dyn(sim3::inverse_jacobian(a)),
        central([&](int i, L h) { return elem(a.inverse(), sim3::plus(a, unit(i, h)).inverse()); },
                7));
    const auto aj = sim3::act_jacobians(a, p);
    check(dyn(aj.x), central([&](int i, L h) { return as_vec(sim3::plus(a, unit(i, h)) * p); }, 7));
    check(dyn(aj.p), central(
                         [&](int i, L h) {
                           L v[3] = {};
                           v[i] = h;
                           return as_vec(a * (p + Vector3<L>{v[0], v[1], v[2]}));
                         },
                         3));
  }
}

// Sophus' test tangent (20, -1, 0, -1, 1, 0, -0.1) (test/core/test_sim3.cpp): Exp by
// Sophus' formulas (calcW in sim_details.hpp: W = A Omega + B Omega^2 + C I with its
// closed-form A, B, C; RxSO3 exp), evaluated in long double by a separate program written
// from those formulas, the digits transcribed here. Its element
// RxSO3::exp(0.2, 0.5, -1.0, 1.1) with translation (10, 0, 0): sim3::log's rotation and
// sigma are Sophus' own inputs, and Log(Exp(tau)) returns tau.
TEMPLATE_TEST_CASE("Sim(3) agrees with Sophus' formulas at Sophus' test values", "[sim3]", float,
                   double, long double) {
  using T = TestType;
  const Tangent<T> tau{Vector3<T>{20, -1, 0}, Vector3<T>{-1, 1, 0}, T(-0.1L)};
  const Similarity<T> x = sim3::exp(tau);
  const L want_t[3] = {16.3720436536468751648L, -3.61209855880161447494L, -7.52151768901808934643L};
  for (std::size_t i = 0; i < 3; ++i) {
    // The digits were computed in x87 long double: below its eps (binary128 long double,
    // aarch64) the reference is the limit.
    CHECK(std::abs(L(x.translation()[i]) - want_t[i]) <= 8 * std::max(eps<T>(), 0x1p-63L) * 20);
  }
  CHECK(std::abs(L(x.scale()) - std::exp(-0.1L)) <= 2 * eps<T>());
  const Similarity<T> y{
      sim3::exp(Tangent<T>{Vector3<T>{}, Vector3<T>{T(0.2L), T(0.5L), T(-1)}, T(0)}).rotation(),
      Vector3<T>{10, 0, 0}, T(std::exp(1.1L))};
  const Tangent<T> l = sim3::log(y);
  CHECK(std::abs(L(l.angular[0]) - 0.2L) <= 4 * eps<T>());
  CHECK(std::abs(L(l.angular[2]) + 1.0L) <= 4 * eps<T>());
  CHECK(std::abs(L(l.scale) - 1.1L) <= 4 * eps<T>());
}

TEMPLATE_TEST_CASE("B122: Exp(0) is the identity and the Jacobians at 0 are the identity exactly",
                   "[bad_input][B122]", float, double, long double) {
  using T = TestType;
  CHECK(sim3::exp(Tangent<T>{}) == Similarity<T>::identity());
  CHECK(sim3::left_jacobian(Tangent<T>{}) == Jacobian<T>::identity());
  CHECK(sim3::right_jacobian(Tangent<T>{}) == Jacobian<T>::identity());
  CHECK(sim3::left_jacobian_inverse(Tangent<T>{}) == Jacobian<T>::identity());
  CHECK(sim3::right_jacobian_inverse(Tangent<T>{}) == Jacobian<T>::identity());
  CHECK(sim3::log(Similarity<T>::identity()) == Tangent<T>{});
}

TEMPLATE_TEST_CASE("B123: Log of a half turn is finite, with |omega| = pi", "[bad_input][B123]",
                   float, double) {
  using T = TestType;
  const Similarity<T> x{UnitQuaternion<T>::from_wxyz(0, 0, 0, 1), Vector3<T>{1, 2, 3}, T(2)};
  const Tangent<T> l = sim3::log(x);
  for (std::size_t i = 0; i < 7; ++i) CHECK(std::isfinite(l[i]));
  CHECK(std::abs(l.angular.norm() - T(pi)) <= 4 * test::eps<T>);
  const Similarity<T> back = sim3::exp(l);
  CHECK((back.translation() - x.translation()).norm() <= 64 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B124: a zero scale: inverse scale +inf, Log sigma -inf", "[bad_input][B124]",
                   float, double) {
  using T = TestType;
  const Similarity<T> x{UnitQuaternion<T>{}, Vector3<T>{1, 0, 0}, T(0)};
  CHECK(x.inverse().scale() == std::numeric_limits<T>::infinity());
  CHECK(sim3::log(x).scale == -std::numeric_limits<T>::infinity());
  CHECK(x * Vector3<T>{5, 6, 7} == Vector3<T>{1, 0, 0});
}

TEMPLATE_TEST_CASE("B125: a negative scale: Log sigma NaN, act applies s R p + t",
                   "[bad_input][B125]", float, double) {
  using T = TestType;
  const Similarity<T> x{UnitQuaternion<T>{}, Vector3<T>{}, T(-2)};
  CHECK(std::isnan(sim3::log(x).scale));
  CHECK(x * Vector3<T>{1, 2, 3} == Vector3<T>{-2, -4, -6});
}

TEMPLATE_TEST_CASE("B126: a NaN tangent component gives a NaN Exp and NaN Jacobians",
                   "[bad_input][B126]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Tangent<T> a{Vector3<T>{1, 2, 3}, Vector3<T>{T(0.1), T(0.2), T(0.3)}, nan};
  CHECK(std::isnan(sim3::exp(a).scale()));
  CHECK(std::isnan(sim3::exp(a).translation()[0]));
  CHECK(std::isnan(sim3::left_jacobian(a)(0, 3)));
  const Tangent<T> b{Vector3<T>{1, 2, 3}, Vector3<T>{nan, T(0.2), T(0.3)}, T(0.5)};
  CHECK(std::isnan(sim3::left_jacobian(b)(0, 3)));
}

TEMPLATE_TEST_CASE("B127: sigma = +-inf: Exp scale +inf / 0; the Jacobians' coupling block NaN",
                   "[bad_input][B127]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const Tangent<T> a{Vector3<T>{1, 2, 3}, Vector3<T>{T(0.1), T(0.2), T(0.3)}, inf};
  CHECK(sim3::exp(a).scale() == inf);
  CHECK(sim3::exp(-a).scale() == T(0));
  CHECK(std::isnan(sim3::left_jacobian(a)(0, 3)));  // terminates: no halving of inf
}

TEMPLATE_TEST_CASE(
    "B128: a huge finite sigma overflows to inf in Exp and terminates in the Jacobians",
    "[bad_input][B128]", float, double) {
  using T = TestType;
  const T big = std::numeric_limits<T>::max() / 4;
  const Tangent<T> a{Vector3<T>{1, 0, 0}, Vector3<T>{}, big};
  CHECK(sim3::exp(a).scale() == std::numeric_limits<T>::infinity());
  const Jacobian<T> j = sim3::left_jacobian(a);
  CHECK(!std::isfinite(j(0, 0)));
}

TEST_CASE("B129: from_matrix of a zero 3x3 block gives scale 0 and a NaN rotation",
          "[bad_input][B129]") {
  Matrix4<double> m;
  m(3, 3) = 1;
  m(0, 3) = 4;
  const Similarity<double> x = Similarity<double>::from_matrix(m);
  CHECK(x.scale() == 0);
  CHECK(std::isnan(x.rotation().w()));
  CHECK(x.translation() == Vector3<double>{4, 0, 0});
}

TEST_CASE("Similarity: from_matrix/to_matrix, Eigen, casts, inverse and interpolate", "[sim3]") {
  auto g = test::rng(135);
  for (int i = 0; i < 50; ++i) {
    const Similarity<double> x = sim3::random<double>(g), y = sim3::random<double>(g);
    const Similarity<double> back = Similarity<double>::from_eigen(x.to_eigen());
    CHECK(std::abs(back.scale() - x.scale()) <= 4 * test::eps<double> * x.scale());
    const Vector3<double> p{0.5, -1, 2};
    CHECK((back * p - x * p).norm() <= 16 * test::eps<double> * (1 + (x * p).norm()));
    CHECK(((x * x.inverse()) * p - p).norm() <= 16 * test::eps<double> * (1 + x.scale()) * 4);
    CHECK(((x * y) * p - x * (y * p)).norm() <= 1e-13 * (1 + (x * (y * p)).norm()));
    const Similarity<float> xf(x);
    CHECK(std::abs(xf.scale() - float(x.scale())) == 0);
    CHECK(hamilton::interpolate(x, y, 0.0) == x * sim3::exp(Tangent<double>{}));
    const Similarity<double> e = hamilton::interpolate(x, y, 1.0);
    CHECK((e * p - y * p).norm() <= 1e-12 * (1 + (y * p).norm()));
  }
}

// The typed property suite of every group (tests/lie_group_properties.hpp).
#include "lie_group_properties.hpp"
HAMILTON_LIE_GROUP_PROPERTIES(sim3, hamilton::Vector3, 3, 3)

TEST_CASE("B158: Sim(3) Exp at a huge finite rotation angle and a large scale is finite",
          "[bad_input][B158]") {
  // W's coefficient A is formed with e (t^2 a) = e (1 - cos t), never t^2 e, which float
  // overflows here (fixed: the translation was NaN; found by fuzz_sim3).
  using T = float;
  const Tangent<T> tau{hamilton::Vector3<T>{0, 0, 0}, hamilton::Vector3<T>{T(5.76e17), 0, T(0.598)},
                       T(10)};
  const Similarity<T> x = sim3::exp(tau);
  CHECK(x.translation() == hamilton::Vector3<T>{0, 0, 0});
  CHECK(std::abs(x.scale() - std::exp(10.0f)) <= 4 * test::eps<T> * std::exp(10.0f));
  const Tangent<T> u{hamilton::Vector3<T>{1, 0, 0}, tau.angular, T(10)};
  const Similarity<T> y = sim3::exp(u);
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::isfinite(y.translation()[i]));
}
