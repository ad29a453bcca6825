#include "bm/tlm/busy_timeline.hpp"

#include <algorithm>
#include <stdexcept>

namespace bm::tlm {

void BusyTimeline::add(Cycle start, Cycle cycles) {
  if (start < 0 || cycles < 0) throw std::invalid_argument("BusyTimeline: a negative cycle");
  Cycle c = start;
  const Cycle end = start + cycles;
  while (c < end) {
    const auto bin = static_cast<std::size_t>(c / kBusyGrain);
    const Cycle bin_end = (c / kBusyGrain + 1) * kBusyGrain;
    const Cycle take = std::min(end, bin_end) - c;
    if (bins_.size() <= bin) bins_.resize(bin + 1, 0);
    bins_[bin] += take;
    c += take;
  }
}

Cycle BusyTimeline::busy(Cycle from, Cycle to) const {
  if (from % kBusyGrain != 0 || to % kBusyGrain != 0 || from > to) {
    throw std::invalid_argument("BusyTimeline: [" + std::to_string(from) + ", " +
                                std::to_string(to) + ") is not a range of whole bins");
  }
  Cycle sum = 0;
  for (Cycle b = from / kBusyGrain; b < to / kBusyGrain; ++b) {
    if (static_cast<std::size_t>(b) < bins_.size()) sum += bins_[static_cast<std::size_t>(b)];
  }
  return sum;
}

}  // namespace bm::tlm
