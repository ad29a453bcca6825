// simulate --what-if on hand-built bottlenecks: four pipes on a small sphere,
// each configuration built to be held by one thing (the sink, the memory's
// latency, its bandwidth, a stage's initiation interval, L1's set-ups). For
// each, the cycle accounting partitions the frame, its bottleneck and the
// verdict name what the case was built to have, and the change that removes
// it ranks first among the what-if reruns.
#include "bm/cli/what_if.hpp"

#include <gtest/gtest.h>

#include <string>

#include "bm/cli/memory_report.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tlm/cycle_accounting.hpp"

namespace bm::cli {
namespace {

using bm::tlm::Cycle;
using bm::tlm::CycleUse;

class Frame {
 public:
  Frame() {
    RenderOptions o;
    o.size = "64x64";
    o.ambient = "0.05";
    o.specular = "0.3";
    job_ = prepare_render(o);
  }
  bm::tlm::SimulationResult run(const model::Params& p) const {
    const model::AngularTexture texture = model::quantize_texture(job_.texture.gradients, p);
    const model::HostStream host =
        model::build_host_stream(job_.scene, texture, job_.texture.edge, job_.settings, p);
    bm::tlm::SimulationOptions options;
    options.records = true;
    return bm::tlm::simulate(host, p, options);
  }

 private:
  RenderJob job_;
};

struct Case {
  std::string name;
  std::string stage;  // the bottleneck's
  CycleUse use;
  std::string verdict;
  std::string first_change;
  void (*configure)(model::MicroArchParams&);
};

class WhatIfCase : public ::testing::TestWithParam<Case> {
 protected:
  static const Frame& frame() {
    static const Frame f;
    return f;
  }
};

TEST_P(WhatIfCase, NamesTheBottleneckAndRanksItsRemedyFirst) {
  const Case& c = GetParam();
  model::Params p;
  p.microarchitecture.pipes = 4;
  c.configure(p.microarchitecture);
  const bm::tlm::SimulationResult r = frame().run(p);
  const bm::tlm::CycleAccounting a = bm::tlm::cycle_accounting(r, p);
  for (const bm::tlm::StageAccounting& s : a.stages) {
    Cycle sum = 0;
    for (Cycle u : s.cycles) sum += u;
    EXPECT_EQ(sum, 4 * r.cycles) << s.stage;
  }
  EXPECT_EQ(a.bottleneck.stage, c.stage) << a.bottleneck.explanation;
  EXPECT_EQ(a.bottleneck.use, c.use) << a.bottleneck.explanation;
  EXPECT_EQ(bound_verdict(r, p, &a.bottleneck).verdict, c.verdict)
      << bound_verdict(r, p, &a.bottleneck).explanation;

  int reruns = 0;
  const std::vector<WhatIfOutcome> ranked =
      run_what_if(p, r.cycles, [&](const model::Params& q, const std::string&) {
        ++reruns;
        return frame().run(q).cycles;
      });
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(static_cast<std::size_t>(reruns), ranked.size());
  EXPECT_EQ(ranked.front().name, c.first_change) << ranked.front().description;
  // The remedy is worth more than a fifth pipe (at most 5/4 of four).
  EXPECT_GT(ranked.front().speedup, 1.3) << ranked.front().description;
  for (std::size_t k = 1; k < ranked.size(); ++k) {
    EXPECT_GE(ranked[k - 1].speedup, ranked[k].speedup);
  }
  for (const WhatIfOutcome& o : ranked) {
    EXPECT_DOUBLE_EQ(o.speedup, static_cast<double>(r.cycles) / static_cast<double>(o.cycles));
  }
}

INSTANTIATE_TEST_SUITE_P(
    HandBuilt, WhatIfCase,
    ::testing::Values(
        Case{"sink", "sink", CycleUse::kBlocked, "sink-bound", "sink",
             [](model::MicroArchParams& m) { m.sink_ready_probability = 0.3; }},
        Case{"memory_latency", "a3", CycleUse::kMemory, "latency-bound", "latency",
             [](model::MicroArchParams& m) { m.memory_latency = 200; }},
        Case{"memory_bandwidth", "a3", CycleUse::kMemory, "memory-bound", "bandwidth",
             [](model::MicroArchParams& m) {
               m.memory_latency = 1;
               m.memory_bytes_per_cycle = 1;
             }},
        Case{"a1_interval", "a1", CycleUse::kIi, "compute-bound", "ii-a1",
             [](model::MicroArchParams& m) { m.a1.ii = 3; }},
        Case{"l1_setups", "l2", CycleUse::kSetup, "compute-bound", "ii-l1",
             [](model::MicroArchParams& m) { m.l1.ii = 8; }}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(WhatIfChanges, EachChangesOneThingAndNamesIt) {
  model::Params p;
  p.microarchitecture.cache_bytes = 4096;
  p.microarchitecture.sink_ready_probability = 0.5;
  p.microarchitecture.a1.ii = 2;
  const std::vector<WhatIfChange> changes = what_if_changes(p);
  std::vector<std::string> names;
  for (const WhatIfChange& c : changes) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"pipes", "fifos", "bandwidth", "cache", "latency",
                                             "ii-l1", "ii-a1", "sink"}));
  const auto& m = p.microarchitecture;
  EXPECT_EQ(changes[0].params.microarchitecture.pipes, 2);
  EXPECT_EQ(changes[1].params.microarchitecture.a2_fifo_depth, 36);  // 24 + 12
  EXPECT_EQ(changes[1].params.microarchitecture.a3.fifo_depth, 9);   // 6 + 3
  EXPECT_EQ(changes[1].params.microarchitecture.l2.fifo_depth, 6);
  EXPECT_EQ(changes[2].params.microarchitecture.memory_bytes_per_cycle,
            2 * m.memory_bytes_per_cycle);
  EXPECT_EQ(changes[3].params.microarchitecture.cache_bytes, 8192);
  EXPECT_EQ(changes[4].params.microarchitecture.memory_latency, m.memory_latency / 2);
  EXPECT_EQ(changes[5].params.microarchitecture.l1.ii, 1);
  EXPECT_EQ(changes[6].params.microarchitecture.a1.ii, 1);
  EXPECT_EQ(changes[7].params.microarchitecture.sink_ready_probability, 1.0);
  EXPECT_EQ(changes[3].description,
            "twice the texel cache (microarchitecture.cache_bytes 4096 -> 8192)");
  // Nothing else moved: the cache change leaves the latency alone, and so on.
  EXPECT_EQ(changes[3].params.microarchitecture.memory_latency, m.memory_latency);
  EXPECT_EQ(changes[0].params.microarchitecture.cache_bytes, m.cache_bytes);
}

TEST(WhatIfChanges, LeavesOutWhatDoesNotApply) {
  model::Params p;  // no cache, every II 1 but L1's, an always-ready sink
  p.microarchitecture.memory_latency = 1;
  p.microarchitecture.l1.ii = 1;
  std::vector<std::string> names;
  for (const WhatIfChange& c : what_if_changes(p)) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"pipes", "fifos", "bandwidth"}));
}

TEST(WhatIfChanges, TheSharedMemorySystemChangesItsOwnKeys) {
  model::Params p;
  p.microarchitecture.memory_system.kind = model::MemorySystemKind::kShared;
  const std::vector<WhatIfChange> changes = what_if_changes(p);
  const auto& was = p.microarchitecture.memory_system;
  for (const WhatIfChange& c : changes) {
    const auto& now = c.params.microarchitecture.memory_system;
    if (c.name == "bandwidth") {
      EXPECT_EQ(now.bytes_per_cycle, 2 * was.bytes_per_cycle);
    }
    if (c.name == "cache") {
      EXPECT_EQ(now.l1.bytes, 2 * was.l1.bytes);
    }
    if (c.name == "latency") {
      EXPECT_EQ(now.dram.row_hit_latency, was.dram.row_hit_latency / 2);
      EXPECT_EQ(now.dram.row_miss_latency, was.dram.row_miss_latency / 2);
    }
  }
  std::vector<std::string> names;
  for (const WhatIfChange& c : changes) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"pipes", "fifos", "bandwidth", "cache", "latency",
                                             "ii-l1"}));
}

TEST(WhatIfChanges, ChangesBeyondTheHardwareLimitsAreLeftOut) {
  model::Params p;
  p.microarchitecture.pipes = 64;  // the most there can be
  p.microarchitecture.l1.ii = 1;
  p.microarchitecture.memory_latency = 1;
  std::vector<std::string> names;
  for (const WhatIfChange& c : what_if_changes(p)) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"fifos", "bandwidth"}));
}

}  // namespace
}  // namespace bm::cli
