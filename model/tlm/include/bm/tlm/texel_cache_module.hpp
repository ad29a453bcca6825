#pragma once
// The texel cache of one pipe, after Kugler's (1998) coherence cache:
// `cache_bytes` of `cache_line_bytes` lines, `cache_ways`-way set associative,
// least recently used replacement, allocate on a read miss. A TLM-2.0 target
// towards the texel fetch and an initiator towards the texture memory; a hit
// answers after `cache_hit_latency` cycles, a miss after the line's memory
// read plus that. The tags and their replacement are CacheTags'; this module
// holds the lines' bytes.
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/memory_timing.hpp"
#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

class TexelCacheModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TexelCacheModule> in;
  tlm_utils::simple_initiator_socket<TexelCacheModule> memory;

  TexelCacheModule(sc_core::sc_module_name name, const PipeContext& context);

  std::int64_t hits() const { return tags_.hits(); }
  std::int64_t misses() const { return tags_.misses(); }

 private:
  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);

  const PipeContext& context_;
  int line_bytes_;
  int ways_;
  CacheTags tags_;
  std::vector<unsigned char> lines_;  // sets x ways x line bytes
  ::tlm::tlm_generic_payload fill_;
};

}  // namespace bm::tlm
