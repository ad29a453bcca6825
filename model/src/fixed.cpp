#include "bm/model/fixed.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "bm/golden/enum_names.hpp"

namespace bm::model {

namespace {

using golden::name_of;
using golden::NameTable;
using golden::value_of;

constexpr NameTable<Rounding, 3> kRoundingNames{{{Rounding::kTruncate, "truncate"},
                                                 {Rounding::kRoundHalfUp, "round_half_up"},
                                                 {Rounding::kConvergent, "convergent"}}};
constexpr NameTable<Overflow, 2> kOverflowNames{
    {{Overflow::kWrap, "wrap"}, {Overflow::kSaturate, "saturate"}}};

// Integer bits an operand needs inside a signed result: an unsigned value
// with I integer bits needs one more once a sign bit is added.
int signed_int_bits(const Format& f) { return f.is_signed ? f.int_bits : f.int_bits + 1; }

void require_operand(const Fixed& x, const char* op) {
  validate(x.format);
  if (!in_range(x.raw, x.format)) {
    throw std::invalid_argument(std::string(op) + ": raw value " + std::to_string(x.raw) +
                                " lies outside format " + to_string(x.format));
  }
}

Format exact_format(int int_bits, int frac, bool is_signed, const char* op) {
  const Format f{int_bits + frac, int_bits, is_signed};
  if (f.width > kMaxWidth) {
    throw std::invalid_argument(std::string(op) + ": the exact result needs format " +
                                to_string(f) + ", " + std::to_string(f.width) +
                                " bits wide (at most " + std::to_string(kMaxWidth) + ")");
  }
  validate(f);
  return f;
}

// Exact because the caller has checked that the result format, which is at
// least as wide as raw's format plus the shift, fits in kMaxWidth bits.
std::int64_t align(const Fixed& x, int to_frac) {
  return detail::shift_left_bits(x.raw, to_frac - x.format.frac());
}

}  // namespace

std::string to_string(Rounding r) { return name_of(kRoundingNames, r); }
std::string to_string(Overflow o) { return name_of(kOverflowNames, o); }
std::optional<Rounding> parse_rounding(const std::string& name) {
  return value_of(kRoundingNames, name);
}
std::optional<Overflow> parse_overflow(const std::string& name) {
  return value_of(kOverflowNames, name);
}

double Format::lsb() const { return std::ldexp(1.0, -frac()); }
double Format::max_value() const { return std::ldexp(static_cast<double>(max_raw()), -frac()); }
double Format::min_value() const { return std::ldexp(static_cast<double>(min_raw()), -frac()); }

void validate(const Format& f) {
  if (f.width < 1 || f.width > kMaxWidth) {
    throw std::invalid_argument("fixed-point format " + to_string(f) + ": width " +
                                std::to_string(f.width) + " is outside 1.." +
                                std::to_string(kMaxWidth));
  }
  if (f.int_bits < -kMaxIntBitsMagnitude || f.int_bits > kMaxIntBitsMagnitude) {
    throw std::invalid_argument("fixed-point format " + to_string(f) + ": integer bits " +
                                std::to_string(f.int_bits) + " outside -" +
                                std::to_string(kMaxIntBitsMagnitude) + ".." +
                                std::to_string(kMaxIntBitsMagnitude));
  }
}

Format signed_format(int width, int int_bits) {
  const Format f{width, int_bits, true};
  validate(f);
  return f;
}

Format unsigned_format(int width, int int_bits) {
  const Format f{width, int_bits, false};
  validate(f);
  return f;
}

std::string to_string(const Format& f) {
  // Built from width - int_bits by hand: frac() would overflow on the
  // extreme ints an invalid format may hold, and this string names those too.
  const long long frac = static_cast<long long>(f.width) - f.int_bits;
  return (f.is_signed ? "s" : "u") + std::to_string(f.int_bits) + "." + std::to_string(frac);
}

std::optional<Format> parse_format(const std::string& text) {
  if (text.size() < 4 || (text[0] != 's' && text[0] != 'u')) return std::nullopt;
  const char* const end = text.data() + text.size();
  int int_bits = 0;
  int frac = 0;
  const auto [dot, e1] = std::from_chars(text.data() + 1, end, int_bits);
  if (e1 != std::errc() || dot == end || *dot != '.') return std::nullopt;
  const auto [last, e2] = std::from_chars(dot + 1, end, frac);
  if (e2 != std::errc() || last != end) return std::nullopt;
  const long long width = static_cast<long long>(int_bits) + frac;
  if (width < 1 || width > kMaxWidth) return std::nullopt;
  const Format f{static_cast<int>(width), int_bits, text[0] == 's'};
  if (!is_valid(f)) return std::nullopt;
  return f;
}

double Fixed::to_double() const { return std::ldexp(static_cast<double>(raw), -format.frac()); }

std::string to_string(const Fixed& x) {
  std::ostringstream os;
  os.precision(17);
  if (is_valid(x.format)) os << x.to_double() << " ";
  os << "(" << to_string(x.format) << " raw " << x.raw << ")";
  return os.str();
}

std::ostream& operator<<(std::ostream& os, const Format& f) { return os << to_string(f); }
std::ostream& operator<<(std::ostream& os, const Fixed& x) { return os << to_string(x); }

namespace detail {

void throw_negative_shift(int shift) {
  throw std::invalid_argument("shift_right_rounded: negative shift " + std::to_string(shift));
}

void throw_invalid_format(const Format& f) {
  validate(f);
  // validate() throws for every format is_valid() rejects; reaching this line
  // would mean the two disagree.
  throw std::logic_error("throw_invalid_format: " + to_string(f) + " passed validation");
}

}  // namespace detail

Fixed from_double(double x, const Format& f, Rounding r, Overflow o, bool* overflowed) {
  validate(f);
  if (std::isnan(x)) throw std::invalid_argument("from_double: NaN has no fixed-point value");
  if (std::isinf(x)) {
    if (o == Overflow::kWrap) {
      throw std::invalid_argument("from_double: infinity has no wrapped value in " + to_string(f));
    }
    if (overflowed != nullptr) *overflowed = true;
    return Fixed{x < 0 ? f.min_raw() : f.max_raw(), f};
  }
  if (x == 0.0) return Fixed{0, f};
  // x = mantissa * 2^exponent with 1/2 <= |mantissa| < 1 and at most 53
  // significant bits (subnormals included), so scaling the mantissa by 2^53
  // gives an exact integer: x is that integer with 53 - exponent fraction bits.
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);
  const auto integer = static_cast<std::int64_t>(std::ldexp(mantissa, 53));
  return Fixed{quantize_raw(integer, 53 - exponent, f, r, o, overflowed), f};
}

Fixed add(Fixed a, Fixed b) {
  require_operand(a, "add");
  require_operand(b, "add");
  const int frac = std::max(a.format.frac(), b.format.frac());
  const bool is_signed = a.format.is_signed || b.format.is_signed;
  const int int_bits = is_signed
                           ? std::max(signed_int_bits(a.format), signed_int_bits(b.format)) + 1
                           : std::max(a.format.int_bits, b.format.int_bits) + 1;
  const Format f = exact_format(int_bits, frac, is_signed, "add");
  return Fixed{align(a, frac) + align(b, frac), f};
}

Fixed sub(Fixed a, Fixed b) {
  require_operand(a, "sub");
  require_operand(b, "sub");
  const int frac = std::max(a.format.frac(), b.format.frac());
  const bool both_unsigned = !a.format.is_signed && !b.format.is_signed;
  const int int_bits = both_unsigned
                           ? std::max(a.format.int_bits, b.format.int_bits) + 1
                           : std::max(signed_int_bits(a.format), signed_int_bits(b.format)) + 1;
  const Format f = exact_format(int_bits, frac, true, "sub");
  return Fixed{align(a, frac) - align(b, frac), f};
}

Fixed mul(Fixed a, Fixed b) {
  require_operand(a, "mul");
  require_operand(b, "mul");
  const Format f =
      exact_format(a.format.int_bits + b.format.int_bits, a.format.frac() + b.format.frac(),
                   a.format.is_signed || b.format.is_signed, "mul");
  // |a.raw| < 2^wa and |b.raw| < 2^wb with wa + wb <= 62, so no overflow.
  return Fixed{a.raw * b.raw, f};
}

Fixed negate(Fixed a) {
  require_operand(a, "negate");
  const Format f = exact_format(a.format.int_bits + 1, a.format.frac(), true, "negate");
  return Fixed{-a.raw, f};
}

}  // namespace bm::model
