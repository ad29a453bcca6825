#pragma once
// The timing recurrence of one fixed-latency stage with an output FIFO and
// credit flow control (TIMING.md section 3):
//   a[k] = max(in[k], a[k-1] + II, p[k-D] + 1)
// Items arrive in order; after item k is accepted the caller reports its pop
// cycle p[k] (the next stage's accept) before offering item k+1.
#include <cstdint>
#include <deque>
#include <vector>

#include "bm/model/params.hpp"

namespace bm::tlm {

using Cycle = std::int64_t;

struct StageStats {
  std::int64_t items = 0;
  Cycle ii_stall = 0;      // cycles the initiation interval held items
  Cycle credit_stall = 0;  // cycles a full FIFO held items beyond that
  int peak_occupancy = 0;  // most items in the FIFO on one cycle, pop cycle included (exact mode)
};

class StageTimer {
 public:
  // latency is the cycles from accept to the output FIFO; credits = false
  // drops the FIFO term (the loosely-timed mode).
  StageTimer(model::StageTiming timing, bool credits);

  // a[k] for an item available at `in`; the caller then reports when the
  // item reaches the FIFO (arrived) and, later, when it leaves (popped).
  Cycle accept(Cycle in);
  void arrived(Cycle done);
  void popped(Cycle p);

  Cycle done(Cycle accepted) const { return accepted + timing_.latency; }
  const StageStats& stats() const { return stats_; }
  const model::StageTiming& timing() const { return timing_; }

 private:
  model::StageTiming timing_;
  bool credits_;
  Cycle last_accept_ = 0;
  bool any_ = false;
  // Pop cycles of the last fifo_depth items, a ring indexed by item number.
  std::vector<Cycle> pops_;
  std::int64_t popped_ = 0;
  // Pop cycles not before the newest done cycle: the items still in the
  // FIFO when the newest item arrives there (pops are in order).
  std::deque<Cycle> later_pops_;
  StageStats stats_;
};

}  // namespace bm::tlm
