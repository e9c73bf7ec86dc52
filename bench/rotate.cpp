// hamilton_bench: Rotate and RotateMany: rotating points (see bench/common.hpp for the
// conventions of every family).
#include "common.hpp"

namespace hamilton_bench {
namespace {

// ---- Rotate: one point per rotation ----
template <class T>
void Rotate_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Vector3<T>>(
      s, d.size(), [&](std::size_t i) { return d.q[i].rotate(d.p[i]); }, ops::quaternion_rotate);
}
HAMILTON_BENCH_BOTH(Rotate_Hamilton);
template <class T>
void Rotate_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.q[i] * d.ep[i]; },
      ops::quaternion_rotate);
}
HAMILTON_BENCH_BOTH(Rotate_HamiltonEigenTyped);
template <class T>
void Rotate_HamiltonMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Vector3<T>>(
      s, d.size(), [&](std::size_t i) { return d.m[i] * d.p[i]; }, ops::matrix_vector);
}
HAMILTON_BENCH_BOTH(Rotate_HamiltonMatrix);
template <class T>
void Rotate_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  const std::size_t n = d.size();
  std::vector<T> x(n), y(n), z(n);
  const hamilton::batch::QuaternionArrays<const T> q{d.qw.data(), d.qx.data(), d.qy.data(),
                                                     d.qz.data(), n};
  const hamilton::batch::Vector3Arrays<const T> p{d.px.data(), d.py.data(), d.pz.data(), n};
  const hamilton::batch::Vector3Arrays<T> out{x.data(), y.data(), z.data(), n};
  for (auto _ : s) {
    benchmark::DoNotOptimize(x.data());
    hamilton::batch::rotate<T>(q, p, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::quaternion_rotate);
}
HAMILTON_BENCH_BOTH(Rotate_HamiltonBatch);
template <class T>
void Rotate_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.eq[i] * d.ep[i]; }, ops::eigen_rotate);
}
HAMILTON_BENCH_BOTH(Rotate_Eigen);
template <class T>
void Rotate_EigenMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.em[i] * d.ep[i]; }, ops::matrix_vector);
}
HAMILTON_BENCH_BOTH(Rotate_EigenMatrix);
#if HAMILTON_BENCH_GLM
template <class T>
void Rotate_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::vec<3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gq[i] * d.gp[i]; }, ops::quaternion_rotate);
}
HAMILTON_BENCH_BOTH(Rotate_Glm);
template <class T>
void Rotate_GlmMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::vec<3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gm[i] * d.gp[i]; }, ops::matrix_vector);
}
HAMILTON_BENCH_BOTH(Rotate_GlmMatrix);
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Rotate_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::vec<T, 3>>(s, d.size(), [&](std::size_t i) { return d.vq[i] * d.vp[i]; });
}
HAMILTON_BENCH_BOTH(Rotate_Qvm);
#endif

// ---- RotateMany/n: n points by one rotation ----
// Quaternion form per point: 18 mul + 12 add in hamilton and glm (t = 2 (v x p) by
// multiplication), 15 mul + 15 add in Eigen (t = u + u). Matrix form: to_matrix once (12 mul +
// 12 add, the 24 flops) then 9 mul + 6 add per point; the counters give the per-point
// average for this n.
template <class T>
void RotateMany_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small * 4);
  const std::size_t n = arg(s);
  std::vector<Vector3<T>> out(n);
  std::size_t k = 0;  // a different rotation every iteration, so nothing is hoisted
  for (auto _ : s) {
    const UnitQuaternion<T>& q = d.q[k++ & (n_small - 1)];
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = q.rotate(d.p[i]);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::quaternion_rotate);
}
HAMILTON_BENCH_MANY(RotateMany_Hamilton);
template <class T>
void RotateMany_HamiltonMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small * 4);
  const std::size_t n = arg(s);
  std::vector<Vector3<T>> out(n);
  std::size_t k = 0;
  for (auto _ : s) {
    const Matrix3<T> m = d.q[k++ & (n_small - 1)].to_matrix();
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = m * d.p[i];
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::matrix_form_per_point(n));
}
HAMILTON_BENCH_MANY(RotateMany_HamiltonMatrix);
template <class T>
void RotateMany_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(n_small * 4);
  const std::size_t n = arg(s);
  std::vector<Vector3<T>> out(n);
  const std::span<const Vector3<T>> p(d.p.data(), n);
  std::size_t k = 0;
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    hamilton::batch::rotate<T>(d.q[k++ & (n_small - 1)], p, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::not_counted);
}
HAMILTON_BENCH_MANY(RotateMany_HamiltonBatch);
template <class T>
void RotateMany_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small * 4);
  const std::size_t n = arg(s);
  std::vector<EVec<T>> out(n);
  std::size_t k = 0;
  for (auto _ : s) {
    const Eigen::Quaternion<T>& q = d.eq[k++ & (n_small - 1)];
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = q * d.ep[i];
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::eigen_rotate);
}
HAMILTON_BENCH_MANY(RotateMany_Eigen);
template <class T>
void RotateMany_EigenMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small * 4);
  const std::size_t n = arg(s);
  std::vector<EVec<T>> out(n);
  std::size_t k = 0;
  for (auto _ : s) {
    const EMat<T> m = d.eq[k++ & (n_small - 1)].toRotationMatrix();
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = m * d.ep[i];
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops::matrix_form_per_point(n));
}
HAMILTON_BENCH_MANY(RotateMany_EigenMatrix);

// ---- RotateMatrix3X: the 100 000 columns of one Eigen 3 x N matrix by one rotation ----
// In place: hamilton::batch::rotate(q, P) against Eigen's P = R * P (which, as Eigen assumes
// a product aliases its destination, evaluates into a temporary and copies it back). Out of
// place: batch::rotate(q, P, out) against out.noalias() = R * P. Each iteration converts the
// rotation to a matrix too (R from Eigen's toRotationMatrix, as an Eigen user writes it).
// 100 000 columns: 2.4 MB of doubles, 1.2 MB of floats per matrix (L2, not L1).
inline constexpr Eigen::Index n_columns = 100000;
template <class T>
Eigen::Matrix<T, 3, Eigen::Dynamic> columns() {
  const auto& d = data<T>(n_small);
  Eigen::Matrix<T, 3, Eigen::Dynamic> p(3, n_columns);
  for (Eigen::Index i = 0; i < n_columns; ++i) p.col(i) = d.ep[std::size_t(i) % d.ep.size()];
  return p;
}
template <class T>
void RotateMatrix3X_HamiltonBatchInPlace(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  Eigen::Matrix<T, 3, Eigen::Dynamic> p = columns<T>();
  std::size_t k = 0;
  for (auto _ : s) {
    benchmark::DoNotOptimize(p.data());
    hamilton::batch::rotate(d.q[k++ & (n_small - 1)], p);
    benchmark::ClobberMemory();
  }
  set_ops(s, std::size_t(n_columns), ops::matrix_form_per_point(std::size_t(n_columns)));
}
HAMILTON_BENCH_BOTH(RotateMatrix3X_HamiltonBatchInPlace);
template <class T>
void RotateMatrix3X_EigenInPlace(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  Eigen::Matrix<T, 3, Eigen::Dynamic> p = columns<T>();
  std::size_t k = 0;
  for (auto _ : s) {
    const EMat<T> r = d.eq[k++ & (n_small - 1)].toRotationMatrix();
    benchmark::DoNotOptimize(p.data());
    p = r * p;
    benchmark::ClobberMemory();
  }
  set_ops(s, std::size_t(n_columns), ops::matrix_form_per_point(std::size_t(n_columns)));
}
HAMILTON_BENCH_BOTH(RotateMatrix3X_EigenInPlace);
template <class T>
void RotateMatrix3X_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  const Eigen::Matrix<T, 3, Eigen::Dynamic> p = columns<T>();
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, n_columns);
  std::size_t k = 0;
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    hamilton::batch::rotate(d.q[k++ & (n_small - 1)], p, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, std::size_t(n_columns), ops::matrix_form_per_point(std::size_t(n_columns)));
}
HAMILTON_BENCH_BOTH(RotateMatrix3X_HamiltonBatch);
template <class T>
void RotateMatrix3X_EigenNoalias(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  const Eigen::Matrix<T, 3, Eigen::Dynamic> p = columns<T>();
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, n_columns);
  std::size_t k = 0;
  for (auto _ : s) {
    const EMat<T> r = d.eq[k++ & (n_small - 1)].toRotationMatrix();
    benchmark::DoNotOptimize(out.data());
    out.noalias() = r * p;
    benchmark::ClobberMemory();
  }
  set_ops(s, std::size_t(n_columns), ops::matrix_form_per_point(std::size_t(n_columns)));
}
HAMILTON_BENCH_BOTH(RotateMatrix3X_EigenNoalias);

}  // namespace
}  // namespace hamilton_bench
