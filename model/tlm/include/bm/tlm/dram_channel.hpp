#pragma once
// The memory behind the arbiter (TIMING.md section 11.4): a request queue of
// `queue_depth` entries in front of an in-order controller, open-page banks
// and one data bus of `bytes_per_cycle`. The controller starts requests in
// queue order; a row miss keeps its bank busy for the extra precharge and
// activate time, so requests to other banks overlap with it and requests to
// the same bank wait.
#include <cstdint>
#include <deque>
#include <vector>

#include "bm/tlm/busy_timeline.hpp"
#include "bm/tlm/delay_histogram.hpp"
#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

struct MemoryStats {
  int channels = 0;  // memories (one, or one per pipe with private paths)
  std::int64_t requests = 0;
  std::int64_t bytes = 0;
  Cycle busy_cycles = 0;  // data-bus cycles held: sum of ceil(n / bytes_per_cycle)
  std::int64_t row_hits = 0;
  std::int64_t row_misses = 0;     // row_conflicts included
  std::int64_t row_conflicts = 0;  // misses that found another row open
  DelayHistogram queue_delay;      // start - enqueue, per request
  double row_hit_rate() const;
  // busy_cycles / (cycles x channels): the fraction of the bus cycles used.
  double utilization(Cycle cycles) const;
  MemoryStats& operator+=(const MemoryStats& other);
};

class DramChannel {
 public:
  explicit DramChannel(const MemorySystemConfig& config);  // validated

  // The first cycle >= `from` on which the queue has an entry: request m may
  // enter on start[m - queue_depth] + 1 at the earliest (the entry frees when
  // its request starts and, registered, shows from the next cycle).
  Cycle queue_free(Cycle from) const;

  struct Access {
    Cycle start;  // the controller starts it; the bus is held from here
    Cycle data;   // the whole request's data are back
    bool row_hit;
    int bank;
  };
  // Enqueues a request of `bytes` at byte `address` on cycle `enqueue`
  // (>= queue_free of it; nondecreasing) and times it.
  Access serve(Cycle enqueue, std::uint64_t address, int bytes);

  const MemoryStats& stats() const { return stats_; }
  // Each request's bus cycles are also added here (not owned; may be null).
  void record_busy(BusyTimeline* timeline) { timeline_ = timeline; }

 private:
  struct Bank {
    bool open = false;
    std::uint64_t row = 0;
    Cycle ready = 0;  // first cycle a new access may start
  };

  DramConfig dram_;
  int bytes_per_cycle_;
  int queue_depth_;
  Cycle bus_free_ = 0;
  std::vector<Bank> banks_;
  std::deque<Cycle> starts_;  // the last queue_depth start cycles
  MemoryStats stats_;
  BusyTimeline* timeline_ = nullptr;
};

}  // namespace bm::tlm
