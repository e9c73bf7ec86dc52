// hamilton_drift: how fast do repeated products drift away from a rotation?
//
// For float and double, and for two kinds of step (random small rotations; one constant
// rotation about a fixed axis), N step rotations are composed, R <- R * S_k (body-frame
// increments, as in attitude integration), by these methods:
//   matrix_raw                     3x3 matrix products, nothing else
//   matrix_<method>, every 1/100   the same, re-orthonormalised every step or every 100
//                                  steps by hamilton::orthonormalize (gram_schmidt,
//                                  nearest, newton_higham, first_order)
//   quaternion_raw                 Hamilton products, nothing else
//   quaternion_normalize, 1/100    the same, renormalised every step or every 100 steps
// The steps are prepared once, in long double, and rounded to the precision under test
// (a quaternion s_k, and its matrix S_k, each component correctly rounded): a pool of
// 65536 random ones cycled, or one constant one. The reference is the exact product of those same rounded steps, carried in
// double-double (about 106 bits; a long double product, 64 bits, would itself be off by
// about 1e-13 after 10^7 steps, as much as double's own error): the study measures
// accumulated rounding, not the rounding of the steps.
//
// At checkpoints 10, 100, ... --max-steps it records, per method:
//   orthogonality_error  |M^T M - I|_F of the result (for a quaternion q: of the matrix of
//                        p -> q p q*, which is |q|^2 times a rotation, so sqrt(3) ||q|^4 - 1|)
//   det_error            det M - 1 (for q: |q|^6 - 1)
//   angle_error          the angle between the result and the reference, both projected to
//                        a rotation first (nearest rotation, in long double), from atan2
//   ns_per_step          wall time of the method's own products and corrections so far,
//                        divided by the steps (steady_clock; the error evaluation is not
//                        timed)
//   norm_error           quaternions only: |q| - 1 (a tenth column after the nine the
//                        study specifies)
// The rows method = matrix_exact / quaternion_exact describe the double-double reference
// itself: its orthogonality and det error come from the rounded steps alone.
//
// Usage: hamilton_drift [--max-steps N] [--csv PATH] [--seed S] [--self-check]
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <hamilton/hamilton.hpp>

namespace {

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
using LD = long double;

// ---- double-double (Dekker, Knuth): value = hi + lo, |lo| <= ulp(hi) / 2 ----
struct DD {
  double hi = 0, lo = 0;
};

DD two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
DD fast_two_sum(double a, double b) {  // |a| >= |b|
  const double s = a + b;
  return {s, b - (s - a)};
}
DD two_prod(double a, double b) {
  const double p = a * b;
#ifdef __FMA__
  return {p, std::fma(a, b, -p)};  // hardware FMA: exact error term
#else
  // Dekker's split (no FMA instruction in this build, so nothing can be contracted).
  constexpr double split = 134217729.0;  // 2^27 + 1
  const double ca = split * a, cb = split * b;
  const double ah = ca - (ca - a), al = a - ah;
  const double bh = cb - (cb - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
#endif
}
DD operator+(DD a, DD b) {
  DD s = two_sum(a.hi, b.hi);
  const DD t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = fast_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return fast_two_sum(s.hi, s.lo);
}
DD operator-(DD a) { return {-a.hi, -a.lo}; }
DD operator-(DD a, DD b) { return a + (-b); }
DD operator*(DD a, DD b) {
  DD p = two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return fast_two_sum(p.hi, p.lo);
}
LD to_ld(DD a) { return LD(a.hi) + LD(a.lo); }

using DDQuat = std::array<DD, 4>;  // w, x, y, z
using DDMat = std::array<DD, 9>;   // row-major

DDQuat dd_mul(const DDQuat& a, const DDQuat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
DDMat dd_mul(const DDMat& a, const DDMat& b) {
  DDMat c;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t k = 0; k < 3; ++k) c[3 * r + k] = a[3 * r] * b[k] + a[3 * r + 1] * b[3 + k] + a[3 * r + 2] * b[6 + k];
  return c;
}

template <class T>
DDQuat to_dd(const Quaternion<T>& q) {
  return {DD{double(q.w())}, DD{double(q.x())}, DD{double(q.y())}, DD{double(q.z())}};
}
template <class T>
DDMat to_dd(const Matrix3<T>& m) {
  DDMat d;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) d[3 * r + c] = DD{double(m(r, c))};
  return d;
}

// ---- measurements, all in long double ----
template <class T>
Matrix3<LD> to_ld(const Matrix3<T>& m) {
  Matrix3<LD> l;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) l(r, c) = LD(m(r, c));
  return l;
}
Matrix3<LD> to_ld(const DDMat& m) {
  Matrix3<LD> l;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) l(r, c) = to_ld(m[3 * r + c]);
  return l;
}
Quaternion<LD> to_ld(const DDQuat& q) { return Quaternion<LD>(to_ld(q[0]), to_ld(q[1]), to_ld(q[2]), to_ld(q[3])); }
template <class T>
Quaternion<LD> to_ld(const Quaternion<T>& q) { return Quaternion<LD>(LD(q.w()), LD(q.x()), LD(q.y()), LD(q.z())); }

Matrix3<LD> project(const Matrix3<LD>& m) {
  return hamilton::orthonormalize(m, hamilton::Orthonormalization::newton_higham);
}

// The angle of the rotation a b^T, from atan2 of its sine and cosine parts.
LD angle_between(const Matrix3<LD>& a, const Matrix3<LD>& b) {
  const Matrix3<LD> c = a * b.transpose();
  const LD sx = c(2, 1) - c(1, 2), sy = c(0, 2) - c(2, 0), sz = c(1, 0) - c(0, 1);
  const LD s = std::sqrt(sx * sx + sy * sy + sz * sz) / 2;
  return std::atan2(s, (c.trace() - 1) / 2);
}
LD angle_between(const Quaternion<LD>& a, const Quaternion<LD>& b) {
  const Quaternion<LD> d = a.normalized().quaternion() * b.normalized().quaternion().conjugate();
  return 2 * std::atan2(std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()), std::fabs(d.w()));
}

struct Errors {
  LD orthogonality, det, angle, norm;
  bool has_norm;
};
Errors errors(const Matrix3<LD>& m, const Matrix3<LD>& ref_rotation) {
  return {hamilton::orthogonality_error(m), m.determinant() - 1, angle_between(project(m), ref_rotation), 0, false};
}
Errors errors(const Quaternion<LD>& q, const Quaternion<LD>& ref) {
  const LD n2 = q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
  return {std::sqrt(LD(3)) * std::fabs(n2 * n2 - 1), n2 * n2 * n2 - 1, angle_between(q, ref), std::sqrt(n2) - 1, true};
}

// ---- the study ----
std::vector<std::uint64_t> checkpoints(std::uint64_t max_steps) {
  std::vector<std::uint64_t> c;
  for (std::uint64_t n = 10; n <= max_steps; n *= 10) c.push_back(n);
  if (c.empty() || c.back() != max_steps) c.push_back(max_steps);
  return c;
}

struct Row {
  std::string precision, step, method;
  int every;
  std::uint64_t steps;
  Errors e;
  double ns_per_step;
};

template <class T>
struct Steps {
  std::vector<Quaternion<T>> q;  // s_k, rounded to T
  std::vector<Matrix3<T>> m;     // S_k = to_matrix(s_k), rounded to T
  std::size_t size() const { return q.size(); }
};

// Rounds a long-double rotation to T, component by component (correctly rounded): the
// steps carry no bias from how they were made. (hamilton's own normalized() and
// from_rotation_vector in float or double leave |s| - 1 at +0.13 eps on average, which
// would make every product's norm drift linearly; see the README.)
template <class T>
void add_step(Steps<T>& s, const UnitQuaternion<LD>& u) {
  s.q.push_back(Quaternion<T>(T(u.w()), T(u.x()), T(u.y()), T(u.z())));
  const Matrix3<LD> m = u.to_matrix();
  Matrix3<T> r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = T(m(i, j));
  s.m.push_back(r);
}

template <class T>
Steps<T> make_steps(bool random_small, std::uint64_t seed) {
  Steps<T> s;
  if (random_small) {
    // Rotation vectors with independent normal components, sigma 0.01 rad.
    std::mt19937_64 g(seed);
    std::normal_distribution<double> n(0.0, 0.01);
    for (int i = 0; i < 65536; ++i) {
      const double x = n(g), y = n(g), z = n(g);
      add_step(s, UnitQuaternion<LD>::from_rotation_vector(Vector3<LD>{x, y, z}));
    }
  } else {
    // 1 mrad about a fixed, not axis-aligned axis.
    add_step(s, UnitQuaternion<LD>::from_axis_angle(Vector3<LD>{1, 2, 3}.normalized(), 0.001L));
  }
  return s;
}

using Clock = std::chrono::steady_clock;

// Runs one method over all checkpoints. `advance(k)` performs step k (0-based) on the state;
// `measure()` returns the errors of the current state against the reference at that checkpoint.
template <class Advance, class Measure>
void run_method(std::vector<Row>& rows, const Row& proto, const std::vector<std::uint64_t>& cps, Advance advance,
                Measure measure) {
  std::uint64_t k = 0;
  Clock::duration spent{};
  for (std::size_t c = 0; c < cps.size(); ++c) {
    const auto t0 = Clock::now();
    for (; k < cps[c]; ++k) advance(k);
    spent += Clock::now() - t0;
    Row r = proto;
    r.steps = cps[c];
    r.e = measure(c);
    r.ns_per_step = std::chrono::duration<double, std::nano>(spent).count() / double(cps[c]);
    rows.push_back(r);
  }
}

template <class T>
void study(std::vector<Row>& rows, const char* precision, bool random_small, std::uint64_t max_steps,
           std::uint64_t seed) {
  const Steps<T> s = make_steps<T>(random_small, seed);
  const std::size_t pool = s.size();
  const auto cps = checkpoints(max_steps);
  const std::string step = random_small ? "random_small" : "constant_axis";
  std::fprintf(stderr, "  %s %s: reference ...\n", precision, step.c_str());

  // The references at every checkpoint, in double-double.
  std::vector<Quaternion<LD>> ref_q;
  std::vector<Matrix3<LD>> ref_m, ref_m_rot;
  {
    std::vector<DDQuat> sq;
    std::vector<DDMat> sm;
    for (std::size_t i = 0; i < pool; ++i) {
      sq.push_back(to_dd(s.q[i]));
      sm.push_back(to_dd(s.m[i]));
    }
    DDQuat q{DD{1}, DD{}, DD{}, DD{}};
    DDMat m{DD{1}, DD{}, DD{}, DD{}, DD{1}, DD{}, DD{}, DD{}, DD{1}};
    Row pq{precision, step, "quaternion_exact", 0, 0, {}, 0};
    Row pm{precision, step, "matrix_exact", 0, 0, {}, 0};
    run_method(rows, pq, cps, [&](std::uint64_t k) { q = dd_mul(q, sq[k % pool]); },
               [&](std::size_t) {
                 ref_q.push_back(to_ld(q));
                 return errors(ref_q.back(), ref_q.back());
               });
    run_method(rows, pm, cps, [&](std::uint64_t k) { m = dd_mul(m, sm[k % pool]); },
               [&](std::size_t) {
                 ref_m.push_back(to_ld(m));
                 ref_m_rot.push_back(project(ref_m.back()));
                 return errors(ref_m.back(), ref_m_rot.back());
               });
  }

  const auto measure_m = [&ref_m_rot](const Matrix3<T>& m) {
    return [&ref_m_rot, &m](std::size_t c) { return errors(to_ld(m), ref_m_rot[c]); };
  };
  const auto measure_q = [&ref_q](const Quaternion<T>& q) {
    return [&ref_q, &q](std::size_t c) { return errors(to_ld(q), ref_q[c]); };
  };

  std::fprintf(stderr, "  %s %s: methods ...\n", precision, step.c_str());
  {
    Matrix3<T> m = Matrix3<T>::identity();
    run_method(rows, Row{precision, step, "matrix_raw", 0, 0, {}, 0}, cps,
               [&](std::uint64_t k) { m = m * s.m[k % pool]; }, measure_m(m));
  }
  using O = hamilton::Orthonormalization;
  const std::pair<O, const char*> methods[] = {{O::gram_schmidt, "matrix_gram_schmidt"},
                                               {O::nearest, "matrix_nearest"},
                                               {O::newton_higham, "matrix_newton_higham"},
                                               {O::first_order, "matrix_first_order"}};
  for (const auto& [method, name] : methods) {
    for (const int every : {1, 100}) {
      Matrix3<T> m = Matrix3<T>::identity();
      run_method(rows, Row{precision, step, name, every, 0, {}, 0}, cps,
                 [&](std::uint64_t k) {
                   m = m * s.m[k % pool];
                   if ((k + 1) % std::uint64_t(every) == 0) m = hamilton::orthonormalize(m, method);
                 },
                 measure_m(m));
    }
  }
  {
    Quaternion<T> q(T(1), T(0), T(0), T(0));
    run_method(rows, Row{precision, step, "quaternion_raw", 0, 0, {}, 0}, cps,
               [&](std::uint64_t k) { q = q * s.q[k % pool]; }, measure_q(q));
  }
  for (const int every : {1, 100}) {
    Quaternion<T> q(T(1), T(0), T(0), T(0));
    run_method(rows, Row{precision, step, "quaternion_normalize", every, 0, {}, 0}, cps,
               [&](std::uint64_t k) {
                 q = q * s.q[k % pool];
                 if ((k + 1) % std::uint64_t(every) == 0) q = q.normalized().quaternion();
               },
               measure_q(q));
  }
}

// Checks the reference machinery against independent truth; returns the number of failures.
int self_check() {
  int failures = 0;
  const auto check = [&](bool ok, const char* what, LD value, LD bound) {
    std::printf("%-66s %.3Le (bound %.1Le) %s\n", what, value, bound, ok ? "ok" : "FAILED");
    if (!ok) ++failures;
  };
  // 1. Double-double arithmetic: (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60, whose last term double
  //    rounds away; then 1 + 2^-70 (beyond long double too) minus 1.
  {
    const double a = 1.0 + std::ldexp(1.0, -30);
    const DD d = DD{a} * DD{a} - DD{1.0 + std::ldexp(1.0, -29)};
    check(d.hi == std::ldexp(1.0, -60) && d.lo == 0, "dd: (1 + 2^-30)^2 - (1 + 2^-29) == 2^-60 exactly", LD(d.hi),
          LD(std::ldexp(1.0, -60)));
    const DD e = (DD{1.0} + DD{std::ldexp(1.0, -70)}) - DD{1.0};
    check(e.hi == std::ldexp(1.0, -70) && e.lo == 0, "dd: (1 + 2^-70) - 1 == 2^-70 exactly", LD(e.hi),
          LD(std::ldexp(1.0, -70)));
  }
  // 2. A constant step about a fixed axis has a closed form: s^n has angle n * angle(s) and
  //    norm |s|^n, about the same axis. Compare the double-double product after 10^5 steps.
  {
    const std::uint64_t n = 100000;
    const Steps<double> s = make_steps<double>(false, 0);
    DDQuat q{DD{1}, DD{}, DD{}, DD{}};
    const DDQuat step = to_dd(s.q[0]);
    for (std::uint64_t k = 0; k < n; ++k) q = dd_mul(q, step);
    const Quaternion<LD> ql = to_ld(q), sl = to_ld(s.q[0]);
    const LD sv = std::sqrt(sl.x() * sl.x() + sl.y() * sl.y() + sl.z() * sl.z());
    const LD half = std::atan2(sv, sl.w());  // half-angle of the step
    const LD norm_n = std::pow(std::sqrt(sl.w() * sl.w() + sv * sv), LD(n));
    const LD c = std::cos(LD(n) * half) * norm_n, f = std::sin(LD(n) * half) * norm_n / sv;
    const Quaternion<LD> closed(c, f * sl.x(), f * sl.y(), f * sl.z());
    LD diff = 0;
    for (std::size_t i = 0; i < 4; ++i) diff = std::max(diff, std::fabs(ql.data()[i] - closed.data()[i]));
    // The closed form itself is evaluated in long double: n * half carries about
    // n * eps_ld of argument error.
    const LD bound = LD(n) * LD(4) * std::numeric_limits<LD>::epsilon();
    check(diff <= bound, "dd quaternion product, 10^5 constant steps, against the closed form", diff, bound);
  }
  // 3. The double-double matrix product against a long-double product of the same random
  //    steps (long double is independent arithmetic; it carries about k * eps_ld error).
  {
    const std::uint64_t n = 100000;
    const Steps<double> s = make_steps<double>(true, 7);
    DDMat m{DD{1}, DD{}, DD{}, DD{}, DD{1}, DD{}, DD{}, DD{}, DD{1}};
    Matrix3<LD> l = Matrix3<LD>::identity();
    for (std::uint64_t k = 0; k < n; ++k) {
      m = dd_mul(m, to_dd(s.m[k % s.size()]));
      l = l * to_ld(s.m[k % s.size()]);
    }
    LD diff = 0;
    const Matrix3<LD> ml = to_ld(m);
    for (std::size_t i = 0; i < 9; ++i) diff = std::max(diff, std::fabs(ml.data()[i] - l.data()[i]));
    const LD bound = LD(n) * LD(8) * std::numeric_limits<LD>::epsilon();
    const LD floor = LD(n) * LD(1e-4) * std::numeric_limits<LD>::epsilon();
    check(diff <= bound && diff > 0, "dd matrix product, 10^5 random steps, against long double", diff, bound);
    // The comparison must see long double's own rounding, or it tests nothing.
    check(diff >= floor, "  ... and the two differ by long double's rounding (not identical)", diff, floor);
  }
  // 4. The angle measurement: two rotations 1e-15 rad apart about z, in both forms.
  {
    const LD t = 1e-15L;
    const Quaternion<LD> a(1, 0, 0, 0), b(std::cos(t / 2), 0, 0, std::sin(t / 2));
    Matrix3<LD> rb = Matrix3<LD>::identity();
    rb(0, 0) = std::cos(t), rb(0, 1) = -std::sin(t), rb(1, 0) = std::sin(t), rb(1, 1) = std::cos(t);
    const LD eq = std::fabs(angle_between(a, b) - t), em = std::fabs(angle_between(Matrix3<LD>::identity(), rb) - t);
    check(eq <= t * 1e-3L, "angle_between(quaternions 1e-15 rad apart) - 1e-15", eq, t * 1e-3L);
    check(em <= t * 1e-3L, "angle_between(matrices 1e-15 rad apart) - 1e-15", em, t * 1e-3L);
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t max_steps = 10000000;
  std::uint64_t seed = 20261213;
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-steps" && i + 1 < argc) {
      max_steps = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--csv" && i + 1 < argc) {
      csv = argv[++i];
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--self-check") {
      const int failures = self_check();
      std::printf("%d failure(s)\n", failures);
      return failures == 0 ? 0 : 1;
    } else {
      std::fprintf(stderr, "usage: %s [--max-steps N (>= 10)] [--csv PATH] [--seed S] [--self-check]\n", argv[0]);
      return 2;
    }
  }
  if (max_steps < 10) {
    std::fprintf(stderr, "--max-steps must be at least 10\n");
    return 2;
  }
  std::fprintf(stderr, "hamilton_drift: %llu steps, seed %llu, built with %s\n",
               static_cast<unsigned long long>(max_steps), static_cast<unsigned long long>(seed),
               HAMILTON_BENCH_FLAGS);
  std::vector<Row> rows;
  for (const bool random_small : {true, false}) {
    study<float>(rows, "float", random_small, max_steps, seed);
    study<double>(rows, "double", random_small, max_steps, seed);
  }

  std::ofstream file;
  if (!csv.empty()) {
    file.open(csv);
    if (!file) {
      std::fprintf(stderr, "cannot write %s\n", csv.c_str());
      return 1;
    }
  }
  std::ostream& out = csv.empty() ? std::cout : file;
  out << "precision,step,method,every,steps,orthogonality_error,det_error,angle_error,ns_per_step,norm_error\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%s,%s,%s,%d,%llu,%.6Le,%.6Le,%.6Le,%.3f,", r.precision.c_str(), r.step.c_str(),
                  r.method.c_str(), r.every, static_cast<unsigned long long>(r.steps), r.e.orthogonality, r.e.det,
                  r.e.angle, r.ns_per_step);
    out << line;
    if (r.e.has_norm) {
      std::snprintf(line, sizeof line, "%.6Le", r.e.norm);
      out << line;
    }
    out << '\n';
  }
  if (!csv.empty()) std::fprintf(stderr, "wrote %zu rows to %s\n", rows.size(), csv.c_str());
  return 0;
}
