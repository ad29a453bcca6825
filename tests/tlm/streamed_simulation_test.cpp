// A frame streamed into the simulator, rasterized on its own thread a chunk
// at a time and read by online accumulators, gives exactly what the
// complete host stream and the per-fragment records give: cycles, every
// stage's report, the memory figures, the image, the raster counts, the
// cycle accounting, the interval series and the trace's signals.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "bm/golden/error.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/model/fragment_feed.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/streamed_host.hpp"
#include "bm/tlm/cycle_accounting.hpp"
#include "bm/tlm/latency_profile.hpp"
#include "bm/tlm/interval_series.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/trace.hpp"
#include "bricks_workload.hpp"
#include "same_result.hpp"

namespace bm::tlm {
namespace {

struct Case {
  const char* name;
  golden::SceneKind scene;
  int size;
  int pipes;
  golden::DepthTest depth;
  TimingMode mode;
  bool shared;
  bool double_sided;
  bool records;  // the streamed run keeps them too
};

model::Params params_of(const Case& c) {
  model::Params p;
  model::MicroArchParams& m = p.microarchitecture;
  m.pipes = c.pipes;
  m.sink_ready_probability = 0.9;
  m.source_bubble_probability = 0.1;
  if (c.shared) {
    model::MemorySystemParams& ms = m.memory_system;
    ms.kind = model::MemorySystemKind::kShared;  // small caches, so that pipes contend
    ms.l1 = {512, 32, 2, model::Replacement::kRandom, 2, 2};
    ms.l2 = {8192, 64, 4, model::Replacement::kLru, 6, 4};
  } else {
    m.cache_bytes = 1024;
  }
  return p;
}

void expect_same_accounting(const CycleAccounting& a, const CycleAccounting& b) {
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t s = 0; s < a.stages.size(); ++s) {
    EXPECT_EQ(a.stages[s].cycles, b.stages[s].cycles) << a.stages[s].stage;
    EXPECT_EQ(a.stages[s].total, b.stages[s].total) << a.stages[s].stage;
  }
  EXPECT_EQ(a.bottleneck.stage, b.bottleneck.stage);
  EXPECT_EQ(a.bottleneck.explanation, b.bottleneck.explanation);
}

void expect_same_series(const IntervalSeries& a, const IntervalSeries& b) {
  EXPECT_EQ(a.interval, b.interval);
  EXPECT_EQ(interval_csv(a), interval_csv(b));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].setup, b.rows[i].setup) << i;
    EXPECT_EQ(a.rows[i].fetch, b.rows[i].fetch) << i;
    EXPECT_EQ(a.rows[i].sink, b.rows[i].sink) << i;
    EXPECT_EQ(a.rows[i].memory_busy, b.rows[i].memory_busy) << i;
  }
}

void expect_same_raster(const golden::RasterStats& a, const golden::RasterStats& b) {
  using S = golden::RasterStats;
  for (long long S::*count : {&S::triangles_in, &S::culled, &S::degenerate, &S::fragments,
                              &S::back_faces, &S::shaded, &S::written, &S::covered}) {
    EXPECT_EQ(a.*count, b.*count);
  }
}

// The replays' signals on every cycle of the window.
void expect_same_waves(WaveformReplay& a, WaveformReplay& b, TraceWindow w) {
  ASSERT_EQ(a.pipes(), b.pipes());
  for (Cycle c = w.begin; c < w.end; ++c) {
    a.advance(c);
    b.advance(c);
    for (int p = 0; p < a.pipes(); ++p) {
      for (int s = 0; s < kTracedStages; ++s) {
        const StageSignals& x = a.signals(p)[static_cast<std::size_t>(s)];
        const StageSignals& y = b.signals(p)[static_cast<std::size_t>(s)];
        ASSERT_EQ(x.accept, y.accept) << c << " " << p << " " << s;
        ASSERT_EQ(x.ready, y.ready) << c << " " << p << " " << s;
        ASSERT_EQ(x.occupancy, y.occupancy) << c << " " << p << " " << s;
      }
    }
  }
}

class StreamedSimulation : public ::testing::TestWithParam<Case> {};

TEST_P(StreamedSimulation, EqualsTheCompleteStream) {
  const Case& c = GetParam();
  const model::Params p = params_of(c);
  auto w = testing::bricks_workload(p, c.scene, c.size, 64, [&](golden::Scene& s) {
    if (c.double_sided) {
      if (s.parts.empty()) s.parts.push_back({0, {0.05, 0.3, 32.0}, true});
      for (golden::ScenePart& part : s.parts) part.double_sided = true;
    }
  });
  w->settings.depth = c.depth;
  w->host =
      model::build_host_stream(w->scene, *w->texture, w->bump.edge, w->settings, p, w->mips.get());
  ASSERT_GT(w->host.fragments.size(), 0u);
  if (c.double_sided) {
    ASSERT_GT(w->host.raster.back_faces, 0);  // remapped vertices
  }
  if (c.scene == golden::SceneKind::kBanded) {
    ASSERT_FALSE(w->host.changes.empty());
  }

  SimulationOptions whole;
  whole.mode = c.mode;
  whole.records = true;
  const SimulationResult a = simulate(w->host, p, whole);

  const TraceWindow window{a.cycles / 3, a.cycles / 3 + 300};
  CycleAccountant accountant(p);
  IntervalAccumulator series(p, 0);
  IntervalAccumulator series_48(p, 48);
  WaveformReplay replay(p, c.mode, window);
  SimulationOptions streamed;
  streamed.mode = c.mode;
  streamed.records = c.records;
  LatencyProfiler latency(w->settings.width, w->settings.height, true);
  streamed.on_fragment = [&](int pipe, const StageStamps& s, const model::HostFragment& f) {
    accountant.add(pipe, s);
    series.add(s);
    series_48.add(s);
    replay.add(pipe, s);
    latency.add(s, f.x, f.y);
  };
  // Small chunks and a short queue, so that the window turns over often.
  model::StreamedHost feed(w->scene, *w->texture, w->bump.edge, w->settings, p, w->mips.get(),
                           97, 2);
  const SimulationResult b = simulate(feed, p, streamed);
  replay.finish();

  expect_same_result(a, b);
  expect_same_raster(w->host.raster, feed.host().raster);
  EXPECT_EQ(feed.host().vertices.size(), w->host.vertices.size());
  ASSERT_EQ(feed.host().changes.size(), w->host.changes.size());
  for (std::size_t i = 0; i < w->host.changes.size(); ++i) {
    EXPECT_EQ(feed.host().changes[i].first_fragment, w->host.changes[i].first_fragment);
  }
  if (c.records) {
    EXPECT_EQ(a.records.codes, b.records.codes);
    ASSERT_EQ(a.records.stamps.size(), b.records.stamps.size());
    for (std::size_t k = 0; k < a.records.stamps.size(); ++k) {
      ASSERT_EQ(a.records.stamps[k].sink, b.records.stamps[k].sink) << k;
    }
  } else {
    EXPECT_TRUE(b.records.stamps.empty());
  }
  EXPECT_LT(b.peak_window_fragments, a.peak_window_fragments + 1000);
  expect_same_accounting(cycle_accounting(a, p), accountant.finish(b.cycles));
  expect_same_series(interval_series(a, p, 0), series.finish(b));
  expect_same_series(interval_series(a, p, 48), series_48.finish(b));
  WaveformReplay recorded(a, p, window);
  expect_same_waves(recorded, replay, window);

  // The latency profile, streamed with each fragment's pixel, against one
  // built from the complete stream's records and fragments.
  LatencyProfiler from_records(w->settings.width, w->settings.height, true);
  ASSERT_EQ(a.records.stamps.size(), w->host.fragments.size());
  for (std::size_t k = 0; k < a.records.stamps.size(); ++k) {
    from_records.add(a.records.stamps[k], w->host.fragments[k].x, w->host.fragments[k].y);
  }
  const LatencyProfile want = from_records.finish();
  const LatencyProfile got = latency.finish();
  EXPECT_EQ(got.fragments, a.fragments);
  EXPECT_DOUBLE_EQ(got.mean, want.mean);
  EXPECT_EQ(got.p99, want.p99);
  EXPECT_EQ(got.max, want.max);
  ASSERT_TRUE(got.pixel_max && want.pixel_max);
  EXPECT_EQ(got.pixel_max->data, want.pixel_max->data);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, StreamedSimulation,
    ::testing::Values(
        Case{"sphere_early", golden::SceneKind::kSphere, 48, 1, golden::DepthTest::kEarly,
             TimingMode::kExact, false, false, false},
        Case{"torus_three_pipes", golden::SceneKind::kTorus, 48, 3, golden::DepthTest::kEarly,
             TimingMode::kExact, false, false, true},
        Case{"sphere_late_double_sided", golden::SceneKind::kSphere, 40, 2,
             golden::DepthTest::kLate, TimingMode::kExact, false, true, false},
        Case{"torus_none", golden::SceneKind::kTorus, 40, 2, golden::DepthTest::kNone,
             TimingMode::kExact, false, false, true},
        Case{"banded_state_changes", golden::SceneKind::kBanded, 48, 2,
             golden::DepthTest::kEarly, TimingMode::kExact, false, false, false},
        Case{"banded_shared_memory", golden::SceneKind::kBanded, 40, 3,
             golden::DepthTest::kEarly, TimingMode::kExact, true, false, true},
        Case{"torus_loose", golden::SceneKind::kTorus, 48, 2, golden::DepthTest::kLate,
             TimingMode::kLoose, false, false, false},
        Case{"plane_loose_shared", golden::SceneKind::kPlane, 40, 2, golden::DepthTest::kEarly,
             TimingMode::kLoose, true, false, false},
        Case{"flat", golden::SceneKind::kFlat, 32, 1, golden::DepthTest::kEarly,
             TimingMode::kExact, false, false, false}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// The series as TIMING.md section 12 defines it, cut into its intervals
// directly: what the accumulator's bins must add up to.
TEST(IntervalAccumulator, EqualsTheIntervalsCountedDirectly) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  p.microarchitecture.memory_latency = 60;
  p.microarchitecture.source_interval = 1;
  p.angular_unit.sampler = golden::SamplerMode::kBilinear;  // a growing source backlog
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 40);
  SimulationOptions o;
  o.records = true;
  const SimulationResult r = simulate(w->host, p, o);
  const model::MicroArchParams& m = p.microarchitecture;
  for (const Cycle n : {Cycle{0}, Cycle{16}, Cycle{112}}) {
    const IntervalSeries s = interval_series(r, p, n);
    const Cycle interval = s.interval;
    std::vector<double> setup(s.rows.size()), fetch(s.rows.size()), sink(s.rows.size());
    const auto spread = [&](std::vector<double>& to_rows, Cycle from, Cycle to) {
      for (Cycle c = from; c < to; ++c) to_rows[static_cast<std::size_t>(c / interval)] += 1.0;
    };
    for (const StageStamps& t : r.records.stamps) {
      spread(setup, t.offer, t.l2);
      spread(fetch, t.a2, t.a2_response);
      spread(sink, t.a3 + m.a3.latency, t.sink);
    }
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double cycles = static_cast<double>(s.rows[i].end - s.rows[i].start);
      EXPECT_EQ(s.rows[i].setup, setup[i] / cycles) << n << " " << i;
      EXPECT_EQ(s.rows[i].fetch, fetch[i] / cycles) << n << " " << i;
      EXPECT_EQ(s.rows[i].sink, sink[i] / cycles) << n << " " << i;
    }
  }
}

// A feed that fails after its first chunks, as a rasterizer may.
class FailingFeed : public model::FragmentFeed {
 public:
  explicit FailingFeed(const model::HostStream& host) : whole_(host, 50) {}
  const model::HostStream& host() const override { return whole_.host(); }
  std::int64_t fragments() override { return whole_.fragments(); }
  bool next(model::FragmentChunk& chunk) override {
    if (++taken_ > 3) throw golden::InputError("the rasterizer failed");
    return whole_.next(chunk);
  }

 private:
  model::HostStreamFeed whole_;
  int taken_ = 0;
};

TEST(StreamedSimulationErrors, TheFeedsErrorComesOutOfSimulate) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 40);
  FailingFeed feed(w->host);
  EXPECT_THROW(simulate(feed, p, {}), golden::InputError);
}

TEST(StreamedSimulationErrors, TheRasterizersErrorComesOutOfTheConsumer) {
  model::Params p;
  auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 32);
  // The eye inside the sphere: vertices behind it have w <= 0, which the
  // rasterizer refuses (no near clipping).
  w->scene.camera.eye = {0.0, 0.0, 0.0};
  w->scene.camera.target = {1.0, 0.0, 0.0};
  w->scene.camera.up = {0.0, 1.0, 0.0};
  for (const golden::DepthTest depth : {golden::DepthTest::kEarly, golden::DepthTest::kLate}) {
    w->settings.depth = depth;
    EXPECT_THROW(model::build_host_stream(w->scene, *w->texture, w->bump.edge, w->settings, p),
                 golden::InputError);
    model::StreamedHost feed(w->scene, *w->texture, w->bump.edge, w->settings, p);
    EXPECT_THROW(simulate(feed, p, {}), golden::InputError);
  }
}

TEST(StreamedSimulationErrors, AFeedLeftUnreadStopsItsRasterizer) {
  model::Params p;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kFlat, 8);
  golden::RenderSettings s = w->settings;
  s.width = s.height = 256;
  model::StreamedHost feed(w->scene, *w->texture, w->bump.edge, s, p, nullptr, 64, 1);
  model::FragmentChunk chunk;
  ASSERT_TRUE(feed.next(chunk));
  EXPECT_EQ(chunk.count, 64u);
  // Destroyed here with most of the frame to come: the thread must end.
}

}  // namespace
}  // namespace bm::tlm
