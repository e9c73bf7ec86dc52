// Modified Rodrigues parameters, Gibbs vectors and Davenport angles. MRP: from_mrp of any p
// is unit or all NaN (NaN only for a NaN component); to_mrp(from_mrp(p)) is p for |p| <= 1
// and its shadow -p / |p|^2 beyond, the same rotation; |to_mrp(q)| <= 1 for every unit q,
// and from_mrp(to_mrp(q)) is q. Gibbs: to_gibbs(q) is the same for q and -q, finite when
// |w| is not tiny, and then from_gibbs gives q back. Davenport, about coordinate axes (any
// of the 12 sequences, each axis of either sign and any length, from the input): finite
// angles give a unit quaternion, and to_davenport of any unit q gives angles in range
// (the middle one in its half-length-pi interval) whose rotation is q.
#include <array>

#include "common.hpp"

namespace {

template <class T>
hamilton::Vector3<T> vector(fuzz::Bytes& in) {
  const T x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
  return hamilton::Vector3<T>{x, y, z};
}

template <class T>
bool has_nan(const hamilton::Vector3<T>& v) {
  return std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]);
}

template <class T>
long double length(const hamilton::Vector3<T>& v) {
  const long double x = v[0], y = v[1], z = v[2];
  return std::sqrt(x * x + y * y + z * z);  // no overflow or underflow in long double
}

template <class T>
void check_unit_or_nan(const hamilton::UnitQuaternion<T>& q) {
  if (fuzz::all_nan(q)) return;
  FUZZ_CHECK(fuzz::finite(q), 0);
  FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
}

template <class T>
void check_mrp(const hamilton::Vector3<T>& p, const hamilton::UnitQuaternion<T>& r) {
  using U = hamilton::UnitQuaternion<T>;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  constexpr long double tmin = std::numeric_limits<T>::min();
  const U q = hamilton::from_mrp(p);
  check_unit_or_nan(q);
  const bool infinite = std::isinf(p[0]) || std::isinf(p[1]) || std::isinf(p[2]);
  if (!infinite) FUZZ_CHECK(fuzz::all_nan(q) == has_nan(p), 0);
  if (infinite && !has_nan(p)) FUZZ_CHECK(q.w() == 1, q.w());  // the limit, the identity
  // w >= 0 exactly, also at |p| = 1 + O(eps), where |p|^2 can round above 1
  // (regression-mrp-unit-sphere-rounding).
  if (!fuzz::all_nan(q)) FUZZ_CHECK(q.w() >= 0, q.w());
  if (fuzz::finite(p)) {
    // Back: p itself for |p| <= 1, else its shadow, computed here in long double (an
    // infinite |p| in T, from finite components, has the identity's 0 as its limit).
    // Within rounding of |p| = 1 (the half turns, where the shadow is -p) either will do.
    const hamilton::Vector3<T> back = hamilton::to_mrp(q);
    const long double n = length(p);
    const long double wn = n <= 1 ? n : 1 / n;
    long double err_p = 0, err_s = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      err_p = std::fmax(err_p, std::fabs(back[i] - p[i]));
      err_s = std::fmax(err_s, std::fabs(back[i] + (p[i] / n) / n));
    }
    const long double worst = std::fabs(n - 1) <= 8 * eps ? std::fmin(err_p, err_s)
                              : n <= 1                    ? err_p
                                                          : err_s;
    // Relative to |p|, and absolute at T's underflow (the shadow of a huge p is tiny).
    FUZZ_CHECK(worst <= 16 * eps * wn + 4 * tmin, worst / (eps * wn));
    // The same rotation, by from_mrp of both.
    const long double angle = fuzz::angle_between(hamilton::from_mrp(back), q);
    FUZZ_CHECK(angle <= 16 * eps, angle / eps);
    // mrp_shadow is the other set of the same rotation.
    if (n > 0) {
      const hamilton::Vector3<T> s = hamilton::mrp_shadow(p);
      const U qs = hamilton::from_mrp(s);
      if (fuzz::finite(s)) {
        const long double as = fuzz::angle_between(qs, q);
        FUZZ_CHECK(as <= 16 * eps, as / eps);
      }
    }
  }
  // Any unit q: |to_mrp(q)| <= 1 and from_mrp gives q back.
  if (fuzz::finite(r)) {
    const hamilton::Vector3<T> m = hamilton::to_mrp(r);
    FUZZ_CHECK(fuzz::finite(m), 0);
    FUZZ_CHECK(length(m) <= 1 + 4 * eps, (length(m) - 1) / eps);
    const long double angle = fuzz::angle_between(hamilton::from_mrp(m), r);
    FUZZ_CHECK(angle <= 16 * eps, angle / eps);
  }
}

template <class T>
void check_gibbs(const hamilton::UnitQuaternion<T>& r) {
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  if (!fuzz::finite(r)) return;
  const hamilton::Vector3<T> g = hamilton::to_gibbs(r);
  const hamilton::Vector3<T> gn = hamilton::to_gibbs(-r);
  for (std::size_t i = 0; i < 3; ++i) {
    FUZZ_CHECK(g[i] == gn[i] || (std::isnan(g[i]) && std::isnan(gn[i])), g[i]);
  }
  // |g_i| <= 1 / |w|: finite for |w| >= 4 / max.
  if (std::fabs(r.w()) >= 4 / static_cast<long double>(std::numeric_limits<T>::max())) {
    FUZZ_CHECK(fuzz::finite(g), r.w());
  }
  if (!fuzz::finite(g)) return;
  const hamilton::UnitQuaternion<T> back = hamilton::from_gibbs(g);
  FUZZ_CHECK(fuzz::finite(back), 0);
  FUZZ_CHECK(fuzz::norm_error(back) <= 4, fuzz::norm_error(back));
  FUZZ_CHECK(back.w() > 0, back.w());
  const long double angle = fuzz::angle_between(back, r);
  FUZZ_CHECK(angle <= 16 * eps, angle / eps);
}

template <class T>
void check_davenport(fuzz::Bytes& in, const hamilton::UnitQuaternion<T>& r) {
  using V = hamilton::Vector3<T>;
  using hamilton::EulerFrame;
  constexpr long double eps = std::numeric_limits<T>::epsilon();
  const long double pi = 3.141592653589793238462643383279502884L;
  // A sequence of coordinate axes, n1 != n2 != n3, each of either sign and a length (any
  // finite nonzero value; to_davenport normalises).
  const auto sel = in.get<std::uint8_t>();
  const std::size_t i1 = sel % 3u;
  const std::size_t i2 = (i1 + 1 + (sel / 3u) % 2u) % 3u;
  const std::size_t third = (sel / 6u) % 2u;  // the one other than i2: i1 or the remaining
  const std::size_t i3 = third == 0 ? i1 : 3 - i1 - i2;
  const EulerFrame frame = (sel & 128u) != 0 ? EulerFrame::extrinsic : EulerFrame::intrinsic;
  const std::size_t idx[3] = {i1, i2, i3};
  std::array<V, 3> axes{};
  for (std::size_t k = 0; k < 3; ++k) {
    T len = in.scalar<T>();
    if (!std::isfinite(len) || len == 0) len = T(1);
    V e{};
    e[idx[k]] = len;
    axes[k] = e;
  }
  // Finite angles of any magnitude give a unit quaternion.
  const V angles{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const hamilton::UnitQuaternion<T> q = hamilton::from_davenport(angles, axes, frame);
  if (fuzz::finite(angles)) {
    FUZZ_CHECK(fuzz::finite(q), 0);
    FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
  }
  // The angle lambda about n2 from n1 to n3 (n3 to n1 for intrinsic): for coordinate axes
  // 0 or pi (proper sequences, n3 = +-n1) or +-pi/2.
  const auto unit = [&](std::size_t k) {
    long double u[3] = {0, 0, 0};
    u[idx[k]] = axes[k][idx[k]] > 0 ? 1 : -1;
    return std::array<long double, 3>{u[0], u[1], u[2]};
  };
  const bool extrinsic = frame == EulerFrame::extrinsic;
  const auto e1 = unit(extrinsic ? 0 : 2), e2 = unit(1), e3 = unit(extrinsic ? 2 : 0);
  const long double c12[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                              e1[0] * e2[1] - e1[1] * e2[0]};
  const long double lambda = std::atan2(-(c12[0] * e3[0] + c12[1] * e3[1] + c12[2] * e3[2]),
                                        e1[0] * e3[0] + e1[1] * e3[1] + e1[2] * e3[2]);
  // lambda = -pi (n3 = -n1 with a -0 sine) counts as pi, as to_davenport documents.
  const long double lo = lambda <= -pi ? 0 : lambda <= 0 ? lambda : lambda - pi;
  const long double hi = lo + pi;
  for (const hamilton::UnitQuaternion<T>& s : {r, q}) {
    if (!fuzz::finite(s)) continue;
    const V back = hamilton::to_davenport(s, axes, frame);
    FUZZ_CHECK(fuzz::finite(back), 0);
    const long double tol = 4 * eps;
    FUZZ_CHECK(back[0] > -pi - tol && back[0] <= pi + tol, back[0]);
    FUZZ_CHECK(back[2] > -pi - tol && back[2] <= pi + tol, back[2]);
    FUZZ_CHECK(back[1] >= lo - tol && back[1] <= hi + tol, back[1]);
    const hamilton::UnitQuaternion<T> again = hamilton::from_davenport(back, axes, frame);
    const long double angle = fuzz::angle_between(again, s);
    FUZZ_CHECK(angle <= 32 * eps, angle / eps);
  }
}

template <class T>
void one(fuzz::Bytes& in) {
  const hamilton::Vector3<T> p = vector<T>(in);
  const hamilton::UnitQuaternion<T> r(fuzz::quaternion<T>(in));  // normalised; NaN for 0
  check_mrp(p, r);
  check_gibbs(r);
  check_davenport(in, r);
}

}  // namespace

HAMILTON_FUZZ_ENTRY(one)
