#include "bm/tlm/dram_channel.hpp"

#include <algorithm>

namespace bm::tlm {

double MemoryStats::row_hit_rate() const {
  const std::int64_t accesses = row_hits + row_misses;
  return accesses == 0 ? 0.0 : static_cast<double>(row_hits) / static_cast<double>(accesses);
}

double MemoryStats::utilization(Cycle cycles) const {
  if (cycles <= 0 || channels <= 0) return 0.0;
  return static_cast<double>(busy_cycles) / (static_cast<double>(cycles) * channels);
}

MemoryStats& MemoryStats::operator+=(const MemoryStats& other) {
  channels += other.channels;
  requests += other.requests;
  bytes += other.bytes;
  busy_cycles += other.busy_cycles;
  row_hits += other.row_hits;
  row_misses += other.row_misses;
  row_conflicts += other.row_conflicts;
  queue_delay += other.queue_delay;
  return *this;
}

DramChannel::DramChannel(const MemorySystemConfig& config)
    : dram_(config.dram),
      bytes_per_cycle_(config.bytes_per_cycle),
      queue_depth_(config.queue_depth),
      banks_(static_cast<std::size_t>(config.dram.banks)) {
  stats_.channels = 1;
}

Cycle DramChannel::queue_free(Cycle from) const {
  if (static_cast<int>(starts_.size()) < queue_depth_) return from;
  return std::max(from, starts_.front() + 1);
}

DramChannel::Access DramChannel::serve(Cycle enqueue, std::uint64_t address, int bytes) {
  const std::uint64_t row_index = address / static_cast<std::uint64_t>(dram_.row_bytes);
  const auto bank_index = static_cast<int>(row_index % static_cast<std::uint64_t>(dram_.banks));
  const std::uint64_t row = row_index / static_cast<std::uint64_t>(dram_.banks);
  Bank& bank = banks_[static_cast<std::size_t>(bank_index)];

  // In order: bus_free_ is past the previous start, so starts increase.
  const Cycle start = std::max({enqueue, bus_free_, bank.ready});
  const bool row_hit = bank.open && bank.row == row;
  const int latency = row_hit ? dram_.row_hit_latency : dram_.row_miss_latency;
  bus_free_ = start + (static_cast<Cycle>(bytes) + bytes_per_cycle_ - 1) / bytes_per_cycle_;
  if (timeline_ != nullptr) timeline_->add(start, bus_free_ - start);
  // Open page: the row stays open. A miss holds the bank for its precharge
  // and activate, the part of its latency a row hit does not pay.
  if (!row_hit && bank.open) ++stats_.row_conflicts;
  bank.ready = start + (latency - dram_.row_hit_latency);
  bank.open = true;
  bank.row = row;

  starts_.push_back(start);
  if (static_cast<int>(starts_.size()) > queue_depth_) starts_.pop_front();

  ++stats_.requests;
  stats_.bytes += bytes;
  stats_.busy_cycles += (static_cast<Cycle>(bytes) + bytes_per_cycle_ - 1) / bytes_per_cycle_;
  ++(row_hit ? stats_.row_hits : stats_.row_misses);
  stats_.queue_delay.add(start - enqueue);
  return {start, start + latency, row_hit, bank_index};
}

}  // namespace bm::tlm
