// hamilton_bench: Exp_*, Log_* and Jacobian_Right*_* of every Lie group (so2, se2, so3, se3,
// sim3, se23) against the same closed forms written on Eigen types (bench/eigen_lie.hpp:
// the formulas, their fallbacks, and the Sim(3) peer, which is a series). Names are
// <Operation>_<Group>_<Implementation>, e.g. Exp_SE2_Hamilton and Exp_SE2_Eigen; the SO(3)
// Jacobians and the SE(3) left Jacobian are in bench/lie.cpp.
//
// Inputs, N = 1024 per group, seeded: rotation vectors with a normal direction and the angle
// uniform in [0, pi) (SO(2), SE(2): uniform in [-pi, pi)), linear parts (translation,
// velocity) uniform in [-1, 1]^3, log-scales uniform in [-1, 1]. Log takes hamilton's Exp of
// those tangents, converted to the peer's Eigen form; every form sees the same numbers.
#include <random>
#include <type_traits>

#include <hamilton/se2.hpp>
#include <hamilton/se23.hpp>
#include <hamilton/se3.hpp>
#include <hamilton/sim3.hpp>
#include <hamilton/so2.hpp>

#include "common.hpp"
#include "eigen_lie.hpp"

namespace hamilton_bench {
namespace {

namespace el = eigen_lie;

template <class T>
struct GroupData {
  std::vector<T> a;  // planar angles
  std::vector<hamilton::se2::Tangent<T>> se2;
  std::vector<hamilton::se3::Twist<T>> se3;
  std::vector<hamilton::sim3::Tangent<T>> sim3;
  std::vector<hamilton::se23::Tangent<T>> se23;
  std::vector<Vector3<T>> so3;
  std::vector<hamilton::Rotation2D<T>> x_so2;
  std::vector<hamilton::Transform2D<T>> x_se2;
  std::vector<UnitQuaternion<T>> x_so3;
  std::vector<hamilton::Transform<T>> x_se3;
  std::vector<hamilton::Similarity<T>> x_sim3;
  std::vector<hamilton::ExtendedPose<T>> x_se23;
  // The same on Eigen types.
  std::vector<el::V3<T>> e_so3, e_se2;
  std::vector<el::Vec<T, 6>> e_se3;
  std::vector<el::Vec<T, 7>> e_sim3;
  std::vector<el::Vec<T, 9>> e_se23;
  std::vector<el::V2<T>> ex_so2;
  std::vector<el::SE2<T>> ex_se2;
  std::vector<Eigen::Quaternion<T>> ex_so3;
  std::vector<el::SE3<T>> ex_se3;
  std::vector<el::Sim3<T>> ex_sim3;
  std::vector<el::SE23<T>> ex_se23;

  explicit GroupData(std::size_t size) {
    std::mt19937_64 g(20261223);
    std::uniform_real_distribution<T> u(T(-1), T(1)), angle(T(0), T(3.14159265358979)),
        planar(T(-3.14159265358979), T(3.14159265358979));
    std::normal_distribution<T> n(T(0), T(1));
    const auto vec = [&] { return Vector3<T>{u(g), u(g), u(g)}; };
    for (std::size_t i = 0; i < size; ++i) {
      const Vector3<T> w = Vector3<T>{n(g), n(g), n(g)}.normalized() * angle(g);
      const Vector3<T> r = vec(), v = vec();
      const T p = planar(g), sigma = u(g);
      a.push_back(p);
      so3.push_back(w);
      se2.push_back({hamilton::Vector2<T>{r[0], r[1]}, p});
      se3.push_back({r, w});
      sim3.push_back({r, w, sigma});
      se23.push_back({r, w, v});
      x_so2.push_back(hamilton::so2::exp(p));
      x_se2.push_back(hamilton::se2::exp(se2.back()));
      x_so3.push_back(hamilton::so3::exp(w));
      x_se3.push_back(hamilton::se3::exp(se3.back()));
      x_sim3.push_back(hamilton::sim3::exp(sim3.back()));
      x_se23.push_back(hamilton::se23::exp(se23.back()));
      e_so3.push_back(w.to_eigen());
      e_se2.push_back(se2.back().to_eigen());
      e_se3.push_back(se3.back().to_eigen());
      e_sim3.push_back(sim3.back().to_eigen());
      e_se23.push_back(se23.back().to_eigen());
      ex_so2.push_back({x_so2.back().real(), x_so2.back().imag()});
      const auto& t2 = x_se2.back();
      ex_se2.push_back({{t2.rotation().real(), t2.rotation().imag()},
                        {t2.translation()[0], t2.translation()[1]}});
      ex_so3.push_back(x_so3.back().to_eigen());
      ex_se3.push_back({x_se3.back().rotation().to_eigen(), x_se3.back().translation().to_eigen()});
      ex_sim3.push_back({x_sim3.back().rotation().to_eigen(),
                         x_sim3.back().translation().to_eigen(), x_sim3.back().scale()});
      ex_se23.push_back({x_se23.back().rotation().to_eigen(), x_se23.back().velocity().to_eigen(),
                         x_se23.back().position().to_eigen()});
    }
  }
};
template <class T>
const GroupData<T>& group_data() {
  static const GroupData<T> d(n_small);
  return d;
}

// out[i] = f(input[i]) over the N inputs, the result type deduced.
template <class In, class F>
void each(benchmark::State& s, const std::vector<In>& in, F f) {
  using Out = std::decay_t<std::invoke_result_t<F, const In&>>;
  over_array<Out>(s, in.size(), [&](std::size_t i) { return f(in[i]); });
}

// One benchmark function per (operation, group, implementation): `field` is the input vector
// of GroupData, `call` the expression applied to each input x.
#define HAMILTON_LIE_ROW(name, field, call)                             \
  template <class T>                                                    \
  void name(benchmark::State& s) {                                      \
    each(s, group_data<T>().field, [](const auto& x) { return call; }); \
  }                                                                     \
  HAMILTON_BENCH_BOTH(name)

// SO(2): Exp and Log (its Jacobians are the constant [1]).
HAMILTON_LIE_ROW(Exp_SO2_Hamilton, a, hamilton::so2::exp(x));
HAMILTON_LIE_ROW(Exp_SO2_Eigen, a, el::so2_exp(x));
HAMILTON_LIE_ROW(Log_SO2_Hamilton, x_so2, hamilton::so2::log(x));
HAMILTON_LIE_ROW(Log_SO2_Eigen, ex_so2, el::so2_log(x));

// SE(2)
HAMILTON_LIE_ROW(Exp_SE2_Hamilton, se2, hamilton::se2::exp(x));
HAMILTON_LIE_ROW(Exp_SE2_Eigen, e_se2, el::se2_exp(x));
HAMILTON_LIE_ROW(Log_SE2_Hamilton, x_se2, hamilton::se2::log(x));
HAMILTON_LIE_ROW(Log_SE2_Eigen, ex_se2, el::se2_log(x));
HAMILTON_LIE_ROW(Jacobian_RightSE2_Hamilton, se2, hamilton::se2::right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightSE2_Eigen, e_se2, el::se2_right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE2_Hamilton, se2, hamilton::se2::right_jacobian_inverse(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE2_Eigen, e_se2, el::se2_right_jacobian_inverse(x));

// SO(3): Exp and Log (the Jacobians: bench/lie.cpp)
HAMILTON_LIE_ROW(Exp_SO3_Hamilton, so3, hamilton::so3::exp(x));
HAMILTON_LIE_ROW(Exp_SO3_Eigen, e_so3, el::so3_exp(x));
HAMILTON_LIE_ROW(Log_SO3_Hamilton, x_so3, hamilton::so3::log(x));
HAMILTON_LIE_ROW(Log_SO3_Eigen, ex_so3, el::so3_log(x));

// SE(3)
HAMILTON_LIE_ROW(Exp_SE3_Hamilton, se3, hamilton::se3::exp(x));
HAMILTON_LIE_ROW(Exp_SE3_Eigen, e_se3, el::se3_exp(x));
HAMILTON_LIE_ROW(Log_SE3_Hamilton, x_se3, hamilton::se3::log(x));
HAMILTON_LIE_ROW(Log_SE3_Eigen, ex_se3, el::se3_log(x));
HAMILTON_LIE_ROW(Jacobian_RightSE3_Hamilton, se3, hamilton::se3::right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightSE3_Eigen, e_se3, el::se3_right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE3_Hamilton, se3, hamilton::se3::right_jacobian_inverse(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE3_Eigen, e_se3, el::se3_right_jacobian_inverse(x));

// Sim(3)
HAMILTON_LIE_ROW(Exp_Sim3_Hamilton, sim3, hamilton::sim3::exp(x));
HAMILTON_LIE_ROW(Exp_Sim3_Eigen, e_sim3, el::sim3_exp(x));
HAMILTON_LIE_ROW(Log_Sim3_Hamilton, x_sim3, hamilton::sim3::log(x));
HAMILTON_LIE_ROW(Log_Sim3_Eigen, ex_sim3, el::sim3_log(x));
HAMILTON_LIE_ROW(Jacobian_RightSim3_Hamilton, sim3, hamilton::sim3::right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightSim3_Eigen, e_sim3, el::sim3_right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSim3_Hamilton, sim3,
                 hamilton::sim3::right_jacobian_inverse(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSim3_Eigen, e_sim3, el::sim3_right_jacobian_inverse(x));

// SE_2(3)
HAMILTON_LIE_ROW(Exp_SE23_Hamilton, se23, hamilton::se23::exp(x));
HAMILTON_LIE_ROW(Exp_SE23_Eigen, e_se23, el::se23_exp(x));
HAMILTON_LIE_ROW(Log_SE23_Hamilton, x_se23, hamilton::se23::log(x));
HAMILTON_LIE_ROW(Log_SE23_Eigen, ex_se23, el::se23_log(x));
HAMILTON_LIE_ROW(Jacobian_RightSE23_Hamilton, se23, hamilton::se23::right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightSE23_Eigen, e_se23, el::se23_right_jacobian(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE23_Hamilton, se23,
                 hamilton::se23::right_jacobian_inverse(x));
HAMILTON_LIE_ROW(Jacobian_RightInverseSE23_Eigen, e_se23, el::se23_right_jacobian_inverse(x));

}  // namespace
}  // namespace hamilton_bench
