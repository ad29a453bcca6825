// The port field helpers (bm/tb/ports.hpp) against bit patterns worked out by
// hand, on a wide port (VlWide, 32-bit words) and on integer ports: fields
// inside a word and straddling words, negative values, 64-bit fields, and
// the bits around a field left alone.
#include "bm/tb/ports.hpp"

#include <gtest/gtest.h>
#include <verilated.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace bm::rtl_test {
namespace {

using tb::put_bits;
using tb::put_field;
using tb::signed_bits;
using tb::signed_field;
using tb::unsigned_bits;

VlWide<3> wide(std::uint32_t w0, std::uint32_t w1, std::uint32_t w2) {
  VlWide<3> w;
  w.at(0) = w0;
  w.at(1) = w1;
  w.at(2) = w2;
  return w;
}

void expect_words(const VlWide<3>& w, std::uint32_t w0, std::uint32_t w1, std::uint32_t w2) {
  EXPECT_EQ(w.at(0), w0);
  EXPECT_EQ(w.at(1), w1);
  EXPECT_EQ(w.at(2), w2);
}

TEST(RtlPorts, WideFieldStraddlingAWord) {
  // 0xAB at bits 28..35: 0xB in the top nibble of word 0, 0xA in the bottom
  // nibble of word 1.
  VlWide<3> w = wide(0, 0, 0);
  put_bits(w, 28, 8, 0xAB);
  expect_words(w, 0xB0000000u, 0x0000000Au, 0);
  EXPECT_EQ(unsigned_bits(w, 28, 8), 0xAB);
  EXPECT_EQ(signed_bits(w, 28, 8), 0xAB - 256);
  EXPECT_EQ(unsigned_bits(w, 32, 4), 0xA);
}

TEST(RtlPorts, WideNegativeField) {
  // Field 1 of 20 bits is bits 20..39; -3 is 0xFFFFD: 0xFFD in the top 12
  // bits of word 0, 0xFF in the bottom byte of word 1.
  VlWide<3> w = wide(0, 0, 0);
  put_field(w, 1, 20, -3);
  expect_words(w, 0xFFD00000u, 0x000000FFu, 0);
  EXPECT_EQ(signed_field(w, 1, 20), -3);
  EXPECT_EQ(unsigned_bits(w, 20, 20), 0xFFFFD);
  EXPECT_EQ(signed_field(w, 0, 20), 0);
  // Field 5 of 16 bits is the top half of word 2.
  put_field(w, 5, 16, 0x8001);
  expect_words(w, 0xFFD00000u, 0x000000FFu, 0x80010000u);
  EXPECT_EQ(signed_field(w, 5, 16), 0x8001 - 0x10000);
}

TEST(RtlPorts, WideSixtyFourBitFieldsAcrossThreeWords) {
  VlWide<3> w = wide(0x0000FFFFu, 0, 0xFFFFFFFFu);
  put_bits(w, 16, 64, 0x0123456789ABCDEF);
  expect_words(w, 0xCDEFFFFFu, 0x456789ABu, 0xFFFF0123u);
  EXPECT_EQ(unsigned_bits(w, 16, 64), 0x0123456789ABCDEF);
  EXPECT_EQ(signed_bits(w, 16, 64), 0x0123456789ABCDEF);
  put_bits(w, 32, 64, -2);
  expect_words(w, 0xCDEFFFFFu, 0xFFFFFFFEu, 0xFFFFFFFFu);
  EXPECT_EQ(signed_bits(w, 32, 64), -2);
  EXPECT_EQ(unsigned_bits(w, 32, 64), -2);  // the pattern itself
  put_bits(w, 32, 64, std::numeric_limits<std::int64_t>::min());
  expect_words(w, 0xCDEFFFFFu, 0, 0x80000000u);
  EXPECT_EQ(signed_bits(w, 32, 64), std::numeric_limits<std::int64_t>::min());
}

TEST(RtlPorts, WideWriteKeepsTheBitsAround) {
  VlWide<3> w = wide(0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu);
  put_bits(w, 30, 4, 0);
  expect_words(w, 0x3FFFFFFFu, 0xFFFFFFFCu, 0xFFFFFFFFu);
  put_bits(w, 31, 2, 0b01);
  expect_words(w, 0xBFFFFFFFu, 0xFFFFFFFCu, 0xFFFFFFFFu);
  EXPECT_EQ(unsigned_bits(w, 30, 4), 0b0010);
  EXPECT_EQ(signed_bits(w, 29, 5), 0b00101);
}

TEST(RtlPorts, IntegerFields) {
  // Field 2 of 20 bits is bits 40..59.
  std::uint64_t q = 0;
  put_field(q, 2, 20, -3);
  EXPECT_EQ(q, 0x0FFFFD0000000000u);
  EXPECT_EQ(signed_field(q, 2, 20), -3);
  EXPECT_EQ(signed_field(q, 1, 20), 0);
  // Across the middle of the 64-bit word.
  q = 0;
  put_bits(q, 28, 8, 0xAB);
  EXPECT_EQ(q, 0x0000000AB0000000u);
  EXPECT_EQ(signed_bits(q, 28, 8), 0xAB - 256);
  q = ~std::uint64_t{0};
  put_bits(q, 8, 4, 5);
  EXPECT_EQ(q, 0xFFFFFFFFFFFFF5FFu);
  EXPECT_EQ(unsigned_bits(q, 8, 4), 5);
  put_bits(q, 0, 64, std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(q, 0x8000000000000000u);
  EXPECT_EQ(signed_bits(q, 0, 64), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(unsigned_bits(q, 0, 64), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(signed_bits(q, 63, 1), -1);

  // Field 1 of 5 bits is bits 5..9; -16 is 0b10000.
  std::uint16_t s = 0;
  put_field(s, 1, 5, -16);
  EXPECT_EQ(s, 0x0200u);
  EXPECT_EQ(signed_field(s, 1, 5), -16);
  EXPECT_EQ(unsigned_bits(s, 5, 5), 16);

  std::uint8_t c = 0xF0;
  tb::put_port(c, -1, 3);  // the whole port: the bits above the value clear
  EXPECT_EQ(c, 0x07u);
  EXPECT_EQ(tb::signed_port(c, 3), -1);
  EXPECT_EQ(tb::unsigned_port(c, 3), 7);
  std::uint32_t i = 0;
  put_field(i, 3, 8, 0x5A);
  EXPECT_EQ(i, 0x5A000000u);
  EXPECT_EQ(signed_field(i, 3, 8), 0x5A);
}

TEST(RtlPorts, FieldsOutsideThePortThrow) {
  VlWide<3> w = wide(0, 0, 0);
  EXPECT_THROW(put_bits(w, 90, 8, 0), std::out_of_range);
  EXPECT_THROW(unsigned_bits(w, 0, 65), std::out_of_range);
  EXPECT_THROW(signed_field(w, 6, 16), std::out_of_range);
  std::uint64_t q = 0;
  EXPECT_THROW(put_bits(q, 60, 8, 0), std::out_of_range);
  EXPECT_THROW(signed_bits(q, -1, 4), std::out_of_range);
  std::uint16_t s = 0;
  EXPECT_THROW(put_field(s, 2, 6, 0), std::out_of_range);
  EXPECT_THROW(put_bits(q, 0, 0, 0), std::out_of_range);
}

}  // namespace
}  // namespace bm::rtl_test
