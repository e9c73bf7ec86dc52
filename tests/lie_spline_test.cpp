// hamilton/lie_spline.hpp: LieSpline, the cumulative cubic B-spline on SO(3), SE(3), SE(2) and
// Sim(3), in float and double, against independent truths:
// - its values against the matrix form in long double on Eigen: the control points'
//   homogeneous matrices times matrix exponentials (lie_test::expm, scaling and squaring) of
//   B_j hat(W_j), with the cumulative basis summed here from the ordinary B-spline basis;
//   at the knots against the hand-derived x_i Exp(5/6 W1) Exp(1/6 W2);
// - the body velocity and acceleration against Richardson-extrapolated long-double central
//   differences of the long-double spline's values (through minus);
// - C^2 continuity: the left and right limits at every interior knot;
// - on a one-parameter subgroup Exp(s tau) the spline is Exp(b(t) tau) with b the scalar
//   cubic B-spline of the s values (its basis written here), velocity b' tau, acceleration
//   b'' tau;
// - the ends of the range, and the degenerate input (rows B151-B156 of
//   docs/degenerate-input.md).
// This file defines HAMILTON_ASSERT before including hamilton, as config_test.cpp does, to
// count failed preconditions instead of aborting (rows B151, B152).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace {
int failures = 0;
std::string last;
}  // namespace

#define HAMILTON_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0) : static_cast<void>((++failures, last = (message))))

#include <Eigen/Core>
#include <hamilton/hamilton.hpp>

#include "bad_input_support.hpp"
#include "lie_group_properties.hpp"
#include "support.hpp"

namespace {
using lie_test::coords;
using lie_test::Elem;
using lie_test::expm;
using lie_test::Grp;
using lie_test::max_abs;
using lie_test::max_diff;
using lie_test::Tan;
using lie_test::tangent;
using lie_test::to_eigen_l;
using lie_test::VL;
using L = long double;

template <class F>
int failures_of(F f) {
  failures = 0;
  last.clear();
  f();
  return failures;
}

// The groups: the descriptor, where the rotation part is in the tangent, and how many
// constant rows (the homogeneous [0 .. 0 1]) end to_matrix().
struct SO3 {
  using G = hamilton::so3::Group;
  static constexpr int rot_begin = 0, rot_size = 3, fixed_rows = 0;
  static constexpr const char* name = "SO(3)";
};
struct SE3 {
  using G = hamilton::se3::Group;
  static constexpr int rot_begin = 3, rot_size = 3, fixed_rows = 1;
  static constexpr const char* name = "SE(3)";
};
struct SE2 {
  using G = hamilton::se2::Group;
  static constexpr int rot_begin = 2, rot_size = 1, fixed_rows = 1;
  static constexpr const char* name = "SE(2)";
};
struct Sim3 {
  using G = hamilton::sim3::Group;
  static constexpr int rot_begin = 3, rot_size = 3, fixed_rows = 1;
  static constexpr const char* name = "Sim(3)";
};

template <class Ops, class T>
using Spline = hamilton::LieSpline<Grp<Ops>, T>;

template <class T>
const char* type_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

// Measured errors, printed for the record (docs/interpolation.md quotes them).
void record(const char* what, const char* group, const char* type, L err_eps) {
  std::printf("lie_spline %-28s %-6s %-6s max %.3Lg eps\n", what, group, type, err_eps);
}

// A tangent of rotation angle `angle` (uniform direction), other coordinates standard
// normal times `scale`.
template <class Ops>
VL<Ops> random_coords(std::mt19937_64& g, L angle, L scale) {
  std::normal_distribution<double> normal(0, 1);
  VL<Ops> v;
  for (int k = 0; k < lie_test::dof<Ops>; ++k) v[k] = scale * L(normal(g));
  auto r = v.template segment<Ops::rot_size>(Ops::rot_begin);
  for (int k = 0; k < Ops::rot_size; ++k) r[k] = L(normal(g));
  r *= angle / r.norm();
  return v;
}

// n control points: x_0 = Exp(a random tangent), x_(k+1) = x_k Exp(d_k) with rotation
// angles of d_k in [0.3, 1.2], built in long double and rounded to T.
template <class Ops, class T>
std::vector<Elem<Ops, T>> control_points(std::mt19937_64& g, std::size_t n) {
  using G = Grp<Ops>;
  std::uniform_real_distribution<double> angle(0.3, 1.2);
  std::vector<Elem<Ops, T>> out;
  Elem<Ops, L> x = G::exp(tangent<Ops, L>(random_coords<Ops>(g, 2, 1)));
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(x.template cast<T>());
    x = G::plus(x, tangent<Ops, L>(random_coords<Ops>(g, L(angle(g)), L(0.7))));
  }
  return out;
}

template <class Ops, class T>
std::vector<Elem<Ops, L>> to_l(const std::vector<Elem<Ops, T>>& xs) {
  std::vector<Elem<Ops, L>> out;
  for (const auto& x : xs) out.push_back(x.template cast<L>());
  return out;
}

// The ordinary uniform cubic B-spline basis b_0 .. b_3 at u and its derivatives in u.
std::array<L, 4> basis(L u) {
  return {(1 - u) * (1 - u) * (1 - u) / 6, (3 * u * u * u - 6 * u * u + 4) / 6,
          (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, u * u * u / 6};
}
std::array<L, 4> basis_d(L u) {
  return {-(1 - u) * (1 - u) / 2, (3 * u * u - 4 * u) / 2, (-3 * u * u + 2 * u + 1) / 2, u * u / 2};
}
std::array<L, 4> basis_dd(L u) { return {1 - u, 3 * u - 2, 1 - 3 * u, u}; }

// The matrix form of segment i at u, in long double: M(x_i) prod_j expm(B_j hat(W_j)),
// with B_j = sum_(l >= j) b_l.
template <class Ops>
auto matrix_form(const std::vector<Elem<Ops, L>>& p, std::size_t i, L u) {
  using G = Grp<Ops>;
  const auto b = basis(u);
  auto m = to_eigen_l(p[i].to_matrix());
  for (std::size_t j = 1; j <= 3; ++j) {
    L cumulative = 0;
    for (std::size_t l = j; l < 4; ++l) cumulative += b[l];
    const auto w = G::minus(p[i + j], p[i + j - 1]);
    m = (m * expm((cumulative * to_eigen_l(G::hat(w))).eval())).eval();
  }
  return m;
}

template <class Ops, class T>
bool all_nan(const Elem<Ops, T>& x) {
  const auto m = to_eigen_l(x.to_matrix());
  for (int r = 0; r < m.rows() - Ops::fixed_rows; ++r)
    for (int c = 0; c < m.cols(); ++c)
      if (!std::isnan(m(r, c))) return false;
  return true;
}
template <class Ops, class T>
bool all_nan(const Tan<Ops, T>& v) {
  return coords<Ops, T>(v).array().isNaN().all();
}
template <class Ops, class T>
bool all_nan(const hamilton::LieSplineState<Grp<Ops>, T>& s) {
  return all_nan<Ops, T>(s.value) && all_nan<Ops, T>(s.velocity) && all_nan<Ops, T>(s.acceleration);
}
template <class Ops, class T>
bool all_finite(const hamilton::LieSplineState<Grp<Ops>, T>& s) {
  return to_eigen_l(s.value.to_matrix()).array().isFinite().all() &&
         coords<Ops, T>(s.velocity).array().isFinite().all() &&
         coords<Ops, T>(s.acceleration).array().isFinite().all();
}
template <class Ops, class T>
bool same(const hamilton::LieSplineState<Grp<Ops>, T>& a,
          const hamilton::LieSplineState<Grp<Ops>, T>& b) {
  return a.value == b.value && a.velocity == b.velocity && a.acceleration == b.acceleration;
}

// --- Values --------------------------------------------------------------------------
// t0 = 0.5, dt = 0.25 (exact), 7 control points: 4 segments on [0.5, 1.5].
template <class Ops, class T>
void check_values(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  for (int trial = 0; trial < 8; ++trial) {
    const auto p = control_points<Ops, T>(g, 7);
    const auto pl = to_l<Ops, T>(p);
    const T t0 = T(0.5), dt = T(0.25);
    const Spline<Ops, T> s(p, t0, dt);
    REQUIRE(s.valid());
    CHECK(s.t_min() == T(0.5));
    CHECK(s.t_max() == T(1.5));
    L worst = 0, worst_knot = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      for (const L u : {L(0), L(0.125), L(0.375), L(0.5), L(0.8125)}) {
        const T t = t0 + (T(i) + T(u)) * dt;  // exact
        const auto ref = matrix_form<Ops>(pl, i, u);
        const L err = max_diff(s(t).to_matrix(), ref) / std::max(L(1), max_abs(ref));
        worst = std::max(worst, err / L(test::eps<T>));
        CHECK(err <= L(16) * L(test::eps<T>));
      }
    }
    // At the knots t0 + k dt, k = 0 .. 4 (the last is t_max, segment 3 at u = 1): the
    // hand-derived x_k Exp(5/6 W1) Exp(1/6 W2), W1 = x_(k+1) (-) x_k, W2 = x_(k+2) (-) x_(k+1).
    for (std::size_t k = 0; k <= 4; ++k) {
      const T t = t0 + T(k) * dt;
      const auto w1 = to_eigen_l(G::hat(G::minus(pl[k + 1], pl[k])));
      const auto w2 = to_eigen_l(G::hat(G::minus(pl[k + 2], pl[k + 1])));
      const auto ref = (to_eigen_l(pl[k].to_matrix()) * expm((w1 * L(5) / L(6)).eval()) *
                        expm((w2 / L(6)).eval()))
                           .eval();
      const L err = max_diff(s(t).to_matrix(), ref) / std::max(L(1), max_abs(ref));
      worst_knot = std::max(worst_knot, err / L(test::eps<T>));
      CHECK(err <= L(16) * L(test::eps<T>));
    }
    // The spline does not interpolate: x(t0) is not x_0 (W1 is a turn of at least 0.3).
    CHECK(lie_test::distance<Ops, T>(s(t0), p[0]) > L(0.2));
    if (trial == 0) {
      record("value vs matrix form", Ops::name, type_name<T>(), worst);
      record("value at knots vs 5/6, 1/6", Ops::name, type_name<T>(), worst_knot);
    }
  }
}

// --- Derivatives ---------------------------------------------------------------------
// Richardson extrapolation of an even series in h: levels h, h/2, .., h/2^(n-1).
template <class F>
auto richardson(const F& f, L h, int n) {
  std::vector<decltype(f(h))> r;
  for (int k = 0; k < n; ++k) r.push_back(f(std::ldexp(h, -k)));
  for (int level = 1; level < n; ++level) {
    const L c = std::ldexp(L(1), 2 * level);
    for (int k = n - 1; k >= level; --k)
      r[std::size_t(k)] = ((c * r[std::size_t(k)] - r[std::size_t(k - 1)]) / (c - 1)).eval();
  }
  return r.back();
}

template <class Ops, class T>
void check_derivatives(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  L worst_w = 0, worst_a = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto p = control_points<Ops, T>(g, 7);
    const T t0 = T(-1), dt = T(0.25);
    const Spline<Ops, T> s(p, t0, dt);
    const Spline<Ops, L> sl(to_l<Ops, T>(p), L(t0), L(dt));
    for (std::size_t i = 0; i < 4; ++i) {
      for (const L u : {L(0.125), L(0.375), L(0.5), L(0.6875), L(0.875)}) {
        const L t = L(t0) + (L(i) + u) * L(dt);  // exact in T and L; t +- h too
        const auto x = sl(t);
        const auto d1 = [&](L h) {
          return (coords<Ops, L>(G::minus(sl(t + h), sl(t - h))) / (2 * h)).eval();
        };
        const auto d2 = [&](L h) {
          return ((coords<Ops, L>(G::minus(sl(t + h), x)) +
                   coords<Ops, L>(G::minus(sl(t - h), x))) /
                  (h * h))
              .eval();
        };
        // Steps dt/8 .. dt/128: the truncation error (h^10) is below the rounding of the
        // long-double values (about 50 eps of long double, which the second difference
        // amplifies by (8 * 16)^2 / (dt^2 ...): the references are good to about 1e-15 for
        // the velocity and 7e-14 for the acceleration (relative), measured by varying the
        // steps and the levels.
        const L h = L(dt) / 8;
        const VL<Ops> w_ref = richardson(d1, h, 5);
        const VL<Ops> a_ref = richardson(d2, h, 5);
        const auto st = s.evaluate(T(t));
        CHECK(s.velocity(T(t)) == st.velocity);
        CHECK(s.acceleration(T(t)) == st.acceleration);
        CHECK(s.value(T(t)) == st.value);
        const L ew = (coords<Ops, T>(st.velocity) - w_ref).cwiseAbs().maxCoeff() /
                     std::max(L(1), w_ref.cwiseAbs().maxCoeff());
        const L ea = (coords<Ops, T>(st.acceleration) - a_ref).cwiseAbs().maxCoeff() /
                     std::max(L(1), a_ref.cwiseAbs().maxCoeff());
        worst_w = std::max(worst_w, ew / L(test::eps<T>));
        worst_a = std::max(worst_a, ea / L(test::eps<T>));
        CHECK(ew <= L(32) * L(test::eps<T>));
        CHECK(ea <= std::max(L(64) * L(test::eps<T>), L(1.5e-13)));
      }
    }
  }
  record("velocity vs differences", Ops::name, type_name<T>(), worst_w);
  record("acceleration vs differences", Ops::name, type_name<T>(), worst_a);
}

// --- C^2 continuity ------------------------------------------------------------------
// At each interior knot t_k: the left limit (segment k - 1 at u = 1, a one-segment spline
// of points k - 1 .. k + 2 ending at t_k) against the right (segment k at u = 0).
template <class Ops, class T>
void check_continuity(std::uint64_t salt) {
  using S = Spline<Ops, T>;
  auto g = test::rng(salt);
  L worst_x = 0, worst_w = 0, worst_a = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto p = control_points<Ops, T>(g, 8);
    const std::span<const Elem<Ops, T>> ps(p);
    const T t0 = T(2), dt = T(0.5);
    const S s(p, t0, dt);
    for (std::size_t k = 1; k < 5; ++k) {
      const T tk = t0 + T(k) * dt;
      const auto left = S::evaluate(ps.subspan(k - 1, 4), tk - dt, dt, tk);
      const auto right = S::evaluate(ps.subspan(k, 4), tk, dt, tk);
      // The spline itself takes the right limit at the knot.
      CHECK(same<Ops, T>(s.evaluate(tk), right));
      const L ex = max_diff(left.value.to_matrix(), right.value.to_matrix()) /
                   std::max(L(1), max_abs(right.value.to_matrix()));
      const VL<Ops> wr = coords<Ops, T>(right.velocity), ar = coords<Ops, T>(right.acceleration);
      const L ew = (coords<Ops, T>(left.velocity) - wr).cwiseAbs().maxCoeff() /
                   std::max(L(1), wr.cwiseAbs().maxCoeff());
      const L ea = (coords<Ops, T>(left.acceleration) - ar).cwiseAbs().maxCoeff() /
                   std::max(L(1), ar.cwiseAbs().maxCoeff());
      worst_x = std::max(worst_x, ex / L(test::eps<T>));
      worst_w = std::max(worst_w, ew / L(test::eps<T>));
      worst_a = std::max(worst_a, ea / L(test::eps<T>));
      CHECK(ex <= L(16) * L(test::eps<T>));
      // The derivatives' limits run the same operations on the same W_j (B1' = B1'' = 0 at
      // u = 1 on the left, B3 = B3' = 0 at u = 0 on the right): equal to rounding (measured: 0).
      CHECK(ew <= L(4) * L(test::eps<T>));
      CHECK(ea <= L(4) * L(test::eps<T>));
    }
  }
  record("knot jump: value", Ops::name, type_name<T>(), worst_x);
  record("knot jump: velocity", Ops::name, type_name<T>(), worst_w);
  record("knot jump: acceleration", Ops::name, type_name<T>(), worst_a);
}

// --- A one-parameter subgroup --------------------------------------------------------
template <class Ops, class T>
void check_subgroup(std::uint64_t salt) {
  using G = Grp<Ops>;
  auto g = test::rng(salt);
  std::uniform_real_distribution<double> step(-1, 1);
  L worst_x = 0, worst_w = 0, worst_a = 0;
  for (int trial = 0; trial < 8; ++trial) {
    // tau of rotation angle 0.8 and |s_(k+1) - s_k| <= 1, so every W_j is (s_(k+1) - s_k) tau
    // (an angle below pi: minus returns it).
    const VL<Ops> tau = random_coords<Ops>(g, L(0.8), L(1));
    std::vector<L> sv{L(step(g))};
    for (int k = 1; k < 7; ++k) sv.push_back(sv.back() + L(step(g)));
    std::vector<Elem<Ops, T>> p;
    for (const L sk : sv) p.push_back(G::exp(tangent<Ops, T>(tau * sk)));
    const T t0 = T(0), dt = T(0.125);
    const Spline<Ops, T> s(p, t0, dt);
    // The control points are rounded to T, so each W_j = Log(x_k^-1 x_(k+1)) is known to
    // about eps m, m the largest |x_k^-1| |x_(k+1)| (largest entries; 1 for rotations, the
    // squared translations and the scale ratios of poses and similarities): the velocity to
    // eps m / dt, the acceleration to eps m / dt^2. The errors below are relative to those
    // scales.
    L m = 1;
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
      m = std::max(m, max_abs(p[k].inverse().to_matrix()) * max_abs(p[k + 1].to_matrix()));
    for (std::size_t i = 0; i < 4; ++i) {
      for (const L u : {L(0), L(0.25), L(0.5), L(0.75), L(1)}) {
        const auto b = basis(u), bd = basis_d(u), bdd = basis_dd(u);
        L bt = 0, bdt = 0, bddt = 0;
        for (std::size_t l = 0; l < 4; ++l) {
          bt += b[l] * sv[i + l];
          bdt += bd[l] * sv[i + l] / L(dt);
          bddt += bdd[l] * sv[i + l] / (L(dt) * L(dt));
        }
        const T t = t0 + (T(i) + T(u)) * dt;
        const auto st = s.evaluate(t);
        const auto ref = expm((bt * to_eigen_l(G::hat(tangent<Ops, L>(tau)))).eval());
        const L ex = max_diff(st.value.to_matrix(), ref) / std::max(L(1), max_abs(ref));
        const VL<Ops> w_ref = tau * bdt, a_ref = tau * bddt;
        const L ew = (coords<Ops, T>(st.velocity) - w_ref).cwiseAbs().maxCoeff() / (m / L(dt));
        const L ea =
            (coords<Ops, T>(st.acceleration) - a_ref).cwiseAbs().maxCoeff() / (m / (L(dt) * L(dt)));
        worst_x = std::max(worst_x, ex / L(test::eps<T>));
        worst_w = std::max(worst_w, ew / L(test::eps<T>));
        worst_a = std::max(worst_a, ea / L(test::eps<T>));
        CHECK(ex <= L(16) * L(test::eps<T>));
        CHECK(ew <= L(8) * L(test::eps<T>));
        CHECK(ea <= L(8) * L(test::eps<T>));
      }
    }
  }
  record("subgroup: value", Ops::name, type_name<T>(), worst_x);
  record("subgroup: velocity", Ops::name, type_name<T>(), worst_w);
  record("subgroup: acceleration", Ops::name, type_name<T>(), worst_a);
}

}  // namespace

TEMPLATE_TEST_CASE("LieSpline values against the matrix form, and at the knots", "[lie_spline]",
                   float, double) {
  check_values<SO3, TestType>(301);
  check_values<SE3, TestType>(302);
  check_values<SE2, TestType>(303);
  check_values<Sim3, TestType>(304);
}

TEMPLATE_TEST_CASE("LieSpline velocity and acceleration against central differences",
                   "[lie_spline]", float, double) {
  check_derivatives<SO3, TestType>(311);
  check_derivatives<SE3, TestType>(312);
  check_derivatives<SE2, TestType>(313);
  check_derivatives<Sim3, TestType>(314);
}

TEMPLATE_TEST_CASE("LieSpline is C2 across its knots", "[lie_spline]", float, double) {
  check_continuity<SO3, TestType>(321);
  check_continuity<SE3, TestType>(322);
  check_continuity<SE2, TestType>(323);
  check_continuity<Sim3, TestType>(324);
}

TEMPLATE_TEST_CASE("LieSpline on a one-parameter subgroup is the scalar cubic B-spline",
                   "[lie_spline]", float, double) {
  check_subgroup<SO3, TestType>(331);
  check_subgroup<SE3, TestType>(332);
  check_subgroup<SE2, TestType>(333);
  check_subgroup<Sim3, TestType>(334);
}

TEST_CASE("LieSpline's bracket is so3::bracket and se3::bracket", "[lie_spline]") {
  auto g = test::rng(341);
  for (int trial = 0; trial < 16; ++trial) {
    const auto a = tangent<SO3, double>(random_coords<SO3>(g, 1, 1));
    const auto b = tangent<SO3, double>(random_coords<SO3>(g, 2, 1));
    const auto d =
        hamilton::LieSpline<SO3::G, double>::bracket(a, b) - hamilton::so3::bracket(a, b);
    CHECK(coords<SO3, double>(d).cwiseAbs().maxCoeff() <= 4 * test::eps<double>);
    const auto x = tangent<SE3, double>(random_coords<SE3>(g, 1, 1));
    const auto y = tangent<SE3, double>(random_coords<SE3>(g, 2, 1));
    const auto e =
        hamilton::LieSpline<SE3::G, double>::bracket(x, y) - hamilton::se3::bracket(x, y);
    CHECK(coords<SE3, double>(e).cwiseAbs().maxCoeff() <= 8 * test::eps<double>);
  }
}

// --- Degenerate input ----------------------------------------------------------------
using namespace bad_input;

namespace {
template <class Ops, class T>
void check_too_few() {
  using S = Spline<Ops, T>;
  auto g = test::rng(351);
  const auto p = control_points<Ops, T>(g, 3);
  for (std::size_t n = 0; n < 4; ++n) {
    S s;
    CHECK(failures_of([&] { s = S(std::span(p).first(n), T(0), T(1)); }) == 1);
    CHECK(last == "LieSpline: at least 4 control points");
    CHECK_FALSE(s.valid());
    CHECK(s.t_max() == T(0));
    CHECK(all_nan<Ops, T>(s.evaluate(T(0))));
    CHECK(all_nan<Ops, T>(s.value(T(0.5))));
    CHECK(all_nan<Ops, T>(s.velocity(T(0.5))));
    CHECK(all_nan<Ops, T>(s.acceleration(T(0.5))));
  }
  S d;
  CHECK(failures_of([&] { d = S(); }) == 0);
  CHECK_FALSE(d.valid());
  CHECK(all_nan<Ops, T>(d.evaluate(T(0))));
}

template <class Ops, class T>
void check_bad_timing() {
  using S = Spline<Ops, T>;
  auto g = test::rng(352);
  const auto p = control_points<Ops, T>(g, 5);
  const T nan = nan_v<T>(), inf = inf_v<T>();
  const std::array<std::array<T, 2>, 7> timings = {{{T(0), T(0)},
                                                    {T(0), T(-1)},
                                                    {T(0), nan},
                                                    {T(0), inf},
                                                    {nan, T(1)},
                                                    {inf, T(1)},
                                                    {-inf, T(1)}}};
  for (const auto& [t0, dt] : timings) {
    S s;
    CHECK(failures_of([&] { s = S(p, t0, dt); }) == 1);
    CHECK(last == "LieSpline: t0 must be finite and dt finite and > 0");
    CHECK_FALSE(s.valid());
    for (const T t : {T(0), T(1), T(100)}) CHECK(all_nan<Ops, T>(s.evaluate(t)));
    CHECK(all_nan<Ops, T>(S::evaluate(p, t0, dt, T(0))));
  }
  // A valid spline from the span function too: no assertion there.
  CHECK(failures_of([&] { static_cast<void>(S::evaluate(p, T(0), T(-1), T(0))); }) == 0);
}

template <class Ops, class T>
void check_outside() {
  using S = Spline<Ops, T>;
  auto g = test::rng(353);
  const auto p = control_points<Ops, T>(g, 6);
  const S s(p, T(1), T(0.5));
  REQUIRE(s.t_max() == T(2.5));
  const auto lo = s.evaluate(T(1)), hi = s.evaluate(T(2.5));
  CHECK(all_finite<Ops, T>(lo));
  CHECK(all_finite<Ops, T>(hi));
  for (const T t : {T(0.999), T(0), T(-1e30), -inf_v<T>(), -hamilton::math::constants<T>::max()})
    CHECK(same<Ops, T>(s.evaluate(t), lo));
  for (const T t : {T(2.501), T(3), T(1e30), inf_v<T>(), hamilton::math::constants<T>::max()})
    CHECK(same<Ops, T>(s.evaluate(t), hi));
  // The ends are the segments' own: t_min is segment 0 at u = 0, t_max segment 2 at u = 1.
  const std::span<const Elem<Ops, T>> ps(p);
  CHECK(same<Ops, T>(lo, S::evaluate(ps.first(4), T(1), T(0.5), T(1))));
  CHECK(same<Ops, T>(hi, S::evaluate(ps.subspan(2, 4), T(2), T(0.5), T(2.5))));
  // Inside and close to the ends, the spline moves: not clamped there.
  CHECK_FALSE(s.value(T(1.01)) == lo.value);
  CHECK_FALSE(s.value(T(2.49)) == hi.value);
}

template <class Ops, class T>
void check_nan_t() {
  using S = Spline<Ops, T>;
  auto g = test::rng(354);
  const auto p = control_points<Ops, T>(g, 5);
  const S s(p, T(0), T(1));
  CHECK(failures_of([&] { CHECK(all_nan<Ops, T>(s.evaluate(nan_v<T>()))); }) == 0);
  CHECK(all_nan<Ops, T>(s.value(nan_v<T>())));
  CHECK(all_nan<Ops, T>(S::evaluate(p, T(0), T(1), nan_v<T>())));
}

template <class Ops, class T>
void check_nan_point() {
  using G = Grp<Ops>;
  using S = Spline<Ops, T>;
  auto g = test::rng(355);
  auto p = control_points<Ops, T>(g, 9);  // segments 0 .. 5
  const S clean(p, T(0), T(1));
  p[4] = G::plus(p[4], Tan<Ops, T>{} * nan_v<T>());
  REQUIRE(all_nan<Ops, T>(p[4]));
  const S s(p, T(0), T(1));
  for (const T u : {T(0), T(0.5)}) {
    CHECK(same<Ops, T>(s.evaluate(u), clean.evaluate(u)));                // segment 0
    CHECK(same<Ops, T>(s.evaluate(T(5) + u), clean.evaluate(T(5) + u)));  // segment 5
    for (int i = 1; i <= 4; ++i) CHECK(all_nan<Ops, T>(s.evaluate(T(i) + u)));
  }
  CHECK(same<Ops, T>(s.evaluate(T(6)), clean.evaluate(T(6))));  // t_max, segment 5
}
}  // namespace

TEMPLATE_TEST_CASE("B151: LieSpline with fewer than 4 control points", "[bad_input][B151]", float,
                   double) {
  check_too_few<SO3, TestType>();
  check_too_few<SE3, TestType>();
  check_too_few<SE2, TestType>();
  check_too_few<Sim3, TestType>();
}

TEMPLATE_TEST_CASE("B152: LieSpline with dt <= 0, NaN or infinite, or t0 not finite",
                   "[bad_input][B152]", float, double) {
  check_bad_timing<SO3, TestType>();
  check_bad_timing<SE3, TestType>();
  check_bad_timing<SE2, TestType>();
  check_bad_timing<Sim3, TestType>();
}

TEMPLATE_TEST_CASE("B153: LieSpline outside its range is clamped to the ends", "[bad_input][B153]",
                   float, double) {
  check_outside<SO3, TestType>();
  check_outside<SE3, TestType>();
  check_outside<SE2, TestType>();
  check_outside<Sim3, TestType>();
}

TEMPLATE_TEST_CASE("B154: LieSpline at a NaN time", "[bad_input][B154]", float, double) {
  check_nan_t<SO3, TestType>();
  check_nan_t<SE3, TestType>();
  check_nan_t<SE2, TestType>();
  check_nan_t<Sim3, TestType>();
}

TEMPLATE_TEST_CASE("B155: LieSpline with a NaN control point", "[bad_input][B155]", float, double) {
  check_nan_point<SO3, TestType>();
  check_nan_point<SE3, TestType>();
  check_nan_point<SE2, TestType>();
  check_nan_point<Sim3, TestType>();
}

TEMPLATE_TEST_CASE("B156: LieSpline with consecutive control points a half turn apart",
                   "[bad_input][B156]", float, double) {
  using T = TestType;
  using S = Spline<SO3, T>;
  namespace so3 = hamilton::so3;
  // x_1 = x_0 Exp(pi z) exactly (the quaternion (0, 0, 0, 1)); minus gives a tangent of
  // angle pi about +z or -z; the segment turns by 5/6 of it at t0, and the value agrees
  // with the matrix form of whichever branch minus returned.
  using Q = hamilton::UnitQuaternion<T>;
  const std::vector<Q> p = {Q{}, Q::unchecked(hamilton::Quaternion<T>(0, 0, 0, 1)),
                            Q::from_axis_angle(Vector3<T>{0, 0, 1}, T(3.5)),
                            Q::from_axis_angle(Vector3<T>{0, 1, 0}, T(0.5))};
  const S s(p, T(0), T(1));
  const auto w1 = so3::minus(p[1], p[0]);
  CHECK(std::abs(w1.norm() - T(test::pi_l)) <= 2 * test::eps<T>);
  CHECK(w1[0] == 0);
  CHECK(w1[1] == 0);
  for (const T t : {T(0), T(0.5), T(1)}) {
    const auto st = s.evaluate(t);
    CHECK(all_finite<SO3, T>(st));
    const auto ref = matrix_form<SO3>(to_l<SO3, T>(p), 0, L(t));
    CHECK(max_diff(st.value.to_matrix(), ref) <= 16 * L(test::eps<T>));
  }
}
