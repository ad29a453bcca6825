// The cycle accounting (TIMING.md section 13): per stage the uses partition
// every pipe's cycles, busy is one cycle per item, and the bottleneck names
// the limit an architect would name.
#include "bm/tlm/cycle_accounting.hpp"

#include <gtest/gtest.h>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/texel_filter.hpp"
#include "bricks_workload.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

struct Accounted {
  SimulationResult result;
  CycleAccounting accounting;
};

Accounted run(const model::Params& p, golden::SceneKind kind = golden::SceneKind::kSphere) {
  const auto w = testing::bricks_workload(p, kind, 64);
  Accounted r{simulate(w->host, p, kRecorded), {}};
  r.accounting = cycle_accounting(r.result, p);
  return r;
}

const StageAccounting& stage(const CycleAccounting& a, const std::string& name) {
  for (const StageAccounting& s : a.stages) {
    if (s.stage == name) return s;
  }
  throw std::logic_error("no stage " + name);
}

Cycle use(const StageAccounting& s, CycleUse u) { return s.cycles[static_cast<std::size_t>(u)]; }

void expect_partition(const Accounted& r, const model::Params& p) {
  for (const StageAccounting& s : r.accounting.stages) {
    Cycle sum = 0;
    for (Cycle c : s.cycles) sum += c;
    EXPECT_EQ(sum, r.result.cycles * p.microarchitecture.pipes) << s.stage;
    EXPECT_EQ(s.total, r.result.cycles * p.microarchitecture.pipes) << s.stage;
  }
  for (const char* name : {"l2", "a1", "a2", "a3", "sink"}) {
    EXPECT_EQ(use(stage(r.accounting, name), CycleUse::kBusy), r.result.fragments) << name;
  }
  EXPECT_EQ(use(stage(r.accounting, "l1"), CycleUse::kBusy), r.result.triangles);
}

TEST(CycleAccounting, ASlowSinkHoldsTheFrame) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  p.microarchitecture.sink_ready_probability = 0.4;
  const Accounted r = run(p);
  expect_partition(r, p);
  const StageAccounting& sink = stage(r.accounting, "sink");
  EXPECT_GT(sink.share(CycleUse::kBlocked), 0.4);
  EXPECT_EQ(r.accounting.bottleneck.stage, "sink");
  EXPECT_EQ(r.accounting.bottleneck.use, CycleUse::kBlocked);
  // A3's FIFO fills behind the sink: A3 is blocked, not starved.
  EXPECT_GT(stage(r.accounting, "a3").share(CycleUse::kBlocked), 0.2);
}

TEST(CycleAccounting, SlowMemoryShowsAsA3WaitingForTexels) {
  model::Params p;
  p.microarchitecture.memory_latency = 120;
  p.microarchitecture.memory_bytes_per_cycle = 1;
  const Accounted r = run(p);
  expect_partition(r, p);
  EXPECT_EQ(r.accounting.bottleneck.stage, "a3");
  EXPECT_EQ(r.accounting.bottleneck.use, CycleUse::kMemory);
  EXPECT_GT(stage(r.accounting, "a3").share(CycleUse::kMemory), 0.5);
  // A2's FIFO is full of fragments waiting for texels: A2 is blocked.
  EXPECT_GT(stage(r.accounting, "a2").share(CycleUse::kBlocked), 0.2);
}

TEST(CycleAccounting, ATrilinearA2IsHeldByItsRequests) {
  model::Params p;
  p.angular_unit.sampler = golden::SamplerMode::kTrilinear;
  p.microarchitecture.cache_bytes = 65536;
  p.microarchitecture.cache_hit_latency = 1;
  p.microarchitecture.memory_latency = 1;
  p.microarchitecture.memory_bytes_per_cycle = 64;
  const Accounted r = run(p);
  expect_partition(r, p);
  // Up to 8 requests a fragment, one a cycle: A2 busy 1 cycle in n, ii n - 1.
  const StageAccounting& a2 = stage(r.accounting, "a2");
  EXPECT_GT(a2.share(CycleUse::kIi), 2.0 * a2.share(CycleUse::kBusy));
  EXPECT_EQ(r.accounting.bottleneck.stage, "a2");
  EXPECT_EQ(r.accounting.bottleneck.use, CycleUse::kIi);
}

TEST(CycleAccounting, SetUpsShowAtL2OnSmallTriangles) {
  model::Params p;
  p.microarchitecture.l1.ii = 8;  // a set-up every 8 cycles at most
  const Accounted r = run(p, golden::SceneKind::kTorus);
  expect_partition(r, p);
  EXPECT_GT(stage(r.accounting, "l2").share(CycleUse::kSetup), 0.1);
  EXPECT_GT(stage(r.accounting, "l1").share(CycleUse::kIi) +
                stage(r.accounting, "l1").share(CycleUse::kBlocked),
            0.0);
}

}  // namespace
}  // namespace bm::tlm
