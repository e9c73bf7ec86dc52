// hamilton/so3.hpp: hat and vee, the Jacobians against long-double closed forms (series
// below 1e-3, the formulas above, the inverses by long-double matrix inversion), the
// identities between them, every Jacobian against long-double central differences of its
// operation and against Eigen's AutoDiffScalar, constant against run-time evaluation, and
// the degenerate input (rows of docs/degenerate-input.md).
#include <array>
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
#include <hamilton/so3.hpp>

#include "bad_input_support.hpp"
#include "lie_group_properties.hpp"
#include "support.hpp"

using hamilton::Matrix3;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

namespace {
using L = long double;
using M3L = Eigen::Matrix<L, 3, 3>;
using V3L = Eigen::Matrix<L, 3, 1>;

// A uniformly distributed rotation.
template <class T>
UnitQuaternion<T> random_rotation(std::mt19937_64& g) {
  return test::random_unit_quaternion<UnitQuaternion<T>>(g);
}

// The coefficients (1 - cos t)/t^2 and (t - sin t)/t^3 in long double: below 1e-3 from
// their series (terms generated here from factorials), above from std::sin / std::cos.
void ref_ab(L t, L& a, L& b) {
  if (t < 1e-3L) {
    a = 0;
    b = 0;
    L f2 = 2, f3 = 6, p = 1;  // (2k+2)!, (2k+3)!, (-t^2)^k
    for (int k = 0; k < 6; ++k) {
      a += p / f2;
      b += p / f3;
      p *= -t * t;
      f2 *= L(2 * k + 3) * L(2 * k + 4);
      f3 *= L(2 * k + 4) * L(2 * k + 5);
    }
  } else {
    a = (1 - std::cos(t)) / (t * t);
    b = (t - std::sin(t)) / (t * t * t);
  }
}

// Jr (left = false) or Jl (left = true), or their inverses, in long double.
M3L ref_jacobian(const V3L& tau, bool left, bool inverse) {
  L a, b;
  ref_ab(tau.norm(), a, b);
  const M3L h = lie_test::skew(tau);
  const M3L j = M3L::Identity() + (left ? a : -a) * h + b * h * h;
  return inverse ? M3L(j.inverse()) : j;
}

template <class T>
V3L to_l(const Vector3<T>& v) {
  return V3L(L(v[0]), L(v[1]), L(v[2]));
}

template <class T>
L max_entry_diff(const Matrix3<T>& m, const M3L& r) {
  L d = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      d = std::max(d, std::abs(L(m(i, j)) - r(Eigen::Index(i), Eigen::Index(j))));
    }
  }
  return d;
}

// Vectors of length theta in random directions, theta over the three regions: the series
// (1e-9 .. 0.25), generic (0.25 .. pi - 1e-3) and within 1e-8 of pi.
template <class T>
std::vector<Vector3<T>> sample_vectors(std::mt19937_64& g) {
  std::vector<Vector3<T>> out;
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  auto dir = [&] {
    const Vector3<double> d = test::random_unit_vector<Vector3<double>>(g);
    return d;
  };
  for (int i = 0; i < 300; ++i) {
    double theta;
    if (i % 3 == 0) {
      theta = std::pow(10.0, -9 + 8.4 * u(g));  // 1e-9 .. 0.25
    } else if (i % 3 == 1) {
      theta = 0.25 + (pi - 1e-3 - 0.25) * u(g);
    } else {
      theta = pi - 1e-8 * u(g);
    }
    const Vector3<double> d = dir() * theta;
    out.push_back({T(d[0]), T(d[1]), T(d[2])});
  }
  out.push_back({T(0), T(0), T(0)});
  out.push_back({T(0), T(0), T(pi)});
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("hat and vee", "[so3]", float, double, long double) {
  using T = TestType;
  const Vector3<T> v{T(0.5), T(-1.25), T(3)};
  const Vector3<T> p{T(2), T(0.75), T(-1.5)};
  CHECK(so3::vee(so3::hat(v)) == v);
  // [v]x p == v x p: values exact in binary (products and sums of short dyadics).
  CHECK(so3::hat(v) * p == hamilton::cross(v, p));
  CHECK(so3::hat(v).transpose() == -so3::hat(v));
  // vee takes the skew part: a symmetric matrix adds nothing.
  const Matrix3<T> sym{T(1), T(2), T(3), T(2), T(4), T(5), T(3), T(5), T(6)};
  CHECK(so3::vee(so3::hat(v) + sym) == v);
  CHECK(so3::vee(sym) == Vector3<T>{});
}

TEMPLATE_TEST_CASE("the Jacobians match long-double closed forms at 0, generic angles and pi",
                   "[so3]", float, double) {
  using T = TestType;
  auto g = test::rng(1401);
  L worst[4] = {0, 0, 0, 0};
  for (const Vector3<T>& tau : sample_vectors<T>(g)) {
    const V3L t = to_l(tau);
    const Matrix3<T> got[4] = {so3::right_jacobian(tau), so3::left_jacobian(tau),
                               so3::right_jacobian_inverse(tau), so3::left_jacobian_inverse(tau)};
    const M3L ref[4] = {ref_jacobian(t, false, false), ref_jacobian(t, true, false),
                        ref_jacobian(t, false, true), ref_jacobian(t, true, true)};
    for (int k = 0; k < 4; ++k) {
      // Entries of Jr, Jl are at most 1; of the inverses at most about pi^2/4 + 1 near pi.
      const L scale = std::max(L(1), ref[k].cwiseAbs().maxCoeff());
      worst[k] = std::max(worst[k], max_entry_diff(got[k], ref[k]) / (scale * test::eps<T>));
    }
  }
  std::printf(
      "so3 Jacobians, worst entry error in eps (%s): Jr %.2Lf Jl %.2Lf Jr^-1 %.2Lf Jl^-1 %.2Lf\n",
      sizeof(T) == 4 ? "float" : "double", worst[0], worst[1], worst[2], worst[3]);
  for (L w : worst) CHECK(w <= 4);
}

TEMPLATE_TEST_CASE("identities of the SO(3) Jacobians", "[so3]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(1402);
  const T e = test::eps<T>;
  for (const Vector3<T>& tau : sample_vectors<T>(g)) {
    // Jr(tau) = Jl(-tau) = Jl(tau)^T: the same arithmetic, bit for bit (in IEEE builds;
    // under -ffast-math the compiler may order the two differently).
    if (test::ieee) {
      CHECK(so3::right_jacobian(tau) == so3::left_jacobian(-tau));
      CHECK(so3::right_jacobian(tau) == so3::left_jacobian(tau).transpose());
      CHECK(so3::right_jacobian_inverse(tau) == so3::left_jacobian_inverse(-tau));
    } else {
      CHECK(hamilton::detail::max_abs_entry(so3::right_jacobian(tau) - so3::left_jacobian(-tau)) <=
            2 * e);
      CHECK(hamilton::detail::max_abs_entry(so3::right_jacobian(tau) -
                                            so3::left_jacobian(tau).transpose()) <= 2 * e);
    }
    // Jr Jr^-1 = I; Jl Jl^-1 = I (condition of Jr up to about 2.5 for |tau| <= pi).
    const Matrix3<T> i1 = so3::right_jacobian(tau) * so3::right_jacobian_inverse(tau);
    const Matrix3<T> i2 = so3::left_jacobian_inverse(tau) * so3::left_jacobian(tau);
    CHECK(hamilton::detail::max_abs_entry(i1 - Matrix3<T>::identity()) <= 12 * e);
    CHECK(hamilton::detail::max_abs_entry(i2 - Matrix3<T>::identity()) <= 12 * e);
    // Jl(tau) = R(Exp(tau)) Jr(tau), i.e. Jl = Ad(Exp(tau)) Jr.
    const Matrix3<T> r = so3::exp(tau).to_matrix();
    CHECK(hamilton::detail::max_abs_entry(r * so3::right_jacobian(tau) - so3::left_jacobian(tau)) <=
          8 * e);
    // Jr(tau) tau = tau: the rotation axis is a fixed direction.
    CHECK((so3::right_jacobian(tau) * tau - tau).norm() <= 4 * e * (T(1) + tau.norm()));
  }
}

TEMPLATE_TEST_CASE("the adjoint: Ad(q) tau = Log(q Exp(tau) q^-1)", "[so3]", float, double) {
  using T = TestType;
  auto g = test::rng(1403);
  for (int i = 0; i < 200; ++i) {
    const UnitQuaternion<T> q = random_rotation<T>(g);
    const Vector3<T> tau = test::random_unit_vector<Vector3<T>>(g) * T(0.1 + 2.9 * (i / 200.0));
    const Vector3<T> lhs = so3::adjoint(q) * tau;
    const Vector3<T> rhs = so3::log(q * so3::exp(tau) * q.inverse());
    CHECK((lhs - rhs).norm() <= 16 * test::eps<T>);
  }
}

namespace {
using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;

Vector3<AD> ad_vars(const Vector3<double>& x) {
  return {AD(x[0], 3, 0), AD(x[1], 3, 1), AD(x[2], 3, 2)};
}
template <class T>
Vector3<AD> ad_const(const Vector3<T>& x) {
  return {AD(x[0]), AD(x[1]), AD(x[2])};
}
UnitQuaternion<AD> ad_const(const UnitQuaternion<double>& q) {
  return UnitQuaternion<AD>::unchecked({AD(q.w()), AD(q.x()), AD(q.y()), AD(q.z())});
}
Eigen::Matrix3d ad_jacobian(const Vector3<AD>& y) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int r = 0; r < 3; ++r) {
    const auto& d = y[std::size_t(r)].derivatives();
    if (d.size() == 3) j.row(r) = d.transpose();
  }
  return j;
}
double diff(const Eigen::Matrix3d& a, const Matrix3<double>& b) {
  return (a - b.to_eigen()).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("autodiff through Exp and Log gives the closed-form Jacobians, at 0 and near pi",
          "[so3][autodiff]") {
  auto g = test::rng(1405);
  std::vector<Vector3<double>> taus = sample_vectors<double>(g);
  double worst_log = 0;
  taus.push_back({0, 0, 3.14159265358979323846 - 1e-9});
  for (const Vector3<double>& tau : taus) {
    const Vector3<AD> zero = ad_vars({0, 0, 0});
    // d Log(Exp(tau)^-1 Exp(tau + d)) / dd at 0 = Jr(tau).
    const Vector3<AD> t = ad_const(tau) + zero;
    const Vector3<AD> y1 = so3::minus(so3::exp(t), ad_const(so3::exp(tau)));
    CHECK(diff(ad_jacobian(y1), so3::right_jacobian(tau)) <= 1e-13);
    // d Log(q Exp(d)) / dd at 0 = Jr^-1(Log q): Log's gradient does not vanish near pi.
    const UnitQuaternion<double> q = so3::exp(tau);
    const Vector3<AD> y2 = so3::log(ad_const(q) * so3::exp(zero));
    const Vector3<double> lq = so3::log(q);
    const double d2 = diff(ad_jacobian(y2), so3::right_jacobian_inverse(lq));
    worst_log = std::max(worst_log, d2);
    CHECK(d2 <= 1e-14);
  }
  std::printf("autodiff of Log against Jr^-1: worst entry difference %.3g\n", worst_log);
  // At the identity exactly: d Log(Exp(d)) = I.
  const Vector3<AD> y = so3::log(so3::exp(ad_vars({0, 0, 0})));
  CHECK(diff(ad_jacobian(y), Matrix3<double>::identity()) <= test::exact_or_eps<double>(2));
}

TEST_CASE("the Jacobians of plus, minus, compose, inverse and act match AutoDiffScalar",
          "[so3][autodiff]") {
  auto g = test::rng(1406);
  for (const Vector3<double>& tau : sample_vectors<double>(g)) {
    if (tau.norm() > 3.1) continue;
    const UnitQuaternion<double> a = random_rotation<double>(g);
    const UnitQuaternion<double> b = so3::plus(a, -tau);
    const Vector3<double> p{0.5, -2, 1.5};
    const Vector3<AD> d = ad_vars({0, 0, 0});
    const UnitQuaternion<AD> aa = ad_const(a), ba = ad_const(b);
    const auto pj = so3::plus_jacobians(a, tau);
    CHECK(diff(ad_jacobian(so3::minus(so3::plus(aa * so3::exp(d), ad_const(tau)),
                                      ad_const(so3::plus(a, tau)))),
               pj.x) <= 1e-14);
    CHECK(
        diff(ad_jacobian(so3::minus(so3::plus(aa, ad_const(tau) + d), ad_const(so3::plus(a, tau)))),
             pj.tau) <= 1e-14);
    const auto mj = so3::minus_jacobians(a, b);
    CHECK(diff(ad_jacobian(so3::minus(aa * so3::exp(d), ba)), mj.a) <= 1e-13);
    CHECK(diff(ad_jacobian(so3::minus(aa, ba * so3::exp(d))), mj.b) <= 1e-13);
    const auto cj = so3::compose_jacobians(a, b);
    CHECK(diff(ad_jacobian(so3::minus(aa * so3::exp(d) * ba, ad_const(a * b))), cj.a) <= 1e-14);
    CHECK(diff(ad_jacobian(so3::minus(aa * ba * so3::exp(d), ad_const(a * b))), cj.b) <= 1e-14);
    CHECK(diff(ad_jacobian(so3::minus((aa * so3::exp(d)).inverse(), ad_const(a.inverse()))),
               so3::inverse_jacobian(a)) <= 1e-14);
    const auto aj = so3::act_jacobians(a, p);
    CHECK(diff(ad_jacobian((aa * so3::exp(d)).rotate(ad_const(p))), aj.x) <= 1e-14);
    CHECK(diff(ad_jacobian(aa.rotate(ad_const(p) + d)), aj.p) <= 1e-14);
  }
}

namespace {
template <class T>
constexpr bool constexpr_so3() {
  constexpr Vector3<T> tau{T(0.3), T(-0.2), T(0.9)};
  constexpr Matrix3<T> jr = so3::right_jacobian(tau);
  constexpr Matrix3<T> jri = so3::right_jacobian_inverse(tau);
  constexpr Matrix3<T> i = jr * jri;
  constexpr T e = std::numeric_limits<T>::epsilon();
  static_assert(hamilton::detail::max_abs_entry(i - Matrix3<T>::identity()) < 8 * e);
  static_assert(so3::left_jacobian(tau) == jr.transpose());
  static_assert(so3::vee(so3::hat(tau)) == tau);
  constexpr Vector3<T> small{T(1e-3), T(2e-3), T(-1e-3)};  // the series branch
  static_assert(hamilton::detail::max_abs_entry(so3::left_jacobian_inverse(small) *
                                                    so3::left_jacobian(small) -
                                                Matrix3<T>::identity()) < 4 * e);
  constexpr auto a = UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, T(0.5));
  constexpr auto mj = so3::minus_jacobians(a, UnitQuaternion<T>{});
  static_assert(mj.a(0, 0) == mj.b(0, 0) * T(-1));
  static_assert(so3::act_jacobians(a, Vector3<T>{1, 0, 0}).p == a.to_matrix());
  // The left forms, between, the bracket and the mean (exact: the same arithmetic, or
  // values that rounding does not reach).
  constexpr auto b = so3::exp(tau);
  static_assert(so3::lplus(a, tau) == b * a && so3::between(a, b) == a.inverse() * b);
  static_assert(so3::lminus(a, b) == so3::log(a * b.inverse()));
  static_assert(so3::lplus_jacobians(a, tau).x == Matrix3<T>::identity());
  static_assert(so3::lminus_jacobians(a, b).a == -so3::lminus_jacobians(a, b).b);
  static_assert(so3::between_jacobians(a, b).b == Matrix3<T>::identity());
  static_assert(so3::bracket(Vector3<T>{1, 0, 0}, Vector3<T>{0, 1, 0}) == Vector3<T>{0, 0, 1});
  static_assert(so3::Group::exp(tau) == so3::exp(tau) && so3::Group::log(b) == so3::log(b));
  constexpr UnitQuaternion<T> two[2] = {a, a};
  static_assert(so3::average(std::span<const UnitQuaternion<T>>(two)) == a);
  return true;
}
static_assert(constexpr_so3<float>() && constexpr_so3<double>() && constexpr_so3<long double>());

template <class T>
T runtime(T x) {
  volatile T v = x;
  return v;
}
}  // namespace

TEMPLATE_TEST_CASE("the SO(3) Jacobians agree in constant evaluation and at run time",
                   "[so3][constexpr]", float, double, long double) {
  using T = TestType;
  constexpr Vector3<T> tau{T(0.3), T(-0.2), T(0.9)}, small{T(1e-3), T(2e-3), T(-1e-3)};
  constexpr Vector3<T> near_pi{T(0), T(0.6), T(3.08)};
  constexpr Matrix3<T> c[6] = {so3::right_jacobian(tau),     so3::right_jacobian_inverse(tau),
                               so3::right_jacobian(small),   so3::right_jacobian_inverse(small),
                               so3::right_jacobian(near_pi), so3::right_jacobian_inverse(near_pi)};
  const auto rt = [](const Vector3<T>& v) {
    return Vector3<T>{runtime(v[0]), runtime(v[1]), runtime(v[2])};
  };
  const Matrix3<T> r[6] = {
      so3::right_jacobian(rt(tau)),     so3::right_jacobian_inverse(rt(tau)),
      so3::right_jacobian(rt(small)),   so3::right_jacobian_inverse(rt(small)),
      so3::right_jacobian(rt(near_pi)), so3::right_jacobian_inverse(rt(near_pi))};
  // The series branch is the same arithmetic (bit for bit); the closed forms call sin/cos,
  // which are correctly rounded in constant evaluation and within 1 ulp at run time.
  CHECK(c[2] == r[2]);
  CHECK(c[3] == r[3]);
  for (int k : {0, 1, 4, 5})
    CHECK(hamilton::detail::max_abs_entry(c[k] - r[k]) <= 4 * test::eps<T>);
}

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEMPLATE_TEST_CASE("B79: Jacobians of a tau whose squared length overflows are NaN, finite below",
                   "[bad_input][B79]", float, double) {
  using T = TestType;
  const T big = bad_input::runtime(std::sqrt(std::numeric_limits<T>::max()) * T(2));
  const Vector3<T> huge{big, 0, 0};
  for (const Matrix3<T>& m :
       {so3::right_jacobian(huge), so3::left_jacobian(huge), so3::right_jacobian_inverse(huge),
        so3::left_jacobian_inverse(huge)}) {
    for (std::size_t i = 0; i < 9; ++i) CHECK(std::isnan(m.data()[i]));
  }
  // Below sqrt(max): finite, and Jr tau = tau still (b |tau|^2 = 1 - sin t / t).
  const T ok = bad_input::runtime(std::sqrt(std::numeric_limits<T>::max()) / T(4));
  const Vector3<T> large{0, ok, 0};
  const Matrix3<T> j = so3::right_jacobian(large);
  for (std::size_t i = 0; i < 9; ++i) CHECK(std::isfinite(j.data()[i]));
  CHECK(std::abs(j(1, 1) - 1) <= 2 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B80: the inverse Jacobians at |tau| = 2 pi are huge, not a division by zero",
                   "[bad_input][B80]", float, double) {
  using T = TestType;
  const Vector3<T> tau{0, 0, bad_input::runtime(2 * hamilton::math::pi<T>)};
  for (const Matrix3<T>& m : {so3::right_jacobian_inverse(tau), so3::left_jacobian_inverse(tau)}) {
    T largest = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      CHECK(std::isfinite(m.data()[i]));
      largest = std::max(largest, std::abs(m.data()[i]));
    }
    CHECK(largest >= T(0.1) / test::eps<T>);  // 1 / sin(pi rounded) ~ 1 / eps
  }
  const Matrix3<T> j = so3::right_jacobian(tau);
  for (std::size_t i = 0; i < 9; ++i) CHECK(std::isfinite(j.data()[i]));
  CHECK(std::abs(j(0, 0)) <= 4 * test::eps<T>);  // sin(2 pi) / 2 pi: Jr is singular there
}

// The typed property suite of every group (tests/lie_group_properties.hpp).
HAMILTON_LIE_GROUP_PROPERTIES(so3, hamilton::Vector3, 0, 3)
