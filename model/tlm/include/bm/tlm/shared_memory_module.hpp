#pragma once
// The shared texture memory system in the TLM (TIMING.md section 11): one
// TLM-2.0 target, with a socket for every pipe's A2, in front of
// bm::tlm::MemorySystem and one copy of the texture in memory_system.layout.
//
// MemorySystem must see the requests of all pipes in cycle order, and each
// pipe's simulation runs ahead on its own. So the pipes run as SystemC
// threads, and a request waits in b_transport until no other pipe can still
// present an earlier one: every pipe that has not finished has a request
// waiting. Then the waiting requests of the earliest cycle are arbitrated
// together, and those pipes go on. A pipe's next request depends only on its
// own earlier fragments, whose responses it has, so this never deadlocks and
// gives the exact order (a conservative, Chandy-Misra style synchronization).
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/pipe_context.hpp"
#include "bm/tlm/texel_address_map.hpp"

namespace bm::tlm {

// On a texel read: the cycle the memory system accepted it (>= the issue
// cycle), which decides when A2 may present its next request. A memory that
// does not set it accepts every request on its issue cycle.
class MemoryAcceptExtension : public ::tlm::tlm_extension<MemoryAcceptExtension> {
 public:
  Cycle accepted = -1;
  ::tlm::tlm_extension_base* clone() const override {
    auto* e = new MemoryAcceptExtension;
    e->accepted = accepted;
    return e;
  }
  void copy_from(const ::tlm::tlm_extension_base& other) override {
    accepted = static_cast<const MemoryAcceptExtension&>(other).accepted;
  }
};

class SharedMemoryModule : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<SharedMemoryModule> socket;  // bind in pipe order

  SharedMemoryModule(sc_core::sc_module_name name, const model::Params& p,
                     const model::HostStream& host, Clock clock);

  // Pipe `pipe` presents no more requests (its source has sent its last
  // fragment and that fragment came back).
  void finished(int pipe);
  void record_busy(BusyTimeline* timeline) { system_.record_busy(timeline); }
  const MemorySystemStats& stats() const { return system_.stats(); }
  const MemorySystemConfig& config() const { return system_.config(); }

 private:
  void b_transport(int pipe, ::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);
  // Arbitrates the earliest cycle's requests while every unfinished pipe has
  // one waiting.
  void serve_ready();

  struct PipeSlot {
    bool waiting = false;
    bool finished = false;
    Cycle cycle = 0;
    MemoryRequest request;
    MemoryResponse response;
  };

  Clock clock_;
  MemorySystem system_;
  TexelAddressMap map_;
  std::vector<unsigned char> bytes_;  // laid out
  std::vector<PipeSlot> slots_;
  sc_core::sc_event served_;
};

}  // namespace bm::tlm
