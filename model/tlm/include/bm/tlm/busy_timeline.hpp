#pragma once
// The cycles a memory's data bus was busy, binned by time: a request that
// starts on cycle s and holds the bus for n cycles adds one to every cycle
// of [s, s + n), counted in bins of kBusyGrain cycles, so that an interval
// series (interval_series.hpp) can show when in the frame memory was busy.
// Several memories may add to one timeline (their sum).
#include <cstdint>
#include <vector>

#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

inline constexpr Cycle kBusyGrain = 16;

class BusyTimeline {
 public:
  void add(Cycle start, Cycle cycles);  // start >= 0, cycles >= 0
  // Busy cycles in [from, to), both multiples of kBusyGrain.
  Cycle busy(Cycle from, Cycle to) const;
  const std::vector<Cycle>& bins() const { return bins_; }

 private:
  std::vector<Cycle> bins_;  // bin i: cycles [i, i + 1) x kBusyGrain
};

}  // namespace bm::tlm
