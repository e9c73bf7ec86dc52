// The quaternion algebra: Hamilton's table, the algebraic identities, and the
// arithmetic operators, against hand-derived values and exact integer arithmetic.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <type_traits>

#include <Eigen/Geometry>
#include <hamilton/io.hpp>
#include <hamilton/quaternion.hpp>

#include "support.hpp"

using hamilton::Quaternion;

// Every member of every class template compiles for the three standard scalars.
template class hamilton::Quaternion<float>;
template class hamilton::Quaternion<double>;
template class hamilton::Quaternion<long double>;

namespace {

// Quaternions with small integer components: every product, sum and norm below is then
// computed exactly, so identities can be checked with ==. For float, |c| <= 20 keeps
// |ab|^2 = |a|^2 |b|^2 <= 1600^2 below 2^24.
template <class T>
Quaternion<T> random_integer_quaternion(std::mt19937_64& g) {
  constexpr int limit = std::is_same_v<T, float> ? 20 : 50;
  std::uniform_int_distribution<int> d(-limit, limit);
  return {static_cast<T>(d(g)), static_cast<T>(d(g)), static_cast<T>(d(g)), static_cast<T>(d(g))};
}

template <class T>
Quaternion<T> random_quaternion(std::mt19937_64& g) {
  std::uniform_real_distribution<T> d(T(-2), T(2));
  return {d(g), d(g), d(g), d(g)};
}

template <class T>
T max_abs_diff(const Quaternion<T>& a, const Quaternion<T>& b) {
  return std::fmax(std::fmax(std::fabs(a.w() - b.w()), std::fabs(a.x() - b.x())),
                   std::fmax(std::fabs(a.y() - b.y()), std::fabs(a.z() - b.z())));
}

}  // namespace

TEMPLATE_TEST_CASE("Hamilton's multiplication table holds: i^2 = j^2 = k^2 = ijk = -1",
                   "[quaternion]", float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const Q one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  CHECK(i * i == -one);
  CHECK(j * j == -one);
  CHECK(k * k == -one);
  CHECK(i * j * k == -one);
  CHECK(i * j == k);
  CHECK(j * k == i);
  CHECK(k * i == j);
  CHECK(j * i == -k);
  CHECK(k * j == -i);
  CHECK(i * k == -j);
  CHECK(one * i == i);
  CHECK(k * one == k);
}

TEMPLATE_TEST_CASE("the product is associative but not commutative", "[quaternion]", float, double,
                   long double) {
  using T = TestType;
  auto g = test::rng(10);
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_integer_quaternion<T>(g);
    const auto b = random_integer_quaternion<T>(g);
    const auto c = random_integer_quaternion<T>(g);
    CHECK((a * b) * c == a * (b * c));  // exact: integers below 2^24
    // ab - ba = 2 (va x vb): the commutator lives in the vector part.
    const auto comm = a * b - b * a;
    const auto cross = a.vec().cross(b.vec());
    CHECK(comm == Quaternion<T>(T(0), T(2) * cross));
  }
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_quaternion<T>(g), b = random_quaternion<T>(g),
               c = random_quaternion<T>(g);
    const T scale = a.norm() * b.norm() * c.norm();
    CHECK(max_abs_diff((a * b) * c, a * (b * c)) <= T(8) * test::eps<T> * scale);
  }
}

TEMPLATE_TEST_CASE("conj(ab) = conj(b) conj(a) and |ab| = |a||b|", "[quaternion]", float, double,
                   long double) {
  using T = TestType;
  auto g = test::rng(11);
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_integer_quaternion<T>(g);
    const auto b = random_integer_quaternion<T>(g);
    CHECK((a * b).conjugate() == b.conjugate() * a.conjugate());
    // Euler's four-square identity, exact on integers.
    CHECK((a * b).squared_norm() == a.squared_norm() * b.squared_norm());
  }
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_quaternion<T>(g), b = random_quaternion<T>(g);
    const T lhs = (a * b).norm(), rhs = a.norm() * b.norm();
    CHECK(std::fabs(lhs - rhs) <= T(4) * test::eps<T> * rhs);
  }
}

TEMPLATE_TEST_CASE("arithmetic operators give the hand-computed values", "[quaternion]", float,
                   double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const Q a{1, 2, 3, 4}, b{5, -6, 7, -8};
  CHECK(a + b == Q{6, -4, 10, -4});
  CHECK(a - b == Q{-4, 8, -4, 12});
  CHECK(-a == Q{-1, -2, -3, -4});
  CHECK(T(2) * a == Q{2, 4, 6, 8});
  CHECK(a * T(2) == Q{2, 4, 6, 8});
  CHECK(a / T(2) == Q{T(0.5), 1, T(1.5), 2});
  CHECK(a != b);
  CHECK(!(a != a));
  CHECK(hamilton::dot(a, b) == T(5 - 12 + 21 - 32));
  CHECK(a.conjugate() == Q{1, -2, -3, -4});
  CHECK(a.squared_norm() == T(30));
  // (1 + 2i + 3j + 4k)(5 - 6i + 7j - 8k), expanded by hand with ij = k, jk = i, ki = j:
  // w = 5 + 12 - 21 + 32, x = -6 + 10 - 24 - 28, y = 7 + 16 + 15 - 24, z = -8 + 14 + 18 + 20
  CHECK(a * b == Q{28, -48, 14, 44});
  Q c = a;
  c *= b;
  CHECK(c == a * b);
  c += a;
  c -= a;
  CHECK(c == a * b);
  CHECK(Q{} == Q{0, 0, 0, 0});
  CHECK(Q::identity() == Q{1, 0, 0, 0});
  CHECK(Q{T(2), hamilton::Vector3<T>{3, 4, 5}} == Q{2, 3, 4, 5});
}

TEMPLATE_TEST_CASE("storage is x, y, z, w and the named factories say which order they take",
                   "[quaternion]", float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const Q a{1, 2, 3, 4};  // w = 1
  CHECK(a.data()[0] == T(2));
  CHECK(a.data()[1] == T(3));
  CHECK(a.data()[2] == T(4));
  CHECK(a.data()[3] == T(1));
  CHECK(Q::from_wxyz(1, 2, 3, 4) == a);
  CHECK(Q::from_xyzw(2, 3, 4, 1) == a);
  const T wxyz[4] = {1, 2, 3, 4};
  const T xyzw[4] = {2, 3, 4, 1};
  CHECK(Q::from_wxyz(wxyz) == a);
  CHECK(Q::from_xyzw(xyzw) == a);
  Q b;
  b.w() = 1;
  b.x() = 2;
  b.y() = 3;
  b.z() = 4;
  CHECK(b == a);
}

TEMPLATE_TEST_CASE("q times its inverse is one, and the zero quaternion has no inverse",
                   "[quaternion]", float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  auto g = test::rng(12);
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_quaternion<T>(g);
    CHECK(max_abs_diff(a * a.inverse(), Q::identity()) <= T(4) * test::eps<T>);
    CHECK(max_abs_diff(a.inverse() * a, Q::identity()) <= T(4) * test::eps<T>);
  }
  const Q z = Q{}.inverse();
  CHECK(std::isnan(z.w()));
  CHECK(std::isnan(z.x()));
  // Extreme magnitudes: no overflow in |q|^2.
  const T big = std::numeric_limits<T>::max() / T(4);
  const Q huge{big, big, 0, 0};
  const Q hi = huge.inverse();
  CHECK(std::isfinite(hi.w()));
  CHECK(std::fabs(hi.w() * big * T(2) - T(1)) <= T(4) * test::eps<T>);
  const T small = std::numeric_limits<T>::denorm_min() * T(1 << 10);
  const Q tiny{small, 0, 0, 0};
  CHECK(std::isinf(tiny.inverse().w()));  // 1/small overflows, as it must
  const T sub = std::numeric_limits<T>::min() * T(1 << 4);
  CHECK(std::fabs(Q{sub, 0, 0, 0}.inverse().w() * sub - T(1)) <= T(2) * test::eps<T>);
}

TEMPLATE_TEST_CASE("norm neither overflows nor underflows, and propagates NaN", "[quaternion]",
                   float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  const T big = std::numeric_limits<T>::max() / T(2);
  // |(b, b, 0, 0)| = b sqrt(2), with sqrt(2) from long double: within 1 ulp.
  CHECK(test::ulp_distance(Q{big, big, 0, 0}.norm(),
                           static_cast<T>(static_cast<long double>(big) * std::sqrt(2.0L))) <= 1);
  const T d = std::numeric_limits<T>::denorm_min();
  CHECK(Q{0, T(3) * d, T(4) * d, 0}.norm() == T(5) * d);
  const T m = std::numeric_limits<T>::min();  // 3, 4, 12 -> 13; squares would underflow
  CHECK(std::fabs(Q{T(3) * m, T(4) * m, T(12) * m, 0}.norm() / m - T(13)) <=
        T(2) * T(13) * test::eps<T>);
  CHECK(Q{1, 2, 2, 4}.norm() == T(5));
  CHECK(std::isnan(Q{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0}.norm()));
  CHECK(std::isinf(Q{std::numeric_limits<T>::infinity(), 0, 0, 0}.norm()));
}

TEMPLATE_TEST_CASE("normalized gives a unit quaternion in the same direction", "[quaternion]",
                   float, double, long double) {
  using T = TestType;
  using Q = Quaternion<T>;
  auto g = test::rng(13);
  for (int n = 0; n < 1000; ++n) {
    const auto a = random_quaternion<T>(g);
    const auto u = a.normalized();
    CHECK(std::fabs(u.norm() - T(1)) <= T(2) * test::eps<T>);
    // u is a positive multiple of a: u * |a| == a
    CHECK(max_abs_diff(u * a.norm(), a) <= T(4) * test::eps<T> * a.norm());
  }
  CHECK(Q{}.normalized() == Q::identity());  // documented choice for zero
  CHECK(Q{0, 0, 3, 4}.normalized() == Q{0, 0, T(3) / T(5), T(4) / T(5)});
  const T big = std::numeric_limits<T>::max() / T(2);
  CHECK(Q{0, 0, big, 0}.normalized() == Q{0, 0, 1, 0});
  const T d = std::numeric_limits<T>::denorm_min();
  CHECK(Q{0, 0, 0, d}.normalized() == Q{0, 0, 0, 1});
  CHECK(std::isnan(Q{std::numeric_limits<T>::quiet_NaN(), 1, 0, 0}.normalized().w()));
  CHECK(std::isnan(Q{std::numeric_limits<T>::infinity(), 1, 0, 0}.normalized().w()));
}

TEMPLATE_TEST_CASE("the Hamilton product agrees with Eigen's quaternion product", "[quaternion]",
                   float, double) {
  using T = TestType;
  auto g = test::rng(14);
  for (int n = 0; n < 10000; ++n) {
    const auto a = random_quaternion<T>(g), b = random_quaternion<T>(g);
    const Quaternion<T> mine = a * b;
    const Quaternion<T> eigen(a.to_eigen() * b.to_eigen());
    CHECK(max_abs_diff(mine, eigen) <= T(4) * test::eps<T> * a.norm() * b.norm());
  }
}

TEST_CASE("quaternions print their components labelled", "[quaternion]") {
  std::ostringstream os;
  os << Quaternion<double>{1, 2, 3, 4};
  CHECK(os.str() == "(w=1, x=2, y=3, z=4)");
}
