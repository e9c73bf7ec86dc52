// SPDX-License-Identifier: MIT
// hamilton/config.hpp - HAMILTON_ASSERT, the one check of documented preconditions, and
// HAMILTON_HOST_DEVICE, the mark of the functions CUDA device code may call.
//
// HAMILTON_ASSERT(condition, message) checks a precondition that hamilton documents (an
// index below the dimension, non-negative weights, ...). The default follows assert(): it
// is active unless NDEBUG is defined, and a failed check in constant evaluation makes the
// expression non-constant (a compile-time error). At run time a failed check prints
// "hamilton: <file>:<line>: <message>" (the message's text) to stderr and calls
// std::abort; in CUDA device code it traps. Define HAMILTON_ASSERT before including
// any hamilton header to route failures elsewhere (your own handler, a log, or nothing:
// `#define HAMILTON_ASSERT(c, m) ((void)0)`); the macro must be an expression of type void.
//
// Whether or not the check is active, every function continues with a defined result
// after a failed precondition (documented with the function): release builds never have
// undefined behaviour from hamilton's own code.
#ifndef HAMILTON_CONFIG_HPP
#define HAMILTON_CONFIG_HPP

#ifndef HAMILTON_ASSERT
#ifdef NDEBUG
#define HAMILTON_ASSERT(condition, message) static_cast<void>(0)
#else
#include <cstdio>
#include <cstdlib>
#define HAMILTON_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)       \
               : ::hamilton::detail::assert_failed(__FILE__, __LINE__, (message)))
#define HAMILTON_DETAIL_DEFAULT_ASSERT 1
#endif
#endif

// HAMILTON_HOST_DEVICE marks the constexpr core (scalar math, vectors, matrices,
// quaternions, Euler angles, interpolation, 2-D rotations, rigid transforms) as callable
// from both host and device code when compiled by nvcc; it expands to nothing elsewhere
// (HIP is not supported: its device pass is not told apart in math.hpp). Conversions to and from
// Eigen types, io.hpp, batch.hpp and orthonormalize.hpp stay host-only. Define it before including
// hamilton to override.
#ifndef HAMILTON_HOST_DEVICE
#if defined(__CUDACC__)
#define HAMILTON_HOST_DEVICE __host__ __device__
#else
#define HAMILTON_HOST_DEVICE
#endif
#endif

#include <cstddef>

namespace hamilton::detail {
#if defined(HAMILTON_DETAIL_DEFAULT_ASSERT)
// The failure branch of the default HAMILTON_ASSERT: "hamilton: <file>:<line>: <message>"
// on stderr, then std::abort (as assert, but with the message's text, which may be a
// variable). Not constexpr, so a failed check in constant evaluation makes the expression
// non-constant. In CUDA device code it traps (device code has no stderr).
#if defined(__GNUC__)
[[gnu::cold, gnu::noinline]]
#endif
[[noreturn]] HAMILTON_HOST_DEVICE inline void
assert_failed(const char* file, int line, const char* message) noexcept {
#if defined(__CUDA_ARCH__)
  static_cast<void>(file);
  static_cast<void>(line);
  static_cast<void>(message);
  __trap();
#else
  std::fprintf(stderr, "hamilton: %s:%d: %s\n", file, line, message);
  std::abort();
#endif
}
#endif

// An index checked against the dimension N: HAMILTON_ASSERT with the caller's message,
// then the index itself or, past the end, the last one (the defined result).
template <std::size_t N>
HAMILTON_HOST_DEVICE constexpr std::size_t checked_index(std::size_t i,
                                                         const char* message) noexcept {
  HAMILTON_ASSERT(i < N, message);
  static_cast<void>(message);  // unused when the check is compiled out
  return i < N ? i : N - 1;
}
}  // namespace hamilton::detail

#endif  // HAMILTON_CONFIG_HPP
