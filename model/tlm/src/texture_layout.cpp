#include "bm/tlm/texture_layout.hpp"

#include <stdexcept>

namespace bm::tlm {

namespace {

// Spreads the 32 bits of v to the even bit positions of a 64-bit word (the
// classic shift-and-mask ladder).
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

std::uint64_t ceil_power_of_two(std::uint32_t v) {
  std::uint64_t p = 1;
  while (p < v) p <<= 1;
  return p;
}

}  // namespace

std::uint64_t morton_index(std::uint32_t x, std::uint32_t y) {
  return spread_bits(x) | (spread_bits(y) << 1);
}

void validate(const TextureLayout& layout) {
  if (layout.kind == LayoutKind::kBlocked &&
      (layout.block < 1 || layout.block > 256 || (layout.block & (layout.block - 1)) != 0)) {
    throw std::invalid_argument("texture layout: block " + std::to_string(layout.block) +
                                " is not a power of two in [1, 256]");
  }
}

std::uint64_t TextureLayout::address(std::uint32_t x, std::uint32_t y, std::uint64_t base,
                                     int texel_bytes, std::uint32_t width) const {
  const std::uint64_t n = static_cast<std::uint64_t>(texel_bytes);
  switch (kind) {
    case LayoutKind::kLinear:
      return base + (static_cast<std::uint64_t>(y) * width + x) * n;
    case LayoutKind::kBlocked: {
      const std::uint64_t b = static_cast<std::uint64_t>(block);
      const std::uint64_t blocks_per_row = (width + b - 1) / b;
      const std::uint64_t block_index = (y / b) * blocks_per_row + x / b;
      const std::uint64_t inside = (y % b) * b + x % b;
      return base + (block_index * b * b + inside) * n;
    }
    case LayoutKind::kMorton:
      return base + morton_index(x, y) * n;
  }
  return base;
}

std::uint64_t TextureLayout::level_bytes(std::uint32_t width, std::uint32_t height,
                                         int texel_bytes) const {
  const std::uint64_t n = static_cast<std::uint64_t>(texel_bytes);
  if (width == 0 || height == 0) return 0;
  switch (kind) {
    case LayoutKind::kLinear:
      return static_cast<std::uint64_t>(width) * height * n;
    case LayoutKind::kBlocked: {
      const std::uint64_t b = static_cast<std::uint64_t>(block);
      return ((width + b - 1) / b) * ((height + b - 1) / b) * b * b * n;
    }
    case LayoutKind::kMorton: {
      const std::uint64_t w = ceil_power_of_two(width);
      const std::uint64_t h = ceil_power_of_two(height);
      return (morton_index(static_cast<std::uint32_t>(w - 1), static_cast<std::uint32_t>(h - 1)) +
              1) *
             n;
    }
  }
  return 0;
}

}  // namespace bm::tlm
