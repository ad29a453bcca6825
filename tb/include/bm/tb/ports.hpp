#pragma once
// Fixed-point values on Verilated ports. A port of up to 64 bits is an
// unsigned integer of 8 to 64 bits holding the bit pattern; these convert
// between that pattern and the signed or unsigned raw value of the datapath.
#include <cstdint>

namespace bm::tb {

inline std::uint64_t low_bits_mask(int bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

// The low `bits` bits of value's two's complement pattern.
template <class Port>
void put_port(Port& port, std::int64_t value, int bits) {
  port = static_cast<Port>(static_cast<std::uint64_t>(value) & low_bits_mask(bits));
}

template <class Port>
std::int64_t unsigned_port(Port port, int bits) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(port) & low_bits_mask(bits));
}

template <class Port>
std::int64_t signed_port(Port port, int bits) {
  const std::uint64_t u = static_cast<std::uint64_t>(port) & low_bits_mask(bits);
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  return static_cast<std::int64_t>(u ^ sign) - static_cast<std::int64_t>(sign);
}

}  // namespace bm::tb
