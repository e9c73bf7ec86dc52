// align_vectors, from_two_vector_pairs and look_at on any input. align_vectors on up to 8
// pairs and weights (or none, all 1): the rotation is unit or all NaN, with w >= 0, and
// not NaN when every vector has a length representable in T (a finite vector whose length
// overflows gives NaN, as an infinite one) and no weight is NaN or negative (infinite
// weights included); rssd is >= 0 or NaN, at most sqrt(sum w (|a| + |b|)^2) and equal to
// the residual sqrt(sum w |a - C b|^2) of the rotation C returned (long double; pairs of
// infinite weight left out), to rounding and underflow; no data gives the identity; a lone
// pair of nonzero vectors is aligned exactly (b's direction onto a's). from_two_vector_pairs
// takes b1's direction onto a1's, and look_at takes (0, 0, -1) onto forward's direction.
// Negative weights break a precondition (HAMILTON_ASSERT): they are decoded only when the
// check is compiled out (NDEBUG, as the fuzz preset builds), and must then give all NaN.
// The corpus files regression-* are inputs at the ends of the range: subnormal lengths, a
// huge vector with an infinite weight, an rssd near overflow, a lone pair beside a heavier
// pair of zero vectors.
#include <array>
#include <span>

#include "common.hpp"

namespace {

using long_vec = std::array<long double, 3>;

template <class T>
long double length(const hamilton::Vector3<T>& v) {
  const long double x = v[0], y = v[1], z = v[2];
  return std::sqrt(x * x + y * y + z * z);  // no overflow or underflow in long double
}

// The direction of v in long double; false for the zero vector.
template <class T>
bool direction(const hamilton::Vector3<T>& v, long_vec& u) {
  const long double n = length(v);
  if (!(n > 0)) return false;
  for (std::size_t i = 0; i < 3; ++i) u[i] = v[i] / n;
  return true;
}

// The largest component error of q applied to the direction of `from` against the
// direction of `to` (both nonzero and finite), in long double.
template <class T>
long double direction_error(const hamilton::UnitQuaternion<T>& q, const hamilton::Vector3<T>& from,
                            const hamilton::Vector3<T>& to) {
  long_vec uf{}, ut{};
  direction(from, uf);
  direction(to, ut);
  const hamilton::Vector3<T> r = q.rotate(
      hamilton::Vector3<T>{static_cast<T>(uf[0]), static_cast<T>(uf[1]), static_cast<T>(uf[2])});
  long double worst = 0;
  for (std::size_t i = 0; i < 3; ++i) worst = std::fmax(worst, std::fabs(r[i] - ut[i]));
  return worst;
}

// sum w |a - C b|^2 over the pairs with finite w > 0, for the rotation C of the result,
// in long double (C as it is, unit to rounding).
template <class T>
long double residual2(const hamilton::UnitQuaternion<T>& c, const hamilton::Vector3<T>* a,
                      const hamilton::Vector3<T>* b, const T* w, std::size_t n) {
  const long double qw = c.w(), qv[3] = {c.x(), c.y(), c.z()};
  const auto cross = [](const long double* u, const long double* v, long double* out) {
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
  };
  long double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(w[i] > 0) || std::isinf(w[i])) continue;
    const long double p[3] = {b[i][0], b[i][1], b[i][2]};
    long double t[3], vt[3];
    cross(qv, p, t);
    for (long double& x : t) x *= 2;
    cross(qv, t, vt);
    long double r2 = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const long double d = a[i][k] - (p[k] + qw * t[k] + vt[k]);
      r2 += d * d;
    }
    sum += w[i] * r2;
  }
  return sum;
}

template <class T>
hamilton::Vector3<T> vector(fuzz::Bytes& in) {
  const T x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
  return hamilton::Vector3<T>{x, y, z};
}

// Whether v is finite with a length representable in T (1), or not (-1); 0 within a few
// ulp of T's largest value, where the rounding of |v| in T decides.
template <class T>
int usable(const hamilton::Vector3<T>& v) {
  constexpr long double tmax = std::numeric_limits<T>::max();
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  if (!fuzz::finite(v)) return -1;
  const long double n = length(v);
  return n <= tmax * (1 - 4 * eps) ? 1 : n >= tmax * (1 + 4 * eps) ? -1 : 0;
}

template <class T>
void check_unit_or_nan(const hamilton::UnitQuaternion<T>& q) {
  if (fuzz::all_nan(q)) return;
  FUZZ_CHECK(fuzz::finite(q), 0);
  FUZZ_CHECK(fuzz::norm_error(q) <= 8, fuzz::norm_error(q));
}

template <class T>
void check_align(fuzz::Bytes& in) {
  using V = hamilton::Vector3<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  constexpr long double tmax = std::numeric_limits<T>::max();
  const auto head = in.get<std::uint8_t>();
  const std::size_t n = head % 9u;          // 0 .. 8 pairs
  const bool weighted = (head & 16u) != 0;  // else an empty span: all weights 1
  std::array<V, 8> a{}, b{};
  std::array<T, 8> w{};
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = vector<T>(in);
    b[i] = vector<T>(in);
    w[i] = weighted ? in.scalar<T>() : T(1);
#ifndef NDEBUG
    w[i] = std::fabs(w[i]);  // a negative weight would trip HAMILTON_ASSERT
#endif
  }
  const hamilton::Alignment<T> r =
      hamilton::align_vectors<T>(std::span<const V>(a.data(), n), std::span<const V>(b.data(), n),
                                 weighted ? std::span<const T>(w.data(), n) : std::span<const T>());
  check_unit_or_nan(r.rotation);
  if (!fuzz::all_nan(r.rotation)) FUZZ_CHECK(r.rotation.w() >= 0, r.rotation.w());
  FUZZ_CHECK(std::isnan(r.rssd) || r.rssd >= 0, r.rssd);

  bool valid = true, unclear = false, negative = false, data = false;
  std::size_t used = 0, last = 0;  // pairs with w > 0 and both vectors nonzero
  long double bound2 = 0, wmax = 0, sa = 0, sb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int ua = usable(a[i]), ub = usable(b[i]);
    valid = valid && ua >= 0 && ub >= 0 && !std::isnan(w[i]);
    unclear = unclear || ua == 0 || ub == 0;
    negative = negative || w[i] < 0;
    if (!(w[i] > 0)) continue;
    const long double la = length(a[i]), lb = length(b[i]);
    sa = std::fmax(sa, la);
    sb = std::fmax(sb, lb);
    data = data || la > 0 || lb > 0;
    if (la > 0 && lb > 0) {
      ++used;
      last = i;
    }
    if (std::isinf(w[i])) {  // left out of rssd
      continue;
    }
    bound2 += w[i] * (la + lb) * (la + lb);
    wmax = std::fmax(wmax, static_cast<long double>(w[i]));
  }
  // A NaN, a negative weight (reached only under NDEBUG) or a length past T's range: all
  // NaN, whatever the pair's weight.
  if (!valid || negative) {
    FUZZ_CHECK(fuzz::all_nan(r.rotation) && std::isnan(r.rssd), r.rssd);
    return;
  }
  if (unclear) return;
  FUZZ_CHECK(!fuzz::all_nan(r.rotation), 0);
  if (!data) FUZZ_CHECK(r.rotation.w() == 1, r.rotation.w());
  // rssd <= the bound and equal to the residual of the rotation returned (in long double),
  // to rounding (relative to the bound) and to underflow: align_vectors sums
  // (w / wmax) |a / s - C b / s|^2 (s the largest length, wmax the largest finite weight),
  // whose terms underflow (a weight ratio below T's smallest subnormal drops its pair), an
  // absolute error of about n min_normal in the sum, so s sqrt(wmax n min_normal) in rssd;
  // and rssd itself is rounded to T's subnormals.
  const long double bound = std::sqrt(bound2);
  const long double tmin = std::numeric_limits<T>::min();
  const long double tsub = std::numeric_limits<T>::denorm_min();
  const long double slack =
      bound * 64 * eps + 64 * tsub +
      std::fmax(sa, sb) * std::sqrt(wmax) * std::sqrt(16 * static_cast<long double>(n) * tmin);
  const long double exact = std::sqrt(residual2(r.rotation, a.data(), b.data(), w.data(), n));
  {
    FUZZ_CHECK(!std::isnan(r.rssd), 0);
    if (std::isinf(r.rssd)) {
      FUZZ_CHECK(exact + slack >= tmax / 2, exact / tmax);
    } else {
      FUZZ_CHECK(r.rssd <= bound + slack, (r.rssd - bound) / (bound * eps));
      FUZZ_CHECK(std::fabs(r.rssd - exact) <= slack, (r.rssd - exact) / (bound * eps));
    }
  }
  // One pair (the only one with weight > 0 and nonzero vectors, and no other data):
  // b's direction goes exactly onto a's.
  bool alone = used == 1;
  for (std::size_t i = 0; alone && i < n; ++i) {
    if (i != last && w[i] > 0 && (length(a[i]) > 0 || length(b[i]) > 0)) alone = false;
  }
  if (alone) {
    const long double e = direction_error(r.rotation, b[last], a[last]);
    FUZZ_CHECK(e <= 32 * eps, e / eps);
  }
}

template <class T>
void check_pairs(fuzz::Bytes& in) {
  using V = hamilton::Vector3<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const V a1 = vector<T>(in), b1 = vector<T>(in), a2 = vector<T>(in), b2 = vector<T>(in);
  const hamilton::UnitQuaternion<T> q = hamilton::from_two_vector_pairs(a1, b1, a2, b2);
  check_unit_or_nan(q);
  if (fuzz::finite(a1) && fuzz::finite(b1) && fuzz::finite(a2) && fuzz::finite(b2)) {
    FUZZ_CHECK(fuzz::finite(q), 0);
    if (length(a1) > 0 && length(b1) > 0) {
      const long double e = direction_error(q, b1, a1);
      FUZZ_CHECK(e <= 32 * eps, e / eps);
    }
  }
  // look_at(forward, up) with forward = a1 and up = a2.
  const hamilton::UnitQuaternion<T> l = hamilton::look_at(a1, a2);
  check_unit_or_nan(l);
  if (fuzz::finite(a1) && fuzz::finite(a2)) {
    FUZZ_CHECK(fuzz::finite(l), 0);
    if (length(a1) > 0) {
      const long double e = direction_error(l, V{T(0), T(0), T(-1)}, a1);
      FUZZ_CHECK(e <= 32 * eps, e / eps);
    }
  }
}

template <class T>
void one(fuzz::Bytes& in) {
  if (in.get<std::uint8_t>() & 1) {
    check_pairs<T>(in);
  } else {
    check_align<T>(in);
  }
}

}  // namespace

HAMILTON_FUZZ_ENTRY(one)
