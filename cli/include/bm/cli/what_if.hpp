#pragma once
// `simulate --what-if`: the frame rerun with each single change an architect
// would try next, ranked by the speed-up it gives, so the configuration to
// try next is the first row. Every change is a valid parameter set that
// differs from the run's in one respect:
//   pipes        one more pipe
//   fifos        every FIFO 50% deeper (L1, L2, A1, A3 and A2's, rounded up)
//   bandwidth    twice the texture memory's bytes per cycle
//   cache        twice the texel cache (the L1 per pipe of a shared system),
//                when there is one
//   latency      half the texture memory's latency (the DRAM's row hit and
//                miss latencies of a shared system), when above 1
//   ii-<stage>   a stage with an initiation interval above 1 fully pipelined
//   sink         a sink that is always ready, when it is not: not a change
//                of the pipe but of what it feeds, shown so that a frame held
//                by its consumer reads as such
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::cli {

struct WhatIfChange {
  std::string name;         // pipes, fifos, bandwidth, cache, latency, ii-l1, ..., sink
  std::string description;  // "one more pipe (microarchitecture.pipes 1 -> 2)"
  model::Params params;     // the run's parameters with this change alone
};

// The changes that apply to p, in the order above; each passes validate().
std::vector<WhatIfChange> what_if_changes(const model::Params& p);

struct WhatIfOutcome {
  std::string name;
  std::string description;
  bm::tlm::Cycle cycles = 0;
  double speedup = 0.0;  // the run's cycles / these cycles
};

// Runs every change (run_one simulates the same frame with the parameters it
// is given) and ranks them by speed-up, largest first; ties keep the order
// above. Throws UsageError when no change applies.
std::vector<WhatIfOutcome> run_what_if(
    const model::Params& p, bm::tlm::Cycle base_cycles,
    const std::function<bm::tlm::Cycle(const model::Params&, const std::string&)>& run_one);

nlohmann::ordered_json what_if_json(const std::vector<WhatIfOutcome>& outcomes);
void print_what_if(std::ostream& out, const std::vector<WhatIfOutcome>& outcomes,
                   bm::tlm::TimingMode mode);

}  // namespace bm::cli
