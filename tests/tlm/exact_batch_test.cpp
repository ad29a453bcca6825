// The exact mode's batches (SimulationOptions::exact_batch): a batch of
// fragments through every stage, up to the smallest FIFO depth, gives
// exactly what one fragment at a time gives (every fragment's stamps and
// code, every stage's report, the memory figures, the state port and the
// image), where the FIFOs' credits bind (shallow FIFOs, a slow sink, source
// bubbles, a slow memory, a cache), with several pipes, a filtering sampler,
// the angle domain, state changes and the shared memory system.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tlm/simulator.hpp"
#include "bricks_workload.hpp"
#include "same_result.hpp"

namespace bm::tlm {
namespace {

SimulationResult run(const model::HostStream& host, const model::Params& p, std::size_t batch) {
  SimulationOptions o;
  o.records = true;
  o.exact_batch = batch;
  return simulate(host, p, o);
}

void expect_same_stamps(const StageStamps& a, const StageStamps& b, std::size_t k) {
  EXPECT_EQ(a.offer, b.offer) << "fragment " << k;
  EXPECT_EQ(a.l1, b.l1) << "fragment " << k;
  EXPECT_EQ(a.l2, b.l2) << "fragment " << k;
  EXPECT_EQ(a.a1, b.a1) << "fragment " << k;
  EXPECT_EQ(a.a2, b.a2) << "fragment " << k;
  EXPECT_EQ(a.a2_last_request, b.a2_last_request) << "fragment " << k;
  EXPECT_EQ(a.a2_response, b.a2_response) << "fragment " << k;
  EXPECT_EQ(a.a3, b.a3) << "fragment " << k;
  EXPECT_EQ(a.sink, b.sink) << "fragment " << k;
}

// One fragment at a time against batches as deep as the FIFOs allow.
void expect_batches_agree(const model::HostStream& host, const model::Params& p) {
  ASSERT_GT(exact_batch_limit(p.microarchitecture), 1u) << "a batch of one shows nothing";
  const SimulationResult one = run(host, p, 1);
  const SimulationResult batched = run(host, p, 0);
  ASSERT_GT(one.fragments, 0);
  EXPECT_EQ(batched.records.codes, one.records.codes);
  ASSERT_EQ(batched.records.stamps.size(), one.records.stamps.size());
  for (std::size_t k = 0; k < one.records.stamps.size(); ++k) {
    expect_same_stamps(batched.records.stamps[k], one.records.stamps[k], k);
    if (::testing::Test::HasFailure()) return;
  }
  expect_same_result(batched, one);
}

Cycle credit_stalls(const SimulationResult& r) {
  Cycle all = 0;
  for (const StageReport& s : r.stages) all += s.credit_stall;
  return all;
}

TEST(ExactBatchLimit, IsTheSmallestDepthOfTheStagesPoppedDownstream) {
  model::MicroArchParams m;
  EXPECT_EQ(exact_batch_limit(m), 4u);  // L2's 4 entries (A1 28, A2 24, A3 6)
  m.a3.fifo_depth = 3;
  EXPECT_EQ(exact_batch_limit(m), 3u);
  m.a2_fifo_depth = 2;
  EXPECT_EQ(exact_batch_limit(m), 2u);
  m.l1.fifo_depth = 1;  // L1's pops are L2's accepts, in the same module
  EXPECT_EQ(exact_batch_limit(m), 2u);
  m.a1.fifo_depth = 1;
  EXPECT_EQ(exact_batch_limit(m), 1u);
}

TEST(ExactBatch, TheDefaultsGiveWhatOneFragmentAtATimeGives) {
  const model::Params p;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 96);
  expect_batches_agree(w->host, p);
}

TEST(ExactBatch, BindingCreditsGiveWhatOneFragmentAtATimeGives) {
  // Shallow FIFOs behind a slow sink, a slow memory and source bubbles: the
  // credit terms decide many accepts, and batches up to 3 deep.
  model::Params p;
  model::MicroArchParams& m = p.microarchitecture;
  m.l2.fifo_depth = 3;
  m.a3.fifo_depth = 3;
  m.a2_fifo_depth = 6;
  m.a1.fifo_depth = 12;
  m.sink_ready_probability = 0.4;
  m.source_bubble_probability = 0.2;
  m.memory_latency = 31;
  m.memory_bytes_per_cycle = 2;
  m.cache_bytes = 1024;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kTorus, 80);
  EXPECT_EQ(exact_batch_limit(m), 3u);
  expect_batches_agree(w->host, p);
  EXPECT_GT(credit_stalls(run(w->host, p, 0)), 0);
}

TEST(ExactBatch, PipesAndTheFilteringSamplerGiveWhatOneFragmentAtATimeGives) {
  model::Params p;
  p.microarchitecture.pipes = 3;
  p.microarchitecture.sink_ready_probability = 0.8;
  p.angular_unit.sampler = golden::SamplerMode::kBilinear;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 64);
  expect_batches_agree(w->host, p);
}

TEST(ExactBatch, TheAngleDomainGivesWhatOneFragmentAtATimeGives) {
  model::Params p;
  p.light_unit.domain = model::Domain::kAngle;
  p.microarchitecture.sink_ready_probability = 0.6;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 64);
  expect_batches_agree(w->host, p);
}

TEST(ExactBatch, TheSharedMemorySystemGivesWhatOneFragmentAtATimeGives) {
  model::Params p;
  model::MicroArchParams& m = p.microarchitecture;
  m.pipes = 2;
  m.sink_ready_probability = 0.9;
  model::MemorySystemParams& ms = m.memory_system;
  ms.kind = model::MemorySystemKind::kShared;
  ms.l1 = {512, 32, 2, model::Replacement::kRandom, 2, 2};
  ms.l2 = {8192, 64, 4, model::Replacement::kLru, 6, 4};
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 64);
  expect_batches_agree(w->host, p);
}

TEST(ExactBatch, StateChangesGiveWhatOneFragmentAtATimeGives) {
  // The banded torus: five draws, four state changes, with one state buffer
  // and with two.
  for (int buffers : {1, 2}) {
    SCOPED_TRACE("state_buffers " + std::to_string(buffers));
    model::Params p;
    p.microarchitecture.state_buffers = buffers;
    p.microarchitecture.pipes = 2;
    p.microarchitecture.sink_ready_probability = 0.7;
    const golden::Scene scene = golden::make_scene(golden::SceneKind::kBanded, 64, 64);
    golden::RenderSettings s;
    s.light = golden::directional_light(scene.default_light);
    s.width = s.height = 64;
    const golden::Edge edge = golden::Edge::kWrap;
    const golden::BumpTexture bump = golden::make_bump_texture(
        golden::gradients(golden::bricks(64, 64), golden::Filter::kCentral, edge, 4.0), edge);
    const model::AngularTexture texture = model::quantize_texture(bump.gradients, p);
    const model::HostStream host = model::build_host_stream(scene, texture, edge, s, p);
    ASSERT_EQ(host.changes.size(), 4u);
    expect_batches_agree(host, p);
  }
}

}  // namespace
}  // namespace bm::tlm
