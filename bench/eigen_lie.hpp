// The peers of hamilton's Lie-group functions in hamilton_bench (bench/lie_groups.cpp): the
// same closed forms written directly on Eigen types, the way a user without hamilton writes
// them after Sophus and manif (neither is packaged on Debian, so neither is compiled in).
// Each function takes theta = |omega| with one sin and one cos (one atan2 or atan for the
// logarithms) and falls back to the first terms of its series below `small` (1e-8 rad),
// as those libraries do. Layouts are hamilton's: SE(2) [v_x, v_y, theta], SE(3)
// [rho; theta], Sim(3) [upsilon; omega; sigma], SE_2(3) [rho; theta; nu].
//
// Sim(3) has no closed-form Jacobian in Sophus or manif; its peer is the definition,
// Jr = sum_k (-ad tau)^k / (k + 1)!, by Horner on the 7x7 matrix (20 terms for float, 30 for
// double: the eigenvalues of ad tau have modulus at most sqrt(sigma^2 + theta^2), about 3.3
// on the benchmark's data, and 3.3^30 / 31! < 1e-17), and its inverse is Eigen's LU inverse
// of that matrix.
#ifndef HAMILTON_BENCH_EIGEN_LIE_HPP
#define HAMILTON_BENCH_EIGEN_LIE_HPP

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace hamilton_bench::eigen_lie {

template <class T>
using V2 = Eigen::Matrix<T, 2, 1>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;
template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;
template <class T, int N>
using Mat = Eigen::Matrix<T, N, N>;

template <class T>
inline constexpr T small = T(1e-8);

// Elements: SO(2) is a unit complex number V2 (Sophus' storage), SO(3) an Eigen::Quaternion.
template <class T>
struct SE2 {
  V2<T> c, t;  // (cos, sin) and the translation
};
template <class T>
struct SE3 {
  Eigen::Quaternion<T> q;
  V3<T> t;
};
template <class T>
struct Sim3 {
  Eigen::Quaternion<T> q;
  V3<T> t;
  T s;
};
template <class T>
struct SE23 {
  Eigen::Quaternion<T> q;
  V3<T> v, p;  // velocity, position
};

template <class T>
M3<T> hat(const V3<T>& v) {
  M3<T> m;
  m << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
  return m;
}

// SO(2)
template <class T>
V2<T> so2_exp(T a) {
  return V2<T>(std::cos(a), std::sin(a));
}
template <class T>
T so2_log(const V2<T>& c) {
  return std::atan2(c.y(), c.x());
}

// SO(3): Exp as the quaternion (cos(t/2), sin(t/2) w / t); Log as 2 atan(|v| / w) v / |v|.
template <class T>
Eigen::Quaternion<T> so3_exp(const V3<T>& w) {
  const T t2 = w.squaredNorm(), t = std::sqrt(t2);
  T re, im;
  if (t < small<T>) {
    re = T(1) - t2 / T(8);
    im = T(0.5) - t2 / T(48);
  } else {
    re = std::cos(t / T(2));
    im = std::sin(t / T(2)) / t;
  }
  return Eigen::Quaternion<T>(re, im * w.x(), im * w.y(), im * w.z());
}
template <class T>
V3<T> so3_log(const Eigen::Quaternion<T>& q) {
  const V3<T> v = q.vec();
  const T n2 = v.squaredNorm(), n = std::sqrt(n2), w = q.w();
  T f;
  if (n < small<T>) {
    f = T(2) / w - T(2) / T(3) * n2 / (w * w * w);
  } else if (std::abs(w) < small<T>) {
    f = (w >= T(0) ? T(EIGEN_PI) : T(-EIGEN_PI)) / n;
  } else {
    f = T(2) * std::atan(n / w) / n;
  }
  return f * v;
}
// Jl = I + (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2; Jr(w) = Jl(-w).
template <class T>
M3<T> so3_left_jacobian(const V3<T>& w) {
  const T t = w.norm();
  const M3<T> m = hat(w);
  if (t < small<T>) return M3<T>::Identity() + T(0.5) * m;
  const T t2 = t * t;
  return M3<T>::Identity() + (T(1) - std::cos(t)) / t2 * m + (t - std::sin(t)) / (t2 * t) * (m * m);
}
// Jl^-1 = I - W/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) W^2.
template <class T>
M3<T> so3_left_jacobian_inverse(const V3<T>& w) {
  const T t = w.norm();
  const M3<T> m = hat(w);
  if (t < small<T>) return M3<T>::Identity() - T(0.5) * m;
  const T t2 = t * t;
  return M3<T>::Identity() - T(0.5) * m +
         (T(1) / t2 - (T(1) + std::cos(t)) / (T(2) * t * std::sin(t))) * (m * m);
}
// Barfoot's Q(rho, theta), the upper-right block of the SE(3) left Jacobian.
template <class T>
M3<T> q_block(const V3<T>& rho, const V3<T>& theta) {
  const T t = theta.norm();
  const M3<T> p = hat(rho), w = hat(theta);
  if (t < small<T>) return T(0.5) * p;
  const T t2 = t * t, s = std::sin(t), c = std::cos(t);
  const M3<T> wp = w * p, pw = p * w, wpw = wp * w;
  return T(0.5) * p + (t - s) / (t2 * t) * (wp + pw + wpw) +
         (t2 + T(2) * c - T(2)) / (T(2) * t2 * t2) * (w * wp + pw * w - T(3) * wpw) +
         (T(2) * t - T(3) * s + t * c) / (T(2) * t2 * t2 * t) * (wpw * w + w * wpw);
}

// SE(2), tau = [v_x, v_y, theta]: V = (sin t / t) I + ((1 - cos t) / t) [0 -1; 1 0].
template <class T>
SE2<T> se2_exp(const V3<T>& tau) {
  const T th = tau.z(), s = std::sin(th), c = std::cos(th);
  T a, b;  // sin t / t, (1 - cos t) / t
  if (std::abs(th) < small<T>) {
    a = T(1) - th * th / T(6);
    b = th / T(2);
  } else {
    a = s / th;
    b = (T(1) - c) / th;
  }
  return {V2<T>(c, s), V2<T>(a * tau.x() - b * tau.y(), b * tau.x() + a * tau.y())};
}
// V^-1 = d I - (t/2) [0 -1; 1 0], d = (t/2) sin t / (1 - cos t).
template <class T>
V3<T> se2_log(const SE2<T>& x) {
  const T th = std::atan2(x.c.y(), x.c.x()), h = th / T(2);
  const T d = std::abs(th) < small<T> ? T(1) - th * th / T(12) : h * x.c.y() / (T(1) - x.c.x());
  return V3<T>(d * x.t.x() + h * x.t.y(), -h * x.t.x() + d * x.t.y(), th);
}
// Jr = [sin t/t, (1 - cos t)/t, ((t - sin t) v_x - (1 - cos t) v_y)/t^2;
//       -(1 - cos t)/t, sin t/t, ((1 - cos t) v_x + (t - sin t) v_y)/t^2; 0 0 1].
template <class T>
M3<T> se2_right_jacobian(const V3<T>& tau) {
  const T th = tau.z(), x = tau.x(), y = tau.y();
  M3<T> j;
  if (std::abs(th) < small<T>) {
    j << T(1), th / T(2), -y / T(2), -th / T(2), T(1), x / T(2), T(0), T(0), T(1);
    return j;
  }
  const T s = std::sin(th), c = std::cos(th), t2 = th * th;
  j << s / th, (T(1) - c) / th, ((th - s) * x - (T(1) - c) * y) / t2, -(T(1) - c) / th, s / th,
      ((T(1) - c) * x + (th - s) * y) / t2, T(0), T(0), T(1);
  return j;
}
// Jr^-1 = [d, -t/2, e v_x + v_y/2; t/2, d, e v_y - v_x/2; 0 0 1], d = (t/2) cot(t/2),
// e = (1 - d)/t.
template <class T>
M3<T> se2_right_jacobian_inverse(const V3<T>& tau) {
  const T th = tau.z(), x = tau.x(), y = tau.y(), h = th / T(2);
  T d, e;
  if (std::abs(th) < small<T>) {
    d = T(1) - th * th / T(12);
    e = th / T(12);
  } else {
    d = h * std::sin(th) / (T(1) - std::cos(th));
    e = (T(1) - d) / th;
  }
  M3<T> j;
  j << d, -h, e * x + y / T(2), h, d, e * y - x / T(2), T(0), T(0), T(1);
  return j;
}

// SE(3), xi = [rho; theta]: Exp = (Exp(theta), Jl(theta) rho).
template <class T>
SE3<T> se3_exp(const Vec<T, 6>& xi) {
  const V3<T> w = xi.template tail<3>();
  return {so3_exp(w), so3_left_jacobian(w) * xi.template head<3>()};
}
template <class T>
Vec<T, 6> se3_log(const SE3<T>& x) {
  const V3<T> w = so3_log(x.q);
  Vec<T, 6> r;
  r.template head<3>() = so3_left_jacobian_inverse(w) * x.t;
  r.template tail<3>() = w;
  return r;
}
// Jr(xi) = Jl(-xi) = [Jl(-theta), Q(-rho, -theta); 0, Jl(-theta)].
template <class T>
Mat<T, 6> se3_right_jacobian(const Vec<T, 6>& xi) {
  const V3<T> r = -xi.template head<3>(), w = -xi.template tail<3>();
  const M3<T> j = so3_left_jacobian(w);
  Mat<T, 6> m = Mat<T, 6>::Zero();
  m.template topLeftCorner<3, 3>() = j;
  m.template topRightCorner<3, 3>() = q_block(r, w);
  m.template bottomRightCorner<3, 3>() = j;
  return m;
}
// Jr^-1 = [Ji, -Ji Q Ji; 0, Ji], Ji = Jl(-theta)^-1, Q = Q(-rho, -theta).
template <class T>
Mat<T, 6> se3_right_jacobian_inverse(const Vec<T, 6>& xi) {
  const V3<T> r = -xi.template head<3>(), w = -xi.template tail<3>();
  const M3<T> ji = so3_left_jacobian_inverse(w);
  Mat<T, 6> m = Mat<T, 6>::Zero();
  m.template topLeftCorner<3, 3>() = ji;
  m.template topRightCorner<3, 3>() = -(ji * q_block(r, w) * ji);
  m.template bottomRightCorner<3, 3>() = ji;
  return m;
}

// Sim(3): W = C I + A W_x + B W_x^2 (Strasdat 2012, A.5), with e = e^sigma,
// C = (e - 1)/sigma, A = (a sigma + (1 - b) t) / (t (sigma^2 + t^2)),
// B = (C - ((b - 1) sigma + a t) / (sigma^2 + t^2)) / t^2, a = e sin t, b = e cos t.
template <class T>
M3<T> sim3_w(T sigma, const V3<T>& omega) {
  const T t2 = omega.squaredNorm(), t = std::sqrt(t2), e = std::exp(sigma);
  T a, b, c;
  if (std::abs(sigma) < small<T>) {
    c = T(1);
    if (t < small<T>) {
      a = T(0.5);
      b = T(1) / T(6);
    } else {
      a = (T(1) - std::cos(t)) / t2;
      b = (t - std::sin(t)) / (t2 * t);
    }
  } else {
    c = (e - T(1)) / sigma;
    if (t < small<T>) {
      a = ((sigma - T(1)) * e + T(1)) / (sigma * sigma);
      b = ((sigma * sigma - T(2) * sigma + T(2)) * e - T(2)) / (T(2) * sigma * sigma * sigma);
    } else {
      const T es = e * std::sin(t), ec = e * std::cos(t), z2 = sigma * sigma + t2;
      a = (es * sigma + (T(1) - ec) * t) / (t * z2);
      b = (c - ((ec - T(1)) * sigma + es * t) / z2) / t2;
    }
  }
  const M3<T> m = hat(omega);
  return c * M3<T>::Identity() + a * m + b * (m * m);
}
// tau = [upsilon; omega; sigma]: Exp = (Exp(omega), W upsilon, e^sigma).
template <class T>
Sim3<T> sim3_exp(const Vec<T, 7>& tau) {
  const V3<T> w = tau.template segment<3>(3);
  return {so3_exp(w), sim3_w(tau(6), w) * tau.template head<3>(), std::exp(tau(6))};
}
// Log = (W^-1 t, omega, log s), W^-1 by Eigen's 3x3 inverse.
template <class T>
Vec<T, 7> sim3_log(const Sim3<T>& x) {
  const V3<T> w = so3_log(x.q);
  const T sigma = std::log(x.s);
  Vec<T, 7> r;
  r.template head<3>() = sim3_w(sigma, w).inverse() * x.t;
  r.template segment<3>(3) = w;
  r(6) = sigma;
  return r;
}
// ad tau = [[omega]x + sigma I, [upsilon]x, -upsilon; 0, [omega]x, 0; 0, 0, 0].
template <class T>
Mat<T, 7> sim3_ad(const Vec<T, 7>& tau) {
  const V3<T> u = tau.template head<3>(), w = tau.template segment<3>(3);
  Mat<T, 7> m = Mat<T, 7>::Zero();
  m.template block<3, 3>(0, 0) = hat(w) + tau(6) * M3<T>::Identity();
  m.template block<3, 3>(0, 3) = hat(u);
  m.template block<3, 1>(0, 6) = -u;
  m.template block<3, 3>(3, 3) = hat(w);
  return m;
}
template <class T>
Mat<T, 7> sim3_right_jacobian(const Vec<T, 7>& tau) {
  constexpr int terms = sizeof(T) == 4 ? 20 : 30;
  const Mat<T, 7> x = -sim3_ad(tau);
  // Horner: J = sum_{k < terms} x^k / (k + 1)!, c_k = 1 / (k + 1)!.
  T c[terms];
  c[0] = T(1);
  for (int k = 1; k < terms; ++k) c[k] = c[k - 1] / T(k + 1);
  Mat<T, 7> j = c[terms - 1] * Mat<T, 7>::Identity();
  for (int k = terms - 2; k >= 0; --k) j = (x * j).eval() + c[k] * Mat<T, 7>::Identity();
  return j;
}
template <class T>
Mat<T, 7> sim3_right_jacobian_inverse(const Vec<T, 7>& tau) {
  return sim3_right_jacobian(tau).inverse();
}

// SE_2(3), tau = [rho; theta; nu]: Exp = (Exp(theta), Jl(theta) nu, Jl(theta) rho).
template <class T>
SE23<T> se23_exp(const Vec<T, 9>& tau) {
  const V3<T> w = tau.template segment<3>(3);
  const M3<T> j = so3_left_jacobian(w);
  return {so3_exp(w), j * tau.template tail<3>(), j * tau.template head<3>()};
}
template <class T>
Vec<T, 9> se23_log(const SE23<T>& x) {
  const V3<T> w = so3_log(x.q);
  const M3<T> ji = so3_left_jacobian_inverse(w);
  Vec<T, 9> r;
  r.template head<3>() = ji * x.p;
  r.template segment<3>(3) = w;
  r.template tail<3>() = ji * x.v;
  return r;
}
// Jr = Jl(-tau) = [J, Q(-rho), 0; 0, J, 0; 0, Q(-nu), J], J = Jl(-theta), Q at -theta.
template <class T>
Mat<T, 9> se23_right_jacobian(const Vec<T, 9>& tau) {
  const V3<T> w = -tau.template segment<3>(3);
  const M3<T> j = so3_left_jacobian(w);
  Mat<T, 9> m = Mat<T, 9>::Zero();
  m.template block<3, 3>(0, 0) = j;
  m.template block<3, 3>(0, 3) = q_block(V3<T>(-tau.template head<3>()), w);
  m.template block<3, 3>(3, 3) = j;
  m.template block<3, 3>(6, 3) = q_block(V3<T>(-tau.template tail<3>()), w);
  m.template block<3, 3>(6, 6) = j;
  return m;
}
// Jr^-1 = [Ji, -Ji Q(-rho) Ji, 0; 0, Ji, 0; 0, -Ji Q(-nu) Ji, Ji], Ji = Jl(-theta)^-1.
template <class T>
Mat<T, 9> se23_right_jacobian_inverse(const Vec<T, 9>& tau) {
  const V3<T> w = -tau.template segment<3>(3);
  const M3<T> ji = so3_left_jacobian_inverse(w);
  Mat<T, 9> m = Mat<T, 9>::Zero();
  m.template block<3, 3>(0, 0) = ji;
  m.template block<3, 3>(0, 3) = -(ji * q_block(V3<T>(-tau.template head<3>()), w) * ji);
  m.template block<3, 3>(3, 3) = ji;
  m.template block<3, 3>(6, 3) = -(ji * q_block(V3<T>(-tau.template tail<3>()), w) * ji);
  m.template block<3, 3>(6, 6) = ji;
  return m;
}

}  // namespace hamilton_bench::eigen_lie

#endif  // HAMILTON_BENCH_EIGEN_LIE_HPP
