// Every class template of hamilton explicitly instantiated for float and double (which
// instantiates every member function), and the free function templates called: the
// translation unit that clang-tidy and cppcheck read (scripts/lint), so that they see
// all of the library's code and not only what the examples happen to use. Built as an
// object library by CTest's build as well, so it also stays compilable.
#include <array>
#include <random>
#include <span>
#include <sstream>

#include <hamilton/hamilton.hpp>
#include <hamilton/io.hpp>

template class hamilton::Vector2<float>;
template class hamilton::Vector2<double>;
template class hamilton::Matrix<float, 2, 2>;
template class hamilton::Matrix<double, 2, 2>;
template class hamilton::Vector3<float>;
template class hamilton::Vector3<double>;
template class hamilton::Matrix<float, 3, 3>;
template class hamilton::Matrix<double, 3, 3>;
template class hamilton::Quaternion<float>;
template class hamilton::Quaternion<double>;
template class hamilton::UnitQuaternion<float>;
template class hamilton::UnitQuaternion<double>;
template class hamilton::Rotation2D<float>;
template class hamilton::Rotation2D<double>;
template class hamilton::Matrix<float, 4, 4>;
template class hamilton::Matrix<double, 4, 4>;
template class hamilton::Transform<float>;
template class hamilton::Transform<double>;
template class hamilton::Matrix<float, 6, 6>;
template class hamilton::Matrix<double, 6, 6>;
template class hamilton::Matrix<float, 3, 6>;
template class hamilton::Matrix<double, 3, 6>;
template struct hamilton::se3::Twist<float>;
template struct hamilton::se3::Twist<double>;
template class hamilton::UnitDualQuaternion<float>;
template class hamilton::UnitDualQuaternion<double>;
template class hamilton::RotationSpline<float>;
template class hamilton::RotationSpline<double>;
template struct hamilton::Alignment<float>;
template struct hamilton::Alignment<double>;
template struct hamilton::Checked<hamilton::UnitQuaternion<float>>;
template struct hamilton::Checked<hamilton::UnitQuaternion<double>>;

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

template <class T>
T use_lie_groups() {
  using namespace hamilton;
  const Vector3<T> tau(T(0.1), T(-0.2), T(0.3));
  const UnitQuaternion<T> a = so3::exp(tau), b = so3::plus(a, tau);
  const Matrix3<T> j =
      so3::right_jacobian(tau) * so3::left_jacobian(tau) * so3::right_jacobian_inverse(tau) *
      so3::left_jacobian_inverse(tau) * so3::adjoint(a) * so3::plus_jacobians(a, tau).x *
      so3::minus_jacobians(a, b).b * so3::compose_jacobians(a, b).a * so3::inverse_jacobian(a) *
      so3::act_jacobians(a, tau).x * so3::hat(so3::vee(so3::hat(tau)));
  const se3::Twist<T> xi{tau, tau};
  const Transform<T> x = se3::exp(xi), y = se3::plus(x, xi);
  const se3::Matrix6<T> m =
      se3::right_jacobian(xi) * se3::left_jacobian(xi) * se3::right_jacobian_inverse(xi) *
      se3::left_jacobian_inverse(xi) * se3::adjoint(x) * se3::plus_jacobians(x, xi).x *
      se3::minus_jacobians(x, y).a * se3::compose_jacobians(x, y).a * se3::inverse_jacobian(x);
  const se3::Twist<T> l =
      se3::log(interpolate(x, y, T(0.5))) + se3::minus(interpolate_decoupled(x, y, T(0.5)), y);
  const UnitQuaternion<T> k = integrate_body(a, tau, T(0.1)) * integrate_world(a, tau, T(0.1)) *
                              integrate_body(a, tau, tau * T(2), T(0.1));
  const Vector3<T> w = angular_velocity_body(a, derivative_body(a, tau)) +
                       angular_velocity_world(a, derivative_world(a, tau)) +
                       angular_velocity_body(a, k, T(0.1)) + se3::act_jacobians(x, tau).p * tau;
  const UnitDualQuaternion<T> d = UnitDualQuaternion<T>::from_transform(x);
  const std::array<UnitDualQuaternion<T>, 2> ds{d, interpolate(d, d.inverse(), T(0.5))};
  const std::array<T, 2> ws{T(1), T(2)};
  const UnitDualQuaternion<T> bl =
      blend(std::span<const UnitDualQuaternion<T>>(ds), std::span<const T>(ws));
  return j(0, 0) + m(0, 0) + l[0] + w[0] + act(bl, tau)[0] +
         UnitDualQuaternion<T>::from_matrix(d.to_matrix()).translation()[1];
}

// The functions of issue 15: alignment, MRP, Gibbs, Davenport angles, sign continuity,
// the squad spline's rate and RotationSpline.
template <class T>
T use_scipy_parity() {
  using namespace hamilton;
  const Vector3<T> x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)}, z{T(0), T(0), T(1)};
  const std::array<Vector3<T>, 3> as{x, y, z}, bs{y, z, x};
  const std::array<T, 3> ws{T(1), T(2), T(3)};
  const Alignment<T> al = align_vectors(std::span<const Vector3<T>>(as),
                                        std::span<const Vector3<T>>(bs), std::span<const T>(ws));
  const UnitQuaternion<T> t = from_two_vector_pairs(x, y, y, z) * look_at(x, y) * al.rotation;
  const UnitQuaternion<T> r = from_mrp(mrp_shadow(to_mrp(t))) * from_gibbs(to_gibbs(t));
  const Vector3<T> d = to_davenport(r, as, EulerFrame::intrinsic);
  std::array<UnitQuaternion<T>, 3> qs{t, r, from_davenport(d, as, EulerFrame::extrinsic)};
  const std::size_t flips = make_continuous(std::span<UnitQuaternion<T>>(qs));
  const Vector3<T> w = squad_spline_angular_rate(std::span<const UnitQuaternion<T>>(qs), T(0.5));
  const std::array<T, 3> times{T(0), T(1), T(2.5)};
  const RotationSpline<T> s{std::span<const T>(times), std::span<const UnitQuaternion<T>>(qs)};
  return al.rssd + al.sensitivity(0, 0) + w[0] + s(T(1.5)).w() + s.angular_rate(T(2))[0] +
         s.angular_acceleration(T(0.5))[1] + static_cast<T>(flips);
}

// The point type a group acts on.
template <class E>
struct PointOf {
  using type = hamilton::Vector3<typename E::Scalar>;
};
template <class T>
struct PointOf<hamilton::Rotation2D<T>> {
  using type = hamilton::Vector2<T>;
};
template <class T>
struct PointOf<hamilton::Transform2D<T>> {
  using type = hamilton::Vector2<T>;
};

// Every function of the shape every Lie group has (docs/adding-a-group.md), for each group.
#define HAMILTON_LINT_GROUP(NS)                                                                  \
  template <class T>                                                                             \
  T use_##NS() {                                                                                 \
    using namespace hamilton;                                                                    \
    std::mt19937 g(1);                                                                           \
    const NS::Element<T> x = NS::random<T>(g), y = NS::random<T>(g);                             \
    const NS::Tangent<T> tau = NS::minus(y, x);                                                  \
    const NS::Jacobian<T> j = NS::right_jacobian(tau) * NS::left_jacobian(tau) *                 \
                              NS::right_jacobian_inverse(tau) * NS::left_jacobian_inverse(tau) * \
                              NS::adjoint(x) * NS::plus_jacobians(x, tau).x *                    \
                              NS::minus_jacobians(x, y).b * NS::lplus_jacobians(x, tau).tau *    \
                              NS::lminus_jacobians(x, y).a * NS::between_jacobians(x, y).a *     \
                              NS::compose_jacobians(x, y).a * NS::inverse_jacobian(x);           \
    const NS::Tangent<T> t = NS::vee(NS::hat(tau)) + NS::lminus(NS::lplus(x, tau), x) +          \
                             NS::log(NS::between(x, NS::plus(x, tau)));                          \
    const std::array<NS::Element<T>, 2> xs{x, y};                                                \
    const NS::Element<T> m = NS::average(std::span<const NS::Element<T>>(xs));                   \
    using Point = typename PointOf<NS::Element<T>>::type;                                        \
    const auto aj = NS::act_jacobians(x, Point{});                                               \
    const std::array<NS::Element<T>, 4> cps{x, y, m, x};                                         \
    const LieSpline<NS::Group, T> spline(std::span<const NS::Element<T>>(cps), T(0), T(1));      \
    const auto st = spline.evaluate(T(0.5));                                                     \
    return j(0, 0) + t.squared_norm() + NS::Group::log(m).squared_norm() + aj.p(0, 0) +          \
           st.velocity.squared_norm() + spline.acceleration(T(0.25)).squared_norm() +            \
           (interpolate(x, y, T(0.5)) * Point{})[0] + NS::Group::exp(t).to_matrix()(0, 0);       \
  }
HAMILTON_LINT_GROUP(so2)
HAMILTON_LINT_GROUP(so3)
HAMILTON_LINT_GROUP(se2)
HAMILTON_LINT_GROUP(se3)
HAMILTON_LINT_GROUP(sim3)
HAMILTON_LINT_GROUP(se23)
#undef HAMILTON_LINT_GROUP
}  // namespace

float lint_use_parity_float() { return use_scipy_parity<float>(); }
double lint_use_parity_double() { return use_scipy_parity<double>(); }
float lint_use_lie_float() { return use_lie_groups<float>(); }
double lint_use_lie_double() { return use_lie_groups<double>(); }
float lint_use_float() { return use_free_functions<float>(); }
double lint_use_double() { return use_free_functions<double>(); }
double lint_use_groups_double() {
  return use_so2<double>() + use_so3<double>() + use_se2<double>() + use_se3<double>() +
         use_sim3<double>() + use_se23<double>();
}
float lint_use_groups_float() {
  return use_so2<float>() + use_so3<float>() + use_se2<float>() + use_se3<float>() +
         use_sim3<float>() + use_se23<float>();
}
