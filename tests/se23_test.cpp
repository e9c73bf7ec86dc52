// hamilton/se23.hpp and hamilton/extended_pose.hpp: the element's matrix form and product,
// hat/vee, Exp against a long-double matrix exponential of the 5x5 algebra matrix, Log,
// every Jacobian against long-double central differences (at 0, at generic tangents,
// within 1e-8 of pi), the identities between them, agreement with manif's formulas at
// manif's test elements, agreement with se3:: where the velocity is zero, constant
// evaluation, the degenerate input (rows B130-B137 of docs/degenerate-input.md), and the
// property suite of tests/lie_group_properties.hpp.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <hamilton/se23.hpp>

#include "bad_input_support.hpp"
#include "lie_group_properties.hpp"
#include "support.hpp"

using hamilton::ExtendedPose;
using hamilton::Matrix;
using hamilton::Matrix3;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace se23 = hamilton::se23;
namespace se3 = hamilton::se3;
namespace so3 = hamilton::so3;
using se23::Tangent;

namespace {
using L = long double;
using M3L = Eigen::Matrix<L, 3, 3>;
using M5L = Eigen::Matrix<L, 5, 5>;
template <class T>
using J9 = se23::Jacobian<T>;

// Tangents with |theta| over the series region, generic angles and within 1e-8 of pi, and
// rho and nu of length up to 3; then the hand-picked ones.
template <class T>
std::vector<Tangent<T>> sample_tangents(std::mt19937_64& g) {
  std::vector<Tangent<T>> out;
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
    out.push_back({test::random_unit_vector<Vector3<T>>(g) * T(3 * u(g)),
                   test::random_unit_vector<Vector3<T>>(g) * T(theta),
                   test::random_unit_vector<Vector3<T>>(g) * T(3 * u(g))});
  }
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{}, Vector3<T>{-4, 5, 6}});
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{0, 0, T(pi)}, Vector3<T>{-4, 5, 6}});
  return out;
}

template <class T>
ExtendedPose<T> random_pose(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-3, 3);
  const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  const auto r3 = [&] { return Vector3<T>{T(u(g)), T(u(g)), T(u(g))}; };
  const Vector3<T> v = r3();
  return {q, v, r3()};
}

// The 5x5 algebra matrix [[theta]x nu rho; 0; 0] built here from the components (not by
// se23::hat), in long double.
template <class T>
M5L algebra_l(const Tangent<T>& tau) {
  M5L a = M5L::Zero();
  const L x = tau.angular[0], y = tau.angular[1], z = tau.angular[2];
  a(0, 1) = -z;
  a(0, 2) = y;
  a(1, 0) = z;
  a(1, 2) = -x;
  a(2, 0) = -y;
  a(2, 1) = x;
  for (int i = 0; i < 3; ++i) {
    a(i, 3) = L(tau.velocity[std::size_t(i)]);
    a(i, 4) = L(tau.linear[std::size_t(i)]);
  }
  return a;
}

// exp of the 5x5 algebra matrix in long double: scaling and squaring of the Taylor series
// (independent of the closed forms).
template <class T>
M5L ref_exp(const Tangent<T>& tau) {
  M5L a = algebra_l(tau);
  int s = 0;
  while (a.cwiseAbs().maxCoeff() > 0.125L) {
    a /= 2;
    ++s;
  }
  M5L e = M5L::Identity(), term = M5L::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * a / L(k);
    e += term;
  }
  for (int i = 0; i < s; ++i) e = e * e;
  return e;
}

// The largest entry difference of x's matrix [R v p] (rows 0-2) and m.
template <class T>
L pose_vs_matrix(const ExtendedPose<T>& x, const M5L& m) {
  const Matrix<T, 5, 5> h = x.to_matrix();
  L d = 0;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c)
      d = std::max(d, std::abs(L(h(std::size_t(r), std::size_t(c))) - m(r, c)));
  }
  return d;
}

template <class T>
L tangent_diff(const Tangent<T>& a, const Tangent<T>& b) {
  L d = 0;
  for (std::size_t i = 0; i < 9; ++i) d = std::max(d, std::abs(L(a[i]) - L(b[i])));
  return d;
}

template <class T, std::size_t R, std::size_t C>
L max_abs(const Matrix<T, R, C>& m) {
  L d = 0;
  for (std::size_t i = 0; i < R * C; ++i) d = std::max(d, std::abs(L(m.data()[i])));
  return d;
}

template <class T>
L scale_of(const Tangent<T>& tau) {
  return 1 + L(tau.linear.norm()) + L(tau.velocity.norm());
}

template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
}  // namespace

TEMPLATE_TEST_CASE("ExtendedPose: the matrix [R v p; 0 1 0; 0 0 1], its product and inverse",
                   "[se23]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(2301);
  // The layout, by hand: Rz(90 deg), v = (1, 2, 3), p = (4, 5, 6).
  const T h = T(0.70710678118654752440L);
  const ExtendedPose<T> x{UnitQuaternion<T>::from_wxyz(h, 0, 0, h), Vector3<T>{1, 2, 3},
                          Vector3<T>{4, 5, 6}};
  const Matrix<T, 5, 5> m = x.to_matrix();
  const T want[5][5] = {
      {0, -1, 0, 1, 4}, {1, 0, 0, 2, 5}, {0, 0, 1, 3, 6}, {0, 0, 0, 1, 0}, {0, 0, 0, 0, 1}};
  for (std::size_t r = 0; r < 5; ++r) {
    for (std::size_t c = 0; c < 5; ++c) CHECK(std::abs(m(r, c) - want[r][c]) <= 2 * e);
  }
  CHECK(act(x, Vector3<T>{1, 0, 0}) == x * Vector3<T>{1, 0, 0});
  CHECK((act(x, Vector3<T>{1, 0, 0}) - Vector3<T>{4, 6, 6}).norm() <= 4 * e);
  CHECK(ExtendedPose<T>::identity().to_matrix() == (Matrix<T, 5, 5>::identity()));
  for (int i = 0; i < 50; ++i) {
    const ExtendedPose<T> a = random_pose<T>(g), b = random_pose<T>(g);
    // The product is the matrix product; the inverse the matrix inverse.
    const Matrix<T, 5, 5> ab = (a * b).to_matrix(), mm = a.to_matrix() * b.to_matrix();
    CHECK(max_abs(ab - mm) <= 32 * e);
    CHECK(max_abs(a.inverse().to_matrix() * a.to_matrix() - Matrix<T, 5, 5>::identity()) <= 32 * e);
    // from_matrix inverts to_matrix (the rotation through from_matrix, to rounding).
    const ExtendedPose<T> back = ExtendedPose<T>::from_matrix(a.to_matrix());
    CHECK(test::rotation_diff(back.rotation(), a.rotation()) <= 4 * e);
    CHECK(back.velocity() == a.velocity());
    CHECK(back.position() == a.position());
    // act is R p + position, the velocity not acting.
    const Vector3<T> p{T(0.5), T(-2), T(1.5)};
    CHECK((act(a, p) - (a.rotation().rotate(p) + a.position())).norm() == 0);
  }
}

TEST_CASE("ExtendedPose and Tangent convert to and from Eigen and between scalars",
          "[se23][eigen]") {
  auto g = test::rng(2302);
  const ExtendedPose<double> x = random_pose<double>(g);
  const Eigen::Matrix<double, 5, 5> e = x.to_eigen();
  CHECK(Matrix<double, 5, 5>(e) == x.to_matrix());
  const ExtendedPose<double> y = ExtendedPose<double>::from_eigen(e);
  CHECK(y == ExtendedPose<double>::from_matrix(x.to_matrix()));
  const ExtendedPose<float> f = x.cast<float>();
  CHECK(f.velocity() == x.velocity().cast<float>());
  CHECK(f.position() == Vector3<float>(x.position()));
  CHECK(test::rotation_diff(f.rotation(), x.rotation().cast<float>()) == 0);
  CHECK(ExtendedPose<float>(x) == f);
  CHECK(x.cast<double>() == x);
  const Tangent<double> tau{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const Eigen::Matrix<double, 9, 1> v = tau.to_eigen();
  for (int i = 0; i < 9; ++i) CHECK(v[i] == i + 1);
  CHECK(Tangent<double>::from_eigen(v) == tau);
  CHECK(Tangent<double>::from_eigen(v.head<9>()) == tau);
  CHECK(tau.cast<float>() == Tangent<float>{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  CHECK(tau.squared_norm() == 285);
  CHECK(tau[2] == 3);
  CHECK(tau[5] == 6);
  CHECK(tau[8] == 9);
  CHECK(tau + tau == tau * 2.0);
  CHECK(2.0 * tau - tau == tau);
  CHECK(-tau == tau * -1.0);
  // The Eigen overloads give the hamilton results.
  CHECK(se23::exp(v) == se23::exp(tau));
  CHECK(se23::hat(v) == se23::hat(tau));
  CHECK(se23::vee(se23::hat(tau).to_eigen()) == tau);
  CHECK(se23::right_jacobian(v * 0.1) == se23::right_jacobian(tau * 0.1));
  CHECK(se23::left_jacobian(v * 0.1) == se23::left_jacobian(tau * 0.1));
  CHECK(se23::right_jacobian_inverse(v * 0.1) == se23::right_jacobian_inverse(tau * 0.1));
  CHECK(se23::left_jacobian_inverse(v * 0.1) == se23::left_jacobian_inverse(tau * 0.1));
  CHECK(se23::plus(x, v) == se23::plus(x, tau));
  CHECK(se23::lplus(x, v) == se23::lplus(x, tau));
  CHECK(se23::plus_jacobians(x, v).tau == se23::plus_jacobians(x, tau).tau);
  CHECK(se23::lplus_jacobians(x, v).tau == se23::lplus_jacobians(x, tau).tau);
  const Eigen::Vector3d p(0.5, -2, 1.5);
  CHECK(Vector3<double>(act(x, p)) == act(x, Vector3<double>(p)));
  CHECK(Vector3<double>(x * p) == x * Vector3<double>(p));
  // A 9x9 matrix times a tangent is the matrix-vector product.
  const J9<double> j = se23::left_jacobian(tau * 0.1);
  const Eigen::Matrix<double, 9, 1> jv = j.to_eigen() * v;
  const Tangent<double> jt = j * tau;
  for (std::size_t i = 0; i < 9; ++i) CHECK(std::abs(jt[i] - jv[Eigen::Index(i)]) <= 1e-15);
}

TEMPLATE_TEST_CASE("SE_2(3) hat and vee", "[se23]", float, double, long double) {
  using T = TestType;
  const Tangent<T> tau{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const Matrix<T, 5, 5> m = se23::hat(tau);
  const T want[5][5] = {
      {0, -6, 5, 7, 1}, {6, 0, -4, 8, 2}, {-5, 4, 0, 9, 3}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}};
  for (std::size_t r = 0; r < 5; ++r) {
    for (std::size_t c = 0; c < 5; ++c) CHECK(m(r, c) == want[r][c]);
  }
  CHECK(se23::vee(m) == tau);
  CHECK(se23::Group::vee(se23::Group::hat(tau)) == tau);
  // vee takes the skew part of the rotation block, and does not read the last two rows.
  Matrix<T, 5, 5> n = m;
  for (std::size_t i = 0; i < 3; ++i) n(i, i) = T(7);
  n(0, 1) += T(2);
  n(1, 0) += T(2);
  n(3, 3) = T(1);
  n(4, 0) = T(5);
  CHECK(se23::vee(n) == tau);
}

TEMPLATE_TEST_CASE("SE_2(3) Exp matches the long-double matrix exponential; Log inverts it",
                   "[se23]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(2303);
  L worst_exp = 0, worst_log = 0;
  for (const Tangent<T>& tau : sample_tangents<T>(g)) {
    const ExtendedPose<T> x = se23::exp(tau);
    const L scale = scale_of(tau);
    worst_exp = std::max(worst_exp, pose_vs_matrix(x, ref_exp(tau)) / (scale * test::eps<T>));
    // Log(Exp(tau)) = tau where |theta| < pi (near pi the angle is ill-conditioned in the
    // quaternion).
    if (tau.angular.norm() < T(3.1)) {
      worst_log = std::max(worst_log, tangent_diff(se23::log(x), tau) / (scale * test::eps<T>));
    }
    // Exp(Log(X)) = X everywhere, pi included.
    const ExtendedPose<T> back = se23::exp(se23::log(x));
    CHECK(test::rotation_diff(back.rotation(), x.rotation()) <= 4 * test::eps<T>);
    CHECK(L((back.velocity() - x.velocity()).norm()) <= 16 * scale * test::eps<T>);
    CHECK(L((back.position() - x.position()).norm()) <= 16 * scale * test::eps<T>);
  }
  std::printf(
      "se23 (%s): Exp worst entry %.2Lf eps, Log(Exp) worst %.2Lf eps (of 1 + |rho| + |nu|)\n",
      sizeof(T) == 4   ? "float"
      : sizeof(T) == 8 ? "double"
                       : "long double",
      worst_exp, worst_log);
  // Measured 1.6 (float), 1.4 (double), 9.9 (long double, where the reference is computed
  // in the same precision: its own rounding, amplified by up to seven squarings, is the
  // larger part).
  CHECK(worst_exp <= (sizeof(T) > 8 ? 24 : 4));
  CHECK(worst_log <= 4);
}

TEMPLATE_TEST_CASE("identities of the SE_2(3) Jacobians and the adjoint", "[se23]", float, double,
                   long double) {
  using T = TestType;
  auto g = test::rng(2304);
  const T e = test::eps<T>;
  const J9<T> i9 = J9<T>::identity();
  for (const Tangent<T>& tau : sample_tangents<T>(g)) {
    if (test::ieee) {  // the same arithmetic, bit for bit
      CHECK(se23::right_jacobian(tau) == se23::left_jacobian(-tau));
      CHECK(se23::right_jacobian_inverse(tau) == se23::left_jacobian_inverse(-tau));
    }
    const L scale = scale_of(tau);
    // The closed-form inverses are the inverses, within 1e-8 of pi too.
    CHECK(max_abs(se23::right_jacobian(tau) * se23::right_jacobian_inverse(tau) - i9) <=
          32 * scale * e);
    CHECK(max_abs(se23::left_jacobian(tau) * se23::left_jacobian_inverse(tau) - i9) <=
          32 * scale * e);
    // Jl(tau) = Ad(Exp(tau)) Jr(tau).
    CHECK(max_abs(se23::adjoint(se23::exp(tau)) * se23::right_jacobian(tau) -
                  se23::left_jacobian(tau)) <= 64 * scale * e);
    const ExtendedPose<T> x = random_pose<T>(g), y = random_pose<T>(g);
    // Ad(X) tau = Log(X Exp(tau) X^-1); Ad(X Y) = Ad(X) Ad(Y); Ad(X^-1) = Ad(X)^-1.
    if (tau.angular.norm() < T(3)) {
      const Tangent<T> lhs = se23::adjoint(x) * tau;
      const Tangent<T> rhs = se23::log(x * se23::exp(tau) * x.inverse());
      CHECK(tangent_diff(lhs, rhs) <= 256 * scale * e);
    }
    CHECK(max_abs(se23::adjoint(x * y) - se23::adjoint(x) * se23::adjoint(y)) <= 128 * e);
    CHECK(max_abs(se23::adjoint(x.inverse()) * se23::adjoint(x) - i9) <= 128 * e);
    // plus and minus, lplus and lminus invert each other; between is a^-1 b.
    if (tau.angular.norm() < T(3)) {
      CHECK(tangent_diff(se23::minus(se23::plus(x, tau), x), tau) <= 256 * scale * e);
      CHECK(tangent_diff(se23::lminus(se23::lplus(x, tau), x), tau) <= 256 * scale * e);
    }
    const ExtendedPose<T> b = se23::between(x, y), xb = x * b;
    CHECK(test::rotation_diff(xb.rotation(), y.rotation()) <= 4 * e);
    CHECK(L((xb.velocity() - y.velocity()).norm()) <= 64 * e);
    CHECK(L((xb.position() - y.position()).norm()) <= 64 * e);
    // Interpolation: a at 0 exactly, b at 1 to rounding.
    CHECK(hamilton::interpolate(x, y, T(0)) == x * se23::exp(Tangent<T>{}));
    const ExtendedPose<T> at1 = hamilton::interpolate(x, y, T(1));
    CHECK(test::rotation_diff(at1.rotation(), y.rotation()) <= 16 * e);
    CHECK(L((at1.position() - y.position()).norm()) <= 256 * e);
    // Group forwards to se23::.
    CHECK(se23::Group::exp(tau) == se23::exp(tau));
    CHECK(se23::Group::log(x) == se23::log(x));
    CHECK(se23::Group::adjoint(x) == se23::adjoint(x));
    CHECK(se23::Group::right_jacobian(tau) == se23::right_jacobian(tau));
    CHECK(se23::Group::left_jacobian(tau) == se23::left_jacobian(tau));
    CHECK(se23::Group::right_jacobian_inverse(tau) == se23::right_jacobian_inverse(tau));
    CHECK(se23::Group::left_jacobian_inverse(tau) == se23::left_jacobian_inverse(tau));
    CHECK(se23::Group::plus(x, tau) == se23::plus(x, tau));
    CHECK(se23::Group::minus(x, y) == se23::minus(x, y));
  }
  STATIC_REQUIRE(se23::Group::dof == 9);
  STATIC_REQUIRE(Tangent<T>::dof == 9);
}

namespace {
using XL = ExtendedPose<L>;
using TaL = Tangent<L>;

TaL basis9(int j, L h) {
  TaL v{};
  if (j < 3) {
    v.linear[std::size_t(j)] = h;
  } else if (j < 6) {
    v.angular[std::size_t(j - 3)] = h;
  } else {
    v.velocity[std::size_t(j - 6)] = h;
  }
  return v;
}

// Columns of a Jacobian by central differences (h = 1e-7, long double) of f composed with a
// perturbation of the input (9 or 3 parameters) and a difference of outputs (9 or 3).
template <int N, class P, class D, class F>
Eigen::Matrix<L, Eigen::Dynamic, N> central(const F& f, const P& perturb, const D& diff, int rows) {
  constexpr L h = 1e-7L;
  Eigen::Matrix<L, Eigen::Dynamic, N> j(rows, N);
  const auto y0 = f(perturb(0, L(0)));
  for (int c = 0; c < N; ++c) {
    const auto dp = diff(f(perturb(c, h)), y0), dm = diff(f(perturb(c, -h)), y0);
    for (int r = 0; r < rows; ++r) j(r, c) = (dp[std::size_t(r)] - dm[std::size_t(r)]) / (2 * h);
  }
  return j;
}
auto pose_perturb(const XL& x) {
  return [x](int c, L h) { return x * se23::exp(basis9(c, h)); };
}
auto tangent_perturb(const TaL& tau) {
  return [tau](int c, L h) { return tau + basis9(c, h); };
}
auto point_perturb(const Vector3<L>& p) {
  return [p](int c, L h) {
    Vector3<L> q = p;
    q[std::size_t(c)] += h;
    return q;
  };
}
const auto pose_diff = [](const XL& a, const XL& b) { return se23::minus(a, b); };
const auto tangent_diff_l = [](const TaL& a, const TaL& b) { return a - b; };
const auto point_diff = [](const Vector3<L>& a, const Vector3<L>& b) { return a - b; };

template <class M, class R>
double jac_diff(const M& got, const R& ref) {
  return double((got.to_eigen().template cast<L>() - ref).cwiseAbs().maxCoeff());
}
}  // namespace

TEST_CASE("every SE_2(3) Jacobian matches long-double central differences", "[se23]") {
  auto g = test::rng(2305);
  // The differences' own error: h^2 / 6 times third derivatives of order |rho|, |nu| <= 3
  // (about 1e-14) plus long-double rounding over h (about 1e-12); the double Jacobians are
  // good to 1e-15. Measured worst: 1.6e-11 (printed below).
  const double tol = 5e-11;
  double worst = 0;
  const auto check = [&](double d) {
    worst = std::max(worst, d);
    CHECK(d <= tol);
  };
  int near_pi = 0;
  for (const Tangent<double>& tau : sample_tangents<double>(g)) {
    const ExtendedPose<double> a = random_pose<double>(g);
    const Vector3<double> p{0.5, -2, 1.5};
    const XL al = a.cast<L>();
    const TaL tl = tau.cast<L>();
    const Vector3<L> pl{0.5L, -2, 1.5L};
    // Exp and the operations built on it alone are smooth through pi: Jr, Jl, plus, lplus.
    const XL e0 = se23::exp(tl);
    check(jac_diff(se23::right_jacobian(tau),
                   central<9>([](const TaL& t) { return se23::exp(t); }, tangent_perturb(tl),
                              [&](const XL& y, const XL&) { return se23::minus(y, e0); }, 9)));
    check(jac_diff(se23::left_jacobian(tau),
                   central<9>([](const TaL& t) { return se23::exp(t); }, tangent_perturb(tl),
                              [&](const XL& y, const XL&) { return se23::lminus(y, e0); }, 9)));
    const auto pj = se23::plus_jacobians(a, tau);
    check(jac_diff(pj.x, central<9>([&](const XL& x) { return se23::plus(x, tl); },
                                    pose_perturb(al), pose_diff, 9)));
    check(jac_diff(pj.tau, central<9>([&](const TaL& t) { return se23::plus(al, t); },
                                      tangent_perturb(tl), pose_diff, 9)));
    const auto lj = se23::lplus_jacobians(a, tau);
    check(jac_diff(lj.x, central<9>([&](const XL& x) { return se23::lplus(x, tl); },
                                    pose_perturb(al), pose_diff, 9)));
    check(jac_diff(lj.tau, central<9>([&](const TaL& t) { return se23::lplus(al, t); },
                                      tangent_perturb(tl), pose_diff, 9)));
    if (tau.angular.norm() > 3.14) {
      ++near_pi;
      continue;  // the differences of Log below would straddle pi
    }
    // Log: d Log(Exp(tau) Exp(d)) = Jr^-1, d Log(Exp(d) Exp(tau)) = Jl^-1.
    check(jac_diff(se23::right_jacobian_inverse(tau),
                   central<9>([&](const XL& x) { return se23::log(x); }, pose_perturb(e0),
                              tangent_diff_l, 9)));
    check(jac_diff(
        se23::left_jacobian_inverse(tau),
        central<9>([&](const XL& x) { return se23::log(x); },
                   [&](int c, L h) { return se23::exp(basis9(c, h)) * e0; }, tangent_diff_l, 9)));
    const ExtendedPose<double> b = se23::plus(a, -tau);   // minus(a, b) = tau
    const ExtendedPose<double> c = se23::lplus(a, -tau);  // lminus(a, c) = tau
    const XL bl = b.cast<L>(), cl = c.cast<L>();
    const auto mj = se23::minus_jacobians(a, b);
    check(jac_diff(mj.a, central<9>([&](const XL& x) { return se23::minus(x, bl); },
                                    pose_perturb(al), tangent_diff_l, 9)));
    check(jac_diff(mj.b, central<9>([&](const XL& x) { return se23::minus(al, x); },
                                    pose_perturb(bl), tangent_diff_l, 9)));
    const auto lmj = se23::lminus_jacobians(a, c);
    check(jac_diff(lmj.a, central<9>([&](const XL& x) { return se23::lminus(x, cl); },
                                     pose_perturb(al), tangent_diff_l, 9)));
    check(jac_diff(lmj.b, central<9>([&](const XL& x) { return se23::lminus(al, x); },
                                     pose_perturb(cl), tangent_diff_l, 9)));
    const auto bj = se23::between_jacobians(a, b);
    check(jac_diff(bj.a, central<9>([&](const XL& x) { return se23::between(x, bl); },
                                    pose_perturb(al), pose_diff, 9)));
    check(jac_diff(bj.b, central<9>([&](const XL& x) { return se23::between(al, x); },
                                    pose_perturb(bl), pose_diff, 9)));
    const auto cj = se23::compose_jacobians(a, b);
    check(jac_diff(
        cj.a, central<9>([&](const XL& x) { return x * bl; }, pose_perturb(al), pose_diff, 9)));
    check(jac_diff(
        cj.b, central<9>([&](const XL& x) { return al * x; }, pose_perturb(bl), pose_diff, 9)));
    check(jac_diff(se23::inverse_jacobian(a), central<9>([](const XL& x) { return x.inverse(); },
                                                         pose_perturb(al), pose_diff, 9)));
    const auto aj = se23::act_jacobians(a, p);
    check(jac_diff(
        aj.x, central<9>([&](const XL& x) { return x * pl; }, pose_perturb(al), point_diff, 3)));
    check(jac_diff(aj.p, central<3>([&](const Vector3<L>& q) { return al * q; }, point_perturb(pl),
                                    point_diff, 3)));
  }
  std::printf("se23 Jacobians vs central differences: worst entry %.3g (%d tangents near pi)\n",
              worst, near_pi);
  CHECK(near_pi >= 80);
}

namespace {
// manif's formulas at manif's own test elements (test/se_2_3/gtest_se_2_3.cpp of
// artivis/manif, commit de52f8b: the elements of its TEST_SE_2_3_ACT, built with manif's
// (x, y, z, roll, pitch, yaw, vx, vy, vz) constructor, and its 1..9 tangent, here / 10).
// The numbers were computed by compiling manif's headers at that commit in double and
// printing with %.17g; they are transcribed here, in manif's order (rho, theta, nu), which
// is hamilton's, and row-major.
constexpr double manif_adj_x2[81] = {
    -2.2204460492503131e-16,
    0.70710678118654757,
    0.70710678118654746,
    -1,
    -0.70710678118654757,
    0.70710678118654735,
    0,
    0,
    0,
    0,
    -0.70710678118654746,
    0.70710678118654757,
    1.0000000000000002,
    -0.70710678118654746,
    -0.70710678118654724,
    0,
    0,
    0,
    1,
    1.1102230246251565e-16,
    2.2204460492503131e-16,
    -2.2204460492503131e-16,
    1.4142135623730949,
    -1.1102230246251565e-16,
    0,
    0,
    0,
    0,
    0,
    0,
    -2.2204460492503131e-16,
    0.70710678118654757,
    0.70710678118654746,
    0,
    0,
    0,
    0,
    0,
    0,
    0,
    -0.70710678118654746,
    0.70710678118654757,
    0,
    0,
    0,
    0,
    0,
    0,
    1,
    1.1102230246251565e-16,
    2.2204460492503131e-16,
    0,
    0,
    0,
    0,
    0,
    0,
    0,
    0.70710678118654746,
    -0.70710678118654757,
    -2.2204460492503131e-16,
    0.70710678118654757,
    0.70710678118654746,
    0,
    0,
    0,
    -2.2204460492503131e-16,
    0.70710678118654757,
    0.70710678118654746,
    0,
    -0.70710678118654746,
    0.70710678118654757,
    0,
    0,
    0,
    0,
    0,
    0,
    1,
    1.1102230246251565e-16,
    2.2204460492503131e-16,
};
constexpr double manif_jr[81] = {
    0.90217650236254665,
    0.31331062538721011,
    -0.19587652273103953,
    -0.086669237872422214,
    0.14524271241045059,
    -0.053450799251068749,
    0,
    0,
    0,
    -0.24916406955937184,
    0.91660947742381027,
    0.2356014818530727,
    -0.10560380540861891,
    -0.067887950838479941,
    0.078499274163234795,
    0,
    0,
    0,
    0.27285238972444548,
    -0.13938164811131529,
    0.93424978027646577,
    0.10871507435260735,
    0.0050140447749520856,
    -0.042794825936067017,
    0,
    0,
    0,
    0,
    0,
    0,
    0.90217650236254665,
    0.31331062538721011,
    -0.19587652273103953,
    0,
    0,
    0,
    0,
    0,
    0,
    -0.24916406955937184,
    0.91660947742381027,
    0.2356014818530727,
    0,
    0,
    0,
    0,
    0,
    0,
    0.27285238972444548,
    -0.13938164811131529,
    0.93424978027646577,
    0,
    0,
    0,
    0,
    0,
    0,
    -0.28953304004836278,
    0.46744905783501672,
    -0.20632415733963069,
    0.90217650236254665,
    0.31331062538721011,
    -0.19587652273103953,
    0,
    0,
    0,
    -0.26039794652813691,
    -0.25280907296284499,
    0.43274941362903985,
    -0.24916406955937184,
    0.91660947742381027,
    0.2356014818530727,
    0,
    0,
    0,
    0.44708790420854588,
    -0.14622770510415956,
    -0.21006244283036218,
    0.27285238972444548,
    -0.13938164811131529,
    0.93424978027646577,
};
constexpr double manif_jl_inv[81] = {
    0.94850211080708136,
    0.31688455383374381,
    -0.22973853539950739,
    -0.047839443770738996,
    0.16115944951201752,
    -0.084582514125529695,
    0,
    0,
    0,
    -0.28311544616625617,
    0.95610016003226606,
    0.22532683075061577,
    -0.13884055048798244,
    -0.03762569118645491,
    0.073070881955680206,
    0,
    0,
    0,
    0.27026146460049261,
    -0.17467316924938425,
    0.96538666464082512,
    0.11541748587447027,
    -0.026929118044319779,
    -0.024016578883413638,
    0,
    0,
    0,
    0,
    0,
    0,
    0.94850211080708136,
    0.31688455383374381,
    -0.22973853539950739,
    0,
    0,
    0,
    0,
    0,
    0,
    -0.28311544616625617,
    0.95610016003226606,
    0.22532683075061577,
    0,
    0,
    0,
    0,
    0,
    0,
    0.27026146460049261,
    -0.17467316924938425,
    0.96538666464082512,
    0,
    0,
    0,
    0,
    0,
    0,
    -0.16086007323791909,
    0.50726662163836223,
    -0.3333062004940146,
    0.94850211080708136,
    0.31688455383374381,
    -0.22973853539950739,
    0,
    0,
    0,
    -0.39273337836163774,
    -0.14028209380453235,
    0.42956822476988926,
    -0.28311544616625617,
    0.95610016003226606,
    0.22532683075061577,
    0,
    0,
    0,
    0.46669379950598533,
    -0.27043177523011058,
    -0.11625686697486483,
    0.27026146460049261,
    -0.17467316924938425,
    0.96538666464082512,
};
constexpr double manif_log_x1[] = {-0.75877771869562927,
                                   2.1747034483463832,
                                   -0.27219961862411501,
                                   1.7599884037881874,
                                   0.7290110664684426,
                                   -1.7599884037881872,
                                   0,
                                   0,
                                   0};
constexpr double manif_log_x2[] = {-0.55551830321461704, -0.65714801095512376, -1.5864956405343624,
                                   -1.7599884037881874,  -0.72901106646844271, -1.7599884037881879,
                                   0.65714801095512376,  -0.75877771869562949, 0.65714801095512332};
// exp(tau): quaternion (w, x, y, z), position (manif's translation), velocity.
constexpr double manif_exp_q[] = {0.90528413700044374, 0.19364481143691611, 0.24205601429614515,
                                  0.29046721715537416};
constexpr double manif_exp_p[] = {0.12224055324171393, 0.1728384635900885, 0.30780757818045035};
constexpr double manif_exp_v[] = {0.67775944675828603, 0.82716153640991164, 0.89219242181954972};

// R = Rz(yaw) Ry(pitch) Rx(roll), as manif's constructor.
template <class T>
UnitQuaternion<T> rpy(T roll, T pitch, T yaw) {
  return UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, yaw) *
         UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 1, 0}, pitch) *
         UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 0, 0}, roll);
}
template <class T>
ExtendedPose<T> manif_x1() {
  const T pi = hamilton::math::pi<T>;
  return {rpy(pi, pi / 2, pi / 4), Vector3<T>{0, 0, 0}, Vector3<T>{1, 1, 1}};
}
template <class T>
ExtendedPose<T> manif_x2() {
  const T pi = hamilton::math::pi<T>;
  return {rpy(pi / 4, -pi / 2, -pi), Vector3<T>{0, 0, 1}, Vector3<T>{-1, -1, -1}};
}
double vs_rows(const J9<double>& m, const double (&ref)[81]) {
  double d = 0;
  for (std::size_t r = 0; r < 9; ++r) {
    for (std::size_t c = 0; c < 9; ++c) d = std::max(d, std::abs(m(r, c) - ref[9 * r + c]));
  }
  return d;
}
double vs_vec(const Tangent<double>& t, const double (&ref)[9]) {
  double d = 0;
  for (std::size_t i = 0; i < 9; ++i) d = std::max(d, std::abs(t[i] - ref[i]));
  return d;
}
}  // namespace

TEST_CASE("SE_2(3) agrees with manif's formulas at manif's test elements", "[se23][manif]") {
  const double e = test::eps<double>;
  const double s2 = std::sqrt(2.0);
  // manif's act tests (their expected values, here exact: 1 - sqrt 2 where manif writes
  // -0.414213562373); the velocity does not act.
  const ExtendedPose<double> x1 = manif_x1<double>(), x2 = manif_x2<double>();
  CHECK((act(x1, Vector3<double>{1, 1, 1}) - Vector3<double>{1, 1 - s2, 0}).norm() <= 8 * e);
  CHECK((act(x2, Vector3<double>{1, 1, 1}) - Vector3<double>{s2 - 1, -1, 0}).norm() <= 8 * e);
  // Exp, Log, Ad and the Jacobians: manif's values, within a few eps (both are closed forms
  // in double).
  const Tangent<double> tau{{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}, {0.7, 0.8, 0.9}};
  const ExtendedPose<double> x = se23::exp(tau);
  CHECK(test::rotation_diff(x.rotation(), UnitQuaternion<double>::from_wxyz(
                                              manif_exp_q[0], manif_exp_q[1], manif_exp_q[2],
                                              manif_exp_q[3])) <= 2 * e);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(std::abs(x.position()[i] - manif_exp_p[i]) <= 2 * e);
    CHECK(std::abs(x.velocity()[i] - manif_exp_v[i]) <= 2 * e);
  }
  CHECK(vs_vec(se23::log(x1), manif_log_x1) <= 8 * e);
  CHECK(vs_vec(se23::log(x2), manif_log_x2) <= 8 * e);
  CHECK(vs_rows(se23::adjoint(x2), manif_adj_x2) <= 8 * e);
  CHECK(vs_rows(se23::right_jacobian(tau), manif_jr) <= 2 * e);
  CHECK(vs_rows(se23::left_jacobian_inverse(tau), manif_jl_inv) <= 2 * e);
}

TEMPLATE_TEST_CASE("SE_2(3) with zero velocity is SE(3); the blocks are se3's and so3's",
                   "[se23][se3]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(2306);
  const T e = test::eps<T>;
  // The 6x6 sub-matrix of m on the indices idx (into the tangent order).
  const auto sub = [](const J9<T>& m, const std::size_t(&idx)[6]) {
    hamilton::Matrix6<T> s;
    for (std::size_t r = 0; r < 6; ++r) {
      for (std::size_t c = 0; c < 6; ++c) s(r, c) = m(idx[r], idx[c]);
    }
    return s;
  };
  constexpr std::size_t pos[6] = {0, 1, 2, 3, 4, 5};  // (rho, theta)
  constexpr std::size_t vel[6] = {6, 7, 8, 3, 4, 5};  // (nu, theta)
  // Bit for bit where IEEE (the same arithmetic), else a few eps of 1 + |rho| + |nu|.
  const auto same6 = [&](const hamilton::Matrix6<T>& a, const hamilton::Matrix6<T>& b, L s) {
    return test::ieee ? a == b : max_abs(a - b) <= 8 * s * e;
  };
  for (const Tangent<T>& tau : sample_tangents<T>(g)) {
    const L s = scale_of(tau);
    const se3::Twist<T> xr{tau.linear, tau.angular}, xn{tau.velocity, tau.angular};
    CHECK(same6(sub(se23::right_jacobian(tau), pos), se3::right_jacobian(xr), s));
    CHECK(same6(sub(se23::right_jacobian(tau), vel), se3::right_jacobian(xn), s));
    CHECK(same6(sub(se23::left_jacobian(tau), pos), se3::left_jacobian(xr), s));
    CHECK(same6(sub(se23::left_jacobian(tau), vel), se3::left_jacobian(xn), s));
    CHECK(same6(sub(se23::right_jacobian_inverse(tau), pos), se3::right_jacobian_inverse(xr), s));
    CHECK(same6(sub(se23::left_jacobian_inverse(tau), vel), se3::left_jacobian_inverse(xn), s));
    if (test::ieee) {
      CHECK(se23::left_jacobian(tau).block(6, 6) == so3::left_jacobian(tau.angular));
      CHECK(se23::right_jacobian_inverse(tau).block(3, 3) ==
            so3::right_jacobian_inverse(tau.angular));
    }
    // Exp with nu = 0 is se3's Exp and a zero velocity; Log of (R, 0, p) is se3's Log.
    const Tangent<T> t0{tau.linear, tau.angular, Vector3<T>{}};
    const ExtendedPose<T> x = se23::exp(t0);
    const hamilton::Transform<T> y = se3::exp(xr);
    CHECK(x.rotation() == y.rotation());
    CHECK(L((x.position() - y.translation()).norm()) <= (test::ieee ? 0 : 8 * s * e));
    CHECK(x.velocity() == Vector3<T>{});
    const Tangent<T> l = se23::log(x);
    const se3::Twist<T> ly = se3::log(y);
    CHECK(tangent_diff(l, Tangent<T>{ly.linear, ly.angular, Vector3<T>{}}) <=
          (test::ieee ? 0 : 8 * s * e));
    // The adjoint restricted to (rho, theta) is se3's.
    const ExtendedPose<T> z = random_pose<T>(g);
    const hamilton::Transform<T> zt{z.rotation(), z.position()};
    CHECK(same6(sub(se23::adjoint(z), pos), se3::adjoint(zt), 1));
  }
}

TEMPLATE_TEST_CASE("SE_2(3) random: unit rotations, standard-normal velocity and position",
                   "[se23]", float, double) {
  using T = TestType;
  auto g = test::rng(2307);
  const int n = 20000;
  L sum = 0, sum2 = 0, w2 = 0;
  for (int i = 0; i < n; ++i) {
    const ExtendedPose<T> x = se23::random<T>(g);
    const auto& q = x.rotation();
    CHECK(std::abs(L(q.w()) * q.w() + L(q.x()) * q.x() + L(q.y()) * q.y() + L(q.z()) * q.z() - 1) <=
          4 * test::eps<T>);
    sum += L(x.velocity()[0]) + L(x.position()[2]);
    sum2 += L(x.velocity()[1]) * x.velocity()[1];
    w2 += L(q.w()) * q.w();
  }
  // Means within 5 standard errors: E[v0 + p2] = 0 (variance 2), E[v1^2] = 1 (variance
  // 2); for a Haar rotation w^2 is Beta(1/2, 3/2): mean 1/4, variance 1/16.
  CHECK(std::abs(sum / n) <= 5 * std::sqrt(2.0L / n));
  CHECK(std::abs(sum2 / n - 1) <= 5 * std::sqrt(2.0L / n));
  CHECK(std::abs(w2 / n - 0.25L) <= 5 * 0.25L / std::sqrt(L(n)));
}

TEMPLATE_TEST_CASE("SE_2(3) Exp, Log and Jacobians agree in constant evaluation and at run time",
                   "[se23][constexpr]", float, double, long double) {
  using T = TestType;
  constexpr Tangent<T> tau{{T(0.5), T(-1), T(2)}, {T(0.3), T(-0.2), T(0.9)}, {T(1), T(2), T(-3)}};
  constexpr ExtendedPose<T> x = se23::exp(tau);
  constexpr J9<T> jr = se23::right_jacobian(tau);
  constexpr J9<T> jli = se23::left_jacobian_inverse(tau);
  constexpr Tangent<T> l = se23::log(x);
  Tangent<T> r;
  for (std::size_t i = 0; i < 3; ++i) {
    r.linear[i] = runtime(tau.linear[i]);
    r.angular[i] = runtime(tau.angular[i]);
    r.velocity[i] = runtime(tau.velocity[i]);
  }
  const ExtendedPose<T> xr = se23::exp(r);
  CHECK(test::rotation_diff(x.rotation(), xr.rotation()) <= 2 * test::eps<T>);
  CHECK((x.velocity() - xr.velocity()).norm() <= 8 * test::eps<T>);
  CHECK((x.position() - xr.position()).norm() <= 8 * test::eps<T>);
  CHECK(max_abs(jr - se23::right_jacobian(r)) <= 4 * test::eps<T>);
  CHECK(max_abs(jli - se23::left_jacobian_inverse(r)) <= 4 * test::eps<T>);
  CHECK(tangent_diff(l, se23::log(xr)) <= 16 * test::eps<T>);
}

// Degenerate input: rows B130-B137 of docs/degenerate-input.md (tests/bad_input_support.hpp).

namespace {
template <class T>
bool all_nan(const Vector3<T>& v) {
  return std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2]);
}
template <class T>
bool all_finite(const Vector3<T>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
// The four 3x3 blocks that are zero by structure in every SE_2(3) Jacobian and adjoint.
inline bool structural_zero(std::size_t r, std::size_t c) {
  return (r < 3 && c >= 6) || (r >= 3 && r < 6 && c < 3) || (r >= 3 && r < 6 && c >= 6) ||
         (r >= 6 && c < 3);
}
// Every entry NaN but the structural zeros, which are 0.
template <class T>
bool nan_but_structure(const J9<T>& m) {
  for (std::size_t r = 0; r < 9; ++r) {
    for (std::size_t c = 0; c < 9; ++c) {
      if (structural_zero(r, c) ? !(m(r, c) == 0) : !std::isnan(m(r, c))) return false;
    }
  }
  return true;
}
// NaN exactly in the block (0..2, 3..5), finite elsewhere.
template <class T>
bool nan_in_q_rho_only(const J9<T>& m) {
  for (std::size_t r = 0; r < 9; ++r) {
    for (std::size_t c = 0; c < 9; ++c) {
      const bool q = r < 3 && c >= 3 && c < 6;
      if (q ? !std::isnan(m(r, c)) : !std::isfinite(m(r, c))) return false;
    }
  }
  return true;
}
}  // namespace

TEMPLATE_TEST_CASE("B130: at zero, Exp is the identity and the Jacobians are the identity exactly",
                   "[bad_input][B130]", float, double, long double) {
  using T = TestType;
  const Vector3<T> z{bad_input::runtime(T(0)), -T(0), T(0)};
  const Tangent<T> tau{z, z, -z};
  const J9<T> i9 = J9<T>::identity();
  CHECK(se23::exp(tau) == ExtendedPose<T>::identity());
  CHECK(se23::log(ExtendedPose<T>::identity()) == Tangent<T>{});
  CHECK(se23::right_jacobian(tau) == i9);
  CHECK(se23::left_jacobian(tau) == i9);
  CHECK(se23::right_jacobian_inverse(tau) == i9);
  CHECK(se23::left_jacobian_inverse(tau) == i9);
  STATIC_REQUIRE(se23::exp(Tangent<T>{}) == ExtendedPose<T>::identity());
  STATIC_REQUIRE(se23::right_jacobian(Tangent<T>{}) == J9<T>::identity());
  STATIC_REQUIRE(se23::left_jacobian_inverse(Tangent<T>{}) == J9<T>::identity());
  auto g = test::rng(2310);
  const ExtendedPose<T> x = random_pose<T>(g);
  // minus(X, X) is 0 to rounding only (X^-1 X is the identity to rounding), so its
  // Jacobians are I and -I to rounding; at the identity exactly.
  const auto mi = se23::minus_jacobians(ExtendedPose<T>{}, ExtendedPose<T>{});
  CHECK(mi.a == i9);
  CHECK(mi.b == -i9);
  const T e = test::eps<T>;
  const auto mj = se23::minus_jacobians(x, x);
  CHECK(max_abs(mj.a - i9) <= 8 * e);
  CHECK(max_abs(mj.b + i9) <= 8 * e);
  const auto lj = se23::lminus_jacobians(x, x);
  const J9<T> ad = se23::adjoint(x);
  CHECK(max_abs(lj.a - ad) <= 8 * e * (1 + max_abs(ad)));
  CHECK(max_abs(lj.b + ad) <= 8 * e * (1 + max_abs(ad)));
}

TEMPLATE_TEST_CASE("B131: NaN in a tangent or an element gives NaN where it reaches",
                   "[bad_input][B131]", float, double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  const Vector3<T> f{T(0.1), T(-0.4), T(0.2)};
  // NaN in theta: every entry NaN but the structural zeros; Exp all NaN.
  const Tangent<T> tn{Vector3<T>{1, 2, 3}, Vector3<T>{T(0.1), n, T(0.2)}, Vector3<T>{4, 5, 6}};
  CHECK(nan_but_structure(se23::right_jacobian(tn)));
  CHECK(nan_but_structure(se23::left_jacobian(tn)));
  CHECK(nan_but_structure(se23::right_jacobian_inverse(tn)));
  CHECK(nan_but_structure(se23::left_jacobian_inverse(tn)));
  const ExtendedPose<T> xn = se23::exp(tn);
  CHECK(std::isnan(xn.rotation().w()));
  CHECK(all_nan(xn.velocity()));
  CHECK(all_nan(xn.position()));
  // NaN in rho alone: only the Q(rho) block and the position.
  const Tangent<T> rn{Vector3<T>{1, n, 3}, f, Vector3<T>{4, 5, 6}};
  CHECK(nan_in_q_rho_only(se23::right_jacobian(rn)));
  CHECK(nan_in_q_rho_only(se23::left_jacobian_inverse(rn)));
  const ExtendedPose<T> xr = se23::exp(rn);
  CHECK(all_nan(xr.position()));
  CHECK(all_finite(xr.velocity()));
  CHECK(std::isfinite(xr.rotation().w()));
  // A NaN rotation: Log all NaN, the adjoint NaN but the structural zeros.
  const ExtendedPose<T> qn{UnitQuaternion<T>::from_wxyz(n, 0, 0, 0), Vector3<T>{1, 2, 3},
                           Vector3<T>{4, 5, 6}};
  const Tangent<T> l = se23::log(qn);
  for (std::size_t i = 0; i < 9; ++i) CHECK(std::isnan(l[i]));
  CHECK(nan_but_structure(se23::adjoint(qn)));
  CHECK(std::isnan(se23::plus(ExtendedPose<T>{}, tn).rotation().w()));
}

TEMPLATE_TEST_CASE("B132: Log and Exp of a half turn are finite", "[bad_input][B132]", float,
                   double, long double) {
  using T = TestType;
  // Rz(180 deg), v = (1, 2, 3), p = (4, 5, 6). By hand: Jl(0, 0, pi)^-1 = [0 pi/2 0;
  // -pi/2 0 0; 0 0 1] ((t/2) cot(t/2) = 0, c = 1/pi^2), so nu = (pi, -pi/2, 3) and
  // rho = (5 pi/2, -2 pi, 6).
  const ExtendedPose<T> x{UnitQuaternion<T>::from_wxyz(0, 0, 0, 1), Vector3<T>{1, 2, 3},
                          Vector3<T>{4, 5, 6}};
  const T pi = hamilton::math::pi<T>;
  const T e = test::eps<T>;
  const Tangent<T> tau = se23::log(x);
  CHECK(tangent_diff(tau, Tangent<T>{{5 * pi / 2, -2 * pi, 6}, {0, 0, pi}, {pi, -pi / 2, 3}}) <=
        16 * e);
  const ExtendedPose<T> back = se23::exp(tau);
  CHECK(test::rotation_diff(back.rotation(), x.rotation()) <= 2 * e);
  CHECK(L((back.velocity() - x.velocity()).norm()) <= 16 * e);
  CHECK(L((back.position() - x.position()).norm()) <= 32 * e);
}

TEMPLATE_TEST_CASE("B133: at |theta| = 2 pi the inverse Jacobians are finite", "[bad_input][B133]",
                   float, double) {
  using T = TestType;
  const T tp = T(2) * hamilton::math::pi<T>;
  const Tangent<T> tau{Vector3<T>{1, 2, 3}, Vector3<T>{0, bad_input::runtime(tp), 0},
                       Vector3<T>{4, 5, 6}};
  for (const J9<T>& m : {se23::right_jacobian_inverse(tau), se23::left_jacobian_inverse(tau)}) {
    L big = 0;
    bool finite = true;
    for (std::size_t i = 0; i < 81; ++i) {
      finite = finite && std::isfinite(m.data()[i]);
      big = std::max(big, std::abs(L(m.data()[i])));
    }
    CHECK(finite);
    CHECK(big >= L(0.1) / test::eps<T>);  // about 1 / sin(pi rounded)
  }
  for (const J9<T>& m : {se23::right_jacobian(tau), se23::left_jacobian(tau)}) {
    CHECK(max_abs(m) <= 40);
  }
}

TEMPLATE_TEST_CASE("B134: an infinite component", "[bad_input][B134]", float, double) {
  using T = TestType;
  const T inf = bad_input::inf_v<T>();
  // In theta: Exp all NaN (from_rotation_vector, B40).
  const ExtendedPose<T> a =
      se23::exp(Tangent<T>{Vector3<T>{1, 2, 3}, Vector3<T>{inf, 0, 0}, Vector3<T>{4, 5, 6}});
  CHECK(std::isnan(a.rotation().w()));
  CHECK(all_nan(a.velocity()));
  CHECK(all_nan(a.position()));
  // In rho at theta = 0: Jl = I, and 0 inf is NaN: position (inf, NaN, NaN), the rest
  // exact.
  const ExtendedPose<T> b =
      se23::exp(Tangent<T>{Vector3<T>{inf, 0, 0}, Vector3<T>{}, Vector3<T>{4, 5, 6}});
  CHECK(b.position()[0] == inf);
  CHECK(std::isnan(b.position()[1]));
  CHECK(std::isnan(b.position()[2]));
  CHECK(b.velocity() == Vector3<T>{4, 5, 6});
  CHECK(b.rotation() == UnitQuaternion<T>::identity());
}

TEMPLATE_TEST_CASE("B135: huge linear parts are exact to rounding", "[bad_input][B135]", float,
                   double) {
  using T = TestType;
  const T big = std::numeric_limits<T>::max() / T(64);
  const T e = test::eps<T>;
  const Vector3<T> th{T(0.3), T(-1.2), T(0.5)};
  const Tangent<T> unit{Vector3<T>{1, -2, 2} / T(3), th, Vector3<T>{2, 1, -2} / T(3)};
  const Tangent<T> huge{unit.linear * big, th, unit.velocity * big};
  const ExtendedPose<T> x = se23::exp(huge), u = se23::exp(unit);
  CHECK(all_finite(x.position()));
  CHECK(L((x.position() / big - u.position()).norm()) <= 8 * e);
  CHECK(L((x.velocity() / big - u.velocity()).norm()) <= 8 * e);
  const Tangent<T> l = se23::log(x);
  CHECK(L((l.linear / big - unit.linear).norm()) <= 16 * e);
  CHECK(L((l.velocity / big - unit.velocity).norm()) <= 16 * e);
  for (const J9<T>& m : {se23::right_jacobian(huge), se23::left_jacobian_inverse(huge)}) {
    bool finite = true;
    for (std::size_t i = 0; i < 81; ++i) finite = finite && std::isfinite(m.data()[i]);
    CHECK(finite);
  }
}

TEMPLATE_TEST_CASE("B136: from_matrix reads rows 0-2 only", "[bad_input][B136]", float, double) {
  using T = TestType;
  auto g = test::rng(2311);
  const ExtendedPose<T> x = random_pose<T>(g);
  Matrix<T, 5, 5> m = x.to_matrix();
  const ExtendedPose<T> clean = ExtendedPose<T>::from_matrix(m);
  for (std::size_t c = 0; c < 5; ++c) {
    m(3, c) = bad_input::nan_v<T>();
    m(4, c) = T(7);
  }
  CHECK(ExtendedPose<T>::from_matrix(m) == clean);
  CHECK(ExtendedPose<T>::from_eigen(m.to_eigen()) == clean);
  // A scaled rotation block gives the rotation (UnitQuaternion::from_matrix, B21-B24).
  Matrix<T, 5, 5> s = x.to_matrix();
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) s(r, c) *= T(2);
  }
  CHECK(test::rotation_diff(ExtendedPose<T>::from_matrix(s).rotation(), x.rotation()) <=
        4 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B137: interpolate at 0, 1, beyond, and at a NaN t", "[bad_input][B137]", float,
                   double) {
  using T = TestType;
  auto g = test::rng(2312);
  const T e = test::eps<T>;
  const ExtendedPose<T> a = random_pose<T>(g), b = random_pose<T>(g);
  CHECK(hamilton::interpolate(a, b, T(0)) == a);
  const ExtendedPose<T> two = hamilton::interpolate(a, b, T(2)), ref = b * se23::between(a, b);
  CHECK(test::rotation_diff(two.rotation(), ref.rotation()) <= 64 * e);
  CHECK(L((two.position() - ref.position()).norm()) <= 1024 * e);
  const ExtendedPose<T> nn = hamilton::interpolate(a, b, bad_input::nan_v<T>());
  CHECK(std::isnan(nn.rotation().w()));
  CHECK(all_nan(nn.velocity()));
  CHECK(all_nan(nn.position()));
}

HAMILTON_LIE_GROUP_PROPERTIES(se23, hamilton::Vector3, 3, 3)
