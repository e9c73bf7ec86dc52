// Automatic differentiation through hamilton: the smooth operations instantiated with
// Eigen's AutoDiffScalar give derivatives that agree with central finite differences of
// the same operations evaluated in long double (an independent truth: no derivative code
// is shared). The points include the identity and angles below the series thresholds
// (1.2e-4 rad for double), where a series branch computed from |v| instead of |v|^2 would
// give NaN or zero derivatives.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>  // needs Eigen/Core first

#include <hamilton/hamilton.hpp>

#include "support.hpp"

namespace {

using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

template <std::size_t N>
using Point = std::array<double, N>;

// An operation as a generic callable from N scalars to M scalars.
template <std::size_t M, class S>
using Out = std::array<S, M>;

// The Jacobian (M x N, row-major) by forward-mode autodiff in double.
template <std::size_t M, std::size_t N, class F>
std::array<double, M * N> jacobian_ad(const F& f, const Point<N>& x) {
  std::array<AD, N> ax;
  for (std::size_t i = 0; i < N; ++i) ax[i] = AD(x[i], static_cast<int>(N), static_cast<int>(i));
  const Out<M, AD> y = f(ax);
  std::array<double, M * N> j{};
  for (std::size_t r = 0; r < M; ++r) {
    const Eigen::VectorXd& d = y[r].derivatives();
    for (std::size_t c = 0; c < N; ++c) {
      // An output that does not depend on any input may carry an empty derivative vector.
      j[r * N + c] = d.size() == 0 ? 0.0 : d[static_cast<Eigen::Index>(c)];
    }
  }
  return j;
}

// The Jacobian by central differences of the long-double instantiation: truncation
// error O(h^2) = 1e-14 and rounding 1e-19 / h = 1e-12 for h = 1e-7.
template <std::size_t M, std::size_t N, class F>
std::array<double, M * N> jacobian_fd(const F& f, const Point<N>& x) {
  constexpr long double h = 1e-7L;
  std::array<double, M * N> j{};
  for (std::size_t c = 0; c < N; ++c) {
    std::array<long double, N> xp, xm;
    for (std::size_t i = 0; i < N; ++i) xp[i] = xm[i] = x[i];
    xp[c] += h;
    xm[c] -= h;
    const Out<M, long double> yp = f(xp);
    const Out<M, long double> ym = f(xm);
    for (std::size_t r = 0; r < M; ++r)
      j[r * N + c] = static_cast<double>((yp[r] - ym[r]) / (2 * h));
  }
  return j;
}

// Every entry agrees to 1e-8 (the finite differences are good to about 1e-12 here; an
// autodiff bug, a zeroed or NaN derivative, is off by O(1)). Prints the worst entry.
template <std::size_t M, std::size_t N, class F>
void check_jacobian(const char* name, const F& f, const Point<N>& x) {
  const auto ad = jacobian_ad<M, N>(f, x);
  const auto fd = jacobian_fd<M, N>(f, x);
  double worst = 0;
  double largest = 0;
  for (std::size_t k = 0; k < M * N; ++k) {
    INFO(name << ": entry (" << k / N << ", " << k % N << ") autodiff " << ad[k]
              << ", finite differences " << fd[k]);
    REQUIRE(std::isfinite(ad[k]));
    REQUIRE(std::abs(ad[k] - fd[k]) <= 1e-8 * (1 + std::abs(fd[k])));
    worst = std::fmax(worst, std::abs(ad[k] - fd[k]));
    largest = std::fmax(largest, std::abs(fd[k]));
  }
  // A Jacobian that is all zero would agree with a broken one that is all zero too.
  REQUIRE(largest > 1e-3);
  std::printf("%-34s max |autodiff - finite differences| = %.1e\n", name, worst);
}

template <class S>
Vector3<S> vec(const S* p) {
  return Vector3<S>(p[0], p[1], p[2]);
}
template <class S>
Out<4, S> wxyz(const Quaternion<S>& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}
template <class S>
Out<3, S> xyz(const Vector3<S>& v) {
  return {v.x(), v.y(), v.z()};
}

// The operations under test, each a function of a flat array of scalars.
const auto from_rotation_vector = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  return wxyz<S>(hamilton::from_rotation_vector<S>(vec(&x[0])).quaternion());
};
const auto to_rotation_vector = [](const auto& x) {  // of the normalised quaternion
  using S = std::decay_t<decltype(x[0])>;
  return xyz<S>(
      hamilton::to_rotation_vector(UnitQuaternion<S>(Quaternion<S>(x[0], x[1], x[2], x[3]))));
};
const auto compose = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  const auto a = hamilton::from_rotation_vector<S>(vec(&x[0]));
  const auto b = hamilton::from_rotation_vector<S>(vec(&x[3]));
  return wxyz<S>((a * b).quaternion());
};
const auto rotate = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  return xyz<S>(hamilton::from_rotation_vector<S>(vec(&x[0])).rotate(vec(&x[3])));
};
const auto to_matrix = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  const auto m = hamilton::from_rotation_vector<S>(vec(&x[0])).to_matrix();
  Out<9, S> out;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
  return out;
};
const auto quaternion_exp = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  return wxyz<S>(hamilton::exp(Quaternion<S>(x[0], x[1], x[2], x[3])));
};
const auto quaternion_log = [](const auto& x) {
  using S = std::decay_t<decltype(x[0])>;
  return wxyz<S>(hamilton::log(Quaternion<S>(x[0], x[1], x[2], x[3])));
};
const auto slerp = [](const auto& x) {  // a, b as rotation vectors, then t
  using S = std::decay_t<decltype(x[0])>;
  const auto a = hamilton::from_rotation_vector<S>(vec(&x[0]));
  const auto b = hamilton::from_rotation_vector<S>(vec(&x[3]));
  return wxyz<S>(hamilton::slerp(a, b, x[6]).quaternion());
};

template <std::size_t N>
Point<N> random_point(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> g(0.0, scale);
  Point<N> p;
  for (double& v : p) v = g(rng);
  return p;
}

}  // namespace

TEST_CASE("from_rotation_vector differentiates at zero, at small angles and beyond", "[autodiff]") {
  check_jacobian<4, 3>("from_rotation_vector at 0", from_rotation_vector, Point<3>{0, 0, 0});
  check_jacobian<4, 3>("from_rotation_vector at 1e-9", from_rotation_vector,
                       Point<3>{1e-9, -2e-9, 3e-9});
  check_jacobian<4, 3>("from_rotation_vector at 1e-5", from_rotation_vector,
                       Point<3>{1e-5, 2e-5, -1e-5});
  auto rng = test::rng(901);
  for (int i = 0; i < 20; ++i)
    check_jacobian<4, 3>("from_rotation_vector random", from_rotation_vector,
                         random_point<3>(rng, 1.0));
}

TEST_CASE("to_rotation_vector differentiates at the identity and near it", "[autodiff]") {
  check_jacobian<3, 4>("to_rotation_vector at 1", to_rotation_vector, Point<4>{1, 0, 0, 0});
  check_jacobian<3, 4>("to_rotation_vector at 1 + 1e-9", to_rotation_vector,
                       Point<4>{1, 1e-9, 2e-9, -1e-9});
  check_jacobian<3, 4>("to_rotation_vector at 1 + 1e-5", to_rotation_vector,
                       Point<4>{1, 1e-5, 2e-5, -1e-5});
  auto rng = test::rng(902);
  for (int i = 0; i < 20; ++i) {
    Point<4> q = random_point<4>(rng, 1.0);
    q[0] = std::abs(q[0]) + 0.1;  // away from the w = 0 sheet change (v -> -v)
    check_jacobian<3, 4>("to_rotation_vector random", to_rotation_vector, q);
  }
}

TEST_CASE("compose, rotate and to_matrix differentiate at the identity and elsewhere",
          "[autodiff]") {
  check_jacobian<4, 6>("compose at identity", compose, Point<6>{0, 0, 0, 0, 0, 0});
  check_jacobian<3, 6>("rotate at identity", rotate, Point<6>{0, 0, 0, 1, 2, 3});
  check_jacobian<9, 3>("to_matrix at identity", to_matrix, Point<3>{0, 0, 0});
  check_jacobian<9, 3>("to_matrix at 1e-7", to_matrix, Point<3>{1e-7, 0, -1e-7});
  auto rng = test::rng(903);
  for (int i = 0; i < 20; ++i) {
    check_jacobian<4, 6>("compose random", compose, random_point<6>(rng, 1.0));
    check_jacobian<3, 6>("rotate random", rotate, random_point<6>(rng, 1.0));
    check_jacobian<9, 3>("to_matrix random", to_matrix, random_point<3>(rng, 1.0));
  }
}

TEST_CASE("quaternion exp and log differentiate at real quaternions and near them", "[autodiff]") {
  check_jacobian<4, 4>("exp at 0", quaternion_exp, Point<4>{0, 0, 0, 0});
  check_jacobian<4, 4>("exp at 0.5 + 1e-9 i", quaternion_exp, Point<4>{0.5, 1e-9, 0, 0});
  check_jacobian<4, 4>("exp at 1e-5 (i + j + k)", quaternion_exp, Point<4>{0, 1e-5, 1e-5, 1e-5});
  check_jacobian<4, 4>("log at 1", quaternion_log, Point<4>{1, 0, 0, 0});
  check_jacobian<4, 4>("log at 2 + 1e-9 k", quaternion_log, Point<4>{2, 0, 0, 1e-9});
  check_jacobian<4, 4>("log at 1 + 1e-5 j", quaternion_log, Point<4>{1, 0, 1e-5, 0});
  auto rng = test::rng(904);
  for (int i = 0; i < 20; ++i) {
    check_jacobian<4, 4>("exp random", quaternion_exp, random_point<4>(rng, 1.0));
    Point<4> q = random_point<4>(rng, 1.0);
    q[0] = std::abs(q[0]) + 0.1;  // away from the branch cut on the negative real axis
    check_jacobian<4, 4>("log random", quaternion_log, q);
  }
}

TEST_CASE("slerp differentiates in a, b and t, also for identical and nearby inputs",
          "[autodiff]") {
  check_jacobian<4, 7>("slerp a == b == 1", slerp, Point<7>{0, 0, 0, 0, 0, 0, 0.3});
  check_jacobian<4, 7>("slerp a == b", slerp, Point<7>{0.1, 0.2, 0.3, 0.1, 0.2, 0.3, 0.7});
  check_jacobian<4, 7>("slerp 1e-9 apart", slerp,
                       Point<7>{0.1, 0.2, 0.3, 0.1, 0.2, 0.3 + 1e-9, 0.4});
  check_jacobian<4, 7>("slerp 1e-5 apart", slerp,
                       Point<7>{0.1, 0.2, 0.3, 0.1, 0.2 + 1e-5, 0.3, 0.4});
  auto rng = test::rng(905);
  for (int i = 0; i < 20; ++i) {
    Point<7> x = random_point<7>(rng, 0.8);
    x[6] = std::abs(x[6]) + 0.05;  // t away from the exact ends 0 and 1 (returned as given)
    if (x[6] == 1.0) x[6] = 0.5;
    check_jacobian<4, 7>("slerp random", slerp, x);
  }
}
