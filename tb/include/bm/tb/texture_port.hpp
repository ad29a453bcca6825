#pragma once
// The texture memory behind every pipe's request/response port, for the RTL
// harness: the TLM's memory-system model (bm::tlm::MemorySystem, TIMING.md
// section 11, configured by the parameters' memory_system section as the
// simulator's) and the TLM's bytes (bm::tlm::texture_bytes: the angular
// texels, or with a filtering sampler the vector mip chain, level 0 first).
// The RTL issues linear texel addresses; the memory system sees them through
// the layout's address map (bm::tlm::texel_address_map), as the TLM's do.
//
// Port convention (rtl/bm_a2_fetch.sv, rtl/bm_a2_filter.sv; TIMING.md
// sections 4 and 11.5). All pipes' requests that appear on one cycle c are
// presented to the model together (arbitrate(c, ...)). A request the model
// accepts on cycle acc is handed over on acc: the pipe's req_ready is low
// from c until then, and the request stays on the port. Its response, in
// the pipe's order, is ready at r, and the memory drives resp_valid on
// cycle r - 1, so that A2's response register holds the texel from r. With
// latency 1 that is the request's own cycle.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/texel_address_map.hpp"

namespace bm::tb {

// The memory-system configuration the harness and the TLM share for a
// parameter set (bm::tlm::memory_system_config: the private port, or the
// shared system of memory_system.kind shared).
tlm::MemorySystemConfig texture_memory_config(const model::Params& p);
// The byte address of each level of the host's mip chain in that memory
// (bm::tlm::mip_level_bases).
std::vector<std::uint64_t> mip_level_addresses(const model::HostStream& host,
                                               const model::Params& p);

class TextureMemory {
 public:
  TextureMemory(const model::HostStream& host, const model::Params& p);

  // The request pipe `pipe` shows on cycle `cycle` (req_valid high). A
  // request already presented is not presented again. Requests of one
  // cycle are collected and presented together by present(). Throws
  // std::out_of_range for an address outside the texture.
  void offer(tlm::Cycle cycle, int pipe, std::uint64_t address);
  // Presents the requests offered on `cycle` (nondecreasing from call to call).
  void present(tlm::Cycle cycle);
  // Whether the memory takes pipe's request on `cycle` (its req_ready):
  // high with no request waiting, or on the waiting request's accept cycle.
  bool ready(tlm::Cycle cycle, int pipe) const;
  // The response to drive for `pipe` on `cycle`, if one is due: its word.
  bool response(tlm::Cycle cycle, int pipe, std::uint64_t& word) const;
  // After the clock edge that ends `cycle`: the request taken on it and the
  // responses driven on it are done.
  void retire(tlm::Cycle cycle);
  bool idle() const;
  std::int64_t requests() const { return requests_; }

 private:
  struct Pending {
    tlm::Cycle drive = 0;  // r - 1
    std::uint64_t word = 0;
  };
  struct Pipe {
    bool waiting = false;  // a presented request not yet handed over
    tlm::Cycle accepted = 0;
    bool offered = false;  // offered on the current cycle, not yet presented
    std::uint64_t address = 0;
    std::deque<Pending> pending;
  };
  std::uint64_t word_at(std::uint64_t address) const;

  int texel_bytes_;
  std::vector<unsigned char> bytes_;  // the linear image
  tlm::TexelAddressMap map_;
  tlm::MemorySystem system_;
  std::vector<Pipe> pipes_;
  std::int64_t requests_ = 0;
};

}  // namespace bm::tb
