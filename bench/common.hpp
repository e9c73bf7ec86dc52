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
//
// This header holds what every family shares: the data, the loops, the operation counts
// and the registration macros. Each family is a file of its own (compose.cpp, rotate.cpp,
// convert.cpp, slerp.cpp, peak.cpp) with each benchmark registered beside its definition;
// main.cpp adds the context lines.
#ifndef HAMILTON_BENCH_COMMON_HPP
#define HAMILTON_BENCH_COMMON_HPP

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

namespace hamilton_bench {

// The operation counts of one item, the counters mul and add (the prediction; a fused
// multiply-add counts as one of each).
struct Ops {
  double mul, add;
};
namespace ops {
inline constexpr Ops not_counted{0, 0};
inline constexpr Ops quaternion_product{16, 12};  // the Hamilton product
inline constexpr Ops matrix_product{27, 18};      // 3x3 times 3x3
inline constexpr Ops quaternion_rotate{18, 12};   // p + w t + v x t, t = 2 v x p (hamilton, glm)
inline constexpr Ops eigen_rotate{15, 15};        // Eigen's form, t = u + u
inline constexpr Ops matrix_vector{9, 6};         // 3x3 times a 3-vector
inline constexpr Ops to_matrix{12, 12};           // the unit form of the rotation matrix
// n points by one rotation in the matrix form: to_matrix once, then a matrix-vector
// product per point, as the average per point.
inline Ops matrix_form_per_point(std::size_t n) {
  return {matrix_vector.mul + to_matrix.mul / double(n),
          matrix_vector.add + to_matrix.add / double(n)};
}
}  // namespace ops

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

inline std::int64_t i64(std::size_t n) { return static_cast<std::int64_t>(n); }

inline void set_ops(benchmark::State& s, std::size_t items_per_iteration, Ops ops) {
  s.SetItemsProcessed(i64(static_cast<std::size_t>(s.iterations()) * items_per_iteration));
  s.counters["mul"] = ops.mul;
  s.counters["add"] = ops.add;
}

// Runs out[i] = f(i) over all inputs per iteration, the output kept alive.
template <class Out, class F>
void over_array(benchmark::State& s, std::size_t n, F f, Ops ops = ops::not_counted) {
  std::vector<Out> out(n);
  for (auto _ : s) {
    benchmark::DoNotOptimize(out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = f(i);
    benchmark::ClobberMemory();
  }
  set_ops(s, n, ops);
}

// A dependent chain: acc = acc * x[i] over all inputs per iteration.
template <class Acc, class X>
void chain(benchmark::State& s, const std::vector<X>& x, Acc acc, Ops ops) {
  for (auto _ : s) {
    for (std::size_t i = 0; i < x.size(); ++i) acc = acc * x[i];
    benchmark::DoNotOptimize(acc);
  }
  set_ops(s, x.size(), ops);
}

inline std::size_t arg(const benchmark::State& s) { return static_cast<std::size_t>(s.range(0)); }

#define HAMILTON_BENCH_BOTH(f)  \
  BENCHMARK_TEMPLATE(f, float); \
  BENCHMARK_TEMPLATE(f, double)
#define HAMILTON_BENCH_SIZES(f)                          \
  BENCHMARK_TEMPLATE(f, float)->Arg(n_l1)->Arg(n_large); \
  BENCHMARK_TEMPLATE(f, double)->Arg(n_l1)->Arg(n_large)
#define HAMILTON_BENCH_MANY(f)                                                        \
  BENCHMARK_TEMPLATE(f, float)->DenseRange(1, 4)->RangeMultiplier(2)->Range(8, 4096); \
  BENCHMARK_TEMPLATE(f, double)->DenseRange(1, 4)->RangeMultiplier(2)->Range(8, 4096)

}  // namespace hamilton_bench

#endif  // HAMILTON_BENCH_COMMON_HPP
