// hamilton/batch.hpp: compose and rotate over structure-of-arrays views, rotate of many
// points by one rotation, and slerp, against the per-element operations (bit for bit) and
// the long-double reference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

#include "support.hpp"

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

// batch::compose and batch::rotate over structure-of-arrays views run the per-element
// operations' arithmetic in SIMD lanes: equal bit for bit (this target is built with
// -ffp-contract=off). 1037 elements: whole registers plus a scalar tail at every width.
TEMPLATE_TEST_CASE("batch::compose and batch::rotate on arrays equal the per-element operations",
                   "[rotation][batch][ieee]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(501);
  constexpr std::size_t n = 1037;
  std::vector<U> a, b;
  std::vector<Vector3<T>> p;
  std::uniform_real_distribution<double> u(-2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    a.push_back(test::random_unit_quaternion<U>(g));
    b.push_back(test::random_unit_quaternion<U>(g));
    p.push_back(Vector3<T>{T(u(g)), T(u(g)), T(u(g))});
  }
  // NaN and infinity propagate through the lanes as through the scalar code.
  a[5] = U::unchecked(Quaternion<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0));
  p[9] = Vector3<T>{std::numeric_limits<T>::infinity(), 0, 0};
  std::vector<T> aw(n), ax(n), ay(n), az(n), bw(n), bx(n), by(n), bz(n), rw(n), rx(n), ry(n), rz(n);
  const hamilton::batch::QuaternionArrays<T> av{aw.data(), ax.data(), ay.data(), az.data(), n};
  const hamilton::batch::QuaternionArrays<T> bv{bw.data(), bx.data(), by.data(), bz.data(), n};
  const hamilton::batch::QuaternionArrays<T> rv{rw.data(), rx.data(), ry.data(), rz.data(), n};
  hamilton::batch::to_arrays<T>(a, av);
  hamilton::batch::to_arrays<T>(b, bv);
  // Equal values with equal signs, or both NaN (long double has padding bytes, so no memcmp).
  const auto same = [](T x, T y) {
    return (x == y && std::signbit(x) == std::signbit(y)) || (std::isnan(x) && std::isnan(y));
  };
  std::vector<U> back(n);
  hamilton::batch::from_arrays<T>(av, back);
  CHECK(std::equal(back.begin(), back.end(), a.begin(), [&](const U& x, const U& y) {
    return same(x.w(), y.w()) && same(x.x(), y.x()) && same(x.y(), y.y()) && same(x.z(), y.z());
  }));

  hamilton::batch::compose<T>(av, bv, rv);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const U want = a[i] * b[i];
    if (!(same(rw[i], want.w()) && same(rx[i], want.x()) && same(ry[i], want.y()) &&
          same(rz[i], want.z()))) {
      ++mismatches;
      UNSCOPED_INFO("compose element " << i);
    }
  }
  CHECK(mismatches == 0);
  CHECK(std::isnan(rw[5]));

  std::vector<T> px(n), py(n), pz(n), ox(n), oy(n), oz(n);
  for (std::size_t i = 0; i < n; ++i) px[i] = p[i][0], py[i] = p[i][1], pz[i] = p[i][2];
  const hamilton::batch::Vector3Arrays<T> pv{px.data(), py.data(), pz.data(), n};
  const hamilton::batch::Vector3Arrays<T> ov{ox.data(), oy.data(), oz.data(), n};
  hamilton::batch::rotate<T>(av, pv, ov);
  mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3<T> want = a[i].rotate(p[i]);
    if (!(same(ox[i], want[0]) && same(oy[i], want[1]) && same(oz[i], want[2]))) {
      ++mismatches;
      UNSCOPED_INFO("rotate element " << i);
    }
  }
  CHECK(mismatches == 0);

  // In place (out = a, out = p), and only the common length is written.
  hamilton::batch::compose<T>(av, bv, av);
  CHECK((same(aw[100], rw[100]) && same(az[1036], rz[1036])));
  hamilton::batch::rotate<T>(hamilton::batch::QuaternionArrays<const T>{rv.w, rv.x, rv.y, rv.z, n},
                             pv, pv);
  const Vector3<T> want = (a[100] * b[100]).rotate(p[100]);
  CHECK((same(px[100], want[0]) && same(pz[100], want[2])));
  std::vector<T> sw(n, T(7)), sx(n, T(7)), sy(n, T(7)), sz(n, T(7));
  hamilton::batch::compose<T>(
      bv, bv, hamilton::batch::QuaternionArrays<T>{sw.data(), sx.data(), sy.data(), sz.data(), 0});
  CHECK((sw[0] == T(7) && sz[0] == T(7)));
}

// One rotation, many points: quaternion form below the threshold, matrix form from it on.
// Both against the long-double reference, within a few ulp of the point's scale.
TEMPLATE_TEST_CASE("batch::rotate of many points by one rotation, either form, is accurate",
                   "[rotation][batch]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(502);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{3},
                              std::size_t{17}, std::size_t{1000}}) {
    const U q = test::random_unit_quaternion<U>(g);
    std::vector<Vector3<T>> p(n), out(n + 1, Vector3<T>{T(9), T(9), T(9)});
    for (auto& v : p) v = Vector3<T>{T(u(g)), T(u(g)), T(u(g))};
    hamilton::batch::rotate<T>(q, p, std::span<Vector3<T>>(out).first(n));
    CHECK(out[n] == Vector3<T>{T(9), T(9), T(9)});  // nothing past the common length
    long double worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const test::RefQuat rq{q.w(), q.x(), q.y(), q.z()};
      const long double pl[3] = {p[i][0], p[i][1], p[i][2]};
      long double ref[3];
      test::ref_rotate(rq, pl, ref);
      for (std::size_t k = 0; k < 3; ++k) worst = std::fmax(worst, std::fabs(out[i][k] - ref[k]));
      if (n < hamilton::batch::rotate_matrix_threshold && test::ieee) {
        CHECK(out[i] == q.rotate(p[i]));
      }
    }
    INFO("n = " << n << ", worst error " << worst / test::eps<T> << " eps");
    CHECK(worst <= 6 * test::eps<T>);  // |p| <= sqrt(3): a few roundings of that scale
    // In place.
    std::vector<Vector3<T>> inplace = p;
    hamilton::batch::rotate<T>(q, inplace, inplace);
    CHECK(std::equal(inplace.begin(), inplace.end(), out.begin()));
  }
}

// ---------------------------------------------------------------------------------------
// batch::slerp.

// batch::slerp is slerp, element for element and bit for bit (this target is built with
// -ffp-contract=off, as the header's comment requires for that), over a length that is
// no multiple of any register width, with every input the vector kernel hands back to
// slerp mixed in at random positions: the ends, t outside [0, 1], NaN t, b = a, b = -a,
// gaps too small for the plain norm, NaN components.
TEMPLATE_TEST_CASE("batch::slerp equals slerp bit for bit, special inputs included",
                   "[interpolation][batch][ieee]", float, double, long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  auto g = test::rng(70);
  std::uniform_real_distribution<double> tdist(0.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 15);
  const std::size_t n = 1037;
  std::vector<U> a(n), b(n), out(n);
  std::vector<T> t(n);
  int special = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    b[i] = test::random_unit_quaternion<UnitQuaternion<T>>(g);
    t[i] = static_cast<T>(tdist(g));
    switch (kind(g)) {
      case 0:
        t[i] = T(0);
        break;
      case 1:
        t[i] = T(1);
        break;
      case 2:
        t[i] = T(-0.5);
        break;
      case 3:
        t[i] = T(1.5);
        break;
      case 4:
        t[i] = std::numeric_limits<T>::quiet_NaN();
        break;
      case 5:
        b[i] = a[i];
        break;
      case 6:
        b[i] = -a[i];
        break;
      case 7:
        b[i] = a[i] * U::from_axis_angle(Vector3<T>{0, 0, 1}, static_cast<T>(1e-30L));
        break;
      case 8:
        b[i] = U::unchecked(Quaternion<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 0});
        break;
      default:
        continue;
    }
    ++special;
  }
  hamilton::batch::slerp<T>(a, b, t, out);
  int mismatches = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const U want = hamilton::slerp(a[i], b[i], t[i]);
    const bool same = std::memcmp(&want, &out[i], sizeof want) == 0;
    if (!same) {
      ++mismatches;
      INFO("element " << i << ": a " << a[i] << " b " << b[i] << " t " << t[i] << " batch "
                      << out[i] << " slerp " << want);
      CHECK(same);
    }
  }
  CHECK(mismatches == 0);
  CHECK(special > 100);  // the special inputs really were exercised
  // In place: out may be a (or b).
  std::vector<U> in_place = a;
  hamilton::batch::slerp<T>(in_place, b, t, in_place);
  CHECK(std::memcmp(in_place.data(), out.data(), n * sizeof(U)) == 0);
  // Spans of different lengths: only the common length is written.
  std::vector<U> short_out(5, U{});
  hamilton::batch::slerp<T>(a, b, std::span<const T>(t).first(3), short_out);
  CHECK(std::memcmp(short_out.data(), out.data(), 3 * sizeof(U)) == 0);
  CHECK(short_out[3] == U{});
  CHECK(short_out[4] == U{});
}

// ---------------------------------------------------------------------------------------
// Containers (docs/reference.md, "Containers"): Eigen ranges and matrices, read and written
// where they are, give the span overloads' results bit for bit.

namespace {
// Bitwise equality of n values of T (float and double have no padding).
template <class T>
bool same_bits(const T* a, const T* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(T)) == 0;
}
}  // namespace

TEMPLATE_TEST_CASE("batch::rotate of Eigen containers equals the span form, bit for bit",
                   "[rotation][batch][containers][ieee]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using E3 = Eigen::Matrix<T, 3, 1>;
  using M3X = Eigen::Matrix<T, 3, Eigen::Dynamic>;
  auto g = test::rng(503);
  std::uniform_real_distribution<double> u(-1, 1);
  // Below the matrix threshold (quaternion form) and above it (matrix form, whole SIMD
  // registers and a tail).
  for (const std::size_t n : {std::size_t{3}, std::size_t{1001}}) {
    INFO("n = " << n);
    const U q = test::random_unit_quaternion<U>(g);
    std::vector<Vector3<T>> hp(n), want(n);
    for (auto& v : hp) v = Vector3<T>{T(u(g)), T(u(g)), T(u(g))};
    hamilton::batch::rotate<T>(q, std::span<const Vector3<T>>(hp), std::span<Vector3<T>>(want));
    M3X p0(3, static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) p0.col(static_cast<Eigen::Index>(i)) = hp[i].to_eigen();
    const auto matches = [&](const T* data, std::size_t stride) {
      std::size_t bad = 0;
      for (std::size_t i = 0; i < n; ++i) bad += !same_bits(data + i * stride, want[i].data(), 3);
      return bad;
    };
    // std::vector<Eigen vector>, out of place and in place, and std::span of them.
    std::vector<E3> ev(n), eo(n);
    for (std::size_t i = 0; i < n; ++i) ev[i] = hp[i].to_eigen();
    hamilton::batch::rotate(q, ev, eo);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad += !same_bits(eo[i].data(), want[i].data(), 3);
    CHECK(bad == 0);
    hamilton::batch::rotate(q, std::span<E3>(ev));
    bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad += !same_bits(ev[i].data(), want[i].data(), 3);
    CHECK(bad == 0);
    // A std::vector of hamilton vectors, without a span written out.
    std::vector<Vector3<T>> ho(n);
    hamilton::batch::rotate(q, hp, ho);
    CHECK(ho == want);
    // Matrix3X in place, out of place, through a Map, a Ref and a block of a taller matrix.
    M3X p = p0;
    hamilton::batch::rotate(q, p);
    CHECK(matches(p.data(), 3) == 0);
    M3X out(3, static_cast<Eigen::Index>(n));
    hamilton::batch::rotate(q, p0, out);
    CHECK(matches(out.data(), 3) == 0);
    std::vector<T> buffer(p0.data(), p0.data() + 3 * n);
    hamilton::batch::rotate(q, Eigen::Map<M3X>(buffer.data(), 3, static_cast<Eigen::Index>(n)));
    CHECK(matches(buffer.data(), 3) == 0);
    const Eigen::Ref<const M3X> ref(p0);
    M3X out2(3, static_cast<Eigen::Index>(n));
    hamilton::batch::rotate(q, ref, Eigen::Ref<M3X>(out2));
    CHECK(matches(out2.data(), 3) == 0);
    Eigen::Matrix<T, 6, Eigen::Dynamic> tall =
        Eigen::Matrix<T, 6, Eigen::Dynamic>::Zero(6, static_cast<Eigen::Index>(n));
    tall.template topRows<3>() = p0;
    hamilton::batch::rotate(q, tall.template topRows<3>());  // columns 6 scalars apart
    CHECK(matches(tall.data(), 6) == 0);
    CHECK(tall.template bottomRows<3>().isZero(0));  // the other rows untouched
    // Independent truth: Eigen's own R * P, to a few ulp of the points' scale (|p| < 2).
    const M3X eigen = q.to_eigen().toRotationMatrix() * p0;
    CHECK((eigen - p).cwiseAbs().maxCoeff() <= 8 * test::eps<T>);
  }
  // std::array of Eigen vectors, and nothing past the common length is written.
  const U q = test::random_unit_quaternion<U>(g);
  std::array<E3, 6> a{};
  std::array<Vector3<T>, 6> ha{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    ha[i] = Vector3<T>{T(u(g)), T(u(g)), T(u(g))};
    a[i] = ha[i].to_eigen();
  }
  std::array<Vector3<T>, 6> want{};
  hamilton::batch::rotate<T>(q, ha, want);
  std::array<E3, 7> ao{};
  ao[6] = E3(T(9), T(9), T(9));
  hamilton::batch::rotate(q, a, ao);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(same_bits(ao[i].data(), want[i].data(), 3));
  CHECK(ao[6] == E3(T(9), T(9), T(9)));
}

TEMPLATE_TEST_CASE("batch::slerp of Eigen quaternions equals the span form, bit for bit",
                   "[interpolation][batch][containers][ieee]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  using EQ = Eigen::Quaternion<T>;
  auto g = test::rng(504);
  std::uniform_real_distribution<double> tdist(0.0, 1.0);
  const std::size_t n = 1037;
  std::vector<U> a(n), b(n), want(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = test::random_unit_quaternion<U>(g);
    b[i] = test::random_unit_quaternion<U>(g);
    t[i] = static_cast<T>(tdist(g));
  }
  // Lanes the vector kernel hands back to slerp: the ends, outside [0, 1], NaN.
  t[0] = T(0), t[1] = T(1), t[6] = T(1.5), t[9] = std::numeric_limits<T>::quiet_NaN();
  b[12] = -a[12];
  hamilton::batch::slerp<T>(a, b, t, want);
  std::vector<EQ> ea(n), eb(n), eo(n);
  Eigen::Matrix<T, 4, Eigen::Dynamic> ma(4, static_cast<Eigen::Index>(n)), mo(4, ma.cols());
  for (std::size_t i = 0; i < n; ++i) {
    ea[i] = a[i].to_eigen(), eb[i] = b[i].to_eigen();
    ma.col(static_cast<Eigen::Index>(i)) = ea[i].coeffs();
  }
  const auto bad_in = [&](const auto& coeffs_of) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad += !same_bits(coeffs_of(i), want[i].data(), 4);
    return bad;
  };
  hamilton::batch::slerp(ea, eb, t, eo);
  CHECK(bad_in([&](std::size_t i) { return eo[i].coeffs().data(); }) == 0);
  // A 4 x N matrix of x, y, z, w columns, mixed with a range of Eigen quaternions.
  hamilton::batch::slerp(ma, eb, t, mo);
  CHECK(bad_in([&](std::size_t i) { return mo.data() + 4 * i; }) == 0);
  // Mixed with hamilton spans, and in place (out is a).
  std::vector<U> ho(n);
  hamilton::batch::slerp(ea, b, t, ho);
  CHECK(bad_in([&](std::size_t i) { return ho[i].data(); }) == 0);
  hamilton::batch::slerp(std::span<const EQ>(ea), std::span<const EQ>(eb), t, ea);
  CHECK(bad_in([&](std::size_t i) { return ea[i].coeffs().data(); }) == 0);
  // The span form itself, called without the scalar written out, is not ambiguous.
  std::vector<U> hs(n);
  hamilton::batch::slerp(std::span<const U>(a), std::span<const U>(b), std::span<const T>(t),
                         std::span<U>(hs));
  CHECK(bad_in([&](std::size_t i) { return hs[i].data(); }) == 0);
  // Eigen's storage order is the one the views read: coeffs() is x, y, z, w.
  const EQ e(T(4), T(1), T(2), T(3));  // w, x, y, z
  CHECK(e.coeffs().data()[0] == 1);
  CHECK(e.coeffs().data()[3] == 4);
  const std::array<EQ, 1> one{e};
  CHECK(hamilton::detail::view_of(one)[0] == U::unchecked(Quaternion<T>{4, 1, 2, 3}));
}
