// The memory figures and the verdict of simulate's summary: the bus share
// never exceeds the bus, and the verdict names the bound that decides.
#include "bm/cli/memory_report.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "../tlm/bricks_workload.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"

namespace bm::cli {
namespace {

tlm::SimulationResult run(const model::Params& p) {
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 48);
  return tlm::simulate(w->host, p, {});
}

// 4096-byte lines at 1 byte a cycle hold the bus 4096 cycles for data that
// come after 20: the bus is busy past the frame's last cycle, and the share
// is taken over the cycles it worked, never above 100%.
TEST(MemoryReport, BusShareStaysWithinTheBusWhenTransfersOutlastTheFrame) {
  model::Params p;
  p.microarchitecture.memory_bytes_per_cycle = 1;
  p.microarchitecture.cache_bytes = 8192;
  p.microarchitecture.cache_line_bytes = 4096;
  p.microarchitecture.cache_ways = 1;
  const tlm::SimulationResult r = run(p);
  ASSERT_GT(r.memory_busy.end(), r.cycles);
  EXPECT_EQ(r.memory_busy.total(), 4096 * r.memory_requests);
  const double share = memory_busy_share(r, p);
  EXPECT_LE(share, 1.0);
  EXPECT_GT(share, 0.9);
  const BoundVerdict v = bound_verdict(r, p);
  EXPECT_EQ(v.verdict, "memory-bound") << v.explanation;
}

// One pipe, every texel from a 4 KiB cache that holds the map, a fast
// memory: the pipe takes a fragment nearly every cycle.
TEST(MemoryReport, AnUnstalledPipeIsComputeBound) {
  model::Params p;
  p.microarchitecture.cache_bytes = 16384;
  p.microarchitecture.memory_latency = 1;
  p.microarchitecture.memory_bytes_per_cycle = 64;
  const tlm::SimulationResult r = run(p);
  const BoundVerdict v = bound_verdict(r, p);
  EXPECT_NE(v.verdict, "memory-bound") << v.explanation;
  EXPECT_LT(v.memory_share, 0.2);
  std::ostringstream out;
  print_verdict(out, v);
  EXPECT_EQ(out.str().rfind("  verdict: " + v.verdict + ": ", 0), 0u) << out.str();
}

// A slow sink: nothing is busy, everything waits; the cycle accounting's
// bottleneck says for what.
TEST(MemoryReport, ASlowSinkIsLatencyBoundAndWithItsBottleneckSinkBound) {
  model::Params p;
  p.microarchitecture.sink_ready_probability = 0.3;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 48);
  tlm::SimulationOptions options;
  options.records = true;
  const tlm::SimulationResult r = tlm::simulate(w->host, p, options);
  const BoundVerdict v = bound_verdict(r, p);
  EXPECT_EQ(v.verdict, "latency-bound") << v.explanation;
  const tlm::CycleAccounting a = tlm::cycle_accounting(r, p);
  const BoundVerdict held = bound_verdict(r, p, &a.bottleneck);
  EXPECT_EQ(held.verdict, "sink-bound") << held.explanation;
  EXPECT_NE(held.explanation.find("the sink's ready pattern held the fragments"),
            std::string::npos)
      << held.explanation;
}

TEST(MemoryReport, TheSharedSystemsJsonHasEveryLevel) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  p.microarchitecture.memory_system.kind = model::MemorySystemKind::kShared;
  p.microarchitecture.memory_system.l2.bytes = 16384;
  const tlm::SimulationResult r = run(p);
  const nlohmann::ordered_json j = memory_system_json(r);
  EXPECT_EQ(j["l1_per_pipe"].size(), 2u);
  EXPECT_EQ(j["requests"].get<std::int64_t>(), r.fragments);  // nearest: one each
  EXPECT_GT(j["l2"]["requests"].get<std::int64_t>(), 0);
  EXPECT_EQ(j["l1_total"]["misses"].get<std::int64_t>(), j["l2"]["requests"].get<std::int64_t>());
  EXPECT_GE(j["memory"]["queue_delay"]["bins"].size(), 1u);
  EXPECT_TRUE(memory_system_json(run(model::Params{})).is_null());
}

}  // namespace
}  // namespace bm::cli
