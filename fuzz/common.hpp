// Shared by the fuzz targets: decoding raw bytes into inputs of every magnitude, and the
// check that reports a broken invariant (abort, which libFuzzer records as a finding).
#ifndef HAMILTON_FUZZ_COMMON_HPP
#define HAMILTON_FUZZ_COMMON_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <hamilton/hamilton.hpp>

namespace fuzz {

// Reads values from the input front to back; past the end it yields zeros. Every bit
// pattern is a value: NaN, infinities, denormals and 1e300 come as they are.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  template <class T>
  T get() {
    T v{};
    const std::size_t k = n_ < sizeof(T) ? n_ : sizeof(T);
    std::memcpy(&v, p_, k);
    p_ += k;
    n_ -= k;
    return v;
  }
  // A value of T chosen to cover the interesting magnitudes: a raw bit pattern, or a
  // "nice" value (small integer scaled by a power of two), by the low bit of a selector.
  template <class T>
  T scalar() {
    const auto sel = get<std::uint8_t>();
    if (sel & 1) return get<T>();
    const auto mant = static_cast<std::int16_t>(get<std::uint16_t>());
    const int exp = static_cast<int>(static_cast<std::int8_t>(get<std::uint8_t>())) %
                    (sizeof(T) == 4 ? 40 : 200);
    return std::ldexp(static_cast<T>(mant), exp - 8);
  }
  bool empty() const { return n_ == 0; }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

template <class T>
bool finite(const hamilton::Vector3<T>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
template <class T>
bool finite(const hamilton::UnitQuaternion<T>& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
         std::isfinite(q.z());
}
template <class T>
bool all_nan(const hamilton::UnitQuaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}
// | |q| - 1 | in units of eps, computed in long double.
template <class T>
long double norm_error(const hamilton::UnitQuaternion<T>& q) {
  const long double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return std::fabs(std::sqrt(w * w + x * x + y * y + z * z) - 1) /
         std::numeric_limits<T>::epsilon();
}
// The angle between two rotations, in long double (q and -q equal).
template <class T>
long double angle_between(const hamilton::UnitQuaternion<T>& a,
                          const hamilton::UnitQuaternion<T>& b) {
  const long double aw = a.w(), ax = a.x(), ay = a.y(), az = a.z();
  const long double bw = b.w(), bx = b.x(), by = b.y(), bz = b.z();
  // a^-1 b
  const long double w = aw * bw + ax * bx + ay * by + az * bz;
  const long double x = aw * bx - ax * bw - ay * bz + az * by;
  const long double y = aw * by + ax * bz - ay * bw - az * bx;
  const long double z = aw * bz - ax * by + ay * bx - az * bw;
  return 2 * std::atan2(std::sqrt(x * x + y * y + z * z), std::fabs(w));
}

// Four decoded components, as a quaternion (not normalised).
template <class T>
hamilton::Quaternion<T> quaternion(Bytes& in) {
  const T w = in.scalar<T>(), x = in.scalar<T>(), y = in.scalar<T>(), z = in.scalar<T>();
  return hamilton::Quaternion<T>(w, x, y, z);
}

[[noreturn]] inline void fail(const char* what, const char* file, int line, long double value) {
  std::fprintf(stderr, "%s:%d: invariant broken: %s (value %Lg)\n", file, line, what, value);
  std::abort();
}

}  // namespace fuzz

#define FUZZ_CHECK(condition, value)  \
  ((condition) ? static_cast<void>(0) \
               : ::fuzz::fail(#condition, __FILE__, __LINE__, static_cast<long double>(value)))

// The entry point: the first byte picks float or double, the rest goes to one<T>.
#define HAMILTON_FUZZ_ENTRY(one)                                                      \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    fuzz::Bytes in(data, size);                                                       \
    if (in.get<std::uint8_t>() & 1) {                                                 \
      one<float>(in);                                                                 \
    } else {                                                                          \
      one<double>(in);                                                                \
    }                                                                                 \
    return 0;                                                                         \
  }

#endif  // HAMILTON_FUZZ_COMMON_HPP
