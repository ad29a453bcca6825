#pragma once
// Fixed-point values on Verilated ports. A port of up to 64 bits is an
// unsigned integer of 8 to 64 bits holding the bit pattern; a wider one is a
// VlWide<N>, N 32-bit words indexable from the least significant. A flat bus
// carries several fields side by side; a field is `bits` wide (1 to 64) at a
// bit offset counted from the port's LSB (bit 0), and may straddle words.
// These convert between a field's pattern and the signed or unsigned raw value
// of the datapath.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace bm::tb {

inline std::uint64_t low_bits_mask(int bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

namespace detail {

[[noreturn]] inline void throw_field_outside(int offset, int bits, int port_bits) {
  throw std::out_of_range("port field of " + std::to_string(bits) + " bits at bit " +
                          std::to_string(offset) + " does not fit a " + std::to_string(port_bits) +
                          "-bit port");
}

// A field outside the port would write past a VlWide's words or shift an
// integer by its width or more. The test stays inline, so the compiler sees
// that the accesses after it are in bounds.
template <class Port>
void check_field(int offset, int bits) {
  constexpr int port_bits = static_cast<int>(8 * sizeof(Port));
  if (bits < 1 || bits > 64 || offset < 0 || offset > port_bits - bits) {
    throw_field_outside(offset, bits, port_bits);
  }
}

}  // namespace detail

// Sets the field to the low `bits` bits of value's two's complement pattern;
// the other bits of the port keep their value.
template <class Port>
void put_bits(Port& port, int offset, int bits, std::int64_t value) {
  detail::check_field<Port>(offset, bits);
  const std::uint64_t v = static_cast<std::uint64_t>(value) & low_bits_mask(bits);
  if constexpr (std::is_integral_v<Port>) {
    const std::uint64_t mask = low_bits_mask(bits) << offset;
    port = static_cast<Port>((static_cast<std::uint64_t>(port) & ~mask) | (v << offset));
  } else {
    static_assert(sizeof(port[0]) == 4, "a wide port is indexed in 32-bit words");
    for (int done = 0; done < bits;) {
      const int lsb = (offset + done) % 32;
      const int n = std::min(bits - done, 32 - lsb);
      const std::uint64_t mask = low_bits_mask(n) << lsb;
      auto& word = port[static_cast<std::size_t>((offset + done) / 32)];
      word = static_cast<std::remove_reference_t<decltype(word)>>(
          (static_cast<std::uint64_t>(word) & ~mask) | (((v >> done) << lsb) & mask));
      done += n;
    }
  }
}

// The field's pattern as a non-negative number (for 64 bits, the pattern
// itself).
template <class Port>
std::int64_t unsigned_bits(const Port& port, int offset, int bits) {
  detail::check_field<Port>(offset, bits);
  std::uint64_t v = 0;
  if constexpr (std::is_integral_v<Port>) {
    v = static_cast<std::uint64_t>(port) >> offset;
  } else {
    static_assert(sizeof(port[0]) == 4, "a wide port is indexed in 32-bit words");
    for (int done = 0; done < bits;) {
      const int lsb = (offset + done) % 32;
      const int n = std::min(bits - done, 32 - lsb);
      const std::uint64_t word = port[static_cast<std::size_t>((offset + done) / 32)];
      v |= ((word >> lsb) & low_bits_mask(n)) << done;
      done += n;
    }
  }
  return static_cast<std::int64_t>(v & low_bits_mask(bits));
}

// The field's pattern read as two's complement.
template <class Port>
std::int64_t signed_bits(const Port& port, int offset, int bits) {
  std::uint64_t v = static_cast<std::uint64_t>(unsigned_bits(port, offset, bits));
  if (((v >> (bits - 1)) & 1) != 0) v |= ~low_bits_mask(bits);
  return static_cast<std::int64_t>(v);
}

// Field `index` of a bus of equal fields of `bits` bits each, field 0 at the
// LSB (the layouts are in each unit's header).
template <class Port>
void put_field(Port& port, int index, int bits, std::int64_t value) {
  put_bits(port, index * bits, bits, value);
}

template <class Port>
std::int64_t signed_field(const Port& port, int index, int bits) {
  return signed_bits(port, index * bits, bits);
}

// An integer port that carries one value of `bits` bits: the whole port is
// written, so its bits above the value are cleared.
template <class Port>
void put_port(Port& port, std::int64_t value, int bits) {
  static_assert(std::is_integral_v<Port>, "put_port writes an integer port; see put_bits");
  port = Port{};
  put_bits(port, 0, bits, value);
}

template <class Port>
std::int64_t unsigned_port(Port port, int bits) {
  return unsigned_bits(port, 0, bits);
}

template <class Port>
std::int64_t signed_port(Port port, int bits) {
  return signed_bits(port, 0, bits);
}

}  // namespace bm::tb
