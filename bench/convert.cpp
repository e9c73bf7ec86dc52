// hamilton_bench: ToMatrix, FromMatrix and Normalize: the conversions (see bench/common.hpp for the
// conventions of every family).
#include "common.hpp"

namespace hamilton_bench {
namespace {

// ---- conversions and normalisation ----
template <class T>
void ToMatrix_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Matrix3<T>>(s, d.size(), [&](std::size_t i) { return d.q[i].to_matrix(); });
}
HAMILTON_BENCH_BOTH(ToMatrix_Hamilton);
template <class T>
void ToMatrix_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EMat<T>>(s, d.size(),
                      [&](std::size_t i) -> EMat<T> { return d.q[i].to_matrix().to_eigen(); });
}
HAMILTON_BENCH_BOTH(ToMatrix_HamiltonEigenTyped);
template <class T>
void ToMatrix_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<EMat<T>>(s, d.size(),
                      [&](std::size_t i) -> EMat<T> { return d.eq[i].toRotationMatrix(); });
}
HAMILTON_BENCH_BOTH(ToMatrix_Eigen);
template <class T>
void FromMatrix_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return UnitQuaternion<T>::from_matrix(d.m[i]); });
}
HAMILTON_BENCH_BOTH(FromMatrix_Hamilton);
template <class T>
void FromMatrix_HamiltonEigenTyped(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<UnitQuaternion<T>>(
      s, d.size(), [&](std::size_t i) { return UnitQuaternion<T>::from_matrix(d.em[i]); });
}
HAMILTON_BENCH_BOTH(FromMatrix_HamiltonEigenTyped);
template <class T>
void FromMatrix_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return Eigen::Quaternion<T>(d.em[i]); });
}
HAMILTON_BENCH_BOTH(FromMatrix_Eigen);
template <class T>
void Normalize_Hamilton(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Quaternion<T>>(s, d.size(), [&](std::size_t i) { return d.raw[i].normalized(); });
}
HAMILTON_BENCH_BOTH(Normalize_Hamilton);
template <class T>
void Normalize_Eigen(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<Eigen::Quaternion<T>>(s, d.size(),
                                   [&](std::size_t i) { return d.eraw[i].normalized(); });
}
HAMILTON_BENCH_BOTH(Normalize_Eigen);
#if HAMILTON_BENCH_GLM
template <class T>
void ToMatrix_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::mat<3, 3, T>>(s, d.size(),
                                [&](std::size_t i) { return glm::mat3_cast(d.gq[i]); });
}
HAMILTON_BENCH_BOTH(ToMatrix_Glm);
template <class T>
void FromMatrix_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(), [&](std::size_t i) { return glm::quat_cast(d.gm[i]); });
}
HAMILTON_BENCH_BOTH(FromMatrix_Glm);
template <class T>
void Normalize_Glm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<glm::qua<T>>(s, d.size(), [&](std::size_t i) { return glm::normalize(d.graw[i]); });
}
HAMILTON_BENCH_BOTH(Normalize_Glm);
#endif
#if HAMILTON_BENCH_QVM
template <class T>
void ToMatrix_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::mat<T, 3, 3>>(s, d.size(), [&](std::size_t i) {
    return boost::qvm::convert_to<boost::qvm::mat<T, 3, 3>>(d.vq[i]);
  });
}
HAMILTON_BENCH_BOTH(ToMatrix_Qvm);
template <class T>
void FromMatrix_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(s, d.size(), [&](std::size_t i) {
    return boost::qvm::convert_to<boost::qvm::quat<T>>(d.vm[i]);
  });
}
HAMILTON_BENCH_BOTH(FromMatrix_Qvm);
template <class T>
void Normalize_Qvm(benchmark::State& s) {
  const auto& d = data<T>(n_small);
  over_array<boost::qvm::quat<T>>(s, d.size(),
                                  [&](std::size_t i) { return boost::qvm::normalized(d.vraw[i]); });
}
HAMILTON_BENCH_BOTH(Normalize_Qvm);
#endif

}  // namespace
}  // namespace hamilton_bench
