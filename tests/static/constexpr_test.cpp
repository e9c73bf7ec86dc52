// Compile-only test: every line of the foundation's public API is usable in a constant
// expression for float, double and long double. Building this file is the test; it is
// compiled by every compiler the CI uses (GCC and Clang: Clang rejects std::sin in
// constant expressions, so this proves the math layer's own implementations are used).
#include <limits>
#include <span>
#include <type_traits>

#include <hamilton/hamilton.hpp>
#include <hamilton/se2.hpp>
#include <hamilton/se23.hpp>
#include <hamilton/sim3.hpp>

namespace {

using namespace hamilton;

template <class T>
constexpr bool near(T a, T b, T tol_in_eps = T(4)) {
  const T d = a - b;
  const T m = (a < 0 ? -a : a) > T(1) ? (a < 0 ? -a : a) : T(1);
  return (d < 0 ? -d : d) <= tol_in_eps * std::numeric_limits<T>::epsilon() * m;
}

template <class T>
constexpr bool algebra() {
  constexpr Quaternion<T> a{1, 2, 3, 4};
  constexpr Quaternion<T> b = Quaternion<T>::from_wxyz(5, -6, 7, -8);
  static_assert(a.w() == 1 && a.x() == 2 && a.y() == 3 && a.z() == 4);
  static_assert(Quaternion<T>::from_xyzw(2, 3, 4, 1) == a);
  static_assert(a * b == Quaternion<T>{28, -48, 14, 44});  // expanded by hand
  static_assert(a + b == Quaternion<T>{6, -4, 10, -4});
  static_assert(a - b == Quaternion<T>{-4, 8, -4, 12});
  static_assert(-a == Quaternion<T>{-1, -2, -3, -4});
  static_assert(T(2) * a == a * T(2) && a * T(2) == Quaternion<T>{2, 4, 6, 8});
  static_assert(a / T(2) == Quaternion<T>{T(0.5), 1, T(1.5), 2});
  static_assert(a != b && !(a != a));
  static_assert(a.conjugate() == Quaternion<T>{1, -2, -3, -4});
  static_assert(a.squared_norm() == 30);
  static_assert(Quaternion<T>{1, 2, 2, 4}.norm() == 5);
  static_assert(near(a.norm(), math::sqrt(T(30))));
  static_assert(dot(a, b) == -18);
  static_assert(Quaternion<T>{2, 0, 0, 0}.inverse() == Quaternion<T>{T(0.5), 0, 0, 0});
  constexpr Quaternion<T> one = a * a.inverse();
  static_assert(near(one.w(), T(1)) && near(one.x(), T(0)) && near(one.z(), T(0)));
  constexpr UnitQuaternion<T> r(Quaternion<T>{0, 0, 3, 4});
  static_assert(near(r.y(), T(3) / T(5)) && near(r.z(), T(4) / T(5)));
  static_assert(a.data()[0] == 2 && a.data()[3] == 1);
  // Hamilton's table.
  constexpr Quaternion<T> i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  static_assert(i * j == k && j * k == i && k * i == j && i * j * k == Quaternion<T>{-1, 0, 0, 0});
  return true;
}

template <class T>
constexpr bool rotations() {
  constexpr T pi = math::pi<T>;
  static_assert(UnitQuaternion<T>{} == UnitQuaternion<T>::identity());
  static_assert(UnitQuaternion<T>{}.w() == 1 && UnitQuaternion<T>{}.x() == 0);
  constexpr auto r = UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 2}, pi / 2);
  static_assert(near(r.w(), math::sqrt(T(0.5))) && near(r.z(), math::sqrt(T(0.5))));
  static_assert(r.x() == 0 && r.y() == 0);
  constexpr auto s = UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 0, 0}, pi / 2);
  constexpr UnitQuaternion<T> rs = s * r;  // r first: x -> y, then about x: y -> z
  constexpr Vector3<T> p = rs * Vector3<T>{1, 0, 0};
  static_assert(near(p[0], T(0)) && near(p[1], T(0)) && near(p[2], T(1)));
  static_assert(near(r.rotate(Vector3<T>{1, 0, 0}).y(), T(1)));
  static_assert(r.inverse() == r.conjugate());
  static_assert(near((r * r.inverse()).w(), T(1)));
  static_assert(near(r.angle(), pi / 2));
  static_assert(near(UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 1, 0}, T(3)).angle(), T(3)));
  static_assert(near(r.axis().z(), T(1)) && r.axis().x() == 0);
  static_assert(UnitQuaternion<T>{}.axis() == Vector3<T>{1, 0, 0});
  constexpr Matrix3<T> m = r.to_matrix();
  static_assert(near(m(0, 1), T(-1)) && near(m(1, 0), T(1)) && near(m(2, 2), T(1)));
  static_assert(near(m(0, 0), T(0)));
  constexpr auto back = UnitQuaternion<T>::from_matrix(m);
  static_assert(near(back.w(), r.w()) && near(back.z(), r.z()));
  constexpr auto half_turn =
      UnitQuaternion<T>::from_matrix(Matrix3<T>{1, 0, 0, 0, -1, 0, 0, 0, -1});
  static_assert(half_turn.x() == 1 && half_turn.w() == 0);
  static_assert(UnitQuaternion<T>::from_wxyz(2, 0, 0, 0) == UnitQuaternion<T>{});
  // Rotation vectors and powers.
  constexpr auto rv = from_rotation_vector<T>(Vector3<T>{0, 0, pi / 2});
  static_assert(near(rv.w(), r.w()) && near(rv.z(), r.z()));
  static_assert(near(to_rotation_vector(rv).z(), pi / 2));
  static_assert(from_rotation_vector<T>(Vector3<T>{}) == UnitQuaternion<T>{});
  constexpr auto root = pow(r, T(0.5));
  static_assert(near((root * root).w(), r.w()) && near((root * root).z(), r.z()));
  static_assert(near(root.angle(), pi / 4));
  return true;
}

template <class T>
constexpr bool value_types() {
  constexpr Vector3<T> v{1, 2, 3};
  static_assert(v[0] == 1 && v[2] == 3 && v.x() == 1);
  static_assert(v.cross(Vector3<T>{0, 0, 1}) == Vector3<T>{2, -1, 0});
  static_assert(v.dot(v) == 14 && Vector3<T>{2, 3, 6}.norm() == 7);
  constexpr Matrix3<T> zero;
  static_assert(zero(1, 2) == 0);
  constexpr Matrix3<T> m{1, 2, 3, 4, 5, 6, 7, 8, 10};
  static_assert(m(0, 1) == 2 && m(1, 0) == 4);
  static_assert(m * Matrix3<T>::identity() == m);
  static_assert((m * m)(0, 0) == 1 + 8 + 21);
  static_assert(m * v == Vector3<T>{14, 32, 53});
  static_assert(m.transpose()(0, 1) == 4);
  static_assert(m.determinant() == -3);
  return true;
}

template <class T>
constexpr bool math_layer() {
  static_assert(math::sqrt(T(4)) == 2 && math::sqrt(T(0.25)) == T(0.5));
  static_assert(math::sin(T(0)) == 0 && math::cos(T(0)) == 1);
  static_assert(near(math::sin(math::pi<T> / 6), T(0.5)));
  static_assert(near(math::cos(math::pi<T> / 3), T(0.5)));
  static_assert(near(math::atan2(T(1), T(1)), math::pi<T> / 4));
  static_assert(math::atan2(T(0), T(-1)) == math::pi<T>);
  return true;
}

// sqrt(2) correctly rounded, from integer square roots (tools/gen_math_constants.py style
// exact arithmetic): the constexpr sqrt must give exactly these.
static_assert(math::sqrt(2.0f) == 0xb504f3p-23f);
static_assert(math::sqrt(2.0) == 0x16a09e667f3bcdp-52);
static_assert(std::numeric_limits<long double>::digits != 64 ||
              math::sqrt(2.0L) == 0xb504f333f9de6484p-63L);

// Layout: plain arrays of scalars, whatever the flags this file is compiled with (CMake
// compiles it a second time with -mavx2 -mfma, where Eigen's own types change).
template <class T>
constexpr bool layout_is_plain() {
  using Q = Quaternion<T>;
  using U = UnitQuaternion<T>;
  return std::is_trivially_copyable_v<Q> && std::is_trivially_copyable_v<U> &&
         std::is_trivially_copyable_v<Vector3<T>> && std::is_trivially_copyable_v<Matrix3<T>> &&
         std::is_standard_layout_v<Q> && std::is_standard_layout_v<U> &&
         std::is_standard_layout_v<Vector3<T>> && std::is_standard_layout_v<Matrix3<T>> &&
         sizeof(Q) == 4 * sizeof(T) && sizeof(U) == 4 * sizeof(T) &&
         sizeof(Vector3<T>) == 3 * sizeof(T) && sizeof(Matrix3<T>) == 9 * sizeof(T) &&
         alignof(Q) == alignof(T) && alignof(U) == alignof(T) &&
         alignof(Vector3<T>) == alignof(T) && alignof(Matrix3<T>) == alignof(T);
}
static_assert(layout_is_plain<float>() && layout_is_plain<double>() &&
              layout_is_plain<long double>());
static_assert(sizeof(Quaternion<float>) == 16 && sizeof(UnitQuaternion<double>) == 32);

template <class T>
constexpr bool representations() {
  constexpr T pi = math::pi<T>;
  // exp / log
  constexpr Quaternion<T> e = exp(Quaternion<T>{0, pi / 2, 0, 0});  // = i
  static_assert(near(e.w(), T(0)) && near(e.x(), T(1)));
  constexpr Quaternion<T> l = log(Quaternion<T>{0, 0, 2, 0});  // log 2 + (pi/2) j
  static_assert(near(l.w(), math::log(T(2))) && near(l.y(), pi / 2));
  static_assert(near(math::exp(T(1)), T(2.718281828459045235360287471352662498L)));
  static_assert(near(math::log(T(10)), T(2.302585092994045684017991454684364208L)));
  // The branches for real quaternions, the identity and identical inputs: exact results.
  static_assert(exp(Quaternion<T>{2, 0, 0, 0}) == Quaternion<T>{math::exp(T(2)), 0, 0, 0});
  static_assert(log(Quaternion<T>{2, 0, 0, 0}) == Quaternion<T>{math::log(T(2)), 0, 0, 0});
  static_assert(log(Quaternion<T>{1, 0, 0, 0}) == Quaternion<T>{});
  static_assert(to_rotation_vector(UnitQuaternion<T>::identity()) == Vector3<T>{});
  static_assert(to_rotation_vector(-UnitQuaternion<T>::identity()) == Vector3<T>{});
  constexpr auto qs = UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 2, 2}, T(0.5));
  static_assert(slerp_long(qs, qs, T(0.25)) == qs.quaternion().normalized());
  // log of a subnormal vector part beside w = 1: the angle is the component itself.
  constexpr T tiny = std::numeric_limits<T>::denorm_min() * 8;
  static_assert(log(Quaternion<T>{1, 0, tiny, 0}) == Quaternion<T>{0, 0, tiny, 0});
  // Euler angles: intrinsic ZYX (a, b, c) == extrinsic XYZ (c, b, a), and round trips
  constexpr Vector3<T> ang{T(0.3), T(-0.2), T(1.1)};
  constexpr auto qe = from_euler<T>(ang, EulerAxes::ZYX, EulerFrame::intrinsic);
  constexpr auto qx =
      from_euler<T>(Vector3<T>{T(1.1), T(-0.2), T(0.3)}, EulerAxes::XYZ, EulerFrame::extrinsic);
  static_assert(near(qe.w(), qx.w()) && near(qe.x(), qx.x()) && near(qe.z(), qx.z()));
  constexpr Vector3<T> back = to_euler(qe, EulerAxes::ZYX, EulerFrame::intrinsic);
  static_assert(near(back[0], ang[0], T(16)) && near(back[1], ang[1], T(16)) &&
                near(back[2], ang[2], T(16)));
  constexpr Vector3<T> zxz = to_euler(UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, T(1)),
                                      EulerAxes::ZXZ, EulerFrame::extrinsic);
  static_assert(near(zxz[0], T(1)) && zxz[1] == 0 && zxz[2] == 0);  // the lock: third is 0
  // two vectors, canonical, same rotation, swing-twist
  constexpr auto tv = UnitQuaternion<T>::from_two_vectors(Vector3<T>{1, 0, 0}, Vector3<T>{0, 3, 0});
  static_assert(near(tv.z(), math::sqrt(T(0.5))) && near(tv.w(), math::sqrt(T(0.5))));
  static_assert(UnitQuaternion<T>::from_two_vectors(Vector3<T>{1, 2, 3}, Vector3<T>{2, 4, 6}) ==
                UnitQuaternion<T>{});
  constexpr auto anti =
      UnitQuaternion<T>::from_two_vectors(Vector3<T>{1, 0, 0}, Vector3<T>{-1, 0, 0});
  static_assert(anti.w() == 0 && anti.x() == 0);
  static_assert((-tv).canonical() == tv);
  static_assert(is_same_rotation(tv, -tv));
  constexpr auto st = swing_twist(qe, Vector3<T>{0, 0, 1});
  static_assert(near((st.swing * st.twist).w(), qe.w()) && st.twist.x() == 0 && st.twist.y() == 0);
  // from_matrix of a scaled rotation and of a reflection
  constexpr auto fm = UnitQuaternion<T>::from_matrix(T(5) * qe.to_matrix());
  static_assert(near(fm.w(), qe.w()) && near(fm.y(), qe.y()));
  constexpr auto fr = UnitQuaternion<T>::from_matrix(T(-1) * qe.to_matrix());
  static_assert(near(fr.w(), qe.w()) && near(fr.y(), qe.y()));
  // Rotation2D
  constexpr auto r2 = Rotation2D<T>::from_angle(T(1)) * Rotation2D<T>::from_angle(T(0.5));
  static_assert(near(r2.angle(), T(1.5)));
  static_assert(
      near(interpolate(Rotation2D<T>{}, Rotation2D<T>::from_angle(T(3)), T(0.5)).angle(), T(1.5)));
  static_assert(near(Rotation2D<T>::from_matrix(r2.to_matrix()).imag(), r2.imag()));
  // Transform
  constexpr Transform<T> tf{UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, pi / 2),
                            Vector3<T>{1, 2, 3}};
  constexpr Vector3<T> p = tf * Vector3<T>{1, 0, 0};
  static_assert(near(p[0], T(1)) && near(p[1], T(3)) && near(p[2], T(3)));
  constexpr Vector3<T> p0 = tf.inverse() * p;
  static_assert(near(p0[0], T(1)) && near(p0[1], T(0)));
  static_assert(near(Transform<T>::from_matrix(tf.to_matrix()).translation()[1], T(2)));
  // orthonormalize
  constexpr Matrix3<T> drift{1, T(0.01), 0, 0, 1, 0, 0, 0, 1};
  static_assert(orthogonality_error(orthonormalize(drift, Orthonormalization::gram_schmidt)) <=
                8 * std::numeric_limits<T>::epsilon());
  static_assert(orthogonality_error(orthonormalize(drift, Orthonormalization::newton_higham)) <=
                8 * std::numeric_limits<T>::epsilon());
  static_assert(orthogonality_error(orthonormalize(drift, Orthonormalization::nearest)) <=
                8 * std::numeric_limits<T>::epsilon());
  static_assert(orthogonality_error(orthonormalize(drift, Orthonormalization::first_order)) <
                T(1e-3));
  return true;
}

template <class T>
constexpr bool interpolation() {
  constexpr T pi = math::pi<T>;
  constexpr auto a = UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, T(1) / T(5));
  constexpr auto b = UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, T(7) / T(5));
  static_assert(slerp(a, b, T(0)) == a && slerp(a, b, T(1)) == b);
  static_assert(near(slerp(a, b, T(0.5)).angle(), T(4) / T(5)));
  static_assert(near(slerp(a, b, T(2)).angle(), T(13) / T(5)));     // extrapolation
  static_assert(near(slerp(a, -b, T(0.25)).angle(), T(1) / T(2)));  // shorter arc
  // The arc given: the 4-vectors at half-angles 0.1 and 0.7 + pi meet halfway at 0.8 - pi,
  // the rotation by pi - 0.8 about -z (derived by hand).
  static_assert(near(slerp_long(a, -b, T(0.5)).angle(), pi - T(4) / T(5)));
  static_assert(near(slerp_long(a, -b, T(0.5)).axis().z(), T(-1)));
  static_assert(near(nlerp(a, b, T(0.5)).angle(), T(4) / T(5)));  // the midpoint
  static_assert(near(angular_distance(a, b), T(6) / T(5)));
  static_assert(near(angular_distance(a, -b), T(6) / T(5)));
  static_assert(angular_distance(a, a) == 0);
  constexpr UnitQuaternion<T> keys[] = {a, b};
  static_assert(near(average<T>(std::span<const UnitQuaternion<T>>(keys)).angle(), T(4) / T(5)));
  static_assert(average<T>(std::span<const UnitQuaternion<T>>{}) == UnitQuaternion<T>{});
  constexpr UnitQuaternion<T> three[] = {
      a, b, UnitQuaternion<T>::from_axis_angle(Vector3<T>{0, 0, 1}, pi / 2)};
  static_assert(
      near(squad_spline<T>(std::span<const UnitQuaternion<T>>(three), T(1)).angle(), T(7) / T(5)));
  static_assert(
      near(squad_spline<T>(std::span<const UnitQuaternion<T>>(three), T(0)).angle(), T(1) / T(5)));
  // batch::slerp in constant evaluation: the per-element slerp, element for element.
  static_assert([=] {
    const UnitQuaternion<T> as[] = {a, a, b}, bs[] = {b, -b, a};
    const T ts[] = {T(0.5), T(0.25), T(1)};
    UnitQuaternion<T> out[3];
    batch::slerp<T>(as, bs, ts, out);
    for (int i = 0; i < 3; ++i) {
      if (!(out[i] == slerp(as[i], bs[i], ts[i]))) return false;
    }
    return true;
  }());
  // batch::compose and batch::rotate on structure-of-arrays views, and batch::rotate of
  // many points (both forms), in constant evaluation: the per-element operations.
  static_assert([=] {
    const UnitQuaternion<T> qs[] = {a, b, a * b};
    T w[3]{}, x[3]{}, y[3]{}, z[3]{};
    const batch::QuaternionArrays<T> v{w, x, y, z, 3};
    batch::to_arrays<T>(qs, v);
    batch::compose<T>(v, v, v);  // in place: q * q
    UnitQuaternion<T> back[3];
    batch::from_arrays<T>(v, back);
    T px[3] = {1, 2, 3}, py[3] = {0, -1, 4}, pz[3] = {2, 0, -1};
    const batch::Vector3Arrays<T> p{px, py, pz, 3};
    batch::rotate<T>(v, p, p);
    static_assert(batch::rotate_matrix_threshold > 1 && batch::rotate_matrix_threshold <= 4);
    const Vector3<T> pts[] = {Vector3<T>{1, 0, 2}, Vector3<T>{2, -1, 0}, Vector3<T>{0, 3, 1},
                              Vector3<T>{-1, 1, 1}};
    Vector3<T> one[1], many[4];
    batch::rotate<T>(a, std::span<const Vector3<T>>(pts).first(1), one);
    batch::rotate<T>(a, pts, many);
    if (!(one[0] == a.rotate(pts[0])) || !(many[3] == a.to_matrix() * pts[3])) return false;
    for (int i = 0; i < 3; ++i) {
      const UnitQuaternion<T> sq = qs[i] * qs[i];
      if (!(back[i] == sq)) return false;
      const Vector3<T> r = sq.rotate(Vector3<T>{i == 0   ? T(1)
                                                : i == 1 ? T(2)
                                                         : T(3),
                                                i == 0   ? T(0)
                                                : i == 1 ? T(-1)
                                                         : T(4),
                                                i == 0   ? T(2)
                                                : i == 1 ? T(0)
                                                         : T(-1)});
      if (!(px[i] == r[0] && py[i] == r[1] && pz[i] == r[2])) return false;
    }
    return true;
  }());
  return true;
}

// Issue 15's functions: every one but RotationSpline (which allocates) in constant
// evaluation, for float, double and long double.
template <class T>
constexpr bool scipy_parity() {
  using V = Vector3<T>;
  const V x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)}, z{T(0), T(0), T(1)};
  const UnitQuaternion<T> q = UnitQuaternion<T>::from_axis_angle(V{T(1), T(2), T(2)}, T(0.75));
  // MRP and Gibbs: round trips to a few eps (the conversions are rational).
  const T tol = T(8) * std::numeric_limits<T>::epsilon();
  const auto near = [tol](const UnitQuaternion<T>& a, const UnitQuaternion<T>& b) {
    return (a.quaternion() - b.quaternion()).norm() <= tol ||
           (a.quaternion() + b.quaternion()).norm() <= tol;
  };
  if (!near(hamilton::from_mrp(hamilton::to_mrp(q)), q)) return false;
  if (!near(hamilton::from_mrp(hamilton::mrp_shadow(hamilton::to_mrp(q))), q)) return false;
  if (!near(hamilton::from_gibbs(hamilton::to_gibbs(q)), q)) return false;
  const std::array<V, 3> zyx{z, y, x};
  const V d = hamilton::to_davenport(q, zyx, EulerFrame::intrinsic);
  if (!near(hamilton::from_davenport(d, zyx, EulerFrame::intrinsic), q)) return false;
  // Alignment: exact data give the rotation back.
  const V as[] = {q * x, q * y, q * (x + z)};
  const V bs[] = {x, y, x + z};
  const auto al = hamilton::align_vectors<T>(as, bs);
  if (!near(al.rotation, q) || !(al.rssd <= tol)) return false;
  if (!near(hamilton::from_two_vector_pairs(q * x, x, q * y, y), q)) return false;
  if (!near(hamilton::look_at(q * V{T(0), T(0), T(-1)}, q * y), q)) return false;
  // Sign continuity and the squad rate (two keys: slerp's constant rate).
  std::array<UnitQuaternion<T>, 2> keys{UnitQuaternion<T>{}, -q};
  if (hamilton::make_continuous(std::span<UnitQuaternion<T>>(keys)) != 1) return false;
  const V w = hamilton::squad_spline_angular_rate(std::span<const UnitQuaternion<T>>(keys), T(0.5));
  return (w - hamilton::to_rotation_vector(q)).norm() <= tol;
}

static_assert(scipy_parity<float>() && scipy_parity<double>() && scipy_parity<long double>());

// Raw x, y, z, w (and x, y, z) storage: from_storage wraps as stored, to_storage writes the
// same order back, both overloads.
template <class T>
constexpr bool raw_storage() {
  using U = UnitQuaternion<T>;
  const T raw[4] = {T(2), T(3), T(5), T(7)};  // distinct, so the order shows
  const U a = U::from_storage(raw);
  if (!(a.x() == 2 && a.y() == 3 && a.z() == 5 && a.w() == 7)) return false;
  if (U::from_storage(std::span<const T, 4>(raw)) != a) return false;
  const U q = U::from_axis_angle(Vector3<T>{T(1), T(2), T(2)}, T(0.75));
  T buf[4] = {};
  q.to_storage(buf);
  if (!(buf[0] == q.x() && buf[1] == q.y() && buf[2] == q.z() && buf[3] == q.w())) return false;
  std::array<T, 4> buf2{};
  q.to_storage(buf2);
  if (U::from_storage(buf) != q || U::from_storage(buf2) != q) return false;
  const T xyz[3] = {T(2), T(3), T(5)};
  const Vector3<T> v = Vector3<T>::from_storage(xyz);
  if (v != Vector3<T>{T(2), T(3), T(5)}) return false;
  T out[3] = {};
  (v * T(0.1)).to_storage(out);
  return Vector3<T>::from_storage(out) == v * T(0.1) && out[2] == v.z() * T(0.1);
}

static_assert(raw_storage<float>() && raw_storage<double>() && raw_storage<long double>());

// Casts between scalars, and the non-deduced scalar parameters (issue 23).
template <class T, class U>
constexpr bool casts() {
  const Vector3<T> v{T(0.5), T(-2), T(0.25)};  // exact in every floating type
  if (v.template cast<U>() != Vector3<U>{U(0.5), U(-2), U(0.25)}) return false;
  if (Vector3<U>(v) != v.template cast<U>()) return false;
  const Matrix3<T> m{T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(0.5)};
  if (m.template cast<U>()(2, 2) != U(0.5) || Matrix3<U>(m)(0, 1) != U(2)) return false;
  const auto q = UnitQuaternion<T>::from_axis_angle(Vector3<T>{T(0), T(0), T(1)}, T(0));
  if (q.template cast<U>() != UnitQuaternion<U>{}) return false;  // the identity stays exact
  const auto h = UnitQuaternion<T>::unchecked(Quaternion<T>{T(0), T(0), T(1), T(0)});
  if (UnitQuaternion<U>(h) != UnitQuaternion<U>::unchecked(Quaternion<U>{U(0), U(0), U(1), U(0)}))
    return false;
  const Transform<T> x{h, v};
  if (x.template cast<U>().translation() != Vector3<U>(v)) return false;
  if (Rotation2D<T>{}.template cast<U>() != Rotation2D<U>{}) return false;
  // t = 1 given as an int or a double, whatever T is
  const auto r = slerp(q, h, 1);
  const auto s = pow(h, 2);  // a half turn squared: the identity's other sheet, -1
  return r == h && s.w() < T(-0.999) && nlerp(q, h, 0.0) == q;
}

static_assert(casts<float, double>() && casts<double, float>() && casts<long double, float>() &&
              casts<double, long double>() && casts<float, float>());

static_assert(interpolation<float>() && interpolation<double>() && interpolation<long double>());

static_assert(representations<float>() && representations<double>() &&
              representations<long double>());

static_assert(algebra<float>() && algebra<double>() && algebra<long double>());
static_assert(rotations<float>() && rotations<double>() && rotations<long double>());
static_assert(value_types<float>() && value_types<double>() && value_types<long double>());
static_assert(math_layer<float>() && math_layer<double>() && math_layer<long double>());

// Checked input (hamilton/checked.hpp): each reason, in constant evaluation, with finite
// inputs (NaN cannot be formed there). The values are the unchecked factories'.
template <class T>
constexpr bool checked_input() {
  using hamilton::InputError;
  using U = UnitQuaternion<T>;
  using M = Matrix3<T>;
  const auto a = hamilton::checked_from_xyzw<T>(T(0.5), T(-0.5), T(0.5), T(0.5));
  if (!a.ok() || !a || a.value != U::from_xyzw(T(0.5), T(-0.5), T(0.5), T(0.5))) return false;
  const T raw[4] = {T(0), T(0), T(0), T(0)};
  const auto zero = hamilton::checked_from_xyzw(std::span<const T, 4>(raw));
  if (zero.error != InputError::not_unit || zero.value != U::identity()) return false;
  if (hamilton::checked_from_wxyz<T>(T(2), T(0), T(0), T(0)).error != InputError::not_unit) {
    return false;
  }
  if (hamilton::checked_from_wxyz<T>(T(1), T(0), T(0), T(0), T(-1)).error !=
      InputError::bad_tolerance) {
    return false;
  }
  const M rz{T(0), T(-1), T(0), T(1), T(0), T(0), T(0), T(0), T(1)};
  const auto r = hamilton::checked_from_matrix(rz);
  if (!r.ok() || r.value != U::from_matrix(rz)) return false;
  if (hamilton::checked_from_matrix(-rz).error != InputError::not_proper) return false;
  if (hamilton::checked_from_matrix(rz * T(2)).error != InputError::not_orthonormal) return false;
  // Large entries: M^T M - I is formed from M scaled by its largest entry, and from_matrix,
  // which gives the value, squares no entry beyond sqrt(max) in constant evaluation: a
  // rotation scaled by max / 2 is still that rotation.
  const T big = std::numeric_limits<T>::max() / T(2);
  return hamilton::checked_from_matrix(rz * big).error == InputError::not_orthonormal &&
         hamilton::checked_from_matrix(rz * big, std::numeric_limits<T>::infinity()).ok() &&
         U::from_matrix(rz * big) == U::from_matrix(rz);
}

static_assert(checked_input<float>() && checked_input<double>() && checked_input<long double>());

}  // namespace

namespace {

// Sim(3): Exp(0) is the identity, Log(Exp(tau)) == tau to a few eps, vee(hat) exactly, the
// Jacobians at 0 the identity and J Jinv == I, in constant evaluation.
template <class T>
constexpr bool sim3_constexpr() {
  namespace sim3 = hamilton::sim3;
  using V = hamilton::Vector3<T>;
  if (!(sim3::exp(sim3::Tangent<T>{}) == hamilton::Similarity<T>::identity())) return false;
  if (!(sim3::left_jacobian(sim3::Tangent<T>{}) == sim3::Jacobian<T>::identity())) return false;
  const sim3::Tangent<T> tau{V{T(1), T(-2), T(0.5)}, V{T(0.3), T(-0.2), T(0.9)}, T(0.7)};
  if (!(sim3::vee(sim3::hat(tau)) == tau)) return false;
  const sim3::Tangent<T> back = sim3::log(sim3::exp(tau));
  const T tol = T(64) * std::numeric_limits<T>::epsilon();
  for (std::size_t i = 0; i < 7; ++i) {
    const T d = back[i] - tau[i];
    if (d > tol || d < -tol) return false;
  }
  const auto p = sim3::left_jacobian(tau) * sim3::left_jacobian_inverse(tau);
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t j = 0; j < 7; ++j) {
      const T d = p(i, j) - (i == j ? T(1) : T(0));
      if (d > tol || d < -tol) return false;
    }
  }
  return true;
}

static_assert(sim3_constexpr<float>() && sim3_constexpr<double>() && sim3_constexpr<long double>());

}  // namespace

namespace {

// SO(2) and SE(2): Exp(0) is the identity and the Jacobians at 0 are I exactly, vee(hat) is
// exact, Log(Exp(tau)) == tau and Jr Jr^-1 == I to a few eps, the half turn's Log is +pi, in
// constant evaluation.
template <class T>
constexpr bool se2_constexpr() {
  namespace so2 = hamilton::so2;
  namespace se2 = hamilton::se2;
  using V = hamilton::Vector2<T>;
  const T tol = T(16) * std::numeric_limits<T>::epsilon();
  if (!(so2::exp(so2::Tangent<T>{}) == hamilton::Rotation2D<T>::identity())) return false;
  const so2::Tangent<T> a{T(2.5)};
  const T da = so2::log(so2::plus(hamilton::Rotation2D<T>{}, a)).angle - a.angle;
  if (da > tol || da < -tol || !(so2::vee(so2::hat(a)) == a)) return false;
  if (!(so2::minus_jacobians(so2::exp(a), so2::exp(a)).b == -so2::Jacobian<T>::identity())) {
    return false;
  }
  if (!(se2::exp(se2::Tangent<T>{}) == hamilton::Transform2D<T>::identity())) return false;
  const auto i3 = se2::Jacobian<T>::identity();
  const se2::Tangent<T> zero{};
  if (!(se2::right_jacobian(zero) == i3 && se2::left_jacobian(zero) == i3 &&
        se2::right_jacobian_inverse(zero) == i3 && se2::left_jacobian_inverse(zero) == i3)) {
    return false;
  }
  const se2::Tangent<T> tau{V{T(1), T(-2)}, T(2.5)};
  if (!(se2::vee(se2::hat(tau)) == tau)) return false;
  const se2::Tangent<T> back = se2::log(se2::exp(tau));
  for (std::size_t i = 0; i < 3; ++i) {
    const T d = back[i] - tau[i];
    if (d > tol || d < -tol) return false;
  }
  const auto p = se2::right_jacobian(tau) * se2::right_jacobian_inverse(tau);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const T d = p(i, j) - (i == j ? T(1) : T(0));
      if (d > tol || d < -tol) return false;
    }
  }
  const hamilton::Transform2D<T> half{hamilton::Rotation2D<T>::from_complex(T(-1), T(0)),
                                      V{T(1), T(2)}};
  if (!(se2::log(half).angular == hamilton::math::pi<T>)) return false;
  const auto j = se2::lminus_jacobians(half, hamilton::Transform2D<T>{});
  return hamilton::interpolate(half, half, T(0)) == half * se2::exp(se2::Tangent<T>{}) &&
         j.a == -j.b;
}

static_assert(se2_constexpr<float>() && se2_constexpr<double>() && se2_constexpr<long double>());

// SE_2(3) (hamilton/se23.hpp): Exp, Log, hat/vee, the Jacobians and their inverses, the
// adjoint, plus/minus, lplus/lminus, between and interpolate in constant evaluation.
template <class T>
constexpr bool se23_group() {
  using Tg = se23::Tangent<T>;
  using X = ExtendedPose<T>;
  using J = se23::Jacobian<T>;
  if (se23::exp(Tg{}) != X::identity()) return false;
  if (se23::right_jacobian(Tg{}) != J::identity()) return false;
  if (se23::left_jacobian_inverse(Tg{}) != J::identity()) return false;
  const Tg tau{{T(0.5), T(-1), T(2)}, {T(0.3), T(-0.2), T(0.9)}, {T(1), T(2), T(-3)}};
  if (se23::vee(se23::hat(tau)) != tau) return false;
  const X x = se23::exp(tau);
  const Tg l = se23::log(x);
  for (std::size_t i = 0; i < 9; ++i) {
    if (!near(l[i], tau[i], T(16))) return false;
  }
  const J p = se23::right_jacobian(tau) * se23::right_jacobian_inverse(tau);
  const J q = se23::left_jacobian(tau) * se23::left_jacobian_inverse(tau);
  for (std::size_t r = 0; r < 9; ++r) {
    for (std::size_t c = 0; c < 9; ++c) {
      if (!near(p(r, c), r == c ? T(1) : T(0), T(32))) return false;
      if (!near(q(r, c), r == c ? T(1) : T(0), T(32))) return false;
    }
  }
  // The half turn about z with v = (1, 2, 3), p = (4, 5, 6): by hand (tests/se23_test.cpp,
  // B132), rho = (5 pi / 2, -2 pi, 6), theta = (0, 0, pi), nu = (pi, -pi / 2, 3).
  const T pi = math::pi<T>;
  const Tg h = se23::log(
      X{UnitQuaternion<T>::from_wxyz(0, 0, 0, 1), Vector3<T>{1, 2, 3}, Vector3<T>{4, 5, 6}});
  const Tg want{{T(5) * pi / T(2), T(-2) * pi, T(6)}, {T(0), T(0), pi}, {pi, -pi / T(2), T(3)}};
  for (std::size_t i = 0; i < 9; ++i) {
    if (!near(h[i], want[i], T(16))) return false;
  }
  const X y = se23::plus(x, tau);
  const Tg m = se23::minus(y, x), lm = se23::lminus(se23::lplus(x, tau), x);
  for (std::size_t i = 0; i < 9; ++i) {
    if (!near(m[i], tau[i], T(64)) || !near(lm[i], tau[i], T(64))) return false;
  }
  if (se23::between(x, y) != x.inverse() * y) return false;
  if (interpolate(x, y, T(0)) != x) return false;
  const J ad = se23::adjoint(x) * se23::adjoint(x.inverse());
  return near(ad(4, 4), T(1), T(32)) && near(ad(6, 3), T(0), T(64)) &&
         se23::inverse_jacobian(x) == -se23::adjoint(x) &&
         se23::act_jacobians(x, Vector3<T>{1, 2, 3}).p == x.rotation().to_matrix() &&
         se23::Group::exp(tau) == x;
}

static_assert(se23_group<float>() && se23_group<double>() && se23_group<long double>());

// LieSpline::evaluate on a span (lie_spline.hpp): control points Exp(s_k z) with s_k = k / 2
// lie on a one-parameter subgroup with linear s, whose cubic B-spline is linear: at t the
// rotation by 1/2 + (t - t0) / (2 dt) about z, the velocity (0, 0, 1 / (2 dt)), no
// acceleration; a NaN-free clamp at both ends.
template <class T>
constexpr bool lie_spline_so3() {
  using S = LieSpline<so3::Group, T>;
  const UnitQuaternion<T> p[] = {
      so3::exp(Vector3<T>{0, 0, T(0)}), so3::exp(Vector3<T>{0, 0, T(0.5)}),
      so3::exp(Vector3<T>{0, 0, T(1)}), so3::exp(Vector3<T>{0, 0, T(1.5)}),
      so3::exp(Vector3<T>{0, 0, T(2)})};
  const std::span<const UnitQuaternion<T>> ps(p);
  if (!S::valid(ps, T(1), T(2)) || S::t_max(ps, T(1), T(2)) != T(5)) return false;
  const auto st = S::evaluate(ps, T(1), T(2), T(2.5));  // segment 0, u = 3/4
  const Vector3<T> angle = so3::log(st.value);
  if (!near(angle[2], T(0.5) + T(0.375), T(16)) || !near(angle[0], T(0), T(4))) return false;
  if (!near(st.velocity[2], T(0.25), T(16)) || !near(st.velocity[1], T(0), T(4))) return false;
  if (!near(st.acceleration[2], T(0), T(16))) return false;
  const auto lo = S::evaluate(ps, T(1), T(2), T(-7)), hi = S::evaluate(ps, T(1), T(2), T(9));
  return lo.value == S::evaluate(ps, T(1), T(2), T(1)).value &&
         hi.velocity == S::evaluate(ps, T(1), T(2), T(5)).velocity &&
         !S::valid(ps.first(3), T(1), T(2)) && !S::valid(ps, T(1), T(0));
}

static_assert(lie_spline_so3<float>() && lie_spline_so3<double>() && lie_spline_so3<long double>());

// Element storage (hamilton/ceres.hpp's parameter blocks): from_storage reads what
// to_storage writes, in the documented layouts.
template <class T>
constexpr bool element_storage() {
  const auto q =
      UnitQuaternion<T>::unchecked(hamilton::Quaternion<T>{T(0.5), T(0.5), T(-0.5), T(0.5)});
  const Vector3<T> t{T(1), T(2), T(3)}, v{T(4), T(5), T(6)};
  const auto r2 = hamilton::Rotation2D<T>::unchecked(T(0.6), T(0.8));
  T s[10]{};
  r2.to_storage(s);
  if (!(s[0] == T(0.6) && s[1] == T(0.8)) || !(hamilton::Rotation2D<T>::from_storage(s) == r2))
    return false;
  const hamilton::Transform2D<T> x2{r2, hamilton::Vector2<T>{T(7), T(8)}};
  x2.to_storage(s);
  if (!(s[2] == T(7) && s[3] == T(8)) || !(hamilton::Transform2D<T>::from_storage(s) == x2))
    return false;
  const hamilton::Transform<T> x3{q, t};
  x3.to_storage(s);
  if (!(s[3] == T(0.5) && s[4] == T(1) && s[6] == T(3)) ||
      !(hamilton::Transform<T>::from_storage(s) == x3))
    return false;
  const hamilton::Similarity<T> xs{q, t, T(2)};
  xs.to_storage(s);
  if (!(s[7] == T(2)) || !(hamilton::Similarity<T>::from_storage(s) == xs)) return false;
  const hamilton::ExtendedPose<T> xe{q, v, t};
  xe.to_storage(s);  // position, rotation, velocity
  if (!(s[0] == T(1) && s[3] == T(0.5) && s[7] == T(4) && s[9] == T(6))) return false;
  return hamilton::ExtendedPose<T>::from_storage(s) == xe &&
         hamilton::ExtendedPose<T>::storage_size == 10 &&
         hamilton::Similarity<T>::storage_size == 8 && hamilton::Transform<T>::storage_size == 7 &&
         hamilton::Transform2D<T>::storage_size == 4 &&
         hamilton::Rotation2D<T>::storage_size == 2 && UnitQuaternion<T>::storage_size == 4;
}

static_assert(element_storage<float>() && element_storage<double>() &&
              element_storage<long double>());

}  // namespace
