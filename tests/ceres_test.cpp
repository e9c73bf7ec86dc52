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

// ---------------------------------------------------------------------------------------
// LieGroupManifold<G> for every group (hamilton/ceres.hpp): the analytic Jacobians against
// ceres::AutoDiffManifold of the same functor and against central differences, Ceres'
// invariants, and a small solve per group against a closed-form optimum (Eigen's SVD).

namespace {
namespace so2 = hamilton::so2;
namespace se2 = hamilton::se2;
namespace se3 = hamilton::se3;
namespace sim3 = hamilton::sim3;
namespace se23 = hamilton::se23;

// The group's random element (each namespace's random: Haar rotation, standard normal
// translations, log-normal scale).
template <class G>
struct Random;
template <>
struct Random<so2::Group> {
  template <class U>
  static auto draw(U& g) {
    return so2::random<double>(g);
  }
};
template <>
struct Random<so3::Group> {
  template <class U>
  static auto draw(U& g) {
    return so3::random<double>(g);
  }
};
template <>
struct Random<se2::Group> {
  template <class U>
  static auto draw(U& g) {
    return se2::random<double>(g);
  }
};
template <>
struct Random<se3::Group> {
  template <class U>
  static auto draw(U& g) {
    return se3::random<double>(g);
  }
};
template <>
struct Random<sim3::Group> {
  template <class U>
  static auto draw(U& g) {
    return sim3::random<double>(g);
  }
};
template <>
struct Random<se23::Group> {
  template <class U>
  static auto draw(U& g) {
    return se23::random<double>(g);
  }
};

template <class G>
using ManifoldOf = hamilton::LieGroupManifold<G>;
template <class G>
constexpr int ambient = ManifoldOf<G>::ambient_size;
template <class G>
constexpr int tangent = ManifoldOf<G>::tangent_size;
template <class G>
using AutoDiffOf = ceres::AutoDiffManifold<hamilton::LieGroupPlusMinus<G>, ambient<G>, tangent<G>>;

template <class G>
std::vector<double> stored(const typename G::template Element<double>& x) {
  std::vector<double> s(std::size_t(ambient<G>));
  x.to_storage(s.data());
  return s;
}
// A tangent with N(0, sd) components.
template <class G, class U>
std::vector<double> random_tangent(U& g, double sd) {
  std::normal_distribution<double> n(0, sd);
  std::vector<double> d(std::size_t(tangent<G>));
  for (double& v : d) v = n(g);
  return d;
}
template <class G>
double norm_of(const std::vector<double>& d) {
  double s = 0;
  for (double v : d) s += v * v;
  return std::sqrt(s);
}
}  // namespace

#define HAMILTON_CERES_GROUPS \
  so2::Group, so3::Group, se2::Group, se3::Group, sim3::Group, se23::Group

TEMPLATE_TEST_CASE("LieGroupManifold: sizes and the aliases", "[ceres][manifold][lie]",
                   HAMILTON_CERES_GROUPS) {
  using G = TestType;
  const ManifoldOf<G> m;
  CHECK(m.TangentSize() == int(G::dof));
  CHECK(m.AmbientSize() == int(G::template Element<double>::storage_size));
  static_assert(std::is_same_v<hamilton::Rotation2DManifold, ManifoldOf<so2::Group>>);
  static_assert(std::is_same_v<hamilton::UnitQuaternionManifold, ManifoldOf<so3::Group>>);
  static_assert(std::is_same_v<hamilton::Transform2DManifold, ManifoldOf<se2::Group>>);
  static_assert(std::is_same_v<hamilton::TransformManifold, ManifoldOf<se3::Group>>);
  static_assert(std::is_same_v<hamilton::SimilarityManifold, ManifoldOf<sim3::Group>>);
  static_assert(std::is_same_v<hamilton::ExtendedPoseManifold, ManifoldOf<se23::Group>>);
  static_assert(ambient<so2::Group> == 2 && ambient<so3::Group> == 4 && ambient<se2::Group> == 4 &&
                ambient<se3::Group> == 7 && ambient<sim3::Group> == 8 &&
                ambient<se23::Group> == 10);
}

TEMPLATE_TEST_CASE(
    "Element storage: from_storage reads what to_storage writes, in the documented order",
    "[ceres][storage][lie]", HAMILTON_CERES_GROUPS) {
  using G = TestType;
  using E = typename G::template Element<double>;
  auto g = test::rng(1450);
  for (int i = 0; i < 50; ++i) {
    const E x = Random<G>::draw(g);
    const auto s = stored<G>(x);
    CHECK(E::from_storage(s.data()) == x);
  }
  // The layouts by hand.
  const auto q = UnitQuaternion<double>::from_axis_angle({0, 0, 1}, 1.0);
  const double c = std::cos(0.5), sn = std::sin(0.5);
  const Vector3<double> t{1, 2, 3}, v{4, 5, 6};
  if constexpr (std::is_same_v<G, so2::Group>) {
    const auto s = stored<G>(hamilton::Rotation2D<double>::from_angle(1.0));
    CHECK((s[0] == std::cos(1.0) && s[1] == std::sin(1.0)));
  } else if constexpr (std::is_same_v<G, se2::Group>) {
    const auto s = stored<G>({hamilton::Rotation2D<double>::from_angle(1.0), {7, 8}});
    CHECK((s[0] == std::cos(1.0) && s[1] == std::sin(1.0) && s[2] == 7 && s[3] == 8));
  } else if constexpr (std::is_same_v<G, se3::Group>) {
    const auto s = stored<G>({q, t});
    CHECK((s[0] == 0 && s[1] == 0 && std::abs(s[2] - sn) <= test::eps<double> &&
           std::abs(s[3] - c) <= test::eps<double> && s[4] == 1 && s[5] == 2 && s[6] == 3));
  } else if constexpr (std::is_same_v<G, sim3::Group>) {
    const auto s = stored<G>({q, t, 9.0});
    CHECK((s[0] == 0 && s[1] == 0 && std::abs(s[2] - sn) <= test::eps<double> &&
           std::abs(s[3] - c) <= test::eps<double> && s[4] == 1 && s[5] == 2 && s[6] == 3 &&
           s[7] == 9));
  } else if constexpr (std::is_same_v<G, se23::Group>) {
    const auto s = stored<G>({q, v, t});  // rotation, velocity (4, 5, 6), position (1, 2, 3)
    CHECK((s[0] == 1 && s[1] == 2 && s[2] == 3 && s[3] == 0 && s[4] == 0 &&
           std::abs(s[5] - sn) <= test::eps<double> && std::abs(s[6] - c) <= test::eps<double> &&
           s[7] == 4 && s[8] == 5 && s[9] == 6));
  }
}

TEMPLATE_TEST_CASE("LieGroupManifold's analytic Jacobians against ceres::AutoDiffManifold",
                   "[ceres][manifold][lie]", HAMILTON_CERES_GROUPS) {
  using G = TestType;
  constexpr int A = ambient<G>, N = tangent<G>;
  const ManifoldOf<G> ours;
  const AutoDiffOf<G> autodiff;
  auto g = test::rng(1451);
  double worst_plus = 0, worst_minus = 0;
  for (int i = 0; i < 200; ++i) {
    const auto x = stored<G>(Random<G>::draw(g));
    std::array<double, A * N> jh{}, ja{}, mh{}, ma{};
    REQUIRE(ours.PlusJacobian(x.data(), jh.data()));
    REQUIRE(autodiff.PlusJacobian(x.data(), ja.data()));
    REQUIRE(ours.MinusJacobian(x.data(), mh.data()));
    REQUIRE(autodiff.MinusJacobian(x.data(), ma.data()));
    // Relative to the entry's size (Sim(3)'s s R block is s times a rotation's).
    for (std::size_t k = 0; k < jh.size(); ++k) {
      worst_plus = std::max(worst_plus, std::abs(jh[k] - ja[k]) / std::max(1.0, std::abs(ja[k])));
      worst_minus = std::max(worst_minus, std::abs(mh[k] - ma[k]) / std::max(1.0, std::abs(ma[k])));
    }
    // Plus and Minus themselves: the same functor, the same values.
    const auto d = random_tangent<G>(g, 0.3);
    std::array<double, A> p1{}, p2{};
    REQUIRE(ours.Plus(x.data(), d.data(), p1.data()));
    REQUIRE(autodiff.Plus(x.data(), d.data(), p2.data()));
    CHECK(p1 == p2);
  }
  // Measured (seed 20261213): Plus 0 (the same products), Minus at most 2.7 eps (the Jet
  // arithmetic of Log rounds differently); bound 4 eps.
  CHECK(worst_plus <= 4 * test::eps<double>);
  CHECK(worst_minus <= 4 * test::eps<double>);
}

TEMPLATE_TEST_CASE("LieGroupManifold: Ceres' invariants and the Jacobians by central differences",
                   "[ceres][manifold][lie]", HAMILTON_CERES_GROUPS) {
  using G = TestType;
  constexpr int A = ambient<G>, N = tangent<G>;
  const ManifoldOf<G> m;
  auto g = test::rng(1452);
  double worst_round_trip = 0, worst_self = 0, worst_plus_cd = 0, worst_minus_cd = 0,
         worst_identity = 0, worst_back = 0;
  for (int i = 0; i < 200; ++i) {
    const auto x = stored<G>(Random<G>::draw(g));
    const double scale = std::max(1.0, norm_of<G>(x));  // the translations' size
    // Plus(x, 0) = x, exactly (Exp(0) is the identity bit for bit; x times it is exact).
    const std::vector<double> zero(std::size_t(N), 0.0);
    std::array<double, A> y{};
    REQUIRE(m.Plus(x.data(), zero.data(), y.data()));
    for (int k = 0; k < A; ++k) CHECK(y[std::size_t(k)] == x[std::size_t(k)]);
    // Minus(x, x) = 0 to rounding.
    std::array<double, N> mm{};
    REQUIRE(m.Minus(x.data(), x.data(), mm.data()));
    for (double v : mm) worst_self = std::max(worst_self, std::abs(v) / scale);
    // Minus(Plus(x, d), x) = d; Plus(x, Minus(y, x)) = y.
    const auto d = random_tangent<G>(g, 0.3);
    REQUIRE(m.Plus(x.data(), d.data(), y.data()));
    REQUIRE(m.Minus(y.data(), x.data(), mm.data()));
    for (int k = 0; k < N; ++k) {
      worst_round_trip =
          std::max(worst_round_trip, std::abs(mm[std::size_t(k)] - d[std::size_t(k)]) / scale);
    }
    std::array<double, A> back{};
    REQUIRE(m.Plus(x.data(), mm.data(), back.data()));
    for (int k = 0; k < A; ++k) {
      worst_back = std::max(worst_back, std::abs(back[std::size_t(k)] - y[std::size_t(k)]) / scale);
    }
    // The Jacobians by central differences (h = 1e-5: truncation ~1e-10, rounding ~1e-11),
    // PlusJacobian along the tangent, MinusJacobian along the storage.
    std::array<double, A * N> jp{}, jm{};
    REQUIRE(m.PlusJacobian(x.data(), jp.data()));
    REQUIRE(m.MinusJacobian(x.data(), jm.data()));
    const double h = 1e-5;
    for (int c = 0; c < N; ++c) {
      std::vector<double> dp(std::size_t(N), 0.0), dm(std::size_t(N), 0.0);
      dp[std::size_t(c)] = h;
      dm[std::size_t(c)] = -h;
      std::array<double, A> pp{}, pm{};
      m.Plus(x.data(), dp.data(), pp.data());
      m.Plus(x.data(), dm.data(), pm.data());
      for (int a = 0; a < A; ++a) {
        const double cd = (pp[std::size_t(a)] - pm[std::size_t(a)]) / (2 * h);
        worst_plus_cd = std::max(worst_plus_cd, std::abs(cd - jp[std::size_t(a * N + c)]) / scale);
      }
    }
    // Sim(3)'s Minus has log(s_y / s) in it: its third derivative is 2 / s^3, so the step
    // shrinks with a small scale.
    const double hm = std::is_same_v<G, sim3::Group> ? h * std::min(1.0, x[7]) : h;
    for (int c = 0; c < A; ++c) {
      std::vector<double> yp = x, ym = x;
      yp[std::size_t(c)] += hm;
      ym[std::size_t(c)] -= hm;
      std::array<double, N> mp{}, mn{};
      m.Minus(yp.data(), x.data(), mp.data());
      m.Minus(ym.data(), x.data(), mn.data());
      for (int a = 0; a < N; ++a) {
        const double cd = (mp[std::size_t(a)] - mn[std::size_t(a)]) / (2 * hm);
        worst_minus_cd = std::max(worst_minus_cd, std::abs(cd - jm[std::size_t(a * A + c)]));
      }
    }
    // MinusJacobian * PlusJacobian = I.
    for (int r = 0; r < N; ++r) {
      for (int c = 0; c < N; ++c) {
        double s = 0;
        for (int k = 0; k < A; ++k) s += jm[std::size_t(r * A + k)] * jp[std::size_t(k * N + c)];
        worst_identity = std::max(worst_identity, std::abs(s - (r == c ? 1.0 : 0.0)));
      }
    }
  }
  INFO("round trip " << worst_round_trip << ", self " << worst_self << ", back " << worst_back
                     << ", plus cd " << worst_plus_cd << ", minus cd " << worst_minus_cd
                     << ", M P - I " << worst_identity);
  // Measured (seed 20261213, relative to max(1, |x|)): self <= 0.5 eps, round trip and back
  // <= 7.5 eps, M P - I <= 2 eps; central differences <= 1.9e-11 (Plus), 6.6e-11 (Minus;
  // Sim(3) 3.9e-9, its log(s) term). Bounds 2-4 times those.
  CHECK(worst_self <= 2 * test::eps<double>);
  CHECK(worst_round_trip <= 16 * test::eps<double>);
  CHECK(worst_back <= 16 * test::eps<double>);
  CHECK(worst_plus_cd <= 1e-10);
  CHECK(worst_minus_cd <= (std::is_same_v<G, sim3::Group> ? 1e-8 : 2e-10));
  CHECK(worst_identity <= 8 * test::eps<double>);
}

namespace {
// The point dimension each group acts on.
template <class G>
constexpr int point_dim = std::is_same_v<G, so2::Group> || std::is_same_v<G, se2::Group> ? 2 : 3;

// b = x a: the residual x * a - b, x read from the block by from_storage.
template <class G>
struct PointFit {
  Eigen::Vector3d a, b;
  template <class T>
  bool operator()(const T* x, T* r) const {
    const auto e = G::template Element<T>::from_storage(x);
    if constexpr (point_dim<G> == 2) {
      const hamilton::Vector2<T> p = e * hamilton::Vector2<T>{T(a[0]), T(a[1])};
      r[0] = p[0] - T(b[0]);
      r[1] = p[1] - T(b[1]);
    } else {
      const Vector3<T> p = e * Vector3<T>{T(a[0]), T(a[1]), T(a[2])};
      for (std::size_t k = 0; k < 3; ++k) r[k] = p[k] - T(b[Eigen::Index(k)]);
    }
    return true;
  }
};
// SE_2(3)'s velocity: d = R c + v (the velocity of a point c of a body moving with velocity
// v, without rotation rate), residual R c + v - d.
struct VelocityFit {
  Eigen::Vector3d c, d;
  template <class T>
  bool operator()(const T* x, T* r) const {
    const auto e = hamilton::ExtendedPose<T>::from_storage(x);
    const Vector3<T> w = e.rotation() * Vector3<T>{T(c[0]), T(c[1]), T(c[2])} + e.velocity();
    for (std::size_t k = 0; k < 3; ++k) r[k] = w[k] - T(d[Eigen::Index(k)]);
    return true;
  }
};

// The rotation R minimising sum |R a_i - b_i|^2 over the columns of a and b (Kabsch, by
// Eigen's SVD): H = a b^T = U S V^T, R = V diag(1, ..., det(V U^T)) U^T.
template <int D>
Eigen::Matrix<double, D, D> kabsch(const Eigen::Matrix<double, D, Eigen::Dynamic>& a,
                                   const Eigen::Matrix<double, D, Eigen::Dynamic>& b) {
  const Eigen::Matrix<double, D, D> h = a * b.transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, D, D>> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, D, D> s = Eigen::Matrix<double, D, D>::Identity();
  s(D - 1, D - 1) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixV() * s * svd.matrixU().transpose();
}
template <int D>
Eigen::Matrix<double, D, Eigen::Dynamic> centred(
    const Eigen::Matrix<double, D, Eigen::Dynamic>& a) {
  return a.colwise() - a.rowwise().mean();
}
}  // namespace

TEMPLATE_TEST_CASE(
    "LieGroupManifold: fitting an element to noisy points reaches the closed-form optimum",
    "[ceres][manifold][lie][solve]", HAMILTON_CERES_GROUPS) {
  using G = TestType;
  using E = typename G::template Element<double>;
  constexpr int D = point_dim<G>, A = ambient<G>;
  constexpr int n = 30;
  auto g = test::rng(1453);
  std::normal_distribution<double> unit(0, 1), noise(0, 0.01);
  const E truth = Random<G>::draw(g);
  Eigen::Matrix<double, D, Eigen::Dynamic> a(D, n), b(D, n), c(D, n), d(D, n);
  ceres::Problem problem;
  // Started a random step from the truth (N(0, 0.5) components: about a radian and a unit of
  // translation away). From the identity, Sim(3) can slide to scale 0, where the gradient
  // vanishes (a stationary point of the cost, not a fault of the manifold).
  std::array<double, A> x{};
  {
    const ManifoldOf<G> m;
    const auto t0 = stored<G>(truth);
    const auto step = random_tangent<G>(g, 0.5);
    m.Plus(t0.data(), step.data(), x.data());
  }
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d ai = Eigen::Vector3d::Zero(), ci = Eigen::Vector3d::Zero();
    for (int k = 0; k < D; ++k) ai[k] = unit(g);
    Eigen::Vector3d bi = Eigen::Vector3d::Zero();
    if constexpr (D == 2) {
      const auto p = truth * hamilton::Vector2<double>{ai[0], ai[1]};
      bi.head<2>() = Eigen::Vector2d{p[0] + noise(g), p[1] + noise(g)};
    } else {
      const auto p = truth * Vector3<double>{ai[0], ai[1], ai[2]};
      bi = Eigen::Vector3d{p[0] + noise(g), p[1] + noise(g), p[2] + noise(g)};
    }
    a.col(i) = ai.head<D>();
    b.col(i) = bi.head<D>();
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PointFit<G>, D, A>(new PointFit<G>{ai, bi}), nullptr,
        x.data());
    if constexpr (std::is_same_v<G, se23::Group>) {
      for (int k = 0; k < 3; ++k) ci[k] = unit(g);
      const Vector3<double> w =
          truth.rotation() * Vector3<double>{ci[0], ci[1], ci[2]} + truth.velocity();
      const Eigen::Vector3d di{w[0] + noise(g), w[1] + noise(g), w[2] + noise(g)};
      c.col(i) = ci;
      d.col(i) = di;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<VelocityFit, 3, A>(new VelocityFit{ci, di}), nullptr,
          x.data());
    }
  }
  problem.SetManifold(x.data(), new ManifoldOf<G>);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-15;
  options.parameter_tolerance = 1e-15;
  options.max_num_iterations = 100;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  CHECK(summary.termination_type == ceres::CONVERGENCE);

  // The least-squares optimum in closed form (Eigen's SVD; Eigen::umeyama for the rigid and
  // similarity fits, Umeyama 1991, which minimises the same sum of squares).
  E expected;
  if constexpr (std::is_same_v<G, so2::Group>) {
    expected =
        hamilton::Rotation2D<double>::from_matrix(hamilton::Matrix2<double>(kabsch<2>(a, b)));
  } else if constexpr (std::is_same_v<G, so3::Group>) {
    expected = UnitQuaternion<double>::from_matrix(Matrix3<double>(kabsch<3>(a, b)));
  } else if constexpr (std::is_same_v<G, se2::Group>) {
    // Centred Kabsch (Eigen::umeyama of 2-vectors trips GCC 12's -Wstringop-overread).
    const Eigen::Matrix2d r = kabsch<2>(centred<2>(a), centred<2>(b));
    const Eigen::Vector2d t = b.rowwise().mean() - r * a.rowwise().mean();
    expected = E{hamilton::Rotation2D<double>::from_matrix(hamilton::Matrix2<double>(r)),
                 hamilton::Vector2<double>(t)};
  } else if constexpr (std::is_same_v<G, se3::Group>) {
    expected =
        E::from_matrix(hamilton::Matrix4<double>(Eigen::Matrix4d(Eigen::umeyama(a, b, false))));
  } else if constexpr (std::is_same_v<G, sim3::Group>) {
    expected = E::from_eigen(Eigen::Matrix4d(Eigen::umeyama(a, b, true)));
  } else {
    // One rotation for both sets (each centred on its own mean), then p and v.
    Eigen::Matrix<double, 3, Eigen::Dynamic> ac(3, 2 * n), bc(3, 2 * n);
    ac << centred<3>(a), centred<3>(c);
    bc << centred<3>(b), centred<3>(d);
    const Eigen::Matrix3d r = kabsch<3>(ac, bc);
    const Eigen::Vector3d p = b.rowwise().mean() - r * a.rowwise().mean();
    const Eigen::Vector3d v = d.rowwise().mean() - r * c.rowwise().mean();
    expected = E{UnitQuaternion<double>::from_matrix(Matrix3<double>(r)), Vector3<double>(v),
                 Vector3<double>(p)};
  }
  const auto solved = E::from_storage(x.data());
  const auto to_expected = G::template minus<double>(solved, expected);
  const auto to_truth = G::template minus<double>(solved, truth);
  double e2 = 0, t2 = 0;
  for (std::size_t k = 0; k < G::dof; ++k) {
    e2 += to_expected[k] * to_expected[k];
    t2 += to_truth[k] * to_truth[k];
  }
  INFO("iterations " << summary.iterations.size() << ", from the optimum " << std::sqrt(e2)
                     << ", from the truth " << std::sqrt(t2));
  CHECK(std::sqrt(e2) <= 1e-9);
  CHECK(std::sqrt(t2) <= 0.02);  // noise 0.01 over 30 points
  CHECK(std::sqrt(t2) > 0);
}

// Degenerate input of LieGroupManifold (rows B144-B150 of docs/degenerate-input.md; B87 is
// UnitQuaternionManifold's).
namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();
template <class M>
struct Outputs {
  std::vector<double> plus, minus, jp, jm;
};
// Plus(x, d), Minus(x, x) and both Jacobians at x.
template <class M>
Outputs<M> outputs(std::vector<double> x, std::vector<double> d) {
  const M m;
  Outputs<M> o{std::vector<double>(std::size_t(m.AmbientSize())),
               std::vector<double>(std::size_t(m.TangentSize())),
               std::vector<double>(std::size_t(m.AmbientSize() * m.TangentSize())),
               std::vector<double>(std::size_t(m.AmbientSize() * m.TangentSize()))};
  REQUIRE(m.Plus(x.data(), d.data(), o.plus.data()));
  REQUIRE(m.Minus(x.data(), x.data(), o.minus.data()));
  REQUIRE(m.PlusJacobian(x.data(), o.jp.data()));
  REQUIRE(m.MinusJacobian(x.data(), o.jm.data()));
  return o;
}
bool all_nan(const std::vector<double>& v, std::size_t from = 0, std::size_t to = 1000) {
  for (std::size_t k = from; k < std::min(to, v.size()); ++k) {
    if (!std::isnan(v[k])) return false;
  }
  return true;
}
bool all_finite(const std::vector<double>& v) {
  for (double e : v) {
    if (!std::isfinite(e)) return false;
  }
  return true;
}
// The same values as the Jacobians at the finite x0 (which differs from x only where the
// Jacobians do not read it).
template <class M>
bool same_jacobians(const Outputs<M>& o, std::vector<double> x0) {
  const auto r = outputs<M>(x0, std::vector<double>(std::size_t(M::tangent_size), 0.0));
  return o.jp == r.jp && o.jm == r.jm;
}
}  // namespace

TEST_CASE("B144: NaN in the stored rotation of every manifold", "[bad_input][B144][ceres]") {
  // Every Plus and Minus output NaN; the Jacobian entries built from the rotation NaN, the
  // structural zeros still 0.
  const auto so2o = outputs<hamilton::Rotation2DManifold>({nan_v, 0}, {0.1});
  CHECK(all_nan(so2o.plus));
  CHECK(all_nan(so2o.minus));
  CHECK((std::isnan(so2o.jp[1]) && so2o.jp[0] == 0));  // [-s; c]
  const auto se2o = outputs<hamilton::Transform2DManifold>({nan_v, 0, 1, 2}, {0.1, 0.2, 0.3});
  CHECK(all_nan(se2o.plus, 0, 2));
  CHECK(all_nan(se2o.minus));
  CHECK((std::isnan(se2o.jp[5]) && se2o.jp[0] == 0));
  const auto se3o = outputs<hamilton::TransformManifold>({0, nan_v, 0, 1, 1, 2, 3},
                                                         {0.1, 0.2, 0.3, 0.1, 0.1, 0.1});
  CHECK(all_nan(se3o.plus));
  CHECK(all_nan(se3o.minus));
  CHECK((std::isnan(se3o.jp[5]) && se3o.jp[0] == 0));  // P(q)'s -v_y (row 0, column 5)
  const auto sim3o = outputs<hamilton::SimilarityManifold>({0, nan_v, 0, 1, 1, 2, 3, 1},
                                                           {0.1, 0.2, 0.3, 0.1, 0.1, 0.1, 0.5});
  CHECK(all_nan(sim3o.plus, 0, 7));
  CHECK(sim3o.plus[7] == std::exp(0.5));  // the scale does not read the rotation
  CHECK(all_nan(sim3o.minus, 0, 6));
  CHECK(sim3o.minus[6] == 0);
  const auto se23o = outputs<hamilton::ExtendedPoseManifold>(
      {1, 2, 3, 0, nan_v, 0, 1, 4, 5, 6}, {0.1, 0.2, 0.3, 0.1, 0.1, 0.1, 0.5, 0, 0});
  CHECK(all_nan(se23o.plus));
  CHECK(all_nan(se23o.minus));
  CHECK((std::isnan(se23o.jp[0]) && se23o.jp[3] == 0));
}

TEST_CASE("B145: NaN in a stored translation, velocity or position", "[bad_input][B145][ceres]") {
  // Plus: that component of the result NaN, the rest as at a finite x; Minus(x, x): the
  // linear part that reads it NaN, the rotation part 0; the Jacobians do not read it.
  const auto se2o = outputs<hamilton::Transform2DManifold>({1, 0, nan_v, 2}, {0.1, 0.2, 0.3});
  CHECK((std::isnan(se2o.plus[2]) && std::isfinite(se2o.plus[0]) && std::isfinite(se2o.plus[1]) &&
         std::isfinite(se2o.plus[3])));
  CHECK((all_nan(se2o.minus, 0, 2) && se2o.minus[2] == 0));
  CHECK(same_jacobians(se2o, {1, 0, 1, 2}));
  const auto se3o = outputs<hamilton::TransformManifold>({0, 0, 0, 1, nan_v, 2, 3},
                                                         {0.1, 0.2, 0.3, 0.1, 0.1, 0.1});
  CHECK((std::isnan(se3o.plus[4]) && std::isfinite(se3o.plus[5]) && std::isfinite(se3o.plus[3])));
  CHECK((all_nan(se3o.minus, 0, 3) && se3o.minus[3] == 0 && se3o.minus[5] == 0));
  CHECK(same_jacobians(se3o, {0, 0, 0, 1, 1, 2, 3}));
  const auto sim3o = outputs<hamilton::SimilarityManifold>({0, 0, 0, 1, nan_v, 2, 3, 2},
                                                           {0.1, 0.2, 0.3, 0.1, 0.1, 0.1, 0.5});
  CHECK(
      (std::isnan(sim3o.plus[4]) && std::isfinite(sim3o.plus[5]) && std::isfinite(sim3o.plus[7])));
  CHECK((all_nan(sim3o.minus, 0, 3) && sim3o.minus[3] == 0 && sim3o.minus[6] == 0));
  CHECK(same_jacobians(sim3o, {0, 0, 0, 1, 1, 2, 3, 2}));
  const auto se23o = outputs<hamilton::ExtendedPoseManifold>(
      {1, 2, 3, 0, 0, 0, 1, nan_v, 5, 6}, {0.1, 0.2, 0.3, 0.1, 0.1, 0.1, 0.5, 0, 0});
  CHECK(
      (std::isnan(se23o.plus[7]) && std::isfinite(se23o.plus[8]) && std::isfinite(se23o.plus[0])));
  CHECK((all_nan(se23o.minus, 6, 9) && se23o.minus[0] == 0 && se23o.minus[3] == 0));
  CHECK(same_jacobians(se23o, {1, 2, 3, 0, 0, 0, 1, 4, 5, 6}));
}

TEST_CASE("B146: NaN or infinity in delta", "[bad_input][B146][ceres]") {
  // A rotation component: every Plus output NaN. A translation-like component: that part
  // of the result NaN, the rotation exact. Sim(3)'s sigma: scale and translation NaN.
  for (const double bad : {nan_v, inf_v}) {
    CHECK(all_nan(outputs<hamilton::Rotation2DManifold>({1, 0}, {bad}).plus));
    CHECK(all_nan(outputs<hamilton::Transform2DManifold>({1, 0, 1, 2}, {0, 0, bad}).plus));
    const auto se2o = outputs<hamilton::Transform2DManifold>({1, 0, 1, 2}, {bad, 0, 0.3});
    CHECK((all_nan(se2o.plus, 2, 4) && se2o.plus[0] == std::cos(0.3) &&
           se2o.plus[1] == std::sin(0.3)));
    CHECK(all_nan(
        outputs<hamilton::TransformManifold>({0, 0, 0, 1, 1, 2, 3}, {0, 0, 0, bad, 0, 0}).plus));
    const auto se3o =
        outputs<hamilton::TransformManifold>({0, 0, 0, 1, 1, 2, 3}, {bad, 0, 0, 0, 0, 0});
    CHECK((all_nan(se3o.plus, 4, 7) && se3o.plus[3] == 1 && se3o.plus[0] == 0));
    const auto sim3o =
        outputs<hamilton::SimilarityManifold>({0, 0, 0, 1, 1, 2, 3, 1}, {0, 0, 0, 0, 0, 0, bad});
    if (std::isnan(bad)) {
      CHECK((all_nan(sim3o.plus, 4, 8) && sim3o.plus[3] == 1 && sim3o.plus[0] == 0));
    }
    const auto se23o = outputs<hamilton::ExtendedPoseManifold>({1, 2, 3, 0, 0, 0, 1, 4, 5, 6},
                                                               {0, 0, 0, 0, 0, 0, bad, 0, 0});
    CHECK((all_nan(se23o.plus, 7, 10) && se23o.plus[6] == 1 && se23o.plus[0] == 1));
  }
}

TEST_CASE("B147: a stored rotation that is not unit", "[bad_input][B147][ceres]") {
  // Twice the identity: the formulas at x as it stands. Plus's rotation part is |x| times
  // the unit result, Minus(x, x) = 0, the Jacobians are the formulas' values there.
  const auto so2o = outputs<hamilton::Rotation2DManifold>({2, 0}, {0.5});
  CHECK((std::abs(so2o.plus[0] - 2 * std::cos(0.5)) <= 4 * test::eps<double> &&
         std::abs(so2o.plus[1] - 2 * std::sin(0.5)) <= 4 * test::eps<double>));
  CHECK(so2o.minus[0] == 0);
  CHECK((so2o.jp[0] == 0 && so2o.jp[1] == 2));
  const auto se3o =
      outputs<hamilton::TransformManifold>({0, 0, 0, 2, 1, 2, 3}, {0, 0, 0, 0, 0, 0.5});
  CHECK((std::abs(se3o.plus[2] - 2 * std::sin(0.25)) <= 4 * test::eps<double> &&
         std::abs(se3o.plus[3] - 2 * std::cos(0.25)) <= 4 * test::eps<double>));
  CHECK((se3o.plus[4] == 1 && se3o.plus[5] == 2 && se3o.plus[6] == 3));
  for (double v : se3o.minus) CHECK(v == 0);
  CHECK(se3o.jp[3] == 1.0);  // w / 2 with w = 2
  const auto se23o = outputs<hamilton::ExtendedPoseManifold>({1, 2, 3, 0, 0, 0, 2, 4, 5, 6},
                                                             {0, 0, 0, 0, 0, 0.5, 0, 0, 0});
  for (double v : se23o.minus) CHECK(v == 0);
  CHECK(std::abs(se23o.plus[6] - 2 * std::cos(0.25)) <= 4 * test::eps<double>);
}

TEST_CASE("B148: a Sim(3) block of scale 0 or negative", "[bad_input][B148][ceres]") {
  const std::vector<double> d{0.1, 0.2, 0.3, 0.1, 0.1, 0.1, 0.5};
  // Scale 0: Plus keeps scale 0 and the translation (s R W upsilon = 0); Minus(x, x) has
  // NaN upsilon and sigma (0 / 0), omega 0; MinusJacobian's 1 / s entries are infinite.
  const auto zero = outputs<hamilton::SimilarityManifold>({0, 0, 0, 1, 1, 2, 3, 0}, d);
  CHECK((zero.plus[7] == 0 && zero.plus[4] == 1 && zero.plus[5] == 2 && zero.plus[6] == 3));
  CHECK((all_nan(zero.minus, 0, 3) && std::isnan(zero.minus[6]) && zero.minus[3] == 0));
  CHECK(zero.jm[6 * 8 + 7] == inf_v);
  // Scale -2: the formulas as given; Plus multiplies the scale by e^sigma (the sign stays),
  // Minus(x, x) = 0 (the quotient of the scales is 1).
  const auto neg = outputs<hamilton::SimilarityManifold>({0, 0, 0, 1, 1, 2, 3, -2}, d);
  CHECK(std::abs(neg.plus[7] + 2 * std::exp(0.5)) <= 4 * test::eps<double>);
  for (double v : neg.minus) CHECK(v == 0);
  CHECK(neg.jp[7 * 7 + 6] == -2);
  CHECK(neg.jm[6 * 8 + 7] == -0.5);
}

TEST_CASE("B149: a delta whose rotation is more than a half turn", "[bad_input][B149][ceres]") {
  // Minus is the principal tangent (rotation angle in [0, pi]): Minus(Plus(x, d), x) = d
  // holds for |theta| < pi only, as Ceres' invariants assume; beyond, the same element
  // with the rotation angle wrapped.
  const hamilton::Rotation2DManifold m2;
  const double x2[2] = {1, 0}, d2[1] = {4.0};
  double y2[2], back2[1];
  m2.Plus(x2, d2, y2);
  m2.Minus(y2, x2, back2);
  CHECK(std::abs(back2[0] - (4.0 - 2 * 3.14159265358979323846)) <= 8 * test::eps<double>);
  const hamilton::UnitQuaternionManifold m3;
  const double x3[4] = {0, 0, 0, 1}, d3[3] = {0, 0, 4.0};
  double y3[4], back3[3];
  m3.Plus(x3, d3, y3);
  m3.Minus(y3, x3, back3);
  CHECK((back3[0] == 0 && back3[1] == 0));
  CHECK(std::abs(back3[2] - (4.0 - 2 * 3.14159265358979323846)) <= 8 * test::eps<double>);
  const hamilton::TransformManifold m6;
  const double x6[7] = {0, 0, 0, 1, 1, 2, 3}, d6[6] = {1, 0, 0, 0, 0, 4.0};
  double y6[7], back6[6], again6[7];
  m6.Plus(x6, d6, y6);
  m6.Minus(y6, x6, back6);
  CHECK(std::abs(back6[5] - (4.0 - 2 * 3.14159265358979323846)) <= 8 * test::eps<double>);
  // Plus(x, Minus(y, x)) is y's element with the other quaternion sign (w of y is
  // cos 2 < 0, the principal tangent's is cos(pi - 2) > 0): the same rotation and
  // translation.
  m6.Plus(x6, back6, again6);
  for (int k = 0; k < 4; ++k) CHECK(std::abs(again6[k] + y6[k]) <= 4 * test::eps<double>);
  for (int k = 4; k < 7; ++k) CHECK(std::abs(again6[k] - y6[k]) <= 16 * test::eps<double>);
}

TEST_CASE("B150: translations of 1e300 in the block", "[bad_input][B150][ceres]") {
  // Finite results, no overflow: Plus(x, 0) = x and Minus(x, x) = 0 exactly; a step of
  // 1e300 adds to it (2e300); the Jacobians do not read the translation.
  const auto big =
      outputs<hamilton::TransformManifold>({0, 0, 0, 1, 1e300, -1e300, 0}, {1e300, 0, 0, 0, 0, 0});
  CHECK((big.plus[4] == 2e300 && big.plus[5] == -1e300 && big.plus[3] == 1));
  for (double v : big.minus) CHECK(v == 0);
  CHECK(all_finite(big.jp));
  const auto zero_step =
      outputs<hamilton::SimilarityManifold>({0, 0, 0, 1, 1e300, 0, 0, 1}, {0, 0, 0, 0, 0, 0, 0});
  CHECK((zero_step.plus[4] == 1e300 && zero_step.plus[7] == 1));
  for (double v : zero_step.minus) CHECK(v == 0);
  const auto se23o = outputs<hamilton::ExtendedPoseManifold>({1e300, 0, 0, 0, 0, 0, 1, 0, 1e300, 0},
                                                             {0, 0, 0, 0, 0, 0, 0, 0, 0});
  CHECK((se23o.plus[0] == 1e300 && se23o.plus[8] == 1e300));
  for (double v : se23o.minus) CHECK(v == 0);
}
