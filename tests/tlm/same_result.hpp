#pragma once
// Two runs of one frame give the same result: every figure of
// SimulationResult but the wall time (the streamed and complete streams,
// batched and one-fragment exact transactions, ...).
#include <gtest/gtest.h>

#include "bm/tlm/simulator.hpp"

namespace bm::tlm {

inline void expect_same_stages(const SimulationResult& a, const SimulationResult& b) {
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    const StageReport& x = a.stages[s];
    const StageReport& y = b.stages[s];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.items, y.items) << x.name;
    EXPECT_EQ(x.utilization, y.utilization) << x.name;
    EXPECT_EQ(x.ii_stall, y.ii_stall) << x.name;
    EXPECT_EQ(x.credit_stall, y.credit_stall) << x.name;
    EXPECT_EQ(x.setup_stall, y.setup_stall) << x.name;
    EXPECT_EQ(x.memory_stall, y.memory_stall) << x.name;
    EXPECT_EQ(x.backpressure_stall, y.backpressure_stall) << x.name;
    EXPECT_EQ(x.peak_occupancy, y.peak_occupancy) << x.name;
    EXPECT_EQ(x.fifo_depth, y.fifo_depth) << x.name;
  }
}

inline void expect_same_result(const SimulationResult& a, const SimulationResult& b) {
  EXPECT_EQ(a.fragments, b.fragments);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.fragments_per_cycle, b.fragments_per_cycle);
  expect_same_stages(a, b);
  EXPECT_EQ(a.memory_bytes, b.memory_bytes);
  EXPECT_EQ(a.memory_requests, b.memory_requests);
  EXPECT_EQ(a.cache_hits, b.cache_hits);
  EXPECT_EQ(a.cache_misses, b.cache_misses);
  EXPECT_EQ(a.memory_system.has_value(), b.memory_system.has_value());
  if (a.memory_system && b.memory_system) {
    EXPECT_EQ(a.memory_system->memory.bytes, b.memory_system->memory.bytes);
    EXPECT_EQ(a.memory_system->memory.busy_cycles, b.memory_system->memory.busy_cycles);
    EXPECT_EQ(a.memory_system->l1_total().hits, b.memory_system->l1_total().hits);
  }
  EXPECT_EQ(a.memory_busy.bins(), b.memory_busy.bins());
  EXPECT_EQ(a.counters.fragments, b.counters.fragments);
  EXPECT_EQ(a.counters.l2_saturated, b.counters.l2_saturated);
  EXPECT_EQ(a.counters.a3_saturated, b.counters.a3_saturated);
  EXPECT_EQ(a.counters.output_clipped, b.counters.output_clipped);
  EXPECT_EQ(a.state_port.changes, b.state_port.changes);
  EXPECT_EQ(a.state_port.writes, b.state_port.writes);
  EXPECT_EQ(a.state_port.wait_cycles, b.state_port.wait_cycles);
  EXPECT_EQ(a.state_held_cycles, b.state_held_cycles);
  EXPECT_EQ(a.codes.data, b.codes.data);
  EXPECT_EQ(a.covered.data, b.covered.data);
}

}  // namespace bm::tlm
