#pragma once
// The shared texture memory system (TIMING.md section 11) in plain C++ with
// no SystemC: per-pipe L1 texel caches, a round-robin arbiter, an optional
// shared L2 and one DRAM-like memory. The TLM's recurrence and the RTL
// harness both drive it, so it is an exact, deterministic function of the
// request sequence: requests are presented in nondecreasing issue cycle, all
// those of one cycle together, and each is answered at once with the cycle
// it was accepted, the cycle its data are ready and the cycle its pipe
// receives it (in order).
#include <cstdint>
#include <memory>
#include <vector>

#include "bm/tlm/delay_histogram.hpp"
#include "bm/tlm/dram_channel.hpp"
#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

struct MemoryRequest {
  int pipe = 0;
  std::uint64_t address = 0;  // byte address of the texel word
  int bytes = 4;              // the texel word: a power of two within one L1 line
};

enum class ServedBy { kL1Hit, kL1Merge, kL2Hit, kL2Merge, kMemory };

struct MemoryResponse {
  Cycle accepted = 0;  // the memory system took the request (>= its issue cycle)
  Cycle data = 0;      // its data are ready at the pipe's port (any order)
  Cycle ready = 0;     // the pipe receives it: in order, response_interval apart
  ServedBy served_by = ServedBy::kMemory;
};

// Per cache level. A merge is a request to a line already in flight: it is
// not a hit (it waits for the fill) but sends nothing below.
struct CacheStats {
  std::int64_t requests = 0;
  std::int64_t hits = 0;
  std::int64_t merges = 0;
  std::int64_t misses = 0;           // requests sent to the level below
  std::int64_t bytes_requested = 0;  // asked of this level
  std::int64_t bytes_fetched = 0;    // asked of the level below: misses x line bytes
  Cycle mshr_stall = 0;              // cycles full MSHR files held misses
  // (hits + merges) / requests: the requests served without going below.
  double hit_rate() const;
  CacheStats& operator+=(const CacheStats& other);
};

struct MemorySystemStats {
  std::int64_t requests = 0;
  std::int64_t bytes_requested = 0;  // texel bytes the pipes asked for
  std::vector<CacheStats> l1;        // per pipe (empty counters without an L1)
  CacheStats l2;                     // summed over paths
  MemoryStats memory;                // summed over paths
  DelayHistogram accept_delay;       // accepted - issue, every request
  DelayHistogram response_delay;     // ready - issue, every request
  Cycle queue_stall = 0;             // cycles a full request queue held requests
  CacheStats l1_total() const;
};

class MemorySystem {
 public:
  explicit MemorySystem(const MemorySystemConfig& config);  // validates: ParamError
  ~MemorySystem();
  MemorySystem(MemorySystem&&) noexcept;
  MemorySystem& operator=(MemorySystem&&) noexcept;

  // All the requests issued on `cycle`, by any pipes, in any order; a pipe's
  // own requests keep their order. The arbiter orders the pipes round-robin
  // (TIMING.md section 11.2). Returns one response per request, in the order
  // given. `cycle` must not decrease from call to call; a second call for the
  // same cycle is arbitrated after the first. Throws std::invalid_argument on
  // a bad request (pipe, bytes, a word across a line), before changing state.
  std::vector<MemoryResponse> arbitrate(Cycle cycle, const std::vector<MemoryRequest>& requests);
  // One request alone on its cycle.
  MemoryResponse request(Cycle cycle, const MemoryRequest& r);

  // The pipe the arbiter serves first on the next cycle.
  int arbiter_pointer() const { return pointer_; }
  const MemorySystemConfig& config() const { return config_; }
  const MemorySystemStats& stats() const;
  // Every memory's bus cycles are also added to `timeline` (not owned).
  void record_busy(BusyTimeline* timeline);

 private:
  struct Path;  // arbiter grant, L2, queue and memory: shared, or one per pipe
  struct PipeState;

  MemoryResponse serve(Cycle cycle, const MemoryRequest& r, bool* granted);

  MemorySystemConfig config_;
  std::vector<std::unique_ptr<Path>> paths_;
  std::vector<std::unique_ptr<PipeState>> pipes_;
  int pointer_ = 0;
  Cycle last_cycle_;
  mutable MemorySystemStats stats_;
};

const char* to_string(ServedBy s);

}  // namespace bm::tlm
