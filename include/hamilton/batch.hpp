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
// 4 doubles. Where no such instructions are known (other architectures, or with
// HAMILTON_NO_SIMD defined) and in constant evaluation, the loops call the per-element
// functions.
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

#include "hamilton/detail/kernels.hpp"
#include "hamilton/detail/simd.hpp"
#include "hamilton/detail/slerp_kernel.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/unit_quaternion.hpp"

namespace hamilton {

namespace detail {

#if HAMILTON_SIMD

// One SIMD register of T and its integer mask type, the one operation the extensions do
// not provide, the square root (sqrtps/sqrtpd: correctly rounded, as std::sqrt), and the
// transposition between `width` quaternions in storage order and one register per
// component (c[0] the x components, ..., c[3] the w components). Floats use 4 lanes
// (SSE, also under AVX: the 8-lane transposition costs more than it gains here);
// doubles 2 (SSE2) or 4 (AVX).
template <class T>
struct Pack {
#if defined(__AVX__)
  static constexpr std::size_t width = 4;
#else
  static constexpr std::size_t width = sizeof(T) == sizeof(float) ? 4 : 2;
#endif
  using V = Vec<T, width>;
  using I = std::conditional_t<sizeof(T) == sizeof(int), int, long long>;
  using M = Vec<I, width>;
  static_assert(sizeof(I) == sizeof(T));

  // The compilers' builtins behind _mm_sqrt_ps/_pd and _mm256_sqrt_pd, which take these
  // vector types directly: <immintrin.h> (36 000 preprocessed lines) is not needed.
  static V sqrt(V v) noexcept {
    if constexpr (sizeof(T) == sizeof(float)) {
      return __builtin_ia32_sqrtps(v);
    } else {
#if defined(__AVX__)
      return __builtin_ia32_sqrtpd256(v);
#else
      return __builtin_ia32_sqrtpd(v);
#endif
    }
  }

  // With 4 lanes a 4 x 4 transposition (its own inverse); with 2 lanes each quaternion
  // fills two registers, (x, y) and (z, w).
  static void transpose(const V (&r)[4], V (&c)[4]) noexcept {
    if constexpr (width == 4) {
      const V t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 1, 5);  // x0 x1 y0 y1
      const V t1 = __builtin_shufflevector(r[2], r[3], 0, 4, 1, 5);  // x2 x3 y2 y3
      const V t2 = __builtin_shufflevector(r[0], r[1], 2, 6, 3, 7);  // z0 z1 w0 w1
      const V t3 = __builtin_shufflevector(r[2], r[3], 2, 6, 3, 7);  // z2 z3 w2 w3
      c[0] = __builtin_shufflevector(t0, t1, 0, 1, 4, 5);
      c[1] = __builtin_shufflevector(t0, t1, 2, 3, 6, 7);
      c[2] = __builtin_shufflevector(t2, t3, 0, 1, 4, 5);
      c[3] = __builtin_shufflevector(t2, t3, 2, 3, 6, 7);
    } else {  // r: x0 y0 | z0 w0 | x1 y1 | z1 w1
      c[0] = __builtin_shufflevector(r[0], r[2], 0, 2);
      c[1] = __builtin_shufflevector(r[0], r[2], 1, 3);
      c[2] = __builtin_shufflevector(r[1], r[3], 0, 2);
      c[3] = __builtin_shufflevector(r[1], r[3], 1, 3);
    }
  }
  static void untranspose(const V (&c)[4], V (&r)[4]) noexcept {
    if constexpr (width == 4) {
      transpose(c, r);
    } else {
      r[0] = __builtin_shufflevector(c[0], c[1], 0, 2);
      r[1] = __builtin_shufflevector(c[2], c[3], 0, 2);
      r[2] = __builtin_shufflevector(c[0], c[1], 1, 3);
      r[3] = __builtin_shufflevector(c[2], c[3], 1, 3);
    }
  }
  static void load(const void* p, V (&c)[4]) noexcept {
    V r[4];
    std::memcpy(r, p, sizeof r);
    transpose(r, c);
  }
  static void store(void* p, const V (&c)[4]) noexcept {
    V r[4];
    untranspose(c, r);
    std::memcpy(p, r, sizeof r);
  }
};

// SlerpPolys<T> broadcast to registers, at compile time.
template <class T>
struct SplatPolys {
  using V = typename Pack<T>::V;
  template <std::size_t N>
  static constexpr std::array<V, N> splat(const T (&c)[N]) noexcept {
    std::array<V, N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = V{} + c[i];
    return r;
  }
  decltype(splat(SlerpPolys<T>::atan)) atan = splat(SlerpPolys<T>::atan);
  decltype(splat(SlerpPolys<T>::sinc)) sinc = splat(SlerpPolys<T>::sinc);
  decltype(splat(SlerpPolys<T>::cos)) cos = splat(SlerpPolys<T>::cos);
};

// slerp(a[i], b[i], t[i]) for the `width` elements from i: slerp_poly_core, one element
// per lane. Lanes where that is not what slerp does (t not in (0, 1); |b' - a|^2 outside
// the range where slerp takes the plain norm, which covers zero, tiny, NaN and inf) are
// redone with slerp itself.
template <class T>
inline void slerp_lanes(const UnitQuaternion<T>* a, const UnitQuaternion<T>* b, const T* t,
                        UnitQuaternion<T>* out) noexcept {
  static_assert(sizeof(UnitQuaternion<T>) == 4 * sizeof(T) &&
                std::is_trivially_copyable_v<UnitQuaternion<T>>);
  using P = Pack<T>;
  using V = typename P::V;
  using M = typename P::M;
  static constexpr SplatPolys<T> tables{};
  // Read through a pointer the optimiser cannot see through (an empty asm, which emits no
  // instruction), so that GCC uses the tables as memory operands instead of rebuilding
  // each uniform constant from a scalar (movsd + unpcklpd per coefficient).
  const SplatPolys<T>* polys = &tables;
  __asm__("" : "+r"(polys));
  V av[4], bv[4], tv;
  P::load(a, av);
  P::load(b, bv);
  std::memcpy(&tv, t, sizeof tv);
  // The side of the double cover: b' = -b where a.b < 0 (dot()'s order), by flipping
  // sign bits.
  const V ab = av[3] * bv[3] + av[0] * bv[0] + av[1] * bv[1] + av[2] * bv[2];
  const M flip = (ab < T(0)) & (M{} + std::numeric_limits<typename P::I>::min());
  V dv[4];
  for (int i = 0; i < 4; ++i)
    dv[i] = reinterpret_cast<V>(reinterpret_cast<M>(bv[i]) ^ flip) - av[i];
  const V d2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2] + dv[3] * dv[3];  // as squared_norm()
  V q[4];
  slerp_poly_core<T>(av, dv, P::sqrt(d2), d2, tv, *polys, P::sqrt, q);
  P::store(out, q);
  // The rare lanes outside the kernel's domain, after the store (so that out may be a).
  const M ok = (tv > T(0)) & (tv < T(1)) & (d2 >= lowest_safe_squared_norm<T>()) &
               (d2 <= math::constants<T>::max());
  for (std::size_t l = 0; l < P::width; ++l) {
    if (ok[l] == 0) {
      out[l] =
          slerp(UnitQuaternion<T>::unchecked(Quaternion<T>{av[3][l], av[0][l], av[1][l], av[2][l]}),
                UnitQuaternion<T>::unchecked(Quaternion<T>{bv[3][l], bv[0][l], bv[1][l], bv[2][l]}),
                tv[l]);
    }
  }
}
#endif

// The SIMD width for structure-of-arrays loops: a whole register of T (8 floats or 4
// doubles with AVX, 4 or 2 with SSE2); 1 without SIMD.
template <class T>
inline constexpr std::size_t soa_width =
#if HAMILTON_SIMD && defined(__AVX__)
    (std::is_same_v<T, float> || std::is_same_v<T, double>) ? 32 / sizeof(T) : 1;
#elif HAMILTON_SIMD
    (std::is_same_v<T, float> || std::is_same_v<T, double>) ? 16 / sizeof(T) : 1;
#else
    1;
#endif

// Calls f.template operator()<U>(i) for i = 0, W, 2W, ... with U a register of W lanes of T,
// then for the remaining i one at a time with U = T (and for all i in constant evaluation).
template <class T, class F>
constexpr void soa_loop(std::size_t n, F&& f) {
  std::size_t i = 0;
#if HAMILTON_SIMD
  if constexpr (soa_width < T >> 1) {
    if (!std::is_constant_evaluated()) {
      constexpr std::size_t w = soa_width<T>;
      for (; i + w <= n; i += w) f.template operator()<Vec<T, w>>(i);
    }
  }
#endif
  for (; i < n; ++i) f.template operator()<T>(i);
}

// U from p[i] (U = T: the element; U a register: the lanes from i, unaligned).
template <class U, class T>
constexpr U soa_load(const T* p, std::size_t i) noexcept {
  if constexpr (std::is_same_v<U, std::remove_const_t<T>>) {
    return p[i];
  } else {
    U u;
    std::memcpy(&u, p + i, sizeof u);
    return u;
  }
}
template <class U, class T>
constexpr void soa_store(T* p, std::size_t i, const U& u) noexcept {
  if constexpr (std::is_same_v<U, T>) {
    p[i] = u;
  } else {
    std::memcpy(p + i, &u, sizeof u);
  }
}

}  // namespace detail

namespace batch {

/// A view of `size` quaternions held as four arrays of components (structure of arrays),
/// the layout in which products run at the full width of the vector registers. It does
/// not own the arrays; T may be const-qualified (a read-only view), and a view converts
/// to its read-only form. The arrays may be anything contiguous: four std::vectors, the
/// rows of an Eigen::Array<T, 4, Eigen::Dynamic, Eigen::RowMajor>, ...
template <class T>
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

}  // namespace batch

}  // namespace hamilton

#endif  // HAMILTON_BATCH_HPP
