// hamilton/alignment.hpp: align_vectors against SciPy 1.10 (tests/data/), against a
// long-double Kabsch solution (Eigen's JacobiSVD) and its optimality condition; TRIAD and
// look_at against their defining properties and hand-derived rotations; and the degenerate
// input (rows of docs/degenerate-input.md), SciPy#20660 and SciPy#20555 among them.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <hamilton/alignment.hpp>

#include "bad_input_support.hpp"
#include "support.hpp"

using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {
using L = long double;

struct AlignCase {
  int n;
  double a[10][3];
  double b[10][3];
  double w[10];
  double q[4];
  double rssd;
  double sensitivity[9];
  bool exact;
};
const AlignCase scipy_align[] = {
#include "data/scipy_align_cases.inc"
};

// The Kabsch rotation in long double: B = sum w a b^T = U S V^T, C = U diag(1, 1, d) V^T.
template <class T>
Eigen::Matrix<L, 3, 3> kabsch(const std::vector<Vector3<T>>& a, const std::vector<Vector3<T>>& b,
                              const std::vector<T>& w) {
  Eigen::Matrix<L, 3, 3> m = Eigen::Matrix<L, 3, 3>::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) += L(w[i]) * L(a[i].data()[r]) * L(b[i].data()[c]);
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix<L, 3, 3>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<L, 3, 3> d = Eigen::Matrix<L, 3, 3>::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

template <class T>
L matrix_gap(const UnitQuaternion<T>& q, const Eigen::Matrix<L, 3, 3>& m) {
  const auto r = q.to_matrix();
  L worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      worst = std::fmax(worst, std::fabs(L(r.data()[3 * j + i]) - m(i, j)));
  }
  return worst;
}

template <class T>
Vector3<T> rnd(std::mt19937_64& g, T scale = T(1)) {
  std::normal_distribution<double> n(0, 1);
  return Vector3<T>{T(n(g)), T(n(g)), T(n(g))} * scale;
}
}  // namespace

TEST_CASE("align_vectors agrees with SciPy 1.10's, and its rssd does not cancel",
          "[alignment][scipy]") {
  L worst_q = 0, worst_s = 0, worst_rssd = 0, exact_ours = 0, exact_scipy = 0;
  for (const auto& c : scipy_align) {
    std::vector<Vector3<double>> a, b;
    std::vector<double> w;
    for (int i = 0; i < c.n; ++i) {
      a.emplace_back(c.a[i][0], c.a[i][1], c.a[i][2]);
      b.emplace_back(c.b[i][0], c.b[i][1], c.b[i][2]);
      w.push_back(c.w[i]);
    }
    const auto r = hamilton::align_vectors<double>(a, b, w);
    const auto ref = UnitQuaternion<double>::from_wxyz(c.q[0], c.q[1], c.q[2], c.q[3]);
    worst_q = std::fmax(worst_q, test::rotation_diff(r.rotation, ref));
    CHECK(r.rotation.w() >= 0);
    L smax = 0, sd = 0;
    for (int i = 0; i < 9; ++i) {
      smax = std::fmax(smax, std::fabs(c.sensitivity[i]));
      sd = std::fmax(sd, std::fabs(r.sensitivity.data()[i] - c.sensitivity[i]));
    }
    worst_s = std::fmax(worst_s, sd / smax);
    if (c.exact) {
      exact_ours = std::fmax(exact_ours, r.rssd);
      exact_scipy = std::fmax(exact_scipy, c.rssd);
    } else {
      worst_rssd = std::fmax(worst_rssd, std::fabs(r.rssd - c.rssd) / c.rssd);
    }
  }
  std::printf(
      "SciPy align_vectors: rotation %.2Lg, sensitivity %.2Lg relative, rssd %.2Lg relative; "
      "exact data: rssd %.2Lg here, %.2Lg from SciPy\n",
      worst_q, worst_s, worst_rssd, exact_ours, exact_scipy);
  CHECK(worst_q <= 8 * test::eps<double>);
  CHECK(worst_s <= 1e-13);
  CHECK(worst_rssd <= 1e-10);  // SciPy's own cancellation, about 1e-16 / rssd^2
  CHECK(exact_ours <= 1e-14);
  CHECK(exact_scipy >= 1e-9);  // the data were drawn so that SciPy's form shows it
}

TEMPLATE_TEST_CASE("align_vectors against a long-double Kabsch solution and its optimality",
                   "[alignment]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(71);
  std::uniform_real_distribution<double> uw(0.1, 3.0), noise(0.0, 0.05);
  L worst = 0, worst_grad = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 30);
    const auto rt = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const T sigma = T(noise(g));
    std::vector<Vector3<T>> a, b;
    std::vector<T> w;
    for (std::size_t i = 0; i < n; ++i) {
      b.push_back(rnd<T>(g));
      a.push_back(rt * b.back() + rnd<T>(g, sigma));
      w.push_back(T(uw(g)));
    }
    const auto r = hamilton::align_vectors<T>(a, b, w);
    // The gap is bounded by the eigenvalue gap; these sets are well spread.
    worst = std::fmax(worst, matrix_gap(r.rotation, kabsch(a, b, w)));
    // Optimality: the loss's gradient in the rotation, sum w (C b) x a, vanishes.
    L grad[3] = {0, 0, 0}, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3<T> cb = r.rotation * b[i];
      const L x[3] = {cb[0], cb[1], cb[2]}, y[3] = {a[i][0], a[i][1], a[i][2]};
      grad[0] += w[i] * (x[1] * y[2] - x[2] * y[1]);
      grad[1] += w[i] * (x[2] * y[0] - x[0] * y[2]);
      grad[2] += w[i] * (x[0] * y[1] - x[1] * y[0]);
      scale += w[i] * a[i].norm() * b[i].norm();
    }
    worst_grad = std::fmax(
        worst_grad, std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]) / scale);
    // rssd from its definition, in long double from the rounded rotation: each residual
    // has rounding of a few eps of |a|, so the bound is in eps of sqrt(sum w |a|^2).
    L r2 = 0, a2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto m = r.rotation.to_matrix();
      for (std::size_t k = 0; k < 3; ++k) {
        const L d =
            L(a[i][k]) - (L(m(k, 0)) * b[i][0] + L(m(k, 1)) * b[i][1] + L(m(k, 2)) * b[i][2]);
        r2 += L(w[i]) * d * d;
        a2 += L(w[i]) * L(a[i][k]) * a[i][k];
      }
    }
    CHECK(std::fabs(r.rssd - std::sqrt(r2)) <= 8 * e * std::sqrt(a2));
  }
  std::printf("align_vectors vs long-double Kabsch, sizeof %zu: %.2Lg eps; gradient %.2Lg eps\n",
              sizeof(T), worst / e, worst_grad / e);
  CHECK(worst <= 64 * e);
  CHECK(worst_grad <= 16 * e);
}

TEMPLATE_TEST_CASE("align_vectors scales: huge and tiny vectors and weights", "[alignment][ieee]",
                   float, double) {
  using T = TestType;
  auto g = test::rng(72);
  std::vector<Vector3<T>> a, b, ab, bb;
  std::vector<T> w, wb;
  const auto rt = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  const T big = std::numeric_limits<T>::max() / T(16), tiny = std::numeric_limits<T>::min() * T(16);
  for (int i = 0; i < 6; ++i) {
    b.push_back(rnd<T>(g));
    a.push_back(rt * b.back());
    w.push_back(T(1 + i));
    ab.push_back(a.back() * big);
    bb.push_back(b.back() * tiny);
    wb.push_back(w.back() * tiny);
  }
  const auto r = hamilton::align_vectors<T>(a, b, w);
  const auto s = hamilton::align_vectors<T>(ab, bb, wb);
  CHECK(test::rotation_diff(r.rotation, rt) <= 32 * test::eps<T>);
  CHECK(test::rotation_diff(s.rotation, r.rotation) <= 32 * test::eps<T>);
  // b is negligible against a: the rssd is sqrt(sum w |a|^2), computed in long double.
  L want = 0;
  for (std::size_t i = 0; i < a.size(); ++i) want += L(wb[i]) * L(ab[i].norm()) * L(ab[i].norm());
  CHECK(std::fabs(s.rssd - std::sqrt(want)) <= 8 * test::eps<T> * std::sqrt(want));
}

TEMPLATE_TEST_CASE(
    "from_two_vector_pairs (TRIAD): the first pair exactly, the second in its half plane",
    "[alignment]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(73);
  L worst1 = 0, worst2 = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector3<T> a1 = rnd<T>(g), b1 = rnd<T>(g), a2 = rnd<T>(g), b2 = rnd<T>(g);
    const auto q = hamilton::from_two_vector_pairs(a1, b1, a2, b2);
    worst1 = std::fmax(worst1, (q * b1.normalized() - a1.normalized()).norm());
    // R b2 lies in the plane of a1 and a2, on a2's side: (a1 x a2) . R b2 = 0 and the
    // part of R b2 across a1 points the way a2's does.
    const Vector3<T> rb2 = (q * b2).normalized();
    const Vector3<T> n = a1.normalized().cross(a2.normalized());
    const L sin12 = n.norm();
    worst2 = std::fmax(worst2, std::fabs(n.dot(rb2)) / sin12);
    const Vector3<T> u = a1.normalized();
    CHECK((rb2 - u * u.dot(rb2)).dot(a2 - u * u.dot(a2)) > 0);
    // When the pairs are consistent, the rotation itself.
    const auto rt = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    const auto back = hamilton::from_two_vector_pairs(rt * b1, b1, rt * b2, b2);
    CHECK(test::rotation_diff(back, rt) <=
          16 * e / std::fmin(T(1), b1.normalized().cross(b2.normalized()).norm()));
  }
  std::printf("TRIAD, sizeof %zu: first pair %.2Lg eps, second pair off the plane %.2Lg eps\n",
              sizeof(T), worst1 / e, worst2 / e);
  CHECK(worst1 <= 8 * e);
  CHECK(worst2 <= 64 * e);
}

TEMPLATE_TEST_CASE("look_at: -z along forward, +y on up's side, glm's quatLookAtRH frame",
                   "[alignment]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  // By hand: forward +x, up +y is a turn of -90 degrees about y: (cos 45, 0, -sin 45, 0).
  const auto q = hamilton::look_at<T>({1, 0, 0}, {0, 1, 0});
  const L h = std::sqrt(L(0.5));
  CHECK(test::rotation_diff(q, UnitQuaternion<T>::from_wxyz(T(h), 0, T(-h), 0)) <= 2 * e);
  // Forward -z, any up in the y-z plane above: the identity.
  CHECK(test::rotation_diff(hamilton::look_at<T>({0, 0, -2}, {0, 3, 1}), UnitQuaternion<T>{}) <=
        2 * e);
  auto g = test::rng(74);
  for (int i = 0; i < 1000; ++i) {
    const Vector3<T> f = rnd<T>(g), up = rnd<T>(g);
    const auto r = hamilton::look_at(f, up);
    CHECK((r * Vector3<T>{0, 0, -1} - f.normalized()).norm() <= 16 * e);
    // The camera's x axis is along forward x up (glm: normalize(cross(up, -forward))).
    const Vector3<T> s = f.cross(up);
    CHECK((r * Vector3<T>{1, 0, 0} - s.normalized()).norm() <=
          64 * e / (s.norm() / (f.norm() * up.norm())));
    CHECK((r * Vector3<T>{0, 1, 0}).dot(up) > 0);
  }
}

TEMPLATE_TEST_CASE("alignment functions are constant expressions", "[alignment][constexpr]", float,
                   double) {
  using T = TestType;
  constexpr Vector3<T> a[] = {{1, 0, 0}, {0, 1, 0}};
  constexpr Vector3<T> b[] = {{0, 1, 0}, {-1, 0, 0}};  // Rz(-90) takes b to a
  constexpr auto r = hamilton::align_vectors<T>(a, b);
  static_assert(r.rotation.z() < T(-0.7071) && r.rotation.z() > T(-0.7072));
  static_assert(r.rssd < T(1e-5));
  constexpr auto t =
      hamilton::from_two_vector_pairs<T>({1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {-1, 0, 0});
  static_assert(t.z() < T(-0.7071) && t.z() > T(-0.7072));
  constexpr auto l = hamilton::look_at<T>({0, 0, -1}, {0, 1, 0});
  static_assert(l.w() == T(1));
  CHECK(l.w() == T(1));
}

using namespace bad_input;

TEMPLATE_TEST_CASE(
    "B94: align_vectors with one pair is from_two_vectors, antiparallel too (SciPy#20660)",
    "[bad_input][B94]", float, double) {
  using T = TestType;
  const Vector3<T> a[] = {{-1, 0, 0}};
  const Vector3<T> b[] = {{1, 0, 0}};
  const auto r = hamilton::align_vectors<T>(a, b);
  // SciPy 1.10 returned the identity here. A half turn about an axis across x:
  CHECK(r.rotation == UnitQuaternion<T>::from_two_vectors(b[0], a[0]).canonical());
  CHECK(r.rotation.w() == T(0));
  CHECK(r.rotation.x() == T(0));
  CHECK((r.rotation * b[0] - a[0]).norm() <= 2 * test::eps<T>);
  CHECK(r.rssd <= 4 * test::eps<T>);
  // A general pair.
  const Vector3<T> a2[] = {{1, 2, 3}};
  const Vector3<T> b2[] = {{-2, 0.5, 1}};
  const auto r2 = hamilton::align_vectors<T>(a2, b2);
  CHECK(rotation_diff(r2.rotation, UnitQuaternion<T>::from_two_vectors(b2[0], a2[0])) == 0);
  // The rotation about the line is undetermined: the sensitivity is not finite.
  for (int i = 0; i < 9; ++i) CHECK(r2.sensitivity.data()[i] == std::numeric_limits<T>::infinity());
}

TEMPLATE_TEST_CASE("B95: an infinite weight aligns its pair exactly (SciPy#20555)",
                   "[bad_input][B95]", float, double) {
  using T = TestType;
  const T inf = inf_v<T>();
  // a = [[0, 1, 0], [-1, 0, 0]], b = [[0, -1, 0], [-1, 0, 0]], weights [inf, 1]: -y to y
  // exactly, and -x to -x: the half turn about x, (0, 1, 0, 0).
  const Vector3<T> a[] = {{0, 1, 0}, {-1, 0, 0}};
  const Vector3<T> b[] = {{0, -1, 0}, {-1, 0, 0}};
  const T w[] = {inf, 1};
  const auto r = hamilton::align_vectors<T>(a, b, w);
  CHECK(rotation_diff(r.rotation, UnitQuaternion<T>::from_wxyz(0, 1, 0, 0)) <= 2 * test::eps<T>);
  CHECK(r.rssd <= 4 * test::eps<T>);
  CHECK(all_nan(r.sensitivity));
  // A primary pair along y and two others that disagree about the turn about y: b's second
  // vector is R_y(0.2) x and its third R_y(-0.4) z, so alone they would be fitted by
  // R_y(-0.2) and R_y(0.4). Together (equal weights) the best turn about y is the angle of
  // the sum of their unit phasors: atan2(sin(-0.2) + sin 0.4, cos(-0.2) + cos 0.4) = 0.1.
  const T c2 = std::cos(T(0.2)), s2 = std::sin(T(0.2)), c4 = std::cos(T(0.4)),
          s4 = std::sin(T(0.4));
  const Vector3<T> a3[] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
  const Vector3<T> b3[] = {{0, 1, 0}, {c2, 0, -s2}, {-s4, 0, c4}};
  const T w3[] = {inf, 1, 1};
  const auto r3 = hamilton::align_vectors<T>(a3, b3, w3);
  CHECK((r3.rotation * b3[0] - a3[0]).norm() <= 2 * test::eps<T>);
  const T phi =
      std::atan2(std::sin(T(-0.2)) + std::sin(T(0.4)), std::cos(T(-0.2)) + std::cos(T(0.4)));
  CHECK(rotation_diff(r3.rotation, UnitQuaternion<T>::from_axis_angle({0, 1, 0}, phi)) <=
        8 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B96: collinear sets give the smallest rotation that fits, deterministically",
                   "[bad_input][B96]", float, double) {
  using T = TestType;
  // All b along z, all a along x (one reversed pair, outweighed): the smallest rotation
  // taking z to x, a quarter turn about y.
  const Vector3<T> a[] = {{2, 0, 0}, {-1, 0, 0}, {3, 0, 0}};
  const Vector3<T> b[] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 2}};
  const auto r = hamilton::align_vectors<T>(a, b);
  const T h = std::sqrt(T(0.5));
  CHECK(rotation_diff(r.rotation, UnitQuaternion<T>::from_wxyz(h, 0, h, 0)) <= 2 * test::eps<T>);
  CHECK(hamilton::align_vectors<T>(a, b).rotation == r.rotation);
  for (int i = 0; i < 9; ++i) CHECK(r.sensitivity.data()[i] == std::numeric_limits<T>::infinity());
  // The opposite majority: z to -x, a quarter turn about -y.
  const Vector3<T> an[] = {{-2, 0, 0}, {1, 0, 0}, {-3, 0, 0}};
  CHECK(rotation_diff(hamilton::align_vectors<T>(an, b).rotation,
                      UnitQuaternion<T>::from_wxyz(h, 0, -h, 0)) <= 2 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B97: align_vectors with no data: no pairs, zero weights, zero vectors",
                   "[bad_input][B97]", float, double) {
  using T = TestType;
  const auto none =
      hamilton::align_vectors<T>(std::span<const Vector3<T>>{}, std::span<const Vector3<T>>{});
  CHECK(none.rotation == UnitQuaternion<T>{});
  CHECK(none.rssd == T(0));
  const Vector3<T> a[] = {{1, 0, 0}, {0, 0, 0}};
  const Vector3<T> b[] = {{0, 1, 0}, {0, 2, 0}};
  const T zero[] = {0, 5};
  const auto r = hamilton::align_vectors<T>(a, b, zero);  // the weighted pair has a = 0
  CHECK(r.rotation == UnitQuaternion<T>{});
  // rssd is that of the identity: sqrt(5 |(0, -2, 0)|^2) = sqrt(20).
  CHECK(std::fabs(r.rssd - std::sqrt(T(20))) <= 4 * test::eps<T>);
  // Zero weights leave out their pairs: only (x, y) counts, a quarter turn about z.
  const T w2[] = {1, 0};
  const Vector3<T> a2[] = {{1, 0, 0}, {0, 0, 1}};
  const auto r2 = hamilton::align_vectors<T>(a2, b, w2);
  CHECK((r2.rotation * b[0] - a2[0]).norm() <= 2 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B98: align_vectors with NaN or infinite vectors, NaN weights",
                   "[bad_input][B98]", float, double) {
  using T = TestType;
  const Vector3<T> a[] = {{1, 0, 0}, {0, 1, 0}};
  const Vector3<T> b[] = {{0, 1, 0}, {-1, 0, 0}};
  const Vector3<T> an[] = {{1, 0, 0}, {0, nan_v<T>(), 0}};
  const Vector3<T> ai[] = {{1, 0, 0}, {0, inf_v<T>(), 0}};
  const T wn[] = {1, nan_v<T>()};
  for (const auto& r : {hamilton::align_vectors<T>(an, b), hamilton::align_vectors<T>(ai, b),
                        hamilton::align_vectors<T>(a, b, wn)}) {
    CHECK(all_nan(r.rotation));
    CHECK(std::isnan(r.rssd));
    CHECK(all_nan(r.sensitivity));
  }
}

TEMPLATE_TEST_CASE("B99: from_two_vector_pairs with parallel, zero or NaN vectors",
                   "[bad_input][B99]", float, double) {
  using T = TestType;
  const Vector3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  // The second pair along the first: from_two_vectors(b1, a1).
  CHECK(hamilton::from_two_vector_pairs(x, y, x * T(2), y) ==
        UnitQuaternion<T>::from_two_vectors(y, x));
  CHECK(hamilton::from_two_vector_pairs(x, y, z, y * T(-3)) ==
        UnitQuaternion<T>::from_two_vectors(y, x));
  CHECK(hamilton::from_two_vector_pairs(x, y, Vector3<T>{}, z) ==
        UnitQuaternion<T>::from_two_vectors(y, x));
  // A zero first vector: the second pair alone.
  CHECK(hamilton::from_two_vector_pairs(Vector3<T>{}, y, z, x) ==
        UnitQuaternion<T>::from_two_vectors(x, z));
  CHECK(all_nan(hamilton::from_two_vector_pairs(x, y, z, Vector3<T>{nan_v<T>(), 0, 0})));
}

TEMPLATE_TEST_CASE("B100: look_at with forward along up (glm#855), a zero forward, NaN",
                   "[bad_input][B100]", float, double) {
  using T = TestType;
  // glm returned NaN for dir (0, -1, 0), up (0, 1, 0). Here: the smallest rotation taking
  // -z to -y, a quarter turn about -x.
  const T h = std::sqrt(T(0.5));
  const auto q = hamilton::look_at<T>({0, -1, 0}, {0, 1, 0});
  CHECK(rotation_diff(q, UnitQuaternion<T>::from_wxyz(h, -h, 0, 0)) <= 2 * test::eps<T>);
  // On the degenerate set (up along forward) the result is the smallest rotation taking
  // -z to forward, continuous as forward moves within that set (no choice is continuous
  // from every direction of approach to it).
  const Vector3<T> f2{0, -1, T(1e-3)};
  CHECK(rotation_diff(hamilton::look_at<T>(f2, f2 * T(-2)),
                      UnitQuaternion<T>::from_two_vectors({0, 0, -1}, f2)) <= 2 * test::eps<T>);
  CHECK(rotation_diff(hamilton::look_at<T>(f2, f2 * T(-2)), q) <= T(1e-3));
  CHECK(hamilton::look_at<T>({0, 0, -1}, {0, 0, 0}) == UnitQuaternion<T>{});
  // A zero forward: the smallest rotation taking y to up.
  CHECK(hamilton::look_at<T>({0, 0, 0}, {0, 1, 0}) == UnitQuaternion<T>{});
  CHECK(hamilton::look_at<T>({0, 0, 0}, {1, 0, 0}) ==
        UnitQuaternion<T>::from_two_vectors({0, 1, 0}, {1, 0, 0}));
  CHECK(all_nan(hamilton::look_at<T>({nan_v<T>(), 0, 0}, {0, 1, 0})));
}

TEST_CASE("align_vectors at the ends of the range: the four inputs the fuzz target found",
          "[alignment][ieee]") {
  using V = Vector3<double>;
  const double inf = std::numeric_limits<double>::infinity();
  const double h = std::sqrt(0.5);
  // A subnormal length: the quarter turn about -z that takes y to x.
  {
    const V a[] = {{1e-309, 0, 0}};
    const V b[] = {{0, 1, 0}};
    const auto r = hamilton::align_vectors<double>(a, b);
    CHECK(test::rotation_diff(r.rotation, UnitQuaternion<double>::from_wxyz(h, 0, 0, -h)) <= 2e-16);
    CHECK(std::fabs(r.rssd - 1) <= 8e-16);  // |a - C b| = 1 - 1e-309, C rounded
  }
  // A huge b with an infinite weight, its turn fixed by a finite pair: -x to -y, z to z.
  {
    const V a[] = {{0, -1, 0}, {0, 0, 1}};
    const V b[] = {{-1.3e308, 0, 0}, {0, 0, 1}};
    const double w[] = {inf, 1};
    const auto r = hamilton::align_vectors<double>(a, b, w);
    CHECK(test::rotation_diff(r.rotation, UnitQuaternion<double>::from_wxyz(h, 0, 0, h)) <= 4e-16);
  }
  // rssd near the top of the range: exact data give 0, not inf * 0.
  {
    const V a[] = {{1e300, 0, 0}};
    const double w[] = {1e20};
    const auto r = hamilton::align_vectors<double>(a, a, w);
    CHECK(r.rssd == 0);
    // Two opposite pairs along x at 1e200 with weights 1e210: one fits, the other is off
    // by 2e200, so rssd = sqrt(1e210) 2e200 = 2e305, representable.
    const V a2[] = {{1e200, 0, 0}, {1e200, 0, 0}};
    const V b2[] = {{1e200, 0, 0}, {-1e200, 0, 0}};
    const double w2[] = {1e210, 1e210};
    const auto r2 = hamilton::align_vectors<double>(a2, b2, w2);
    CHECK(std::fabs(r2.rssd - 2e305) <= 1e291);
  }
  // A subnormal weight on huge vectors beside a light ordinary pair: B's scaled entries
  // are subnormal, and its normalisation divides by them (1 / entry would overflow). The
  // huge pair outweighs the other by 1e35: its b goes onto its a.
  {
    const V a[] = {{0, 0, -0.5}, {116.0625, 0, -2.7222589353675077e39}};
    const V b[] = {{0, -0.5, 0}, {0, 8, -5.4968391548683568e303}};
    const double w[] = {0.03125, 4.804198470749329e-311};
    const auto r = hamilton::align_vectors<double>(a, b, w);
    CHECK((r.rotation * b[1].normalized() - a[1].normalized()).norm() <= 1e-14);
  }
  // A lone pair beside a heavier pair of zero vectors: the lone pair decides.
  {
    const V a[] = {{1, 0, 0}, {0, 0, 0}};
    const V b[] = {{0, 1, 0}, {0, 1, 0}};
    const double w[] = {1e-250, 1e100};
    const auto r = hamilton::align_vectors<double>(a, b, w);
    CHECK(test::rotation_diff(r.rotation, UnitQuaternion<double>::from_wxyz(h, 0, 0, -h)) <= 2e-16);
    CHECK(std::fabs(r.rssd - 1e50) <= 1e35);
  }
}

TEST_CASE(
    "align_vectors: mixed scales, rank-1 B that is not collinear, infinite weight on zero vectors",
    "[alignment][ieee]") {
  using V = Vector3<double>;
  const auto rt = UnitQuaternion<double>::from_axis_angle(V{1, -2, 0.5}, 2.0);
  const V x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  // A heavy pair of tiny vectors beside light pairs of unit ones, on the scaled path
  // (weights beyond 2^170): B's scaled entries are all about 1e-200, whose squares
  // underflow unless B is normalised first. The three pairs fix the rotation.
  {
    const V a[] = {rt * x * 1e-100, rt * y, rt * z};
    const V b[] = {x * 1e-100, y, z};
    const double w[] = {1e60, 1e-140, 1e-140};
    const auto r = hamilton::align_vectors<double>(a, b, w);
    CHECK(test::rotation_diff(r.rotation, rt) <= 16 * test::eps<double>);
    CHECK(std::isfinite(r.sensitivity(0, 0)));
  }
  // B = x x^T + 2 x z^T - 2 x z^T = x x^T has rank 1 without the pairs being collinear:
  // the identity fits (objective 1); from_two_vectors(z, x) would give 0.
  {
    const V a[] = {x, x, -x};
    const V b[] = {x, z, z};
    const double w[] = {1, 2, 2};
    CHECK(test::rotation_diff(hamilton::align_vectors<double>(a, b, w).rotation,
                              UnitQuaternion<double>{}) <= 2 * test::eps<double>);
  }
  // An infinite weight on a pair of zero vectors: nothing to align exactly, the finite
  // pairs decide, and the sensitivity is all NaN (as for any infinite weight).
  {
    const V a[] = {rt * x, rt * y, V{}};
    const V b[] = {x, y, V{}};
    const double w[] = {1, 1, std::numeric_limits<double>::infinity()};
    const auto r = hamilton::align_vectors<double>(a, b, w);
    CHECK(test::rotation_diff(r.rotation, rt) <= 8 * test::eps<double>);
    for (int i = 0; i < 9; ++i) CHECK(std::isnan(r.sensitivity.data()[i]));
  }
}

// Containers (docs/reference.md, "Containers"): every container form of the same vectors
// gives the span form's result bit for bit (rotation, rssd and sensitivity), mixed forms
// included.
TEMPLATE_TEST_CASE("align_vectors of Eigen containers equals the span form, bit for bit",
                   "[alignment][containers][ieee]", float, double) {
  using T = TestType;
  using E3 = Eigen::Matrix<T, 3, 1>;
  using M3X = Eigen::Matrix<T, 3, Eigen::Dynamic>;
  using A = hamilton::Alignment<T>;
  auto g = test::rng(801);
  std::uniform_real_distribution<double> u(-1, 1), wd(0.5, 2);
  constexpr std::size_t n = 25;
  const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
  std::vector<Vector3<T>> a(n), b(n);
  std::vector<T> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    b[i] = Vector3<T>{T(u(g)), T(u(g)), T(u(g))};
    a[i] = q.rotate(b[i]) + Vector3<T>{T(u(g)), T(u(g)), T(u(g))} * T(0.01);  // noisy
    w[i] = T(wd(g));
  }
  const A want = hamilton::align_vectors<T>(std::span<const Vector3<T>>(a),
                                            std::span<const Vector3<T>>(b), std::span<const T>(w));
  const A want1 =
      hamilton::align_vectors<T>(std::span<const Vector3<T>>(a), std::span<const Vector3<T>>(b));
  const auto same = [](const A& x, const A& y) {
    return std::memcmp(x.rotation.data(), y.rotation.data(), 4 * sizeof(T)) == 0 &&
           std::memcmp(&x.rssd, &y.rssd, sizeof(T)) == 0 &&
           std::memcmp(x.sensitivity.data(), y.sensitivity.data(), 9 * sizeof(T)) == 0;
  };
  std::vector<E3> ea(n), eb(n);
  std::array<E3, n> aa{}, ab{};
  M3X ma(3, Eigen::Index{n}), mb(3, Eigen::Index{n});
  for (std::size_t i = 0; i < n; ++i) {
    ea[i] = aa[i] = a[i].to_eigen();
    eb[i] = ab[i] = b[i].to_eigen();
    ma.col(Eigen::Index(i)) = ea[i];
    mb.col(Eigen::Index(i)) = eb[i];
  }
  CHECK(same(hamilton::align_vectors(ea, eb, w), want));
  CHECK(same(hamilton::align_vectors(ea, eb), want1));
  CHECK(same(hamilton::align_vectors(aa, ab, w), want));
  CHECK(same(hamilton::align_vectors(std::span<const E3>(ea), std::span<const E3>(eb), w), want));
  CHECK(same(hamilton::align_vectors(ma, mb, w), want));
  CHECK(same(hamilton::align_vectors(Eigen::Map<const M3X>(ma.data(), 3, Eigen::Index{n}),
                                     Eigen::Ref<const M3X>(mb), w),
             want));
  CHECK(same(hamilton::align_vectors(ma, eb, w), want));  // mixed forms
  CHECK(same(hamilton::align_vectors(a, b, w), want));    // hamilton vectors, no span
  // The scaled path (a weight beyond 2^(e/6)) through a container too.
  std::vector<T> big = w;
  big[3] = std::numeric_limits<T>::max() / 4;
  CHECK(same(hamilton::align_vectors(ma, mb, big),
             hamilton::align_vectors<T>(std::span<const Vector3<T>>(a),
                                        std::span<const Vector3<T>>(b), std::span<const T>(big))));
  // Independent check that the data is what it seems: the rotation found is q to the noise.
  CHECK(test::rotation_diff(want.rotation, q) < 0.05);
}
