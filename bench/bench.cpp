// hamilton_bench: hamilton against its peers, measured in the same run.
//
// Families are <Operation>_<Implementation><Scalar>[/N]: Implementation is Hamilton
// (UnitQuaternion), HamiltonMatrix (Matrix3), HamiltonBatch (hamilton::batch over
// structure-of-arrays views, or over spans for Slerp), HamiltonEigenTyped (hamilton
// called with Eigen types), Eigen (Eigen::Quaternion), EigenMatrix (Eigen::Matrix3),
// Glm (glm::qua), GlmMatrix (glm::mat3) and Qvm (boost::qvm::quat); glm and Boost.QVM are
// compiled in only when their headers were found (the context line "contenders" says).
//
// Compose, Rotate, ToMatrix, FromMatrix, Normalize, Slerp: each iteration applies the
// operation to all N prepared random inputs and writes the N results to an array;
// items_per_second is per operation. Compose and ComposeChain run at N = 128, where the
// inputs and outputs of every form fit a 32 KiB L1 data cache (the largest, double 3x3
// matrices, take 3 x 9 KiB), and at N = 262144, far larger than L2 (8 MiB per array of
// double quaternions, 18 MiB of double matrices). The other families run at N = 1024
// (L2-resident; the float quaternion forms also fit L1). ComposeChain: one dependent chain
// acc = acc * x[i] over the N inputs (the latency of one product).
// RotateMany/n: n = 1, 2, 3, 4, 8, ... 4096 points rotated by one rotation, the conversion to a
// matrix (for the *Matrix forms) counted inside, once per n points.
// FmaPeak: the machine's peak rate of multiply-add slots per second in this build's
// widest vectors (see FmaPeak below), for the batch paths' fraction of peak.
//
// Every contender sees the same seeded data. DoNotOptimize on the output's address and
// ClobberMemory after the loop keep the stores (and so the work) alive: without them
// Clang deletes whole loops whose output is never read. Counters mul and add give the
// operation count of one item (the prediction; fused multiply-adds count as one of each).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>

#if HAMILTON_BENCH_GLM
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#endif
#if HAMILTON_BENCH_QVM
#include <boost/qvm/mat.hpp>
#include <boost/qvm/mat_operations.hpp>
#include <boost/qvm/quat.hpp>
#include <boost/qvm/quat_operations.hpp>
#include <boost/qvm/quat_vec_operations.hpp>
#include <boost/qvm/vec.hpp>
#include <boost/qvm/vec_operations.hpp>
#include <boost/version.hpp>
#endif

namespace {

constexpr std::size_t n_l1 = 128;        // Compose, ComposeChain: every form fits L1
constexpr std::size_t n_small = 1024;    // the other families
constexpr std::size_t n_large = 262144;  // Compose, ComposeChain: far beyond L2

using hamilton::Matrix3;
using hamilton::Quaternion;
using hamilton::UnitQuaternion;
using hamilton::Vector3;
template <class T>
using EMat = Eigen::Matrix<T, 3, 3>;
template <class T>
using EVec = Eigen::Matrix<T, 3, 1>;

// The same random rotations in every form, a random point per rotation, and a random
// unnormalised quaternion per rotation (for Normalize).
template <class T>
struct RotationData {
  std::vector<UnitQuaternion<T>> q, r;
  std::vector<Matrix3<T>> m, n;
  std::vector<Eigen::Quaternion<T>> eq, er;
  std::vector<EMat<T>> em, en;
  std::vector<Vector3<T>> p;
  std::vector<EVec<T>> ep;
  std::vector<Quaternion<T>> raw;
  std::vector<Eigen::Quaternion<T>> eraw;
  std::vector<T> t;  // slerp parameters in [0, 1]
  // Structure of arrays (for HamiltonBatch): q, r and p by component.
  std::vector<T> qw, qx, qy, qz, rw, rx, ry, rz, px, py, pz;
#if HAMILTON_BENCH_GLM
  std::vector<glm::qua<T>> gq, gr, graw;
  std::vector<glm::mat<3, 3, T>> gm, gn;
  std::vector<glm::vec<3, T>> gp;
#endif
#if HAMILTON_BENCH_QVM
  std::vector<boost::qvm::quat<T>> vq, vr, vraw;
  std::vector<boost::qvm::mat<T, 3, 3>> vm;
  std::vector<boost::qvm::vec<T, 3>> vp;
#endif
  explicit RotationData(std::size_t size) {
    std::mt19937_64 g(20261214);
    std::uniform_real_distribution<T> u(T(-1), T(1)), u01(T(0), T(1));
    for (std::size_t i = 0; i < size; ++i) {
      q.push_back(UnitQuaternion<T>::random(g));
      r.push_back(UnitQuaternion<T>::random(g));
      m.push_back(q.back().to_matrix());
      n.push_back(r.back().to_matrix());
      eq.push_back(q.back().to_eigen());
      er.push_back(r.back().to_eigen());
      em.push_back(m.back().to_eigen());
      en.push_back(n.back().to_eigen());
      p.push_back(Vector3<T>{u(g), u(g), u(g)});
      ep.push_back(p.back().to_eigen());
      raw.push_back(Quaternion<T>{u(g), u(g), u(g), u(g)} * T(3));
      eraw.push_back(
          Eigen::Quaternion<T>(raw.back().w(), raw.back().x(), raw.back().y(), raw.back().z()));
      t.push_back(u01(g));
      qw.push_back(q.back().w()), qx.push_back(q.back().x()), qy.push_back(q.back().y()),
          qz.push_back(q.back().z());
      rw.push_back(r.back().w()), rx.push_back(r.back().x()), ry.push_back(r.back().y()),
          rz.push_back(r.back().z());
      px.push_back(p.back()[0]), py.push_back(p.back()[1]), pz.push_back(p.back()[2]);
#if HAMILTON_BENCH_GLM
      gq.push_back(glm::qua<T>(q.back().w(), q.back().x(), q.back().y(), q.back().z()));
      gr.push_back(glm::qua<T>(r.back().w(), r.back().x(), r.back().y(), r.back().z()));
      graw.push_back(glm::qua<T>(raw.back().w(), raw.back().x(), raw.back().y(), raw.back().z()));
      glm::mat<3, 3, T> ga, gb;  // column-major: ga[column][row]
      for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 3; ++k)
          ga[int(c)][int(k)] = m.back()(k, c), gb[int(c)][int(k)] = n.back()(k, c);
      gm.push_back(ga);
      gn.push_back(gb);
      gp.push_back(glm::vec<3, T>(p.back()[0], p.back()[1], p.back()[2]));
#endif
#if HAMILTON_BENCH_QVM
      vq.push_back(boost::qvm::quat<T>{{q.back().w(), q.back().x(), q.back().y(), q.back().z()}});
      vr.push_back(boost::qvm::quat<T>{{r.back().w(), r.back().x(), r.back().y(), r.back().z()}});
      vraw.push_back(
          boost::qvm::quat<T>{{raw.back().w(), raw.back().x(), raw.back().y(), raw.back().z()}});
      boost::qvm::mat<T, 3, 3> a;  // a[row][column]
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t c = 0; c < 3; ++c) a.a[k][c] = m.back()(k, c);
      vm.push_back(a);
      vp.push_back(boost::qvm::vec<T, 3>{{p.back()[0], p.back()[1], p.back()[2]}});
#endif
    }
  }
  std::size_t size() const { return q.size(); }
};

template <class T>
const RotationData<T>& data(std::size_t size) {
  static std::map<std::size_t, std::unique_ptr<RotationData<T>>> cache;
  auto& d = cache[size];
  if (!d) d = std::make_unique<RotationData<T>>(size);
  return *d;
}

std::int64_t i64(std::size_t n) { return static_cast<std::int64_t>(n); }

void set_ops(benchmark::State& s, std::size_t items_per_iteration, double mul, double add) {
  s.SetItemsProcessed(i64(static_cast<std::size_t>(s.iterations()) * items_per_iteration));
  s.counters["mul"] = mul;
  s.counters["add"] = add;
}

// Runs out[i] = f(i) over all inputs per iteration, the output kept alive.
template <class Out, class F>
void over_array(benchmark::State& s, std::size_t n, F f, double mul = 0, double add = 0) {
  std::vector<Out> out(n);
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = f(i);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, mul, add);
}

// A dependent chain: acc = acc * x[i] over all inputs per iteration.
template <class Acc, class X>
void chain(benchmark::State& s, const std::vector<X>& x, Acc acc, double mul, double add) {
  for (auto _ : s) {
    for (std::size_t i = 0; i < x.size(); ++i) acc = acc * x[i];
    benchmark::DoNotOptimize(acc);
  }
  set_ops(s, x.size(), mul, add);
}

std::size_t arg(const benchmark::State& s) { return static_cast<std::size_t>(s.range(0)); }

// ---- Compose: independent products (throughput) ----
template <class T>
void Compose_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return d.q[i] * d.r[i]; }, 16, 12);
}
template <class T>
void Compose_HamiltonMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<Matrix3<T>>(
      s, d.size(), [&](std::size_t i) { return d.m[i] * d.n[i]; }, 27, 18);
}
template <class T>
void Compose_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  const std::size_t n = d.size();
  std::vector<T> w(n), x(n), y(n), z(n);
  const hamilton::batch::QuaternionArrays<const T> a{d.qw.data(), d.qx.data(), d.qy.data(),
                                                     d.qz.data(), n};
  const hamilton::batch::QuaternionArrays<const T> b{d.rw.data(), d.rx.data(), d.ry.data(),
                                                     d.rz.data(), n};
  const hamilton::batch::QuaternionArrays<T> out{w.data(), x.data(), y.data(), z.data(), n};
  for (auto _ : s) {
    benchmark::DoNotOptimize(w.data());
    hamilton::batch::compose<T>(a, b, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, 16, 12);
}
template <class T>
void Compose_Eigen(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<Eigen::Quaternion<T>>(
      s, d.size(), [&](std::size_t i) { return d.eq[i] * d.er[i]; }, 16, 12);
}
template <class T>
void Compose_EigenMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<EMat<T>>(
      s, d.size(), [&](std::size_t i) -> EMat<T> { return d.em[i] * d.en[i]; }, 27, 18);
}
#if HAMILTON_BENCH_GLM
template <class T>
void Compose_Glm(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<glm::qua<T>>(
      s, d.size(), [&](std::size_t i) { return d.gq[i] * d.gr[i]; }, 16, 12);
}
template <class T>
void Compose_GlmMatrix(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<glm::mat<3, 3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gm[i] * d.gn[i]; }, 27, 18);
}
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Compose_Qvm(benchmark::State& s) {
  const auto& d = data<T>(arg(s));
  over_array<boost::qvm::quat<T>>(
      s, d.size(), [&](std::size_t i) { return d.vq[i] * d.vr[i]; }, 16, 12);
}
#endif

// ---- ComposeChain: one dependent chain (latency) ----
template <class T>
void ComposeChain_Hamilton(benchmark::State& s) {
  chain(s, data<T>(arg(s)).q, UnitQuaternion<T>{}, 16, 12);
}
template <class T>
void ComposeChain_HamiltonMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).m, Matrix3<T>::identity(), 27, 18);
}
template <class T>
void ComposeChain_Eigen(benchmark::State& s) {
  chain(s, data<T>(arg(s)).eq, Eigen::Quaternion<T>::Identity(), 16, 12);
}
template <class T>
void ComposeChain_EigenMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).em, EMat<T>(EMat<T>::Identity()), 27, 18);
}
#if HAMILTON_BENCH_GLM
template <class T>
void ComposeChain_Glm(benchmark::State& s) {
  chain(s, data<T>(arg(s)).gq, glm::qua<T>(T(1), T(0), T(0), T(0)), 16, 12);
}
template <class T>
void ComposeChain_GlmMatrix(benchmark::State& s) {
  chain(s, data<T>(arg(s)).gm, glm::mat<3, 3, T>(T(1)), 27, 18);
}
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void ComposeChain_Qvm(benchmark::State& s) {
  chain(s, data<T>(arg(s)).vq, boost::qvm::quat<T>{{T(1), T(0), T(0), T(0)}}, 16, 12);
}
#endif

// ---- Rotate: one point per rotation ----
template <class T>
void Rotate_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Vector3<T>>(
      s, d.size(), [&](std::size_t i) { return d.q[i].rotate(d.p[i]); }, 18, 12);
}
template <class T>
void Rotate_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.q[i] * d.ep[i]; }, 18, 12);
}
template <class T>
void Rotate_HamiltonMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Vector3<T>>(
      s, d.size(), [&](std::size_t i) { return d.m[i] * d.p[i]; }, 9, 6);
}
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
  set_ops(s, n, 18, 12);
}
template <class T>
void Rotate_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.eq[i] * d.ep[i]; }, 15, 15);
}
template <class T>
void Rotate_EigenMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EVec<T>>(
      s, d.size(), [&](std::size_t i) -> EVec<T> { return d.em[i] * d.ep[i]; }, 9, 6);
}
#if HAMILTON_BENCH_GLM
template <class T>
void Rotate_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::vec<3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gq[i] * d.gp[i]; }, 18, 12);
}
template <class T>
void Rotate_GlmMatrix(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::vec<3, T>>(
      s, d.size(), [&](std::size_t i) { return d.gm[i] * d.gp[i]; }, 9, 6);
}
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Rotate_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::vec<T, 3>>(s, d.size(), [&](std::size_t i) { return d.vq[i] * d.vp[i]; });
}
#endif

// ---- conversions and normalisation ----
template <class T>
void ToMatrix_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Matrix3<T>>(s, d.size(), [&](std::size_t i) { return d.q[i].to_matrix(); });
}
template <class T>
void ToMatrix_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EMat<T>>(s, d.size(),
                      [&](std::size_t i) -> EMat<T> { return d.q[i].to_matrix().to_eigen(); });
}
template <class T>
void ToMatrix_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EMat<T>>(s, d.size(),
                      [&](std::size_t i) -> EMat<T> { return d.eq[i].toRotationMatrix(); });
}
template <class T>
void FromMatrix_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return UnitQuaternion<T>::from_matrix(d.m[i]); });
}
template <class T>
void FromMatrix_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return UnitQuaternion<T>::from_matrix(d.em[i]); });
}
template <class T>
void FromMatrix_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return Eigen::Quaternion<T>(d.em[i]); });
}
template <class T>
void Normalize_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Quaternion<T>>(s, d.size(), [&](std::size_t i) { return d.raw[i].normalized(); });
}
template <class T>
void Normalize_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return d.eraw[i].normalized(); });
}
#if HAMILTON_BENCH_GLM
template <class T>
void ToMatrix_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::mat<3, 3, T>>(s, d.size(),
                                [&](std::size_t i) { return glm::mat3_cast(d.gq[i]); });
}
template <class T>
void FromMatrix_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(), [&](std::size_t i) { return glm::quat_cast(d.gm[i]); });
}
template <class T>
void Normalize_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(), [&](std::size_t i) { return glm::normalize(d.graw[i]); });
}
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void ToMatrix_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::mat<T, 3, 3>>(s, d.size(), [&](std::size_t i) {
    return boost::qvm::convert_to<boost::qvm::mat<T, 3, 3>>(d.vq[i]);
  });
}
template <class T>
void FromMatrix_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(s, d.size(), [&](std::size_t i) {
    return boost::qvm::convert_to<boost::qvm::quat<T>>(d.vm[i]);
  });
}
template <class T>
void Normalize_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(s, d.size(),
                                  [&](std::size_t i) { return boost::qvm::normalized(d.vraw[i]); });
}
#endif

// ---- Slerp: each pair (q[i], r[i]) at its own t[i] ----
template <class T>
void Slerp_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return hamilton::slerp(d.q[i], d.r[i], d.t[i]); });
}
template <class T>
void Slerp_HamiltonBatch(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  std::vector<UnitQuaternion<T>> out(d.size());
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    hamilton::batch::slerp<T>(d.q, d.r, d.t, out);
    benchmark::ClobberMemory();
  }
  set_ops(s, d.size(), 0, 0);
}
template <class T>
void Slerp_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return d.eq[i].slerp(d.t[i], d.er[i]); });
}
#if HAMILTON_BENCH_GLM
template <class T>
void Slerp_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(),
                          [&](std::size_t i) { return glm::slerp(d.gq[i], d.gr[i], d.t[i]); });
}
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void Slerp_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(
      s, d.size(), [&](std::size_t i) { return boost::qvm::slerp(d.vq[i], d.vr[i], d.t[i]); });
}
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
  set_ops(s, n, 18, 12);
}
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
  set_ops(s, n, 9 + 12.0 / double(n), 6 + 12.0 / double(n));
}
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
  set_ops(s, n, 0, 0);
}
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
  set_ops(s, n, 15, 15);
}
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
  set_ops(s, n, 9 + 12.0 / double(n), 6 + 12.0 / double(n));
}

// ---- FmaPeak: the multiply-add slots this build can issue per second ----
// 12 independent chains acc = acc * a + b on registers of the batch paths' width
// (hamilton::detail::soa_width: 4 floats or 2 doubles with SSE2, 8 or 4 with AVX). With
// FMA in the build each is one fused multiply-add; without, one multiply and one add (on
// x86 the multiplications then bound the rate, as they bound a product's). 12 chains
// cover the latency of either form on the two pipes current x86 cores have. items =
// lane-slots; Compose's peak is this rate / 16 (its 16 multiplications, each one slot; its
// 12 additions fuse into them, or go to the separate add pipes).
template <class T>
void FmaPeak(benchmark::State& s) {
  constexpr std::size_t w = hamilton::detail::soa_width<T>;
#if HAMILTON_SIMD
  using V = hamilton::detail::Vec<T, w>;
#else
  using V = T;
#endif
  constexpr int chains = 12, rounds = 256;
  V acc[chains];
  for (int j = 0; j < chains; ++j) acc[j] = V{} + T(1) + T(j) / T(64);
  V a = V{} + T(0.999), b = V{} + T(0.001);
  for (auto _ : s) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    for (int k = 0; k < rounds; ++k) {
      for (int j = 0; j < chains; ++j) acc[j] = acc[j] * a + b;
    }
    for (int j = 0; j < chains; ++j) benchmark::DoNotOptimize(acc[j]);
  }
  s.SetItemsProcessed(s.iterations() * chains * rounds * i64(w));
  s.counters["lanes"] = double(w);
#ifdef __FMA__
  s.counters["fma"] = 1;
#else
  s.counters["fma"] = 0;
#endif
}

#define HAMILTON_BENCH_BOTH(f)  \
  BENCHMARK_TEMPLATE(f, float); \
  BENCHMARK_TEMPLATE(f, double)
#define HAMILTON_BENCH_SIZES(f)                          \
  BENCHMARK_TEMPLATE(f, float)->Arg(n_l1)->Arg(n_large); \
  BENCHMARK_TEMPLATE(f, double)->Arg(n_l1)->Arg(n_large)
#define HAMILTON_BENCH_MANY(f)                                                        \
  BENCHMARK_TEMPLATE(f, float)->DenseRange(1, 4)->RangeMultiplier(2)->Range(8, 4096); \
  BENCHMARK_TEMPLATE(f, double)->DenseRange(1, 4)->RangeMultiplier(2)->Range(8, 4096)

HAMILTON_BENCH_SIZES(Compose_Hamilton);
HAMILTON_BENCH_SIZES(Compose_HamiltonMatrix);
HAMILTON_BENCH_SIZES(Compose_HamiltonBatch);
HAMILTON_BENCH_SIZES(Compose_Eigen);
HAMILTON_BENCH_SIZES(Compose_EigenMatrix);
HAMILTON_BENCH_SIZES(ComposeChain_Hamilton);
HAMILTON_BENCH_SIZES(ComposeChain_HamiltonMatrix);
HAMILTON_BENCH_SIZES(ComposeChain_Eigen);
HAMILTON_BENCH_SIZES(ComposeChain_EigenMatrix);
#if HAMILTON_BENCH_GLM
HAMILTON_BENCH_SIZES(Compose_Glm);
HAMILTON_BENCH_SIZES(Compose_GlmMatrix);
HAMILTON_BENCH_SIZES(ComposeChain_Glm);
HAMILTON_BENCH_SIZES(ComposeChain_GlmMatrix);
HAMILTON_BENCH_BOTH(Rotate_Glm);
HAMILTON_BENCH_BOTH(Rotate_GlmMatrix);
HAMILTON_BENCH_BOTH(ToMatrix_Glm);
HAMILTON_BENCH_BOTH(FromMatrix_Glm);
HAMILTON_BENCH_BOTH(Normalize_Glm);
HAMILTON_BENCH_BOTH(Slerp_Glm);
#endif
#if HAMILTON_BENCH_QVM
HAMILTON_BENCH_SIZES(Compose_Qvm);
HAMILTON_BENCH_SIZES(ComposeChain_Qvm);
HAMILTON_BENCH_BOTH(Rotate_Qvm);
HAMILTON_BENCH_BOTH(ToMatrix_Qvm);
HAMILTON_BENCH_BOTH(FromMatrix_Qvm);
HAMILTON_BENCH_BOTH(Normalize_Qvm);
HAMILTON_BENCH_BOTH(Slerp_Qvm);
#endif
HAMILTON_BENCH_BOTH(Rotate_Hamilton);
HAMILTON_BENCH_BOTH(Rotate_HamiltonEigenTyped);
HAMILTON_BENCH_BOTH(Rotate_HamiltonMatrix);
HAMILTON_BENCH_BOTH(Rotate_HamiltonBatch);
HAMILTON_BENCH_BOTH(Rotate_Eigen);
HAMILTON_BENCH_BOTH(Rotate_EigenMatrix);
HAMILTON_BENCH_BOTH(ToMatrix_Hamilton);
HAMILTON_BENCH_BOTH(ToMatrix_HamiltonEigenTyped);
HAMILTON_BENCH_BOTH(ToMatrix_Eigen);
HAMILTON_BENCH_BOTH(FromMatrix_Hamilton);
HAMILTON_BENCH_BOTH(FromMatrix_HamiltonEigenTyped);
HAMILTON_BENCH_BOTH(FromMatrix_Eigen);
HAMILTON_BENCH_BOTH(Normalize_Hamilton);
HAMILTON_BENCH_BOTH(Normalize_Eigen);
HAMILTON_BENCH_BOTH(Slerp_Hamilton);
HAMILTON_BENCH_BOTH(Slerp_HamiltonBatch);
HAMILTON_BENCH_BOTH(Slerp_Eigen);
HAMILTON_BENCH_MANY(RotateMany_Hamilton);
HAMILTON_BENCH_MANY(RotateMany_HamiltonMatrix);
HAMILTON_BENCH_MANY(RotateMany_HamiltonBatch);
HAMILTON_BENCH_MANY(RotateMany_Eigen);
HAMILTON_BENCH_MANY(RotateMany_EigenMatrix);
HAMILTON_BENCH_BOTH(FmaPeak);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("hamilton_flags", HAMILTON_BENCH_FLAGS);
  std::string contenders = "hamilton, Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                           std::to_string(EIGEN_MAJOR_VERSION) + "." +
                           std::to_string(EIGEN_MINOR_VERSION);
#if HAMILTON_BENCH_GLM
  contenders += ", glm " + std::to_string(GLM_VERSION_MAJOR) + "." +
                std::to_string(GLM_VERSION_MINOR) + "." + std::to_string(GLM_VERSION_PATCH);
#else
  contenders += ", glm not found";
#endif
#if HAMILTON_BENCH_QVM
  contenders += ", Boost.QVM " + std::to_string(BOOST_VERSION / 100000) + "." +
                std::to_string(BOOST_VERSION / 100 % 1000);
#else
  contenders += ", Boost.QVM not found";
#endif
  benchmark::AddCustomContext("contenders", contenders);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
