// Euler angles, all 24 conventions, both ways: finite angles of any magnitude give a unit
// quaternion; to_euler of any unit quaternion gives finite angles whose rotation is the
// same (also at and near gimbal lock, which the decoder reaches with "nice" values).
#include "common.hpp"

namespace {
template <class T>
void one(fuzz::Bytes& in) {
  using hamilton::EulerAxes;
  using hamilton::EulerFrame;
  using U = hamilton::UnitQuaternion<T>;
  const auto seq = static_cast<EulerAxes>(in.get<std::uint8_t>() % 12);
  const auto frame = in.get<std::uint8_t>() & 1 ? EulerFrame::extrinsic : EulerFrame::intrinsic;
  const hamilton::Vector3<T> angles{in.scalar<T>(), in.scalar<T>(), in.scalar<T>()};
  const U q = from_euler<T>(angles, seq, frame);
  if (fuzz::finite(angles)) {
    FUZZ_CHECK(fuzz::finite(q), 0);
    FUZZ_CHECK(fuzz::norm_error(q) <= 4, fuzz::norm_error(q));
  }
  // Any rotation (four decoded components, normalised), and the one just made.
  const hamilton::Quaternion<T> raw = fuzz::quaternion<T>(in);
  for (const U& r : {U(raw), q}) {
    if (!fuzz::finite(r)) continue;
    const hamilton::Vector3<T> back = to_euler(r, seq, frame);
    FUZZ_CHECK(fuzz::finite(back), 0);
    const U again = from_euler<T>(back, seq, frame);
    const long double angle = fuzz::angle_between(again, r);
    FUZZ_CHECK(angle <= 32 * std::numeric_limits<T>::epsilon(), angle);
  }
}
}  // namespace

HAMILTON_FUZZ_ENTRY(one)
