#pragma once
// Fixed-point numbers of the datapath: a raw two's-complement integer plus a
// format that says where the binary point is. The semantics are SystemC's
// sc_fix / sc_ufix (word length W, integer word length I, quantization mode,
// overflow mode), so SystemC can serve as the test oracle; the arithmetic is
// plain int64 so the datapath runs at integer speed.
//
// Formats come from the parameter file at run time, hence no template type.
// Every narrowing names its rounding and its overflow mode; nothing falls
// back to a default.
//
// Value of a Fixed: raw * 2^-frac, with frac = width - int_bits.
#include <algorithm>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace bm::model {

// SC_TRN (toward -inf), SC_RND (nearest, ties toward +inf), SC_RND_CONV
// (nearest, ties to even).
enum class Rounding { kTruncate, kRoundHalfUp, kConvergent };
// SC_WRAP with n_bits 0 (two's complement, modulo 2^W for unsigned) and SC_SAT.
enum class Overflow { kWrap, kSaturate };

std::string to_string(Rounding r);
std::string to_string(Overflow o);
std::optional<Rounding> parse_rounding(const std::string& name);  // "truncate", ...
std::optional<Overflow> parse_overflow(const std::string& name);  // "wrap", "saturate"

// Two below int64: raw values of any valid format lie in (-2^62, 2^62), so the
// sum or difference of two of them cannot overflow int64 and can be fitted
// (wrapped or saturated) afterwards, which is how accumulators are written.
inline constexpr int kMaxWidth = 62;
// SystemC accepts any int_bits; this bound is far beyond any datapath and
// keeps every shift count, every frac difference and every double in
// lsb()/max_value() far from int and double limits.
inline constexpr int kMaxIntBitsMagnitude = 512;

// sc_fixed<W, I> (signed) or sc_ufixed<W, I> (unsigned). int_bits counts the
// sign bit of a signed format; it may be <= 0 (every value below 2^int_bits in
// magnitude, frac > width) or > width (an LSB above 1, frac < 0).
struct Format {
  int width = 16;
  int int_bits = 1;
  bool is_signed = true;

  constexpr int frac() const { return width - int_bits; }
  // The raw range; the format must be valid (see is_valid).
  constexpr std::int64_t max_raw() const {
    return is_signed ? (std::int64_t{1} << (width - 1)) - 1 : (std::int64_t{1} << width) - 1;
  }
  constexpr std::int64_t min_raw() const {
    return is_signed ? -(std::int64_t{1} << (width - 1)) : 0;
  }
  double lsb() const;        // 2^-frac, exact
  double max_value() const;  // nearest double to max_raw * lsb (exact up to 53 bits)
  double min_value() const;  // exact
};

constexpr bool is_valid(const Format& f) {
  return f.width >= 1 && f.width <= kMaxWidth && f.int_bits >= -kMaxIntBitsMagnitude &&
         f.int_bits <= kMaxIntBitsMagnitude;
}
// Throws std::invalid_argument naming the format and the violated bound.
void validate(const Format& f);

// Both throw std::invalid_argument for an invalid format.
Format signed_format(int width, int int_bits);
Format unsigned_format(int width, int int_bits);

constexpr bool operator==(const Format& a, const Format& b) {
  return a.width == b.width && a.int_bits == b.int_bits && a.is_signed == b.is_signed;
}
constexpr bool operator!=(const Format& a, const Format& b) { return !(a == b); }

// "s2.14": signedness, integer bits (sign included), '.', fraction bits; the
// width is their sum. Negative counts keep their minus sign ("u-3.8" is 5 bits
// wide, "s20.-4" is 16 bits wide with an LSB of 16).
std::string to_string(const Format& f);
// Inverse of to_string; nullopt for malformed text or an invalid format.
std::optional<Format> parse_format(const std::string& text);

constexpr bool in_range(std::int64_t raw, const Format& f) {
  return raw >= f.min_raw() && raw <= f.max_raw();
}

struct Fixed {
  std::int64_t raw = 0;
  Format format;

  // Nearest double (exact while raw has at most 53 significant bits).
  double to_double() const;
};

constexpr bool operator==(const Fixed& a, const Fixed& b) {
  return a.raw == b.raw && a.format == b.format;
}
constexpr bool operator!=(const Fixed& a, const Fixed& b) { return !(a == b); }

std::string to_string(const Fixed& x);  // "-0.25 (s2.14 raw -4096)"
std::ostream& operator<<(std::ostream& os, const Format& f);
std::ostream& operator<<(std::ostream& os, const Fixed& x);

namespace detail {
// Out of line so that the inline hot path carries no string building.
[[noreturn]] void throw_negative_shift(int shift);
[[noreturn]] void throw_invalid_format(const Format& f);
// Shifting the bit pattern, not the value: a left shift of a negative int64
// is undefined before C++20.
constexpr std::int64_t shift_left_bits(std::int64_t raw, int shift) {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(raw) << shift);
}
}  // namespace detail

// The hot-path primitives below rely on >> of a negative int64 being an
// arithmetic (flooring) shift and on uint64 -> int64 conversion being modular:
// implementation-defined before C++20, guaranteed by GCC and Clang.
static_assert((std::int64_t{-5} >> 1) == -3, "arithmetic right shift required");

// raw / 2^shift rounded per r, exact for every int64 raw and every shift >= 0
// (std::invalid_argument for shift < 0). The quotient is floored and the
// discarded bits are compared with one half as an unsigned remainder, so
// nothing is ever added to raw and nothing can overflow.
inline std::int64_t shift_right_rounded(std::int64_t raw, int shift, Rounding r) {
  if (shift <= 0) {
    if (shift < 0) detail::throw_negative_shift(shift);
    return raw;
  }
  if (shift >= 64) {
    // |raw / 2^shift| <= 1/2 with equality only for INT64_MIN >> 64, which
    // both nearest modes send to 0 (ties up, and 0 is even).
    return (r == Rounding::kTruncate && raw < 0) ? -1 : 0;
  }
  const std::int64_t floor_q = raw >> shift;  // at most INT64_MAX / 2, so +1 is safe
  const std::uint64_t rem = static_cast<std::uint64_t>(raw) & ((std::uint64_t{1} << shift) - 1);
  const std::uint64_t half = std::uint64_t{1} << (shift - 1);
  // The round-up decisions as comparisons, not as || of branches: the
  // discarded bits are data, so a branch on them is mispredicted often.
  // Convergent: rem > half, or rem == half with an odd quotient, is
  // rem + odd > half (rem < 2 half, so the sum cannot wrap).
  switch (r) {
    case Rounding::kTruncate:
      return floor_q;
    case Rounding::kRoundHalfUp:
      return floor_q + static_cast<std::int64_t>(rem >= half);
    case Rounding::kConvergent:
      return floor_q +
             static_cast<std::int64_t>(rem + (static_cast<std::uint64_t>(floor_q) & 1) > half);
  }
  return floor_q;
}

// raw wrapped (modulo 2^width, read back as signed or unsigned) or saturated
// into f's raw range. *overflowed is sticky: set to true when raw was out of
// range and left alone otherwise, so one flag can collect a chain of
// narrowings. std::invalid_argument for an invalid format.
inline std::int64_t fit(std::int64_t raw, const Format& f, Overflow o, bool* overflowed = nullptr) {
  if (!is_valid(f)) detail::throw_invalid_format(f);
  const std::int64_t hi = f.max_raw();
  const std::int64_t lo = f.min_raw();
  if (raw >= lo && raw <= hi) return raw;
  if (overflowed != nullptr) *overflowed = true;
  if (o == Overflow::kSaturate) return raw < lo ? lo : hi;
  if (f.is_signed) {
    const int unused = 64 - f.width;
    return detail::shift_left_bits(raw, unused) >> unused;
  }
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(raw) &
                                   static_cast<std::uint64_t>(hi));
}

// raw * 2^-from_frac re-expressed with to_frac fraction bits, without range
// handling: an exact left shift or a rounded right shift (DATAPATH.md's
// align()). For the datapath's own narrowings, whose ranges are proven.
inline std::int64_t align_fraction(std::int64_t raw, int from_frac, int to_frac, Rounding r) {
  return to_frac >= from_frac ? raw * (std::int64_t{1} << (to_frac - from_frac))
                              : shift_right_rounded(raw, from_frac - to_frac, r);
}

// The value raw * 2^-from_frac requantized to `to`: the binary point is
// aligned by an exact left shift or by a rounded right shift, then the result
// is fitted. Quantization happens before overflow handling, as in SystemC.
// Overflow detection on a left shift happens before shifting, so a shift of
// any size is exact.
inline std::int64_t quantize_raw(std::int64_t raw, int from_frac, const Format& to, Rounding r,
                                 Overflow o, bool* overflowed = nullptr) {
  if (!is_valid(to)) detail::throw_invalid_format(to);
  const int shift = to.frac() - from_frac;
  if (shift <= 0) return fit(shift_right_rounded(raw, -shift, r), to, o, overflowed);
  // raw * 2^shift fits iff raw lies in [ceil(min / 2^shift), floor(max / 2^shift)];
  // -min_raw() is at most 2^61, so the negation is safe.
  const int s = shift < 63 ? shift : 63;
  const std::int64_t hi = to.max_raw() >> s;
  const std::int64_t lo = -((-to.min_raw()) >> s);
  if (raw >= lo && raw <= hi) {
    // From 63 bits on only raw 0 fits, and a shift by 64 or more is undefined.
    return shift >= 63 ? 0 : detail::shift_left_bits(raw, shift);
  }
  if (overflowed != nullptr) *overflowed = true;
  if (o == Overflow::kSaturate) return raw < lo ? to.min_raw() : to.max_raw();
  // Wrapping keeps the low `width` bits; with shift >= 64 > width none of
  // raw's bits land there. Below 64 the shift is modulo 2^64, which wrapping
  // to at most 62 bits cannot tell apart from the exact product.
  if (shift >= 64) return 0;
  return fit(detail::shift_left_bits(raw, shift), to, Overflow::kWrap);
}

// quantize_raw on a Fixed; throws std::invalid_argument for an invalid format
// on either side. x.raw need not lie in x.format's range.
inline Fixed quantize(Fixed x, const Format& to, Rounding r, Overflow o,
                      bool* overflowed = nullptr) {
  if (!is_valid(x.format)) detail::throw_invalid_format(x.format);
  return Fixed{quantize_raw(x.raw, x.format.frac(), to, r, o, overflowed), to};
}

// The exact value of x (a double is an integer times a power of two) rounded
// once, per r, then fitted per o: no intermediate floating-point product that
// could round twice. Throws std::invalid_argument for NaN, for an infinity
// with kWrap (it has no residue), and for an invalid format; an infinity with
// kSaturate saturates and overflows.
Fixed from_double(double x, const Format& f, Rounding r, Overflow o, bool* overflowed = nullptr);

// Exact operations. The result format holds every result of the operand
// formats exactly (operands' raw values must lie in their formats' ranges):
//   add: frac = max(fa, fb); signed if either operand is. Unsigned result:
//        I = max(Ia, Ib) + 1. Signed result: I = max(I'a, I'b) + 1, where
//        I' = I for a signed operand and I + 1 for an unsigned one (the bits
//        it needs once it has a sign bit).
//   sub: always signed; frac = max(fa, fb); I = max(Ia, Ib) + 1 when both
//        operands are unsigned (the difference lies in (-2^Ib, 2^Ia)),
//        otherwise max(I'a, I'b) + 1 as for add.
//   mul: frac = fa + fb, I = Ia + Ib, so width = wa + wb; signed if either
//        operand is.
//   negate: always signed; same frac, I + 1 (-min of a signed format and
//        -max of an unsigned one both need the extra bit).
// Throws std::invalid_argument when that format would be wider than
// kMaxWidth, when an operand's format is invalid or when an operand's raw
// value lies outside its format. Inline, like the primitives: out of line,
// every 24-byte Fixed travels through memory and the loop stalls on it.
Fixed add(Fixed a, Fixed b);
Fixed sub(Fixed a, Fixed b);
Fixed mul(Fixed a, Fixed b);
Fixed negate(Fixed a);

namespace detail {
[[noreturn]] void throw_operand_out_of_range(const Fixed& x, const char* op);
[[noreturn]] void throw_no_exact_format(const Format& f, const char* op);

inline void require_operand(const Fixed& x, const char* op) {
  if (!is_valid(x.format)) throw_invalid_format(x.format);
  if (!in_range(x.raw, x.format)) throw_operand_out_of_range(x, op);
}

inline Format exact_format(int int_bits, int frac, bool is_signed, const char* op) {
  const Format f{int_bits + frac, int_bits, is_signed};
  if (!is_valid(f)) throw_no_exact_format(f, op);
  return f;
}

// Integer bits an operand needs inside a signed result: an unsigned value
// with I integer bits needs one more once a sign bit is added.
constexpr int signed_int_bits(const Format& f) { return f.is_signed ? f.int_bits : f.int_bits + 1; }

// Exact because the result format, at least as wide as x's format plus the
// shift, has been checked to fit in kMaxWidth bits.
constexpr std::int64_t align(const Fixed& x, int to_frac) {
  return shift_left_bits(x.raw, to_frac - x.format.frac());
}
}  // namespace detail

inline Fixed add(Fixed a, Fixed b) {
  detail::require_operand(a, "add");
  detail::require_operand(b, "add");
  const int frac = std::max(a.format.frac(), b.format.frac());
  const bool is_signed = a.format.is_signed || b.format.is_signed;
  const int int_bits =
      is_signed ? std::max(detail::signed_int_bits(a.format), detail::signed_int_bits(b.format)) + 1
                : std::max(a.format.int_bits, b.format.int_bits) + 1;
  const Format f = detail::exact_format(int_bits, frac, is_signed, "add");
  return Fixed{detail::align(a, frac) + detail::align(b, frac), f};
}

inline Fixed sub(Fixed a, Fixed b) {
  detail::require_operand(a, "sub");
  detail::require_operand(b, "sub");
  const int frac = std::max(a.format.frac(), b.format.frac());
  const bool both_unsigned = !a.format.is_signed && !b.format.is_signed;
  const int int_bits =
      both_unsigned
          ? std::max(a.format.int_bits, b.format.int_bits) + 1
          : std::max(detail::signed_int_bits(a.format), detail::signed_int_bits(b.format)) + 1;
  const Format f = detail::exact_format(int_bits, frac, true, "sub");
  return Fixed{detail::align(a, frac) - detail::align(b, frac), f};
}

inline Fixed mul(Fixed a, Fixed b) {
  detail::require_operand(a, "mul");
  detail::require_operand(b, "mul");
  const Format f =
      detail::exact_format(a.format.int_bits + b.format.int_bits, a.format.frac() + b.format.frac(),
                           a.format.is_signed || b.format.is_signed, "mul");
  // |a.raw| <= 2^wa and |b.raw| <= 2^wb with wa + wb <= 62: no overflow.
  return Fixed{a.raw * b.raw, f};
}

inline Fixed negate(Fixed a) {
  detail::require_operand(a, "negate");
  const Format f = detail::exact_format(a.format.int_bits + 1, a.format.frac(), true, "negate");
  return Fixed{-a.raw, f};
}

}  // namespace bm::model
