// The translation unit of the vendored-warnings test (tests/check_strict_warnings.cmake):
// instantiate.cpp's explicit instantiations and calls for float and double, the same for
// long double, and the opt-in headers (fmt.hpp, ceres.hpp) where their libraries are
// installed. Compiled with include/ as a user's own directory (-I, not -isystem) under
// the strictest warning flags, so that a warning in any template body shows.
#include "instantiate.cpp"

#if __has_include(<fmt/format.h>)
#include <fmt/format.h>

#include <hamilton/fmt.hpp>
#define HAMILTON_WARNINGS_FMT 1
#endif
#if __has_include(<ceres/manifold.h>) && __has_include(<glog/logging.h>)
#include <ceres/autodiff_manifold.h>

#include <hamilton/ceres.hpp>
#define HAMILTON_WARNINGS_CERES 1
#endif

template class hamilton::Vector2<long double>;
template class hamilton::Matrix<long double, 2, 2>;
template class hamilton::Vector3<long double>;
template class hamilton::Matrix<long double, 3, 3>;
template class hamilton::Quaternion<long double>;
template class hamilton::UnitQuaternion<long double>;
template class hamilton::Rotation2D<long double>;
template class hamilton::Matrix<long double, 4, 4>;
template class hamilton::Transform<long double>;
template class hamilton::Matrix<long double, 6, 6>;
template class hamilton::Matrix<long double, 3, 6>;
template struct hamilton::se3::Twist<long double>;
template class hamilton::UnitDualQuaternion<long double>;
template class hamilton::RotationSpline<long double>;
template struct hamilton::Alignment<long double>;

long double warnings_use_parity_long_double() { return use_scipy_parity<long double>(); }
long double warnings_use_lie_long_double() { return use_lie_groups<long double>(); }
long double warnings_use_long_double() { return use_free_functions<long double>(); }

#ifdef HAMILTON_WARNINGS_FMT
template <class T>
std::string warnings_format() {
  using namespace hamilton;
  const auto q = UnitQuaternion<T>::from_axis_angle(Vector3<T>(T(0), T(0), T(1)), T(0.5));
  return fmt::format("{} {:.3f} {} {}", q, q.to_matrix(), Vector2<T>(T(1), T(2)),
                     Transform<T>(q, Vector3<T>(T(1), T(2), T(3))));
}
std::string warnings_format_all() {
  return warnings_format<float>() + warnings_format<double>() + warnings_format<long double>();
}
#endif

#ifdef HAMILTON_WARNINGS_CERES
bool warnings_ceres() {
  const hamilton::UnitQuaternionManifold manifold;
  const double x[4] = {0, 0, 0, 1};
  const double delta[3] = {0.1, 0.2, 0.3};
  double y[4] = {};
  // UnitQuaternionPlusMinus on ceres::Jet, through Ceres' automatic differentiation.
  const ceres::AutoDiffManifold<hamilton::UnitQuaternionPlusMinus, 4, 3> autodiff;
  double jacobian[12] = {};
  return manifold.Plus(x, delta, y) && autodiff.PlusJacobian(x, jacobian);
}
#endif
