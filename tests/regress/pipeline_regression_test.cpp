// The RTL regression of the whole pipeline (rtl/bm_top.sv), sized for CI: for
// every verilated build (tb/configs), directed corners, constrained-random
// words and the standard scenes, with backpressure off and random, source
// bubbles, three memory set-ups, a reset in mid-frame and two X seeds; every
// fragment must equal the datapath's value and leave on the TLM model's
// cycle. `bumpsim regress` and scripts/regress run the same at full size.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "bm/model/params_json.hpp"
#include "bm/model/pipe_state.hpp"
#include "bm/model/precision.hpp"
#include "bm/model/tables.hpp"
#include "bm/model/texel_filter.hpp"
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
    for (const StageMismatch& m : seed.board.first_stage) s += "  " + describe(m) + "\n";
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
      const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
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
    const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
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

// The multi-material scene: five draws, four state changes through the
// configuration port (one buffer in default and wide, two in narrow), under
// backpressure 0.5.
TEST_P(PipelineRegression, StateChangesBetweenDraws) {
  const model::SceneSetup s = model::make_scene_setup(golden::SceneKind::kBanded, "bricks", 48, 48);
  model::Params p = params();
  p.microarchitecture.sink_ready_probability = 0.5;
  const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
  const model::HostStream host =
      model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p);
  ASSERT_EQ(host.changes.size(), 4u);
  expect_clean(build(), host, p);
}

INSTANTIATE_TEST_SUITE_P(Builds, PipelineRegression,
                         ::testing::Values("default", "narrow", "wide", "angle"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// The filtering A2 (DATAPATH.md 5a, TIMING.md 4): the bilinear and the
// trilinear builds, with two pipes and with one, the memory answering in the
// request's cycle and after 200 cycles, under backpressure 0.5; every
// fragment equals the datapath's value and leaves on the TLM's cycle.
class FilteringRegression : public ::testing::TestWithParam<std::string> {
 protected:
  const RtlBuild& build() const { return build_named(GetParam()); }
  model::Params params(int latency) const {
    model::Params p = build().params;
    p.microarchitecture.memory_latency = latency;
    p.microarchitecture.sink_ready_probability = 0.5;
    return p;
  }
  void expect_exact(const model::HostStream& host, const model::Params& p) const {
    ASSERT_NE(host.mips, nullptr);
    RegressionOptions o;
    o.x_seeds = {1, 2};
    const RegressionResult r = run_regression(build(), host, p, o);
    EXPECT_TRUE(r.clean()) << summary(r);
    ASSERT_EQ(r.seeds.size(), 2u);
    for (const SeedResult& s : r.seeds) {
      EXPECT_EQ(s.board.compared, static_cast<std::int64_t>(host.fragments.size()));
      EXPECT_EQ(s.board.value_mismatches, 0);
      EXPECT_EQ(s.board.cycle_mismatches, 0);
      // Every fragment reads its whole footprint: 4 texels, or 8 across two levels.
      EXPECT_GE(s.harness.memory_requests, 4 * static_cast<std::int64_t>(host.fragments.size()));
    }
  }
};

TEST_P(FilteringRegression, DirectedCornersLatency1And200) {
  for (int latency : {1, 200}) {
    SCOPED_TRACE("memory latency " + std::to_string(latency));
    const model::Params p = params(latency);
    const auto f = corner_frame(p, build().shininess);
    ASSERT_EQ(f->mips.levels.size(), 3u);
    expect_exact(f->host, p);
  }
}

TEST_P(FilteringRegression, RandomWordsLatency1And200) {
  for (int latency : {1, 200}) {
    SCOPED_TRACE("memory latency " + std::to_string(latency));
    model::Params p = params(latency);
    p.microarchitecture.source_bubble_probability = 0.2;
    p.microarchitecture.seed = 3;
    const auto f = random_frame(p, build().shininess, 13, 120);
    ASSERT_EQ(f->mips.levels.size(), 6u);
    expect_exact(f->host, p);
  }
}

TEST_P(FilteringRegression, SceneLatency1And200) {
  const model::SceneSetup s = model::standard_scene_setups(40, 40)[2];  // sphere/bricks
  for (int latency : {1, 200}) {
    SCOPED_TRACE("memory latency " + std::to_string(latency));
    const model::Params p = params(latency);
    const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
    const model::VectorMipChain mips = model::texel_mip_chain(s.bump, p);
    const model::HostStream host =
        model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p, &mips);
    ASSERT_GT(host.fragments.size(), 500u);
    expect_exact(host, p);
  }
}

// Two pipes (or one) on the shared memory system (TIMING.md section 11):
// per-pipe L1s with few MSHRs, an L2, the arbiter and a small DRAM queue, so
// requests wait for their accept cycle; linear and blocked layouts.
TEST_P(FilteringRegression, SharedMemorySystem) {
  const model::SceneSetup s = model::standard_scene_setups(40, 40)[3];  // torus/noise
  for (const model::LayoutKind layout : {model::LayoutKind::kLinear, model::LayoutKind::kBlocked}) {
    SCOPED_TRACE(layout == model::LayoutKind::kLinear ? "linear" : "blocked");
    model::Params p = params(1);
    model::MemorySystemParams& ms = p.microarchitecture.memory_system;
    ms.kind = model::MemorySystemKind::kShared;
    ms.layout = layout;
    ms.l1 = {1024, 32, 2, model::Replacement::kLru, 2, 2};
    ms.l2 = {8192, 64, 4, model::Replacement::kLru, 6, 4};
    ms.queue_depth = 2;
    const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
    const model::VectorMipChain mips = model::texel_mip_chain(s.bump, p);
    const model::HostStream host =
        model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p, &mips);
    expect_exact(host, p);
    const auto f = random_frame(p, build().shininess, 17, 80);
    expect_exact(f->host, p);
  }
}

// Every configured build with a filtering sampler (scripts/test builds the
// two-pipe ones; scripts/regress every tb/configs build).
std::vector<std::string> filtering_builds() {
  std::vector<std::string> names;
  for (const RtlBuild& b : rtl_builds()) {
    if (!b.coverage && b.params.angular_unit.sampler != golden::SamplerMode::kNearest) names.push_back(b.name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(Builds, FilteringRegression, ::testing::ValuesIn(filtering_builds()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// Nearest sampling on a shared memory system with two pipes: small L1s, an
// L2 and a short queue hold requests past the cycle they are presented, and
// bm_a2_fetch then takes its fragment on the cycle the memory takes the
// request (TIMING.md section 4), as the TLM stamps it.
TEST(PipelineBuilds, NearestOnASharedMemorySystem) {
  const RtlBuild& b = build_named("narrow");
  ASSERT_EQ(b.params.microarchitecture.pipes, 2);
  model::Params p = b.params;
  p.microarchitecture.sink_ready_probability = 0.5;
  model::MemorySystemParams& ms = p.microarchitecture.memory_system;
  ms.kind = model::MemorySystemKind::kShared;
  ms.layout = model::LayoutKind::kBlocked;
  ms.l1 = {1024, 32, 2, model::Replacement::kLru, 2, 2};
  ms.l2 = {8192, 64, 4, model::Replacement::kLru, 6, 4};
  ms.queue_depth = 2;
  RegressionOptions o;
  o.x_seeds = {1};
  const auto f = random_frame(p, b.shininess, 13, 120);
  const RegressionResult r = run_regression(b, f->host, p, o);
  EXPECT_TRUE(r.clean()) << summary(r);
  ASSERT_EQ(r.seeds.size(), 1u);
  EXPECT_EQ(r.seeds[0].board.compared, static_cast<std::int64_t>(f->host.fragments.size()));
  EXPECT_EQ(r.seeds[0].board.cycle_mismatches, 0);
  const model::SceneSetup s = model::standard_scene_setups(40, 40)[3];  // torus/noise
  const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, p);
  const model::HostStream host =
      model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, p);
  const RegressionResult t = run_regression(b, host, p, o);
  EXPECT_TRUE(t.clean()) << summary(t);
}

// The power table is the host's: one build shades any shininess in [1, 1024].
TEST(PipelineBuilds, AnyShininessThroughTheConfigurationPort) {
  const RtlBuild& b = build_named("default");
  for (double shininess : {1.0, 7.5, 32.0, 200.0, 1024.0}) {
    SCOPED_TRACE("shininess " + std::to_string(shininess));
    model::SceneSetup s = model::standard_scene_setups(32, 32)[1];  // plane/ripples
    s.settings.material.shininess = shininess;
    const model::AngularTexture texture = model::quantize_texture(s.bump.gradients, b.params);
    const model::HostStream host =
        model::build_host_stream(s.scene, texture, s.bump.edge, s.settings, b.params);
    RegressionOptions o;
    o.x_seeds = {2};
    expect_clean(b, host, b.params, o);
  }
}

// Bad writes set the sticky error bits (rtl/REGISTERS.md) and are dropped:
// bit 0 an unmapped address, 1 a table index out of range, 2 a value wider
// than its register, 3 a write while a triangle is pending.
TEST(PipelineBuilds, ConfigurationErrorsAreFlagged) {
  const RtlBuild& b = build_named("default");
  struct Case {
    model::StateWrite bad;
    bool mid_triangle;
    std::string flags;
  };
  const Case cases[] = {{{0x0003, 1}, false, "errors 1 "},
                        {{model::kSpecTableBase + 300, 0}, false, "errors 2 "},
                        {{model::kRegAmbient, 1u << 11}, false, "errors 4 "},
                        {{model::kRegAmbient, 5}, true, "errors 8 "}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.flags);
    const auto f = random_frame(b.params, b.shininess, 4, 12);
    model::HostStream host = f->host;
    host.changes.clear();
    // The change's values are those of the valid writes; the bad one first.
    std::size_t at = 1;
    while ((host.fragments[at].triangle != host.fragments[at - 1].triangle) != !c.mid_triangle) {
      ++at;
    }
    model::HostStateChange change;
    change.first_fragment = at;
    change.writes = model::state_writes(model::initial_state(host), b.params);
    change.writes.insert(change.writes.begin(), c.bad);
    change.coefficients = host.coefficients;
    change.tables = host.tables;
    host.changes.push_back(change);
    Scoreboard board(datapath_results(host, b.params), tlm_sink_cycles(host, b.params), host,
                     b.params);
    PipelineHarness<Vbm_top_default> h(host, b.params, board, {});
    h.run();
    const HarnessResult r = h.finish();
    std::string errors;
    for (const std::string& e : r.errors) errors += e + "\n";
    EXPECT_NE(errors.find("flagged configuration " + c.flags), std::string::npos) << errors;
  }
}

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

// Every stage's accepts are compared with the TLM's stamps, so a timing
// error shows at the stage that makes it: with the model one credit short at
// one stage (its output FIFO one entry shallower than the RTL's) under heavy
// backpressure, the earliest mismatch names that stage; and the real stamps
// give none.
TEST(PipelineScoreboard, AOneCreditErrorIsNamedAtItsStage) {
  const RtlBuild& b = build_named("default");
  model::Params p = b.params;
  p.microarchitecture.sink_ready_probability = 0.15;
  const auto f = random_frame(p, b.shininess, 5, 120);
  const std::vector<FragmentResult> values = datapath_results(f->host, p);
  struct Case {
    const char* stage;
    int model::MicroArchParams::*depth;  // nullptr: a stage timing's fifo_depth
    model::StageTiming model::PipeParams::*timing;
  };
  const Case cases[] = {{"none", nullptr, nullptr},
                        {"l1", nullptr, &model::PipeParams::l1},
                        {"l2", nullptr, &model::PipeParams::l2},
                        {"a1", nullptr, &model::PipeParams::a1},
                        {"a2", &model::MicroArchParams::a2_fifo_depth, nullptr},
                        {"a3", nullptr, &model::PipeParams::a3}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.stage);
    model::Params short_one = p;
    if (c.depth != nullptr) short_one.microarchitecture.*(c.depth) -= 1;
    if (c.timing != nullptr) (short_one.microarchitecture.*(c.timing)).fifo_depth -= 1;
    const std::vector<tlm::StageStamps> stamps = tlm_stage_stamps(f->host, short_one);
    Scoreboard board(values, sink_cycles(stamps), f->host, p);
    board.set_stage_stamps(stamps);
    {
      PipelineHarness<Vbm_top_default> h(f->host, p, board, {});
      h.run();
      EXPECT_TRUE(h.finish().errors.empty());
    }
    const ScoreboardReport r = board.finish();
    EXPECT_TRUE(r.stages_compared);
    EXPECT_GT(r.stage_accepts_compared, 5 * static_cast<std::int64_t>(values.size()) / 2);
    if (std::string(c.stage) == "none") {
      EXPECT_TRUE(r.clean());
      EXPECT_TRUE(r.first_stage.empty());
      continue;
    }
    ASSERT_FALSE(r.first_stage.empty()) << "a credit short at " << c.stage << " went unseen";
    EXPECT_STREQ(stage_name(r.first_stage.front().stage), c.stage)
        << describe(r.first_stage.front());
    EXPECT_FALSE(r.clean());
  }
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

// What Verilator was given for each build: the generated bm_top.f holds
// exactly these -G values, written out by hand from tb/configs/*.json (codes:
// truncate 0, round_half_up 1, convergent 2; renormalize off 0, table 1,
// newton 2; texel bytes: T + P bits rounded up to 1, 2, 4 or 8), and the table
// images are make_tables' entries.
std::map<std::string, std::string> parameters_in(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  std::map<std::string, std::string> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) == 0) continue;
    EXPECT_EQ(line.rfind("-G", 0), 0u) << line;
    const std::size_t eq = line.find('=');
    values[line.substr(2, eq - 2)] = line.substr(eq + 1);
  }
  return values;
}

std::vector<std::int64_t> entries_in(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  std::vector<std::int64_t> entries;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) != 0) entries.push_back(std::stoll(line, nullptr, 16));
  }
  return entries;
}

TEST(PipelineBuilds, GeneratedFilesAreTheParameterSets) {
  using Values = std::map<std::string, std::string>;
  const Values narrow{{"Pipes", "2"},
                      {"FrameBits", "14"},
                      {"VectorBits", "13"},
                      {"BaryFracBits", "12"},
                      {"CoefFracBits", "8"},
                      {"TexelThetaBits", "8"},
                      {"TexelPhiBits", "10"},
                      {"TexelBytes", "4"},
                      {"VertexBits", "15"},
                      {"VertexRounding", "1"},
                      {"InterpBits", "18"},
                      {"InterpRounding", "0"},
                      {"Renormalize", "1"},
                      {"Domain", "0"},
                      {"RenormAddrBits", "6"},
                      {"RenormEntryBits", "12"},
                      {"RenormRounding", "1"},
                      {"AngleBits", "10"},
                      {"CordicIterations", "10"},
                      {"CordicFracBits", "14"},
                      {"CordicGuardBits", "3"},
                      {"CordicRounding", "2"},
                      {"CosAddrBits", "8"},
                      {"CosEntryBits", "10"},
                      {"ShadeFracBits", "10"},
                      {"ShadeRounding", "0"},
                      {"SpecAddrBits", "6"},
                      {"SpecEntryBits", "10"},
                      {"OutputBits", "6"},
                      {"OutputRounding", "2"},
                      {"L1Latency", "4"},
                      {"L1Ii", "2"},
                      {"L1Depth", "32"},
                      {"L2Latency", "7"},
                      {"L2Ii", "1"},
                      {"L2Depth", "8"},
                      {"A1Latency", "23"},
                      {"A1Ii", "1"},
                      {"A1Depth", "16"},
                      {"A2Depth", "16"},
                      {"A3Latency", "6"},
                      {"A3Ii", "1"},
                      {"A3Depth", "7"},
                      {"StateBuffers", "2"},
                      {"TableWriteRate", "2"},
                      {"TexelVectorBits", "8"},
                      {"UvFracBits", "16"},
                      {"LodFracBits", "4"},
                      {"Sampler", "0"}};
  const Values wide{{"Pipes", "1"},
                    {"FrameBits", "24"},
                    {"VectorBits", "24"},
                    {"BaryFracBits", "24"},
                    {"CoefFracBits", "16"},
                    {"TexelThetaBits", "12"},
                    {"TexelPhiBits", "12"},
                    {"TexelBytes", "4"},
                    {"VertexBits", "24"},
                    {"VertexRounding", "0"},
                    {"InterpBits", "14"},
                    {"InterpRounding", "1"},
                    {"Renormalize", "2"},
                    {"Domain", "0"},
                    {"RenormAddrBits", "10"},
                    {"RenormEntryBits", "8"},
                    {"RenormRounding", "0"},
                    {"AngleBits", "14"},
                    {"CordicIterations", "16"},
                    {"CordicFracBits", "20"},
                    {"CordicGuardBits", "0"},
                    {"CordicRounding", "0"},
                    {"CosAddrBits", "12"},
                    {"CosEntryBits", "6"},
                    {"ShadeFracBits", "14"},
                    {"ShadeRounding", "2"},
                    {"SpecAddrBits", "14"},
                    {"SpecEntryBits", "16"},
                    {"OutputBits", "12"},
                    {"OutputRounding", "0"},
                    {"L1Latency", "2"},
                    {"L1Ii", "1"},
                    {"L1Depth", "8"},
                    {"L2Latency", "10"},
                    {"L2Ii", "1"},
                    {"L2Depth", "11"},
                    {"A1Latency", "35"},
                    {"A1Ii", "1"},
                    {"A1Depth", "36"},
                    {"A2Depth", "32"},
                    {"A3Latency", "5"},
                    {"A3Ii", "1"},
                    {"A3Depth", "6"},
                    {"StateBuffers", "1"},
                    {"TableWriteRate", "4"},
                    {"TexelVectorBits", "8"},
                    {"UvFracBits", "16"},
                    {"LodFracBits", "4"},
                    {"Sampler", "0"}};
  // tb/configs/angle.json: the defaults but the angle domain, an L1 of 31
  // cycles (its unit: the shared rotator's 3 and A1's 2 * 12 + 3) with 16
  // set-ups, and A1 a 2-cycle delay with 3 credits.
  const Values angle{{"Pipes", "1"},
                     {"FrameBits", "16"},
                     {"VectorBits", "16"},
                     {"BaryFracBits", "16"},
                     {"CoefFracBits", "10"},
                     {"TexelThetaBits", "10"},
                     {"TexelPhiBits", "10"},
                     {"TexelBytes", "4"},
                     {"VertexBits", "16"},
                     {"VertexRounding", "2"},
                     {"InterpBits", "18"},
                     {"InterpRounding", "2"},
                     {"Renormalize", "0"},
                     {"Domain", "1"},
                     {"RenormAddrBits", "8"},
                     {"RenormEntryBits", "16"},
                     {"RenormRounding", "2"},
                     {"AngleBits", "12"},
                     {"CordicIterations", "12"},
                     {"CordicFracBits", "16"},
                     {"CordicGuardBits", "4"},
                     {"CordicRounding", "1"},
                     {"CosAddrBits", "8"},
                     {"CosEntryBits", "12"},
                     {"ShadeFracBits", "12"},
                     {"ShadeRounding", "1"},
                     {"SpecAddrBits", "8"},
                     {"SpecEntryBits", "12"},
                     {"OutputBits", "8"},
                     {"OutputRounding", "1"},
                     {"L1Latency", "31"},
                     {"L1Ii", "2"},
                     {"L1Depth", "16"},
                     {"L2Latency", "3"},
                     {"L2Ii", "1"},
                     {"L2Depth", "4"},
                     {"A1Latency", "2"},
                     {"A1Ii", "1"},
                     {"A1Depth", "3"},
                     {"A2Depth", "24"},
                     {"A3Latency", "5"},
                     {"A3Ii", "1"},
                     {"A3Depth", "6"},
                     {"StateBuffers", "1"},
                     {"TableWriteRate", "1"},
                     {"TexelVectorBits", "8"},
                     {"UvFracBits", "16"},
                     {"LodFracBits", "4"},
                     {"Sampler", "0"}};
  // tb/configs/bilinear.json: the defaults (cos_addr_bits 10, where angle
  // has 8) but two pipes, 12 credits in A2
  // and the bilinear sampler; trilinear.json: 16 credits, the trilinear
  // sampler and its own filter widths (V 9, U 12, Lambda 3); bilinear1 and
  // trilinear1 the same with one pipe.
  Values bilinear = angle;
  bilinear["Domain"] = "0";
  bilinear["CosAddrBits"] = "10";
  bilinear["L1Latency"] = "4";
  bilinear["L1Depth"] = "32";
  bilinear["A1Latency"] = "27";
  bilinear["A1Depth"] = "28";
  bilinear["Pipes"] = "2";
  Values trilinear = bilinear;
  bilinear["A2Depth"] = "12";
  bilinear["Sampler"] = "1";
  trilinear["A2Depth"] = "16";
  trilinear["Sampler"] = "2";
  trilinear["TexelVectorBits"] = "9";
  trilinear["UvFracBits"] = "12";
  trilinear["LodFracBits"] = "3";
  Values bilinear1 = bilinear;
  bilinear1["Pipes"] = "1";
  Values trilinear1 = trilinear;
  trilinear1["Pipes"] = "1";
  // The default build passes only the tables: the RTL's defaults are bm_pkg's.
  const std::map<std::string, Values> expected{
      {"default", {}},          {"narrow", narrow},        {"wide", wide},
      {"angle", angle},         {"bilinear", bilinear},    {"trilinear", trilinear},
      {"bilinear1", bilinear1}, {"trilinear1", trilinear1}};
  int checked = 0;
  for (const RtlBuild& b : rtl_builds()) {
    if (b.coverage) continue;
    SCOPED_TRACE(b.name);
    ASSERT_EQ(expected.count(b.name), 1u) << "no expected values for build " << b.name;
    Values want = expected.at(b.name);
    for (const char* table : {"Atan", "Gain", "Cos", "Spec", "Rsqrt"}) {
      std::string file = table;
      for (char& c : file) c = static_cast<char>(std::tolower(c));
      want[std::string(table) + "File"] = "\\\"" + b.table_dir + "/bm_" + file + ".memh\\\"";
    }
    EXPECT_EQ(parameters_in(b.table_dir + "/bm_top.f"), want);

    model::Params with_rsqrt = b.params;
    with_rsqrt.light_unit.renormalize = model::Renormalize::kTable;
    const model::Tables t = model::make_tables(with_rsqrt, b.shininess);
    EXPECT_EQ(entries_in(b.table_dir + "/bm_cos.memh"), t.cos);
    EXPECT_EQ(entries_in(b.table_dir + "/bm_spec.memh"), t.spec);
    EXPECT_EQ(entries_in(b.table_dir + "/bm_atan.memh"), t.atan);
    EXPECT_EQ(entries_in(b.table_dir + "/bm_gain.memh"), std::vector<std::int64_t>{t.cordic_gain});
    EXPECT_EQ(entries_in(b.table_dir + "/bm_rsqrt.memh"), t.rsqrt);
    ++checked;
  }
  std::size_t builds = 0;
  for (const RtlBuild& b : rtl_builds()) builds += b.coverage ? 0 : 1;
  EXPECT_GT(checked, 0);
  EXPECT_EQ(static_cast<std::size_t>(checked), builds);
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
  // The angle domain has its build (tb/configs/angle.json, with a 2^8-entry
  // cosine table); the default hardware in the angle domain is other hardware.
  p = model::Params{};
  p.light_unit.domain = model::Domain::kAngle;
  EXPECT_EQ(find_rtl_build(p, why), nullptr);
  EXPECT_NE(why.find(" angle"), std::string::npos) << why;  // among the builds named
  EXPECT_NE(why.find("none can be built: microarchitecture.l1_latency: 4 is below 30"),
            std::string::npos)
      << why;
  p.microarchitecture.l1 = {31, 2, 16};
  p.microarchitecture.a1 = {2, 1, 3};
  p.angular_unit.cos_addr_bits = 8;
  b = find_rtl_build(p, why);
  ASSERT_NE(b, nullptr) << why;
  EXPECT_EQ(b->name, "angle");
}

}  // namespace
}  // namespace bm::tb
