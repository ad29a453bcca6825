#include "bm/tlm/busy_timeline.hpp"

#include <algorithm>
#include <stdexcept>

namespace bm::tlm {

void BusyTimeline::add(Cycle start, Cycle cycles) {
  if (start < 0 || cycles < 0) throw std::invalid_argument("BusyTimeline: a negative cycle");
  Cycle c = start;
  const Cycle end = start + cycles;
  total_ += cycles;
  if (cycles > 0) end_ = std::max(end_, end);
  while (c < end) {
    const auto bin_index = static_cast<std::size_t>(c / kBusyGrain);
    const Cycle bin_end = (c / kBusyGrain + 1) * kBusyGrain;
    const Cycle take = std::min(end, bin_end) - c;
    bin(bin_index) += static_cast<std::uint32_t>(take);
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
    sum += bin_value(static_cast<std::size_t>(b));
  }
  return sum;
}

std::vector<Cycle> BusyTimeline::bins() const {
  std::vector<Cycle> out(static_cast<std::size_t>((end_ + kBusyGrain - 1) / kBusyGrain), 0);
  for (std::size_t b = 0; b < out.size(); ++b) out[b] = bin_value(b);
  return out;
}

Cycle BusyTimeline::bin_value(std::size_t b) const {
  const std::size_t block = b >> kBlockBits;
  if (block >= blocks_.size() || !blocks_[block]) return 0;  // never busy
  return (*blocks_[block])[b & ((std::size_t{1} << kBlockBits) - 1)];
}

std::uint32_t& BusyTimeline::bin(std::size_t b) {
  const std::size_t block = b >> kBlockBits;
  if (blocks_.size() <= block) blocks_.resize(block + 1);
  if (!blocks_[block]) blocks_[block] = std::make_unique<Block>();  // zeroed
  return (*blocks_[block])[b & ((std::size_t{1} << kBlockBits) - 1)];
}

}  // namespace bm::tlm
