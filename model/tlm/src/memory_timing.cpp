#include "bm/tlm/memory_timing.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bm::tlm {

MemoryPort::MemoryPort(int latency, int bytes_per_cycle)
    : latency_(latency), bytes_per_cycle_(bytes_per_cycle) {
  if (latency < 1) throw std::invalid_argument("MemoryPort: latency below 1");
  if (bytes_per_cycle < 1) throw std::invalid_argument("MemoryPort: bytes per cycle below 1");
}

Cycle MemoryPort::serve(Cycle issue, int bytes) {
  if (bytes < 1) throw std::invalid_argument("MemoryPort: a request of no bytes");
  const Cycle start = std::max(issue, free_);
  free_ = start + (static_cast<Cycle>(bytes) + bytes_per_cycle_ - 1) / bytes_per_cycle_;
  if (timeline_ != nullptr) timeline_->add(start, free_ - start);
  bytes_read_ += bytes;
  ++requests_;
  return start + latency_;
}

std::int64_t MemoryPort::bytes_read() const { return bytes_read_; }

std::int64_t MemoryPort::requests() const { return requests_; }

namespace {

std::uint64_t sets_of(int cache_bytes, int line_bytes, int ways) {
  if (line_bytes < 1 || ways < 1 || cache_bytes < line_bytes * ways ||
      cache_bytes % (line_bytes * ways) != 0) {
    throw std::invalid_argument("CacheTags: " + std::to_string(cache_bytes) +
                                " bytes are not a whole number of sets of " + std::to_string(ways) +
                                " lines of " + std::to_string(line_bytes) + " bytes");
  }
  return static_cast<std::uint64_t>(cache_bytes / (line_bytes * ways));
}

}  // namespace

CacheTags::CacheTags(int cache_bytes, int line_bytes, int ways)
    : line_bytes_(line_bytes),
      ways_(ways),
      sets_(sets_of(cache_bytes, line_bytes, ways)),
      tags_(sets_ * static_cast<std::uint64_t>(ways)) {}

CacheTags::Lookup CacheTags::lookup(std::uint64_t address) {
  const std::uint64_t line = address / static_cast<std::uint64_t>(line_bytes_);
  const std::uint64_t set = line % sets_;
  const std::uint64_t tag = line / sets_;
  Way* ways = &tags_[set * static_cast<std::uint64_t>(ways_)];
  ++uses_;
  for (int w = 0; w < ways_; ++w) {
    if (ways[w].valid && ways[w].tag == tag) {
      ways[w].last_use = uses_;
      ++hits_;
      return {true, set, w};
    }
  }
  // The lowest invalid way, else the least recently used one.
  int victim = 0;
  for (int w = 0; w < ways_; ++w) {
    if (!ways[w].valid) {
      victim = w;
      break;
    }
    if (ways[w].last_use < ways[victim].last_use) victim = w;
  }
  ways[victim] = {true, tag, uses_};
  ++misses_;
  return {false, set, victim};
}

std::int64_t CacheTags::hits() const { return hits_; }

std::int64_t CacheTags::misses() const { return misses_; }

int CacheTags::line_bytes() const { return line_bytes_; }

TexelMemoryTiming::TexelMemoryTiming(const model::MicroArchParams& m)
    : port_(m.memory_latency, m.memory_bytes_per_cycle), hit_latency_(m.cache_hit_latency) {
  if (m.cache_bytes > 0) cache_.emplace(m.cache_bytes, m.cache_line_bytes, m.cache_ways);
}

Cycle TexelMemoryTiming::data_cycle(Cycle issue, std::uint64_t address, int texel_bytes) {
  if (!cache_) return port_.serve(issue, texel_bytes);
  // Looked up on the issue cycle; a miss reads the whole line.
  if (cache_->lookup(address).hit) return issue + hit_latency_;
  return port_.serve(issue, cache_->line_bytes()) + hit_latency_;
}

const MemoryPort& TexelMemoryTiming::port() const { return port_; }

const CacheTags* TexelMemoryTiming::cache() const { return cache_ ? &*cache_ : nullptr; }

}  // namespace bm::tlm
