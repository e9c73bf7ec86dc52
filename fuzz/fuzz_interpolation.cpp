// slerp, nlerp and average on any inputs: unit quaternions in (normalised from decoded
// components) and a finite t give a unit result; t = 0 and t = 1 give the ends; the
// average of up to eight rotations with non-negative weights is unit.
#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  using U = hamilton::UnitQuaternion<T>;
  const auto next = [&in] { return fuzz::quaternion<T>(in).normalized(); };
  const U a = next(), b = next();
  const T t = in.scalar<T>();
  const U s = hamilton::slerp(a, b, t);
  if (fuzz::finite(a) && fuzz::finite(b) && std::isfinite(t)) {
    FUZZ_CHECK(fuzz::finite(s), 0);
    FUZZ_CHECK(fuzz::norm_error(s) <= 8, fuzz::norm_error(s));
    FUZZ_CHECK(hamilton::slerp(a, b, T(0)) == a, 0);
    const U e = hamilton::slerp(a, b, T(1));
    FUZZ_CHECK(e == b || e == -b, 0);
    if (!(t < T(0) || t > T(1))) {
      const U n = hamilton::nlerp(a, b, t);
      FUZZ_CHECK(fuzz::norm_error(n) <= 8, fuzz::norm_error(n));
    }
  }
  U qs[8];
  T ws[8];
  const std::size_t count = in.get<std::uint8_t>() % 9;
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    qs[i] = next();
    ws[i] = std::fabs(in.scalar<T>());
    ok = ok && fuzz::finite(qs[i]) && std::isfinite(ws[i]);
  }
  if (!ok) return;
  const U avg = hamilton::average<T>(std::span<const U>(qs, count), std::span<const T>(ws, count));
  FUZZ_CHECK(fuzz::finite(avg), 0);
  FUZZ_CHECK(fuzz::norm_error(avg) <= 16, fuzz::norm_error(avg));
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
