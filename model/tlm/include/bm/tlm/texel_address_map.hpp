#pragma once
// The texture memory's address map (TIMING.md section 11.1): A2 addresses a
// texel as the linear byte address of its level's row-major image (the
// level's base + (j width + i) texel bytes, levels one after another, as in
// section 4), and the shared memory system places it by the layout. Linear
// maps every address to itself; blocked and Morton move a texel's word to
// its block or Z-curve position within the level's padded region. The RTL
// issues the same linear addresses, so the layout is a property of the
// memory system and the harness applies this map as the TLM does.
#include <cstdint>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/texture_layout.hpp"

namespace bm::tlm {

struct LevelSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

class TexelAddressMap {
 public:
  TexelAddressMap(std::vector<LevelSize> levels, int texel_bytes, TextureLayout layout);

  // The layout address of the texel word at linear byte address `linear`;
  // throws std::out_of_range past the last level.
  std::uint64_t map(std::uint64_t linear) const;
  // The linear image's bytes, and the laid-out image's (padding included).
  std::uint64_t linear_bytes() const { return linear_bases_.back(); }
  std::uint64_t mapped_bytes() const { return mapped_bases_.back(); }
  // The laid-out image of a linear one: each word moved to map(its address),
  // the padding zero.
  std::vector<unsigned char> lay_out(const std::vector<unsigned char>& linear) const;

 private:
  std::vector<LevelSize> levels_;
  int texel_bytes_;
  TextureLayout layout_;
  std::vector<std::uint64_t> linear_bases_;  // one past the last level at the end
  std::vector<std::uint64_t> mapped_bases_;
};

// The map of the texture the stream's A2 reads: the vector mip chain with a
// filtering sampler, else the angular texture; the layout memory_system.layout.
TexelAddressMap texel_address_map(const model::HostStream& host, const model::Params& p);

}  // namespace bm::tlm
