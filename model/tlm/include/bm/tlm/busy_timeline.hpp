#pragma once
// The cycles a memory's data bus was busy, binned by time: a request that
// starts on cycle s and holds the bus for n cycles adds one to every cycle
// of [s, s + n), counted in bins of kBusyGrain cycles, so that an interval
// series (interval_series.hpp) can show when in the frame memory was busy.
// Several memories may add to one timeline (their sum).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

inline constexpr Cycle kBusyGrain = 16;

class BusyTimeline {
 public:
  void add(Cycle start, Cycle cycles);  // start >= 0, cycles >= 0
  // Busy cycles in [from, to), both multiples of kBusyGrain.
  Cycle busy(Cycle from, Cycle to) const;
  // Every bin up to end(), as one vector (a copy).
  std::vector<Cycle> bins() const;
  Cycle total() const { return total_; }
  // One past the last busy cycle (0 when nothing was added).
  Cycle end() const { return end_; }

 private:
  // Bin i counts cycles [i, i + 1) x kBusyGrain, at most kBusyGrain per
  // memory. The bins live in blocks of 2^16 that never move: a frame of 67
  // million cycles needs 4.2 million bins, which one growing vector would
  // hold at up to twice their size, and three times while it moves them.
  static constexpr int kBlockBits = 16;
  using Block = std::array<std::uint32_t, std::size_t{1} << kBlockBits>;
  std::uint32_t& bin(std::size_t b);
  Cycle bin_value(std::size_t b) const;

  Cycle total_ = 0;
  Cycle end_ = 0;
  std::vector<std::unique_ptr<Block>> blocks_;
};

}  // namespace bm::tlm
