#pragma once
// One non-blocking cache of the memory system (TIMING.md section 11.3): the
// tags of sets x ways, each line with the cycle its data arrive (its fill),
// and the MSHR file that bounds the misses in flight. The tags change when a
// request is looked up, not when its data arrive: a miss allocates its line
// at once, so a later request to the line finds it and merges with the miss
// in flight (its data wait for the fill) instead of going below again.
#include <cstdint>
#include <optional>
#include <vector>

#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

class CacheLevel {
 public:
  // `stream` names the cache's random-replacement sequence (TIMING.md
  // section 11.3); config.bytes > 0, validated.
  CacheLevel(const CacheConfig& config, std::uint64_t seed, std::uint64_t stream);

  // Looks the line of `address` up. Present: marks it used (LRU) and returns
  // its fill cycle, which may lie ahead (the line is in flight).
  std::optional<Cycle> find(std::uint64_t address);
  // After find() missed: puts the line in the victim way (the lowest invalid
  // way of its set, else the LRU or a random way) with its fill cycle, and
  // holds an MSHR until then. Returns the way.
  int allocate(std::uint64_t address, Cycle fill);

  // The first cycle >= `from` on which an MSHR is free: the file holds a
  // miss on the cycles [accept, fill] and frees the entry for cycle fill + 1.
  // Callers ask with nondecreasing `from`.
  Cycle mshr_free(Cycle from);

  std::uint64_t line_address(std::uint64_t address) const {
    return address & ~static_cast<std::uint64_t>(config_.line_bytes - 1);
  }
  const CacheConfig& config() const { return config_; }
  std::uint64_t sets() const { return sets_; }

 private:
  struct Way {
    bool valid = false;
    std::uint64_t tag = 0;
    std::uint64_t last_use = 0;
    Cycle fill = 0;
  };

  CacheConfig config_;
  std::uint64_t sets_;
  std::uint64_t seed_;
  std::uint64_t stream_;
  std::uint64_t draws_ = 0;       // random victims chosen so far
  std::vector<Way> ways_;         // sets x ways
  std::uint64_t uses_ = 0;        // lookups so far, for LRU
  std::vector<Cycle> in_flight_;  // the fill cycles of the misses holding MSHRs
};

}  // namespace bm::tlm
