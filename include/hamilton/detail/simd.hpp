// SPDX-License-Identifier: MIT
// hamilton/detail/simd.hpp - the SIMD building blocks of hamilton/batch.hpp: GCC/Clang
// vector extensions on x86 with SSE2 or later and on 64-bit ARM (NEON, always present there).
// HAMILTON_SIMD is 0 elsewhere, under nvcc
// (whose front end rejects the casts between vector types), and when HAMILTON_NO_SIMD is
// defined.
#ifndef HAMILTON_DETAIL_SIMD_HPP
#define HAMILTON_DETAIL_SIMD_HPP

#include <cstddef>

#if !defined(HAMILTON_NO_SIMD) && !defined(__CUDACC__) && \
    (defined(__GNUC__) || defined(__clang__)) &&          \
    (((defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__)) || defined(__aarch64__))
#define HAMILTON_SIMD 1
#else
#define HAMILTON_SIMD 0
#endif

namespace hamilton::detail {

#if HAMILTON_SIMD
// Element-wise operators, scalar operands broadcast.
template <class T, std::size_t N>
struct VecOf {
  // NOLINTNEXTLINE(modernize-use-using): the attribute needs the typedef form.
  typedef T type __attribute__((vector_size(N * sizeof(T))));
};
template <class T, std::size_t N>
using Vec = typename VecOf<T, N>::type;
#endif

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_SIMD_HPP
