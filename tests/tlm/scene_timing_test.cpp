// The TLM model on the standard scenes: the image is the untimed datapath's,
// bit for bit, whatever the timing configuration; the default configuration
// sustains one fragment per cycle per pipe; the loosely-timed mode is close
// to the exact one and never slower.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tlm {
namespace {

using golden::SceneKind;

enum class Map { kBricks, kNoise };

std::string name_of(SceneKind kind, Map map) {
  return golden::to_string(kind) + (map == Map::kBricks ? "/bricks" : "/noise");
}

// A scene with its bump map in the texel format of p, the standard
// settings of the precision study (default light, material {0.05, 0.3, 32})
// and the host stream the hardware receives.
struct Workload {
  golden::Scene scene;
  golden::RenderSettings settings;
  golden::Edge edge = golden::Edge::kWrap;
  std::unique_ptr<model::AngularTexture> texture;  // the stream points here
  model::HostStream host;
};

std::unique_ptr<Workload> make_workload(SceneKind kind, int size, Map map, int map_size,
                                        const model::Params& p) {
  auto w = std::make_unique<Workload>();
  w->scene = golden::make_scene(kind, size, size);
  w->settings.method = golden::Method::kAngular;
  w->settings.light_vector = golden::LightVector::kInterpolated;
  w->settings.light = golden::directional_light(w->scene.default_light);
  w->settings.material = {0.05, 0.3, 32.0};
  w->settings.width = w->settings.height = size;
  const golden::HeightMap heights = map == Map::kBricks ? golden::bricks(map_size, map_size)
                                                        : golden::noise(map_size, map_size, 1);
  const golden::BumpTexture bump = golden::make_bump_texture(
      golden::gradients(heights, golden::Filter::kCentral, w->edge, 4.0), w->edge);
  w->texture = std::make_unique<model::AngularTexture>(model::quantize_texture(bump.gradients, p));
  w->host = model::build_host_stream(w->scene, *w->texture, w->edge, w->settings, p);
  return w;
}

// The standard scenes at 96 x 96; the flat scene's map is the image's size.
constexpr int kSize = 128;  // the precision study's standard scene size
constexpr SceneKind kScenes[] = {SceneKind::kFlat, SceneKind::kPlane, SceneKind::kSphere,
                                 SceneKind::kTorus};
constexpr Map kMaps[] = {Map::kBricks, Map::kNoise};

SimulationResult run(const model::HostStream& h, const model::Params& p, TimingMode mode) {
  SimulationOptions o;
  o.records = true;
  o.mode = mode;
  return simulate(h, p, o);
}

struct Config {
  std::string name;
  model::Params p;
  TimingMode mode = TimingMode::kExact;
};

// 2-byte texels (8 + 8 bits), a second texel format beside the default's
// 4-byte stride.
model::Params cached(int pipes) {
  model::Params p;
  p.host.texel_theta_bits = 8;
  p.host.texel_phi_bits = 8;
  p.microarchitecture.pipes = pipes;
  p.microarchitecture.cache_bytes = 4096;
  p.microarchitecture.cache_line_bytes = 32;
  p.microarchitecture.cache_ways = 2;
  return p;
}

std::vector<Config> image_configs() {
  std::vector<Config> c;
  model::Params one, two;
  two.microarchitecture.pipes = 2;
  c.push_back({"exact, 1 pipe", one, TimingMode::kExact});
  c.push_back({"exact, 2 pipes", two, TimingMode::kExact});
  c.push_back({"loose, 1 pipe", one, TimingMode::kLoose});
  c.push_back({"loose, 2 pipes", two, TimingMode::kLoose});
  c.push_back({"exact, cache, 1 pipe", cached(1), TimingMode::kExact});
  c.push_back({"loose, cache, 2 pipes", cached(2), TimingMode::kLoose});
  // Backpressure, bubbles and a slow memory change every cycle, not a code.
  model::Params slow = two;
  slow.microarchitecture.sink_ready_probability = 0.3;
  slow.microarchitecture.source_bubble_probability = 0.2;
  slow.microarchitecture.memory_latency = 60;
  slow.microarchitecture.memory_bytes_per_cycle = 1;
  c.push_back({"exact, 2 pipes, slow sink and memory", slow, TimingMode::kExact});
  return c;
}

void expect_same_image(const Workload& w, const model::Params& p, TimingMode mode) {
  const model::FixedRenderResult fixed =
      model::render_fixed(w.scene, *w.texture, w.edge, w.settings, p);
  const SimulationResult r = run(w.host, p, mode);
  EXPECT_EQ(r.codes.width, fixed.codes.width);
  EXPECT_EQ(r.codes.height, fixed.codes.height);
  EXPECT_TRUE(r.codes.data == fixed.codes.data);
  EXPECT_TRUE(r.covered.data == fixed.covered.data);
  EXPECT_EQ(r.fragments, fixed.counters.fragments);
  EXPECT_EQ(r.counters.fragments, fixed.counters.fragments);
  // Per-fragment events do not depend on the pipe a fragment took.
  EXPECT_EQ(r.counters.l2_saturated, fixed.counters.l2_saturated);
  EXPECT_EQ(r.counters.renorm_saturated, fixed.counters.renorm_saturated);
  EXPECT_EQ(r.counters.a3_saturated, fixed.counters.a3_saturated);
  EXPECT_EQ(r.counters.output_clipped, fixed.counters.output_clipped);
  // One pipe sets up each triangle once, as the untimed render does.
  if (p.microarchitecture.pipes == 1) {
    EXPECT_EQ(r.triangles, fixed.counters.triangles);
  }
}

TEST(SceneTiming, ImageIsBitIdenticalToTheUntimedDatapath) {
  for (const Config& c : image_configs()) {
    for (SceneKind kind : kScenes) {
      for (Map map : kMaps) {
        SCOPED_TRACE(c.name + ", " + name_of(kind, map));
        const auto w = make_workload(kind, kSize, map, kSize, c.p);
        ASSERT_GT(w->host.fragments.size(), 1000u);
        expect_same_image(*w, c.p, c.mode);
      }
    }
  }
}

TEST(SceneTiming, ImageWithACacheAndDefaultTexels) {
  // The default 20-bit texels, stored at a 4-byte stride, through a cache of
  // 32-byte lines.
  model::Params p;
  p.microarchitecture.cache_bytes = 4096;
  const auto w = make_workload(SceneKind::kSphere, kSize, Map::kBricks, kSize, p);
  ASSERT_NO_THROW(expect_same_image(*w, p, TimingMode::kExact));
}

// The default scene: sphere 512 x 512, bricks 256 x 256 (central
// differences, scale 4, wrap).
std::unique_ptr<Workload> default_scene(const model::Params& p) {
  return make_workload(SceneKind::kSphere, 512, Map::kBricks, 256, p);
}

TEST(SceneTiming, DefaultConfigurationSustainsOneFragmentPerCyclePerPipe) {
  // No backpressure, no bubbles, and memory latency hidden: the A2 FIFO of
  // 24 exceeds M + 1 = 21 (and 5 + 1 for M = 5). One fragment per cycle per
  // pipe once the pipeline is full, except where set-ups (L1 II 2) of
  // triangles with a single fragment in a pipe come faster than one per
  // two cycles.
  const model::Params base;
  const auto w = default_scene(base);
  ASSERT_GT(w->host.fragments.size(), 50000u);
  for (int latency : {20, 5}) {
    SCOPED_TRACE("memory_latency " + std::to_string(latency));
    model::Params p = base;
    p.microarchitecture.memory_latency = latency;
    const SimulationResult r = run(w->host, p, TimingMode::kExact);
    EXPECT_GE(r.fragments_per_cycle, 0.99);
    EXPECT_EQ(r.stages.back().backpressure_stall, 0);
    // cycles >= fragments + the lone-fragment latency, 4 + 3 + 27 + M + 5
    // (59 at M = 20).
    EXPECT_GE(r.cycles, r.fragments + 39 + latency);
  }
}

std::vector<std::unique_ptr<Workload>> standard_workloads(const model::Params& p) {
  std::vector<std::unique_ptr<Workload>> w;
  for (SceneKind kind : kScenes) {
    for (Map map : kMaps) w.push_back(make_workload(kind, kSize, map, kSize, p));
  }
  return w;
}

std::string name_of(const Workload& w) {
  return golden::to_string(w.scene.kind) + " " + std::to_string(w.settings.width);
}

TEST(SceneTiming, LooseIsNeverSlowerThanExact) {
  // The loosely-timed mode drops only the credit terms (TIMING.md section
  // 8), and every recurrence is a max of non-decreasing terms, so every
  // stamp, and the cycle count, can only be earlier or equal.
  const model::Params p;
  auto workloads = standard_workloads(p);
  workloads.push_back(default_scene(p));
  for (const auto& w : workloads) {
    SCOPED_TRACE(name_of(*w));
    const SimulationResult exact = run(w->host, p, TimingMode::kExact);
    const SimulationResult loose = run(w->host, p, TimingMode::kLoose);
    EXPECT_EQ(loose.mode, TimingMode::kLoose);
    EXPECT_LE(loose.cycles, exact.cycles);
    ASSERT_EQ(loose.records.stamps.size(), exact.records.stamps.size());
    for (std::size_t k = 0; k < exact.records.stamps.size(); ++k) {
      ASSERT_LE(loose.records.stamps[k].sink, exact.records.stamps[k].sink) << k;
    }
  }
}

// |exact - loose| / exact <= 2% at the default configuration.
void expect_loose_within_two_percent(const Workload& w, const model::Params& p) {
  SCOPED_TRACE(name_of(w));
  const SimulationResult exact = run(w.host, p, TimingMode::kExact);
  const SimulationResult loose = run(w.host, p, TimingMode::kLoose);
  EXPECT_GE(static_cast<double>(loose.cycles), 0.98 * static_cast<double>(exact.cycles))
      << "exact " << exact.cycles << ", loose " << loose.cycles;
}

TEST(SceneTiming, LooseIsWithinTwoPercentOfExact) {
  // The standard scenes at 128 x 128 and the default scene (sphere 512 x
  // 512). The sphere is the hardest: most of its triangles near the poles
  // hold one or two fragments, so L1 (II 2) paces the pipe, and the exact
  // mode's L1 FIFO of 32 set-ups bounds how far L1 runs ahead, which the
  // loose mode ignores (no fewer cycles at 512 x 512 with the default FIFOs;
  // 3.3% fewer at 96 x 96, 6% there with an 8-deep L1 FIFO).
  const model::Params p;
  for (const auto& w : standard_workloads(p)) expect_loose_within_two_percent(*w, p);
  expect_loose_within_two_percent(*default_scene(p), p);
}

TEST(SceneTiming, LooseEqualsExactWhenNoCreditBinds) {
  // With every FIFO deeper than the frame no credit term can bind, so the
  // exact mode's stamps are the loose mode's: on the small (96 x 96) sphere
  // the whole difference comes from the FIFO credits (there, L1's).
  model::Params p;
  model::MicroArchParams& m = p.microarchitecture;
  m.l1.fifo_depth = m.l2.fifo_depth = m.a1.fifo_depth = m.a3.fifo_depth = m.a2_fifo_depth = 4096;
  const auto w = make_workload(SceneKind::kSphere, 96, Map::kBricks, 96, p);
  ASSERT_LT(w->host.fragments.size(), 4096u);
  const SimulationResult exact = run(w->host, p, TimingMode::kExact);
  const SimulationResult loose = run(w->host, p, TimingMode::kLoose);
  EXPECT_EQ(exact.cycles, loose.cycles);
  const SimulationResult default_loose = run(w->host, model::Params{}, TimingMode::kLoose);
  EXPECT_EQ(exact.cycles, default_loose.cycles);
  for (std::size_t k = 0; k < exact.records.stamps.size(); ++k) {
    ASSERT_EQ(exact.records.stamps[k].sink, loose.records.stamps[k].sink) << k;
  }
}

TEST(SceneTiming, LooseKeepsTheCreditsTheSinkDecides) {
  // With a slow sink the exact mode's FIFOs fill and hold the upstream
  // stages. The loose mode keeps A3's and A2's credits (their pops follow
  // from the sink's ready pattern), so it sees the sink hold A3, and drops
  // L1's, L2's and A1's: never slower, and close.
  model::Params p;
  p.microarchitecture.sink_ready_probability = 0.5;
  const auto w = make_workload(SceneKind::kTorus, kSize, Map::kNoise, kSize, p);
  const SimulationResult exact = run(w->host, p, TimingMode::kExact);
  const SimulationResult loose = run(w->host, p, TimingMode::kLoose);
  EXPECT_LE(loose.cycles, exact.cycles);
  EXPECT_GT(exact.stages[4].credit_stall, 0);  // a3
  EXPECT_GT(loose.stages[4].credit_stall, 0);
  EXPECT_EQ(loose.stages[0].credit_stall, 0);  // l1
  EXPECT_GE(static_cast<double>(loose.cycles), 0.98 * static_cast<double>(exact.cycles))
      << loose.cycles << " against " << exact.cycles;
}

}  // namespace
}  // namespace bm::tlm
