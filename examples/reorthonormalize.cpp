// A rotation matrix accumulated from many small float products drifts away from a
// rotation. Measure how far (|R^T R - I|_F), repair it with each method, and compare the
// results: how orthogonal, and how far from the nearest rotation (Gram-Schmidt keeps the
// first column's direction, so it lands farther away).
#include <cstdio>

#include <hamilton/hamilton.hpp>

int main() {
  using hamilton::Matrix3f;
  using hamilton::Orthonormalization;
  using hamilton::UnitQuaternionf;
  using hamilton::Vector3f;
  // 200 000 products of the same 0.5 mrad step, in float: the error piles up.
  const Matrix3f step = UnitQuaternionf::from_axis_angle(Vector3f{1, 2, 3}, 5e-4f).to_matrix();
  Matrix3f r = Matrix3f::identity();
  for (int i = 0; i < 200000; ++i) r = r * step;
  std::printf("drifted:        |R^T R - I| = %.3e, det R - 1 = %+.3e\n",
              double(hamilton::orthogonality_error(r)), double(r.determinant() - 1));

  struct Method {
    Orthonormalization method;
    const char* name;
  };
  const Method methods[] = {{Orthonormalization::gram_schmidt, "Gram-Schmidt"},
                            {Orthonormalization::nearest, "nearest (SVD)"},
                            {Orthonormalization::newton_higham, "Newton-Higham"},
                            {Orthonormalization::first_order, "first order"}};
  int bad = 0;
  const Matrix3f nearest = hamilton::orthonormalize(r, Orthonormalization::nearest);
  for (const Method& m : methods) {
    const Matrix3f fixed = hamilton::orthonormalize(r, m.method);
    const float err = hamilton::orthogonality_error(fixed);
    // How far each repair is from the nearest rotation, as an angle.
    const float apart = UnitQuaternionf::from_matrix(fixed * nearest.transpose()).angle();
    std::printf("%-15s |R^T R - I| = %.3e, det R - 1 = %+.3e, %.2e rad from the nearest rotation\n",
                m.name, double(err), double(fixed.determinant() - 1), double(apart));
    // The exact methods come back to rounding level; one first-order step leaves an error
    // of order e^2 from the drift e (so it is meant to run often, while e is small).
    const float drift = hamilton::orthogonality_error(r);
    if (!(m.method == Orthonormalization::first_order ? err < 4 * drift * drift : err < 1e-5f))
      ++bad;
  }
  return bad == 0 ? 0 : 1;
}
