// The shared texture memory system of TIMING.md section 11 on small cases
// computed by hand: the round-robin arbiter, the memory's bandwidth, rows and
// banks, the L1's MSHRs (merge and exhaustion), the request queue's
// back-pressure and an L2 shared by two pipes.
#include "bm/tlm/memory_system.hpp"
// The RTL harness serves its memory port with this model: no SystemC.
#if defined(SYSTEMC_INCLUDED) || defined(SYSTEMC_VERSION)
#error "memory_system.hpp includes SystemC"
#endif

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace bm::tlm {
namespace {

// A memory of one latency M behind nothing: no caches, one bank.
MemorySystemConfig bare_memory(int pipes, int latency, int bytes_per_cycle) {
  MemorySystemConfig c;
  c.pipes = pipes;
  c.l1.bytes = 0;
  c.l2.bytes = 0;
  c.bytes_per_cycle = bytes_per_cycle;
  c.dram.banks = 1;
  c.dram.row_hit_latency = latency;
  c.dram.row_miss_latency = latency;
  return c;
}

void expect_response(const MemoryResponse& r, Cycle accepted, Cycle data, Cycle ready,
                     ServedBy by) {
  EXPECT_EQ(r.accepted, accepted);
  EXPECT_EQ(r.data, data);
  EXPECT_EQ(r.ready, ready);
  EXPECT_EQ(r.served_by, by) << to_string(r.served_by);
}

TEST(MemorySystem, TwoPipesOnOneCycleAreServedRoundRobin) {
  // M = 10, W = 4, 4-byte words: one bus cycle each; the arbiter grants one
  // request a cycle. The pointer starts at pipe 0 and moves past the last
  // pipe granted on a cycle.
  //   cycle  order (pointer)   pipe  grant = start  data  ready          pointer after
  //   0      0, 1 (0)          0     0              10    10             0 (past pipe 1)
  //                            1     1              11    11
  //   2      0 (0)             0     2              12    max(12, 11)    1
  //   3      1, 0 (1)          1     3              13    max(13, 12)    1 (past pipe 0)
  //                            0     4              14    max(14, 13)
  MemorySystem m(bare_memory(2, 10, 4));
  EXPECT_EQ(m.arbiter_pointer(), 0);
  // Given in the other order: the arbiter, not the caller, decides.
  std::vector<MemoryResponse> r = m.arbitrate(0, {{1, 64, 4}, {0, 0, 4}});
  expect_response(r[0], 1, 11, 11, ServedBy::kMemory);
  expect_response(r[1], 0, 10, 10, ServedBy::kMemory);
  EXPECT_EQ(m.arbiter_pointer(), 0);
  expect_response(m.request(2, {0, 128, 4}), 2, 12, 12, ServedBy::kMemory);
  EXPECT_EQ(m.arbiter_pointer(), 1);
  r = m.arbitrate(3, {{0, 192, 4}, {1, 256, 4}});
  expect_response(r[0], 4, 14, 14, ServedBy::kMemory);
  expect_response(r[1], 3, 13, 13, ServedBy::kMemory);
  EXPECT_EQ(m.arbiter_pointer(), 1);
  EXPECT_EQ(m.stats().memory.requests, 5);
  EXPECT_EQ(m.stats().memory.bytes, 20);
  EXPECT_EQ(m.stats().accept_delay.total(), 2);  // pipe 1 at 0, pipe 0 at 3
}

TEST(MemorySystem, BandwidthLimitsBackToBackLineReads) {
  // L1 of 32-byte lines (hit latency 2), W = 8: a line holds the bus 4
  // cycles; M = 10.
  //   cycle  address  line  L1       start  fill = start + 10  data   ready
  //   0      0        0     miss     0      10                 12     12
  //   1      32       1     miss     4      14                 16     16
  //   2      64       2     miss     8      18                 20     20
  //   3      4        0     merge                              12     21 (behind 20)
  //   20     36       1     hit (fill 14 <= 20)                22     22
  MemorySystemConfig c = bare_memory(1, 10, 8);
  c.l1 = {4096, 32, 2, Replacement::kLru, 2, 4};
  MemorySystem m(c);
  expect_response(m.request(0, {0, 0, 4}), 0, 12, 12, ServedBy::kMemory);
  expect_response(m.request(1, {0, 32, 4}), 1, 16, 16, ServedBy::kMemory);
  expect_response(m.request(2, {0, 64, 4}), 2, 20, 20, ServedBy::kMemory);
  expect_response(m.request(3, {0, 4, 4}), 3, 12, 21, ServedBy::kL1Merge);
  expect_response(m.request(20, {0, 36, 4}), 20, 22, 22, ServedBy::kL1Hit);
  const MemorySystemStats& s = m.stats();
  EXPECT_EQ(s.l1[0].requests, 5);
  EXPECT_EQ(s.l1[0].hits, 1);
  EXPECT_EQ(s.l1[0].merges, 1);
  EXPECT_EQ(s.l1[0].misses, 3);
  EXPECT_DOUBLE_EQ(s.l1[0].hit_rate(), 0.4);
  EXPECT_EQ(s.l1[0].bytes_requested, 20);
  EXPECT_EQ(s.l1[0].bytes_fetched, 96);
  EXPECT_EQ(s.memory.bytes, 96);
  EXPECT_EQ(s.memory.busy_cycles, 12);
  EXPECT_DOUBLE_EQ(s.memory.utilization(24), 0.5);
  // Queueing (start - enqueue): 0, 3, 6 cycles: bins 0, [2, 3], [4, 7].
  EXPECT_DOUBLE_EQ(s.memory.queue_delay.mean(), 3.0);
  EXPECT_EQ(s.memory.queue_delay.bins(), (std::vector<std::int64_t>{1, 0, 1, 1}));
}

TEST(MemorySystem, RowHitRowMissAndBankConflict) {
  // 2 banks of 256-byte rows: row index = address / 256, bank = index mod 2,
  // row = index / 2. Row hit 10 cycles, row miss 30 (the bank is busy 20
  // cycles activating). W = 4: one bus cycle per word; in-order controller.
  //   cycle addr  bank row  state              start = max(enq, bus, bank)  data  bank ready
  //   0     0     0    0    miss (closed)      0                            30    20
  //   1     256   1    0    miss (closed)      max(1, 1, 0) = 1             31    21
  //   2     8     0    0    hit                max(2, 2, 20) = 20           30    20
  //   3     512   0    1    conflict (row 0)   max(3, 21, 20) = 21          51    41
  //   4     12    0    0    conflict (row 1)   max(4, 22, 41) = 41          71    61
  //   5     260   1    0    hit                max(5, 42, 21) = 42          52    42
  // Ready in order: 30, 31, 32, 51, 71, 72.
  MemorySystemConfig c = bare_memory(1, 10, 4);
  c.dram = {2, 256, 10, 30};
  MemorySystem m(c);
  const std::vector<std::uint64_t> address = {0, 256, 8, 512, 12, 260};
  const std::vector<Cycle> data = {30, 31, 30, 51, 71, 52};
  const std::vector<Cycle> ready = {30, 31, 32, 51, 71, 72};
  for (std::size_t k = 0; k < address.size(); ++k) {
    expect_response(m.request(static_cast<Cycle>(k), {0, address[k], 4}), static_cast<Cycle>(k),
                    data[k], ready[k], ServedBy::kMemory);
  }
  const MemoryStats& s = m.stats().memory;
  EXPECT_EQ(s.row_hits, 2);
  EXPECT_EQ(s.row_misses, 4);
  EXPECT_EQ(s.row_conflicts, 2);
  EXPECT_DOUBLE_EQ(s.row_hit_rate(), 1.0 / 3.0);
  EXPECT_EQ(s.queue_delay.total(), 0 + 0 + 18 + 18 + 37 + 37);
}

TEST(MemorySystem, MshrMergeAndExhaustion) {
  // L1 of 32-byte lines with 2 MSHRs (hit latency 2); W = 32 (a line a
  // cycle), M = 10. An MSHR is busy from its miss's accept to its fill and
  // free again on fill + 1.
  //   cycle addr line  MSHRs busy (fills)  accepted           fill  data  ready
  //   0     0    0     -                   0                  10    12    12
  //   1     32   1     {10}                1                  11    13    13
  //   2     64   2     {10, 11}: full      10 + 1 = 11        21    23    23
  //   3     68   2     merge (in order: accepted with the miss before it, 11)
  //                                         11                       23    24
  //   4     96   3     {11, 21} at 11      11 + 1 = 12        22    24    25
  MemorySystemConfig c = bare_memory(1, 10, 32);
  c.l1 = {4096, 32, 2, Replacement::kLru, 2, 2};
  MemorySystem m(c);
  expect_response(m.request(0, {0, 0, 4}), 0, 12, 12, ServedBy::kMemory);
  expect_response(m.request(1, {0, 32, 4}), 1, 13, 13, ServedBy::kMemory);
  expect_response(m.request(2, {0, 64, 4}), 11, 23, 23, ServedBy::kMemory);
  expect_response(m.request(3, {0, 68, 4}), 11, 23, 24, ServedBy::kL1Merge);
  expect_response(m.request(4, {0, 96, 4}), 12, 24, 25, ServedBy::kMemory);
  const MemorySystemStats& s = m.stats();
  EXPECT_EQ(s.l1[0].mshr_stall, 9 + 1);
  EXPECT_EQ(s.l1[0].merges, 1);
  EXPECT_EQ(s.l1[0].misses, 4);
  EXPECT_EQ(s.accept_delay.total(), 0 + 0 + 9 + 8 + 8);
  EXPECT_EQ(s.accept_delay.max(), 9);
}

TEST(MemorySystem, FullQueueBackPressures) {
  // No caches, a queue of 2, W = 1 (a 4-byte word holds the bus 4 cycles),
  // M = 5. Request m may enter the queue on start[m - 2] + 1 at the earliest.
  //   issue  grant  queue bound      accepted  start  data
  //   0      0      -                0         0      5
  //   1      1      -                1         4      9
  //   2      2      0 + 1            2         8      13
  //   3      3      4 + 1            5         12     17
  //   4      6      8 + 1            9         16     21   (in order after 5; grant 6)
  MemorySystemConfig c = bare_memory(1, 5, 1);
  c.queue_depth = 2;
  MemorySystem m(c);
  const std::vector<Cycle> accepted = {0, 1, 2, 5, 9};
  const std::vector<Cycle> data = {5, 9, 13, 17, 21};
  for (std::size_t k = 0; k < accepted.size(); ++k) {
    expect_response(m.request(static_cast<Cycle>(k), {0, 4 * k, 4}), accepted[k], data[k], data[k],
                    ServedBy::kMemory);
  }
  EXPECT_EQ(m.stats().queue_stall, 2 + 3);
  EXPECT_EQ(m.stats().memory.queue_delay.total(), 0 + 3 + 6 + 7 + 7);
}

TEST(MemorySystem, L2HitAfterAnotherPipesMiss) {
  // Two pipes with their own L1s (32-byte lines, hit latency 2) share an L2
  // of 64-byte lines (hit latency 5); W = 16 (a 64-byte line holds the bus 4
  // cycles), M = 20.
  //   cycle pipe addr  L1    L2 (line 0)              L2 data          data  ready
  //   0     0    0     miss  miss: memory 0 .. 20     20 + 5 = 25      27    27
  //   1     1    32    miss  merge (fill 20 > 1)      max(1, 20) + 5   27    27
  //   40    0    48    miss  hit (fill 20 <= 40)      40 + 5 = 45      47    47
  //   40    1    40    hit (its line filled at 25)                     42    42
  MemorySystemConfig c = bare_memory(2, 20, 16);
  c.l1 = {1024, 32, 2, Replacement::kLru, 2, 4};
  c.l2 = {8192, 64, 4, Replacement::kLru, 5, 4};
  MemorySystem m(c);
  expect_response(m.request(0, {0, 0, 4}), 0, 27, 27, ServedBy::kMemory);
  expect_response(m.request(1, {1, 32, 4}), 1, 27, 27, ServedBy::kL2Merge);
  EXPECT_EQ(m.arbiter_pointer(), 0);
  const std::vector<MemoryResponse> r = m.arbitrate(40, {{1, 40, 4}, {0, 48, 4}});
  expect_response(r[0], 40, 42, 42, ServedBy::kL1Hit);
  expect_response(r[1], 40, 47, 47, ServedBy::kL2Hit);
  EXPECT_EQ(m.arbiter_pointer(), 1);  // pipe 0 was the last granted
  // A cycle of hits only grants nothing: the pointer stays.
  expect_response(m.request(41, {1, 44, 4}), 41, 43, 43, ServedBy::kL1Hit);
  EXPECT_EQ(m.arbiter_pointer(), 1);
  const MemorySystemStats& s = m.stats();
  EXPECT_EQ(s.l2.requests, 3);
  EXPECT_EQ(s.l2.hits, 1);
  EXPECT_EQ(s.l2.merges, 1);
  EXPECT_EQ(s.l2.misses, 1);
  EXPECT_EQ(s.l2.bytes_requested, 96);
  EXPECT_EQ(s.l2.bytes_fetched, 64);
  EXPECT_EQ(s.memory.requests, 1);
  EXPECT_EQ(s.memory.bytes, 64);
  EXPECT_EQ(s.l1_total().misses, 3);
  EXPECT_EQ(s.l1_total().hits, 2);
}

TEST(MemorySystem, PrivatePathsDoNotShare) {
  // The same two requests on one cycle: with one shared path the second is
  // granted a cycle later; with a path per pipe both start at once.
  MemorySystemConfig c = bare_memory(2, 10, 4);
  MemorySystem shared(c);
  std::vector<MemoryResponse> r = shared.arbitrate(0, {{0, 0, 4}, {1, 0, 4}});
  EXPECT_EQ(r[1].data, 11);
  c.private_paths = true;
  MemorySystem own(c);
  r = own.arbitrate(0, {{0, 0, 4}, {1, 0, 4}});
  EXPECT_EQ(r[0].data, 10);
  EXPECT_EQ(r[1].data, 10);
  EXPECT_EQ(own.stats().memory.channels, 2);
}

TEST(MemorySystem, RandomReplacementIsSeeded) {
  // A 2-way set thrashed by 3 lines: which line survives depends on the
  // victims drawn, which the seed alone fixes.
  auto run = [](std::uint64_t seed) {
    MemorySystemConfig c = bare_memory(1, 4, 32);
    c.l1 = {64, 32, 2, Replacement::kRandom, 1, 4};  // one set
    c.seed = seed;
    MemorySystem m(c);
    std::vector<ServedBy> by;
    for (int k = 0; k < 64; ++k) {
      const std::uint64_t line = static_cast<std::uint64_t>((k * 7) % 3);
      by.push_back(m.request(10 * k, {0, 32 * line, 4}).served_by);
    }
    return by;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(MemorySystem, RejectsBadRequestsWithoutChangingState) {
  MemorySystemConfig c = bare_memory(2, 10, 4);
  MemorySystem m(c);
  m.request(5, {0, 0, 4});
  EXPECT_THROW(m.request(4, {0, 0, 4}), std::invalid_argument);  // time went back
  EXPECT_THROW(m.request(6, {2, 0, 4}), std::invalid_argument);  // no pipe 2
  EXPECT_THROW(m.request(6, {0, 0, 3}), std::invalid_argument);  // 3-byte word
  EXPECT_THROW(m.request(6, {0, 2, 4}), std::invalid_argument);  // unaligned
  EXPECT_THROW(m.arbitrate(6, {{0, 0, 4}, {1, 0, 16}}), std::invalid_argument);
  EXPECT_EQ(m.stats().requests, 1);
  // Still at cycle 5: another request there is fine.
  EXPECT_EQ(m.request(5, {1, 64, 4}).accepted, 6);
}

TEST(DelayHistogram, PowerOfTwoBins) {
  EXPECT_EQ(DelayHistogram::bin_of(0), 0);
  EXPECT_EQ(DelayHistogram::bin_of(1), 1);
  EXPECT_EQ(DelayHistogram::bin_of(2), 2);
  EXPECT_EQ(DelayHistogram::bin_of(3), 2);
  EXPECT_EQ(DelayHistogram::bin_of(4), 3);
  EXPECT_EQ(DelayHistogram::bin_of(1023), 10);
  EXPECT_EQ(DelayHistogram::bin_of(1024), 11);
  EXPECT_EQ(DelayHistogram::bin_low(11), 1024);
  EXPECT_EQ(DelayHistogram::bin_high(11), 2047);
  DelayHistogram h;
  for (Cycle d : {0, 0, 1, 5, 6, 100}) h.add(d);
  EXPECT_EQ(h.bins(), (std::vector<std::int64_t>{2, 1, 0, 2, 0, 0, 0, 1}));
  EXPECT_DOUBLE_EQ(h.mean(), 112.0 / 6.0);
  EXPECT_EQ(h.max(), 100);
  EXPECT_THROW(h.add(-1), std::invalid_argument);
}

}  // namespace
}  // namespace bm::tlm
