// hamilton/euler.hpp: Euler and fixed angles, all 24 conventions against explicit
// products of elementary rotation matrices, round trips with canonical ranges, the gimbal
// lock and its neighbourhood, a table of SciPy 1.10 results (tests/data/), and the
// degenerate input (rows of docs/degenerate-input.md).
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <hamilton/euler.hpp>
#include <hamilton/io.hpp>

#include "bad_input_support.hpp"
#include "representation_properties.hpp"
#include "support.hpp"

using hamilton::EulerAxes;
using hamilton::EulerFrame;
using hamilton::Matrix3;
using hamilton::UnitQuaternion;
using hamilton::Vector3;

namespace {

using test::pi_l;

constexpr EulerAxes all_axes[] = {EulerAxes::XYZ, EulerAxes::XZY, EulerAxes::YXZ, EulerAxes::YZX,
                                  EulerAxes::ZXY, EulerAxes::ZYX, EulerAxes::XYX, EulerAxes::XZX,
                                  EulerAxes::YXY, EulerAxes::YZY, EulerAxes::ZXZ, EulerAxes::ZYZ};
constexpr const char* axes_name[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                     "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

int letter(EulerAxes a, int i) {
  const char* n = axes_name[static_cast<int>(a)];
  return n[i] - 'X';
}
bool is_proper(EulerAxes a) { return letter(a, 0) == letter(a, 2); }

// The elementary rotation matrix about coordinate axis `axis`, written out by hand in
// long double (independent of the quaternion code).
struct M3 {
  long double m[3][3];
};
M3 elementary(int axis, long double t) {
  const long double c = std::cos(t), s = std::sin(t);
  switch (axis) {
    case 0:
      return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case 1:
      return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    default:
      return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
}
M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      long double s = 0;
      for (int k = 0; k < 3; ++k) s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  }
  return r;
}

template <class T>
Vector3<T> random_canonical_angles(std::mt19937_64& g, EulerAxes axes) {
  std::uniform_real_distribution<long double> outer(-pi_l, pi_l);
  std::uniform_real_distribution<long double> tb(-pi_l / 2, pi_l / 2);
  std::uniform_real_distribution<long double> pe(0, pi_l);
  return {static_cast<T>(outer(g)), static_cast<T>(is_proper(axes) ? pe(g) : tb(g)),
          static_cast<T>(outer(g))};
}

template <class T>
bool in_canonical_range(const Vector3<T>& a, EulerAxes axes) {
  const T pi = static_cast<T>(pi_l);
  const bool outer = a[0] > -pi && a[0] <= pi && a[2] > -pi && a[2] <= pi;
  const bool middle =
      is_proper(axes) ? (a[1] >= 0 && a[1] <= pi) : (a[1] >= -pi / 2 && a[1] <= pi / 2);
  return outer && middle && std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

struct ScipyCase {
  EulerAxes axes;
  bool extrinsic;
  double w, x, y, z;
  double a0, a1, a2;
  bool locked;
};
constexpr ScipyCase scipy_cases[] = {
#include "data/scipy_euler_cases.inc"
};

constexpr auto component_diff = [](const auto& a, const auto& b) {
  return test::rotation_diff(a, b);
};
}  // namespace

TEMPLATE_TEST_CASE("from_euler is the product of elementary rotations for all 24 conventions",
                   "[euler]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(40);
  std::uniform_real_distribution<long double> any(-4.0L, 4.0L);  // not only canonical
  for (const EulerAxes axes : all_axes) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      for (int n = 0; n < 500; ++n) {
        const Vector3<T> a{static_cast<T>(any(g)), static_cast<T>(any(g)), static_cast<T>(any(g))};
        const M3 r1 = elementary(letter(axes, 0), a[0]);
        const M3 r2 = elementary(letter(axes, 1), a[1]);
        const M3 r3 = elementary(letter(axes, 2), a[2]);
        // Intrinsic: R = R1 R2 R3; extrinsic: R = R3 R2 R1.
        const M3 want =
            frame == EulerFrame::intrinsic ? mul(mul(r1, r2), r3) : mul(mul(r3, r2), r1);
        const Matrix3<T> got = from_euler<T>(a, axes, frame).to_matrix();
        long double err = 0;
        for (std::size_t i = 0; i < 3; ++i) {
          for (std::size_t j = 0; j < 3; ++j)
            err = std::fmax(err, std::fabs(got(i, j) - want.m[i][j]));
        }
        INFO(axes_name[static_cast<int>(axes)]
             << (frame == EulerFrame::intrinsic ? " intrinsic" : " extrinsic") << " angles " << a);
        CHECK(err <= 16 * test::eps<T>);
      }
    }
  }
  // The two worked conventions, by hand: intrinsic ZYX (a, b, c) = Rz(a) Ry(b) Rx(c)
  // and extrinsic XYZ (a, b, c) = Rz(c) Ry(b) Rx(a) are the same rotation.
  const Vector3<T> a{T(0.3), T(-0.2), T(1.1)};
  const auto zyx = from_euler<T>(a, EulerAxes::ZYX, EulerFrame::intrinsic);
  const auto xyz =
      from_euler<T>(Vector3<T>{a[2], a[1], a[0]}, EulerAxes::XYZ, EulerFrame::extrinsic);
  CHECK(component_diff(zyx, xyz) <= 2 * test::eps<T>);
}

TEMPLATE_TEST_CASE(
    "to_euler round-trips 10000 random rotations in every convention, in canonical ranges",
    "[euler]", float, double, long double) {
  using T = TestType;
  auto g = test::rng(41);
  for (const EulerAxes axes : all_axes) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      long double worst = 0;
      for (int n = 0; n < 10000; ++n) {
        const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
        const Vector3<T> e = to_euler(q, axes, frame);
        INFO(axes_name[static_cast<int>(axes)] << " q " << q << " angles " << e);
        CHECK(in_canonical_range(e, axes));
        const long double d = component_diff(from_euler<T>(e, axes, frame), q);
        worst = std::fmax(worst, d);
        CHECK(d <= 8 * test::eps<T>);
        // Canonical angles come back as themselves (away from the lock, where the split
        // of the outer angles is well conditioned).
        const Vector3<T> c = random_canonical_angles<T>(g, axes);
        const T lock_distance = is_proper(axes) ? std::fmin(c[1], static_cast<T>(pi_l) - c[1])
                                                : static_cast<T>(pi_l / 2) - std::fabs(c[1]);
        if (lock_distance > T(0.1) && std::fabs(c[0]) < T(3.1) && std::fabs(c[2]) < T(3.1)) {
          const Vector3<T> back = to_euler(from_euler<T>(c, axes, frame), axes, frame);
          CHECK((back - c).norm() <= 64 * test::eps<T>);
        }
      }
      CHECK(worst <= 8 * test::eps<T>);
    }
  }
}

TEMPLATE_TEST_CASE("curated rotations round-trip in every convention", "[euler]", float, double,
                   long double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T h = static_cast<T>(std::sqrt(0.5L));
  const T tiny = T(1e-8);
  const U cases[] = {U::identity(),
                     U::from_wxyz(0, 1, 0, 0),                       // pi about x
                     U::from_wxyz(0, 0, 1, 0),                       // pi about y
                     U::from_wxyz(0, 0, 0, 1),                       // pi about z
                     U::from_axis_angle(Vector3<T>{1, 2, 3}, tiny),  // 1e-8 rad
                     U::from_axis_angle(Vector3<T>{-1, 0, 2}, static_cast<T>(pi_l) - tiny),
                     U::from_wxyz(0, T(0.6), T(-0.8), 0),             // w = 0
                     U::from_wxyz(T(-0.9), T(0.1), T(0.3), T(-0.2)),  // w < 0
                     U::from_wxyz(h, h, 0, 0),
                     U::from_wxyz(h, 0, h, 0),
                     U::from_wxyz(h, 0, 0, h),
                     U::from_wxyz(T(-1), 0, 0, 0)};
  for (const EulerAxes axes : all_axes) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      for (const U& q : cases) {
        const Vector3<T> e = to_euler(q, axes, frame);
        INFO(axes_name[static_cast<int>(axes)] << " q " << q << " angles " << e);
        CHECK(in_canonical_range(e, axes));
        CHECK(component_diff(from_euler<T>(e, axes, frame), q) <= 8 * test::eps<T>);
      }
    }
  }
}

TEMPLATE_TEST_CASE("near and at gimbal lock the angles stay finite and reproduce the rotation",
                   "[euler]", float, double, long double) {
  using T = TestType;
  for (const EulerAxes axes : all_axes) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      const long double locks[] = {is_proper(axes) ? 0.0L : pi_l / 2,
                                   is_proper(axes) ? pi_l : -pi_l / 2};
      for (const long double lock : locks) {
        for (const long double delta : {1e-3L, 1e-6L, 1e-7L, 1e-9L, 1e-12L, 1e-15L, 0.0L}) {
          for (const long double side : {-1.0L, 1.0L}) {
            const Vector3<T> a{T(0.7), static_cast<T>(lock + side * delta), T(-0.4)};
            const auto q = from_euler<T>(a, axes, frame);
            const Vector3<T> e = to_euler(q, axes, frame);
            INFO(axes_name[static_cast<int>(axes)] << " lock " << static_cast<double>(lock)
                                                   << " delta " << static_cast<double>(side * delta)
                                                   << " angles " << e);
            CHECK(std::isfinite(e[0]));
            CHECK(std::isfinite(e[1]));
            CHECK(std::isfinite(e[2]));
            // SciPy misses by up to 2e-7 rad here; the requirement is a few ulp.
            CHECK(component_diff(from_euler<T>(e, axes, frame), q) <= 8 * test::eps<T>);
          }
        }
      }
    }
  }
  // An exactly locked quaternion: pure rotation about the shared axis for proper
  // sequences (q = cos + sin e_i, the middle angle exactly 0): SciPy's convention puts
  // it all in the first angle and sets the third to 0.
  for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
    const auto q = UnitQuaternion<T>::from_axis_angle(Vector3<T>::unit_z(), T(1));
    const Vector3<T> e = to_euler(q, EulerAxes::ZXZ, frame);
    CHECK(e[2] == 0);
    CHECK(e[1] == 0);
    CHECK(std::fabs(e[0] - T(1)) <= 2 * test::eps<T>);
    // Tait-Bryan ZYX at +pi/2: exactly locked quaternion built from products with zeros.
    const T h = static_cast<T>(std::sqrt(0.5L));
    const auto ql = UnitQuaternion<T>::from_wxyz(h, 0, h, 0);  // pi/2 about y
    const Vector3<T> f = to_euler(ql, EulerAxes::ZYX, frame);
    CHECK(f[2] == 0);
    CHECK(std::fabs(f[1] - static_cast<T>(pi_l / 2)) <= 2 * test::eps<T>);
    CHECK(component_diff(from_euler<T>(f, EulerAxes::ZYX, frame), ql) <= 4 * test::eps<T>);
  }
}

TEST_CASE("to_euler agrees with SciPy 1.10's as_euler on the committed table", "[euler]") {
  int compared = 0, locked = 0;
  for (const ScipyCase& c : scipy_cases) {
    const EulerFrame frame = c.extrinsic ? EulerFrame::extrinsic : EulerFrame::intrinsic;
    const auto q = UnitQuaternion<double>::from_wxyz(c.w, c.x, c.y, c.z);
    const Vector3<double> e = to_euler(q, c.axes, frame);
    const Vector3<double> s{c.a0, c.a1, c.a2};
    INFO(axes_name[static_cast<int>(c.axes)] << (c.extrinsic ? " extrinsic" : " intrinsic") << " q "
                                             << q << " ours " << e << " scipy " << s);
    // Both triples are the rotation (SciPy's to its own accuracy, 1e-7 near the lock).
    CHECK(component_diff(from_euler<double>(s, c.axes, frame), q) <= 2e-7);
    CHECK(component_diff(from_euler<double>(e, c.axes, frame), q) <= 8 * test::eps<double>);
    if (c.locked) {
      // Same split as SciPy (third angle 0, the first takes the coupled rotation); SciPy's
      // middle angle is itself off by up to 1e-7 there, ours is the rotation's.
      CHECK(e[2] == 0);
      CHECK(std::fabs(std::remainder(e[0] - s[0], 2 * 3.141592653589793)) <= 1e-12);
      CHECK(std::fabs(e[1] - s[1]) <= 1e-7);
      ++locked;
      continue;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      double d = std::fabs(e[i] - s[i]);
      if (std::fabs(d - 2 * 3.141592653589793) < 1e-12) d = 0;  // -pi and pi: same angle
      CHECK(d <= 1e-13);
    }
    ++compared;
  }
  std::printf("SciPy table: %d rotations compared angle by angle, %d at gimbal lock\n", compared,
              locked);
  CHECK(compared >= 24 * 40);
}

TEMPLATE_TEST_CASE("small middle angles keep their relative accuracy", "[euler]", float, double,
                   long double) {
  using T = TestType;
  for (const EulerAxes axes : all_axes) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      // Tait-Bryan: a pure middle rotation of 1e-10..1e-30 rad; proper Euler: pi minus it
      // is away from both locks only for the middle, so use the Tait-Bryan ones here.
      if (is_proper(axes)) continue;
      for (const long double tiny : {1e-6L, 1e-10L, 1e-14L, 1e-20L, 1e-30L}) {
        const Vector3<T> a{0, static_cast<T>(tiny), 0};
        const Vector3<T> e = to_euler(from_euler<T>(a, axes, frame), axes, frame);
        INFO(axes_name[static_cast<int>(axes)] << " middle " << static_cast<double>(tiny) << " -> "
                                               << e);
        CHECK(std::fabs(e[1] - tiny) <= 4 * test::eps<T> * tiny);
        CHECK(e[0] == 0);
        CHECK(e[2] == 0);
      }
    }
  }
}

TEST_CASE("Eigen's ZYX example comes back as it went in", "[euler]") {
  // Eigen's eulerAngles(2, 1, 0) returns (pi - 0.1, pi - 0.05, pi - 0.02) for this one.
  const Vector3<double> a{-0.1, 0.05, -0.02};
  const auto q = from_euler<double>(a, EulerAxes::ZYX, EulerFrame::intrinsic);
  const Eigen::Quaterniond e = Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitX());
  CHECK(component_diff(q, UnitQuaternion<double>(e)) <= 2 * test::eps<double>);
  CHECK((to_euler(q, EulerAxes::ZYX, EulerFrame::intrinsic) - a).norm() <= 4 * test::eps<double>);
}

// The shared property suite (representation_properties.hpp), every convention.
TEMPLATE_TEST_CASE("Euler angles in all 24 conventions have the properties of a representation",
                   "[euler][properties]", float, double, long double) {
  using T = TestType;
  using hamilton::EulerAxes;
  using hamilton::EulerFrame;
  const EulerAxes all[] = {EulerAxes::XYZ, EulerAxes::XZY, EulerAxes::YXZ, EulerAxes::YZX,
                           EulerAxes::ZXY, EulerAxes::ZYX, EulerAxes::XYX, EulerAxes::XZX,
                           EulerAxes::YXY, EulerAxes::YZY, EulerAxes::ZXZ, EulerAxes::ZYZ};
  std::uint64_t salt = 810;
  for (const EulerAxes axes : all) {
    for (const EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      const int id = 2 * static_cast<int>(axes) + static_cast<int>(frame);
      INFO("convention " << id << " (sequence " << static_cast<int>(axes) << ", frame "
                         << static_cast<int>(frame) << ")");
      test::check_representation_properties<T>(
          "Euler angles",
          [=](const UnitQuaternion<T>& q) { return hamilton::to_euler(q, axes, frame); },
          [=](const Vector3<T>& a) { return hamilton::from_euler(a, axes, frame); }, {8, 2, 8},
          salt++, 300);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Degenerate input: rows of the table in docs/degenerate-input.md (tests/bad_input_support.hpp).

using namespace bad_input;

TEMPLATE_TEST_CASE(
    "B34: to_euler at gimbal lock, Tait-Bryan: third angle 0, the first takes the coupled rotation",
    "[bad_input][B34]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const L half_pi = pi_l / 2;
  // Rz(pi/2) Ry(pi/2) = (1/2, -1/2, 1/2, 1/2): intrinsic ZYX (a, pi/2, c) is
  // Rz(a - c) Ry(pi/2), so with c = 0 the yaw is pi/2; as extrinsic XYZ (x, pi/2, z) it is
  // Rz(z - x) Ry(pi/2), so with z = 0, x = -pi/2.
  const U up = U::unchecked({T(0.5), T(-0.5), T(0.5), T(0.5)});
  const Vector3<T> zyx = to_euler(up, EulerAxes::ZYX, EulerFrame::intrinsic);
  CHECK(vdiff(zyx, half_pi, half_pi, 0) <= eps<T>);
  CHECK(zyx[2] == 0);
  const Vector3<T> xyz = to_euler(up, EulerAxes::XYZ, EulerFrame::extrinsic);
  CHECK(vdiff(xyz, -half_pi, half_pi, 0) <= eps<T>);
  CHECK(xyz[2] == 0);
  // Rz(pi/2) Ry(-pi/2) = (1/2, 1/2, -1/2, 1/2): Rz(a + c) Ry(-pi/2), yaw pi/2.
  const U down = U::unchecked({T(0.5), T(0.5), T(-0.5), T(0.5)});
  const Vector3<T> zyx_down = to_euler(down, EulerAxes::ZYX, EulerFrame::intrinsic);
  CHECK(vdiff(zyx_down, half_pi, -half_pi, 0) <= eps<T>);
  CHECK(zyx_down[2] == 0);
  // Every Tait-Bryan sequence and frame, locked in floating point (middle angle the
  // rounded pi/2): third angle exactly 0, middle at the lock, and the angles give back q.
  for (const EulerAxes seq : tait_bryan) {
    for (const EulerFrame frame : frames) {
      for (const T sign : {T(1), T(-1)}) {
        const T middle = sign * static_cast<T>(half_pi);
        const U q = from_euler<T>(Vector3<T>{T(0.7), middle, T(-0.4)}, seq, frame);
        const Vector3<T> e = to_euler(q, seq, frame);
        INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame) << ": "
                         << e);
        CHECK(e[2] == 0);
        CHECK(std::fabs(e[1] - sign * half_pi) <= 2 * eps<T>);
        CHECK(rotation_diff(from_euler<T>(e, seq, frame), q) <= 8 * eps<T>);
      }
    }
  }
}

TEMPLATE_TEST_CASE("B35: to_euler at gimbal lock, proper Euler (middle 0 or pi): third angle 0",
                   "[bad_input][B35]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const L half_pi = pi_l / 2;
  const T h = static_cast<T>(h_l);
  // Rz(pi/2): ZYZ (pi/2, 0, 0) in both frames.
  const U z90 = U::unchecked({h, 0, 0, h});
  CHECK(vdiff(to_euler(z90, EulerAxes::ZYZ, EulerFrame::intrinsic), half_pi, 0, 0) <= eps<T>);
  CHECK(vdiff(to_euler(z90, EulerAxes::ZYZ, EulerFrame::extrinsic), half_pi, 0, 0) <= eps<T>);
  CHECK(to_euler(U::identity(), EulerAxes::ZYZ, EulerFrame::intrinsic) == Vector3<T>{});
  CHECK(to_euler(U::identity(), EulerAxes::ZYX, EulerFrame::extrinsic) == Vector3<T>{});
  // Rz(pi/2) Ry(pi) = (0, -h, h, 0): intrinsic ZYZ (a, pi, c) = Rz(a - c) Ry(pi), so
  // (pi/2, pi, 0); extrinsic ZYZ (a, pi, c) = Rz(c - a) Ry(pi), so (-pi/2, pi, 0).
  const U flip = U::unchecked({0, -h, h, 0});
  const Vector3<T> in = to_euler(flip, EulerAxes::ZYZ, EulerFrame::intrinsic);
  const Vector3<T> ex = to_euler(flip, EulerAxes::ZYZ, EulerFrame::extrinsic);
  CHECK(vdiff(in, half_pi, pi_l, 0) <= 2 * eps<T>);
  CHECK(vdiff(ex, -half_pi, pi_l, 0) <= 2 * eps<T>);
  CHECK(in[2] == 0);
  CHECK(ex[2] == 0);
  for (const EulerAxes seq : proper_euler) {
    for (const EulerFrame frame : frames) {
      for (const L middle : {0.0L, pi_l}) {
        const U q = from_euler<T>(Vector3<T>{T(0.7), static_cast<T>(middle), T(-0.4)}, seq, frame);
        const Vector3<T> e = to_euler(q, seq, frame);
        INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame) << ": "
                         << e);
        CHECK(e[2] == 0);
        CHECK(std::fabs(e[1] - middle) <= 2 * eps<T>);
        CHECK(rotation_diff(from_euler<T>(e, seq, frame), q) <= 8 * eps<T>);
      }
    }
  }
}

TEMPLATE_TEST_CASE(
    "B36: Euler angles with NaN: to_euler of NaN and from_euler of NaN or inf are all NaN",
    "[bad_input][B36]", float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const U nan_q = U::from_wxyz(nan_v<T>(), 0, 0, 0);
  for (const EulerAxes seq :
       {EulerAxes::XYZ, EulerAxes::ZYX, EulerAxes::YZX, EulerAxes::ZYZ, EulerAxes::XZX}) {
    for (const EulerFrame frame : frames) {
      INFO("sequence " << static_cast<int>(seq) << " frame " << static_cast<int>(frame));
      CHECK(all_nan(to_euler(nan_q, seq, frame)));
      for (std::size_t i = 0; i < 3; ++i) {
        for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
          Vector3<T> angles{T(0.1), T(0.2), T(0.3)};
          angles[i] = bad;
          CHECK(all_nan(from_euler<T>(angles, seq, frame)));
        }
      }
    }
  }
}

TEMPLATE_TEST_CASE("B37: from_euler with a huge angle reduces it exactly", "[bad_input][B37]",
                   float, double) {
  using T = TestType;
  using U = UnitQuaternion<T>;
  const T a = huge<T>();
  // cos and sin of a / 2 (exact) in long double rounded to T, as in B14; the other two
  // factors are the identity, so the product adds no rounding.
  const L half = static_cast<L>(a) / 2;
  const T c = static_cast<T>(std::cos(half)), s = static_cast<T>(std::sin(half));
  const U yaw = from_euler<T>(Vector3<T>{a, 0, 0}, EulerAxes::ZYX, EulerFrame::intrinsic);
  INFO("Rz(huge) " << yaw << ", want w " << c << ", z " << s);
  CHECK(test::ulp_distance(yaw.w(), c) <= 1);
  CHECK(yaw.x() == 0);
  CHECK(yaw.y() == 0);
  CHECK(test::ulp_distance(yaw.z(), s) <= 1);
  const U roll = from_euler<T>(Vector3<T>{0, 0, a}, EulerAxes::ZYX, EulerFrame::intrinsic);
  INFO("Rx(huge) " << roll << ", want w " << c << ", x " << s);
  CHECK(test::ulp_distance(roll.w(), c) <= 1);
  CHECK(test::ulp_distance(roll.x(), s) <= 1);
  CHECK(roll.y() == 0);
  CHECK(roll.z() == 0);
}

// ---------------------------------------------------------------------------------------
// Davenport angles (from_davenport, to_davenport).

namespace {
template <class T>
std::array<Vector3<T>, 3> coordinate_axes(EulerAxes a) {
  const Vector3<T> e[3] = {Vector3<T>::unit_x(), Vector3<T>::unit_y(), Vector3<T>::unit_z()};
  return {e[letter(a, 0)], e[letter(a, 1)], e[letter(a, 2)]};
}
// The angle difference modulo 2 pi, in [0, pi].
template <class T>
long double angle_gap(T a, T b) {
  return std::fabs(std::remainder(static_cast<long double>(a) - b, 2 * pi_l));
}
}  // namespace

TEMPLATE_TEST_CASE("to_davenport about coordinate axes agrees with to_euler on all 24 conventions",
                   "[euler][davenport]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(61);
  long double worst_proper = 0, worst_tb = 0, worst_rt = 0;
  for (EulerAxes a : all_axes) {
    for (EulerFrame f : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      const auto axes = coordinate_axes<T>(a);
      for (int i = 0; i < 400; ++i) {
        const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
        const Vector3<T> eu = hamilton::to_euler(q, a, f);
        const Vector3<T> da = hamilton::to_davenport(q, axes, f);
        // The outer angles are conditioned as 1 / sin of the distance to the lock.
        const long double dist = is_proper(a) ? std::sin(static_cast<long double>(eu[1]))
                                              : std::cos(static_cast<long double>(eu[1]));
        for (std::size_t k = 0; k < 3; ++k) {
          const long double gap = angle_gap(eu[k], da[k]) * (k == 1 ? 1 : std::fabs(dist));
          (is_proper(a) ? worst_proper : worst_tb) =
              std::fmax(is_proper(a) ? worst_proper : worst_tb, gap);
        }
        worst_rt =
            std::fmax(worst_rt, test::rotation_diff(hamilton::from_davenport(da, axes, f), q));
        CHECK(test::rotation_diff(hamilton::from_davenport(eu, axes, f),
                                  hamilton::from_euler(eu, a, f)) <= 2 * e);
      }
      // The exact gimbal locks: the same third-angle-0 rule.
      for (T middle :
           is_proper(a) ? std::array<T, 2>{T(0), hamilton::math::pi<T>}
                        : std::array<T, 2>{hamilton::math::pi<T> / 2, -hamilton::math::pi<T> / 2}) {
        const auto q = hamilton::from_euler<T>({T(0.7), middle, T(-0.4)}, a, f);
        const Vector3<T> eu = hamilton::to_euler(q, a, f);
        const Vector3<T> da = hamilton::to_davenport(q, axes, f);
        CHECK(da[2] == T(0));
        CHECK(angle_gap(eu[0], da[0]) <= 8 * e);
        CHECK(angle_gap(eu[1], da[1]) <= 8 * e);
      }
    }
  }
  std::printf(
      "Davenport vs Euler, sizeof %zu: proper %.2Lg eps, Tait-Bryan %.2Lg eps (outer angles times "
      "their distance to the lock), round trip %.2Lg eps\n",
      sizeof(T), worst_proper / e, worst_tb / e, worst_rt / e);
  CHECK(worst_proper <= test::exact_or_eps<T>(16));  // the same arithmetic as to_euler's
  CHECK(worst_tb <= 16 * e);
  CHECK(worst_rt <= 8 * e);
}

TEMPLATE_TEST_CASE("to_davenport about general axes: round trip and the canonical range",
                   "[euler][davenport]", float, double, long double) {
  using T = TestType;
  const T e = test::eps<T>;
  auto g = test::rng(62);
  std::uniform_real_distribution<long double> lam(-pi_l, pi_l);
  long double worst = 0;
  for (int i = 0; i < 300; ++i) {
    // n1, n2 orthonormal, n3 = R_n2(lambda) n1, the whole frame turned at random.
    const auto frame = test::random_unit_quaternion<UnitQuaternion<long double>>(g);
    const long double l = i == 0 ? pi_l : lam(g);  // i = 0: n3 = -n1
    const Vector3<long double> n1 = frame * Vector3<long double>::unit_x();
    const Vector3<long double> n2 = frame * Vector3<long double>::unit_y();
    const Vector3<long double> n3 = UnitQuaternion<long double>::from_axis_angle(n2, l) * n1;
    const auto cast = [](const Vector3<long double>& v) {
      return Vector3<T>{static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2])};
    };
    const std::array<Vector3<T>, 3> axes{cast(n1), cast(n2), cast(n3)};
    for (EulerFrame f : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      // lambda as to_davenport sees it: from the first to the third extrinsic axis.
      const long double lf = f == EulerFrame::extrinsic ? l : -l;
      const long double lo = lf > 0 ? lf - pi_l : lf;
      for (int k = 0; k < 20; ++k) {
        const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
        const Vector3<T> d = hamilton::to_davenport(q, axes, f);
        worst = std::fmax(worst, test::rotation_diff(hamilton::from_davenport(d, axes, f), q));
        if (i > 0) {  // at lambda = pi (n3 = -n1) the rounded lambda may come out as -pi
          CHECK(d[1] >= lo - 16 * e);
          CHECK(d[1] <= lo + pi_l + 16 * e);
        }
        CHECK(std::fabs(d[0]) <= pi_l);
        CHECK(std::fabs(d[2]) <= pi_l);
      }
    }
  }
  std::printf("Davenport, general axes, sizeof %zu: round trip %.2Lg eps\n", sizeof(T), worst / e);
  CHECK(worst <= 16 * e);
  // n3 = -n1: lambda = pi whatever the sign of the zeros in n3, so the middle angle is in
  // [0, pi] for both spellings of -x.
  for (const Vector3<T>& minus_x : {Vector3<T>{-1, 0, 0}, -Vector3<T>::unit_x()}) {
    const std::array<Vector3<T>, 3> axes{Vector3<T>::unit_x(), Vector3<T>::unit_y(), minus_x};
    for (int k = 0; k < 50; ++k) {
      const auto q = test::random_unit_quaternion<UnitQuaternion<T>>(g);
      const Vector3<T> d = hamilton::to_davenport(q, axes, EulerFrame::extrinsic);
      CHECK(d[1] >= T(0));
      CHECK(d[1] <= hamilton::math::pi<T>);
    }
  }
  // By hand: axes x, y, then z turned 90 degrees about y (lambda = -pi/2 from x: z); a
  // rotation by 0.3 about y alone has angles (0, 0.3, 0) in either frame.
  const std::array<Vector3<T>, 3> xyz{Vector3<T>::unit_x(), Vector3<T>::unit_y(),
                                      Vector3<T>::unit_z()};
  const auto ry = UnitQuaternion<T>::from_axis_angle(Vector3<T>::unit_y(), T(0.3));
  const Vector3<T> d = hamilton::to_davenport(ry, xyz, EulerFrame::intrinsic);
  CHECK(std::fabs(d[0]) <= 4 * e);
  CHECK(std::fabs(d[1] - T(0.3)) <= 4 * e);
  CHECK(std::fabs(d[2]) <= 4 * e);
}

TEMPLATE_TEST_CASE("Davenport angles are constant expressions", "[euler][davenport][constexpr]",
                   float, double) {
  using T = TestType;
  constexpr std::array<Vector3<T>, 3> xyx{Vector3<T>::unit_x(), Vector3<T>::unit_y(),
                                          Vector3<T>::unit_x()};
  constexpr UnitQuaternion<T> q =
      hamilton::from_davenport<T>({0, T(0.5), 0}, xyx, EulerFrame::intrinsic);
  constexpr Vector3<T> d = hamilton::to_davenport(q, xyx, EulerFrame::intrinsic);
  static_assert(d[1] > T(0.4999) && d[1] < T(0.5001));
  CHECK(d[1] == Catch::Detail::Approx(0.5));
}

using namespace bad_input;

TEMPLATE_TEST_CASE("B92: Davenport angles of NaN; from_davenport with any axes", "[bad_input][B92]",
                   float, double) {
  using T = TestType;
  const Vector3<T> x = Vector3<T>::unit_x(), y = Vector3<T>::unit_y();
  CHECK(all_nan(hamilton::to_davenport(UnitQuaternion<T>::unchecked({nan_v<T>(), 0, 0, 0}),
                                       {x, y, x}, EulerFrame::intrinsic)));
  CHECK(all_nan(hamilton::from_davenport<T>({nan_v<T>(), 0, 0}, {x, y, x}, EulerFrame::intrinsic)));
  // from_davenport needs no perpendicularity: the product of the three turns; a zero axis
  // contributes the identity.
  const auto p = hamilton::from_davenport<T>(
      {T(0.5), T(0.25), T(2)}, {x, Vector3<T>{1, 1, 0}, Vector3<T>{}}, EulerFrame::intrinsic);
  const auto want = UnitQuaternion<T>::from_axis_angle(x, T(0.5)) *
                    UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 1, 0}, T(0.25));
  CHECK(rotation_diff(p, want) <= 2 * test::eps<T>);
}

TEMPLATE_TEST_CASE("B93: Davenport angles at gimbal lock: third angle 0", "[bad_input][B93]", float,
                   double) {
  using T = TestType;
  const T e = test::eps<T>;
  // Extrinsic axes x, y and n3 = R_y(-pi/4) x, so lambda = -pi/4 and the middle angle's
  // range is [-pi/4, 3 pi/4]; its two ends are the locks.
  const Vector3<T> n3 =
      UnitQuaternion<T>::from_axis_angle(Vector3<T>::unit_y(), -hamilton::math::pi<T> / 4) *
      Vector3<T>::unit_x();
  const std::array<Vector3<T>, 3> axes{Vector3<T>::unit_x(), Vector3<T>::unit_y(), n3};
  for (T middle : {-hamilton::math::pi<T> / 4, 3 * hamilton::math::pi<T> / 4}) {
    const auto q =
        hamilton::from_davenport<T>({T(0.7), middle, T(-0.4)}, axes, EulerFrame::extrinsic);
    const Vector3<T> d = hamilton::to_davenport(q, axes, EulerFrame::extrinsic);
    CHECK(d[2] == T(0));
    CHECK(std::fabs(d[1] - middle) <= 8 * e);
    CHECK(rotation_diff(hamilton::from_davenport(d, axes, EulerFrame::extrinsic), q) <= 8 * e);
  }
}
