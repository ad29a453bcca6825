#pragma once
// Where texel (x, y) of a mip level lives in texture memory (TIMING.md
// section 11.1). The layout decides which texels share a cache line, and so
// the hit rates: a row-major layout puts a line's texels in one texel row,
// which a rotated or minified footprint leaves after a texel or two, while
// blocks and Morton order keep 2-D neighbours together (Hakura and Gupta,
// 1997).
#include <cstdint>
#include <optional>
#include <string>

#include "bm/model/memory_system_params.hpp"

namespace bm::tlm {

using model::LayoutKind;

struct TextureLayout {
  LayoutKind kind = LayoutKind::kLinear;
  int block = 4;  // B of kBlocked: a power of two

  // The byte address of texel (x, y) of a level of `width` texels that
  // starts at `base`. x < width; texel_bytes is a power of two.
  std::uint64_t address(std::uint32_t x, std::uint32_t y, std::uint64_t base, int texel_bytes,
                        std::uint32_t width) const;

  // The bytes a level of width x height occupies, padding included, so that
  // the next level may start at base + level_bytes(...):
  //   linear:  width * height
  //   blocked: ceil(width / B) * ceil(height / B) * B^2 (rows of blocks padded)
  //   Morton:  morton(W - 1, H - 1) + 1, W and H the powers of two >= width
  //            and height (the Z curve over the padded rectangle)
  // texels of texel_bytes each.
  std::uint64_t level_bytes(std::uint32_t width, std::uint32_t height, int texel_bytes) const;
};

// The Morton (Z-order) index: bit i of x goes to bit 2i, bit i of y to bit
// 2i + 1.
std::uint64_t morton_index(std::uint32_t x, std::uint32_t y);

// Throws std::invalid_argument unless block is a power of two in [1, 256].
void validate(const TextureLayout& layout);

using model::parse_layout_kind;
using model::to_string;

}  // namespace bm::tlm
