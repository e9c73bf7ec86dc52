// SPDX-License-Identifier: MIT
// hamilton/batch.hpp - operations over many rotations at once, vectorised across
// elements: hamilton::batch::slerp over arrays of quaternions; batch::compose and
// batch::rotate over structure-of-arrays views (QuaternionArrays, Vector3Arrays); and
// batch::rotate of many points by one rotation, which picks the quaternion or the matrix
// form by the number of points.
//
// The per-element functions (hamilton::slerp, ...) work on one rotation at a time, and
// their cost is the latency of one long chain of dependent operations. Over arrays the
// same arithmetic runs on several elements per SIMD register instead: on x86-64 with
// SSE2 (the baseline) 4 floats or 2 doubles, with AVX (compiled with -mavx or later)
// 4 doubles; on aarch64 (NEON) 4 floats or 2 doubles. Where no such instructions are known
// (other architectures, or with HAMILTON_NO_SIMD defined) and in constant evaluation, the
// loops call the per-element functions.
//
// Results equal the per-element functions' bit for bit when the compiler does not fuse
// multiply-adds (-ffp-contract=off; otherwise both differ from each other by rounding):
// the vector kernels run the same code (detail::slerp_poly_core), and every element
// the kernel does not cover (the ends t = 0 and t = 1, t outside [0, 1], tiny or non-finite
// differences) is redone by the per-element function.
#ifndef HAMILTON_BATCH_HPP
#define HAMILTON_BATCH_HPP

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <limits>
#include <span>
#include <type_traits>

#include "hamilton/detail/batch_kernels.hpp"
#include "hamilton/detail/containers.hpp"
#include "hamilton/detail/kernels.hpp"
#include "hamilton/detail/simd.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/scalar.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton::batch {

/// A view of `size` quaternions held as four arrays of components (structure of arrays),
/// the layout in which products run at the full width of the vector registers. It does
/// not own the arrays; T may be const-qualified (a read-only view), and a view converts
/// to its read-only form. The arrays may be anything contiguous: four std::vectors, the
/// rows of an Eigen::Array<T, 4, Eigen::Dynamic, Eigen::RowMajor>, ...
template <class T>
requires Real<std::remove_const_t<T>>  // T or const T (a read-only view)
struct QuaternionArrays {
  T* w = nullptr;        ///< The w (scalar) components, `size` of them.
  T* x = nullptr;        ///< The x components, `size` of them.
  T* y = nullptr;        ///< The y components, `size` of them.
  T* z = nullptr;        ///< The z components, `size` of them.
  std::size_t size = 0;  ///< The number of quaternions.
  /// The read-only view of the same arrays (implicit).
  constexpr operator QuaternionArrays<const T>()
      const noexcept  // NOLINT(google-explicit-constructor)
      requires(!std::is_const_v<T>) {
    return {w, x, y, z, size};
  }
};

/// A view of `size` 3-vectors held as three arrays, as QuaternionArrays.
template <class T>
requires Real<std::remove_const_t<T>>  // T or const T (a read-only view)
struct Vector3Arrays {
  T* x = nullptr;        ///< The x components, `size` of them.
  T* y = nullptr;        ///< The y components, `size` of them.
  T* z = nullptr;        ///< The z components, `size` of them.
  std::size_t size = 0;  ///< The number of vectors.
  /// The read-only view of the same arrays (implicit).
  constexpr operator Vector3Arrays<const T>() const noexcept  // NOLINT(google-explicit-constructor)
      requires(!std::is_const_v<T>) {
    return {x, y, z, size};
  }
};

/// Copies quaternions (array of structures) into a structure-of-arrays view, for the
/// common length.
template <class T>
constexpr void to_arrays(std::span<const UnitQuaternion<T>> q, QuaternionArrays<T> out) noexcept {
  const std::size_t n = std::min(q.size(), out.size);
  for (std::size_t i = 0; i < n; ++i) {
    out.w[i] = q[i].w(), out.x[i] = q[i].x(), out.y[i] = q[i].y(), out.z[i] = q[i].z();
  }
}
/// The other way: the structure-of-arrays components taken as unit quaternions as they
/// are (not renormalised; UnitQuaternion::unchecked), for the common length.
template <class T>
constexpr void from_arrays(std::type_identity_t<QuaternionArrays<const T>> q,
                           std::span<UnitQuaternion<T>> out) noexcept {
  const std::size_t n = std::min(q.size, out.size());
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = UnitQuaternion<T>::unchecked(Quaternion<T>(q.w[i], q.x[i], q.y[i], q.z[i]));
  }
}

/// out[i] = a[i] * b[i] (the Hamilton product: detail::hamilton_product, the kernel of
/// Quaternion's operator*, so the same results under -ffp-contract=off) for the common
/// length, vectorised across i. out may be a or b (the same arrays), not overlap them
/// with an offset. Nothing is renormalised.
template <class T>
constexpr void compose(std::type_identity_t<QuaternionArrays<const T>> a,
                       std::type_identity_t<QuaternionArrays<const T>> b,
                       QuaternionArrays<T> out) noexcept {
  const std::size_t n = std::min({a.size, b.size, out.size});
  detail::soa_loop<T>(n, [&]<class U>(std::size_t i) {
    using detail::soa_load;
    const U aw = soa_load<U>(a.w, i), ax = soa_load<U>(a.x, i), ay = soa_load<U>(a.y, i),
            az = soa_load<U>(a.z, i);
    const U bw = soa_load<U>(b.w, i), bx = soa_load<U>(b.x, i), by = soa_load<U>(b.y, i),
            bz = soa_load<U>(b.z, i);
    const auto r = detail::hamilton_product(aw, ax, ay, az, bw, bx, by, bz);
    detail::soa_store(out.w, i, r.w);
    detail::soa_store(out.x, i, r.x);
    detail::soa_store(out.y, i, r.y);
    detail::soa_store(out.z, i, r.z);
  });
}

/// out[i] = q[i] rotating p[i] (detail::rotate_point, the kernel of UnitQuaternion::rotate:
/// t = 2 v x p, p + w t + v x t; 18 multiplications and 12 additions) for the common
/// length, vectorised across i. The quaternions are taken as unit. out may be p.
template <class T>
constexpr void rotate(std::type_identity_t<QuaternionArrays<const T>> q,
                      std::type_identity_t<Vector3Arrays<const T>> p,
                      Vector3Arrays<T> out) noexcept {
  const std::size_t n = std::min({q.size, p.size, out.size});
  detail::soa_loop<T>(n, [&]<class U>(std::size_t i) {
    using detail::soa_load;
    const U w = soa_load<U>(q.w, i), x = soa_load<U>(q.x, i), y = soa_load<U>(q.y, i),
            z = soa_load<U>(q.z, i);
    const U px = soa_load<U>(p.x, i), py = soa_load<U>(p.y, i), pz = soa_load<U>(p.z, i);
    const auto r = detail::rotate_point<T>(w, x, y, z, px, py, pz);
    detail::soa_store(out.x, i, r.x);
    detail::soa_store(out.y, i, r.y);
    detail::soa_store(out.z, i, r.z);
  });
}

/// From this many points on, batch::rotate of many points by one rotation converts the
/// rotation to a matrix first (24 flops once, then 9 multiplications and 6 additions per
/// point instead of 18 and 12). Measured by hamilton_bench's RotateMany family (see
/// docs/rotate-many-points.md for the numbers; GCC 12, x86-64 baseline): the matrix form is faster
/// from 4 points on for float and from between 4 and 8 for double; 4 serves both, at a cost of at
/// most a few per cent for 4 to 7 double points.
inline constexpr std::size_t rotate_matrix_threshold = 4;

/// out[i] = q rotating p[i] for the common length. Below rotate_matrix_threshold points
/// the quaternion form (UnitQuaternion::rotate), from there on the matrix form
/// (to_matrix() once, then Matrix3 * Vector3): the results differ between the two by
/// rounding (a few ulp). out may be p.
template <class T>
constexpr void rotate(const UnitQuaternion<T>& q, std::span<const Vector3<T>> p,
                      std::span<Vector3<T>> out) noexcept {
  const std::size_t n = std::min(p.size(), out.size());
  if (n < rotate_matrix_threshold) {
    for (std::size_t i = 0; i < n; ++i) out[i] = q.rotate(p[i]);
    return;
  }
  const Matrix3<T> m = q.to_matrix();
  for (std::size_t i = 0; i < n; ++i) out[i] = m * p[i];
}

}  // namespace hamilton::batch

namespace hamilton::detail {
// batch::rotate over any views (detail::view_of), with the arithmetic of the
// span overload above, so the results are the same bit for bit.
template <class T, class P, class O>
constexpr void rotate_points(const UnitQuaternion<T>& q, const P& p, const O& out) noexcept {
  const std::size_t n = std::min(p.size(), out.size());
  if (n < batch::rotate_matrix_threshold) {
    for (std::size_t i = 0; i < n; ++i) detail::store(out, i, q.rotate(p[i]));
    return;
  }
  const Matrix3<T> m = q.to_matrix();
  for (std::size_t i = 0; i < n; ++i) detail::store(out, i, m * p[i]);
}
}  // namespace hamilton::detail

namespace hamilton::batch {

/// batch::rotate over any containers of points (docs/reference.md, "Containers"):
/// contiguous ranges of Vector3 or of Eigen 3-vectors (std::vector, std::array,
/// std::span), or Eigen matrices of 3 rows (Matrix3Xd, a Map or Ref of one, a block),
/// read and written where they are, without a copy. The scalar is q's. The same results,
/// bit for bit, as the span overload; out may be p.
template <class T, class P, class O>
requires detail::Points<const P> && detail::WritablePoints<std::remove_reference_t<O>> &&
    std::is_same_v<detail::container_scalar_t<P>, T> &&
    std::is_same_v<detail::container_scalar_t<std::remove_reference_t<O>>, T>
constexpr void rotate(const UnitQuaternion<T>& q, const P& p, O&& out) noexcept {
  detail::rotate_points(q, detail::view_of(p), detail::view_of(out));
}

/// p[i] = q rotating p[i], in place, for any writable container of points (as above):
/// batch::rotate(q, P) rotates the columns of an Eigen Matrix3Xd P where they are.
template <class T, class P>
requires detail::WritablePoints<std::remove_reference_t<P>> &&
    std::is_same_v<detail::container_scalar_t<std::remove_reference_t<P>>, T>
constexpr void rotate(const UnitQuaternion<T>& q, P&& p) noexcept {
  const auto v = detail::view_of(p);
  detail::rotate_points(q, v, v);
}

/// out[i] = hamilton::slerp(a[i], b[i], t[i]) for every i, vectorised across i (see the
/// top of this header). The four spans should have the same length; only the common
/// (shortest) length is processed, the rest of out is left as it was. out may alias a or b element
/// for element (out.data() == a.data()), not with an offset.
template <class T>
constexpr void slerp(std::span<const UnitQuaternion<T>> a, std::span<const UnitQuaternion<T>> b,
                     std::span<const T> t, std::span<UnitQuaternion<T>> out) noexcept {
  const std::size_t n = std::min({a.size(), b.size(), t.size(), out.size()});
  std::size_t i = 0;
#if HAMILTON_SIMD
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (!std::is_constant_evaluated()) {
      constexpr std::size_t W = detail::Pack<T>::width;
      for (; i + W <= n; i += W)
        detail::slerp_lanes(a.data() + i, b.data() + i, t.data() + i, out.data() + i);
    }
  }
#endif
  for (; i < n; ++i) out[i] = hamilton::slerp(a[i], b[i], t[i]);
}

}  // namespace hamilton::batch

namespace hamilton::detail {
// batch::slerp over any views: the lanes through each element's own address
// (slerp_lanes_at), the rest by hamilton::slerp; the same results as the span overload.
template <class T, class A, class B, class O>
void slerp_views(const A& a, const B& b, std::span<const T> t, const O& out) noexcept {
  const std::size_t n = std::min({a.size(), b.size(), t.size(), out.size()});
  std::size_t i = 0;
#if HAMILTON_SIMD
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    using detail::lane_address;
    constexpr std::size_t W = detail::Pack<T>::width;
    for (; i + W <= n; i += W) {
      const void* pa[W];
      const void* pb[W];
      void* po[W];
      for (std::size_t l = 0; l < W; ++l) {
        pa[l] = lane_address(a, i + l);
        pb[l] = lane_address(b, i + l);
        po[l] = lane_address(out, i + l);
      }
      detail::slerp_lanes_at<T>(pa, pb, t.data() + i, po);
    }
  }
#endif
  for (; i < n; ++i) detail::store(out, i, hamilton::slerp(a[i], b[i], t[i]));
}
}  // namespace hamilton::detail

namespace hamilton::batch {

/// batch::slerp over any containers of rotations (docs/reference.md, "Containers"):
/// contiguous ranges of UnitQuaternion or of Eigen::Quaternion (taken as unit, as stored:
/// not renormalised), or Eigen matrices of 4 rows (x, y, z, w). The scalar is a's. The
/// same results, bit for bit, as the span overload; out may alias a or b element for
/// element.
template <class A, class B, class O>
requires detail::Rotations<const A> && detail::Rotations<const B> &&
    detail::WritableRotations<std::remove_reference_t<O>> &&
    std::is_same_v<detail::container_scalar_t<A>, detail::container_scalar_t<B>> &&
    std::is_same_v<detail::container_scalar_t<A>,
                   detail::container_scalar_t<std::remove_reference_t<O>>>
void slerp(const A& a, const B& b,
           std::type_identity_t<std::span<const detail::container_scalar_t<A>>> t,
           O&& out) noexcept {
  detail::slerp_views(detail::view_of(a), detail::view_of(b), t, detail::view_of(out));
}

}  // namespace hamilton::batch

#endif  // HAMILTON_BATCH_HPP
