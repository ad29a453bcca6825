#include "bm/tlm/cache_level.hpp"

#include <algorithm>

#include "bm/tlm/patterns.hpp"

namespace bm::tlm {

CacheLevel::CacheLevel(const CacheConfig& config, std::uint64_t seed, std::uint64_t stream)
    : config_(config),
      sets_(static_cast<std::uint64_t>(config.bytes) /
            (static_cast<std::uint64_t>(config.line_bytes) *
             static_cast<std::uint64_t>(config.ways))),
      seed_(seed),
      stream_(stream),
      ways_(sets_ * static_cast<std::uint64_t>(config.ways)) {}

std::optional<Cycle> CacheLevel::find(std::uint64_t address) {
  const std::uint64_t line = address / static_cast<std::uint64_t>(config_.line_bytes);
  const std::uint64_t set = line % sets_;
  const std::uint64_t tag = line / sets_;
  Way* ways = &ways_[set * static_cast<std::uint64_t>(config_.ways)];
  ++uses_;
  for (int w = 0; w < config_.ways; ++w) {
    if (ways[w].valid && ways[w].tag == tag) {
      ways[w].last_use = uses_;
      return ways[w].fill;
    }
  }
  return std::nullopt;
}

int CacheLevel::allocate(std::uint64_t address, Cycle fill) {
  const std::uint64_t line = address / static_cast<std::uint64_t>(config_.line_bytes);
  const std::uint64_t set = line % sets_;
  Way* ways = &ways_[set * static_cast<std::uint64_t>(config_.ways)];
  int victim = -1;
  for (int w = 0; w < config_.ways && victim < 0; ++w) {
    if (!ways[w].valid) victim = w;
  }
  if (victim < 0) {
    if (config_.replacement == Replacement::kRandom) {
      // The project's seeded hash as a counter-based generator: draw i of
      // this cache is hash(seed, stream, i), so the RTL harness can repeat it.
      victim = static_cast<int>(pattern_hash(seed_, stream_, draws_++) %
                                static_cast<std::uint64_t>(config_.ways));
    } else {
      victim = 0;
      for (int w = 1; w < config_.ways; ++w) {
        if (ways[w].last_use < ways[victim].last_use) victim = w;
      }
    }
  }
  // An evicted line still in flight keeps its MSHR: its requesters get their
  // data; only later requests miss.
  ways[victim] = {true, line / sets_, uses_, fill};
  in_flight_.push_back(fill);
  return victim;
}

Cycle CacheLevel::mshr_free(Cycle from) {
  // Entries free by `from` are free for every later caller too.
  in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(),
                                  [from](Cycle fill) { return fill + 1 <= from; }),
                   in_flight_.end());
  const auto busy = static_cast<int>(in_flight_.size());
  if (busy < config_.mshrs) return from;
  // The (busy - mshrs + 1)-th earliest fill leaves mshrs - 1 entries busy.
  std::vector<Cycle> fills = in_flight_;
  const auto nth = fills.begin() + (busy - config_.mshrs);
  std::nth_element(fills.begin(), nth, fills.end());
  return *nth + 1;
}

}  // namespace bm::tlm
