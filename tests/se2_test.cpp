// hamilton/se2.hpp and hamilton/transform2d.hpp: Exp against a long-double matrix exponential
// of hat, Log inverting it, hand-derived values, Sophus' test elements and tangents (values
// computed from the definitions with 40-digit arithmetic), every Jacobian against long-double
// central differences (at 0, generic, within 1e-8 of pi), the identities between them,
// Transform2D, constant evaluation, and the degenerate input (rows of
// docs/degenerate-input.md).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <hamilton/se2.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::Matrix;
using hamilton::Matrix2;
using hamilton::Matrix3;
using hamilton::Rotation2D;
using hamilton::Transform2D;
using hamilton::Vector2;
namespace se2 = hamilton::se2;

namespace {
using L = long double;
using M3L = Eigen::Matrix<L, 3, 3>;
using V3L = Eigen::Matrix<L, 3, 1>;
using TgL = se2::Tangent<L>;
using XL = Transform2D<L>;

// Tangents with |theta| over the series region, generic angles (both signs) and within 1e-8
// of pi, and a linear part of length up to 3; and the special ones.
template <class T>
std::vector<se2::Tangent<T>> sample_tangents(std::mt19937_64& g) {
  std::vector<se2::Tangent<T>> out;
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 240; ++i) {
    double theta;
    if (i % 3 == 0) {
      theta = std::pow(10.0, -9 + 8.4 * u(g));
    } else if (i % 3 == 1) {
      theta = 0.25 + (pi - 1e-3 - 0.25) * u(g);
    } else {
      theta = pi - 1e-8 * u(g);
    }
    if (i % 2 == 1) theta = -theta;
    const double a = 2 * pi * u(g), r = 3 * u(g);
    out.push_back({Vector2<T>{T(r * std::cos(a)), T(r * std::sin(a))}, T(theta)});
  }
  out.push_back({Vector2<T>{1, 2}, T(0)});
  out.push_back({Vector2<T>{0, 0}, T(0)});
  out.push_back({Vector2<T>{T(-3), T(0.5)}, T(1)});
  return out;
}

// exp of the 3x3 matrix hat(tau) in long double: scaling and squaring of the Taylor series,
// independent of the closed forms.
M3L ref_exp(const V3L& tau) {
  M3L a;
  a << 0, -tau[2], tau[0], tau[2], 0, tau[1], 0, 0, 0;
  int s = 0;
  while (a.cwiseAbs().maxCoeff() > 0.125L) {
    a /= 2;
    ++s;
  }
  M3L e = M3L::Identity(), term = M3L::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * a / L(k);
    e += term;
  }
  for (int i = 0; i < s; ++i) e = e * e;
  return e;
}

template <class T>
V3L to_l(const se2::Tangent<T>& t) {
  return V3L(L(t[0]), L(t[1]), L(t[2]));
}
template <class T>
XL to_l(const Transform2D<T>& x) {
  return XL(Rotation2D<L>::unchecked(L(x.rotation().real()), L(x.rotation().imag())),
            Vector2<L>{L(x.translation()[0]), L(x.translation()[1])});
}
TgL tg(const V3L& v) { return TgL::from_eigen(v); }

template <class T, std::size_t R, std::size_t C>
Eigen::Matrix<L, int(R), int(C)> to_l(const Matrix<T, R, C>& m) {
  Eigen::Matrix<L, int(R), int(C)> e;
  for (std::size_t r = 0; r < R; ++r) {
    for (std::size_t c = 0; c < C; ++c) e(int(r), int(c)) = L(m(r, c));
  }
  return e;
}

template <class T>
L pose_vs_matrix(const Transform2D<T>& x, const M3L& m) {
  return (to_l(x.to_matrix()) - m).cwiseAbs().maxCoeff();
}

// The derivative of out(f(in(d))) at d = 0 by central differences in long double,
// Richardson-extrapolated from steps h and h/2 (error O(h^4) plus rounding ~ eps_L / h).
template <int M, int N, class F, class In, class Out>
Eigen::Matrix<L, M, N> numeric(F f, In in, Out out, L h) {
  Eigen::Matrix<L, M, N> j;
  for (int c = 0; c < N; ++c) {
    auto d = [&](L s) {
      Eigen::Matrix<L, N, 1> e = Eigen::Matrix<L, N, 1>::Zero();
      e[c] = s;
      const Eigen::Matrix<L, M, 1> p = out(f(in(e))), q = out(f(in(-e)));
      return Eigen::Matrix<L, M, 1>((p - q) / (2 * s));
    };
    j.col(c) = (4 * d(h / 2) - d(h)) / 3;
  }
  return j;
}
// The right perturbation x Exp(d) of a pose, the additive one of a tangent or point.
auto pose_in(const XL& x) {
  return [x](const V3L& d) { return se2::plus(x, tg(d)); };
}
auto tangent_in(const V3L& t) {
  return [t](const V3L& d) { return tg(t + d); };
}
auto point_in(const Eigen::Matrix<L, 2, 1>& p) {
  return [p](const Eigen::Matrix<L, 2, 1>& d) { return Vector2<L>(p + d); };
}
// The right difference minus(y, y0) of poses, the plain one of tangents and points.
auto pose_out(const XL& y0) {
  return [y0](const XL& y) { return se2::minus(y, y0).to_eigen(); };
}
auto tangent_out(const TgL& y0) {
  return [y0](const TgL& y) { return (y - y0).to_eigen(); };
}
auto point_out(const Vector2<L>& y0) {
  return [y0](const Vector2<L>& y) { return Eigen::Matrix<L, 2, 1>((y - y0).to_eigen()); };
}
template <class A, class B>
L diff(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
}  // namespace

TEMPLATE_TEST_CASE("SE(2) Exp matches the long-double matrix exponential of hat; Log inverts it",
                   "[se2]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(2401);
  L worst_exp = 0, worst_log = 0;
  for (const se2::Tangent<T>& tau : sample_tangents<T>(g)) {
    if (std::abs(L(tau.angular)) > test::pi_l) continue;  // rounded past pi (float)
    const Transform2D<T> x = se2::exp(tau);
    const L scale = 1 + std::hypot(L(tau.linear[0]), L(tau.linear[1]));
    worst_exp = std::max(worst_exp, pose_vs_matrix(x, ref_exp(to_l(tau))) / (scale * test::eps<T>));
    // Log(Exp(tau)) = tau for |theta| < pi: the angle in 2-D is well conditioned up to pi.
    worst_log = std::max(worst_log, diff(to_l(se2::log(x)), to_l(tau)) / (scale * test::eps<T>));
  }
  INFO("Exp error " << worst_exp << " eps x (1 + |v|), Log(Exp) error " << worst_log);
  // A few eps, plus the reference's own rounding in long double (its squarings).
  CHECK(worst_exp <= 2 + 64 * test::eps<L> / test::eps<T>);
  CHECK(worst_log <= 3);
}

TEMPLATE_TEST_CASE(
    "SE(2) hand-derived values: pure rotation, pure translation, a turn about a point", "[se2]",
    float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  const T pi = hamilton::math::pi<T>;
  // A pure rotation about the origin, a pure translation.
  const Transform2D<T> r = se2::exp(se2::Tangent<T>{{}, T(0.7)});
  CHECK(r.rotation() == Rotation2D<T>::from_angle(T(0.7)));
  CHECK(r.translation() == Vector2<T>{});
  CHECK(se2::exp(se2::Tangent<T>{{T(1.5), T(-2)}, T(0)}) ==
        Transform2D<T>(Rotation2D<T>{}, Vector2<T>{T(1.5), T(-2)}));
  // The quarter turn about p = (1, 0) is (R(pi/2), p - R p) = (R(pi/2), (1, -1)); its
  // velocity at the origin is omega (p_y, -p_x) = (0, -pi/2).
  const Transform2D<T> q = se2::exp(se2::Tangent<T>{{T(0), -pi / 2}, pi / 2});
  CHECK(std::abs(q.translation()[0] - 1) <= 2 * e);
  CHECK(std::abs(q.translation()[1] + 1) <= 2 * e);
  CHECK(std::abs(q.rotation().angle() - pi / 2) <= 2 * e);
  const se2::Tangent<T> l = se2::log(q);
  CHECK(std::abs(l.linear[0]) <= 4 * e);
  CHECK(std::abs(l.linear[1] + pi / 2) <= 4 * e);
  CHECK(std::abs(l.angular - pi / 2) <= 2 * e);
  // The half turn about p = (1, 2): (R(pi), 2 p) = (-1 + 0i, (2, 4)); v = pi (p_y, -p_x).
  const se2::Tangent<T> h =
      se2::log(Transform2D<T>(Rotation2D<T>::from_complex(-1, 0), Vector2<T>{2, 4}));
  CHECK(std::abs(h.linear[0] - 2 * pi) <= 8 * e);
  CHECK(std::abs(h.linear[1] + pi) <= 8 * e);
  CHECK(h.angular == pi);
  // hat and vee.
  const se2::Tangent<T> t{{T(0.25), T(-3)}, T(1.75)};
  CHECK(se2::vee(se2::hat(t)) == t);
  CHECK(se2::hat(t) == Matrix3<T>{0, T(-1.75), T(0.25), T(1.75), 0, T(-3), 0, 0, 0});
  const Matrix3<T> m{T(9), T(1), T(2), T(3), T(9), T(4), T(9), T(9), T(9)};
  CHECK(se2::vee(m) == se2::Tangent<T>{{T(2), T(4)}, T(1)});
}

TEMPLATE_TEST_CASE(
    "SE(2) agrees with Sophus' Exp, Log and Adj at Sophus' test tangents and elements", "[se2]",
    float, double, long double) {
  // test/core/test_se2.cpp of github:strasdat/Sophus lists the tangents and elements; the
  // values below are Sophus' formulas (SE2::exp, SE2::log, SE2::Adj in sophus/se2.hpp: the
  // same V, V^-1 and [R, (t_y, -t_x); 0 1]) evaluated with 40-digit arithmetic (mpmath).
  using T = TestType;
  // The references have 25 digits: below that (binary128 long double) they are the limit.
  const L e = std::max(L(test::eps<T>), L(1e-24));
  struct ExpCase {
    L v[3], out[4];  // (v_x, v_y, theta) -> (cos, sin, t_x, t_y)
  };
  const ExpCase exps[] = {{{1, 0, 0}, {1, 0, 1, 0}},
                          {{0, 1, 1},
                           {0.5403023058681397174009366L, 0.8414709848078965066525023L,
                            -0.4596976941318602825990634L, 0.8414709848078965066525023L}},
                          {{-1, 1, 0}, {1, 0, -1, 1}},
                          {{20, -1, -1},
                           {0.5403023058681397174009366L, -0.8414709848078965066525023L,
                            16.36972200202606985045098L, -10.03542486744510215863377L}},
                          {{30, 5, 20},
                           {0.4080820618133919860622679L, 0.9129452507276276543761L,
                            1.221438391544789478079717L, 1.116113219961818934500623L}}};
  for (const ExpCase& c : exps) {
    const Transform2D<T> x = se2::exp(se2::Tangent<T>{{T(c.v[0]), T(c.v[1])}, T(c.v[2])});
    const L tol = 4 * e * (1 + std::abs(c.v[0]) + std::abs(c.v[1]));
    CHECK(std::abs(L(x.rotation().real()) - c.out[0]) <= tol);
    CHECK(std::abs(L(x.rotation().imag()) - c.out[1]) <= tol);
    CHECK(std::abs(L(x.translation()[0]) - c.out[2]) <= tol);
    CHECK(std::abs(L(x.translation()[1]) - c.out[3]) <= tol);
  }
  struct LogCase {
    L angle, t[2], out[3];
  };
  const LogCase logs[] = {
      {0.2L, {10, 0}, {9.966644423259237859794113L, -1, 0.2L}},
      {-1, {20, -1}, {18.80487721712451919268019L, 9.08475613914377404036599L, -1}},
      {0.00001L,
       {-1e-8L, 1e-10L},
       {-9.999999499916666666666528e-9L, 1.000499999991666666666653e-10L, 0.00001L}}};
  for (const LogCase& c : logs) {
    const Transform2D<T> x{Rotation2D<T>::from_angle(T(c.angle)), Vector2<T>{T(c.t[0]), T(c.t[1])}};
    const se2::Tangent<T> l = se2::log(x);
    const L scale = std::abs(c.t[0]) + std::abs(c.t[1]);
    for (std::size_t i = 0; i < 2; ++i) CHECK(std::abs(L(l[i]) - c.out[i]) <= 4 * e * scale);
    CHECK(std::abs(L(l[2]) - c.out[2]) <= 2 * e * std::abs(c.out[2]));
  }
  // SE2(0.3, (2, 0)) SE2(pi, 0) SE2(-0.3, (0, 6)): a half turn to rounding, whose Log is on
  // either side of the branch; Exp(Log) gives it back.
  const Transform2D<T> a{Rotation2D<T>::from_angle(T(0.3L)), Vector2<T>{2, 0}};
  const Transform2D<T> b{Rotation2D<T>::from_angle(hamilton::math::pi<T>), Vector2<T>{}};
  const Transform2D<T> c{Rotation2D<T>::from_angle(T(-0.3L)), Vector2<T>{0, 6}};
  const Transform2D<T> x = a * b * c;
  CHECK(std::abs(L(x.translation()[0]) - 3.773121239968037450631924L) <= 16 * e);
  CHECK(std::abs(L(x.translation()[1]) + 5.732018934753636117853861L) <= 16 * e);
  const se2::Tangent<T> l = se2::log(x);
  CHECK(std::abs(std::abs(L(l.angular)) - test::pi_l) <= 4 * e);
  const Transform2D<T> back = se2::exp(l);
  CHECK(diff(to_l(back.to_matrix()), to_l(x.to_matrix())) <= 32 * e);
  // Adj: [R, (t_y, -t_x); 0 0 1] (Sophus' SE2::Adj), and its defining identity.
  const Transform2D<T> y{Rotation2D<T>::from_angle(T(-1)), Vector2<T>{20, -1}};
  const Matrix3<T> ad = se2::adjoint(y);
  M3L want;
  want << 0.5403023058681397174009366L, 0.8414709848078965066525023L, -1,
      -0.8414709848078965066525023L, 0.5403023058681397174009366L, -20, 0, 0, 1;
  CHECK(diff(to_l(ad), want) <= 2 * e);
}

TEST_CASE("every SE(2) Jacobian matches long-double central differences", "[se2]") {
  auto g = test::rng(2402);
  L worst = 0, worst_pi = 0;
  for (const se2::Tangent<double>& tau : sample_tangents<double>(g)) {
    const Transform2D<double> a = se2::random<double>(g);
    const Transform2D<double> b = se2::plus(a, -tau);  // minus(a, b) = tau, lminus below too
    const Vector2<double> p{0.5, -2};
    const XL al = to_l(a), bl = to_l(b);
    const V3L tl = to_l(tau);
    const Eigen::Matrix<L, 2, 1> pl(0.5L, -2);
    // Steps that keep every difference of a Log on one side of pi.
    const L room = test::pi_l - std::abs(tl[2]);
    const L h = std::min(L(1e-4), room / 4);
    const L scale = 1 + tl.head<2>().norm() + al.translation().to_eigen().norm() +
                    bl.translation().to_eigen().norm();
    // The differences err by O(h^4) and by the rounding eps_L / h; the double Jacobians by
    // a few eps.
    const L tol = (1e-14L + 8 * test::eps<L> / h) * scale;
    L w = 0;
    auto check = [&](const auto& got, const auto& num) {
      w = std::max(w, diff(to_l(got), num) / tol);
    };
    const auto e0 = [](const TgL& t) { return se2::exp(t); };
    check(se2::right_jacobian(tau), numeric<3, 3>(e0, tangent_in(tl), pose_out(e0(tg(tl))), h));
    check(se2::left_jacobian(tau),
          numeric<3, 3>(
              e0, tangent_in(tl),
              [&](const XL& y) { return se2::lminus(y, e0(tg(tl))).to_eigen(); }, h));
    // Log's right and left derivatives are the inverse Jacobians.
    const XL xt = se2::exp(tg(tl));
    const auto lg = [](const XL& y) { return se2::log(y); };
    check(se2::right_jacobian_inverse(tau),
          numeric<3, 3>(lg, pose_in(xt), tangent_out(se2::log(xt)), h));
    check(
        se2::left_jacobian_inverse(tau),
        numeric<3, 3>(
            lg, [&](const V3L& d) { return se2::lplus(xt, tg(d)); }, tangent_out(se2::log(xt)), h));
    const auto pj = se2::plus_jacobians(a, tau);
    const auto pf = [&](const XL& x) { return se2::plus(x, tg(tl)); };
    check(pj.x, numeric<3, 3>(pf, pose_in(al), pose_out(pf(al)), h));
    const auto pt = [&](const TgL& t) { return se2::plus(al, t); };
    check(pj.tau, numeric<3, 3>(pt, tangent_in(tl), pose_out(pt(tg(tl))), h));
    const auto lj = se2::lplus_jacobians(a, tau);
    const auto lf = [&](const XL& x) { return se2::lplus(x, tg(tl)); };
    check(lj.x, numeric<3, 3>(lf, pose_in(al), pose_out(lf(al)), h));
    const auto lt = [&](const TgL& t) { return se2::lplus(al, t); };
    check(lj.tau, numeric<3, 3>(lt, tangent_in(tl), pose_out(lt(tg(tl))), h));
    const auto mj = se2::minus_jacobians(a, b);
    const auto ma = [&](const XL& x) { return se2::minus(x, bl); };
    const auto mb = [&](const XL& x) { return se2::minus(al, x); };
    check(mj.a, numeric<3, 3>(ma, pose_in(al), tangent_out(ma(al)), h));
    check(mj.b, numeric<3, 3>(mb, pose_in(bl), tangent_out(mb(bl)), h));
    // lminus(c, a) = tau for c = lplus(a, tau).
    const Transform2D<double> c = se2::lplus(a, tau);
    const XL cl = to_l(c);
    const auto lm = se2::lminus_jacobians(c, a);
    const auto la = [&](const XL& x) { return se2::lminus(x, al); };
    const auto lb = [&](const XL& x) { return se2::lminus(cl, x); };
    check(lm.a, numeric<3, 3>(la, pose_in(cl), tangent_out(la(cl)), h));
    check(lm.b, numeric<3, 3>(lb, pose_in(al), tangent_out(lb(al)), h));
    const auto bj = se2::between_jacobians(a, b);
    const auto ba = [&](const XL& x) { return se2::between(x, bl); };
    const auto bb = [&](const XL& x) { return se2::between(al, x); };
    check(bj.a, numeric<3, 3>(ba, pose_in(al), pose_out(ba(al)), h));
    check(bj.b, numeric<3, 3>(bb, pose_in(bl), pose_out(bb(bl)), h));
    const auto cj = se2::compose_jacobians(a, b);
    const auto ca = [&](const XL& x) { return x * bl; };
    const auto cb = [&](const XL& x) { return al * x; };
    check(cj.a, numeric<3, 3>(ca, pose_in(al), pose_out(ca(al)), h));
    check(cj.b, numeric<3, 3>(cb, pose_in(bl), pose_out(cb(bl)), h));
    const auto inv = [](const XL& x) { return x.inverse(); };
    check(se2::inverse_jacobian(a), numeric<3, 3>(inv, pose_in(al), pose_out(al.inverse()), h));
    const auto aj = se2::act_jacobians(a, p);
    const auto ax = [&](const XL& x) { return x * Vector2<L>(pl); };
    const auto ap = [&](const Vector2<L>& q) { return al * q; };
    check(aj.x, numeric<2, 3>(ax, pose_in(al), point_out(ax(al)), h));
    check(aj.p, numeric<2, 2>(ap, point_in(pl), point_out(ap(Vector2<L>(pl))), h));
    (room < 1e-6L ? worst_pi : worst) = std::max(room < 1e-6L ? worst_pi : worst, w);
  }
  // In units of the bound (1e-14 + 8 eps_L / h) (1 + |v| + |t_a| + |t_b|).
  INFO("worst " << worst << ", near pi " << worst_pi);
  CHECK(worst <= 1);
  CHECK(worst_pi <= 1);
}

TEMPLATE_TEST_CASE("identities of the SE(2) Jacobians and the adjoint", "[se2]", float, double,
                   long double) {
  using T = TestType;
  auto g = test::rng(2403);
  const L e = test::eps<T>;
  L w_inv = 0, w_sym = 0, w_ad = 0, w_adj = 0;
  for (const se2::Tangent<T>& tau : sample_tangents<T>(g)) {
    const L scale = 1 + std::hypot(L(tau.linear[0]), L(tau.linear[1]));
    const M3L jr = to_l(se2::right_jacobian(tau)), jl = to_l(se2::left_jacobian(tau));
    // The closed-form inverses against the forward closed forms.
    w_inv = std::max(w_inv, diff(jr * to_l(se2::right_jacobian_inverse(tau)), M3L::Identity()) /
                                (scale * scale * e));
    w_inv = std::max(w_inv, diff(jl * to_l(se2::left_jacobian_inverse(tau)), M3L::Identity()) /
                                (scale * scale * e));
    // Jr(tau) = Jl(-tau) bit for bit, Jl = Ad(Exp(tau)) Jr.
    CHECK(se2::right_jacobian(tau) == se2::left_jacobian(-tau));
    CHECK(se2::right_jacobian_inverse(tau) == se2::left_jacobian_inverse(-tau));
    w_sym = std::max(w_sym, diff(jl, to_l(se2::adjoint(se2::exp(tau))) * jr) / (scale * scale * e));
    // X Exp(tau) X^-1 = Exp(Ad(X) tau); Ad(a b) = Ad(a) Ad(b).
    const Transform2D<T> x = se2::random<T>(g), y = se2::random<T>(g);
    const L sx = 1 + std::hypot(L(x.translation()[0]), L(x.translation()[1]));
    const Transform2D<T> lhs = x * se2::exp(tau) * x.inverse();
    const Transform2D<T> rhs = se2::exp(se2::adjoint(x) * tau);
    if (std::abs(tau.angular) < T(3.1)) {
      w_ad = std::max(w_ad,
                      diff(to_l(lhs.to_matrix()), to_l(rhs.to_matrix())) / (sx * sx * scale * e));
    }
    w_adj = std::max(
        w_adj, diff(to_l(se2::adjoint(x * y)), to_l(se2::adjoint(x)) * to_l(se2::adjoint(y))) /
                   (sx * sx * e));
  }
  INFO("Jr Jr^-1 " << w_inv << ", Jl vs Ad Jr " << w_sym << ", X Exp X^-1 " << w_ad << ", Ad(ab) "
                   << w_adj);
  CHECK(w_inv <= 4);
  CHECK(w_sym <= 2);
  CHECK(w_ad <= 2);
  CHECK(w_adj <= 4);
  // The inverse Jacobians up to |theta| < 2 pi: at 6 the product is still I.
  const se2::Tangent<T> big{{T(1), T(-2)}, T(6)};
  const L cond = 1 / std::abs(std::sin(3.0L));  // d = 3 cot 3 ~ -21
  CHECK(diff(to_l(se2::right_jacobian(big)) * to_l(se2::right_jacobian_inverse(big)),
             M3L::Identity()) <= 64 * e * cond);
}

TEMPLATE_TEST_CASE("SE(2) plus, minus, lplus, lminus, between and interpolate", "[se2]", float,
                   double, long double) {
  using T = TestType;
  auto g = test::rng(2404);
  const L e = test::eps<T>;
  for (int i = 0; i < 50; ++i) {
    const Transform2D<T> a = se2::random<T>(g), b = se2::random<T>(g);
    const L s = 1 + std::hypot(L(a.translation()[0]), L(a.translation()[1])) +
                std::hypot(L(b.translation()[0]), L(b.translation()[1]));
    const L tol = 64 * e * s * s;
    CHECK(diff(to_l(se2::plus(b, se2::minus(a, b)).to_matrix()), to_l(a.to_matrix())) <= tol);
    CHECK(diff(to_l(se2::lplus(b, se2::lminus(a, b)).to_matrix()), to_l(a.to_matrix())) <= tol);
    CHECK(se2::between(a, b) == a.inverse() * b);
    CHECK(hamilton::interpolate(a, b, T(0)) == a * se2::exp(se2::Tangent<T>{}));
    CHECK(diff(to_l(hamilton::interpolate(a, b, T(1)).to_matrix()), to_l(b.to_matrix())) <= tol);
    // The midpoint: half of the motion twice is the motion.
    const Transform2D<T> m = hamilton::interpolate(a, b, T(0.5));
    const Transform2D<T> half = se2::between(a, m);
    CHECK(diff(to_l((a * half * half).to_matrix()), to_l(b.to_matrix())) <= tol);
  }
  // The Group type forwards.
  const se2::Tangent<T> t{{T(1), T(2)}, T(0.5)};
  CHECK(se2::Group::exp(t) == se2::exp(t));
  CHECK(se2::Group::right_jacobian_inverse(t) == se2::right_jacobian_inverse(t));
  STATIC_REQUIRE(se2::Group::dof == 3);
}

TEMPLATE_TEST_CASE("Transform2D: composition, inverse, action, matrices, casts, Eigen",
                   "[se2][eigen]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  const Transform2D<T> x{Rotation2D<T>::from_angle(T(0.5)), Vector2<T>{1, -2}};
  const Transform2D<T> y{Rotation2D<T>::from_angle(T(-2)), Vector2<T>{3, 0.25}};
  const Vector2<T> p{T(0.75), T(4)};
  CHECK(x * p == x.rotation().rotate(p) + x.translation());
  CHECK(act(x, p) == x * p);
  const Vector2<T> xy = (x * y) * p, x_y = x * (y * p);
  CHECK(std::abs(xy[0] - x_y[0]) <= 16 * e);
  CHECK(std::abs(xy[1] - x_y[1]) <= 16 * e);
  const Vector2<T> back = x.inverse() * (x * p);
  CHECK(std::abs(back[0] - p[0]) <= 16 * e);
  CHECK(std::abs(back[1] - p[1]) <= 16 * e);
  CHECK(Transform2D<T>::identity() == Transform2D<T>{});
  // The homogeneous matrix, and its product is the composition's.
  const Matrix3<T> m = x.to_matrix();
  CHECK(m(2, 0) == 0);
  CHECK(m(2, 1) == 0);
  CHECK(m(2, 2) == 1);
  CHECK(m(0, 2) == 1);
  CHECK(m(1, 2) == -2);
  CHECK(diff(to_l(x.to_matrix() * y.to_matrix()), to_l((x * y).to_matrix())) <= 8 * e);
  CHECK(Transform2D<T>::from_matrix(m) ==
        Transform2D<T>(Rotation2D<T>::from_matrix(Matrix2<T>{m(0, 0), m(0, 1), m(1, 0), m(1, 1)}),
                       Vector2<T>{1, -2}));
  // Casts: to double and back.
  const Transform2D<double> xd = x.template cast<double>();
  CHECK(std::abs(xd.translation()[0] - 1) == 0);
  CHECK(Transform2D<T>(xd).translation() == x.translation());
  CHECK(x.template cast<T>() == x);
  // Eigen.
  const Eigen::Transform<T, 2, Eigen::Isometry> iso = x.to_eigen();
  const Eigen::Matrix<T, 2, 1> pe = iso * p.to_eigen();
  CHECK(std::abs(pe[0] - (x * p)[0]) <= 4 * e * 5);
  CHECK(std::abs(pe[1] - (x * p)[1]) <= 4 * e * 5);
  const Transform2D<T> fe = Transform2D<T>::from_eigen(iso);
  CHECK(std::abs(fe.rotation().angle() - T(0.5)) <= 2 * e);
  CHECK(fe.translation() == x.translation());
  CHECK((x * p.to_eigen()) == (x * p).to_eigen());
  // The tangent's Eigen form and operators.
  const se2::Tangent<T> t{{T(1), T(2)}, T(3)};
  const Eigen::Matrix<T, 3, 1> te = t.to_eigen();
  CHECK(te == Eigen::Matrix<T, 3, 1>(1, 2, 3));
  CHECK(se2::Tangent<T>::from_eigen(te) == t);
  CHECK(t + t == t * T(2));
  CHECK(T(2) * t - t == t);
  CHECK(-t == se2::Tangent<T>{{T(-1), T(-2)}, T(-3)});
  CHECK(t.squared_norm() == 14);
  CHECK(Matrix3<T>::identity() * t == t);
  CHECK(se2::exp(te) == se2::exp(t));
  CHECK(se2::plus(x, te) == se2::plus(x, t));
  CHECK(se2::right_jacobian(te) == se2::right_jacobian(t));
}

TEMPLATE_TEST_CASE("SE(2) Exp, Log and Jacobians agree in constant evaluation and at run time",
                   "[se2][constexpr]", float, double, long double) {
  using T = TestType;
  constexpr se2::Tangent<T> tau{{T(0.5), T(-1)}, T(0.9)};
  constexpr Transform2D<T> x = se2::exp(tau);
  constexpr Matrix3<T> jr = se2::right_jacobian(tau);
  constexpr se2::Tangent<T> l = se2::log(x);
  const se2::Tangent<T> r{{runtime(tau.linear[0]), runtime(tau.linear[1])}, runtime(tau.angular)};
  const T e = test::eps<T>;
  const Transform2D<T> xr = se2::exp(r);
  CHECK(diff(to_l(x.to_matrix()), to_l(xr.to_matrix())) <= 4 * e);
  CHECK(diff(to_l(jr), to_l(se2::right_jacobian(r))) <= 4 * e);
  CHECK(diff(to_l(l), to_l(se2::log(xr))) <= 8 * e);
}

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEMPLATE_TEST_CASE("B117: SE(2) is exact at zero", "[bad_input][B117]", float, double,
                   long double) {
  using T = TestType;
  const T z = bad_input::runtime(T(0));
  const se2::Tangent<T> zero{{z, -z}, z};
  const Matrix3<T> i3 = Matrix3<T>::identity();
  CHECK(se2::exp(zero) == Transform2D<T>::identity());
  CHECK(se2::log(Transform2D<T>::identity()) == se2::Tangent<T>{});
  CHECK(se2::right_jacobian(zero) == i3);
  CHECK(se2::left_jacobian(zero) == i3);
  CHECK(se2::right_jacobian_inverse(zero) == i3);
  CHECK(se2::left_jacobian_inverse(zero) == i3);
  STATIC_REQUIRE(se2::exp(se2::Tangent<T>{}) == Transform2D<T>::identity());
  STATIC_REQUIRE(se2::right_jacobian(se2::Tangent<T>{}) == Matrix3<T>::identity());
  // minus(x, x) is exactly 0 (x^-1 x has a zero translation and angle): its Jacobians are
  // exactly I and -I.
  const Transform2D<T> x{Rotation2D<T>::from_angle(T(0.7)), Vector2<T>{T(3), T(-1)}};
  CHECK(se2::minus(x, x) == se2::Tangent<T>{});
  const auto mj = se2::minus_jacobians(x, x);
  CHECK(mj.a == i3);
  CHECK(mj.b == -i3);
}

TEMPLATE_TEST_CASE("B118: NaN in an SE(2) tangent or pose gives NaN", "[bad_input][B118]", float,
                   double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  // Every entry of the top two rows NaN; the bottom row is (0, 0, 1) by structure.
  auto nan_rows = [](const Matrix3<T>& m) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (!(m(2, c) == (c == 2 ? 1 : 0))) return false;
    }
    return std::isnan(m(0, 2)) && std::isnan(m(1, 2));
  };
  const se2::Tangent<T> ta{{T(1), T(2)}, n};
  CHECK(nan_rows(se2::right_jacobian(ta)));
  CHECK(nan_rows(se2::left_jacobian(ta)));
  CHECK(nan_rows(se2::right_jacobian_inverse(ta)));
  CHECK(nan_rows(se2::left_jacobian_inverse(ta)));
  const Transform2D<T> x = se2::exp(ta);
  CHECK(std::isnan(x.rotation().real()));
  CHECK(std::isnan(x.translation()[0]));
  CHECK(std::isnan(x.translation()[1]));
  // A NaN linear part: the translation NaN, the rotation kept.
  const Transform2D<T> y = se2::exp(se2::Tangent<T>{{n, T(0)}, T(0.5)});
  CHECK(y.rotation() == Rotation2D<T>::from_angle(T(0.5)));
  CHECK(std::isnan(y.translation()[0]));
  CHECK(std::isnan(y.translation()[1]));
  // A NaN rotation or translation: Log all NaN, or the linear part NaN.
  const se2::Tangent<T> l = se2::log(Transform2D<T>(Rotation2D<T>::from_complex(n, 0), {}));
  for (std::size_t i = 0; i < 3; ++i) CHECK(std::isnan(l[i]));
  const se2::Tangent<T> lt =
      se2::log(Transform2D<T>(Rotation2D<T>::from_angle(T(1)), Vector2<T>{n, T(0)}));
  CHECK(std::isnan(lt[0]));
  CHECK(std::isnan(lt[1]));
  CHECK(lt[2] == Rotation2D<T>::from_angle(T(1)).angle());
  CHECK(std::isnan(se2::adjoint(Transform2D<T>(Rotation2D<T>::from_complex(n, 0), {}))(0, 0)));
}

TEMPLATE_TEST_CASE("B119: the SE(2) half turn has a finite Log, angle +pi", "[bad_input][B119]",
                   float, double, long double) {
  using T = TestType;
  const T pi = hamilton::math::pi<T>;
  const T e = test::eps<T>;
  // (-1, +0) and (-1, -0) both give +pi, never -pi; V^-1 = [0 pi/2; -pi/2 0] to rounding.
  for (const T im : {T(0), -T(0)}) {
    const Transform2D<T> x{Rotation2D<T>::unchecked(T(-1), bad_input::runtime(im)),
                           Vector2<T>{T(1), T(2)}};
    const se2::Tangent<T> l = se2::log(x);
    CHECK(l.angular == pi);
    CHECK(std::abs(l.linear[0] - pi) <= 4 * e);
    CHECK(std::abs(l.linear[1] + pi / 2) <= 4 * e);
    const Transform2D<T> back = se2::exp(l);
    CHECK(diff(to_l(back.to_matrix()), to_l(x.to_matrix())) <= 16 * e);
  }
  // Just below the half turn (the angle rounds to -pi): +pi too.
  const se2::Tangent<T> below = se2::log(Transform2D<T>(
      Rotation2D<T>::unchecked(T(-1), -bad_input::denorm_v<T>), Vector2<T>{T(1), T(2)}));
  CHECK(below.angular == pi);
  // The Jacobians at pi are finite; the inverses' d = (pi/2) cot(pi/2) is 0 to rounding.
  const Matrix3<T> ji = se2::right_jacobian_inverse(se2::Tangent<T>{{T(1), T(2)}, pi});
  CHECK(std::abs(ji(0, 0)) <= 2 * e);
  CHECK(std::abs(ji(0, 1) + pi / 2) <= 2 * e);
}

TEMPLATE_TEST_CASE("B120: SE(2) at |theta| = 2 pi, huge and infinite angles", "[bad_input][B120]",
                   float, double) {
  using T = TestType;
  const T two_pi = 2 * hamilton::math::pi<T>;
  // At 2 pi (Jr singular) the inverse's d = pi cot(pi) is huge: about 1 / eps, finite.
  const Matrix3<T> ji = se2::right_jacobian_inverse(se2::Tangent<T>{{T(1), T(0)}, two_pi});
  CHECK(std::isfinite(ji(0, 0)));
  CHECK(std::abs(ji(0, 0)) >= T(1) / (8 * test::eps<T>));
  // A huge angle whose square is finite: the rotation reduced as from_angle, V and the
  // Jacobians' entries finite and small (sin t / t, (1 - cos t) / t -> 0).
  const T big = T(1e15);
  const se2::Tangent<T> tb{{T(1), T(1)}, big};
  const Transform2D<T> x = se2::exp(tb);
  CHECK(x.rotation() == Rotation2D<T>::from_angle(big));
  CHECK(std::abs(x.translation()[0]) <= T(4e-15));
  const Matrix3<T> jr = se2::right_jacobian(tb);
  for (std::size_t i = 0; i < 9; ++i) CHECK(std::isfinite(jr.data()[i]));
  // theta^2 overflows (and an infinite angle): the rotation as from_angle (all NaN for inf),
  // the translation NaN.
  const T huge = bad_input::runtime(std::numeric_limits<T>::max() / T(2));
  const Transform2D<T> xh = se2::exp(se2::Tangent<T>{{T(1), T(1)}, huge});
  CHECK(xh.rotation() == Rotation2D<T>::from_angle(huge));
  CHECK(std::isnan(xh.translation()[0]));
  const Transform2D<T> xi = se2::exp(se2::Tangent<T>{{T(1), T(1)}, bad_input::inf_v<T>()});
  CHECK(std::isnan(xi.rotation().real()));
  CHECK(std::isnan(xi.translation()[0]));
}

TEMPLATE_TEST_CASE("B121: Transform2D from a degenerate matrix", "[bad_input][B121]", float,
                   double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  // A zero (or reflection) block gives the identity rotation (Rotation2D::from_matrix), the
  // translation from the last column; NaN gives a NaN rotation.
  const Transform2D<T> z = Transform2D<T>::from_matrix(Matrix3<T>{0, 0, 5, 0, 0, 6, 0, 0, 0});
  CHECK(z.rotation() == Rotation2D<T>{});
  CHECK(z.translation() == Vector2<T>{5, 6});
  const Transform2D<T> r = Transform2D<T>::from_matrix(Matrix3<T>{1, 0, 1, 0, -1, 2, 0, 0, 1});
  CHECK(r.rotation() == Rotation2D<T>{});
  const Transform2D<T> nn = Transform2D<T>::from_matrix(Matrix3<T>{n, 0, 1, 0, 1, 2, 0, 0, 1});
  CHECK(std::isnan(nn.rotation().real()));
  CHECK(std::isnan(nn.rotation().imag()));
  CHECK(nn.translation() == Vector2<T>{1, 2});
  // The bottom row is not read; a scaled rotation block gives its rotation.
  const Transform2D<T> s = Transform2D<T>::from_matrix(Matrix3<T>{0, -3, 1, 3, 0, 2, 7, 7, 7});
  CHECK(s.rotation() == Rotation2D<T>::from_complex(0, 1));
}

// The typed property suite of every group (tests/lie_group_properties.hpp).
#include "lie_group_properties.hpp"
HAMILTON_LIE_GROUP_PROPERTIES(se2, hamilton::Vector2, 2, 1)
