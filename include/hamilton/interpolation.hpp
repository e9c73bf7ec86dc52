// hamilton/interpolation.hpp - slerp, nlerp, squad, angular distance and averaging
// (uniform random rotations: UnitQuaternion::random in unit_quaternion.hpp).
#ifndef HAMILTON_INTERPOLATION_HPP
#define HAMILTON_INTERPOLATION_HPP

#include <array>
#include <bit>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

namespace detail {

// The great-circle arc from a to b (unit 4-vectors, any angle between them), at t.
// With p the part of b orthogonal to a and theta = atan2(|p|, a.b), slerp = cos(t theta) a + sin(t
// theta) p / |p|: nothing cancels for nearby or nearly opposite inputs, nothing divides by a
// vanishing sine (for a == b the result is a; for b == -a there is no arc and a perpendicular one
// is used), and the result is renormalised so that it is unit to rounding.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_arc(const Quaternion<T>& a,
                                                           const Quaternion<T>& b, T t) noexcept {
  const Quaternion<T> diff = b - a;
  const Quaternion<T> sum = a + b;
  const T d = diff.norm();  // scaled: no underflow for tiny angles
  const T e = sum.norm();
  // The direction of b orthogonal to a: the projection of whichever of b - a and b + a
  // is the smaller, v - a (a.v) / (a.a). Its products are small, so nothing cancels near
  // a == b nor near a == -b, and it is orthogonal to a even where |a| and |b| differ from
  // 1 in the last bit (which the identity a.b = 1 - d^2/2 would not forgive there).
  const Quaternion<T>& v = d <= e ? diff : sum;
  Quaternion<T> p = v - a * (dot(a, v) / a.squared_norm());
  T s = p.norm();
  // theta = atan2(|p|, a.b): well conditioned at both ends, also when |a| and |b| are 1
  // only to rounding (2 atan2(d, e) is not, next to b == -a).
  if (s == T(0) && d <= e) {
    // a == b: a itself (p is zero), formed so that autodiff scalars keep the derivative
    // t p' in b, which the angle (|p| has no derivative at 0) cannot carry.
    return UnitQuaternion<T>(a + p * t);
  }
  T theta = math::atan2(s, dot(a, b));
  if (s == T(0)) {
    // b == -a: every great circle through a and -a is an arc; take the one through
    // a * i, which is perpendicular to a, so the motion is about a's own x axis.
    p = a * Quaternion<T>{T(0), T(1), T(0), T(0)};
    s = T(1);
    theta = math::constants<T>::pi();
  }
  T x = t * theta;
  if constexpr (math::StandardFloat<T>) {
    if (!(math::abs(x) <= math::constants<T>::max()) && math::abs(t) <= math::constants<T>::max() &&
        theta > T(0)) {
      // A finite t so large that t theta overflows (found by fuzzing: NaN for t = -2.6e38
      // in float): the motion is periodic in t with period 2 pi / theta, and fmod is
      // exact. (At that size the ulp of t already spans many periods: any phase is as
      // good as the input.)
      x = std::fmod(t, T(2) * math::constants<T>::pi() / theta) * theta;
    }
  }
  const auto sc = math::sin_cos(x);
  // For s == 0 with a == b the limit sin(t theta) / sin(theta) is t, and p is 0 anyway.
  const T k = s == T(0) ? t : sc.sin / s;
  return UnitQuaternion<T>(a * sc.cos + p * k);
}

// Coefficients of the trigonometry-free slerp (tools/gen_slerp_polys.py: Chebyshev
// interpolants computed in long double, lowest degree first). atan(r)/r in u = r^2 on
// [0, tan^2(pi/8)]; sin(x)/x and cos(x) in u = x^2 on [0, (pi/2)^2]. Largest errors as
// shipped (coefficients rounded to T and evaluated in T by Estrin's scheme, as below;
// relative for atan and sin, absolute for cos), printed by the script: double 2.1e-16,
// 3.2e-16, 2.4e-16; float 9.3e-8, 1.8e-7, 1e-7, i.e. one or two roundings each.
template <class T>
struct SlerpPolys;
template <>
struct SlerpPolys<double> {
  static constexpr double atan[] = {
      9.9999999999999999962e-01,  -3.3333333333333186116e-01, 1.9999999999953013432e-01,
      -1.4285714280194097390e-01, 1.1111110783115909221e-01,  -9.0908977171899172215e-02,
      7.6920588888383648992e-02,  -6.6630828718621029657e-02, 5.8476993626017548509e-02,
      -5.0383258109415736928e-02, 3.8037416227136096702e-02,  -1.7875753189628084979e-02};
  static constexpr double sinc[] = {
      9.9999999999999999957e-01,  -1.6666666666666664501e-01, 8.3333333333331434832e-03,
      -1.9841269841200594432e-04, 2.7557319210530224524e-06,  -2.5052106862090310338e-08,
      1.6058940476876638034e-10,  -7.6430312302004505001e-13, 2.7217069079905161291e-15};
  static constexpr double cos[] = {
      9.9999999999999999604e-01,  -4.9999999999999973516e-01, 4.1666666666663839983e-02,
      -1.3888888888772122109e-03, 2.4801587277329333591e-05,  -2.7557316386510558560e-07,
      2.0876561709960274599e-09,  -1.1462899952768789528e-11, 4.6089643962727173722e-14};
};
template <>
struct SlerpPolys<float> {
  static constexpr float atan[] = {9.9999999937122815562e-01f, -3.3333306893048511948e-01f,
                                   1.9998183041083138054e-01f, -1.4239532669647758837e-01f,
                                   1.0569828806406349698e-01f, -6.0263052276402893748e-02f};
  static constexpr float sinc[] = {9.9999999569880901985e-01f, -1.6666657947846012027e-01f,
                                   8.3330501706717830807e-03f, -1.9809017408678554540e-04f,
                                   2.6051076353357842526e-06f};
  static constexpr float cos[] = {9.9999999977915403197e-01f, -4.9999999355437856484e-01f,
                                  4.1666636159723188839e-02f, -1.3888360284402972168e-03f,
                                  2.4760109673158089582e-05f, -2.6050657493696640274e-07f};
};

// The same tables as data members, for CUDA device code (see slerp_short_poly).
template <class T>
struct SlerpPolysCopy {
  decltype(std::to_array(SlerpPolys<T>::atan)) atan = std::to_array(SlerpPolys<T>::atan);
  decltype(std::to_array(SlerpPolys<T>::sinc)) sinc = std::to_array(SlerpPolys<T>::sinc);
  decltype(std::to_array(SlerpPolys<T>::cos)) cos = std::to_array(SlerpPolys<T>::cos);
};

// u^(2^K) by squaring (the same expressions wherever used, so compilers share them).
template <std::size_t K, class U>
HAMILTON_HOST_DEVICE constexpr U pow2k(U u) noexcept {
  if constexpr (K == 0) {
    return u;
  } else {
    const U p = pow2k<K - 1>(u);
    return p * p;
  }
}

// Estrin's scheme for c[Lo] + c[Lo+1] u + ... + c[Lo+Len-1] u^(Len-1): the lower half
// plus u^m times the upper half (m the largest power of two below Len), recursively, so
// the dependency chain is about log2(Len) multiply-adds deep instead of Len. Latency is
// what limits slerp, in the per-element and in the batch form.
template <std::size_t Lo, std::size_t Len, class C, class U>
HAMILTON_HOST_DEVICE constexpr U estrin(const C& c, U u) noexcept {
  if constexpr (Len == 1) {
    return U{} + c[Lo];  // U{} + : a scalar or a broadcast register
  } else {
    constexpr std::size_t m = std::bit_floor(Len - 1);
    constexpr auto k = static_cast<std::size_t>(std::countr_zero(m));
    return estrin<Lo, m>(c, u) + pow2k<k>(u) * estrin<Lo + m, Len - m>(c, u);
  }
}

// The polynomial sum c[i] u^i. U is T, or a SIMD register of T (batch.hpp, which passes
// coefficients already broadcast to registers, as a std::array).
template <class T, std::size_t N, class U>
HAMILTON_HOST_DEVICE constexpr U poly(const T (&c)[N], U u) noexcept {
  static_assert(N >= 2);
  return estrin<0, N>(c, u);
}
template <class V, std::size_t N>
HAMILTON_HOST_DEVICE constexpr V poly(const std::array<V, N>& c, V u) noexcept {
  static_assert(N >= 2);
  return estrin<0, N>(c, u);
}

// The arithmetic of the shorter-arc slerp without trigonometric calls, on components in
// storage order (x, y, z, w), for U = T or a SIMD register of T (the scalar type) (batch.hpp, one
// element per lane, so that both give the same bits). Given a, diff = b' - a (b' on a's side), d =
// |diff| > 0, n2 = the plain sum of squares of diff, t in (0, 1), the polynomial tables and a
// square root: theta = 4 atan(d / (2 + e)) with e = |a + b'| (tan(theta/4) by the half-angle
// formula, at most tan(pi/8)), and sin(t theta), cos(t theta) for t theta in [0, pi/2] from the
// polynomials; q receives the renormalised result.
template <class T, class U, class Polys, class Sqrt>
HAMILTON_HOST_DEVICE constexpr void slerp_poly_core(const U (&a)[4], const U (&diff)[4], U d, U n2,
                                                    U t, const Polys& p, Sqrt sqrt,
                                                    U (&q)[4]) noexcept {
  // |a + b'| from |a + b'|^2 + |b' - a|^2 = 2 |a|^2 + 2 |b'|^2 = 4: at least sqrt(2) on
  // the shorter arc, so the subtraction loses nothing; independent of d's square root.
  const U e = sqrt(T(4) - n2);
  // One division for both quotients: r = d / (2 + e) and 1 / sin(theta) = 2 / (d e).
  const U de = d * e;
  const U inv = T(1) / ((T(2) + e) * de);
  const U r = d * (de * inv);  // de * inv = 1 / (2 + e), about 1/4: no underflow
  const U inv_s = T(2) * (T(2) + e) * inv;
  const U theta = T(4) * r * poly(p.atan, r * r);
  const U x = t * theta;
  const U x2 = x * x;
  const U k = x * poly(p.sinc, x2) * inv_s;  // sin(t theta) / sin(theta)
  const U c = poly(p.cos, x2);
  // The unit direction of b' orthogonal to a, times sin(theta), is diff + a d^2 / 2; d^2
  // from the rounded d (underflow is harmless in this correction term).
  const U h = (d * d) / T(2);
  for (int i = 0; i < 4; ++i) q[i] = a[i] * c + (diff[i] + a[i] * h) * k;
  // |q| = 1 + delta with delta of a few ulp: 1/sqrt(|q|^2) = 3/2 - |q|^2/2 + O(delta^2),
  // so one Newton step from 1 renormalises to rounding without a square root or a
  // division. The sum in storage order, as squared_norm().
  const U f = T(1.5) - T(0.5) * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (U& qi : q) qi = qi * f;
}

// The shorter-arc slerp for 0 < t < 1 and a.b >= 0 without trigonometric calls:
// slerp_poly_core. Below |b' - a|^2 = min/eps (|b' - a| < 3e-16 for float, 1e-146 for
// double) the chord itself, a + t (b' - a), normalised: sin(t theta)/sin(theta) differs
// from t by a relative theta^2/6 < 1e-31 there, far below rounding, and the kernel's
// 1/(d e) would overflow for subnormal d (found by fuzzing: NaN for a 1e-42 gap in float).
// Pure arithmetic, so the same at compile time and at run time when the compiler does
// not fuse multiply-adds (-ffp-contract=off; with contraction the two differ by a few
// ulp).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_short_poly(const Quaternion<T>& a,
                                                                  const Quaternion<T>& b,
                                                                  T t) noexcept {
  const Quaternion<T> diff = b - a;
  const T d = diff.norm();
  if (d == T(0)) return UnitQuaternion<T>::unchecked(a);
  if (!(diff.squared_norm() >= lowest_safe_squared_norm<T>()))
    return UnitQuaternion<T>(a + diff * t);
  const T av[4] = {a.x(), a.y(), a.z(), a.w()};
  const T dv[4] = {diff.x(), diff.y(), diff.z(), diff.w()};
  T q[4];
#if defined(__CUDA_ARCH__)
  // Device code cannot read a host class's static arrays, only copy them in a constant
  // expression: the tables as members of a local constant.
  constexpr SlerpPolysCopy<T> polys{};
#else
  constexpr SlerpPolys<T> polys{};
#endif
  slerp_poly_core<T>(
      av, dv, d, diff.squared_norm(), t, polys, [](T v) { return math::sqrt(v); }, q);
  return UnitQuaternion<T>::unchecked(Quaternion<T>{q[3], q[0], q[1], q[2]});
}

// q or -q, whichever is on ref's side of the double cover (ref.q >= 0).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> on_side_of(const UnitQuaternion<T>& ref,
                                                            const UnitQuaternion<T>& q) noexcept {
  return dot(ref, q) < T(0) ? -q : q;
}

}  // namespace detail

/// Spherical linear interpolation along the shorter arc: b is replaced by -b when
/// a.b < 0 (the same rotation), so the motion is the shortest one from a to b, at
/// constant angular velocity: q(t) = (b a^-1)^t a. t = 0 gives a and t = 1 gives b
/// exactly (b as given, not -b); other t, also outside [0, 1], move along the same great
/// circle. For b = -a (the same rotation as a) every t gives that rotation (a itself
/// for every t but t = 1, which gives b = -a). Unit to rounding.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp(const UnitQuaternion<T>& a,
                                                       const UnitQuaternion<T>& b, T t) noexcept {
  if (t == T(0)) return a;
  if (t == T(1)) return b;
  const Quaternion<T> qa = a.quaternion();
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (t > T(0) && t < T(1)) {
      // The side of the double cover by a sign multiplication (a select, not a branch:
      // for random inputs the sign is unpredictable); the same predicate as everywhere.
      const T sign = dot(a, b) < T(0) ? T(-1) : T(1);
      return detail::slerp_short_poly(qa, b.quaternion() * sign, t);
    }
  }
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  return detail::slerp_arc(qa, qb, t);
}

/// Spherical linear interpolation along the arc actually given, from a to b as 4-vectors
/// (which for a.b < 0 is the longer way round as rotations). For b = -a the arc is the
/// one through a * i (a turn about a's own x axis), documented because it is a choice.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> slerp_long(const UnitQuaternion<T>& a,
                                                            const UnitQuaternion<T>& b,
                                                            T t) noexcept {
  if (t == T(0)) return a;
  if (t == T(1)) return b;
  return detail::slerp_arc(a.quaternion(), b.quaternion(), t);
}

/// Normalised linear interpolation along the shorter arc: ((1 - t) a + t b') / |...|,
/// b' = +-b as in slerp. Cheaper than slerp and the same path, but not at constant angular
/// velocity: for a half-turn between a and b the rotation angle lags slerp's by up to
/// 0.142 rad (8.1 degrees), near t = 0.24.
/// t = 0 and 1 give a and b exactly; b = -a gives a for every t.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> nlerp(const UnitQuaternion<T>& a,
                                                       const UnitQuaternion<T>& b, T t) noexcept {
  if (t == T(0)) return a;
  if (t == T(1)) return b;
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  const Quaternion<T> m = a.quaternion() * (T(1) - t) + qb * t;
  if (m == Quaternion<T>{}) return a;  // only for t = 1/2 between exact opposites
  return UnitQuaternion<T>(m);
}

/// The rotation angle of a^-1 b, in [0, pi]: 4 atan2(|a - b'|, |a + b'|) with b' = +-b on
/// a's side, accurate at 1e-8 rad and at pi, the same for b and -b.
template <class T>
HAMILTON_HOST_DEVICE constexpr T angular_distance(const UnitQuaternion<T>& a,
                                                  const UnitQuaternion<T>& b) noexcept {
  const Quaternion<T> qb = detail::on_side_of(a, b).quaternion();
  return T(4) * math::atan2((a.quaternion() - qb).norm(), (a.quaternion() + qb).norm());
}

namespace detail {

// Eigenvector of the largest eigenvalue of a symmetric 4x4 matrix, by cyclic Jacobi
// rotations (no trigonometry: t = sign(z) / (|z| + sqrt(z^2 + 1))), to convergence.
// Deterministic and the same at compile time and at run time.
template <class T>
HAMILTON_HOST_DEVICE constexpr Quaternion<T> largest_eigenvector4(T (&m)[4][4]) noexcept {
  T v[4][4] = {};
  for (int i = 0; i < 4; ++i) v[i][i] = T(1);
  for (int sweep = 0; sweep < 50; ++sweep) {
    T off = T(0);
    for (int p = 0; p < 4; ++p) {
      for (int q = p + 1; q < 4; ++q) off += m[p][q] * m[p][q];
    }
    if (off == T(0)) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (m[p][q] == T(0)) continue;
        // An off-diagonal entry below eps^2 of its diagonal no longer changes anything:
        // drop it (which also bounds |z| by about 1/eps^2, so z^2 cannot overflow).
        const T eps = math::constants<T>::epsilon();
        if (math::abs(m[p][q]) <= eps * eps * (math::abs(m[p][p]) + math::abs(m[q][q]))) {
          m[p][q] = m[q][p] = T(0);
          continue;
        }
        const T z = (m[q][q] - m[p][p]) / (T(2) * m[p][q]);
        const T t = (z >= T(0) ? T(1) : T(-1)) / (math::abs(z) + math::sqrt(z * z + T(1)));
        const T c = T(1) / math::sqrt(t * t + T(1));
        const T s = t * c;
        for (auto& row : m) {  // columns p, q of m
          const T mkp = row[p], mkq = row[q];
          row[p] = c * mkp - s * mkq;
          row[q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < 4; ++k) {  // rows p, q of m
          const T mpk = m[p][k], mqk = m[q][k];
          m[p][k] = c * mpk - s * mqk;
          m[q][k] = s * mpk + c * mqk;
        }
        m[p][q] = m[q][p] = T(0);  // what the rotation was chosen to achieve
        for (auto& row : v) {
          const T vkp = row[p], vkq = row[q];
          row[p] = c * vkp - s * vkq;
          row[q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (m[i][i] > m[best][best]) best = i;
  }
  // Rows of v are the components w, x, y, z.
  return {v[0][best], v[1][best], v[2][best], v[3][best]};
}

}  // namespace detail

/// The average rotation of Markley, Cheng, Crassidis and Oshman ("Averaging
/// Quaternions", JGCD 30(4), 2007): the unit eigenvector of the largest eigenvalue of
/// M = sum w_i q_i q_i^T, which minimises the weighted sum of squared chordal distances
/// |R - R_i|_F^2. q and -q count as the same rotation (q q^T does not see the sign).
/// Weights must be finite, >= 0 and as many as the rotations (HAMILTON_ASSERT; past it,
/// missing weights count as 1, negative ones are used as given, and a NaN or infinite one
/// gives all NaN); unweighted means all 1. Empty input,
/// or all weights zero, gives the identity. The result is returned with w >= 0
/// (canonical()); when the largest eigenvalue is not unique (rotations spread so evenly
/// that no average is defined) one of its eigenvectors is returned.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(std::span<const UnitQuaternion<T>> qs,
                                                         std::span<const T> weights) noexcept {
  HAMILTON_ASSERT(weights.empty() || weights.size() == qs.size(),
                  "average: as many weights as rotations");
  T m[4][4] = {};
  T total = T(0);
  T wmax = T(0);  // weights are divided by the largest, so no sum can overflow
  bool finite = true;
  for (std::size_t n = 0; n < weights.size() && n < qs.size(); ++n) {  // the weights used
    HAMILTON_ASSERT(!(weights[n] < T(0)), "average: negative weight");
    HAMILTON_ASSERT(math::abs(weights[n]) <= math::constants<T>::max(),
                    "average: weights must be finite");
    finite = finite && math::abs(weights[n]) <= math::constants<T>::max();
  }
  if (!finite) {  // a NaN or infinite weight: NaN (reported above)
    const T nan = math::constants<T>::quiet_nan();
    return UnitQuaternion<T>::unchecked(Quaternion<T>{nan, nan, nan, nan});
  }
  for (std::size_t n = 0; n < qs.size(); ++n) {
    const T wgt = n < weights.size() ? weights[n] : T(1);
    wmax = wgt > wmax ? wgt : wmax;
  }
  if (!(wmax > T(0))) return {};
  for (std::size_t n = 0; n < qs.size(); ++n) {
    const T wgt = (n < weights.size() ? weights[n] : T(1)) / wmax;
    if (wgt == T(0)) continue;
    const T c[4] = {qs[n].w(), qs[n].x(), qs[n].y(), qs[n].z()};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] += wgt * c[i] * c[j];
    }
    total += wgt;
  }
  if (!(total > T(0))) return {};
  for (auto& row : m) {
    for (T& e : row) e /= total;  // scale-free, and keeps the Jacobi sums in range
  }
  return UnitQuaternion<T>(detail::largest_eigenvector4(m)).canonical();
}

/// The unweighted average (all weights 1).
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> average(
    std::span<const UnitQuaternion<T>> qs) noexcept {
  return average(qs, std::span<const T>{});
}

/// Shoemake's squad control point for key q between its neighbours prev and next:
/// s = q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4), with the neighbours taken on q's
/// side of the double cover.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad_control(
    const UnitQuaternion<T>& prev, const UnitQuaternion<T>& q,
    const UnitQuaternion<T>& next) noexcept {
  const UnitQuaternion<T> p = detail::on_side_of(q, prev);
  const UnitQuaternion<T> n = detail::on_side_of(q, next);
  const UnitQuaternion<T> qi = q.inverse();
  const Quaternion<T> l = log((qi * n).quaternion()) + log((qi * p).quaternion());
  const Quaternion<T> e = exp(l * T(-0.25));
  return UnitQuaternion<T>(q.quaternion() * e);
}

/// Shoemake's spherical quadrangle interpolation between keys q0 and q1 with control
/// points s0 and s1 (from squad_control):
/// slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 t (1 - t)). q0 at t = 0, q1 at t = 1.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad(const UnitQuaternion<T>& q0,
                                                       const UnitQuaternion<T>& q1,
                                                       const UnitQuaternion<T>& s0,
                                                       const UnitQuaternion<T>& s1, T t) noexcept {
  const UnitQuaternion<T> outer = slerp_long(q0, q1, t);
  const UnitQuaternion<T> inner = slerp_long(s0, s1, t);
  return slerp_long(outer, inner, T(2) * t * (T(1) - t));
}

/// The squad spline through keys at u = 0, 1, ..., n - 1 (uniform spacing): segment
/// floor(u) with t = u - floor(u); consecutive keys are taken on the same side of the
/// double cover (each flipped if needed), so the curve takes the shorter way between
/// them. Tangents are continuous at the keys (C^1); at the end keys the control point is
/// the key itself. u is clamped to [0, n - 1]; one key gives that key; no keys the
/// identity. Cost: the sign chain is walked from key 0, O(floor(u)) per call.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> squad_spline(
    std::span<const UnitQuaternion<T>> keys, T u) noexcept {
  const std::size_t n = keys.size();
  if (n == 0) return {};
  if (n == 1 || !(u > T(0))) return keys[0];
  if (u >= static_cast<T>(n - 1)) {
    // Same sign as the path arrives: flip along the chain from key 0.
    UnitQuaternion<T> k = keys[0];
    for (std::size_t i = 1; i < n; ++i) k = detail::on_side_of(k, keys[i]);
    return k;
  }
  auto seg = static_cast<std::size_t>(u);  // u in (0, n - 1): floor
  if (seg + 2 > n) seg = n - 2;
  const T left = u - static_cast<T>(seg);
  // Keys seg-1 .. seg+2 on a consistent sheet, walking the chain from key 0.
  UnitQuaternion<T> chain = keys[0];
  UnitQuaternion<T> k[4] = {};
  for (std::size_t i = 0; i < n && i <= seg + 2; ++i) {
    if (i > 0) chain = detail::on_side_of(chain, keys[i]);
    if (i + 1 >= seg && i <= seg + 2) k[i + 1 - seg] = chain;
  }
  const UnitQuaternion<T> s0 = seg == 0 ? k[1] : squad_control(k[0], k[1], k[2]);
  const UnitQuaternion<T> s1 = seg + 2 >= n ? k[2] : squad_control(k[1], k[2], k[3]);
  return squad(k[1], k[2], s0, s1, left);
}

}  // namespace hamilton

#endif  // HAMILTON_INTERPOLATION_HPP
