#pragma once
// The latency arithmetic of a pipe's texture memory and texel cache
// (TIMING.md section 4), in plain C++ with no SystemC: the TLM modules
// (TextureMemoryModule, TexelCacheModule) time their transactions with it,
// and the RTL harness can predict the texture port's answers with the same
// code.
#include <cstdint>
#include <optional>
#include <vector>

#include "bm/tlm/busy_timeline.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

// The texture memory port of TIMING.md §4: requests served in order; a request
// of n bytes issued on cycle `issue` starts at max(issue, free), holds the port
// ceil(n / W) cycles, and its data arrive at start + M.
class MemoryPort {
 public:
  MemoryPort(int latency, int bytes_per_cycle);
  Cycle serve(Cycle issue, int bytes);  // the data cycle
  // Each request's bus cycles are also added here (not owned; may be null).
  void record_busy(BusyTimeline* timeline) { timeline_ = timeline; }
  std::int64_t bytes_read() const;
  std::int64_t requests() const;

 private:
  int latency_;
  int bytes_per_cycle_;
  Cycle free_ = 0;  // first cycle the port is free
  std::int64_t bytes_read_ = 0;
  std::int64_t requests_ = 0;
  BusyTimeline* timeline_ = nullptr;
};

// The texel cache's tags (TIMING.md §4): sets x ways, LRU, allocate on miss.
// A lookup that misses fills the lowest-numbered invalid way of its set, else
// the least recently used one, and reports the way it filled.
class CacheTags {
 public:
  CacheTags(int cache_bytes, int line_bytes, int ways);
  struct Lookup {
    bool hit;
    std::uint64_t set;
    int way;
  };
  Lookup lookup(std::uint64_t address);  // byte address
  std::int64_t hits() const;
  std::int64_t misses() const;
  int line_bytes() const;

 private:
  struct Way {
    bool valid = false;
    std::uint64_t tag = 0;
    std::uint64_t last_use = 0;
  };

  int line_bytes_;
  int ways_;
  std::uint64_t sets_;
  std::vector<Way> tags_;   // sets x ways
  std::uint64_t uses_ = 0;  // lookup counter, for LRU
  std::int64_t hits_ = 0;
  std::int64_t misses_ = 0;
};

// A pipe's texture memory as A2 sees it: the data cycle of each texel request,
// with or without the cache, per TIMING.md §4. Stateful: call in request order.
class TexelMemoryTiming {
 public:
  explicit TexelMemoryTiming(const model::MicroArchParams& m);
  Cycle data_cycle(Cycle issue, std::uint64_t address, int texel_bytes);
  const MemoryPort& port() const;
  const CacheTags* cache() const;  // nullptr without a cache

 private:
  MemoryPort port_;
  std::optional<CacheTags> cache_;
  int hit_latency_;
};

}  // namespace bm::tlm
