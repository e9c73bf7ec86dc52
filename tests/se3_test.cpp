// hamilton/se3.hpp: Exp against a long-double matrix exponential of the 4x4 twist matrix,
// Log against long-double closed forms, the identities between the Jacobians, every
// Jacobian against long-double central differences, the interpolations, the Eigen
// conversions, constant evaluation, and the degenerate input (rows of
// docs/degenerate-input.md).
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <span>

#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include <hamilton/io.hpp>
#include <hamilton/se3.hpp>

#include "bad_input_support.hpp"
#include "lie_group_properties.hpp"
#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Transform;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using hamilton::se3::Matrix6;
using hamilton::se3::Twist;
namespace se3 = hamilton::se3;
namespace so3 = hamilton::so3;

namespace {
using L = long double;
using M4L = Eigen::Matrix<L, 4, 4>;
using M6L = Eigen::Matrix<L, 6, 6>;

// Twists with |theta| over the series region, generic angles and within 1e-8 of pi, and a
// linear part of length up to 3.
template <class T>
std::vector<Twist<T>> sample_twists(std::mt19937_64& g) {
  std::vector<Twist<T>> out;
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
                   test::random_unit_vector<Vector3<T>>(g) * T(theta)});
  }
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{}});
  out.push_back({Vector3<T>{1, 2, 3}, Vector3<T>{0, 0, T(pi)}});
  return out;
}

// exp of the 4x4 matrix [[theta]x rho; 0 0] in long double (lie_test::expm: scaling and
// squaring of the Taylor series, independent of the closed forms).
template <class T>
M4L ref_exp(const Twist<T>& xi) {
  M4L a = M4L::Zero();
  const L x = xi.angular[0], y = xi.angular[1], z = xi.angular[2];
  a << 0, -z, y, L(xi.linear[0]), z, 0, -x, L(xi.linear[1]), -y, x, 0, L(xi.linear[2]), 0, 0, 0, 0;
  return lie_test::expm(a);
}

template <class T>
L transform_vs_matrix(const Transform<T>& x, const M4L& m) {
  const hamilton::Matrix4<T> h = x.to_matrix();
  L d = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(L(h(std::size_t(r), std::size_t(c))) - m(r, c)));
  }
  return d;
}

template <class T>
L twist_diff(const Twist<T>& a, const Twist<T>& b) {
  L d = 0;
  for (std::size_t i = 0; i < 6; ++i) d = std::max(d, std::abs(L(a[i]) - L(b[i])));
  return d;
}

template <class T>
L max_abs6(const Matrix6<T>& m) {
  L d = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) d = std::max(d, std::abs(L(m(i, j))));
  }
  return d;
}
}  // namespace

TEMPLATE_TEST_CASE("SE(3) Exp matches the long-double matrix exponential; Log inverts it", "[se3]",
                   float, double) {
  using T = TestType;
  auto g = test::rng(1421);
  L worst_exp = 0, worst_log = 0;
  for (const Twist<T>& xi : sample_twists<T>(g)) {
    const Transform<T> x = se3::exp(xi);
    const L scale = 1 + L(xi.linear.norm());
    worst_exp = std::max(worst_exp, transform_vs_matrix(x, ref_exp(xi)) / (scale * test::eps<T>));
    // Log(Exp(xi)) = xi where |theta| < pi (near pi the rotation angle is ill-conditioned
    // in the quaternion: the comparison is against the rounded input's own motion).
    if (xi.angular.norm() < T(3.1)) {
      worst_log = std::max(worst_log, twist_diff(se3::log(x), xi) / (scale * test::eps<T>));
    }
    // Exp(Log(X)) = X everywhere, pi included.
    const Transform<T> back = se3::exp(se3::log(x));
    CHECK(test::rotation_diff(back.rotation(), x.rotation()) <= 4 * test::eps<T>);
    CHECK((back.translation() - x.translation()).norm() <= 16 * scale * test::eps<T>);
  }
  std::printf("se3 (%s): Exp worst entry %.2Lf eps, Log(Exp) worst %.2Lf eps (of 1 + |rho|)\n",
              sizeof(T) == 4 ? "float" : "double", worst_exp, worst_log);
  CHECK(worst_exp <= 8);
  CHECK(worst_log <= 16);
}

namespace {
using M3L = Eigen::Matrix<L, 3, 3>;
// sum_k (-1)^k t2^k / (2k + m)!, in long double (the series of the coefficients).
L alt_series(L t2, int m) {
  L sum = 0, term = 1;
  for (int k = 0; k <= m; ++k) term /= L(k == 0 ? 1 : k);  // 1 / m!
  for (int k = 0; k < 12; ++k) {
    sum += term;
    term *= -t2 / (L(2 * k + m + 1) * L(2 * k + m + 2));
  }
  return sum;
}
// The SE(3) left Jacobian in long double: Jl(theta) and Barfoot's Q as eight matrix
// products, the coefficients from their series below 0.05 and from std::sin/cos above.
template <class T>
M6L ref_se3_left_jacobian(const Twist<T>& xi) {
  const L x = xi.angular[0], y = xi.angular[1], z = xi.angular[2];
  const L t2 = x * x + y * y + z * z, t = std::sqrt(t2);
  L a, b, e, f;
  if (t < 0.05L) {
    a = alt_series(t2, 2);                // (1 - cos t)/t^2
    b = alt_series(t2, 3);                // (t - sin t)/t^3
    e = alt_series(t2, 4);                // (cos t - 1 + t^2/2)/t^4
    f = (e - 3 * alt_series(t2, 5)) / 2;  // (e + 3 g)/2, g = -sum (-1)^k t2^k/(2k+5)!
  } else {
    a = (1 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
    e = (std::cos(t) - 1 + t2 / 2) / (t2 * t2);
    f = (2 * t - 3 * std::sin(t) + t * std::cos(t)) / (2 * t2 * t2 * t);
  }
  const M3L th = lie_test::skew(x, y, z),
            p = lie_test::skew(xi.linear[0], xi.linear[1], xi.linear[2]);
  const M3L jl = M3L::Identity() + a * th + b * th * th;
  const M3L q = p / 2 + b * (th * p + p * th + th * p * th) +
                e * (th * th * p + p * th * th - 3 * th * p * th) +
                f * (th * p * th * th + th * th * p * th);
  M6L j = M6L::Zero();
  j.topLeftCorner<3, 3>() = jl;
  j.topRightCorner<3, 3>() = q;
  j.bottomRightCorner<3, 3>() = jl;
  return j;
}
}  // namespace

TEMPLATE_TEST_CASE("the SE(3) left Jacobian matches long-double closed forms", "[se3]", float,
                   double) {
  using T = TestType;
  auto g = test::rng(1425);
  L worst = 0;
  for (const Twist<T>& xi : sample_twists<T>(g)) {
    const M6L ref = ref_se3_left_jacobian(xi);
    const Matrix6<T> got = se3::left_jacobian(xi);
    L d = 0;
    for (std::size_t r = 0; r < 6; ++r) {
      for (std::size_t c = 0; c < 6; ++c)
        d = std::max(d, std::abs(L(got(r, c)) - ref(Eigen::Index(r), Eigen::Index(c))));
    }
    worst = std::max(worst, d / ((1 + L(xi.linear.norm())) * test::eps<T>));
  }
  std::printf("se3 left Jacobian (%s): worst entry error %.2Lf eps of 1 + |rho|\n",
              sizeof(T) == 4 ? "float" : "double", worst);
  CHECK(worst <= 4);
}

TEMPLATE_TEST_CASE("identities of the SE(3) Jacobians and the adjoint", "[se3]", float, double) {
  using T = TestType;
  auto g = test::rng(1422);
  const T e = test::eps<T>;
  for (const Twist<T>& xi : sample_twists<T>(g)) {
    if (test::ieee) {  // the same arithmetic, bit for bit
      CHECK(se3::right_jacobian(xi) == se3::left_jacobian(-xi));
      CHECK(se3::right_jacobian_inverse(xi) == se3::left_jacobian_inverse(-xi));
      // The rotation blocks are the SO(3) Jacobians.
      CHECK(se3::left_jacobian(xi).block(0, 0) == so3::left_jacobian(xi.angular));
      CHECK(se3::right_jacobian(xi).block(3, 3) == so3::right_jacobian(xi.angular));
      CHECK(se3::left_jacobian_inverse(xi).block(3, 3) == so3::left_jacobian_inverse(xi.angular));
      CHECK(se3::right_jacobian_inverse(xi).block(0, 0) == so3::right_jacobian_inverse(xi.angular));
    }
    const L scale = 1 + L(xi.linear.norm());
    CHECK(max_abs6(se3::right_jacobian(xi) * se3::right_jacobian_inverse(xi) -
                   Matrix6<T>::identity()) <= 32 * scale * e);
    CHECK(max_abs6(se3::left_jacobian(xi) * se3::left_jacobian_inverse(xi) -
                   Matrix6<T>::identity()) <= 32 * scale * e);
    // Jl(xi) = Ad(Exp(xi)) Jr(xi).
    CHECK(max_abs6(se3::adjoint(se3::exp(xi)) * se3::right_jacobian(xi) - se3::left_jacobian(xi)) <=
          32 * scale * e);
    // Ad(X) xi = Log(X Exp(xi) X^-1).
    const Transform<T> x = test::random_transform<Transform<T>>(g);
    if (xi.angular.norm() < T(3)) {
      const Twist<T> lhs = se3::adjoint(x) * xi;
      const Twist<T> rhs = se3::log(x * se3::exp(xi) * x.inverse());
      CHECK(twist_diff(lhs, rhs) <= 64 * scale * e);
    }
  }
}

namespace {
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
using TwAD = Twist<AD>;
using TAD = Transform<AD>;

// The perturbation d as six independent variables at 0.
TwAD ad_vars() {
  TwAD d;
  for (int i = 0; i < 3; ++i) {
    d.linear[std::size_t(i)] = AD(0.0, 6, i);
    d.angular[std::size_t(i)] = AD(0.0, 6, i + 3);
  }
  return d;
}
TAD ad_const(const Transform<double>& x) {
  const auto& q = x.rotation();
  const auto& t = x.translation();
  return {UnitQuaternion<AD>::unchecked({AD(q.w()), AD(q.x()), AD(q.y()), AD(q.z())}),
          Vector3<AD>{AD(t[0]), AD(t[1]), AD(t[2])}};
}
TwAD ad_const(const Twist<double>& xi) {
  return {{AD(xi.linear[0]), AD(xi.linear[1]), AD(xi.linear[2])},
          {AD(xi.angular[0]), AD(xi.angular[1]), AD(xi.angular[2])}};
}
// The rows of the derivative of k outputs (6 for a twist, 3 for a point).
template <int K>
Eigen::Matrix<double, K, 6> ad_rows(const AD* y) {
  Eigen::Matrix<double, K, 6> j = Eigen::Matrix<double, K, 6>::Zero();
  for (int r = 0; r < K; ++r) {
    if (y[r].derivatives().size() == 6) j.row(r) = y[r].derivatives().transpose();
  }
  return j;
}
Eigen::Matrix<double, 6, 6> ad_jac(const TwAD& y) {
  const AD v[6] = {y.linear[0], y.linear[1], y.linear[2], y.angular[0], y.angular[1], y.angular[2]};
  return ad_rows<6>(v);
}
template <class M, class E>
double ad_diff(const M& got, const E& ad) {
  return (got.to_eigen() - ad).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("every SE(3) Jacobian matches AutoDiffScalar through the same operation",
          "[se3][autodiff]") {
  auto g = test::rng(1426);
  double worst = 0;
  for (const Twist<double>& xi : sample_twists<double>(g)) {
    if (xi.angular.norm() > 3.1) continue;
    const Transform<double> a = test::random_transform<Transform<double>>(g);
    const Transform<double> b = se3::plus(a, -xi);
    const Vector3<double> p{0.5, -2, 1.5};
    const TwAD d = ad_vars();
    const TAD aa = ad_const(a), ba = ad_const(b);
    const TwAD xa = ad_const(xi);
    const double scale = 1 + xi.linear.norm() + a.translation().norm();
    auto check = [&](double diff) {
      worst = std::max(worst, diff / scale);
      CHECK(diff <= 1e-13 * scale);
    };
    // Jr: Exp(xi + d) = Exp(xi) Exp(Jr d); Jr^-1: Log(X Exp(d)) = Log X + Jr^-1 d.
    check(ad_diff(se3::right_jacobian(xi),
                  ad_jac(se3::minus(se3::exp(xa + d), ad_const(se3::exp(xi))))));
    // Jl: Exp(xi + d) = Exp(Jl d) Exp(xi).
    check(ad_diff(se3::left_jacobian(xi),
                  ad_jac(se3::log(se3::exp(xa + d) * ad_const(se3::exp(xi)).inverse()))));
    check(ad_diff(se3::right_jacobian_inverse(se3::log(a)), ad_jac(se3::log(aa * se3::exp(d)))));
    const auto pj = se3::plus_jacobians(a, xi);
    check(ad_diff(pj.x,
                  ad_jac(se3::minus(se3::plus(aa * se3::exp(d), xa), ad_const(se3::plus(a, xi))))));
    check(ad_diff(pj.tau, ad_jac(se3::minus(se3::plus(aa, xa + d), ad_const(se3::plus(a, xi))))));
    const auto mj = se3::minus_jacobians(a, b);
    check(ad_diff(mj.a, ad_jac(se3::minus(aa * se3::exp(d), ba))));
    check(ad_diff(mj.b, ad_jac(se3::minus(aa, ba * se3::exp(d)))));
    const auto cj = se3::compose_jacobians(a, b);
    check(ad_diff(cj.a, ad_jac(se3::minus(aa * se3::exp(d) * ba, ad_const(a * b)))));
    check(ad_diff(se3::inverse_jacobian(a),
                  ad_jac(se3::minus((aa * se3::exp(d)).inverse(), ad_const(a.inverse())))));
    const Vector3<AD> y = (aa * se3::exp(d)) * Vector3<AD>{AD(p[0]), AD(p[1]), AD(p[2])};
    const AD yv[3] = {y[0], y[1], y[2]};
    check(ad_diff(se3::act_jacobians(a, p).x, ad_rows<3>(yv)));
  }
  std::printf(
      "se3 Jacobians against AutoDiffScalar: worst entry difference %.3g (of 1 + |rho| + |t|)\n",
      worst);
}

TEMPLATE_TEST_CASE("pose interpolation: the screw motion and the decoupled one", "[se3]", float,
                   double) {
  using T = TestType;
  auto g = test::rng(1424);
  const T e = test::eps<T>;
  for (int i = 0; i < 100; ++i) {
    const Transform<T> a = test::random_transform<Transform<T>>(g),
                       b = test::random_transform<Transform<T>>(g);
    const Transform<T> s0 = hamilton::interpolate(a, b, T(0));
    if (test::ieee) CHECK(s0 == a);  // a Exp(0) = a exactly
    const Transform<T> s1 = hamilton::interpolate(a, b, T(1));
    CHECK(test::rotation_diff(s1.rotation(), b.rotation()) <= 8 * e);
    CHECK((s1.translation() - b.translation()).norm() <= 64 * e);
    // The midpoint m satisfies (a^-1 m)^2 = a^-1 b: the screw's constant velocity.
    const Transform<T> m = hamilton::interpolate(a, b, T(0.5));
    const Transform<T> half = a.inverse() * m, full = a.inverse() * b;
    const Transform<T> sq = half * half;
    CHECK(test::rotation_diff(sq.rotation(), full.rotation()) <= 16 * e);
    CHECK((sq.translation() - full.translation()).norm() <= 128 * e);
    // Decoupled: slerp of the rotations, the translations on the line.
    const Transform<T> d = hamilton::interpolate_decoupled(a, b, T(0.25));
    CHECK(test::rotation_diff(d.rotation(), hamilton::slerp(a.rotation(), b.rotation(), T(0.25))) <=
          test::exact_or_eps<T>(2));
    CHECK((d.translation() - (a.translation() * T(0.75) + b.translation() * T(0.25))).norm() <=
          16 * e);
  }
  // A screw about z through the origin: quarter turn and 2 along z, at t = 1/2: the eighth
  // turn and 1 along z (hand-derived).
  const Transform<T> b{
      UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, hamilton::math::pi<T> / 2),
      Vector3<T>{0, 0, 2}};
  const Transform<T> m = hamilton::interpolate(Transform<T>{}, b, T(0.5));
  CHECK(test::rotation_diff(m.rotation(), UnitQuaternion<T>::from_axis_angle(
                                              Vector3<T>{0, 0, 1}, hamilton::math::pi<T> / 4)) <=
        2 * e);
  CHECK((m.translation() - Vector3<T>{0, 0, 1}).norm() <= 4 * e);
}

TEST_CASE("Twist and Matrix6 convert to and from Eigen", "[se3][eigen]") {
  const Twist<double> xi{{1, 2, 3}, {4, 5, 6}};
  const Eigen::Matrix<double, 6, 1> v = xi.to_eigen();
  CHECK(v == (Eigen::Matrix<double, 6, 1>() << 1, 2, 3, 4, 5, 6).finished());
  CHECK(Twist<double>::from_eigen(v) == xi);
  Eigen::Matrix<double, 6, 6> m;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) m(r, c) = 10 * r + c;
  }
  const Matrix6<double> h = m;
  CHECK(h(2, 5) == 25);
  CHECK(h.to_eigen() == m);
  const Eigen::Matrix<double, 6, 6> back = h;
  CHECK(back == m);
  // The products agree with Eigen's (small integers: exact).
  CHECK((h * h).to_eigen() == m * m);
  CHECK((h * xi).to_eigen() == m * v);
  CHECK(h.transpose().to_eigen() == m.transpose());
}

namespace {
template <class T>
constexpr bool constexpr_se3() {
  constexpr Twist<T> xi{{T(0.5), T(-1), T(2)}, {T(0.3), T(-0.2), T(0.9)}};
  constexpr Transform<T> x = se3::exp(xi);
  constexpr Twist<T> back = se3::log(x);
  constexpr T e = std::numeric_limits<T>::epsilon();
  for (std::size_t i = 0; i < 6; ++i) {
    if (hamilton::math::abs(back[i] - xi[i]) > 16 * e) return false;
  }
  constexpr Matrix6<T> i6 = se3::right_jacobian(xi) * se3::right_jacobian_inverse(xi);
  for (std::size_t r = 0; r < 6; ++r) {
    for (std::size_t c = 0; c < 6; ++c) {
      if (hamilton::math::abs(i6(r, c) - (r == c ? T(1) : T(0))) > 32 * e) return false;
    }
  }
  static_assert(se3::right_jacobian(xi) == se3::left_jacobian(-xi));
  static_assert(se3::compose_jacobians(x, x).b == Matrix6<T>::identity());
  static_assert(se3::vee(se3::hat(xi)) == xi && se3::hat(xi)(0, 3) == T(0.5));
  constexpr Transform<T> y = se3::exp(-xi * T(2));
  static_assert(se3::lplus(x, xi) == se3::exp(xi) * x && se3::between(x, y) == x.inverse() * y);
  static_assert(se3::lminus(x, y) == se3::log(x * y.inverse()));
  static_assert(se3::lplus_jacobians(x, xi).x == Matrix6<T>::identity());
  static_assert(se3::lminus_jacobians(x, y).a == -se3::lminus_jacobians(x, y).b);
  static_assert(se3::between_jacobians(x, y).b == Matrix6<T>::identity());
  static_assert(se3::bracket(xi, xi) == Twist<T>{});
  static_assert(se3::Group::exp(xi) == x);
  constexpr Transform<T> two[2] = {x, x};
  static_assert(se3::average(std::span<const Transform<T>>(two)) == x);
  return true;
}
static_assert(constexpr_se3<float>() && constexpr_se3<double>() && constexpr_se3<long double>());

template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
}  // namespace

TEMPLATE_TEST_CASE("SE(3) Exp, Log and Jacobians agree in constant evaluation and at run time",
                   "[se3][constexpr]", float, double, long double) {
  using T = TestType;
  constexpr Twist<T> xi{{T(0.5), T(-1), T(2)}, {T(0.3), T(-0.2), T(0.9)}};
  constexpr Transform<T> x = se3::exp(xi);
  constexpr Matrix6<T> jr = se3::right_jacobian(xi);
  const Twist<T> r{{runtime(xi.linear[0]), runtime(xi.linear[1]), runtime(xi.linear[2])},
                   {runtime(xi.angular[0]), runtime(xi.angular[1]), runtime(xi.angular[2])}};
  const Transform<T> xr = se3::exp(r);
  CHECK(test::rotation_diff(x.rotation(), xr.rotation()) <= 2 * test::eps<T>);
  CHECK((x.translation() - xr.translation()).norm() <= 8 * test::eps<T>);
  CHECK(max_abs6(jr - se3::right_jacobian(r)) <= 4 * test::eps<T>);
}

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEMPLATE_TEST_CASE("B77: the Jacobians at zero are exactly the identity", "[bad_input][B77]", float,
                   double, long double) {
  using T = TestType;
  const Vector3<T> z{bad_input::runtime(T(0)), -T(0), T(0)};
  const Matrix3<T> i3 = Matrix3<T>::identity();
  CHECK(so3::right_jacobian(z) == i3);
  CHECK(so3::left_jacobian(z) == i3);
  CHECK(so3::right_jacobian_inverse(z) == i3);
  CHECK(so3::left_jacobian_inverse(z) == i3);
  STATIC_REQUIRE(so3::right_jacobian(Vector3<T>{}) == Matrix3<T>::identity());
  const Twist<T> xi{z, z};
  const Matrix6<T> i6 = Matrix6<T>::identity();
  CHECK(se3::right_jacobian(xi) == i6);
  CHECK(se3::left_jacobian(xi) == i6);
  CHECK(se3::right_jacobian_inverse(xi) == i6);
  CHECK(se3::left_jacobian_inverse(xi) == i6);
  const auto q = UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 1, 0}, T(0.7));
  const auto mj = so3::minus_jacobians(q, q);
  CHECK(mj.a == i3);
  CHECK(mj.b == -i3);
}

TEMPLATE_TEST_CASE("B78: NaN in a tangent vector or a group element gives NaN entries",
                   "[bad_input][B78]", float, double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  const Vector3<T> tn{T(0.1), n, T(0.2)};
  auto all_nan3 = [](const Matrix3<T>& m) {
    for (std::size_t i = 0; i < 9; ++i) {
      if (!std::isnan(m.data()[i])) return false;
    }
    return true;
  };
  // Every entry NaN but the lower-left block, which is zero by structure.
  auto all_nan6 = [](const Matrix6<T>& m) {
    for (std::size_t r = 0; r < 6; ++r) {
      for (std::size_t c = 0; c < 6; ++c) {
        if (r >= 3 && c < 3 ? !(m(r, c) == 0) : !std::isnan(m(r, c))) return false;
      }
    }
    return true;
  };
  CHECK(all_nan3(so3::right_jacobian(tn)));
  CHECK(all_nan3(so3::left_jacobian(tn)));
  CHECK(all_nan3(so3::right_jacobian_inverse(tn)));
  CHECK(all_nan3(so3::left_jacobian_inverse(tn)));
  const UnitQuaternion<T> qn = UnitQuaternion<T>::from_wxyz(n, 0, 0, 0);  // all NaN
  CHECK(all_nan3(so3::adjoint(qn)));
  CHECK(std::isnan(so3::log(qn)[0]));
  CHECK(std::isnan(so3::plus(UnitQuaternion<T>{}, tn).w()));
  const Twist<T> xn{Vector3<T>{1, 2, 3}, tn};
  CHECK(all_nan6(se3::right_jacobian(xn)));
  CHECK(all_nan6(se3::left_jacobian_inverse(xn)));
  const Transform<T> x = se3::exp(xn);
  CHECK(std::isnan(x.rotation().w()));
  CHECK(std::isnan(x.translation()[0]));
  const Twist<T> l = se3::log(Transform<T>{qn, Vector3<T>{1, 2, 3}});
  for (std::size_t i = 0; i < 6; ++i) CHECK(std::isnan(l[i]));
}

TEMPLATE_TEST_CASE("B84: Log and Exp of a half turn are finite", "[bad_input][B84]", float,
                   double) {
  using T = TestType;
  const Transform<T> x{UnitQuaternion<T>::from_wxyz(0, 0, 0, 1), Vector3<T>{1, 2, 3}};
  const Twist<T> xi = se3::log(x);
  const T pi = hamilton::math::pi<T>;
  const T e = test::eps<T>;
  CHECK(twist_diff(xi, Twist<T>{{pi, -pi / 2, 3}, {0, 0, pi}}) <= 8 * e);
  const Transform<T> back = se3::exp(xi);
  CHECK(test::rotation_diff(back.rotation(), x.rotation()) <= 2 * e);
  CHECK((back.translation() - x.translation()).norm() <= 16 * e);
}

// The typed property suite of every group (tests/lie_group_properties.hpp).
HAMILTON_LIE_GROUP_PROPERTIES(se3, hamilton::Vector3, 3, 3)

// ---------------------------------------------------------------------------------------
// The geodesic mean (so3::average, se3::average: detail/lie_mean.hpp).

namespace {
// The weighted sum of residuals sum_i w_i minus(x_i, m) / sum_i w_i in long double: zero at
// the mean (its defining condition, checked independently of the iteration).
template <class G, class E, class T>
L residual(const std::vector<E>& xs, const std::vector<T>& w, const E& m) {
  using EL = typename G::template Element<L>;
  const EL ml = m.template cast<L>();
  Eigen::Matrix<L, int(G::dof), 1> s = Eigen::Matrix<L, int(G::dof), 1>::Zero();
  L total = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    s += L(w[i]) * G::minus(xs[i].template cast<L>(), ml).to_eigen();
    total += L(w[i]);
  }
  return (s / total).norm();
}
}  // namespace

TEMPLATE_TEST_CASE("the geodesic mean meets its defining condition and converges by its rule",
                   "[se3][so3][average]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(2406);
  std::uniform_real_distribution<double> u(0.1, 2);
  for (int trial = 0; trial < 20; ++trial) {
    // Poses spread about a random centre by up to 0.5 rad and 1 in translation, unequal
    // weights.
    const Transform<T> c = se3::random<T>(g);
    std::vector<Transform<T>> xs;
    std::vector<UnitQuaternion<T>> qs;
    std::vector<T> w;
    for (int i = 0; i < 7; ++i) {
      const auto d = test::random_unit_vector<Vector3<T>>(g);
      const auto e = test::random_unit_vector<Vector3<T>>(g);
      xs.push_back(se3::plus(c, Twist<T>{d * T(u(g) / 2), e * T(u(g) / 4)}));
      qs.push_back(xs.back().rotation());
      w.push_back(T(u(g)));
    }
    const auto r = hamilton::detail::lie::iterated_mean<se3::Group, T>(xs, w);
    CHECK(r.converged);
    // Linear convergence: about 12 steps reach x87 long double's eps, 24 binary128's.
    CHECK(r.iterations <= (std::numeric_limits<T>::digits > 64 ? 24u : 12u));
    // The scale of the data is about 1: the residual is a few eps.
    CHECK(residual<se3::Group>(xs, w, r.mean) <= 64 * test::eps<T>);
    CHECK(se3::average(std::span<const Transform<T>>(xs), std::span<const T>(w)) == r.mean);
    const auto q = hamilton::detail::lie::iterated_mean<so3::Group, T>(qs, w);
    CHECK(q.converged);
    CHECK(residual<so3::Group>(qs, w, q.mean) <= 32 * test::eps<T>);
  }
}

TEMPLATE_TEST_CASE(
    "the SE(3) mean of poses with one translation is the SO(3) mean, near the "
    "chordal average",
    "[se3][so3][average]", float, double) {
  using T = TestType;
  auto g = test::rng(2407);
  for (const double spread : {0.02, 0.2}) {
    const Vector3<T> t{T(1), T(-2), T(0.5)};
    const UnitQuaternion<T> c = so3::random<T>(g);
    std::vector<Transform<T>> xs;
    std::vector<UnitQuaternion<T>> qs;
    for (int i = 0; i < 6; ++i) {
      const UnitQuaternion<T> q =
          so3::plus(c, test::random_unit_vector<Vector3<T>>(g) * T(spread * (0.5 + 0.1 * i)));
      qs.push_back(q);
      xs.push_back({q, t});
    }
    const Transform<T> m = se3::average(std::span<const Transform<T>>(xs));
    const UnitQuaternion<T> q = so3::average(std::span<const UnitQuaternion<T>>(qs));
    // The translations' residuals are 0 (b^-1 a has translation R^T (t - t) = 0), so the
    // iteration is SO(3)'s step for step: the same rotation, the common translation.
    if constexpr (test::ieee) {
      CHECK(m.rotation() == q);
      CHECK(m.translation() == t);
    }
    CHECK(so3::minus(m.rotation(), q).norm() <= 4 * test::eps<T>);
    // The chordal average (hamilton::average) agrees to third order in the spread: within
    // spread^3 / 4 here (0.043 spread^3 at most in 200 draws of this kind).
    const UnitQuaternion<T> chordal = hamilton::average(std::span<const UnitQuaternion<T>>(qs));
    const double d = double(so3::minus(chordal, q).norm());
    CHECK(d <= spread * spread * spread / 4 + 8 * double(test::eps<T>));
  }
}

TEMPLATE_TEST_CASE(
    "B138: the geodesic mean of no elements, or of weights all zero, is the identity",
    "[bad_input][B138]", float, double) {
  using T = TestType;
  CHECK(so3::average(std::span<const UnitQuaternion<T>>{}) == UnitQuaternion<T>::identity());
  CHECK(se3::average(std::span<const Transform<T>>{}) == Transform<T>::identity());
  const UnitQuaternion<T> qs[] = {bad_input::some_rotation<T>(), bad_input::rz90<T>()};
  const Transform<T> xs[] = {{qs[0], Vector3<T>{1, 2, 3}}, {qs[1], Vector3<T>{}}};
  const T zero[] = {0, 0};
  CHECK(so3::average(std::span<const UnitQuaternion<T>>(qs), std::span<const T>(zero)) ==
        UnitQuaternion<T>::identity());
  CHECK(se3::average(std::span<const Transform<T>>(xs), std::span<const T>(zero)) ==
        Transform<T>::identity());
}

TEMPLATE_TEST_CASE("B139: a NaN element gives an all-NaN geodesic mean, after one step",
                   "[bad_input][B139]", float, double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  const UnitQuaternion<T> bad = UnitQuaternion<T>::unchecked(hamilton::Quaternion<T>{n, n, n, n});
  const std::vector<UnitQuaternion<T>> qs = {bad_input::some_rotation<T>(), bad};
  const auto r = hamilton::detail::lie::iterated_mean<so3::Group, T>(qs, {});
  CHECK(bad_input::all_nan(r.mean));
  CHECK(r.iterations == 1);
  CHECK_FALSE(r.converged);
  const std::vector<Transform<T>> xs = {Transform<T>{}, {UnitQuaternion<T>{}, Vector3<T>{n, 0, 0}}};
  const auto s = hamilton::detail::lie::iterated_mean<se3::Group, T>(xs, {});
  CHECK(std::isnan(s.mean.translation()[0]));
  CHECK(s.iterations == 1);
  CHECK_FALSE(s.converged);
}

TEMPLATE_TEST_CASE(
    "B140: elements with no unique mean give one of the means; spread data stops "
    "at the cap",
    "[bad_input][B140]", float, double) {
  using T = TestType;
  // a and a half turn from it: both midpoints, a Exp(+-pi/2 x), are means.
  const UnitQuaternion<T> a = bad_input::some_rotation<T>();
  const Vector3<T> axis{1, 0, 0};
  const T pi = hamilton::math::pi<T>;
  const std::vector<UnitQuaternion<T>> qs = {a, so3::plus(a, axis * pi)};
  const auto r = hamilton::detail::lie::iterated_mean<so3::Group, T>(qs, {});
  const T d = std::min(so3::minus(r.mean, so3::plus(a, axis * (pi / 2))).norm(),
                       so3::minus(r.mean, so3::plus(a, axis * (-pi / 2))).norm());
  CHECK(d <= 8 * test::eps<T>);
  CHECK(r.converged);
  // Rotations spread over the whole group: a defined unit result within the 64 steps.
  auto g = test::rng(2408);
  std::vector<UnitQuaternion<T>> spread;
  for (int i = 0; i < 40; ++i) spread.push_back(so3::random<T>(g));
  const auto s = hamilton::detail::lie::iterated_mean<so3::Group, T>(spread, {});
  CHECK(s.iterations <= hamilton::detail::lie::mean_max_iterations);
  CHECK(bad_input::unit_error(s.mean) <= 4 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B141: NaN in lplus, lminus, between and their Jacobians", "[bad_input][B141]",
                   float, double) {
  using T = TestType;
  const T n = bad_input::nan_v<T>();
  const UnitQuaternion<T> bad = UnitQuaternion<T>::unchecked(hamilton::Quaternion<T>{n, n, n, n});
  const UnitQuaternion<T> a = bad_input::some_rotation<T>();
  const Vector3<T> tau{T(0.1), T(0.2), T(-0.3)};
  CHECK(bad_input::all_nan(so3::lplus(bad, tau)));
  CHECK(bad_input::all_nan(so3::lplus(a, Vector3<T>{n, 0, 0})));
  CHECK(bad_input::all_nan(so3::lminus(bad, a)));
  CHECK(bad_input::all_nan(so3::between(a, bad)));
  // The Jacobians that do not depend on an argument keep their exact value (I).
  CHECK(so3::lplus_jacobians(bad, tau).x == Matrix3<T>::identity());
  CHECK(bad_input::all_nan(so3::lplus_jacobians(bad, tau).tau));
  CHECK(bad_input::all_nan(so3::lminus_jacobians(bad, a).a));
  CHECK(bad_input::all_nan(so3::lminus_jacobians(a, bad).b));
  CHECK(bad_input::all_nan(so3::between_jacobians(bad, a).a));
  CHECK(so3::between_jacobians(bad, a).b == Matrix3<T>::identity());
  const Transform<T> x{a, Vector3<T>{1, 2, 3}}, nx{bad, Vector3<T>{}};
  const Twist<T> xi{Vector3<T>{1, 0, 0}, tau};
  CHECK(bad_input::all_nan(se3::lplus(nx, xi).rotation()));
  CHECK(bad_input::all_nan(se3::lminus(nx, x).angular));
  CHECK(bad_input::all_nan(se3::between(x, nx).rotation()));
  CHECK(se3::lplus_jacobians(nx, xi).x == Matrix6<T>::identity());
  CHECK(std::isnan(se3::lplus_jacobians(nx, xi).tau(0, 0)));
  CHECK(std::isnan(se3::lminus_jacobians(nx, x).a(3, 3)));
  CHECK(se3::between_jacobians(nx, x).b == Matrix6<T>::identity());
}

TEMPLATE_TEST_CASE("B142: lminus of a half turn is on the principal branch, |tau| = pi",
                   "[bad_input][B142]", float, double) {
  using T = TestType;
  const T pi = hamilton::math::pi<T>;
  const UnitQuaternion<T> a = bad_input::some_rotation<T>();
  const UnitQuaternion<T> half = UnitQuaternion<T>::from_wxyz(0, 0, 0, 1);  // pi about z
  const Vector3<T> t = so3::lminus(half * a, a);
  CHECK(std::abs(t.norm() - pi) <= 4 * test::eps<T>);
  CHECK(std::abs(std::abs(t[2]) - pi) <= 4 * test::eps<T>);
  const Twist<T> s = se3::lminus(Transform<T>{half, Vector3<T>{1, 0, 0}}, Transform<T>{});
  CHECK(std::abs(s.angular.norm() - pi) <= 4 * test::eps<T>);
  CHECK(std::isfinite(s.linear[0]));
}

TEMPLATE_TEST_CASE(
    "B157: the SE(3) Jacobians at huge finite rotation angles are finite and fix "
    "their twist",
    "[bad_input][B157]", float, double) {
  using T = TestType;
  // Q's coefficients are formed from a, b and t^2 alone: t^5, which float overflows from
  // t = 5.2e7, is never formed (fixed: Jr tau - tau was 4 at t = 5.05e7 in float, 2.25e15 at
  // t = 6.06e7). Jr(xi) xi = xi holds for every twist.
  for (const T t : {T(5.05e7), T(6.06e7), T(1e9), T(1e15)}) {
    const Twist<T> xi{Vector3<T>{1, 2, 3}, Vector3<T>{T(0.6), T(0), T(0.8)} * t};
    const Matrix6<T> jr = se3::right_jacobian(xi);
    const Twist<T> fixed = jr * xi - xi;
    INFO("theta " << t);
    for (std::size_t i = 0; i < 6; ++i) CHECK(std::isfinite(fixed[i]));
    CHECK(std::sqrt(fixed.squared_norm()) <= 64 * test::eps<T> * std::sqrt(xi.squared_norm()));
    const Twist<T> l = se3::left_jacobian(xi) * xi - xi;
    CHECK(std::sqrt(l.squared_norm()) <= 64 * test::eps<T> * std::sqrt(xi.squared_norm()));
  }
}
