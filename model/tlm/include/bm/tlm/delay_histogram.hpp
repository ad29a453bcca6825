#pragma once
// A distribution of waiting times in cycles, in power-of-two bins: bin 0
// holds delay 0 and bin i >= 1 holds [2^(i-1), 2^i - 1], so that a 1-cycle
// hiccup and a 300-cycle queue are both readable on one axis.
#include <cstdint>
#include <vector>

#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

class DelayHistogram {
 public:
  void add(Cycle delay);  // delay >= 0

  std::int64_t count() const { return count_; }
  Cycle total() const { return total_; }
  Cycle max() const { return max_; }
  double mean() const;  // 0 with no samples
  // bins()[i] counts the delays in bin i; trailing empty bins are absent.
  const std::vector<std::int64_t>& bins() const { return bins_; }
  static int bin_of(Cycle delay);
  static Cycle bin_low(int bin);   // smallest delay of the bin
  static Cycle bin_high(int bin);  // largest delay of the bin

  DelayHistogram& operator+=(const DelayHistogram& other);

 private:
  std::vector<std::int64_t> bins_;
  std::int64_t count_ = 0;
  Cycle total_ = 0;
  Cycle max_ = 0;
};

}  // namespace bm::tlm
