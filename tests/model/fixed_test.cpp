#include "bm/model/fixed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace bm::model {
namespace {

constexpr std::int64_t kInt64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kInt64Min = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kTwo61 = std::int64_t{1} << 61;
constexpr std::int64_t kTwo62 = std::int64_t{1} << 62;

constexpr Rounding kT = Rounding::kTruncate;
constexpr Rounding kU = Rounding::kRoundHalfUp;
constexpr Rounding kC = Rounding::kConvergent;
constexpr Overflow kWrap = Overflow::kWrap;
constexpr Overflow kSat = Overflow::kSaturate;

// One raw value shifted right, with the expected result per rounding mode.
struct ShiftVector {
  std::int64_t raw;
  int shift;
  std::int64_t truncate, half_up, convergent;
};

void expect_shift(const ShiftVector& v) {
  SCOPED_TRACE(::testing::Message() << "raw " << v.raw << " >> " << v.shift);
  EXPECT_EQ(shift_right_rounded(v.raw, v.shift, kT), v.truncate);
  EXPECT_EQ(shift_right_rounded(v.raw, v.shift, kU), v.half_up);
  EXPECT_EQ(shift_right_rounded(v.raw, v.shift, kC), v.convergent);
}

TEST(FixedNames, RoundTripEveryEnumerator) {
  for (Rounding r : {kT, kU, kC}) EXPECT_EQ(parse_rounding(to_string(r)), r);
  for (Overflow o : {kWrap, kSat}) EXPECT_EQ(parse_overflow(to_string(o)), o);
  EXPECT_EQ(to_string(kT), "truncate");
  EXPECT_EQ(to_string(kU), "round_half_up");
  EXPECT_EQ(to_string(kC), "convergent");
  EXPECT_EQ(to_string(kWrap), "wrap");
  EXPECT_EQ(to_string(kSat), "saturate");
  EXPECT_EQ(parse_rounding("nearest"), std::nullopt);
  EXPECT_EQ(parse_overflow("Saturate"), std::nullopt);
}

TEST(ShiftRightRounded, TiesAtHalfAnLsb) {
  expect_shift({5, 1, 2, 3, 2});      // 2.5
  expect_shift({-5, 1, -3, -2, -2});  // -2.5
  expect_shift({7, 1, 3, 4, 4});      // 3.5
  expect_shift({-7, 1, -4, -3, -4});  // -3.5
  expect_shift({2, 2, 0, 1, 0});      // 0.5
  expect_shift({-2, 2, -1, 0, 0});    // -0.5
  expect_shift({6, 2, 1, 2, 2});      // 1.5
  expect_shift({-6, 2, -2, -1, -2});  // -1.5
  expect_shift({1, 1, 0, 1, 0});      // 0.5 with a one-bit shift
  expect_shift({-1, 1, -1, 0, 0});    // -0.5 with a one-bit shift
}

TEST(ShiftRightRounded, NonTiesRoundToNearestOrDown) {
  expect_shift({5, 2, 1, 1, 1});         // 1.25
  expect_shift({7, 2, 1, 2, 2});         // 1.75
  expect_shift({-5, 2, -2, -1, -1});     // -1.25
  expect_shift({-7, 2, -2, -2, -2});     // -1.75
  expect_shift({8, 2, 2, 2, 2});         // exact
  expect_shift({-8, 2, -2, -2, -2});     // exact
  expect_shift({-1, 10, -1, 0, 0});      // just below zero
  expect_shift({513, 10, 0, 1, 1});      // just above a half
  expect_shift({-513, 10, -1, -1, -1});  // just below minus a half
}

TEST(ShiftRightRounded, ZeroShiftIsTheIdentity) {
  for (std::int64_t raw : {std::int64_t{0}, std::int64_t{-3}, kInt64Max, kInt64Min}) {
    expect_shift({raw, 0, raw, raw, raw});
  }
}

TEST(ShiftRightRounded, ExtremeInputsDoNotOverflow) {
  // 2^62 - 1/2: the naive "add a half, then shift" would overflow here.
  expect_shift({kInt64Max, 1, kTwo62 - 1, kTwo62, kTwo62});
  expect_shift({kInt64Min, 1, -kTwo62, -kTwo62, -kTwo62});
  expect_shift({kInt64Min, 63, -1, -1, -1});
  expect_shift({kInt64Max, 63, 0, 1, 1});   // 1 - 2^-63
  expect_shift({kTwo62, 63, 0, 1, 0});      // exactly 1/2
  expect_shift({-kTwo62, 63, -1, 0, 0});    // exactly -1/2
  expect_shift({3 * kTwo61, 63, 0, 1, 1});  // 3/4
}

// Every raw value of a small range against the definition: the floored
// quotient, raised by one when twice the remainder passes the divisor (or
// equals it: always for half-up, for an odd quotient when convergent).
TEST(ShiftRightRounded, MatchesTheDefinitionOnASmallDomain) {
  for (int shift = 1; shift <= 12; ++shift) {
    const std::int64_t divisor = std::int64_t{1} << shift;
    for (std::int64_t raw = -4 * divisor - 3; raw <= 4 * divisor + 3; ++raw) {
      std::int64_t q = raw / divisor;
      if (q * divisor > raw) --q;
      const std::int64_t twice_rem = 2 * (raw - q * divisor);
      const std::int64_t up = q + 1;
      const std::int64_t half_up = twice_rem >= divisor ? up : q;
      const std::int64_t convergent =
          twice_rem > divisor || (twice_rem == divisor && (q & 1) != 0) ? up : q;
      expect_shift({raw, shift, q, half_up, convergent});
    }
  }
}

TEST(ShiftRightRounded, ShiftsOfSixtyFourAndMore) {
  expect_shift({kInt64Min, 64, -1, 0, 0});  // exactly -1/2
  expect_shift({kInt64Max, 64, 0, 0, 0});   // just below 1/2
  expect_shift({-1, 64, -1, 0, 0});
  expect_shift({1, 200, 0, 0, 0});
  expect_shift({-1, 200, -1, 0, 0});
  expect_shift({0, 1000, 0, 0, 0});
}

TEST(ShiftRightRounded, NegativeShiftThrows) {
  EXPECT_THROW(shift_right_rounded(4, -1, kT), std::invalid_argument);
}

TEST(Fit, SignedWrapsAndSaturatesAtBothEnds) {
  const Format s4 = signed_format(4, 4);  // raw -8..7
  EXPECT_EQ(fit(7, s4, kWrap), 7);
  EXPECT_EQ(fit(-8, s4, kWrap), -8);
  EXPECT_EQ(fit(8, s4, kWrap), -8);
  EXPECT_EQ(fit(9, s4, kWrap), -7);
  EXPECT_EQ(fit(-9, s4, kWrap), 7);
  EXPECT_EQ(fit(16, s4, kWrap), 0);
  EXPECT_EQ(fit(-17, s4, kWrap), -1);
  EXPECT_EQ(fit(8, s4, kSat), 7);
  EXPECT_EQ(fit(1000, s4, kSat), 7);
  EXPECT_EQ(fit(-9, s4, kSat), -8);
  EXPECT_EQ(fit(kInt64Min, s4, kSat), -8);
  EXPECT_EQ(fit(kInt64Max, s4, kSat), 7);
}

TEST(Fit, UnsignedWrapsModuloAndSaturatesAtBothEnds) {
  const Format u4 = unsigned_format(4, 4);  // raw 0..15
  EXPECT_EQ(fit(15, u4, kWrap), 15);
  EXPECT_EQ(fit(16, u4, kWrap), 0);
  EXPECT_EQ(fit(17, u4, kWrap), 1);
  EXPECT_EQ(fit(-1, u4, kWrap), 15);
  EXPECT_EQ(fit(-16, u4, kWrap), 0);
  EXPECT_EQ(fit(16, u4, kSat), 15);
  EXPECT_EQ(fit(-1, u4, kSat), 0);
  EXPECT_EQ(fit(kInt64Min, u4, kSat), 0);
}

TEST(Fit, WidestAndNarrowestFormats) {
  const Format s62 = signed_format(62, 62);
  const Format u62 = unsigned_format(62, 62);
  EXPECT_EQ(fit(kInt64Max, s62, kWrap), -1);
  EXPECT_EQ(fit(kInt64Min, s62, kWrap), 0);
  EXPECT_EQ(fit(kInt64Max, s62, kSat), kTwo61 - 1);
  EXPECT_EQ(fit(kInt64Min, s62, kSat), -kTwo61);
  EXPECT_EQ(fit(kInt64Max, u62, kWrap), kTwo62 - 1);
  EXPECT_EQ(fit(kInt64Min, u62, kWrap), 0);
  EXPECT_EQ(fit(kInt64Max, u62, kSat), kTwo62 - 1);
  const Format s1 = signed_format(1, 1);  // raw -1..0
  EXPECT_EQ(fit(1, s1, kWrap), -1);
  EXPECT_EQ(fit(-2, s1, kWrap), 0);
  EXPECT_EQ(fit(1, s1, kSat), 0);
  const Format u1 = unsigned_format(1, 1);  // raw 0..1
  EXPECT_EQ(fit(2, u1, kWrap), 0);
  EXPECT_EQ(fit(-1, u1, kWrap), 1);
}

TEST(Fit, OverflowFlagIsSticky) {
  const Format s4 = signed_format(4, 4);
  bool overflowed = false;
  fit(7, s4, kSat, &overflowed);
  EXPECT_FALSE(overflowed);
  fit(8, s4, kSat, &overflowed);
  EXPECT_TRUE(overflowed);
  fit(0, s4, kSat, &overflowed);
  EXPECT_TRUE(overflowed);  // a later value that fits leaves the flag set
  bool wrapped = false;
  fit(-9, s4, kWrap, &wrapped);
  EXPECT_TRUE(wrapped);
}

TEST(FormatHelpers, RangesAndLsb) {
  const Format def;
  EXPECT_EQ(def, signed_format(16, 1));
  EXPECT_EQ(def.frac(), 15);
  EXPECT_EQ(def.max_raw(), 32767);
  EXPECT_EQ(def.min_raw(), -32768);
  EXPECT_EQ(def.lsb(), std::ldexp(1.0, -15));
  EXPECT_EQ(def.max_value(), 1.0 - std::ldexp(1.0, -15));
  EXPECT_EQ(def.min_value(), -1.0);

  const Format u8 = unsigned_format(8, 0);
  EXPECT_EQ(u8.frac(), 8);
  EXPECT_EQ(u8.max_raw(), 255);
  EXPECT_EQ(u8.min_raw(), 0);
  EXPECT_EQ(u8.max_value(), 255.0 / 256.0);
  EXPECT_EQ(u8.min_value(), 0.0);

  const Format coarse = signed_format(8, 12);  // LSB 16
  EXPECT_EQ(coarse.frac(), -4);
  EXPECT_EQ(coarse.lsb(), 16.0);
  EXPECT_EQ(coarse.max_value(), 127.0 * 16.0);
  EXPECT_EQ(coarse.min_value(), -128.0 * 16.0);

  const Format tiny = signed_format(4, -2);  // |x| < 1/8
  EXPECT_EQ(tiny.frac(), 6);
  EXPECT_EQ(tiny.max_value(), 7.0 / 64.0);
  EXPECT_EQ(tiny.min_value(), -8.0 / 64.0);

  EXPECT_EQ(signed_format(62, 1).max_raw(), kTwo61 - 1);
  EXPECT_EQ(unsigned_format(62, 1).max_raw(), kTwo62 - 1);
}

TEST(FormatHelpers, EqualityComparesEveryField) {
  EXPECT_EQ(signed_format(8, 2), signed_format(8, 2));
  EXPECT_NE(signed_format(8, 2), unsigned_format(8, 2));
  EXPECT_NE(signed_format(8, 2), signed_format(8, 3));
  EXPECT_NE(signed_format(8, 2), signed_format(9, 2));
}

TEST(FormatHelpers, ToStringAndParse) {
  EXPECT_EQ(to_string(signed_format(16, 2)), "s2.14");
  EXPECT_EQ(to_string(unsigned_format(17, 1)), "u1.16");
  EXPECT_EQ(to_string(signed_format(4, -2)), "s-2.6");
  EXPECT_EQ(to_string(signed_format(16, 20)), "s20.-4");
  for (const Format& f : {signed_format(16, 2), unsigned_format(17, 1), signed_format(4, -2),
                          signed_format(16, 20), unsigned_format(62, 0), signed_format(1, 1)}) {
    EXPECT_EQ(parse_format(to_string(f)), f) << to_string(f);
  }
  for (const char* bad :
       {"", "s", "s1", "x1.2", "s1.2x", "s1,2", "s.2", "s1.", "s40.40", "s1.-1", "u600.-590"}) {
    EXPECT_EQ(parse_format(bad), std::nullopt) << bad;
  }
}

TEST(FormatHelpers, InvalidFormatsThrow) {
  EXPECT_THROW(signed_format(0, 0), std::invalid_argument);
  EXPECT_THROW(signed_format(63, 1), std::invalid_argument);
  EXPECT_THROW(unsigned_format(-1, 0), std::invalid_argument);
  EXPECT_THROW(unsigned_format(8, kMaxIntBitsMagnitude + 1), std::invalid_argument);
  EXPECT_THROW(signed_format(8, -kMaxIntBitsMagnitude - 1), std::invalid_argument);
  EXPECT_NO_THROW(unsigned_format(62, -kMaxIntBitsMagnitude));
  EXPECT_FALSE(is_valid(Format{64, 1, true}));
  EXPECT_THROW(fit(0, Format{64, 1, true}, kWrap), std::invalid_argument);
  EXPECT_THROW(quantize(Fixed{0, Format{0, 0, true}}, Format{}, kT, kWrap), std::invalid_argument);
  EXPECT_THROW(quantize(Fixed{}, Format{63, 0, false}, kT, kWrap), std::invalid_argument);
  EXPECT_THROW(from_double(0.5, Format{0, 0, false}, kT, kWrap), std::invalid_argument);
}

TEST(FixedValue, ToDoubleAndToString) {
  const Fixed x{-4096, signed_format(16, 2)};
  EXPECT_EQ(x.to_double(), -0.25);
  EXPECT_EQ(to_string(x), "-0.25 (s2.14 raw -4096)");
  EXPECT_EQ((Fixed{3, signed_format(8, 12)}.to_double()), 48.0);
  EXPECT_EQ(x, (Fixed{-4096, signed_format(16, 2)}));
  EXPECT_NE(x, (Fixed{-4096, signed_format(16, 3)}));
}

TEST(Quantize, WideningIsExact) {
  bool overflowed = false;
  const Fixed x{-12345, signed_format(16, 2)};
  const Fixed wide = quantize(x, signed_format(40, 10), kT, kWrap, &overflowed);
  EXPECT_EQ(wide.raw, -12345 * 65536);
  EXPECT_EQ(wide.to_double(), x.to_double());
  EXPECT_FALSE(overflowed);
  // An unsigned value needs one integer bit more in a signed format.
  const Fixed u{255, unsigned_format(8, 8)};
  EXPECT_EQ(quantize(u, signed_format(9, 9), kT, kWrap, &overflowed).raw, 255);
  EXPECT_FALSE(overflowed);
  // Every mode narrows a widened value back to itself.
  for (Rounding r : {kT, kU, kC}) {
    for (Overflow o : {kWrap, kSat}) {
      EXPECT_EQ(quantize(wide, x.format, r, o, &overflowed), x);
    }
  }
  EXPECT_FALSE(overflowed);
}

TEST(Quantize, DroppedFractionBitsFollowTheRoundingMode) {
  const Format s4_1 = signed_format(5, 4);  // one fraction bit
  const Format s4_0 = signed_format(4, 4);
  struct Vector {
    std::int64_t raw;
    std::int64_t truncate, half_up, convergent;
  };
  for (const Vector& v : {Vector{-5, -3, -2, -2}, Vector{5, 2, 3, 2}, Vector{7, 3, 4, 4},
                          Vector{-7, -4, -3, -4}, Vector{-1, -1, 0, 0}}) {
    const Fixed x{v.raw, s4_1};
    EXPECT_EQ(quantize(x, s4_0, kT, kSat).raw, v.truncate) << v.raw;
    EXPECT_EQ(quantize(x, s4_0, kU, kSat).raw, v.half_up) << v.raw;
    EXPECT_EQ(quantize(x, s4_0, kC, kSat).raw, v.convergent) << v.raw;
  }
}

TEST(Quantize, RoundsBeforeItHandlesOverflow) {
  const Fixed x{15, signed_format(5, 4)};  // 7.5
  const Format s4_0 = signed_format(4, 4);
  bool overflowed = false;
  EXPECT_EQ(quantize(x, s4_0, kT, kSat, &overflowed).raw, 7);
  EXPECT_FALSE(overflowed);
  EXPECT_EQ(quantize(x, s4_0, kU, kSat, &overflowed).raw, 7);  // rounds to 8, then saturates
  EXPECT_TRUE(overflowed);
  EXPECT_EQ(quantize(x, s4_0, kU, kWrap).raw, -8);  // rounds to 8, then wraps
  EXPECT_EQ(quantize(x, s4_0, kC, kWrap).raw, -8);
}

TEST(Quantize, AddedFractionBitsCanOverflow) {
  const Fixed x{255, unsigned_format(8, 8)};
  const Format s8_4 = signed_format(12, 8);  // raw -2048..2047
  bool overflowed = false;
  EXPECT_EQ(quantize(x, s8_4, kT, kSat, &overflowed).raw, 2047);
  EXPECT_TRUE(overflowed);
  EXPECT_EQ(quantize(x, s8_4, kT, kWrap).raw, -16);  // 4080 mod 4096, read as signed
  EXPECT_EQ(quantize(Fixed{-3, signed_format(8, 8)}, s8_4, kT, kSat).raw, -48);
  EXPECT_EQ(quantize(Fixed{-128, signed_format(8, 8)}, s8_4, kT, kSat).raw, -2048);
}

TEST(Quantize, ShiftsBeyondSixtyFourBits) {
  const Format fine = signed_format(62, -38);  // 100 fraction bits
  const Fixed one{1, signed_format(8, 8)};
  bool overflowed = false;
  EXPECT_EQ(quantize(one, fine, kT, kWrap, &overflowed).raw, 0);  // 2^100 mod 2^62
  EXPECT_TRUE(overflowed);
  EXPECT_EQ(quantize(one, fine, kT, kSat).raw, fine.max_raw());
  EXPECT_EQ(quantize(Fixed{-1, signed_format(8, 8)}, fine, kT, kSat).raw, fine.min_raw());
  overflowed = false;
  EXPECT_EQ(quantize(Fixed{0, signed_format(8, 8)}, fine, kT, kSat, &overflowed).raw, 0);
  EXPECT_FALSE(overflowed);
  // And back: 100 fraction bits dropped at once.
  const Fixed small{fine.max_raw(), fine};
  EXPECT_EQ(quantize(small, signed_format(8, 8), kT, kSat).raw, 0);
  EXPECT_EQ(quantize(Fixed{-1, fine}, signed_format(8, 8), kT, kSat).raw, -1);
  EXPECT_EQ(quantize(Fixed{-1, fine}, signed_format(8, 8), kU, kSat).raw, 0);
}

TEST(FromDouble, RoundsTheExactValueOnce) {
  const Format s1_15 = signed_format(16, 1);
  EXPECT_EQ(from_double(0.1, s1_15, kT, kSat).raw, 3276);  // 3276.8
  EXPECT_EQ(from_double(0.1, s1_15, kU, kSat).raw, 3277);
  EXPECT_EQ(from_double(0.1, s1_15, kC, kSat).raw, 3277);
  EXPECT_EQ(from_double(-0.1, s1_15, kT, kSat).raw, -3277);
  EXPECT_EQ(from_double(-0.1, s1_15, kU, kSat).raw, -3277);
  EXPECT_EQ(from_double(-0.1, s1_15, kC, kSat).raw, -3277);
  const Format s8_0 = signed_format(8, 8);
  struct Vector {
    double x;
    std::int64_t truncate, half_up, convergent;
  };
  for (const Vector& v : {Vector{2.5, 2, 3, 2}, Vector{-2.5, -3, -2, -2}, Vector{0.5, 0, 1, 0},
                          Vector{-0.5, -1, 0, 0}, Vector{1.5, 1, 2, 2}, Vector{-1.5, -2, -1, -2},
                          Vector{0.0, 0, 0, 0}, Vector{-0.0, 0, 0, 0}, Vector{3.0, 3, 3, 3}}) {
    EXPECT_EQ(from_double(v.x, s8_0, kT, kSat).raw, v.truncate) << v.x;
    EXPECT_EQ(from_double(v.x, s8_0, kU, kSat).raw, v.half_up) << v.x;
    EXPECT_EQ(from_double(v.x, s8_0, kC, kSat).raw, v.convergent) << v.x;
  }
}

TEST(FromDouble, NoDoubleRounding) {
  const Format s8_0 = signed_format(8, 8);
  // floor(x + 0.5) in double rounds 0.49999999999999994 + 0.5 up to 1.
  const double below_half = std::nextafter(0.5, 0.0);
  EXPECT_EQ(from_double(below_half, s8_0, kU, kSat).raw, 0);
  EXPECT_EQ(from_double(std::nextafter(0.5, 1.0), s8_0, kC, kSat).raw, 1);
  // 2^52 + 1 halved is a tie that a double cannot hold.
  const Format lsb2 = signed_format(60, 61);
  const double odd = 4503599627370497.0;
  EXPECT_EQ(from_double(odd, lsb2, kT, kSat).raw, (std::int64_t{1} << 51));
  EXPECT_EQ(from_double(odd, lsb2, kU, kSat).raw, (std::int64_t{1} << 51) + 1);
  EXPECT_EQ(from_double(odd, lsb2, kC, kSat).raw, (std::int64_t{1} << 51));
  // Scaling the smallest subnormal down in double gives -0, whose floor is 0.
  const double tiny = -std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(from_double(tiny, signed_format(8, 9), kT, kSat).raw, -1);
  EXPECT_EQ(from_double(tiny, signed_format(8, 9), kU, kSat).raw, 0);
  // 2^-1074 is far below the LSB of even the finest format.
  EXPECT_EQ(from_double(-tiny, signed_format(62, -450), kT, kSat).raw, 0);
  EXPECT_EQ(from_double(-tiny, signed_format(62, -450), kU, kSat).raw, 0);
}

TEST(FromDouble, OverflowAndSpecialValues) {
  const Format s16_0 = signed_format(16, 16);
  bool overflowed = false;
  EXPECT_EQ(from_double(1e300, s16_0, kT, kSat, &overflowed).raw, 32767);
  EXPECT_TRUE(overflowed);
  EXPECT_EQ(from_double(1e300, s16_0, kT, kWrap).raw, 0);  // a multiple of 2^16
  EXPECT_EQ(from_double(40000.0, s16_0, kT, kWrap).raw, 40000 - 65536);
  EXPECT_EQ(from_double(-1.0, unsigned_format(8, 8), kT, kSat).raw, 0);
  EXPECT_EQ(from_double(-1.0, unsigned_format(8, 8), kT, kWrap).raw, 255);
  const double inf = std::numeric_limits<double>::infinity();
  overflowed = false;
  EXPECT_EQ(from_double(inf, s16_0, kC, kSat, &overflowed).raw, 32767);
  EXPECT_TRUE(overflowed);
  EXPECT_EQ(from_double(-inf, s16_0, kC, kSat).raw, -32768);
  EXPECT_THROW(from_double(inf, s16_0, kC, kWrap), std::invalid_argument);
  EXPECT_THROW(from_double(std::nan(""), s16_0, kT, kSat), std::invalid_argument);
  EXPECT_THROW(from_double(std::nan(""), s16_0, kT, kWrap), std::invalid_argument);
}

TEST(ExactOps, AddAlignsBinaryPointsAndGrowsOneBit) {
  const Fixed a{24576, signed_format(16, 2)};  // 1.5 in s2.14
  const Fixed b{-116, signed_format(8, 4)};    // -7.25 in s4.4
  const Fixed sum = add(a, b);
  EXPECT_EQ(sum.format, signed_format(19, 5));
  EXPECT_EQ(sum.raw, -94208);
  EXPECT_EQ(sum.to_double(), -5.75);

  const Format u8 = unsigned_format(8, 8);
  const Format s8 = signed_format(8, 8);
  EXPECT_EQ(add(Fixed{255, u8}, Fixed{255, u8}), (Fixed{510, unsigned_format(9, 9)}));
  EXPECT_EQ(add(Fixed{-128, s8}, Fixed{-128, s8}), (Fixed{-256, signed_format(9, 9)}));
  // An unsigned operand counts one integer bit more in a signed sum.
  EXPECT_EQ(add(Fixed{127, s8}, Fixed{255, u8}), (Fixed{382, signed_format(10, 10)}));
  EXPECT_EQ(add(Fixed{255, u8}, Fixed{-128, s8}).format, signed_format(10, 10));
}

TEST(ExactOps, SubIsAlwaysSigned) {
  const Format u8 = unsigned_format(8, 8);
  const Format s8 = signed_format(8, 8);
  EXPECT_EQ(sub(Fixed{0, u8}, Fixed{255, u8}), (Fixed{-255, signed_format(9, 9)}));
  EXPECT_EQ(sub(Fixed{255, u8}, Fixed{0, u8}), (Fixed{255, signed_format(9, 9)}));
  EXPECT_EQ(sub(Fixed{127, s8}, Fixed{-128, s8}), (Fixed{255, signed_format(9, 9)}));
  EXPECT_EQ(sub(Fixed{-128, s8}, Fixed{255, u8}), (Fixed{-383, signed_format(10, 10)}));
  const Fixed d = sub(Fixed{1, unsigned_format(4, 0)}, Fixed{1, signed_format(4, 4)});
  EXPECT_EQ(d.format, signed_format(9, 5));
  EXPECT_EQ(d.to_double(), 1.0 / 16.0 - 1.0);
}

TEST(ExactOps, MulAddsWidthsAndFractions) {
  const Format s1_15 = signed_format(16, 1);
  const Fixed m = mul(Fixed{-32768, s1_15}, Fixed{-32768, s1_15});  // (-1) * (-1)
  EXPECT_EQ(m.format, signed_format(32, 2));
  EXPECT_EQ(m.raw, std::int64_t{1} << 30);
  EXPECT_EQ(m.to_double(), 1.0);
  const Fixed mixed = mul(Fixed{65535, unsigned_format(16, 8)}, Fixed{-128, signed_format(8, 4)});
  EXPECT_EQ(mixed.format, signed_format(24, 12));
  EXPECT_EQ(mixed.raw, -65535 * 128);
  EXPECT_EQ(mul(Fixed{3, unsigned_format(2, 2)}, Fixed{3, unsigned_format(2, 2)}),
            (Fixed{9, unsigned_format(4, 4)}));
  EXPECT_EQ(mul(Fixed{-1, signed_format(1, 1)}, Fixed{-1, signed_format(1, 1)}),
            (Fixed{1, signed_format(2, 2)}));
}

TEST(ExactOps, NegateGrowsOneBit) {
  EXPECT_EQ(negate(Fixed{-128, signed_format(8, 8)}), (Fixed{128, signed_format(9, 9)}));
  EXPECT_EQ(negate(Fixed{255, unsigned_format(8, 0)}), (Fixed{-255, signed_format(9, 1)}));
  EXPECT_EQ(negate(Fixed{0, signed_format(4, -3)}), (Fixed{0, signed_format(5, -2)}));
}

TEST(ExactOps, ResultsWiderThan62BitsThrow) {
  const Fixed s32{1, signed_format(32, 1)};
  const Fixed s31{1, signed_format(31, 1)};
  EXPECT_THROW(mul(s32, s31), std::invalid_argument);  // 63 bits
  EXPECT_NO_THROW(mul(s31, s31));                      // 62 bits
  const Fixed s62{1, signed_format(62, 62)};
  EXPECT_THROW(add(s62, s62), std::invalid_argument);
  EXPECT_THROW(sub(s62, s62), std::invalid_argument);
  EXPECT_THROW(negate(s62), std::invalid_argument);
  // Alignment can widen too: 40 integer bits plus 40 fraction bits.
  EXPECT_THROW(add(Fixed{1, signed_format(40, 40)}, Fixed{1, signed_format(40, 0)}),
               std::invalid_argument);
}

TEST(ExactOps, RejectOperandsOutsideTheirFormat) {
  const Fixed bad{128, signed_format(8, 8)};
  const Fixed good{1, signed_format(8, 8)};
  EXPECT_THROW(add(bad, good), std::invalid_argument);
  EXPECT_THROW(sub(good, bad), std::invalid_argument);
  EXPECT_THROW(mul(bad, good), std::invalid_argument);
  EXPECT_THROW(negate(bad), std::invalid_argument);
  EXPECT_THROW(negate(Fixed{-1, unsigned_format(8, 8)}), std::invalid_argument);
  EXPECT_THROW(add(Fixed{0, Format{0, 0, true}}, good), std::invalid_argument);
}

}  // namespace
}  // namespace bm::model
