#include "bm/tlm/texel_address_map.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace bm::tlm {

TexelAddressMap::TexelAddressMap(std::vector<LevelSize> levels, int texel_bytes,
                                 TextureLayout layout)
    : levels_(std::move(levels)), texel_bytes_(texel_bytes), layout_(layout) {
  validate(layout_);
  linear_bases_.push_back(0);
  mapped_bases_.push_back(0);
  for (const LevelSize& l : levels_) {
    linear_bases_.push_back(linear_bases_.back() + static_cast<std::uint64_t>(l.width) * l.height *
                                                       static_cast<std::uint64_t>(texel_bytes_));
    mapped_bases_.push_back(mapped_bases_.back() +
                            layout_.level_bytes(l.width, l.height, texel_bytes_));
  }
}

std::uint64_t TexelAddressMap::map(std::uint64_t linear) const {
  if (linear >= linear_bytes()) {
    throw std::out_of_range("texel address " + std::to_string(linear) + " is past the texture's " +
                            std::to_string(linear_bytes()) + " bytes");
  }
  if (layout_.kind == LayoutKind::kLinear) return linear;
  // The level: the last base at or below the address.
  const auto next = std::upper_bound(linear_bases_.begin(), linear_bases_.end(), linear);
  const auto level = static_cast<std::size_t>(next - linear_bases_.begin()) - 1;
  const std::uint64_t word =
      (linear - linear_bases_[level]) / static_cast<std::uint64_t>(texel_bytes_);
  const std::uint64_t byte =
      (linear - linear_bases_[level]) % static_cast<std::uint64_t>(texel_bytes_);
  const std::uint32_t w = levels_[level].width;
  return layout_.address(static_cast<std::uint32_t>(word % w), static_cast<std::uint32_t>(word / w),
                         mapped_bases_[level], texel_bytes_, w) +
         byte;
}

std::vector<unsigned char> TexelAddressMap::lay_out(
    const std::vector<unsigned char>& linear) const {
  if (linear.size() != linear_bytes()) {
    throw std::invalid_argument("TexelAddressMap: an image of " + std::to_string(linear.size()) +
                                " bytes for a map of " + std::to_string(linear_bytes()));
  }
  if (layout_.kind == LayoutKind::kLinear) return linear;
  std::vector<unsigned char> out(mapped_bytes(), 0);
  const auto n = static_cast<std::uint64_t>(texel_bytes_);
  for (std::uint64_t a = 0; a < linear.size(); a += n) {
    std::memcpy(out.data() + map(a), linear.data() + a, n);
  }
  return out;
}

TexelAddressMap texel_address_map(const model::HostStream& host, const model::Params& p) {
  std::vector<LevelSize> levels;
  if (host.mips != nullptr) {
    for (const model::VectorTexture& l : host.mips->levels) {
      levels.push_back({static_cast<std::uint32_t>(l.width), static_cast<std::uint32_t>(l.height)});
    }
  } else {
    levels.push_back({static_cast<std::uint32_t>(host.texture->width),
                      static_cast<std::uint32_t>(host.texture->height)});
  }
  const model::MemorySystemParams& ms = p.microarchitecture.memory_system;
  return TexelAddressMap(std::move(levels), model::texel_bytes(p),
                         TextureLayout{ms.layout, ms.layout_block});
}

}  // namespace bm::tlm
