// hamilton/so2.hpp: Exp against a long-double matrix exponential of hat, Log's branch, every
// Jacobian against long-double central differences (at 0, generic, within 1e-8 of pi), the
// tangent type, the Group type, random rotations, constant evaluation, and the degenerate
// input (rows of docs/degenerate-input.md).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <hamilton/so2.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix;
using hamilton::Matrix2;
using hamilton::Rotation2D;
using hamilton::Vector2;
namespace so2 = hamilton::so2;

namespace {
using L = long double;
using M2L = Eigen::Matrix<L, 2, 2>;
using TgL = so2::Tangent<L>;
using RL = Rotation2D<L>;

// Angles in the small range, generic (both signs) and within 1e-8 of pi.
std::vector<double> sample_angles(std::mt19937_64& g) {
  std::vector<double> out{0.0, 1.0, -2.5};
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 120; ++i) {
    double t =
        i % 3 == 0 ? std::pow(10.0, -9 + 8.4 * u(g)) : (i % 3 == 1 ? pi * u(g) : pi - 1e-8 * u(g));
    out.push_back(i % 2 ? -t : t);
  }
  return out;
}

// exp of [0 -t; t 0] in long double by scaling and squaring of the Taylor series.
M2L ref_exp(L t) {
  M2L a;
  a << 0, -t, t, 0;
  int s = 0;
  while (a.cwiseAbs().maxCoeff() > 0.125L) {
    a /= 2;
    ++s;
  }
  M2L e = M2L::Identity(), term = M2L::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * a / L(k);
    e += term;
  }
  for (int i = 0; i < s; ++i) e = e * e;
  return e;
}

// The derivative at 0 of out(f(in(d))) by central differences (Richardson from h, h/2).
template <class F, class In, class Out>
L numeric(F f, In in, Out out, L h) {
  auto d = [&](L s) { return (out(f(in(s))) - out(f(in(-s)))) / (2 * s); };
  return (4 * d(h / 2) - d(h)) / 3;
}

template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
}  // namespace

TEMPLATE_TEST_CASE("SO(2) Exp matches the long-double matrix exponential; Log inverts it", "[so2]",
                   float, double, long double) {
  using T = TestType;
  auto g = test::rng(2411);
  L worst_exp = 0, worst_log = 0;
  for (const double a : sample_angles(g)) {
    const T t = T(a);
    if (std::abs(L(t)) > test::pi_l) continue;  // rounded past pi (float): Log wraps
    const Matrix2<T> m = so2::exp(so2::Tangent<T>(t)).to_matrix();
    const M2L r = ref_exp(L(t));
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < 2; ++j) {
        worst_exp = std::max(worst_exp, std::abs(L(m(i, j)) - r(int(i), int(j))) / test::eps<T>);
      }
    }
    worst_log = std::max(worst_log, std::abs(L(so2::log(so2::exp(t)).angle) - L(t)) / test::eps<T>);
  }
  INFO("Exp " << worst_exp << " eps, Log(Exp) " << worst_log << " eps");
  // 2 eps, plus the reference's own rounding (five squarings, measured 26 eps_L).
  CHECK(worst_exp <= 2 + 64 * test::eps<L> / test::eps<T>);
  CHECK(worst_log <= 2);
  // hat, vee.
  const so2::Tangent<T> t{T(0.75)};
  CHECK(so2::hat(t) == Matrix2<T>{0, T(-0.75), T(0.75), 0});
  CHECK(so2::vee(so2::hat(t)) == t);
  CHECK(so2::vee(Matrix2<T>{5, 1, 3, 5}) == so2::Tangent<T>{T(1)});
  // Hand values: the quarter turn, and Log's branch (-pi, pi]: 3 pi / 2 is -pi / 2.
  const T pi = hamilton::math::pi<T>;
  CHECK(std::abs(so2::exp(pi / 2).rotate(Vector2<T>{1, 0})[1] - 1) <= test::eps<T>);
  CHECK(std::abs(so2::log(so2::exp(3 * pi / 2)).angle + pi / 2) <= 4 * test::eps<T>);
  CHECK(so2::exp(so2::Tangent<T>{}) == Rotation2D<T>::identity());
}

TEST_CASE("every SO(2) Jacobian matches long-double central differences", "[so2]") {
  auto g = test::rng(2412);
  L worst = 0;
  for (const double t : sample_angles(g)) {
    const Rotation2D<double> a = so2::random<double>(g);
    const Rotation2D<double> b = so2::plus(a, so2::Tangent<double>(-t));
    const RL al = RL::from_angle(L(a.angle())), bl = RL::from_angle(L(b.angle()));
    const L room = test::pi_l - std::abs(L(t));
    const L h = std::min(L(1e-4), room / 4);
    const TgL tl(static_cast<L>(t));
    auto pose = [](const RL& x) { return [x](L d) { return so2::plus(x, TgL(d)); }; };
    auto tan = [](const TgL& x) { return [x](L d) { return x + TgL(d); }; };
    auto pose_out = [](const RL& y0) {
      return [y0](const RL& y) { return so2::minus(y, y0).angle; };
    };
    auto tan_out = [](const TgL& y0) { return [y0](const TgL& y) { return (y - y0).angle; }; };
    // The differences err by O(h^4) and by the rounding eps_L / h.
    const L tol = 1e-13L + 8 * test::eps<L> / h;
    auto chk = [&](const so2::Jacobian<double>& j, L num) {
      worst = std::max(worst, std::abs(L(j(0, 0)) - num) / tol);
    };
    const so2::Tangent<double> tau(t);
    const auto ex = [](const TgL& x) { return so2::exp(x); };
    chk(so2::right_jacobian(tau), numeric(ex, tan(tl), pose_out(so2::exp(tl)), h));
    chk(so2::left_jacobian(tau),
        numeric(
            ex, tan(tl), [&](const RL& y) { return so2::lminus(y, so2::exp(tl)).angle; }, h));
    const RL xt = so2::exp(tl);
    const auto lg = [](const RL& y) { return so2::log(y); };
    chk(so2::right_jacobian_inverse(tau), numeric(lg, pose(xt), tan_out(so2::log(xt)), h));
    chk(so2::left_jacobian_inverse(tau),
        numeric(
            lg, [&](L d) { return so2::lplus(xt, TgL(d)); }, tan_out(so2::log(xt)), h));
    chk(so2::adjoint(a), numeric([&](const TgL& x) { return al * so2::exp(x) * al.inverse(); },
                                 tan(TgL{}), pose_out(RL{}), h));
    const auto pj = so2::plus_jacobians(a, tau);
    const auto pf = [&](const RL& x) { return so2::plus(x, tl); };
    const auto pt = [&](const TgL& x) { return so2::plus(al, x); };
    chk(pj.x, numeric(pf, pose(al), pose_out(pf(al)), h));
    chk(pj.tau, numeric(pt, tan(tl), pose_out(pt(tl)), h));
    const auto lj = so2::lplus_jacobians(a, tau);
    const auto lf = [&](const RL& x) { return so2::lplus(x, tl); };
    const auto lt = [&](const TgL& x) { return so2::lplus(al, x); };
    chk(lj.x, numeric(lf, pose(al), pose_out(lf(al)), h));
    chk(lj.tau, numeric(lt, tan(tl), pose_out(lt(tl)), h));
    const auto mj = so2::minus_jacobians(a, b);
    const auto ma = [&](const RL& x) { return so2::minus(x, bl); };
    const auto mb = [&](const RL& x) { return so2::minus(al, x); };
    chk(mj.a, numeric(ma, pose(al), tan_out(ma(al)), h));
    chk(mj.b, numeric(mb, pose(bl), tan_out(mb(bl)), h));
    const auto lm = so2::lminus_jacobians(a, b);
    const auto la = [&](const RL& x) { return so2::lminus(x, bl); };
    const auto lb = [&](const RL& x) { return so2::lminus(al, x); };
    chk(lm.a, numeric(la, pose(al), tan_out(la(al)), h));
    chk(lm.b, numeric(lb, pose(bl), tan_out(lb(bl)), h));
    const auto bj = so2::between_jacobians(a, b);
    const auto ba = [&](const RL& x) { return so2::between(x, bl); };
    const auto bb = [&](const RL& x) { return so2::between(al, x); };
    chk(bj.a, numeric(ba, pose(al), pose_out(ba(al)), h));
    chk(bj.b, numeric(bb, pose(bl), pose_out(bb(bl)), h));
    const auto cj = so2::compose_jacobians(a, b);
    chk(cj.a, numeric([&](const RL& x) { return x * bl; }, pose(al), pose_out(al * bl), h));
    chk(cj.b, numeric([&](const RL& x) { return al * x; }, pose(bl), pose_out(al * bl), h));
    chk(so2::inverse_jacobian(a),
        numeric([](const RL& x) { return x.inverse(); }, pose(al), pose_out(al.inverse()), h));
    // act: 2x1 and 2x2, entry by entry.
    const Vector2<double> p{0.5, -2};
    const Vector2<L> pl{0.5L, -2};
    const auto aj = so2::act_jacobians(a, p);
    for (std::size_t r = 0; r < 2; ++r) {
      const auto row = [r](const Vector2<L>& y) { return y[r]; };
      worst = std::max(
          worst, std::abs(L(aj.x(r, 0)) - numeric([&](const RL& x) { return x * pl; }, pose(al),
                                                  [&](const Vector2<L>& y) { return row(y); }, h)) /
                     tol);
      for (std::size_t c = 0; c < 2; ++c) {
        const auto in = [&](L d) {
          Vector2<L> q = pl;
          q[c] += d;
          return q;
        };
        worst = std::max(worst, std::abs(L(aj.p(r, c)) -
                                         numeric([&](const Vector2<L>& q) { return al * q; }, in,
                                                 [&](const Vector2<L>& y) { return row(y); }, h)) /
                                    tol);
      }
    }
  }
  // In units of the differences' own error bound 1e-13 + 8 eps_L / h.
  INFO("worst " << worst);
  CHECK(worst <= 1);
}

TEMPLATE_TEST_CASE("SO(2) tangent, Eigen, Group, random and constant evaluation",
                   "[so2][constexpr]", float, double, long double) {
  using T = TestType;
  const so2::Tangent<T> t{T(1.5)};
  CHECK(t + t == t * T(2));
  CHECK(T(2) * t - t == t);
  CHECK(-t == so2::Tangent<T>{T(-1.5)});
  CHECK(t[0] == T(1.5));
  CHECK(t.squared_norm() == T(2.25));
  CHECK(so2::Jacobian<T>::identity() * t == t);
  CHECK(so2::Tangent<T>::from_eigen(t.to_eigen()) == t);
  CHECK(t.template cast<double>().angle == 1.5);
  STATIC_REQUIRE(so2::Group::dof == 1);
  CHECK(so2::Group::exp(t) == so2::exp(t));
  CHECK(so2::Group::minus(so2::exp(t), Rotation2D<T>{}) ==
        so2::minus(so2::exp(t), Rotation2D<T>{}));
  // Exp(Ad tau) = x Exp(tau) x^-1 and compose/between.
  const Rotation2D<T> x = Rotation2D<T>::from_angle(T(-2));
  CHECK(std::abs(so2::minus(x * so2::exp(t) * x.inverse(), so2::exp(so2::adjoint(x) * t)).angle) <=
        4 * test::eps<T>);
  CHECK(so2::between(x, so2::exp(t)) == x.inverse() * so2::exp(t));
  // random: angles uniform in [-pi, pi): in range, mean near 0, mean |angle| near pi / 2.
  auto g = test::rng(2413);
  L sum = 0, sum_abs = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const T a = so2::random<T>(g).angle();
    REQUIRE(std::abs(a) <= hamilton::math::pi<T>);
    sum += a;
    sum_abs += std::abs(a);
  }
  // Standard errors: pi / sqrt(3 n) = 0.029 and pi / sqrt(12 n) = 0.014; bounds 5 of them.
  CHECK(std::abs(sum / n) <= 0.15L);
  CHECK(std::abs(sum_abs / n - test::pi_l / 2) <= 0.075L);
  // Constant evaluation equals run time.
  constexpr Rotation2D<T> c = so2::plus(Rotation2D<T>{}, so2::Tangent<T>{T(0.9)});
  constexpr so2::Tangent<T> cl = so2::log(c);
  CHECK(c == so2::exp(so2::Tangent<T>{runtime(T(0.9))}));
  CHECK(cl == so2::log(so2::exp(runtime(T(0.9)))));
}

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEMPLATE_TEST_CASE("B115: SO(2) Exp and Log of NaN, infinite and huge angles", "[bad_input][B115]",
                   float, double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  const Rotation2D<T> xn = so2::exp(n);
  CHECK(std::isnan(xn.real()));
  CHECK(std::isnan(xn.imag()));
  const Rotation2D<T> xi = so2::exp(bad_input::inf_v<T>());
  CHECK(std::isnan(xi.real()));
  CHECK(std::isnan(xi.imag()));
  CHECK(std::isnan(so2::log(xn).angle));
  CHECK(std::isnan(so2::minus(xn, Rotation2D<T>{}).angle));
  // A huge angle is reduced exactly (Rotation2D::from_angle): the result is a unit rotation.
  const Rotation2D<T> big = so2::exp(bad_input::max_v<T>);
  CHECK(big == Rotation2D<T>::from_angle(bad_input::max_v<T>));
  CHECK(std::abs(big.real() * big.real() + big.imag() * big.imag() - 1) <= 2 * test::eps<T>);
  // The Jacobians do not read their arguments: [1] (or [-1]) for NaN too.
  CHECK(so2::right_jacobian_inverse(so2::Tangent<T>{n}) == so2::Jacobian<T>::identity());
  CHECK(so2::minus_jacobians(xn, xn).b == -so2::Jacobian<T>::identity());
}

TEMPLATE_TEST_CASE("B116: SO(2) Log of the half turn is +pi, and exact at zero",
                   "[bad_input][B116]", float, double, long double) {
  using T = TestType;
  const T pi = hamilton::math::pi<T>;
  CHECK(so2::log(Rotation2D<T>::unchecked(T(-1), bad_input::runtime(T(0)))).angle == pi);
  CHECK(so2::log(Rotation2D<T>::unchecked(T(-1), bad_input::runtime(-T(0)))).angle == pi);
  // Just below the half turn: atan2 rounds to -pi; Log gives +pi (found by fuzz_se2).
  CHECK(so2::log(Rotation2D<T>::unchecked(T(-1), -bad_input::denorm_v<T>)).angle == pi);
  CHECK(Rotation2D<T>::unchecked(T(-1), -bad_input::denorm_v<T>).angle() == pi);
  CHECK(so2::log(Rotation2D<T>::from_complex(T(-1), -test::eps<T> / 8)).angle == pi);
  CHECK(so2::log(Rotation2D<T>::identity()).angle == 0);
  CHECK(so2::exp(bad_input::runtime(-T(0))) == Rotation2D<T>::identity());
  STATIC_REQUIRE(so2::exp(T(0)) == Rotation2D<T>::identity());
  // minus across the branch: a little past the half turn is near -pi, not near +pi.
  const Rotation2D<T> a = so2::exp(pi - T(0.25)), b = so2::exp(T(-0.5));
  CHECK(std::abs(so2::minus(a, b).angle + pi - T(0.25)) <= 8 * test::eps<T>);
}

// The typed property suite of every group (tests/lie_group_properties.hpp).
#include "lie_group_properties.hpp"
HAMILTON_LIE_GROUP_PROPERTIES(so2, hamilton::Vector2, 0, 1)
