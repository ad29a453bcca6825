#include "bm/model/fixed.hpp"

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

void throw_operand_out_of_range(const Fixed& x, const char* op) {
  throw std::invalid_argument(std::string(op) + ": raw value " + std::to_string(x.raw) +
                              " lies outside format " + to_string(x.format));
}

void throw_no_exact_format(const Format& f, const char* op) {
  if (f.width > kMaxWidth) {
    throw std::invalid_argument(std::string(op) + ": the exact result needs format " +
                                to_string(f) + ", " + std::to_string(f.width) +
                                " bits wide (at most " + std::to_string(kMaxWidth) + ")");
  }
  try {
    validate(f);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(op) +
                                ": the exact result has no valid format: " + e.what());
  }
  throw std::logic_error(std::string(op) + ": format " + to_string(f) + " passed validation");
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

}  // namespace bm::model
