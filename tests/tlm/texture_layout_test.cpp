// Texel addresses of the three layouts (TIMING.md section 11.1), computed by
// hand.
#include "bm/tlm/texture_layout.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace bm::tlm {
namespace {

TEST(TextureLayout, MortonInterleavesXInTheEvenBits) {
  // (3, 5): x = 011, y = 101 -> y2 x2 y1 x1 y0 x0 = 1 0 0 1 1 1 = 39.
  EXPECT_EQ(morton_index(3, 5), 39u);
  EXPECT_EQ(morton_index(0, 0), 0u);
  EXPECT_EQ(morton_index(1, 0), 1u);
  EXPECT_EQ(morton_index(0, 1), 2u);
  EXPECT_EQ(morton_index(1, 1), 3u);
  EXPECT_EQ(morton_index(2, 0), 4u);
  EXPECT_EQ(morton_index(7, 7), 63u);
  EXPECT_EQ(morton_index(0xFFFF, 0), 0x55555555u);
  EXPECT_EQ(morton_index(0, 0xFFFFFFFFu), 0xAAAAAAAAAAAAAAAAull);
}

TEST(TextureLayout, LinearIsRowMajor) {
  // Today's address: (y * width + x) * texel bytes, here from base 1000.
  const TextureLayout linear{LayoutKind::kLinear, 4};
  EXPECT_EQ(linear.address(3, 5, 1000, 4, 10), 1000u + (5 * 10 + 3) * 4);
  EXPECT_EQ(linear.address(9, 0, 0, 2, 10), 18u);
  EXPECT_EQ(linear.level_bytes(10, 6, 4), 240u);
}

TEST(TextureLayout, BlockedPadsTheRowOfBlocks) {
  // B = 4, width 10: ceil(10 / 4) = 3 blocks a row. Texel (5, 6) is in block
  // (1, 1), index 1 * 3 + 1 = 4, at (6 mod 4) * 4 + 5 mod 4 = 9 inside it:
  // texel 4 * 16 + 9 = 73, byte 292.
  const TextureLayout blocked{LayoutKind::kBlocked, 4};
  EXPECT_EQ(blocked.address(5, 6, 0, 4, 10), 292u);
  EXPECT_EQ(blocked.address(0, 0, 64, 4, 10), 64u);
  EXPECT_EQ(blocked.address(3, 3, 0, 4, 10), 15u * 4);  // the first block's last texel
  EXPECT_EQ(blocked.address(4, 0, 0, 4, 10), 16u * 4);  // the second block's first
  EXPECT_EQ(blocked.address(0, 4, 0, 4, 10), 48u * 4);  // the second row of blocks
  // 10 x 6 padded to 12 x 8: 3 x 2 blocks of 16 texels.
  EXPECT_EQ(blocked.level_bytes(10, 6, 4), 384u);
  EXPECT_EQ(blocked.level_bytes(16, 16, 4), 1024u);
}

TEST(TextureLayout, MortonAddressesAndPadding) {
  const TextureLayout morton{LayoutKind::kMorton, 4};
  EXPECT_EQ(morton.address(3, 5, 4096, 2, 10), 4096u + 39 * 2);
  // 10 x 6 on the Z curve of 16 x 8: morton(15, 7) + 1 = 85 + 42 + 1 = 128.
  EXPECT_EQ(morton.level_bytes(10, 6, 4), 512u);
  EXPECT_EQ(morton.level_bytes(8, 8, 4), 256u);
  EXPECT_EQ(morton.level_bytes(8, 2, 1), 24u);  // morton(7, 1) = 23
}

TEST(TextureLayout, EveryLayoutIsABijectionIntoItsLevel) {
  // 12 x 7 texels (not powers of two): distinct addresses, all inside
  // level_bytes.
  for (LayoutKind kind : {LayoutKind::kLinear, LayoutKind::kBlocked, LayoutKind::kMorton}) {
    SCOPED_TRACE(to_string(kind));
    const TextureLayout layout{kind, 4};
    const std::uint64_t size = layout.level_bytes(12, 7, 4);
    std::set<std::uint64_t> seen;
    for (std::uint32_t y = 0; y < 7; ++y) {
      for (std::uint32_t x = 0; x < 12; ++x) {
        const std::uint64_t a = layout.address(x, y, 0, 4, 12);
        EXPECT_EQ(a % 4, 0u);
        EXPECT_LT(a, size);
        EXPECT_TRUE(seen.insert(a).second) << x << ", " << y;
      }
    }
  }
}

TEST(TextureLayout, NamesAndValidation) {
  for (LayoutKind kind : {LayoutKind::kLinear, LayoutKind::kBlocked, LayoutKind::kMorton}) {
    EXPECT_EQ(parse_layout_kind(to_string(kind)), kind);
  }
  EXPECT_FALSE(parse_layout_kind("tiled").has_value());
  EXPECT_NO_THROW(validate(TextureLayout{LayoutKind::kBlocked, 8}));
  EXPECT_THROW(validate(TextureLayout{LayoutKind::kBlocked, 6}), std::invalid_argument);
  EXPECT_THROW(validate(TextureLayout{LayoutKind::kBlocked, 0}), std::invalid_argument);
  EXPECT_NO_THROW(validate(TextureLayout{LayoutKind::kMorton, 6}));  // B is for blocks only
}

}  // namespace
}  // namespace bm::tlm
