#pragma once
// What the scoreboard expects of every fragment out of the RTL: its value
// from the bit-accurate datapath (bm::model, called directly, not through the
// TLM) and the cycle it leaves the pipeline from the cycle-accurate TLM model
// (StageStamps::sink).
#include <cstdint>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/stage_timer.hpp"
#include "bm/tlm/token.hpp"

namespace bm::tb {

// The per-fragment saturation events the pipe carries to its sink
// (rtl/bm_pipe.sv flags_o), as bits.
enum FragmentFlag : int {
  kClipped = 1,          // the output code was clipped
  kA3Saturated = 2,      // a dot product saturated
  kRenormSaturated = 4,  // renormalization saturated a component
  kL2Saturated = 8,      // interpolation saturated a component
};

struct FragmentResult {
  std::int64_t code = 0;
  int flags = 0;
  int x = 0;
  int y = 0;
  tlm::Cycle sink = -1;  // the cycle the sink accepted it
  bool operator==(const FragmentResult& o) const {
    return code == o.code && flags == o.flags && x == o.x && y == o.y && sink == o.sink;
  }
};

// Values (sink = -1) of every fragment, in frame order.
std::vector<FragmentResult> datapath_results(const model::HostStream& host, const model::Params& p);

// The TLM model's sink cycle of every fragment, in frame order.
std::vector<tlm::Cycle> tlm_sink_cycles(const model::HostStream& host, const model::Params& p);
// Every stage's accept cycle of every fragment (TIMING.md's stamps), in frame
// order, and their sink cycles.
std::vector<tlm::StageStamps> tlm_stage_stamps(const model::HostStream& host,
                                               const model::Params& p);
std::vector<tlm::Cycle> sink_cycles(const std::vector<tlm::StageStamps>& stamps);

}  // namespace bm::tb
