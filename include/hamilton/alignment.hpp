// SPDX-License-Identifier: MIT
// hamilton/alignment.hpp - rotations from vectors: Wahba's problem (align_vectors), TRIAD
// (from_two_vector_pairs) and the camera's look_at.
//
// Convention, SciPy's Rotation.align_vectors: the rotation C takes b to a, and minimises the
// loss 1/2 sum w_i |a_i - C b_i|^2. align_vectors solves it by Davenport's q-method (Markley
// and Crassidis, "Fundamentals of Spacecraft Attitude Determination and Control", 2014,
// section 5.5): with the attitude profile matrix B = sum w_i a_i b_i^T, the loss is
// 1/2 sum w_i (|a_i|^2 + |b_i|^2) - q^T K q, where, for hamilton's active rotation,
//   K = [ tr B   z^T           ]   z = (B32 - B23, B13 - B31, B21 - B12),  S = B + B^T,
//       [ z      S - (tr B) I  ]
// so the optimal q is the eigenvector of K's largest eigenvalue (detail/eigen4.hpp, the
// Jacobi solver of average()).
#ifndef HAMILTON_ALIGNMENT_HPP
#define HAMILTON_ALIGNMENT_HPP

#include <cstddef>
#include <limits>
#include <span>

#include "hamilton/config.hpp"
#include "hamilton/detail/containers.hpp"
#include "hamilton/detail/eigen4.hpp"
#include "hamilton/detail/rotation_kernels.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"
#include "hamilton/vector3.hpp"

namespace hamilton {

/// The result of align_vectors.
template <Real T>
struct Alignment {
  UnitQuaternion<T> rotation;  ///< C, taking b to a; w >= 0
  /// sqrt(sum w_i |a_i - C b_i|^2) = sqrt(2 loss), from the residuals (exact data gives a
  /// few eps of the vectors' size, where SciPy 1.10's sqrt(sum w (|a|^2 + |b|^2) - 2 sum s)
  /// cancels). Pairs with an infinite weight are left out of the sum.
  T rssd;
  /// SciPy's sensitivity matrix, mean(w) / zeta (kappa I + B B^T) with zeta and kappa the
  /// symmetric functions (s1 + s2)(s2 + s3)(s3 + s1) and s1 s2 + s2 s3 + s3 s1 of B's
  /// singular values with the last one's sign that of det B (taken from B and the optimal
  /// q^T K q, with no SVD). Where the rotation is undetermined (one pair, collinear sets,
  /// no data: B of rank <= 1) every entry is +inf; with an infinite weight all are NaN.
  Matrix3<T> sensitivity;
};

namespace detail {

// The rotation about the unit axis u that best turns the vectors pb_i = u x b_i onto
// pa_i = u x a_i (weights w_i), as an angle: maximising sum w_i a_i . R_u(phi) b_i gives
// phi = atan2(sum w u . (pb x pa), sum w pb . pa). 0 when the sums vanish.
template <class T>
struct TwistSums {
  T sin = T(0), cos = T(0);
  HAMILTON_HOST_DEVICE constexpr void add(const Vector3<T>& u, const Vector3<T>& a,
                                          const Vector3<T>& b, T w) noexcept {
    const Vector3<T> pa = u.cross(a);
    const Vector3<T> pb = u.cross(b);
    // A pair along u (to rounding) says nothing about the angle about u.
    const T tol = T(4) * math::constants<T>::epsilon();
    if (!(pa.norm() > tol * a.norm()) || !(pb.norm() > tol * b.norm())) return;
    sin += w * u.dot(pb.cross(pa));
    cos += w * pb.dot(pa);
  }
  [[nodiscard]] HAMILTON_HOST_DEVICE constexpr T angle() const noexcept {
    if (math::detail::exactly_equal(sin, T(0)) && math::detail::exactly_equal(cos, T(0)))
      return T(0);
    return math::atan2(sin, cos);
  }
};

template <class T>
HAMILTON_HOST_DEVICE constexpr bool has_nan(const Vector3<T>& v) noexcept {
  return math::detail::is_nan(v[0]) || math::detail::is_nan(v[1]) || math::detail::is_nan(v[2]);
}

template <class T>
HAMILTON_HOST_DEVICE constexpr Matrix3<T> nan_matrix3() noexcept {
  const T n = math::constants<T>::quiet_nan();
  return {n, n, n, n, n, n, n, n, n};
}

template <class T>
HAMILTON_HOST_DEVICE constexpr T frobenius_dot(const Matrix3<T>& a, const Matrix3<T>& b) noexcept {
  T s = T(0);
  for (std::size_t i = 0; i < 9; ++i) s += a.data()[i] * b.data()[i];
  return s;
}

// B has rank <= 1 to rounding: every 2x2 minor (the cofactors) is below eps |B|^2.
template <class T>
HAMILTON_HOST_DEVICE constexpr bool rank_at_most_one(const Matrix3<T>& m) noexcept {
  T cof = T(0);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const T c = m(i1, j1) * m(i2, j2) - m(i1, j2) * m(i2, j1);
      cof += c * c;
    }
  }
  const T f2 = squared_frobenius(m);
  const T tol = T(16) * math::constants<T>::epsilon();
  return cof <= tol * tol * f2 * f2;
}

// 2^(e/6), e the exponent range of T's floating type: components and weights up to this
// bound keep every product w a_i b_j, every residual |a - C b|^2 w and their sums of up to
// 2^(e/3) terms finite, so align_vectors can form them unscaled in one pass.
template <class T>
HAMILTON_HOST_DEVICE constexpr math::RealOf<T> direct_range() noexcept {
  using R = math::RealOf<T>;
  R x = R(1);
  for (int i = 0; i < std::numeric_limits<R>::max_exponent / 6; ++i) x *= R(2);
  return x;
}

// The q-method on B (entries in range): the eigenvector of K's largest eigenvalue.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> q_method(const Matrix3<T>& b) noexcept {
  const T tr = b.trace();
  const T z[3] = {b(2, 1) - b(1, 2), b(0, 2) - b(2, 0), b(1, 0) - b(0, 1)};
  T k[4][4] = {};
  k[0][0] = tr;
  for (std::size_t i = 0; i < 3; ++i) {
    k[0][i + 1] = k[i + 1][0] = z[i];
    for (std::size_t j = 0; j < 3; ++j) k[i + 1][j + 1] = b(i, j) + b(j, i) - (i == j ? tr : T(0));
  }
  return UnitQuaternion<T>(largest_eigenvector4(k)).canonical();
}

template <class T, class A, class B>
HAMILTON_HOST_DEVICE constexpr Alignment<T> align_vectors_of(const A& a, const B& b,
                                                             std::span<const T> weights) noexcept;

}  // namespace detail

/// The rotation C (b to a) that minimises 1/2 sum w_i |a_i - C b_i|^2 (Wahba's problem,
/// SciPy's Rotation.align_vectors), by Davenport's q-method; with its rssd and SciPy's
/// sensitivity matrix (see Alignment). Weights are optional (all 1) and, if given, as many
/// as the pairs; a and b must have the same length (HAMILTON_ASSERT; past it, the first
/// min(sizes) pairs, and missing weights count as 1). The vectors need not be unit.
/// - Zero vectors and zero weights add nothing; with no data left (no pairs, all weights
///   0, all vectors 0) the result is the identity.
/// - One pair, or a set whose B has rank 1 (all a on one line and all b on one line, for
///   example), leaves the turn about a line free: the result is then the smallest rotation
///   that fits, from_two_vectors(v, u) for B ~ s u v^T (v along B's largest row, u along
///   B v); one pair gives from_two_vectors(b, a) exactly, an antiparallel pair a half turn.
/// - An optimum that is not unique for a B of full rank (K's largest eigenvalue repeated,
///   as for B = -I) gives one of the optimal rotations; its sensitivity is then infinite,
///   NaN or very large (zeta is 0 to rounding).
/// - Infinite weights: the pairs that have them are fitted alone, with equal weights; if
///   they leave the turn about a line free (one pair, or B of rank 1), the finite pairs fix
///   that turn by their best fit. So a single infinite-weight pair is aligned exactly.
/// - A NaN in any vector or weight, a negative weight (HAMILTON_ASSERT), or a vector whose
///   length overflows (an infinite component, or finite ones beyond the largest finite
///   length): rotation, rssd and sensitivity all NaN.
/// Inputs with every component and weight within 2^(e/6) (e the exponent range: 2^21 for
/// float, 2^170 for double) are summed unscaled in one pass; others are scaled by the
/// largest weight and lengths first, so no product overflows. Both give the rotation to
/// rounding.
template <class T>
HAMILTON_HOST_DEVICE constexpr Alignment<T> align_vectors(
    std::span<const Vector3<T>> a, std::span<const Vector3<T>> b,
    std::span<const T> weights = {}) noexcept {
  return detail::align_vectors_of<T>(a, b, weights);
}

namespace detail {
// align_vectors over any views of points (detail/containers.hpp): spans of Vector3, Eigen
// 3-vectors or matrix columns, each pair read as Vector3 values.
template <class T, class A, class B>
HAMILTON_HOST_DEVICE constexpr Alignment<T> align_vectors_of(const A& a, const B& b,
                                                             std::span<const T> weights) noexcept {
  HAMILTON_ASSERT(a.size() == b.size(), "align_vectors: as many vectors in a as in b");
  HAMILTON_ASSERT(weights.empty() || weights.size() == a.size(),
                  "align_vectors: as many weights as pairs");
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  const T inf = math::constants<T>::infinity();
  const auto weight = [&](std::size_t i) { return i < weights.size() ? weights[i] : T(1); };
  const T nan = math::constants<T>::quiet_nan();
  const Alignment<T> invalid{UnitQuaternion<T>::unchecked(detail::nan_quaternion<T>()), nan,
                             detail::nan_matrix3<T>()};
  // The common case in one pass: every component within +-2^(e/6) and every weight in
  // [0, 2^(e/6)] (which also excludes NaN, infinity and negative weights), so B is formed
  // unscaled; B's largest entry must be normal (2^(-e/2) or more) and B of rank >= 2. Any
  // other input takes the scaled path below, which gives the same rotation to rounding.
  {
    const T hi = T(detail::direct_range<T>());
    Matrix3<T> m{};
    T wsum = T(0), big = T(0);
    const auto bigger = [](T x, T y) { return y > x ? y : x; };
    for (std::size_t i = 0; i < n; ++i) {
      const T w = weight(i);
      const Vector3<T>& av = a[i];
      const Vector3<T>& bv = b[i];
      // Maxima without branches; a NaN is not caught by them but reaches m or wsum (a NaN
      // or infinite component times anything, 0 included, is NaN or infinite).
      // A tree per pair, then one update: the loop-carried chain is one max long.
      const T ma = bigger(bigger(math::abs(av[0]), math::abs(av[1])), math::abs(av[2]));
      const T mb = bigger(bigger(math::abs(bv[0]), math::abs(bv[1])), math::abs(bv[2]));
      const T mw = w < T(0) ? inf : w;  // a negative weight fails the range test
      big = bigger(big, bigger(bigger(ma, mb), mw));
      const Vector3<T> wa = av * w;
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) m(r, c) += wa[r] * bv[c];
      }
      wsum += w;
    }
    T total = wsum;  // finite (not NaN, not infinite) iff every entry of m and wsum is
    for (std::size_t k = 0; k < 9; ++k) total += m.data()[k];
    const bool direct = big <= hi && math::abs(total) <= math::constants<T>::max();
    const T c = detail::max_abs_entry(m);
    if (direct && c >= T(1) / (hi * hi * hi) && !detail::rank_at_most_one(m)) {
      const Matrix3<T> bs = m * (T(1) / c);  // entries in [-1, 1], for the eigensolver
      const UnitQuaternion<T> rot = detail::q_method(bs);
      const Matrix3<T> r = rot.to_matrix();
      T r2 = T(0);
      for (std::size_t i = 0; i < n; ++i) {
        const Vector3<T> d = a[i] - r * b[i];
        r2 += weight(i) * d.squared_norm();
      }
      const T lambda = detail::frobenius_dot(r, bs);
      const T kappa = (lambda * lambda - detail::squared_frobenius(bs)) / T(2);
      const T zeta = lambda * kappa - bs.determinant();
      const T mean_w = wsum / static_cast<T>(n);
      return {rot, math::sqrt(r2),
              (Matrix3<T>::identity() * kappa + bs * bs.transpose()) * (mean_w / (zeta * c))};
    }
  }
  // The scaled path. Validation, and the scales: the largest finite weight and the largest
  // lengths over the pairs that contribute (positive weight, both vectors nonzero), so
  // that no contributing weight ratio underflows for want of a larger one that contributes
  // nothing.
  T wmax = T(0), sa = T(0), sb = T(0);
  bool any_inf = false;
  for (std::size_t i = 0; i < n; ++i) {
    const T w = weight(i);
    HAMILTON_ASSERT(!(w < T(0)), "align_vectors: negative weight");
    if (math::detail::is_nan(w) || w < T(0) || detail::has_nan(a[i]) || detail::has_nan(b[i])) {
      return invalid;
    }
    const T na = a[i].norm(), nb = b[i].norm();
    if (math::detail::exactly_equal(na, inf) || math::detail::exactly_equal(nb, inf))
      return invalid;
    any_inf = any_inf || math::detail::exactly_equal(w, inf);
    if (!(w > T(0)) || math::detail::exactly_equal(na, T(0)) ||
        math::detail::exactly_equal(nb, T(0)))
      continue;
    if (!math::detail::exactly_equal(w, inf) && w > wmax) wmax = w;
    sa = na > sa ? na : sa;
    sb = nb > sb ? nb : sb;
  }
  // Divided, not multiplied by a reciprocal: 1 / sa overflows for a subnormal sa.
  const auto scaled_a = [&](std::size_t i) { return sa > T(0) ? a[i] / sa : a[i]; };
  const auto scaled_b = [&](std::size_t i) { return sb > T(0) ? b[i] / sb : b[i]; };
  const auto contributes = [&](std::size_t i) {
    return weight(i) > T(0) && !(a[i] == Vector3<T>{}) && !(b[i] == Vector3<T>{});
  };
  // B over the finite weights, and B over the infinite ones (weight 1 each), both scaled;
  // how many pairs each has, and the last of them.
  Matrix3<T> bf{}, bi{};
  std::size_t nf = 0, ni = 0, kf = n, ki = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!contributes(i)) continue;
    const T w = weight(i);
    const bool infinite = math::detail::exactly_equal(w, inf);
    const T ws = infinite ? T(1) : w / wmax;
    const Vector3<T> av = scaled_a(i), bv = scaled_b(i);
    Matrix3<T>& m = infinite ? bi : bf;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) m(r, c) += ws * av[r] * bv[c];
    }
    (infinite ? ni : nf) += 1;
    (infinite ? ki : kf) = i;
  }
  // Each B divided by its largest entry, so that mixed scales (heavy short pairs beside
  // light long ones) cannot leave entries whose squares underflow in the rank test or the
  // eigensolver. cf is kept for the sensitivity.
  const T cf = detail::max_abs_entry(bf), ci = detail::max_abs_entry(bi);
  // Divided entry by entry: 1 / cf overflows for a subnormal cf.
  for (std::size_t i = 0; i < 9; ++i) {
    if (cf > T(0)) bf.data()[i] /= cf;
    if (ci > T(0)) bi.data()[i] /= ci;
  }
  // The smallest rotation for a set whose B has rank 1, B ~ s u v^T: v from B's largest
  // row, u along B v, so that u^T C v = 1 and the objective tr(C^T B) is |s|. One pair
  // gives from_two_vectors(b, a) itself. Returns the rotation and the a-side line u.
  struct Line {
    UnitQuaternion<T> rotation;
    Vector3<T> u;
  };
  const auto line_fit = [&](const Matrix3<T>& m, std::size_t count, std::size_t k) -> Line {
    if (count == 1) {
      return {UnitQuaternion<T>::from_two_vectors(b[k], a[k]), scaled_a(k).normalized()};
    }
    std::size_t best = 0;
    for (std::size_t r = 1; r < 3; ++r) {
      if (m.row(r).squared_norm() > m.row(best).squared_norm()) best = r;
    }
    const Vector3<T> v = m.row(best).normalized();
    const Vector3<T> u = (m * v).normalized();
    return {UnitQuaternion<T>::from_two_vectors(v, u), u};
  };
  UnitQuaternion<T> rot{};
  bool determined = false;  // whether the pairs fix the rotation (B of rank >= 2)
  const bool use_inf = ni > 0;
  const Matrix3<T>& primary = use_inf ? bi : bf;
  if (use_inf || nf > 0) {
    if (!detail::rank_at_most_one(primary)) {
      rot = detail::q_method(primary);
      determined = !use_inf;
    } else {
      const Line l = use_inf ? line_fit(bi, ni, ki) : line_fit(bf, nf, kf);
      rot = l.rotation;
      if (use_inf && nf > 0) {
        // The turn about the primary line that best fits the finite pairs.
        detail::TwistSums<T> sums;
        for (std::size_t i = 0; i < n; ++i) {
          const T w = weight(i);
          if (!contributes(i) || math::detail::exactly_equal(w, inf)) continue;
          sums.add(l.u, scaled_a(i), rot * scaled_b(i), w / wmax);
        }
        rot = UnitQuaternion<T>::from_axis_angle(l.u, sums.angle()) * rot;
      }
      rot = rot.canonical();
    }
  }
  // rssd from the residuals, over the pairs of positive finite weight, scaled by the
  // largest length among them and their largest weight (zero vectors included).
  T s = T(0), wr = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T w = weight(i);
    if (!(w > T(0)) || math::detail::exactly_equal(w, inf)) continue;
    const T na = a[i].norm(), nb = b[i].norm();
    s = na > s ? na : s;
    s = nb > s ? nb : s;
    wr = w > wr ? w : wr;
  }
  T r2 = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T w = weight(i);
    if (!(w > T(0)) || math::detail::exactly_equal(w, inf)) continue;
    const Vector3<T> r = s > T(0) ? a[i] / s - rot * (b[i] / s) : Vector3<T>{};
    r2 += (w / wr) * r.squared_norm();
  }
  // sqrt(r2) sqrt(wr) first: neither factor overflows, so the product with s overflows
  // only when rssd itself does.
  const T rssd = math::sqrt(r2) * math::sqrt(wr) * s;
  // Sensitivity, from the normalised finite B (B = wmax sa sb cf bf): lambda = tr(C^T bf),
  // kappa = (lambda^2 - |bf|^2) / 2, zeta = lambda kappa - det bf, and
  // mean(w) / (wmax sa sb cf zeta) (kappa I + bf bf^T).
  Matrix3<T> sens = detail::nan_matrix3<T>();
  if (!any_inf && !determined) {
    for (std::size_t i = 0; i < 9; ++i) sens.data()[i] = inf;
  } else if (!any_inf) {
    const T lambda = detail::frobenius_dot(rot.to_matrix(), bf);
    const T kappa = (lambda * lambda - detail::squared_frobenius(bf)) / T(2);
    const T zeta = lambda * kappa - bf.determinant();
    T mean_ratio = T(0);  // mean(w) / wmax
    for (std::size_t i = 0; i < n; ++i) mean_ratio += weight(i) / wmax;
    mean_ratio /= static_cast<T>(n);
    sens = (Matrix3<T>::identity() * kappa + bf * bf.transpose()) *
           ((((mean_ratio / sa) / sb) / cf) / zeta);
  }
  return {rot, rssd, sens};
}
}  // namespace detail

/// align_vectors over any containers of points (docs/reference.md, "Containers"):
/// contiguous ranges of Vector3 or of Eigen 3-vectors (std::vector<Eigen::Vector3d>,
/// std::array, std::span), or Eigen matrices of 3 rows (Matrix3Xd, Map, Ref), mixed as
/// wanted, without a copy; the scalar is theirs. The same result, bit for bit, as the span
/// overload. Weights as there (none: all 1).
template <class A, class B>
requires detail::Points<const A> && detail::Points<const B> &&
    std::is_same_v<detail::container_scalar_t<A>, detail::container_scalar_t<B>>
[[nodiscard]] constexpr Alignment<detail::container_scalar_t<A>> align_vectors(
    const A& a, const B& b,
    std::type_identity_t<std::span<const detail::container_scalar_t<A>>> weights = {}) noexcept {
  return detail::align_vectors_of<detail::container_scalar_t<A>>(detail::view_of(a),
                                                                 detail::view_of(b), weights);
}

/// The TRIAD rotation (Black, 1964): b1 goes exactly to a1's direction, and b2 into the
/// half plane of a1 and a2 on a2's side (as near a2 as the first pair allows). Vectors
/// need not be unit. If a2 or b2 is parallel to its first vector (to 4 eps) or zero, the
/// second pair says nothing: the result is from_two_vectors(b1, a1). If a1 or b1 is zero,
/// the first pair says nothing: from_two_vectors(b2, a2). NaN gives all NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> from_two_vector_pairs(
    const Vector3<T>& a1, const Vector3<T>& b1, const Vector3<T>& a2,
    const Vector3<T>& b2) noexcept {
  if (detail::has_nan(a1) || detail::has_nan(b1) || detail::has_nan(a2) || detail::has_nan(b2)) {
    return UnitQuaternion<T>::unchecked(detail::nan_quaternion<T>());
  }
  if (a1 == Vector3<T>{} || b1 == Vector3<T>{}) return UnitQuaternion<T>::from_two_vectors(b2, a2);
  const UnitQuaternion<T> r1 = UnitQuaternion<T>::from_two_vectors(b1, a1);
  const Vector3<T> u = a1.normalized();
  detail::TwistSums<T> sums;
  sums.add(u, a2.normalized(), r1 * b2.normalized(), T(1));
  return UnitQuaternion<T>::from_axis_angle(u, sums.angle()) * r1;
}

/// from_two_vector_pairs of Eigen 3-vector expressions, or of Eigen and hamilton vectors
/// mixed (one scalar, deduced from them; an expression is evaluated once).
template <class A1, class B1, class A2, class B2>
requires hamilton::detail::EigenVector3Args<A1, B1, A2, B2>
[[nodiscard]] auto from_two_vector_pairs(const A1& a1, const B1& b1, const A2& a2,
                                         const B2& b2) noexcept {
  using T = typename A1::Scalar;
  return from_two_vector_pairs(Vector3<T>(a1), Vector3<T>(b1), Vector3<T>(a2), Vector3<T>(b2));
}

/// The camera rotation of glm's quatLookAtRH: R (0, 0, -1) is along `forward`, and
/// R (0, 1, 0) lies in the plane of forward and up, on up's side (so R (1, 0, 0) is along
/// forward x up). That is from_two_vector_pairs(forward, -z, up, y), hence:
/// - up parallel to forward (to 4 eps) or zero: the smallest rotation taking (0, 0, -1) to
///   forward, continuous in forward (glm returns NaN there);
/// - a zero forward: the smallest rotation taking (0, 1, 0) to up (the identity for a zero
///   up too);
/// - NaN: all NaN.
template <class T>
HAMILTON_HOST_DEVICE constexpr UnitQuaternion<T> look_at(const Vector3<T>& forward,
                                                         const Vector3<T>& up) noexcept {
  return from_two_vector_pairs(forward, Vector3<T>{T(0), T(0), T(-1)}, up,
                               Vector3<T>{T(0), T(1), T(0)});
}

/// look_at of Eigen 3-vector expressions, or of an Eigen and a hamilton vector (one scalar,
/// deduced from them; an expression is evaluated once).
template <class F, class U>
requires hamilton::detail::EigenVector3Args<F, U>
[[nodiscard]] auto look_at(const F& forward, const U& up) noexcept {
  using T = typename F::Scalar;
  return look_at(Vector3<T>(forward), Vector3<T>(up));
}

}  // namespace hamilton

#endif  // HAMILTON_ALIGNMENT_HPP
