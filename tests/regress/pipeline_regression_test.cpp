// The RTL regression of the whole pipeline (rtl/bm_top.sv), sized for CI: for
// every verilated build (tb/configs), directed corners, constrained-random
// words and the standard scenes, with backpressure off and random, source
// bubbles, three memory set-ups, a reset in mid-frame and two X seeds; every
// fragment must equal the datapath's value and leave on the TLM model's
// cycle. `bumpsim regress` and scripts/regress run the same at full size.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bm/model/params_json.hpp"
#include "bm/model/precision.hpp"
#include "bm/tb/regression.hpp"
#include "bm/tb/synthetic_frames.hpp"
#include "bm_rtl_pipelines.hpp"

namespace bm::tb {
namespace {

const RtlBuild& build_named(const std::string& name) {
  for (const RtlBuild& b : rtl_builds()) {
    if (b.name == name) return b;
  }
  throw std::invalid_argument("no build " + name);
}

std::string summary(const RegressionResult& r) {
  std::string s;
  for (const SeedResult& seed : r.seeds) {
    s += "seed " + std::to_string(seed.x_seed) + ": " + std::to_string(seed.board.compared) +
         " compared, " + std::to_string(seed.board.value_mismatches) + " value, " +
         std::to_string(seed.board.cycle_mismatches) + " cycle, " +
         std::to_string(seed.board.lost) + " lost, " + std::to_string(seed.board.extra) +
         " extra\n";
    for (const Mismatch& m : seed.board.first) s += "  " + describe(m) + "\n";
    for (const std::string& e : seed.harness.errors) s += "  error: " + e + "\n";
  }
  if (!r.seeds_agree) s += "the X seeds disagree\n";
  return s;
}

void expect_clean(const RtlBuild& b, const model::HostStream& host, const model::Params& p,
                  RegressionOptions o = {}) {
  if (o.x_seeds.size() == 1) o.x_seeds = {1, 2};
  const RegressionResult r = run_regression(b, host, p, o);
  EXPECT_TRUE(r.clean()) << summary(r);
  ASSERT_EQ(r.seeds.size(), o.x_seeds.size());
  for (const SeedResult& s : r.seeds) {
    EXPECT_EQ(s.board.compared, static_cast<std::int64_t>(host.fragments.size()));
  }
}

class PipelineRegression : public ::testing::TestWithParam<std::string> {
 protected:
  const RtlBuild& build() const { return build_named(GetParam()); }
  model::Params params() const { return build().params; }
};

TEST_P(PipelineRegression, DirectedCorners) {
  const auto f = corner_frame(params(), build().shininess);
  ASSERT_GT(f->host.fragments.size(), 100u);
  expect_clean(build(), f->host, params());
}

TEST_P(PipelineRegression, RandomWordsWithBackpressureAndBubbles) {
  model::Params p = params();
  p.microarchitecture.sink_ready_probability = 0.6;
  p.microarchitecture.source_bubble_probability = 0.2;
  p.microarchitecture.seed = 7;
  const auto f = random_frame(p, build().shininess, 11, 150);
  expect_clean(build(), f->host, p);
}

TEST_P(PipelineRegression, StandardScenesBackpressureOffAndRandom) {
  for (const model::SceneSetup& s : model::standard_scene_setups(40, 40)) {
    for (double ready : {1.0, 0.55}) {
      SCOPED_TRACE(s.name + " sink ready " + std::to_string(ready));
      model::Params p = params();
      p.microarchitecture.sink_ready_probability = ready;
      const model::AngularTexture texture = model::quantize_texture(s.bump.normals, p);
      const model::HostStream host =
          model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p);
      ASSERT_GT(host.fragments.size(), 0u);
      RegressionOptions o;
      o.x_seeds = {3};
      expect_clean(build(), host, p, o);
    }
  }
}

// Memory latency 1 (answered in the request's cycle), a latency beyond A2's
// FIFO (credits limit the rate), and a cache with misses.
TEST_P(PipelineRegression, MemorySetUps) {
  const model::SceneSetup s = model::standard_scene_setups(40, 40)[2];  // sphere/bricks
  struct SetUp {
    int latency, bytes_per_cycle, cache_bytes;
  };
  for (const SetUp u : {SetUp{1, 4, 0}, SetUp{60, 2, 0}, SetUp{20, 4, 4096}}) {
    SCOPED_TRACE("memory latency " + std::to_string(u.latency) + ", cache " +
                 std::to_string(u.cache_bytes));
    model::Params p = params();
    p.microarchitecture.memory_latency = u.latency;
    p.microarchitecture.memory_bytes_per_cycle = u.bytes_per_cycle;
    p.microarchitecture.cache_bytes = u.cache_bytes;
    p.microarchitecture.sink_ready_probability = 0.8;
    const model::AngularTexture texture = model::quantize_texture(s.bump.normals, p);
    const model::HostStream host =
        model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p);
    RegressionOptions o;
    o.x_seeds = {5};
    expect_clean(build(), host, p, o);
  }
}

TEST_P(PipelineRegression, ResetInMidFrameThenTheWholeFrame) {
  model::Params p = params();
  p.microarchitecture.sink_ready_probability = 0.7;
  const auto f = random_frame(p, build().shininess, 5, 60);
  for (Cycle at : {Cycle{0}, Cycle{37}, Cycle{300}}) {
    SCOPED_TRACE("reset on cycle " + std::to_string(at));
    RegressionOptions o;
    o.reset_at = at;
    o.x_seeds = {1, 9};
    expect_clean(build(), f->host, p, o);
  }
}

INSTANTIATE_TEST_SUITE_P(Builds, PipelineRegression, ::testing::Values("default", "narrow", "wide"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// The scoreboard is not a formality: one fragment expected a cycle late and
// another with a different code give exactly one mismatch of each kind.
TEST(PipelineScoreboard, CatchesOneWrongCycleAndOneWrongValue) {
  const RtlBuild& b = build_named("default");
  const auto f = random_frame(b.params, b.shininess, 3, 20);
  std::vector<FragmentResult> values = datapath_results(f->host, b.params);
  std::vector<Cycle> cycles = tlm_sink_cycles(f->host, b.params);
  ASSERT_GT(values.size(), 10u);
  cycles[4] += 1;
  values[9].code ^= 1;
  Scoreboard board(values, cycles, f->host, b.params);
  {
    PipelineHarness<Vbm_top_default> h(f->host, b.params, board, {});
    h.run();
    EXPECT_TRUE(h.finish().errors.empty());
  }
  const ScoreboardReport r = board.finish();
  EXPECT_EQ(r.compared, static_cast<std::int64_t>(values.size()));
  EXPECT_EQ(r.cycle_mismatches, 1);
  EXPECT_EQ(r.value_mismatches, 1);
  ASSERT_EQ(r.first.size(), 2u);
  EXPECT_EQ(r.first[0].fragment, 4);
  EXPECT_TRUE(r.first[0].cycle);
  EXPECT_EQ(r.first[0].actual.sink + 1, r.first[0].expected.sink);
  EXPECT_EQ(r.first[1].fragment, 9);
  EXPECT_TRUE(r.first[1].value);
  EXPECT_EQ(r.first[1].actual.code ^ 1, r.first[1].expected.code);
}

// A waveform window is written when asked, and bounded by it.
TEST(PipelineHarnessTrace, WritesAnFstOfTheWindow) {
  const RtlBuild& b = build_named("default");
  const auto f = random_frame(b.params, b.shininess, 3, 10);
  const std::string path = ::testing::TempDir() + "/bm_pipeline_window.fst";
  std::filesystem::remove(path);
  Scoreboard board(datapath_results(f->host, b.params), tlm_sink_cycles(f->host, b.params), f->host,
                   b.params);
  HarnessOptions o;
  o.trace = {path, 10, 40};
  {
    PipelineHarness<Vbm_top_default> h(f->host, b.params, board, o);
    h.run();
    h.finish();
  }
  EXPECT_TRUE(board.finish().clean());
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 100u);
}

// tb/configs/defaults.json, which the RTL build lays the sets over, is the
// parameter set's defaults.
TEST(PipelineBuilds, DefaultsFileIsTheParameterSetsDefaults) {
  std::ifstream in(BM_RTL_DEFAULT_PARAMS_FILE);
  ASSERT_TRUE(in) << BM_RTL_DEFAULT_PARAMS_FILE;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(model::to_json(model::params_from_json(j)), model::to_json(model::Params{}));
  EXPECT_EQ(j, model::to_json(model::Params{}));
}

// A run's harness-side settings may differ from the build's; its hardware
// may not.
TEST(PipelineBuilds, FindsTheBuildOfAParameterSetsHardware) {
  std::string why;
  model::Params p;
  p.microarchitecture.memory_latency = 33;
  p.microarchitecture.sink_ready_probability = 0.5;
  const RtlBuild* b = find_rtl_build(p, why);
  ASSERT_NE(b, nullptr) << why;
  EXPECT_EQ(b->name, "default");
  p.angular_unit.angle_bits = 11;
  EXPECT_EQ(find_rtl_build(p, why), nullptr);
  EXPECT_NE(why.find("no RTL build"), std::string::npos);
  p = model::Params{};
  p.light_unit.domain = model::Domain::kAngle;
  EXPECT_EQ(find_rtl_build(p, why), nullptr);
  EXPECT_NE(why.find("angle"), std::string::npos);
}

}  // namespace
}  // namespace bm::tb
