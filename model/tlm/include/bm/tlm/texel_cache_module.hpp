#pragma once
// The texel cache of one pipe, after Kugler's (1998) coherence cache:
// `cache_bytes` of `cache_line_bytes` lines, `cache_ways`-way set associative,
// least recently used replacement, allocate on a read miss. A TLM-2.0 target
// towards the texel fetch and an initiator towards the texture memory; a hit
// answers after `cache_hit_latency` cycles, a miss after the line's memory
// read plus that.
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

class TexelCacheModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TexelCacheModule> in;
  tlm_utils::simple_initiator_socket<TexelCacheModule> memory;

  TexelCacheModule(sc_core::sc_module_name name, const PipeContext& context);

  std::int64_t hits() const { return hits_; }
  std::int64_t misses() const { return misses_; }

 private:
  struct Way {
    bool valid = false;
    std::uint64_t tag = 0;
    std::uint64_t last_use = 0;
  };

  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  // The way holding `line` in its set, filling the least recently used one
  // on a miss; sets `hit`.
  int lookup(std::uint64_t line, bool& hit);

  const PipeContext& context_;
  int line_bytes_;
  int ways_;
  std::uint64_t sets_;
  std::vector<Way> tags_;             // sets x ways
  std::vector<unsigned char> lines_;  // sets x ways x line bytes
  std::uint64_t clock_ = 0;           // use counter for LRU
  ::tlm::tlm_generic_payload fill_;
  std::int64_t hits_ = 0;
  std::int64_t misses_ = 0;
};

}  // namespace bm::tlm
