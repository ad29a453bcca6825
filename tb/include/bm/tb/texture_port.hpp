#pragma once
// The texture memory behind one pipe's request/response port, for the RTL
// harness: the same latency model as the TLM (bm::tlm::TexelMemoryTiming,
// TIMING.md section 4) and the same bytes (bm::tlm::texture_bytes).
//
// Port convention (rtl/bm_a2_fetch.sv): a request handed over on cycle a
// gets its data at d = the model's data cycle; responses leave in order, one
// per cycle, r[k] = max(d[k], r[k-1] + 1), and the memory drives resp_valid
// on cycle r[k] - 1, so that A2's response register holds the texel from
// r[k]. With latency 1 that is the request's own cycle.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/memory_timing.hpp"

namespace bm::tb {

class TexturePort {
 public:
  TexturePort(const model::HostStream& host, const model::Params& p);

  // A request handed over on cycle `cycle`; throws std::out_of_range for an
  // address outside the texture.
  void request(tlm::Cycle cycle, std::uint64_t address);
  // The response to drive on cycle `cycle`, if one is due: its texel word.
  bool response(tlm::Cycle cycle, std::uint64_t& word) const;
  // Drop the response driven on `cycle` (after the clock edge that took it).
  void retire(tlm::Cycle cycle);
  bool idle() const { return pending_.empty(); }

 private:
  struct Pending {
    tlm::Cycle drive = 0;  // r - 1
    std::uint64_t word = 0;
  };
  int texel_bytes_;
  std::vector<unsigned char> bytes_;
  tlm::TexelMemoryTiming timing_;
  tlm::Cycle last_response_ = -1;
  std::deque<Pending> pending_;
};

}  // namespace bm::tb
