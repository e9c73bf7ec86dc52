// One vocabulary across the groups and value types (issue 23): every group G (rotations of
// 3-space and of the plane, rigid motions of both as transforms, and as dual quaternions,
// similarities, extended poses) composes
// with a * b, acts on a point with g * p and act(g, p), inverts with inverse(), has the
// geodesic interpolate(a, b, t) with a non-deduced t, an identity, to_matrix(), to_eigen()
// and G::from_eigen, cast<U>() and explicit converting constructors between scalars. Every
// value type has to_eigen, from_eigen and cast. The concepts below are checked for every
// group and scalar with static_assert, so a new group that lacks a verb does not compile;
// the run-time cases check that the verbs mean the same thing on every group.
#include <concepts>
#include <type_traits>

#include <Eigen/Geometry>
#include <hamilton/hamilton.hpp>

#include "support.hpp"

namespace {

using namespace hamilton;

template <class G, class P>
concept GroupVocabulary = requires(const G a, const G b, const P p, typename G::Scalar t) {
  { a* b } -> std::same_as<G>;
  { a* p } -> std::same_as<P>;
  { act(a, p) } -> std::same_as<P>;
  { a.inverse() } -> std::same_as<G>;
  { interpolate(a, b, t) } -> std::same_as<G>;
  { interpolate(a, b, 0.5) } -> std::same_as<G>;  // a double for any scalar
  { interpolate(a, b, 1) } -> std::same_as<G>;    // an int
  { G::identity() } -> std::same_as<G>;
  a.to_matrix();
  { G::from_eigen(a.to_eigen()) } -> std::same_as<G>;
  { a == b } -> std::same_as<bool>;
};

template <template <class> class V, class T>
concept ValueVocabulary = requires(const V<T> a) {
  { V<T>::from_eigen(a.to_eigen()) } -> std::same_as<V<T>>;
  { a.template cast<float>() } -> std::same_as<V<float>>;
  { a.template cast<double>() } -> std::same_as<V<double>>;
  { a.template cast<long double>() } -> std::same_as<V<long double>>;
  { a.template cast<T>() } -> std::same_as<V<T>>;
  V<float>(a);  // explicit converting constructors (a copy for T = float)
  V<double>(a);
  V<long double>(a);
};

template <class T>
using Twist = se3::Twist<T>;
template <class T>
using So2Tangent = so2::Tangent<T>;
template <class T>
using Se2Tangent = se2::Tangent<T>;
template <class T>
using Sim3Tangent = sim3::Tangent<T>;
template <class T>
using Se23Tangent = se23::Tangent<T>;

template <class T>
constexpr bool every_group_has_the_vocabulary() {
  static_assert(GroupVocabulary<UnitQuaternion<T>, Vector3<T>>);
  static_assert(GroupVocabulary<Rotation2D<T>, Vector2<T>>);
  static_assert(GroupVocabulary<Transform<T>, Vector3<T>>);
  static_assert(GroupVocabulary<UnitDualQuaternion<T>, Vector3<T>>);
  static_assert(GroupVocabulary<Transform2D<T>, Vector2<T>>);
  static_assert(GroupVocabulary<Similarity<T>, Vector3<T>>);
  static_assert(GroupVocabulary<ExtendedPose<T>, Vector3<T>>);
  static_assert(ValueVocabulary<UnitQuaternion, T>);
  static_assert(ValueVocabulary<Rotation2D, T>);
  static_assert(ValueVocabulary<Transform, T>);
  static_assert(ValueVocabulary<UnitDualQuaternion, T>);
  static_assert(ValueVocabulary<Quaternion, T>);
  static_assert(ValueVocabulary<Vector2, T>);
  static_assert(ValueVocabulary<Vector3, T>);
  static_assert(ValueVocabulary<Matrix2, T>);
  static_assert(ValueVocabulary<Matrix3, T>);
  static_assert(ValueVocabulary<Matrix4, T>);
  static_assert(ValueVocabulary<Matrix6, T>);
  static_assert(ValueVocabulary<Matrix3x6, T>);
  static_assert(ValueVocabulary<Twist, T>);
  static_assert(ValueVocabulary<Transform2D, T>);
  static_assert(ValueVocabulary<Similarity, T>);
  static_assert(ValueVocabulary<ExtendedPose, T>);
  static_assert(ValueVocabulary<So2Tangent, T>);
  static_assert(ValueVocabulary<Se2Tangent, T>);
  static_assert(ValueVocabulary<Sim3Tangent, T>);
  static_assert(ValueVocabulary<Se23Tangent, T>);
  return true;
}
static_assert(std::is_same_v<se3::Matrix6<double>, Matrix<double, 6, 6>>);  // one matrix family
static_assert(every_group_has_the_vocabulary<float>());
static_assert(every_group_has_the_vocabulary<double>());
static_assert(every_group_has_the_vocabulary<long double>());

// Distances that do not depend on the group's representation: the largest difference of
// the actions on a few points.
template <class G, class P>
double action_distance(const G& a, const G& b, const P* points, int n) {
  double d = 0;
  for (int i = 0; i < n; ++i) {
    const P pa = a * points[i], pb = b * points[i];
    for (std::size_t k = 0; k < sizeof(P) / sizeof(typename G::Scalar); ++k) {
      d = std::max(d, static_cast<double>(std::fabs(pa[k] - pb[k])));
    }
  }
  return d;
}

template <class G, class P>
void check_group(const G& a, const G& b, const P* points, int n, double tol) {
  using T = typename G::Scalar;
  for (int i = 0; i < n; ++i) {
    // act is the named form of the product: the same call, bit for bit where arithmetic is
    // IEEE (under -ffast-math the two call sites may be compiled differently)
    if (test::ieee) CHECK(act(a, points[i]) == a * points[i]);
    // (a * b) p == a (b p): composition applies b first, for every group
    const P abp = (a * b) * points[i], a_bp = a * (b * points[i]);
    for (std::size_t k = 0; k < sizeof(P) / sizeof(T); ++k) {
      CHECK(std::fabs(static_cast<double>(abp[k] - a_bp[k])) <= tol);
    }
  }
  CHECK(action_distance(a * a.inverse(), G::identity(), points, n) <= tol);
  CHECK(interpolate(a, b, 0) == a);
  CHECK(action_distance(interpolate(a, b, 1), b, points, n) <= tol);
  // the midpoint twice is the whole way: interpolate(a, m, 1) with m the midpoint of a, b
  // is m, and interpolate(a, b, 0.5) halves the motion a^-1 b
  const G m = interpolate(a, b, 0.5);
  CHECK(action_distance(m * (a.inverse() * m), b, points, n) <= 8 * tol);
  CHECK(action_distance(G::from_eigen(a.to_eigen()), a, points, n) <= tol);
  CHECK(action_distance(G(a.template cast<long double>()), a, points, n) <= tol);
}

}  // namespace

TEMPLATE_TEST_CASE("the verbs mean the same thing on every group", "[vocabulary]", float, double) {
  using T = TestType;
  const double tol = 16 * static_cast<double>(test::eps<T>);
  const Vector3<T> p3[] = {{1, 0, 0}, {0, 1, 0}, {T(0.3), T(-0.5), T(0.7)}};
  const Vector2<T> p2[] = {{1, 0}, {0, 1}, {T(0.3), T(-0.5)}};
  const auto qa = UnitQuaternion<T>::from_axis_angle(Vector3<T>{1, 2, 3}, T(0.7));
  const auto qb = UnitQuaternion<T>::from_axis_angle(Vector3<T>{-1, 0, 2}, T(2.1));
  check_group(qa, qb, p3, 3, tol);
  check_group(Rotation2D<T>::from_angle(T(0.4)), Rotation2D<T>::from_angle(T(-2.5)), p2, 3, tol);
  const Transform<T> xa{qa, Vector3<T>{T(0.1), T(0.2), T(-0.3)}};
  const Transform<T> xb{qb, Vector3<T>{T(-0.4), T(0.5), T(0.25)}};
  check_group(xa, xb, p3, 3, tol);
  check_group(UnitDualQuaternion<T>::from_transform(xa), UnitDualQuaternion<T>::from_transform(xb),
              p3, 3, tol);
  check_group(Transform2D<T>{Rotation2D<T>::from_angle(T(0.4)), Vector2<T>{T(1), T(-2)}},
              Transform2D<T>{Rotation2D<T>::from_angle(T(-2.5)), Vector2<T>{T(0.5), T(0.25)}}, p2,
              3, tol);
  check_group(Similarity<T>{qa, Vector3<T>{T(0.1), T(0.2), T(-0.3)}, T(1.5)},
              Similarity<T>{qb, Vector3<T>{T(-0.4), T(0.5), T(0.25)}, T(0.75)}, p3, 3, tol);
  check_group(
      ExtendedPose<T>{qa, Vector3<T>{T(1), T(0), T(2)}, Vector3<T>{T(0.1), T(0.2), T(-0.3)}},
      ExtendedPose<T>{qb, Vector3<T>{T(0), T(-1), T(0.5)}, Vector3<T>{T(-0.4), T(0.5), T(0.25)}},
      p3, 3, tol);
}

TEST_CASE("the value types round-trip through to_eigen and from_eigen exactly", "[vocabulary]") {
  const Vector3d v{0.1, -0.2, 0.3};
  CHECK(Vector3d::from_eigen(v.to_eigen()) == v);
  CHECK(Vector3d::from_eigen(v.to_eigen() + Eigen::Vector3d::Zero()) == v);
  const Matrix3d m{1, 2, 3, 4, 5, 6, 7, 8, 9};
  CHECK(Matrix3d::from_eigen(m.to_eigen()) == m);
  CHECK(Matrix3d::from_eigen(m.to_eigen())(0, 2) == 3);
  const Quaternion<double> g{1, 2, 3, 4};
  CHECK(Quaternion<double>::from_eigen(g.to_eigen()) == g);
  const auto q = UnitQuaterniond::from_axis_angle(Vector3d{1, 1, 0}, 1.0);
  CHECK(UnitQuaterniond::from_eigen(q.to_eigen()) == q);
  CHECK(UnitQuaterniond::from_eigen(Eigen::Quaterniond(2, 0, 0, 0)) == UnitQuaterniond{});
  const se3::Twist<double> t{v, -v};
  CHECK(se3::Twist<double>::from_eigen(t.to_eigen()) == t);
  const se3::Matrix6<double> a = se3::adjoint(Transform<double>{q, v});
  CHECK(se3::Matrix6<double>::from_eigen(a.to_eigen()) == a);
  const Vector2<double> v2{0.5, 0.25};
  CHECK(Vector2<double>::from_eigen(v2.to_eigen()) == v2);
  const Matrix2<double> m2{1, 2, 3, 4};
  CHECK(Matrix2<double>::from_eigen(m2.to_eigen()) == m2);
  const Matrix4<double> m4 = Transform<double>{q, v}.to_matrix();
  CHECK(Matrix4<double>::from_eigen(m4.to_eigen()) == m4);
  // Transform to Eigen::Isometry3 and back: the rotation through from_matrix (to rounding)
  const Transform<double> x{q, v};
  const Eigen::Isometry3d iso = x.to_eigen();
  CHECK((iso.translation() - v.to_eigen()).norm() == 0);
  CHECK(is_same_rotation(Transform<double>::from_eigen(iso).rotation(), q, 4 * test::eps<double>));
  const Eigen::Isometry3d iso2 = UnitDualQuaternion<double>::from_transform(x).to_eigen();
  CHECK((iso2.matrix() - iso.matrix()).norm() <= 8 * test::eps<double>);
}

TEST_CASE("act takes Eigen points and returns Eigen points", "[vocabulary][eigen]") {
  const auto q = UnitQuaterniond::from_axis_angle(Vector3d{0, 0, 1}, math::pi<double> / 2);
  const Transform<double> x{q, Vector3d{1, 2, 3}};
  const Eigen::Vector3d p(1, 0, 0);
  // Rz(90) (1, 0, 0) = (0, 1, 0); plus (1, 2, 3)
  const Eigen::Vector3d r = act(x, p);
  CHECK((r - Eigen::Vector3d(1, 3, 3)).norm() <= 2 * test::eps<double>);
  const Eigen::Vector3d r2 = x * p;
  CHECK(r2 == r);
  const auto d = UnitDualQuaternion<double>::from_transform(x);
  const Eigen::Vector3d r3 = act(d, p);
  CHECK((r3 - r).norm() <= 8 * test::eps<double>);
  const Eigen::Vector3d r4 = act(q, p);
  CHECK((r4 - Eigen::Vector3d(0, 1, 0)).norm() <= 2 * test::eps<double>);
}

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
TEST_CASE("the old names are deprecated aliases of the new ones", "[vocabulary]") {
  const auto q = UnitQuaterniond::from_axis_angle(Vector3d{1, 2, 2}, 1.25);
  const Transform<double> x{q, Vector3d{1, -2, 0.5}};
  const Vector3d p{0.3, 0.2, -0.1};
  CHECK(x.apply_to_point(p) == act(x, p));
  CHECK(x.to_isometry().matrix() == x.to_eigen().matrix());
  const auto a = UnitDualQuaternion<double>::from_transform(x);
  const auto b = UnitDualQuaternion<double>::from_transform(x.inverse());
  CHECK(a.apply(p) == act(a, p));
  CHECK(sclerp(a, b, 0.3) == interpolate(a, b, 0.3));
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
