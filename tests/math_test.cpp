// Accuracy of hamilton's constexpr math against the standard library, the oracle.
//
// The constexpr implementations (hamilton::math::detail::*_ce) are called here at run
// time; the same functions are also evaluated at compile time below and the two results
// are required to be identical, so what is measured is what static_asserts see.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <hamilton/math.hpp>

#include "support.hpp"

namespace hm = hamilton::math;
namespace hd = hamilton::math::detail;

namespace {

// Random finite values whose binary exponent is uniform in [lo_exp, hi_exp): every
// magnitude is visited, not just those near 1.
template <class T>
T log_uniform(std::mt19937_64& g, int lo_exp, int hi_exp) {
  std::uniform_int_distribution<int> e(lo_exp, hi_exp - 1);
  std::uniform_real_distribution<long double> m(0.5L, 1.0L);
  std::bernoulli_distribution neg(0.5);
  const long double v = std::ldexp(m(g), e(g));
  return static_cast<T>(neg(g) ? -v : v);
}

struct MaxError {
  long double ulps = 0;
  long double at = 0;
  long long count = 0;
  long long identical = 0;
  // Percentage of results bit-identical to std:: (the rest differ by the reported ulps).
  [[nodiscard]] double same() const {
    return count ? 100.0 * static_cast<double>(identical) / static_cast<double>(count) : 0.0;
  }
  void add(long double err, long double x) {
    ++count;
    if (err == 0) ++identical;
    if (err > ulps) {
      ulps = err;
      at = x;
    }
  }
};

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  return "long double";
}

constexpr int cases = 100000;

}  // namespace

TEMPLATE_TEST_CASE("constexpr sqrt is correctly rounded over the whole finite range", "[math]",
                   float, double, long double) {
  using T = TestType;
  auto g = test::rng(1);
  MaxError err;
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent;
  for (int i = 0; i < cases; ++i) {
    const T x = std::fabs(log_uniform<T>(g, lo, hi));
    err.add(test::ulp_distance(hd::sqrt_ce(x), std::sqrt(x)), x);
  }
  std::printf("sqrt  %-11s max error vs std: %.3Lf ulp (at %Lg)\n", type_name<T>(), err.ulps,
              err.at);
  CHECK(err.ulps <= 1.0L);
  CHECK(err.ulps == 0.0L);  // correctly rounded, as std::sqrt is by IEEE 754

  CHECK(hd::sqrt_ce(T(0)) == T(0));
  CHECK(std::signbit(hd::sqrt_ce(T(-0.0))));
  CHECK(std::isnan(hd::sqrt_ce(T(-1))));
  CHECK(std::isnan(hd::sqrt_ce(std::numeric_limits<T>::quiet_NaN())));
  CHECK(hd::sqrt_ce(std::numeric_limits<T>::infinity()) == std::numeric_limits<T>::infinity());
  CHECK(hd::sqrt_ce(std::numeric_limits<T>::denorm_min()) ==
        std::sqrt(std::numeric_limits<T>::denorm_min()));
  CHECK(hd::sqrt_ce(std::numeric_limits<T>::max()) == std::sqrt(std::numeric_limits<T>::max()));
  CHECK(hd::sqrt_ce(T(4)) == T(2));
}

// The hardest cases for rounding a wider approximation: for odd k, x = 1 + k eps is the
// square of the midpoint 1 + k eps/2 less (k eps/2)^2, so sqrt(x) lies within k^2 eps^2/8
// of a midpoint, where an approximation good to the wider format's precision alone may
// round either way (likewise 4 - 2k eps, below the midpoint 2 - k eps/2); also 2 + 2k eps
// (not near midpoints) and scalings by powers of 4.
TEMPLATE_TEST_CASE("constexpr sqrt is correctly rounded next to midpoints", "[math]", float, double,
                   long double) {
  using T = TestType;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  int wrong = 0;
  for (int k = 1; k < 2000; k += 2) {
    const T xs[4] = {T(1) + T(k) * eps, T(4) - T(2 * k) * eps, T(2) + T(2 * k) * eps,
                     (T(1) + T(k) * eps) * T(1024)};
    for (const T x : xs) {
      for (const T scale : {T(1), T(0x1p-60), T(0x1p60)}) {
        const T xv = x * scale;
        if (hd::sqrt_ce(xv) != std::sqrt(xv)) ++wrong;
      }
    }
  }
  CHECK(wrong == 0);
}

TEMPLATE_TEST_CASE("constexpr sin and cos are within 1 ulp of std for every finite argument",
                   "[math]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(2);
  MaxError es_small, ec_small, es_wide, ec_wide;
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent;
  for (int i = 0; i < cases; ++i) {
    // |x| < 2^20 (about 1e6), where angles live, and the whole finite range.
    const T a = log_uniform<T>(g, -30, 20);
    es_small.add(test::ulp_distance(hd::sin_ce(a), std::sin(a)), a);
    ec_small.add(test::ulp_distance(hd::cos_ce(a), std::cos(a)), a);
    const T b = log_uniform<T>(g, lo, hi);
    es_wide.add(test::ulp_distance(hd::sin_ce(b), std::sin(b)), b);
    ec_wide.add(test::ulp_distance(hd::cos_ce(b), std::cos(b)), b);
  }
  std::printf(
      "sin   %-11s max error vs std: %.3Lf ulp for |x| < 2^20, %.3Lf ulp over all"
      " (identical: %.2f%%, %.2f%%)\n",
      type_name<T>(), es_small.ulps, es_wide.ulps, es_small.same(), es_wide.same());
  std::printf(
      "cos   %-11s max error vs std: %.3Lf ulp for |x| < 2^20, %.3Lf ulp over all"
      " (identical: %.2f%%, %.2f%%)\n",
      type_name<T>(), ec_small.ulps, ec_wide.ulps, ec_small.same(), ec_wide.same());
  CHECK(es_small.ulps <= 1.0L);
  CHECK(ec_small.ulps <= 1.0L);
  CHECK(es_wide.ulps <= 1.0L);
  CHECK(ec_wide.ulps <= 1.0L);

  // The short paths of float and double (|x| < 2^20) against the long double functions:
  // within half an ulp plus 2^-8 (the short paths' own 2^-9 and the reference's error).
  if constexpr (hd::has_short_ce_path<T>) {
    auto g2 = test::rng(3);
    long double worst = 0;
    const auto ulps_from = [](T got, long double want) {
      const long double ulp =
          std::ldexp(1.0L, std::ilogb(want) - std::numeric_limits<T>::digits + 1);
      return std::fabs(static_cast<long double>(got) - want) / ulp;
    };
    for (int i = 0; i < cases; ++i) {
      const T a = log_uniform<T>(g2, -30, 20);
      const long double al = a;
      worst = std::max(
          {worst, ulps_from(hd::sin_ce(a), std::sin(al)), ulps_from(hd::cos_ce(a), std::cos(al))});
    }
    std::printf("sin, cos %-8s short path vs long double: max %.4Lf ulp\n", type_name<T>(), worst);
    CHECK(worst <= 0.5L + 1.0L / 256);
  }

  // Arguments next to multiples of pi/2, where reduction cancels the most.
  const T pi = hm::pi<T>;
  for (int k = 1; k < 2000; ++k) {
    const T x = static_cast<T>(k) * pi / T(2);
    CHECK(test::ulp_distance(hd::sin_ce(x), std::sin(x)) <= 1.0L);
    CHECK(test::ulp_distance(hd::cos_ce(x), std::cos(x)) <= 1.0L);
  }
  // Special values, as std: sin keeps the sign of zero; NaN for NaN and infinities.
  CHECK(hd::sin_ce(T(0)) == T(0));
  CHECK(std::signbit(hd::sin_ce(T(-0.0))));
  CHECK(hd::cos_ce(T(0)) == T(1));
  CHECK(hd::cos_ce(T(-0.0)) == T(1));
  // The largest arguments use the last words of the 2/pi table.
  for (const T big : {std::numeric_limits<T>::max(), -std::numeric_limits<T>::max(),
                      std::numeric_limits<T>::max() / T(3), T(1e30)}) {
    INFO("x = " << big);
    CHECK(test::ulp_distance(hd::sin_ce(big), std::sin(big)) <= 1.0L);
    CHECK(test::ulp_distance(hd::cos_ce(big), std::cos(big)) <= 1.0L);
  }
  // sin_cos gives the same as sin and cos, for every reduction path.
  for (const T x : {T(0.5), T(-2), T(1e3), T(1e15), std::numeric_limits<T>::max()}) {
    const auto sc = hd::sin_cos_ce(x);
    CHECK(sc.sin == hd::sin_ce(x));
    CHECK(sc.cos == hd::cos_ce(x));
  }
  const T tiny = std::numeric_limits<T>::denorm_min();
  CHECK(hd::sin_ce(tiny) == tiny);
  CHECK(hd::cos_ce(tiny) == T(1));
  CHECK(std::isnan(hd::sin_ce(std::numeric_limits<T>::infinity())));
  CHECK(std::isnan(hd::cos_ce(-std::numeric_limits<T>::infinity())));
  CHECK(std::isnan(hd::sin_ce(std::numeric_limits<T>::quiet_NaN())));
  CHECK(std::isnan(hd::cos_ce(std::numeric_limits<T>::quiet_NaN())));
}

TEMPLATE_TEST_CASE("constexpr atan2 is within 1 ulp of std and follows its rules for zeros",
                   "[math]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(3);
  MaxError near, wide;
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent;
  for (int i = 0; i < cases; ++i) {
    const T y = log_uniform<T>(g, -20, 20), x = log_uniform<T>(g, -20, 20);
    near.add(test::ulp_distance(hd::atan2_ce(y, x), std::atan2(y, x)), y / x);
    const T yw = log_uniform<T>(g, lo, hi), xw = log_uniform<T>(g, lo, hi);
    wide.add(test::ulp_distance(hd::atan2_ce(yw, xw), std::atan2(yw, xw)), yw / xw);
  }
  std::printf(
      "atan2 %-11s max error vs std: %.3Lf ulp for |x|,|y| in [2^-20, 2^20], %.3Lf ulp"
      " over all (identical: %.2f%%, %.2f%%)\n",
      type_name<T>(), near.ulps, wide.ulps, near.same(), wide.same());
  // With a binary128 long double (aarch64) the measured difference from glibc's atan2l
  // reaches 2 ulp (docs/accuracy.md); every other type and target: 1 ulp.
  const long double bound = std::numeric_limits<T>::digits == 113 ? 2.0L : 1.0L;
  CHECK(near.ulps <= bound);
  CHECK(wide.ulps <= bound);

  // Every combination of signed zeros, infinities and ordinary values: same value and
  // same sign as std::atan2.
  const T inf = std::numeric_limits<T>::infinity();
  const T specials[] = {T(0),
                        T(-0.0),
                        T(1),
                        T(-1),
                        T(3),
                        T(-3),
                        inf,
                        -inf,
                        std::numeric_limits<T>::denorm_min(),
                        std::numeric_limits<T>::max()};
  for (const T y : specials) {
    for (const T x : specials) {
      const T got = hd::atan2_ce(y, x);
      const T want = std::atan2(y, x);
      INFO("atan2(" << y << ", " << x << ") = " << got << ", std: " << want);
      CHECK(test::ulp_distance(got, want) <= 1.0L);
      CHECK(std::signbit(got) == std::signbit(want));
    }
  }
  CHECK(std::isnan(hd::atan2_ce(std::numeric_limits<T>::quiet_NaN(), T(1))));
  CHECK(std::isnan(hd::atan2_ce(T(1), std::numeric_limits<T>::quiet_NaN())));
}

TEMPLATE_TEST_CASE("constexpr exp and log are within 1 ulp of std over their whole range", "[math]",
                   float, double, long double) {
  using T = TestType;
  auto g = test::rng(4);
  MaxError ee, el;
  std::uniform_real_distribution<long double> u(-1.0L, 1.0L);
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent;
  // exp over (-range, range) where range covers overflow and the subnormal results.
  const long double range = static_cast<long double>(hi - lo) * 0.6931471805599453L / 2;
  for (int i = 0; i < cases; ++i) {
    const T x = static_cast<T>(i % 2 == 0 ? u(g) * range : u(g) * 8);
    ee.add(test::ulp_distance(hd::exp_ce(x), std::exp(x)), x);
    const T y = std::fabs(log_uniform<T>(g, lo, hi));
    el.add(test::ulp_distance(hd::log_ce(y), std::log(y)), y);
  }
  std::printf("exp   %-11s max error vs std: %.3Lf ulp (identical: %.2f%%)\n", type_name<T>(),
              ee.ulps, ee.same());
  std::printf("log   %-11s max error vs std: %.3Lf ulp (identical: %.2f%%)\n", type_name<T>(),
              el.ulps, el.same());
  CHECK(ee.ulps <= 1.0L);
  CHECK(el.ulps <= 1.0L);
  const T inf = std::numeric_limits<T>::infinity();
  CHECK(hd::exp_ce(T(0)) == T(1));
  CHECK(hd::exp_ce(inf) == inf);
  CHECK(hd::exp_ce(-inf) == T(0));
  CHECK(hd::exp_ce(T(1e6)) == inf);
  CHECK(hd::exp_ce(T(-1e6)) == T(0));
  CHECK(std::isnan(hd::exp_ce(std::numeric_limits<T>::quiet_NaN())));
  CHECK(hd::log_ce(T(1)) == T(0));
  CHECK(hd::log_ce(T(0)) == -inf);
  CHECK(hd::log_ce(inf) == inf);
  CHECK(std::isnan(hd::log_ce(T(-1))));
  CHECK(test::ulp_distance(hd::log_ce(std::numeric_limits<T>::denorm_min()),
                           std::log(std::numeric_limits<T>::denorm_min())) <= 1.0L);
  CHECK(test::ulp_distance(hd::log_ce(std::numeric_limits<T>::max()),
                           std::log(std::numeric_limits<T>::max())) <= 1.0L);
  // log(exp(x)) == x to a few ulp where exp is well conditioned.
  for (const T x : {T(0.5), T(-3), T(20)}) {
    CHECK(test::ulp_distance(hd::log_ce(hd::exp_ce(x)), x) <= 2.0L);
  }
}

namespace {
// Inputs evaluated both at compile time and at run time, for each scalar type.
template <class T>
constexpr std::array<T, 12> probe = {T(0),
                                     T(1e-30),
                                     T(1e-8),
                                     T(0.5),
                                     T(0.7853981633974483),
                                     T(1),
                                     T(2.5),
                                     T(-3.141592653589793),
                                     T(10),
                                     T(12345.678),
                                     T(-1e22),
                                     T(1e30)};

template <class T>
constexpr auto probe_results = [] {
  std::array<T, 7 * probe<T>.size()> out{};
  for (std::size_t i = 0; i < probe<T>.size(); ++i) {
    const T x = probe<T>[i];
    out[5 * i] = hm::sin(x);
    out[5 * i + 1] = hm::cos(x);
    out[5 * i + 2] = hm::sqrt(x < 0 ? -x : x);
    out[5 * i + 3] = hm::atan2(x, T(0.75));
    out[5 * i + 4] = hm::sin_cos(x).cos;
    out[5 * probe<T>.size() + i] = hm::exp(x < T(20) ? x : T(20));
    out[6 * probe<T>.size() + i] = hm::log(x < 0 ? -x : (x == 0 ? T(1) : x));
  }
  return out;
}();
}  // namespace

TEMPLATE_TEST_CASE("constexpr math at compile time is within 1 ulp of std at run time", "[math]",
                   float, double, long double) {
  using T = TestType;
  const auto& results = probe_results<T>;
  for (std::size_t i = 0; i < probe<T>.size(); ++i) {
    const T x = probe<T>[i];
    INFO("x = " << x);
    // The run-time path of hamilton::math is std:: itself.
    CHECK(test::ulp_distance(results[5 * i], hm::sin(x)) <= 1.0L);
    CHECK(test::ulp_distance(results[5 * i + 1], hm::cos(x)) <= 1.0L);
    CHECK(results[5 * i + 2] == hm::sqrt(std::fabs(x)));  // both correctly rounded
    CHECK(test::ulp_distance(results[5 * i + 3], hm::atan2(x, T(0.75))) <= 1.0L);
    CHECK(results[5 * i + 4] == results[5 * i + 1]);
    const T xe = x < T(20) ? x : T(20);
    const T xl = x < 0 ? -x : (x == 0 ? T(1) : x);
    CHECK(test::ulp_distance(results[5 * probe<T>.size() + i], hm::exp(xe)) <= 1.0L);
    CHECK(test::ulp_distance(results[6 * probe<T>.size() + i], hm::log(xl)) <= 1.0L);
    // The same implementation called at run time gives the identical result (the tests
    // above measure it at run time, so this shows they measure what constexpr sees).
    CHECK(results[5 * i] == hd::sin_ce(x));
    CHECK(results[5 * i + 3] == hd::atan2_ce(x, T(0.75)));
  }
}

TEST_CASE("abs and copysign handle signed zeros", "[math]") {
  static_assert(hm::abs(-2.5) == 2.5);
  static_assert(hm::copysign(2.0f, -0.0f) == -2.0f);
  CHECK(!std::signbit(hm::abs(-0.0)));
  CHECK(std::signbit(hm::copysign(0.0L, -1.0L)));
  volatile double minus_zero = -0.0;
  CHECK(!std::signbit(hm::abs(static_cast<double>(minus_zero))));
}
