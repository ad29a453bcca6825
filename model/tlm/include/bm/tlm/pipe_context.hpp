#pragma once
// What every module of one pipe shares: the parameters, the host's stream,
// the clock, the timing mode and the datapath's event counters.
#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/model/pipeline.hpp"
#include "bm/tlm/busy_timeline.hpp"
#include "bm/tlm/token.hpp"

namespace bm::tlm {

struct PipeContext {
  const model::Params* params = nullptr;
  const model::HostStream* host = nullptr;
  Clock clock;
  int pipe = 0;
  bool credits = true;  // false in the loosely-timed mode
  // The exact mode's fragments per transaction, which L2, A1, A2 and A3
  // accept before their pops come back (StageTimer's batch).
  std::int64_t batch = 1;
  model::DatapathCounters counters;
  BusyTimeline* memory_busy = nullptr;  // the memories' bus cycles, all pipes
};

}  // namespace bm::tlm
