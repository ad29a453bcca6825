#pragma once
// A frame's phases: the run cut into intervals of N cycles, and for each the
// fragments the sinks took, how many fragments were waiting where (the mean
// over the interval's cycles, all pipes together), and how busy memory was
// (TIMING.md section 12). Computed from the fragments' stamps, during the run
// (IntervalAccumulator, fed at the sink) or after it from the records, and
// from the memories' busy timeline.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tlm {

struct IntervalRow {
  Cycle start = 0;  // [start, end)
  Cycle end = 0;
  std::int64_t fragments_done = 0;  // sink accepts
  // Mean number of fragments, over the interval's cycles, in each wait:
  // offered, not yet taken by L2 (the set-up, L2, and the rasterizer's
  // backlog: offers come at the source's rate whatever the pipe takes)
  double setup = 0.0;
  double a1_input = 0.0;     // out of L2's pipeline, not yet taken by A1
  double a2_input = 0.0;     // out of A1's pipeline, not yet taken by A2 (A2's FIFO, its port)
  double fetch = 0.0;        // in A2, from its accept to its last texel (memory)
  double a3_input = 0.0;     // texels there, not yet taken by A3
  double sink = 0.0;         // out of A3's pipeline, not yet taken by the sink
  double memory_busy = 0.0;  // share of the memories' bus cycles used
};

struct IntervalSeries {
  Cycle interval = 0;
  std::vector<IntervalRow> rows;
};

// N is a multiple of kBusyGrain; 0 chooses about 200 intervals. Throws
// std::invalid_argument for another N.
IntervalSeries interval_series(const SimulationResult& r, const model::Params& p, Cycle interval);

// The series fed a fragment at a time (SimulationOptions::on_fragment, any
// order) and finished with the run's result. Each stage's wait is counted
// in bins of `interval` cycles, or of kBusyGrain with interval 0 (the
// interval is chosen once the cycles are known): 104 bytes a bin, as a
// wait is added to its first and last bins and to the count of waits
// spanning those between, whatever its length.
class IntervalAccumulator {
 public:
  // Throws std::invalid_argument as interval_series does.
  IntervalAccumulator(const model::Params& p, Cycle interval);
  void add(const StageStamps& t);
  IntervalSeries finish(const SimulationResult& r) const;

 private:
  struct Wait {
    std::vector<Cycle> partial;  // cycles of waits that start or end in the bin
    std::vector<Cycle> spans;    // waits covering the bins from here on, less those ended
  };
  void spread(Wait& w, Cycle from, Cycle to);
  void reach(std::size_t bins);

  Cycle interval_;
  Cycle bin_;
  model::MicroArchParams m_;
  std::vector<std::int64_t> done_;
  std::array<Wait, 6> waits_;
};

// The series as CSV, one row per interval, a header first.
std::string interval_csv(const IntervalSeries& s);

}  // namespace bm::tlm
