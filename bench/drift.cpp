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
// The steps are made in long double and rounded to the precision under test (a
// quaternion s_k, and its matrix S_k, each component correctly rounded): a fresh random
// one for every step, or one constant one. The reference is the exact product of those same rounded
// steps, carried in double-double (about 106 bits; a long double product, 64 bits, would itself be
// off by about 1e-13 after 10^7 steps, as much as double's own error): the study measures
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
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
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
    for (std::size_t k = 0; k < 3; ++k)
      c[3 * r + k] = a[3 * r] * b[k] + a[3 * r + 1] * b[3 + k] + a[3 * r + 2] * b[6 + k];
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
Quaternion<LD> to_ld(const DDQuat& q) {
  return Quaternion<LD>(to_ld(q[0]), to_ld(q[1]), to_ld(q[2]), to_ld(q[3]));
}
template <class T>
Quaternion<LD> to_ld(const Quaternion<T>& q) {
  return Quaternion<LD>(LD(q.w()), LD(q.x()), LD(q.y()), LD(q.z()));
}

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
  const Quaternion<LD> d = a.normalized() * b.normalized().conjugate();
  return 2 * std::atan2(std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()), std::fabs(d.w()));
}

struct Errors {
  LD orthogonality, det, angle, norm;
  bool has_norm;
};
Errors errors(const Matrix3<LD>& m, const Matrix3<LD>& ref_rotation) {
  return {hamilton::orthogonality_error(m), m.determinant() - 1,
          angle_between(project(m), ref_rotation), 0, false};
}
Errors errors(const Quaternion<LD>& q, const Quaternion<LD>& ref) {
  const LD n2 = q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
  return {std::sqrt(LD(3)) * std::fabs(n2 * n2 - 1), n2 * n2 * n2 - 1, angle_between(q, ref),
          std::sqrt(n2) - 1, true};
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
  std::vector<Matrix3<T>> m;     // S_k, rounded to T
  std::size_t size() const { return q.size(); }
};

// Rounds a long-double rotation to T, component by component (correctly rounded): the
// steps carry no bias from how they were made. (A step with a biased norm, as
// normalized() leaves a nearly unit quaternion, +0.13 eps on average, would make every
// product's norm drift linearly; see docs/benchmarks.md.)
template <class T>
void add_step(Steps<T>& s, const UnitQuaternion<LD>& u) {
  s.q.push_back(Quaternion<T>(T(u.w()), T(u.x()), T(u.y()), T(u.z())));
  const Matrix3<LD> m = u.to_matrix();
  Matrix3<T> r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r(i, j) = T(m(i, j));
  s.m.push_back(r);
}

// The steps, made in chunks of `chunk` as the study goes (a fresh random rotation for
// every step: a cycled pool would add the pool's mean rounding error once per cycle, a
// linear drift that real data does not have). Rotation vectors with independent normal
// components, sigma 0.01 rad; or 1 mrad about a fixed, not axis-aligned axis.
template <class T>
class StepSource {
 public:
  static constexpr std::size_t chunk = 65536;
  StepSource(bool random_small, std::uint64_t seed) : random_(random_small), g_(seed) {
    if (!random_) {
      for (std::size_t i = 0; i < chunk; ++i)
        add_step(s_,
                 UnitQuaternion<LD>::from_axis_angle(Vector3<LD>{1, 2, 3}.normalized(), 0.001L));
    }
  }
  // The next `count` (<= chunk) steps.
  const Steps<T>& next(std::size_t count) {
    if (random_) {
      s_.q.clear();
      s_.m.clear();
      for (std::size_t i = 0; i < count; ++i) {
        const double x = n_(g_), y = n_(g_), z = n_(g_);
        add_step(s_, from_rotation_vector<LD>(Vector3<LD>{x, y, z}));
      }
    }
    return s_;
  }

 private:
  bool random_;
  std::mt19937_64 g_;
  std::normal_distribution<double> n_{0.0, 0.01};
  Steps<T> s_;
};

using Clock = std::chrono::steady_clock;

// One method: its state, advanced over a chunk of steps (`run(steps, k0, count)`, k0 the
// global index of the chunk's first step), and measured at checkpoints.
struct Method {
  Row proto;
  std::function<void(std::uint64_t k0, std::size_t count)> run;
  std::function<Errors(std::size_t checkpoint)> measure;
  Clock::duration spent{};
};

template <class T>
void study(std::vector<Row>& rows, const char* precision, bool random_small,
           std::uint64_t max_steps, std::uint64_t seed) {
  const auto cps = checkpoints(max_steps);
  const std::string step = random_small ? "random_small" : "constant_axis";
  std::fprintf(stderr, "  %s %s ...\n", precision, step.c_str());
  StepSource<T> source(random_small, seed);
  const Steps<T>* s = nullptr;  // the current chunk
  std::vector<Method> methods;
  const auto proto = [&](const char* name, int every) {
    return Row{precision, step, name, every, 0, {}, 0};
  };

  // The references, in double-double; their measurements also record the rotation the
  // other methods are compared with at each checkpoint.
  DDQuat ref_q{DD{1}, DD{}, DD{}, DD{}};
  DDMat ref_m{DD{1}, DD{}, DD{}, DD{}, DD{1}, DD{}, DD{}, DD{}, DD{1}};
  Quaternion<LD> ref_q_now;
  Matrix3<LD> ref_m_rot_now;
  methods.push_back({proto("quaternion_exact", 0),
                     [&](std::uint64_t, std::size_t count) {
                       for (std::size_t i = 0; i < count; ++i)
                         ref_q = dd_mul(ref_q, to_dd(s->q[i]));
                     },
                     [&](std::size_t) {
                       ref_q_now = to_ld(ref_q);
                       return errors(ref_q_now, ref_q_now);
                     }});
  methods.push_back({proto("matrix_exact", 0),
                     [&](std::uint64_t, std::size_t count) {
                       for (std::size_t i = 0; i < count; ++i)
                         ref_m = dd_mul(ref_m, to_dd(s->m[i]));
                     },
                     [&](std::size_t) {
                       const Matrix3<LD> m = to_ld(ref_m);
                       ref_m_rot_now = project(m);
                       return errors(m, ref_m_rot_now);
                     }});

  // The methods under test. Their states live in these vectors (stable addresses).
  std::vector<Matrix3<T>> mats(9, Matrix3<T>::identity());
  std::vector<Quaternion<T>> quats(3, Quaternion<T>(T(1), T(0), T(0), T(0)));
  const auto measure_m = [&](std::size_t j) {
    return [&, j](std::size_t) { return errors(to_ld(mats[j]), ref_m_rot_now); };
  };
  const auto measure_q = [&](std::size_t j) {
    return [&, j](std::size_t) { return errors(to_ld(quats[j]), ref_q_now); };
  };
  methods.push_back({proto("matrix_raw", 0),
                     [&](std::uint64_t, std::size_t count) {
                       Matrix3<T> m = mats[0];
                       for (std::size_t i = 0; i < count; ++i) m = m * s->m[i];
                       mats[0] = m;
                     },
                     measure_m(0)});
  using O = hamilton::Orthonormalization;
  const std::pair<O, const char*> fixes[] = {{O::gram_schmidt, "matrix_gram_schmidt"},
                                             {O::nearest, "matrix_nearest"},
                                             {O::newton_higham, "matrix_newton_higham"},
                                             {O::first_order, "matrix_first_order"}};
  std::size_t j = 1;
  for (const auto& [fix, name] : fixes) {
    for (const int every : {1, 100}) {
      methods.push_back({proto(name, every),
                         [&, j, fix = fix, every](std::uint64_t k0, std::size_t count) {
                           Matrix3<T> m = mats[j];
                           for (std::size_t i = 0; i < count; ++i) {
                             m = m * s->m[i];
                             if ((k0 + i + 1) % std::uint64_t(every) == 0)
                               m = hamilton::orthonormalize(m, fix);
                           }
                           mats[j] = m;
                         },
                         measure_m(j)});
      ++j;
    }
  }
  methods.push_back({proto("quaternion_raw", 0),
                     [&](std::uint64_t, std::size_t count) {
                       Quaternion<T> q = quats[0];
                       for (std::size_t i = 0; i < count; ++i) q = q * s->q[i];
                       quats[0] = q;
                     },
                     measure_q(0)});
  for (const int every : {1, 100}) {
    const std::size_t jq = every == 1 ? 1 : 2;
    methods.push_back({proto("quaternion_normalize", every),
                       [&, jq, every](std::uint64_t k0, std::size_t count) {
                         Quaternion<T> q = quats[jq];
                         for (std::size_t i = 0; i < count; ++i) {
                           q = q * s->q[i];
                           if ((k0 + i + 1) % std::uint64_t(every) == 0) q = q.normalized();
                         }
                         quats[jq] = q;
                       },
                       measure_q(jq)});
  }

  // All methods advance together, chunk by chunk, each timed on its own; at every
  // checkpoint the references are measured first.
  std::uint64_t k = 0;
  for (std::size_t c = 0; c < cps.size(); ++c) {
    while (k < cps[c]) {
      const auto count =
          static_cast<std::size_t>(std::min<std::uint64_t>(StepSource<T>::chunk, cps[c] - k));
      s = &source.next(count);
      for (Method& m : methods) {
        const auto t0 = Clock::now();
        m.run(k, count);
        m.spent += Clock::now() - t0;
      }
      k += count;
    }
    for (Method& m : methods) {
      Row r = m.proto;
      r.steps = cps[c];
      r.e = m.measure(c);
      r.ns_per_step = std::chrono::duration<double, std::nano>(m.spent).count() / double(cps[c]);
      rows.push_back(r);
    }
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
    check(d.hi == std::ldexp(1.0, -60) && d.lo == 0,
          "dd: (1 + 2^-30)^2 - (1 + 2^-29) == 2^-60 exactly", LD(d.hi), LD(std::ldexp(1.0, -60)));
    const DD e = (DD{1.0} + DD{std::ldexp(1.0, -70)}) - DD{1.0};
    check(e.hi == std::ldexp(1.0, -70) && e.lo == 0, "dd: (1 + 2^-70) - 1 == 2^-70 exactly",
          LD(e.hi), LD(std::ldexp(1.0, -70)));
  }
  // 2. A constant step about a fixed axis has a closed form: s^n has angle n * angle(s) and
  //    norm |s|^n, about the same axis. Compare the double-double product after 10^5 steps.
  {
    const std::uint64_t n = 100000;
    StepSource<double> source(false, 0);
    const Steps<double>& s = source.next(1);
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
    for (std::size_t i = 0; i < 4; ++i)
      diff = std::max(diff, std::fabs(ql.data()[i] - closed.data()[i]));
    // The closed form itself is evaluated in long double: n * half carries about
    // n * eps_ld of argument error.
    const LD bound = LD(n) * LD(4) * std::numeric_limits<LD>::epsilon();
    check(diff <= bound, "dd quaternion product, 10^5 constant steps, against the closed form",
          diff, bound);
  }
  // 3. The double-double matrix product against a long-double product of the same random
  //    steps (long double is independent arithmetic; it carries about k * eps_ld error).
  {
    const std::uint64_t n = 100000;
    StepSource<double> source(true, 7);
    const Steps<double>& s = source.next(StepSource<double>::chunk);
    DDMat m{DD{1}, DD{}, DD{}, DD{}, DD{1}, DD{}, DD{}, DD{}, DD{1}};
    Matrix3<LD> l = Matrix3<LD>::identity();
    for (std::uint64_t k = 0; k < n; ++k) {
      m = dd_mul(m, to_dd(s.m[k % s.size()]));
      l = l * to_ld(s.m[k % s.size()]);
    }
    LD diff = 0;
    const Matrix3<LD> ml = to_ld(m);
    for (std::size_t i = 0; i < 9; ++i)
      diff = std::max(diff, std::fabs(ml.data()[i] - l.data()[i]));
    const LD bound = LD(n) * LD(8) * std::numeric_limits<LD>::epsilon();
    const LD floor = LD(n) * LD(1e-4) * std::numeric_limits<LD>::epsilon();
    check(diff <= bound && diff > 0, "dd matrix product, 10^5 random steps, against long double",
          diff, bound);
    // The comparison must see long double's own rounding, or it tests nothing.
    check(diff >= floor, "  ... and the two differ by long double's rounding (not identical)", diff,
          floor);
  }
  // 4. The angle measurement: two rotations 1e-15 rad apart about z, in both forms.
  {
    const LD t = 1e-15L;
    const Quaternion<LD> a(1, 0, 0, 0), b(std::cos(t / 2), 0, 0, std::sin(t / 2));
    Matrix3<LD> rb = Matrix3<LD>::identity();
    rb(0, 0) = std::cos(t), rb(0, 1) = -std::sin(t), rb(1, 0) = std::sin(t), rb(1, 1) = std::cos(t);
    const LD eq = std::fabs(angle_between(a, b) - t),
             em = std::fabs(angle_between(Matrix3<LD>::identity(), rb) - t);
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
      std::fprintf(stderr,
                   "usage: %s [--max-steps N (>= 10)] [--csv PATH] [--seed S] [--self-check]\n",
                   argv[0]);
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
  out << "precision,step,method,every,steps,orthogonality_error,det_error,angle_error,ns_per_step,"
         "norm_error\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%s,%s,%s,%d,%llu,%.6Le,%.6Le,%.6Le,%.3f,",
                  r.precision.c_str(), r.step.c_str(), r.method.c_str(), r.every,
                  static_cast<unsigned long long>(r.steps), r.e.orthogonality, r.e.det, r.e.angle,
                  r.ns_per_step);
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
