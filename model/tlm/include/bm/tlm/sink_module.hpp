#pragma once
// The pixel sink of one pipe: accepts each fragment on the first cycle its
// seeded ready pattern allows (TIMING.md section 5) and hands each fragment,
// with its output code and every stamp, to the frame's collector, in the
// pipe's order.
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <functional>
#include <systemc>
#include <tlm>
#include <vector>

#include "bm/tlm/pipe_context.hpp"

namespace bm::tlm {

// Per-fragment results, indexed by the fragment's frame order.
struct FragmentRecords {
  std::vector<std::int64_t> codes;
  std::vector<StageStamps> stamps;
};

// The first cycle at or after `earliest` on which pipe `pipe`'s sink is
// ready (TIMING.md section 5).
Cycle sink_ready_cycle(const model::MicroArchParams& m, int pipe, Cycle earliest);

class SinkModule : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<SinkModule> in;

  using Accepted = std::function<void(const FragmentToken&)>;
  SinkModule(sc_core::sc_module_name name, const PipeContext& context, Accepted accepted);

  std::int64_t accepted() const { return accepted_; }
  Cycle backpressure_stall() const { return backpressure_stall_; }
  Cycle last_accept() const { return last_; }

 private:
  void b_transport(::tlm::tlm_generic_payload& payload, sc_core::sc_time& delay);

  const PipeContext& context_;
  Accepted accepted_fragment_;
  Cycle last_ = -1;
  std::int64_t accepted_ = 0;
  Cycle backpressure_stall_ = 0;
};

}  // namespace bm::tlm
