#pragma once
// Binary angles: an angle of `bits` bits counts the full circle as 2^bits, so
// two's-complement wrap-around is the wrap at +-pi, and a difference of two
// angles taken modulo 2^bits is the shortest signed arc between them.
#include <cstdint>

namespace bm::model {

// v modulo 2^bits, as a signed value in [-2^(bits-1), 2^(bits-1)). Inline:
// A1, A3 and L2 call it per fragment.
inline std::int64_t wrap_angle(std::int64_t v, int bits) {
  const int unused = 64 - bits;
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << unused) >> unused;
}

// Conversions for host tools and tests; the datapath never calls them.
double angle_to_radians(std::int64_t angle, int bits);
// Nearest binary angle, wrapped.
std::int64_t radians_to_angle(double radians, int bits);

}  // namespace bm::model
