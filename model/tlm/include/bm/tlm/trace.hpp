#pragma once
// Waveforms of a finished simulation. The model has no clock process (its
// timing comes from the recurrences of TIMING.md), so a waveform is
// reconstructed afterwards from the per-fragment stamps and the stage
// latencies, and replayed in a SystemC context of its own, one clock period
// at a time, into a VCD written with sc_trace.
//
// The signals of stage s on cycle c, for item k of the stage (a triangle at
// L1, a fragment elsewhere) with accept cycle a[k], FIFO arrival d[k] (a[k] +
// latency; the response cycle r[k] at A2) and pop cycle p[k] (the next
// stage's accept; at L1 the L2 accept of the triangle's last fragment):
//   accept    = some a[k] == c
//   occupancy = #{k : d[k] <= c <= p[k]} (TIMING.md section 3); an item
//               still counts on the cycle it is popped, so a downstream
//               accept always sees valid = 1; the reported peak occupancy
//               is the maximum of this over all cycles of the run
//   valid     = occupancy > 0
//   ready     = c >= a[last] + II (a[last]: the last accept before c) and,
//               in the exact mode, fewer than D items accepted before c and
//               not popped before c (the credit term of the recurrence,
//               a[k] >= p[k - D] + 1); an accept implies ready, and ready
//               without accept means the input had nothing to offer
// The sink has no output FIFO (valid and occupancy stay 0); its ready is the
// seeded ready pattern.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tlm {

// A window of cycles [begin, end); files stay bounded by its length.
struct TraceWindow {
  Cycle begin = 0;
  Cycle end = 0;
};
inline constexpr Cycle kMaxTraceWindowCycles = 1000000;

// Stages in pipe order, as the trace and the reports name them.
inline constexpr int kTracedStages = 6;
inline constexpr std::array<const char*, kTracedStages> kTracedStageNames = {"l1", "l2", "a1",
                                                                             "a2", "a3", "sink"};

// The signals of one stage on one cycle.
struct StageSignals {
  bool accept = false;  // the stage accepted an item on this cycle
  bool valid = false;   // its output FIFO holds an item (occupancy > 0)
  bool ready = false;   // neither its initiation interval nor a full FIFO blocks an accept
  int occupancy = 0;    // items in its output FIFO, the one being popped included
};

// Reconstructs the signals of every pipe and stage, cycle by cycle, from the
// fragments' stamps: fed during the run (add, each pipe's fragments in
// order, SimulationOptions::on_fragment; then finish) or from a result's
// records. Only the items that touch the window are kept, so memory stays
// bounded by the window rather than by the frame.
class WaveformReplay {
 public:
  WaveformReplay(const model::Params& params, TimingMode mode, TraceWindow window);
  WaveformReplay(const SimulationResult& result, const model::Params& params, TraceWindow window);

  void add(int pipe, const StageStamps& f);
  // After the last add: the triangles still in L1 leave it.
  void finish();

  int pipes() const { return static_cast<int>(pipes_.size()); }
  // Moves to cycle c, which must be inside the window and not before the
  // previous call's cycle, and returns the signals of every stage of the pipe
  // there.
  void advance(Cycle c);
  const std::array<StageSignals, kTracedStages>& signals(int pipe) const {
    return pipes_[static_cast<std::size_t>(pipe)].now;
  }

 private:
  struct Item {
    Cycle accept;
    Cycle done;  // reaches the output FIFO
    Cycle pop;   // leaves it: the next stage's accept
  };
  struct StageTrack {
    int ii = 1;
    int depth = 0;             // 0: no credit limit (the sink, or the loosely-timed mode)
    Cycle accept_before = -1;  // the last accept before the window's items, if any
    std::vector<Item> items;   // in order; accept, done and pop each ascend
    std::size_t accepted = 0;  // items with accept < c
    std::size_t arrived = 0;   // items with done <= c
    std::size_t popped = 0;    // items with pop < c
  };
  struct PipeTrack {
    int pipe = 0;
    std::array<StageTrack, kTracedStages> stages;
    std::array<StageSignals, kTracedStages> now;
    bool in_triangle = false;  // the set-up of `triangle` is in L1 (while added)
    Item triangle{};
  };

  void add(StageTrack& s, const Item& item);

  TraceWindow window_;
  model::MicroArchParams m_;
  std::uint64_t seed_ = 0;
  double sink_ready_probability_ = 1.0;
  std::vector<PipeTrack> pipes_;
};

// Writes the VCD of the window to `path`, which must end in ".vcd" (SystemC
// appends the extension to the name it is given). Signals are
// `clk`, `cycle` (the cycle number) and pipe<P>.<stage>.{accept, valid, ready,
// occupancy}; VCD time zero is the window's first cycle, and cycle c begins
// (c - begin) clock periods later, on the rising edge of clk. Runs in a fresh
// SystemC context. Throws std::runtime_error naming the file if it cannot be
// written; a partly written file is then removed.
void write_vcd_trace(const std::string& path, const SimulationResult& result,
                     const model::Params& params, TraceWindow window);
// The same from a finished replay of the window (consumed: it advances).
void write_vcd_trace(const std::string& path, WaveformReplay& replay,
                     const model::Params& params, TraceWindow window);

}  // namespace bm::tlm
