// The printed form of every hamilton type, written out by hand: the same expected text
// for operator<< (tests/print/io_test.cpp), fmt::format (the same file, with fmt) and
// std::format (tests/print/std_format_test.cpp, built with libc++). The values are
// exactly representable and short, so "{}" and the stream's default precision agree.
#ifndef HAMILTON_TESTS_PRINT_CASES_HPP
#define HAMILTON_TESTS_PRINT_CASES_HPP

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
  };
}

}  // namespace print_test

#endif  // HAMILTON_TESTS_PRINT_CASES_HPP
