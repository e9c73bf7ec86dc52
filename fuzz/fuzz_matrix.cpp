// from_matrix on any nine entries: a finite matrix gives a unit quaternion, the zero
// matrix the identity, NaN or inf entries all NaN; a matrix made from a rotation (scaled
// by any positive power of two, or negated) gives that rotation back.
#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  using hamilton::Matrix3;
  using U = hamilton::UnitQuaternion<T>;
  Matrix3<T> m;
  bool finite = true, zero = true;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      m(r, c) = in.scalar<T>();
      finite = finite && std::isfinite(m(r, c));
      zero = zero && m(r, c) == T(0);
    }
  }
  const U q = U::from_matrix(m);
  if (!finite) {
    FUZZ_CHECK(fuzz::all_nan(q), 0);
  } else if (zero) {
    FUZZ_CHECK(q == U::identity(), 0);
  } else {
    FUZZ_CHECK(fuzz::finite(q), 0);
    FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
  }
  // A rotation from four decoded components, to a matrix, scaled by 2^k, maybe negated.
  const hamilton::Quaternion<T> raw = fuzz::quaternion<T>(in);
  const U r(raw);
  if (!fuzz::finite(r)) return;
  const int k = static_cast<int>(in.get<std::int8_t>()) % (sizeof(T) == 4 ? 60 : 500);
  Matrix3<T> rm = r.to_matrix();
  const T s = std::ldexp(T(1), k) * (in.get<std::uint8_t>() & 1 ? T(-1) : T(1));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) rm(i, j) *= s;
  const U back = U::from_matrix(rm);
  // to_matrix rounds each entry (a few eps); scaling by a power of two is exact unless
  // it reaches the subnormals, where precision goes: skip those.
  if (std::fabs(s) < T(1) &&
      std::fabs(s) < std::numeric_limits<T>::min() / std::numeric_limits<T>::epsilon() * 64)
    return;
  const long double angle = fuzz::angle_between(back, r);
  FUZZ_CHECK(angle <= 16 * std::numeric_limits<T>::epsilon(), angle);
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
