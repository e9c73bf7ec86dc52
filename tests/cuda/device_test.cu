// Compile-only proof that hamilton's constexpr core can be called from CUDA device code
// (HAMILTON_HOST_DEVICE). nvcc compiles this file for the device and the host; nothing
// runs (CI machines have no GPU). Built by CTest when CMake finds nvcc
// (HAMILTON_CUDA_TEST): nvcc -std=c++20 --expt-relaxed-constexpr, warnings as errors.
#include <hamilton/hamilton.hpp>

namespace {

using namespace hamilton;

// One use of every family, for scalar T, in device code. Each output depends on its
// inputs, so nothing is folded away before the device compiler has seen it.
template <class T>
__device__ T exercise(const T* in) {
  const Vector3<T> v(in[0], in[1], in[2]);
  const Vector3<T> p(in[3], in[4], in[5]);
  const auto a = from_rotation_vector<T>(v);
  const auto b = UnitQuaternion<T>::from_axis_angle(p, in[6]);
  const auto c = a * b.inverse();              // composition
  const Vector3<T> r = c.rotate(p) + (c * v);  // p' = q p q̄
  const Matrix3<T> m = c.to_matrix();
  const auto d = UnitQuaternion<T>::from_matrix(m);  // both ways
  const auto e = UnitQuaternion<T>::from_two_vectors(v, p);
  const auto f = from_euler<T>(p, EulerAxes::ZYX, EulerFrame::intrinsic);
  const Vector3<T> angles = to_euler(f, EulerAxes::XYX, EulerFrame::extrinsic);
  const auto g = slerp(a, b, in[7]);
  const auto h = nlerp(d, e, in[7]);
  const auto k = pow(g, in[7]);
  const Quaternion<T> l = exp(log(Quaternion<T>(in[0], v)));
  const UnitQuaternion<T> n(Quaternion<T>(in[0], in[1], in[2], in[3]));
  const T dist = angular_distance(h, k);
  const Vector3<T> rv = to_rotation_vector(n);
  const Rotation2D<T> r2 = Rotation2D<T>::from_angle(in[6]) * Rotation2D<T>::from_angle(in[7]);
  const Transform<T> t = Transform<T>(a, v) * Transform<T>(b, p).inverse();
  const Vector3<T> tp = t * p;
  const auto tm = Transform<T>::from_matrix(t.to_matrix());
  const auto st = swing_twist(c, v);
  return r.x() + m(1, 2) + d.w() + angles.y() + l.z() + dist + rv.x() + r2.angle() + tp.z() +
         tm.translation().y() + st.twist.w() + math::atan2(in[0], in[1]) + math::exp(in[2]) +
         math::log(in[3]) + math::sqrt(in[4]);
}

template <class T>
__global__ void kernel(const T* in, T* out) {
  out[threadIdx.x] = exercise(in + 8 * threadIdx.x);
}

}  // namespace

// The host side keeps its constant expressions when nvcc compiles the same headers (the
// device pass has no constexpr sin and cos: see HAMILTON_IF_CONSTANT_EVALUATED).
#ifndef __CUDA_ARCH__
static_assert(
    (UnitQuaternion<double>::from_axis_angle(Vector3<double>(0, 0, 1), math::pi<double> / 2) *
     UnitQuaternion<double>::from_axis_angle(Vector3<double>(0, 0, 1), math::pi<double> / 2))
        .rotate(Vector3<double>(1, 0, 0))
        .x() < -0.999999);
#endif
static_assert(UnitQuaternion<float>::from_matrix(Matrix3<float>::identity()).w() == 1.0f);

void launch(const float* fin, float* fout, const double* din, double* dout) {
  kernel<<<1, 32>>>(fin, fout);
  kernel<<<1, 32>>>(din, dout);
}
