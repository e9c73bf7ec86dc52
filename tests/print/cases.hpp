// The printed form of every hamilton type, written out by hand: the same expected text
// for operator<< (tests/print/io_test.cpp), fmt::format (the same file, with fmt) and
// std::format (tests/print/std_format_test.cpp, built with libc++). The values are
// exactly representable and short, so "{}" and the stream's default precision agree.
#ifndef HAMILTON_TESTS_PRINT_CASES_HPP
#define HAMILTON_TESTS_PRINT_CASES_HPP

#include <cstddef>
#include <string>
#include <vector>

#include <hamilton/hamilton.hpp>

namespace print_test {

struct Case {
  std::string got;
  std::string expected;
};

// print(v) -> std::string with the default format.
template <class Print>
std::vector<Case> default_cases(const Print& print) {
  using namespace hamilton;
  const Quaternion<double> q(0.5, -0.5, 0.25, 1);
  const auto u = UnitQuaternion<float>::from_wxyz(0.5f, 0.5f, -0.5f, 0.5f);
  Matrix2<double> m2(1, 2, 3, 4);
  const Matrix3<double> m3 = Matrix3<double>::from_rows(
      Vector3<double>(1, 2, 3), Vector3<double>(4, 5, 6), Vector3<double>(7, 8, 9));
  const Transform<double> t(UnitQuaternion<double>::identity(), Vector3<double>(1, -2, 0.5));
  se3::Matrix3x6<double> m36;  // entry (r, c) = 6 r + c
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 6; ++c) m36(r, c) = double(6 * r + c);
  }
  const se3::Twist<float> tw{Vector3<float>(1, -2, 0.5f), Vector3<float>(0, 0, 0.25f)};
  // A translation by (2, 0, 0): d = (0, t) r / 2 = (0, 1, 0, 0) for r = 1.
  const auto dq = UnitDualQuaternion<double>::from_rotation_translation(
      UnitQuaternion<double>::identity(), Vector3<double>(2, 0, 0));
  const SwingTwist<double> st{UnitQuaternion<double>::identity(),
                              UnitQuaternion<double>::from_wxyz(0, 0, 0, 1)};
  const Alignment<double> al{UnitQuaternion<double>::identity(), 0.5, Matrix3<double>::identity()};
  return {
      {print(Vector2<double>(1, -0.5)), "(x=1, y=-0.5)"},
      {print(Vector3<float>(1, 2, -3)), "(x=1, y=2, z=-3)"},
      {print(q), "(w=0.5, x=-0.5, y=0.25, z=1)"},
      {print(u), "(w=0.5, x=0.5, y=-0.5, z=0.5)"},
      {print(Rotation2D<double>::from_complex(0, 2)), "(re=0, im=1)"},
      {print(m2), "[[1, 2], [3, 4]]"},
      {print(m3), "[[1, 2, 3], [4, 5, 6], [7, 8, 9]]"},
      {print(t), "{rotation=(w=1, x=0, y=0, z=0), translation=(x=1, y=-2, z=0.5)}"},
      {print(t.to_matrix()), "[[1, 0, 0, 1], [0, 1, 0, -2], [0, 0, 1, 0.5], [0, 0, 0, 1]]"},
      {print(se3::Matrix6<double>::identity()),
       "[[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0], "
       "[0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]"},
      {print(m36), "[[0, 1, 2, 3, 4, 5], [6, 7, 8, 9, 10, 11], [12, 13, 14, 15, 16, 17]]"},
      {print(tw), "{linear=(x=1, y=-2, z=0.5), angular=(x=0, y=0, z=0.25)}"},
      {print(dq), "{real=(w=1, x=0, y=0, z=0), dual=(w=0, x=1, y=0, z=0)}"},
      {print(st), "{swing=(w=1, x=0, y=0, z=0), twist=(w=0, x=0, y=0, z=1)}"},
      {print(al),
       "{rotation=(w=1, x=0, y=0, z=0), rssd=0.5, sensitivity=[[1, 0, 0], [0, 1, 0], [0, 0, 1]]}"},
      {print(checked_from_xyzw<double>(0, 0, 0, 0)),
       "{value=(w=1, x=0, y=0, z=0), error=not_unit}"},
      {print(checked_from_wxyz<float>(0, 1, 0, 0)), "{value=(w=0, x=1, y=0, z=0), error=none}"},
      {print(EulerAxes::XYZ), "XYZ"},
      {print(EulerAxes::XZY), "XZY"},
      {print(EulerAxes::YXZ), "YXZ"},
      {print(EulerAxes::YZX), "YZX"},
      {print(EulerAxes::ZXY), "ZXY"},
      {print(EulerAxes::ZYX), "ZYX"},
      {print(EulerAxes::XYX), "XYX"},
      {print(EulerAxes::XZX), "XZX"},
      {print(EulerAxes::YXY), "YXY"},
      {print(EulerAxes::YZY), "YZY"},
      {print(EulerAxes::ZXZ), "ZXZ"},
      {print(EulerAxes::ZYZ), "ZYZ"},
      {print(EulerFrame::intrinsic), "intrinsic"},
      {print(EulerFrame::extrinsic), "extrinsic"},
      {print(Orthonormalization::gram_schmidt), "gram_schmidt"},
      {print(Orthonormalization::nearest), "nearest"},
      {print(Orthonormalization::newton_higham), "newton_higham"},
      {print(Orthonormalization::first_order), "first_order"},
      {print(InputError::none), "none"},
      {print(InputError::bad_tolerance), "bad_tolerance"},
      {print(InputError::not_finite), "not_finite"},
      {print(InputError::not_unit), "not_unit"},
      {print(InputError::not_orthonormal), "not_orthonormal"},
      {print(InputError::not_proper), "not_proper"},
  };
}

// print3(v) -> std::string with the specification ".3f" (std::format and fmt only).
template <class Print>
std::vector<Case> precision_cases(const Print& print3) {
  using namespace hamilton;
  return {
      {print3(Quaternion<double>(1, 0, -0.5, 0.125)), "(w=1.000, x=0.000, y=-0.500, z=0.125)"},
      {print3(Vector3<float>(0.0625f, 2, -3)), "(x=0.062, y=2.000, z=-3.000)"},
      {print3(Matrix2<double>(1, 0.5, -0.5, 1)), "[[1.000, 0.500], [-0.500, 1.000]]"},
      {print3(se3::Twist<double>{Vector3<double>(1, 0, 0), Vector3<double>(0, 0.5, 0)}),
       "{linear=(x=1.000, y=0.000, z=0.000), angular=(x=0.000, y=0.500, z=0.000)}"},
      {print3(checked_from_xyzw<double>(0, 0, 0, 2)),
       "{value=(w=1.000, x=0.000, y=0.000, z=0.000), error=not_unit}"},
      {print3(Alignment<float>{UnitQuaternion<float>{}, 0.25f, Matrix3<float>{}}),
       "{rotation=(w=1.000, x=0.000, y=0.000, z=0.000), rssd=0.250, "
       "sensitivity=[[0.000, 0.000, 0.000], [0.000, 0.000, 0.000], [0.000, 0.000, 0.000]]}"},
  };
}

// print_width(v) -> std::string with the specification ">10" (std::format and fmt only):
// an enumeration's name is formatted as a string, padded to ten characters.
template <class Print>
std::vector<Case> enum_width_cases(const Print& print_width) {
  using namespace hamilton;
  return {
      {print_width(EulerAxes::ZYX), "       ZYX"},
      {print_width(EulerFrame::intrinsic), " intrinsic"},
      {print_width(Orthonormalization::nearest), "   nearest"},
      {print_width(InputError::not_unit), "  not_unit"},
  };
}

}  // namespace print_test

#endif  // HAMILTON_TESTS_PRINT_CASES_HPP
