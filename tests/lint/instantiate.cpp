// Every class template of hamilton explicitly instantiated for float and double (which
// instantiates every member function), and the free function templates called: the
// translation unit that clang-tidy and cppcheck read (scripts/lint), so that they see
// all of the library's code and not only what the examples happen to use. Built as an
// object library by CTest's build as well, so it also stays compilable.
#include <array>
#include <span>
#include <sstream>

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

template class hamilton::Vector2<float>;
template class hamilton::Vector2<double>;
template class hamilton::Matrix2<float>;
template class hamilton::Matrix2<double>;
template class hamilton::Vector3<float>;
template class hamilton::Vector3<double>;
template class hamilton::Matrix3<float>;
template class hamilton::Matrix3<double>;
template class hamilton::Quaternion<float>;
template class hamilton::Quaternion<double>;
template class hamilton::UnitQuaternion<float>;
template class hamilton::UnitQuaternion<double>;
template class hamilton::Rotation2D<float>;
template class hamilton::Rotation2D<double>;
template class hamilton::Matrix4<float>;
template class hamilton::Matrix4<double>;
template class hamilton::Transform<float>;
template class hamilton::Transform<double>;

namespace {

template <class T>
T use_free_functions() {
  using namespace hamilton;
  const auto a = from_rotation_vector<T>(Vector3<T>(T(0.1), T(0.2), T(0.3)));
  const auto b = from_euler<T>(Vector3<T>(T(1), T(2), T(3)), EulerAxes::ZYX, EulerFrame::intrinsic);
  const std::array<UnitQuaternion<T>, 3> keys{a, b, a * b};
  const std::array<T, 3> weights{T(1), T(2), T(3)};
  const auto avg = average(std::span<const UnitQuaternion<T>>(keys), std::span<const T>(weights));
  const auto s = squad_spline(std::span<const UnitQuaternion<T>>(keys), T(0.5));
  const auto sl = slerp(a, b, T(0.25)) * slerp_long(a, b, T(0.5)) * nlerp(a, b, T(0.75));
  const auto p = pow(sl, T(0.5)) * squad(a, b, avg, s, T(0.5)) * squad_control(a, b, s);
  const auto st = swing_twist(p, Vector3<T>(0, 0, 1));
  const Quaternion<T> e = exp(log(p.quaternion()));
  const Matrix3<T> m = orthonormalize(p.to_matrix(), Orthonormalization::newton_higham);
  const Rotation2D<T> r =
      interpolate(Rotation2D<T>::from_angle(T(1)), Rotation2D<T>::identity(), T(0.5));
  std::array<Vector3<T>, 8> points{};
  std::array<Vector3<T>, 8> out{};
  batch::rotate(p, std::span<const Vector3<T>>(points), std::span<Vector3<T>>(out));
  std::ostringstream os;
  os << p << m << r << e << Transform<T>(p, out[0]) << Matrix2<T>() << Transform<T>().to_matrix();
  return angular_distance(a, st.twist) + dot(a, b) + orthogonality_error(m) +
         (is_same_rotation(a, b) ? T(1) : T(0)) + T(os.str().size());
}

}  // namespace

float lint_use_float() { return use_free_functions<float>(); }
double lint_use_double() { return use_free_functions<double>(); }
