// slerp, nlerp and average on any inputs: unit quaternions in (normalised from decoded
// components) and a finite t. Oracles, in long double from the stored inputs:
//  - slerp: t = 0 and t = 1 give a and b exactly (b as given); every finite t a unit
//    result; for 0 < t < 1 the result is at angle t theta from a (theta the angle between
//    a and b', b' = +-b on a's side) and on the great circle through a and b'.
//  - nlerp for t in [0, 1]: unit.
//  - average of up to eight rotations with non-negative weights: unit, w >= 0, and an
//    eigenvector of M = sum w q q^T for its largest eigenvalue: M q = lambda q with
//    lambda = q^T M q, and lambda >= q_i^T M q_i for every input q_i (the largest
//    eigenvalue is the largest Rayleigh quotient).
#include <cmath>

#include "common.hpp"

namespace {

using L = long double;

struct V4 {
  L c[4];
};
template <class T>
V4 vec(const hamilton::UnitQuaternion<T>& q) {
  return {{q.w(), q.x(), q.y(), q.z()}};
}
L dot(const V4& a, const V4& b) {
  return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2] + a.c[3] * b.c[3];
}
L norm(const V4& a) { return std::sqrt(dot(a, a)); }
V4 axpy(L s, const V4& x, const V4& y) {  // s x + y
  return {{s * x.c[0] + y.c[0], s * x.c[1] + y.c[1], s * x.c[2] + y.c[2], s * x.c[3] + y.c[3]}};
}
V4 scaled(const V4& a, L s) { return {{s * a.c[0], s * a.c[1], s * a.c[2], s * a.c[3]}}; }
V4 unit(const V4& a) { return scaled(a, 1 / norm(a)); }
// The angle between unit 4-vectors, 2 atan2(|x - y|, |x + y|): accurate at 0 and at pi.
L angle(const V4& x, const V4& y) {
  return 2 * std::atan2(norm(axpy(-1, y, x)), norm(axpy(1, y, x)));
}

// How far slerp's result s is from the arc of a to bp (b on a's side) at t, in units of
// eps: the larger of |angle(a, s) - t theta| and the length of s's part orthogonal to
// span{a, bp}.
template <class T>
L slerp_error(const V4& a, const V4& bp, const V4& s, L t) {
  const L theta = angle(a, bp);
  L err = std::fabs(angle(a, s) - t * theta);
  // Gram-Schmidt: e1 = a, e2 = the unit part of bp orthogonal to a (none for bp = a).
  V4 r = axpy(-dot(s, a), a, s);
  const V4 perp = axpy(-dot(bp, a), a, bp);
  if (norm(perp) > 0) {
    const V4 e2 = unit(perp);
    r = axpy(-dot(r, e2), e2, r);
  }
  err = std::fmax(err, norm(r));
  return err / std::numeric_limits<T>::epsilon();
}

template <class T>
void one(fuzz::Bytes& in) {
  using U = hamilton::UnitQuaternion<T>;
  constexpr L eps = std::numeric_limits<T>::epsilon();
  const auto next = [&in] { return U(fuzz::quaternion<T>(in)); };  // normalises
  const U a = next(), b = next();
  const T t = in.scalar<T>();
  const U s = hamilton::slerp(a, b, t);
  if (fuzz::finite(a) && fuzz::finite(b) && std::isfinite(t)) {
    FUZZ_CHECK(fuzz::finite(s), 0);
    FUZZ_CHECK(fuzz::norm_error(s) <= 8, fuzz::norm_error(s));
    FUZZ_CHECK(hamilton::slerp(a, b, T(0)) == a, 0);
    FUZZ_CHECK(hamilton::slerp(a, b, T(1)) == b, 0);
    if (t > T(0) && t < T(1)) {
      // Tolerance 8 eps: docs/interpolation.md measures at most 2.6 eps per component
      // against the long-double formula, so at most 5.2 eps in the Euclidean norm, which
      // bounds both the angle error and the part off the circle; the rest is the rounding
      // of theta (relative, a few eps of theta <= pi/2, times t < 1).
      const V4 ua = unit(vec(a)), ub = unit(vec(b));
      const V4 us = unit(vec(s));
      const L d = dot(ua, ub);
      // b' on a's side; where a.b is within rounding of 0 (the sign slerp computes in T
      // may differ from this one) either side is accepted.
      const L e_plus = slerp_error<T>(ua, ub, us, t);
      const L e_minus = slerp_error<T>(ua, scaled(ub, -1), us, t);
      const L err = std::fabs(d) <= 4 * eps ? std::fmin(e_plus, e_minus) : d < 0 ? e_minus : e_plus;
      FUZZ_CHECK(err <= 8, err);
    }
    if (!(t < T(0) || t > T(1))) {
      const U n = hamilton::nlerp(a, b, t);
      FUZZ_CHECK(fuzz::norm_error(n) <= 8, fuzz::norm_error(n));
    }
  }
  U qs[8];
  T ws[8];
  const std::size_t count = in.get<std::uint8_t>() % 9;
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    qs[i] = next();
    ws[i] = std::fabs(in.scalar<T>());
    ok = ok && fuzz::finite(qs[i]) && std::isfinite(ws[i]);
  }
  if (!ok) return;
  const U avg = hamilton::average<T>(std::span<const U>(qs, count), std::span<const T>(ws, count));
  FUZZ_CHECK(fuzz::finite(avg), 0);
  FUZZ_CHECK(fuzz::norm_error(avg) <= 16, fuzz::norm_error(avg));
  FUZZ_CHECK(avg.w() >= 0, avg.w());
  // M = sum w q q^T in long double, with the weights divided by the largest (the
  // eigenvectors do not change; long double holds 8 max^2 anyway).
  L wmax = 0;
  for (std::size_t i = 0; i < count; ++i) wmax = std::fmax(wmax, static_cast<L>(ws[i]));
  if (!(wmax > 0)) return;  // no rotations, or all weights zero: the identity (B59)
  L m[4][4] = {};
  V4 u[8];
  L trace = 0;
  for (std::size_t i = 0; i < count; ++i) {
    u[i] = unit(vec(qs[i]));
    const L w = ws[i] / wmax;
    trace += w;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m[r][c] += w * u[i].c[r] * u[i].c[c];
    }
  }
  const auto rayleigh = [&m](const V4& q, V4& mq) {
    for (int r = 0; r < 4; ++r) {
      mq.c[r] = m[r][0] * q.c[0] + m[r][1] * q.c[1] + m[r][2] * q.c[2] + m[r][3] * q.c[3];
    }
    return dot(q, mq);
  };
  const V4 q = unit(vec(avg));
  V4 mq;
  const L lambda = rayleigh(q, mq);
  // Tolerance 32 eps of trace(M) >= the largest eigenvalue: the result is rounded to T
  // (2 eps in norm after normalising), and the Jacobi sweeps in T leave an off-diagonal
  // residue of a few eps of |M| per sweep on the way.
  const L residual = norm(axpy(-lambda, q, mq)) / (eps * trace);
  FUZZ_CHECK(residual <= 32, residual);
  for (std::size_t i = 0; i < count; ++i) {
    V4 mu;
    const L gap = (rayleigh(u[i], mu) - lambda) / (eps * trace);
    FUZZ_CHECK(gap <= 32, gap);
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
