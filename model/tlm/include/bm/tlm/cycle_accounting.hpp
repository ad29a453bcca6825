#pragma once
// Where a frame's cycles went, per stage, as shares that add up to the
// frame (TIMING.md section 13). Every cycle of every pipe is, for each stage,
// exactly one of:
//   busy      the stage accepted an item
//   ii        an item was there, held by the initiation interval (A2: still
//             issuing the previous fragment's texel requests)
//   blocked   an item was there, interval met, but no credit: the output
//             FIFO was full (the sink: its ready pattern held it)
//   setup     L2: the fragment was there, its triangle's set-up was not
//   memory    A3: the fragment was in A2 waiting for its texels (from the
//             memory taking its last request to its response)
//   starved   nothing to take
// computed from the fragments' stamps, during the run (CycleAccountant, fed
// at the sink) or after it from the records. The bottleneck is the
// stage and cause of lost cycles, of ii, setup, memory and blocked-at-the-
// sink, with the largest share (starved and blocked elsewhere are symptoms of
// a limit up- or downstream); below 1% nothing limits but the source.
#include <array>
#include <string>
#include <vector>

#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tlm {

enum class CycleUse { kBusy, kIi, kBlocked, kSetup, kMemory, kStarved };
inline constexpr int kCycleUses = 6;

struct StageAccounting {
  std::string stage;                       // l1, l2, a1, a2, a3, sink
  std::array<Cycle, kCycleUses> cycles{};  // summed over pipes
  Cycle total = 0;                         // pipes x frame cycles
  double share(CycleUse u) const;
};

struct Bottleneck {
  std::string stage;
  CycleUse use = CycleUse::kBusy;
  double share = 0.0;
  std::string explanation;  // one line
};

struct CycleAccounting {
  std::vector<StageAccounting> stages;  // pipeline order
  Bottleneck bottleneck;
};

// The accounting of a run fed a fragment at a time, each pipe's in its order
// (SimulationOptions::on_fragment), and finished with the frame's cycles.
// Holds a few cycles per stage and pipe, whatever the frame's length.
class CycleAccountant {
 public:
  explicit CycleAccountant(const model::Params& p);
  void add(int pipe, const StageStamps& s);
  CycleAccounting finish(Cycle frame) const;

  // A stage's cycles so far: those before the last item's accept.
  struct Running {
    Cycle after = 0;    // first cycle after the previous accept
    Cycle allowed = 0;  // the previous item's interval ends here
    std::array<Cycle, kCycleUses> cycles{};
  };

 private:
  struct PipeAccount {
    std::array<Running, 6> stages;
    Cycle setup_done = 0;
  };
  model::MicroArchParams m_;
  std::vector<PipeAccount> pipes_;
};

// From the records of a run (SimulationOptions::records).
CycleAccounting cycle_accounting(const SimulationResult& r, const model::Params& p);

std::string to_string(CycleUse u);

}  // namespace bm::tlm
