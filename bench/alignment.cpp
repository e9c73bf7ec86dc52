// hamilton_bench: AlignVectors_* (alignment.hpp) and the rotation splines
// (rotation_spline.hpp, interpolation.hpp), see bench/common.hpp for the conventions of
// every family.
//
// AlignVectors_<Impl><T>/n: one call per iteration on n = 3, 10, 100, 1000 pairs with
// weights; items_per_second counts pairs. Data: b_i uniform in [-1, 1]^3, a_i = R b_i plus
// noise of 0.01 per component for one random R, weights uniform in [0.5, 1.5], the same
// (seeded) for both. Hamilton is align_vectors (Davenport's q-method: B, then the 4x4
// eigenvector by Jacobi; it also returns rssd, from a second pass over the pairs, and the
// sensitivity matrix). The peer EigenSVD is the Kabsch solution on Eigen: B = sum w a b^T
// in an Eigen::Matrix3, Eigen::JacobiSVD with ComputeFullU | ComputeFullV,
// R = U diag(1, 1, det(U V^T)) V^T, and an Eigen::Quaternion from R (no rssd);
// EigenSVDRssd adds the residual pass for rssd, so that it returns what align_vectors does
// but the sensitivity.
//
// RotationSplineEval_Hamilton and RotationSplineRate_Hamilton: RotationSpline through 50
// random knots at non-uniform times (steps uniform in [0.5, 1.5]; each knot the previous
// one turned by a random rotation vector of length up to 1), operator() and angular_rate
// at N = 1024 random times over the whole span, per evaluation. SquadSplineEval_Hamilton:
// squad_spline over the same 50 rotations as keys at u = 0 .. 49, at 1024 random u; its
// sign chain is walked from key 0, so a call costs O(floor(u)), 24.5 steps on average here.
// The splines are built once, outside the timing.
#include <span>

#include <Eigen/SVD>

#include <hamilton/alignment.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/rotation_spline.hpp>
#include <hamilton/so3.hpp>

#include "common.hpp"

namespace hamilton_bench {
namespace {

template <class T>
struct AlignData {
  std::vector<Vector3<T>> a, b;
  std::vector<T> w;
  std::vector<EVec<T>> ea, eb;
  explicit AlignData(std::size_t n) {
    std::mt19937_64 g(20261223 + n);
    std::uniform_real_distribution<T> u(T(-1), T(1)), weight(T(0.5), T(1.5));
    const UnitQuaternion<T> r = UnitQuaternion<T>::random(g);
    for (std::size_t i = 0; i < n; ++i) {
      b.push_back(Vector3<T>{u(g), u(g), u(g)});
      a.push_back(r.rotate(b.back()) + Vector3<T>{u(g), u(g), u(g)} * T(0.01));
      w.push_back(weight(g));
      ea.push_back(a.back().to_eigen());
      eb.push_back(b.back().to_eigen());
    }
  }
};
template <class T>
const AlignData<T>& align_data(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<AlignData<T>>> cache;
  auto& d = cache[n];
  if (!d) d = std::make_unique<AlignData<T>>(n);
  return *d;
}

// The Kabsch rotation taking b to a on Eigen types, by the SVD of B = sum w a b^T.
template <class T>
Eigen::Quaternion<T> eigen_kabsch(const std::vector<EVec<T>>& a, const std::vector<EVec<T>>& b,
                                  const std::vector<T>& w) {
  EMat<T> m = EMat<T>::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) m.noalias() += w[i] * a[i] * b[i].transpose();
  const Eigen::JacobiSVD<EMat<T>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const EMat<T> u = svd.matrixU(), v = svd.matrixV();
  EVec<T> d(T(1), T(1), (u * v.transpose()).determinant() < T(0) ? T(-1) : T(1));
  const EMat<T> r = u * d.asDiagonal() * v.transpose();
  return Eigen::Quaternion<T>(r);
}

template <class T>
void AlignVectors_Hamilton(benchmark::State& s) {
  const auto& d = align_data<T>(arg(s));
  for (auto _ : s) {
    auto r = hamilton::align_vectors<T>(d.a, d.b, d.w);
    benchmark::DoNotOptimize(r);
  }
  s.SetItemsProcessed(i64(static_cast<std::size_t>(s.iterations()) * d.a.size()));
}
BENCHMARK_TEMPLATE(AlignVectors_Hamilton, float)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK_TEMPLATE(AlignVectors_Hamilton, double)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);
template <class T>
void AlignVectors_EigenSVD(benchmark::State& s) {
  const auto& d = align_data<T>(arg(s));
  for (auto _ : s) {
    auto q = eigen_kabsch(d.ea, d.eb, d.w);
    benchmark::DoNotOptimize(q);
  }
  s.SetItemsProcessed(i64(static_cast<std::size_t>(s.iterations()) * d.a.size()));
}
BENCHMARK_TEMPLATE(AlignVectors_EigenSVD, float)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK_TEMPLATE(AlignVectors_EigenSVD, double)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);
// The same Kabsch solution followed by the residual pass that gives rssd (sqrt of
// sum w |a - R b|^2, as align_vectors computes it), so that the outputs compare like for
// like but for the sensitivity matrix.
template <class T>
void AlignVectors_EigenSVDRssd(benchmark::State& s) {
  const auto& d = align_data<T>(arg(s));
  for (auto _ : s) {
    const Eigen::Quaternion<T> q = eigen_kabsch(d.ea, d.eb, d.w);
    const EMat<T> r = q.toRotationMatrix();
    T r2 = T(0);
    for (std::size_t i = 0; i < d.ea.size(); ++i)
      r2 += d.w[i] * (d.ea[i] - r * d.eb[i]).squaredNorm();
    const T rssd = std::sqrt(r2);
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(rssd);
  }
  s.SetItemsProcessed(i64(static_cast<std::size_t>(s.iterations()) * d.a.size()));
}
BENCHMARK_TEMPLATE(AlignVectors_EigenSVDRssd, float)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK_TEMPLATE(AlignVectors_EigenSVDRssd, double)->Arg(3)->Arg(10)->Arg(100)->Arg(1000);

constexpr std::size_t spline_knots = 50;

template <class T>
struct SplineData {
  std::vector<T> times, at, u;  // knot times; evaluation times; squad parameters
  std::vector<UnitQuaternion<T>> keys;
  hamilton::RotationSpline<T> spline;
  SplineData() {
    std::mt19937_64 g(20261224);
    std::uniform_real_distribution<T> step(T(0.5), T(1.5)), c(T(-1), T(1)), u01(T(0), T(1));
    T t = T(0);
    UnitQuaternion<T> q = UnitQuaternion<T>::random(g);
    for (std::size_t i = 0; i < spline_knots; ++i) {
      times.push_back(t);
      keys.push_back(q);
      t += step(g);
      Vector3<T> v{c(g), c(g), c(g)};
      if (v.norm() > T(1)) v = v.normalized();
      q = q * hamilton::so3::exp(v);
    }
    spline = hamilton::RotationSpline<T>(times, keys);
    const T span = times.back() - times.front();
    for (std::size_t i = 0; i < n_small; ++i) {
      const T x = u01(g);
      at.push_back(times.front() + x * span);
      u.push_back(x * static_cast<T>(spline_knots - 1));
    }
  }
};
template <class T>
const SplineData<T>& spline_data() {
  static const SplineData<T> d;
  return d;
}

template <class T>
void RotationSplineEval_Hamilton(benchmark::State& s) {
  const auto& d = spline_data<T>();
  over_array<UnitQuaternion<T>>(s, d.at.size(), [&](std::size_t i) { return d.spline(d.at[i]); });
}
HAMILTON_BENCH_BOTH(RotationSplineEval_Hamilton);
template <class T>
void RotationSplineRate_Hamilton(benchmark::State& s) {
  const auto& d = spline_data<T>();
  over_array<Vector3<T>>(s, d.at.size(),
                         [&](std::size_t i) { return d.spline.angular_rate(d.at[i]); });
}
HAMILTON_BENCH_BOTH(RotationSplineRate_Hamilton);
template <class T>
void SquadSplineEval_Hamilton(benchmark::State& s) {
  const auto& d = spline_data<T>();
  const std::span<const UnitQuaternion<T>> keys(d.keys);
  over_array<UnitQuaternion<T>>(
      s, d.u.size(), [&](std::size_t i) { return hamilton::squad_spline(keys, d.u[i]); });
}
HAMILTON_BENCH_BOTH(SquadSplineEval_Hamilton);

}  // namespace
}  // namespace hamilton_bench
