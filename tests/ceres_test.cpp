// hamilton with Ceres Solver (built when Ceres is found; CI installs libceres-dev for this
// test only): hamilton's functions instantiated with ceres::Jet, their derivatives against
// the closed-form Jacobians of so3.hpp and kinematics.hpp, and hamilton/ceres.hpp's
// manifold against Ceres' EigenQuaternionManifold (up to the tangent convention), against
// central differences, and against ceres::AutoDiffManifold through the same functions.
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include <ceres/autodiff_manifold.h>
#include <ceres/ceres.h>
#include <ceres/jet.h>
#include <ceres/manifold.h>
#include <ceres/rotation.h>

#include <hamilton/ceres.hpp>
#include <hamilton/hamilton.hpp>

#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
namespace so3 = hamilton::so3;

namespace {
using J3 = ceres::Jet<double, 3>;
using J1 = ceres::Jet<double, 1>;

UnitQuaternion<double> random_rotation(std::mt19937_64& g) {
  return test::random_unit_quaternion<UnitQuaternion<double>>(g);
}

// Rotation vectors over the series region, generic angles and near pi.
std::vector<Vector3<double>> sample(std::mt19937_64& g) {
  std::vector<Vector3<double>> out;
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 60; ++i) {
    const double theta = i % 3 == 0   ? std::pow(10.0, -9 + 8.4 * u(g))
                         : i % 3 == 1 ? 0.25 + 2.8 * u(g)
                                      : 3.14159265358979323846 - 1e-8 * u(g);
    out.push_back(test::random_unit_vector<Vector3<double>>(g) * theta);
  }
  out.push_back({0, 0, 0});
  return out;
}

Vector3<J3> vars(const Vector3<double>& x) { return {J3(x[0], 0), J3(x[1], 1), J3(x[2], 2)}; }
template <class J>
Vector3<J> consts(const Vector3<double>& x) {
  return {J(x[0]), J(x[1]), J(x[2])};
}
template <class J>
UnitQuaternion<J> consts(const UnitQuaternion<double>& q) {
  return UnitQuaternion<J>::unchecked(Quaternion<J>{J(q.w()), J(q.x()), J(q.y()), J(q.z())});
}
// The 3x3 Jacobian of a Jet vector.
Matrix3<double> jac(const Vector3<J3>& y) {
  Matrix3<double> m;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) m(r, c) = y[r].v[Eigen::Index(c)];
  }
  return m;
}
double max_diff(const Matrix3<double>& a, const Matrix3<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < 9; ++i) d = std::max(d, std::abs(a.data()[i] - b.data()[i]));
  return d;
}
}  // namespace

TEST_CASE("Jets through so3::exp and log give the closed-form Jacobians", "[ceres][jet]") {
  auto g = test::rng(1441);
  for (const Vector3<double>& tau : sample(g)) {
    const Vector3<J3> d = vars({0, 0, 0});
    // d Log(Exp(tau)^-1 Exp(tau + d)) / dd = Jr(tau).
    const Vector3<J3> y1 = so3::minus(so3::exp(consts<J3>(tau) + d), consts<J3>(so3::exp(tau)));
    CHECK(max_diff(jac(y1), so3::right_jacobian(tau)) <= 1e-13);
    // d Log(q Exp(d)) / dd = Jr^-1(Log q), near pi too.
    const UnitQuaternion<double> q = so3::exp(tau);
    const Vector3<J3> y2 = so3::log(consts<J3>(q) * so3::exp(d));
    CHECK(max_diff(jac(y2), so3::right_jacobian_inverse(so3::log(q))) <= 1e-13);
  }
}

TEST_CASE("Jets through from_matrix: the derivative of from_matrix(R(Exp tau)) is Jr",
          "[ceres][jet]") {
  auto g = test::rng(1442);
  for (const Vector3<double>& tau : sample(g)) {
    const Vector3<J3> d = vars({0, 0, 0});
    const UnitQuaternion<J3> q =
        UnitQuaternion<J3>::from_matrix(so3::exp(consts<J3>(tau) + d).to_matrix());
    const Vector3<J3> y = so3::minus(q, consts<J3>(so3::exp(tau)));
    CHECK(max_diff(jac(y), so3::right_jacobian(tau)) <= 1e-12);
  }
}

TEST_CASE("Jets through slerp: d slerp(a, b, t) / dt = slerp(a, b, t) (0, Log(a^-1 b)) / 2",
          "[ceres][jet]") {
  auto g = test::rng(1443);
  for (int i = 0; i < 100; ++i) {
    const UnitQuaternion<double> a = random_rotation(g), b = random_rotation(g);
    const double t0 = (i + 0.5) / 100.0;
    const UnitQuaternion<J1> s = hamilton::slerp(consts<J1>(a), consts<J1>(b), J1(t0, 0));
    const UnitQuaternion<double> s0 = hamilton::slerp(a, b, t0);
    // slerp takes the shorter arc: the rate is Log of a^-1 b with the sign that makes w >= 0.
    const Quaternion<double> expected = hamilton::derivative_body(s0, so3::minus(b, a));
    for (int k = 0; k < 4; ++k) {
      CHECK(std::abs(s.data()[k].v[0] - expected.data()[k]) <= 1e-13);
      CHECK(std::abs(s.data()[k].a - s0.data()[k]) <= 4 * test::eps<double>);
    }
  }
}

namespace {
// Ceres' manifold applied to (x, y, z, w) storage.
std::array<double, 4> storage(const UnitQuaternion<double>& q) {
  std::array<double, 4> s{};
  q.to_storage(s);
  return s;
}
UnitQuaternion<double> from_storage(const double* s) {
  return UnitQuaternion<double>::from_storage(s);
}
}  // namespace

TEST_CASE(
    "UnitQuaternionManifold agrees with Ceres' EigenQuaternionManifold up to the tangent "
    "convention",
    "[ceres][manifold]") {
  auto g = test::rng(1444);
  const hamilton::UnitQuaternionManifold ours;
  const ceres::EigenQuaternionManifold theirs;
  REQUIRE(ours.AmbientSize() == 4);
  REQUIRE(ours.TangentSize() == 3);
  for (int i = 0; i < 200; ++i) {
    const UnitQuaternion<double> q = random_rotation(g);
    const auto x = storage(q);
    const Vector3<double> dc = test::random_unit_vector<Vector3<double>>(g) *
                               (0.01 + 1.5 * i / 200.0);  // Ceres' half angle
    // Ceres: Exp(2 dc) q. Ours: q Exp(dh) with dh = 2 R(q)^T dc.
    const Vector3<double> dh = q.to_matrix().transpose() * (dc * 2.0);
    double pc[4], ph[4];
    REQUIRE(theirs.Plus(x.data(), dc.data(), pc));
    REQUIRE(ours.Plus(x.data(), dh.data(), ph));
    CHECK(test::rotation_diff(from_storage(pc), from_storage(ph)) <= 8 * test::eps<double>);
    // Minus, the same mapping back.
    const auto y = storage(random_rotation(g));
    double mc[3], mh[3];
    REQUIRE(theirs.Minus(y.data(), x.data(), mc));
    REQUIRE(ours.Minus(y.data(), x.data(), mh));
    const Vector3<double> mapped =
        q.to_matrix().transpose() * (Vector3<double>{mc[0], mc[1], mc[2]} * 2.0);
    const Vector3<double> ours_minus{mh[0], mh[1], mh[2]};
    // Ceres does not take the short way: for x^-1 y with w < 0 its angle is in (pi, 2 pi).
    // The same rotation; and the same vector where Ceres' is the short one.
    CHECK(ours_minus.norm() <= 3.14159265358979323846 * (1 + 4 * test::eps<double>));
    CHECK(test::rotation_diff(so3::exp(mapped), so3::exp(ours_minus)) <= 16 * test::eps<double>);
    if (mapped.norm() < 3.1) CHECK((mapped - ours_minus).norm() <= 32 * test::eps<double>);
    // Jacobians: ours = theirs * R(q) / 2 (d_c = R d_h / 2); and Minus * Plus = I.
    double jc[12], jh[12], mj[12];
    REQUIRE(theirs.PlusJacobian(x.data(), jc));
    REQUIRE(ours.PlusJacobian(x.data(), jh));
    REQUIRE(ours.MinusJacobian(x.data(), mj));
    const Matrix3<double> r = q.to_matrix();
    for (int a = 0; a < 4; ++a) {
      for (int c = 0; c < 3; ++c) {
        double m = 0;
        for (int k = 0; k < 3; ++k) m += jc[3 * a + k] * r(std::size_t(k), std::size_t(c)) / 2;
        CHECK(std::abs(m - jh[3 * a + c]) <= 4 * test::eps<double>);
      }
    }
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) {
        double m = 0;
        for (int k = 0; k < 4; ++k) m += mj[4 * a + k] * jh[3 * k + c];
        CHECK(std::abs(m - (a == c ? 1.0 : 0.0)) <= 4 * test::eps<double>);
      }
    }
  }
}

TEST_CASE("UnitQuaternionManifold's Jacobians against central differences and AutoDiffManifold",
          "[ceres][manifold]") {
  auto g = test::rng(1445);
  const hamilton::UnitQuaternionManifold ours;
  const ceres::AutoDiffManifold<hamilton::UnitQuaternionPlusMinus, 4, 3> autodiff;
  for (int i = 0; i < 100; ++i) {
    const auto x = storage(random_rotation(g));
    double jh[12], ja[12], mh[12], ma[12];
    REQUIRE(ours.PlusJacobian(x.data(), jh));
    REQUIRE(autodiff.PlusJacobian(x.data(), ja));
    REQUIRE(ours.MinusJacobian(x.data(), mh));
    REQUIRE(autodiff.MinusJacobian(x.data(), ma));
    for (int k = 0; k < 12; ++k) {
      CHECK(std::abs(jh[k] - ja[k]) <= 2 * test::eps<double>);
      CHECK(std::abs(mh[k] - ma[k]) <= 8 * test::eps<double>);
    }
    // Central differences of Plus in double (h = 1e-6: error ~1e-11).
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
      double dp[3] = {0, 0, 0}, dm[3] = {0, 0, 0}, pp[4], pm[4];
      dp[c] = h;
      dm[c] = -h;
      ours.Plus(x.data(), dp, pp);
      ours.Plus(x.data(), dm, pm);
      for (int a = 0; a < 4; ++a)
        CHECK(std::abs((pp[a] - pm[a]) / (2 * h) - jh[3 * a + c]) <= 1e-9);
    }
  }
}

// docs/ceres.md's warning, checked: ceres/rotation.h and ceres::QuaternionManifold read a
// quaternion w first, hamilton's storage (and Eigen's, and EigenQuaternionManifold's) is
// x, y, z, w.
TEST_CASE("ceres/rotation.h reads w first: hamilton's storage must be reordered for it",
          "[ceres][storage]") {
  // By hand: q, 90 degrees about z, is (w, x, y, z) = (c, 0, 0, c) with c = sqrt(1/2),
  // stored (0, 0, c, c). Ceres reads that storage as w = 0, (x, y, z) = (0, c, c): the half
  // turn about n = (0, c, c), R = 2 n n^T - I, which takes (1, 0, 0) to (-1, 0, 0), where q
  // takes it to (0, 1, 0).
  const double c = std::sqrt(0.5);
  const auto q = UnitQuaternion<double>::from_axis_angle({0, 0, 1}, 3.14159265358979323846 / 2);
  std::array<double, 4> xyzw{};
  q.to_storage(xyzw);
  const std::array<double, 4> wxyz{q.w(), q.x(), q.y(), q.z()};
  const double p[3] = {1, 0, 0};
  double got[3];
  ceres::QuaternionRotatePoint(xyzw.data(), p, got);
  CHECK((Vector3<double>::from_storage(got) - Vector3<double>{-1, 0, 0}).norm() <=
        4 * test::eps<double>);
  CHECK(((q * Vector3<double>::from_storage(p)) - Vector3<double>{0, 1, 0}).norm() <=
        4 * test::eps<double>);
  ceres::QuaternionRotatePoint(wxyz.data(), p, got);  // reordered: q's rotation
  CHECK((Vector3<double>::from_storage(got) - Vector3<double>{0, 1, 0}).norm() <=
        4 * test::eps<double>);
  double r[9];  // row-major
  ceres::QuaternionToRotation(xyzw.data(), r);
  const double half_turn[9] = {-1, 0, 0, 0, 0, 1, 0, 1, 0};
  for (int k = 0; k < 9; ++k) CHECK(std::abs(r[k] - half_turn[k]) <= 4 * test::eps<double>);
  // AngleAxisToQuaternion writes w first: (c, 0, 0, c) for 90 degrees about z.
  const double aa[3] = {0, 0, 3.14159265358979323846 / 2};
  double out[4];
  ceres::AngleAxisToQuaternion(aa, out);
  CHECK(std::abs(out[0] - c) <= 2 * test::eps<double>);
  CHECK((out[1] == 0 && out[2] == 0));
  CHECK(std::abs(out[3] - c) <= 2 * test::eps<double>);

  // Random rotations and points: reordered, Ceres' functions agree with hamilton's; as
  // stored, they act as the quaternion whose w is hamilton's x (from_wxyz of the storage).
  auto g = test::rng(1446);
  for (int i = 0; i < 200; ++i) {
    const UnitQuaternion<double> u = random_rotation(g);
    const Vector3<double> v = test::random_unit_vector<Vector3<double>>(g);
    std::array<double, 4> s{};
    u.to_storage(s);
    const std::array<double, 4> w_first{u.w(), u.x(), u.y(), u.z()};
    ceres::QuaternionRotatePoint(w_first.data(), v.data(), got);
    CHECK((Vector3<double>::from_storage(got) - u * v).norm() <= 8 * test::eps<double>);
    ceres::UnitQuaternionRotatePoint(w_first.data(), v.data(), got);
    CHECK((Vector3<double>::from_storage(got) - u * v).norm() <= 8 * test::eps<double>);
    ceres::QuaternionRotatePoint(s.data(), v.data(), got);
    const auto misread = UnitQuaternion<double>::from_wxyz(s[0], s[1], s[2], s[3]);
    CHECK((Vector3<double>::from_storage(got) - misread * v).norm() <= 8 * test::eps<double>);
    ceres::QuaternionToRotation(w_first.data(), r);
    const Matrix3<double> m = u.to_matrix();
    for (std::size_t k = 0; k < 9; ++k) {
      CHECK(std::abs(r[k] - m(k / 3, k % 3)) <= 4 * test::eps<double>);
    }
    const Vector3<double> rv = hamilton::to_rotation_vector(u);
    ceres::AngleAxisToQuaternion(rv.data(), out);
    CHECK(test::rotation_diff(UnitQuaternion<double>::from_wxyz(out[0], out[1], out[2], out[3]),
                              u) <= 8 * test::eps<double>);
    double back[3];
    ceres::QuaternionToAngleAxis(w_first.data(), back);
    CHECK((Vector3<double>::from_storage(back) - rv).norm() <= 32 * test::eps<double>);
    const UnitQuaternion<double> u2 = random_rotation(g);
    const std::array<double, 4> w_first2{u2.w(), u2.x(), u2.y(), u2.z()};
    ceres::QuaternionProduct(w_first.data(), w_first2.data(), out);
    const UnitQuaternion<double> product = u * u2;
    CHECK((std::abs(out[0] - product.w()) <= 4 * test::eps<double> &&
           std::abs(out[1] - product.x()) <= 4 * test::eps<double> &&
           std::abs(out[2] - product.y()) <= 4 * test::eps<double> &&
           std::abs(out[3] - product.z()) <= 4 * test::eps<double>));
  }
}

TEST_CASE("ceres::QuaternionManifold is w first; EigenQuaternionManifold and hamilton's are not",
          "[ceres][storage][manifold]") {
  // By hand: the identity, stored (0, 0, 0, 1), is k to QuaternionManifold. Its Plus with
  // delta = (0.1, 0, 0) is (cos 0.1 + sin 0.1 i) k = cos 0.1 k - sin 0.1 j, written w first
  // as (0, 0, -sin 0.1, cos 0.1): read back as x, y, z, w, a turn of -0.2 rad about z. Ceres'
  // EigenQuaternionManifold gives Exp(2 delta) = a turn of 0.2 rad about x, and hamilton's
  // manifold q Exp(delta) = 0.1 rad about x.
  std::array<double, 4> x{};
  UnitQuaternion<double>::identity().to_storage(x);
  const double delta[3] = {0.1, 0, 0};
  double y[4];
  REQUIRE(ceres::QuaternionManifold{}.Plus(x.data(), delta, y));
  const auto about = [](double ax, double ay, double az, double angle) {
    return UnitQuaternion<double>::from_axis_angle({ax, ay, az}, angle);
  };
  CHECK(test::rotation_diff(from_storage(y), about(0, 0, 1, -0.2)) <= 4 * test::eps<double>);
  REQUIRE(ceres::EigenQuaternionManifold{}.Plus(x.data(), delta, y));
  CHECK(test::rotation_diff(from_storage(y), about(1, 0, 0, 0.2)) <= 4 * test::eps<double>);
  REQUIRE(hamilton::UnitQuaternionManifold{}.Plus(x.data(), delta, y));
  CHECK(test::rotation_diff(from_storage(y), about(1, 0, 0, 0.1)) <= 4 * test::eps<double>);
  // Reordered to w first, QuaternionManifold's Plus is EigenQuaternionManifold's.
  auto g = test::rng(1447);
  for (int i = 0; i < 100; ++i) {
    const UnitQuaternion<double> q = random_rotation(g);
    const Vector3<double> d = test::random_unit_vector<Vector3<double>>(g) * 0.3;
    const std::array<double, 4> wxyz{q.w(), q.x(), q.y(), q.z()};
    double pw[4], pe[4];
    REQUIRE(ceres::QuaternionManifold{}.Plus(wxyz.data(), d.data(), pw));
    REQUIRE(ceres::EigenQuaternionManifold{}.Plus(storage(q).data(), d.data(), pe));
    CHECK(test::rotation_diff(UnitQuaternion<double>::from_wxyz(pw[0], pw[1], pw[2], pw[3]),
                              from_storage(pe)) <= 8 * test::eps<double>);
  }
}

namespace {
// b = R a: the residual with R read from hamilton's storage (right), and the same with
// ceres::QuaternionRotatePoint on that storage (the trap: Ceres reads it w first).
struct Correspondence {
  Vector3<double> a, b;
  template <class T>
  bool operator()(const T* q, T* r) const {
    const Vector3<T> at{T(a.x()), T(a.y()), T(a.z())};
    const Vector3<T> rotated = UnitQuaternion<T>::from_storage(q) * at;
    for (std::size_t k = 0; k < 3; ++k) r[k] = rotated[k] - T(b[k]);
    return true;
  }
};
struct CorrespondenceWFirst {
  Vector3<double> a, b;
  template <class T>
  bool operator()(const T* q, T* r) const {
    const T at[3] = {T(a.x()), T(a.y()), T(a.z())};
    T rotated[3];
    ceres::QuaternionRotatePoint(q, at, rotated);
    for (std::size_t k = 0; k < 3; ++k) r[k] = rotated[k] - T(b[k]);
    return true;
  }
};
template <class Cost>
std::pair<std::array<double, 4>, double> solve_correspondences(
    const UnitQuaternion<double>& truth) {
  auto g = test::rng(1448);
  std::array<double, 4> q{};
  UnitQuaternion<double>::identity().to_storage(q);
  ceres::Problem problem;
  for (int i = 0; i < 20; ++i) {
    const Vector3<double> a = test::random_unit_vector<Vector3<double>>(g);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Cost, 3, 4>(new Cost{a, truth * a}),
                             nullptr, q.data());
  }
  problem.SetManifold(q.data(), new hamilton::UnitQuaternionManifold);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {q, summary.final_cost};
}
}  // namespace

TEST_CASE("QuaternionRotatePoint on hamilton's storage fits the data with the wrong rotation",
          "[ceres][storage]") {
  // Exact correspondences b = R a: both costs reach zero, but only the one that reads the
  // block with from_storage leaves R in it as hamilton (and Eigen) read it.
  const auto truth = UnitQuaternion<double>::from_axis_angle({1, -2, 0.5}, 2.5);
  const auto [right, right_cost] = solve_correspondences<Correspondence>(truth);
  const auto [wrong, wrong_cost] = solve_correspondences<CorrespondenceWFirst>(truth);
  CHECK(right_cost <= 1e-20);
  CHECK(wrong_cost <= 1e-20);
  CHECK(so3::minus(UnitQuaternion<double>::from_storage(right), truth).norm() <= 1e-9);
  // The wrong block holds R w first: read x, y, z, w it is another rotation, 2.49 rad away.
  const auto misread = UnitQuaternion<double>::from_storage(wrong);
  CHECK(so3::minus(misread, truth).norm() >= 2.4);
  CHECK(so3::minus(UnitQuaternion<double>::from_wxyz(wrong[0], wrong[1], wrong[2], wrong[3]), truth)
            .norm() <= 1e-9);
}

// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

TEST_CASE("B87: the manifold at a non-unit or NaN quaternion", "[bad_input][B87]") {
  const hamilton::UnitQuaternionManifold m;
  // x = 2 (0, 0, 0, 1) (twice the identity, not unit): Plus scales as the product does.
  const double x[4] = {0, 0, 0, 2};
  const double d[3] = {0, 0, 0.5};
  double out[4];
  REQUIRE(m.Plus(x, d, out));
  CHECK(std::abs(out[2] - 2 * std::sin(0.25)) <= 4 * test::eps<double>);
  CHECK(std::abs(out[3] - 2 * std::cos(0.25)) <= 4 * test::eps<double>);
  // Minus of x and itself is zero; the Jacobians are those of the formula at x (twice the
  // unit ones).
  double mm[3];
  REQUIRE(m.Minus(x, x, mm));
  CHECK((mm[0] == 0 && mm[1] == 0 && mm[2] == 0));
  double j[12];
  REQUIRE(m.PlusJacobian(x, j));
  CHECK(j[0] == 1.0);  // w / 2 with w = 2
  // NaN in x or delta: every output NaN.
  const double n = std::numeric_limits<double>::quiet_NaN();
  const double xn[4] = {0, n, 0, 1};
  REQUIRE(m.Plus(xn, d, out));
  for (double v : out) CHECK(std::isnan(v));
  const double dn[3] = {n, 0, 0};
  const double one[4] = {0, 0, 0, 1};
  REQUIRE(m.Plus(one, dn, out));
  for (double v : out) CHECK(std::isnan(v));
}
