#pragma once
// The texture memory of one pipe: a TLM-2.0 target holding the bump texture
// words (or, for a filtering sampler, the vector texels' mip chain), answering reads in order after
// `memory_latency` cycles, with a port that moves `memory_bytes_per_cycle` (TIMING.md section 4;
// the arithmetic is MemoryPort's). A loosely-timed target: it adds to the annotated delay and never
// waits.
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/memory_timing.hpp"
#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

class TextureMemoryModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TextureMemoryModule> socket;

  TextureMemoryModule(sc_core::sc_module_name name, const PipeContext& context);

  std::int64_t bytes_read() const { return port_.bytes_read(); }
  std::int64_t requests() const { return port_.requests(); }

 private:
  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);

  const PipeContext& context_;
  // The memory's image: the angular texture's own words when they are in
  // the parameters' format (every pipe's memory then reads the one copy),
  // else a copy made for this memory in `own_`.
  std::vector<unsigned char> own_;
  const unsigned char* bytes_ = nullptr;
  std::size_t size_ = 0;
  MemoryPort port_;
};

// The texture as texture-memory bytes: one little-endian word per texel,
// row 0 first, theta code above phi code, in the parameters' word format
// (a copy of texture.bytes() when the texture already is in it).
std::vector<unsigned char> texture_bytes(const model::AngularTexture& texture,
                                         const model::Params& p);
// A filtering sampler's texture: the vector texels' mip chain, level 0
// first, each level row by row, one little-endian word per texel
// (DATAPATH.md 5a), the levels one after another.
std::vector<unsigned char> texture_bytes(const model::VectorMipChain& chain,
                                         const model::Params& p);
// Each level's first byte in that image.
std::vector<std::uint64_t> mip_level_bases(const model::VectorMipChain& chain, int texel_bytes);

}  // namespace bm::tlm
