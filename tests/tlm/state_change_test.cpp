// State changes between draws through the TLM model (TIMING.md section 10),
// on the multi-material scene (the banded torus: five draws, four changes):
// every fragment is shaded with its draw's state, bit for bit the untimed
// datapath's, and each draw's fragments are offered exactly when the rule
// evaluated independently here on the recorded stamps says, for one and for
// two state buffers and several pipes.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/shade_stream.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/source_module.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

struct Banded {
  std::unique_ptr<model::AngularTexture> texture;
  model::HostStream host;
};

Banded banded(const model::Params& p, int size) {
  Banded b;
  const golden::Scene scene = golden::make_scene(golden::SceneKind::kBanded, size, size);
  golden::RenderSettings s;
  s.light = golden::directional_light(scene.default_light);
  s.width = s.height = size;
  const golden::Edge edge = golden::Edge::kWrap;
  const golden::BumpTexture bump = golden::make_bump_texture(
      golden::gradients(golden::bricks(64, 64), golden::Filter::kCentral, edge, 4.0), edge);
  b.texture = std::make_unique<model::AngularTexture>(model::quantize_texture(bump.gradients, p));
  b.host = model::build_host_stream(scene, *b.texture, edge, s, p);
  return b;
}

std::vector<std::int64_t> datapath_codes(const model::HostStream& h, const model::Params& p) {
  std::vector<std::int64_t> codes;
  model::DatapathCounters c;
  model::shade_stream(
      h, p, c, [&](const model::HostFragment&, const model::LightAngles&, std::int64_t code) {
        codes.push_back(code);
      });
  return codes;
}

// TIMING.md section 10 for one pipe, from the stamps of its fragments.
void expect_offers_follow_the_rule(const model::HostStream& h, const model::Params& p,
                                   const SimulationResult& r, int pipe) {
  const int pipes = p.microarchitecture.pipes;
  const int buffers = p.microarchitecture.state_buffers;
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(pipe); k < h.fragments.size();
       k += static_cast<std::size_t>(pipes)) {
    mine.push_back(k);
  }
  const std::vector<Cycle> o = offer_cycles(p.microarchitecture, pipe, mine.size());
  Cycle free = 0, not_before = 0;
  Cycle last_read[2] = {-1, -1};
  std::size_t change = 0, draw = 0;
  for (std::size_t n = 0; n < mine.size(); ++n) {
    const std::size_t k = mine[n];
    while (change < h.changes.size() && h.changes[change].first_fragment <= k) {
      const std::size_t copy = buffers == 1 ? 0 : (change + 1) % 2;
      const Cycle first = std::max(free, last_read[copy] + 1);
      const Cycle commit = first + static_cast<Cycle>(h.changes[change].writes.size()) - 1;
      free = commit + 1;
      not_before = commit + 1;
      ++change;
      draw = change;
    }
    const StageStamps& s = r.records.stamps[k];
    ASSERT_EQ(s.offer, std::max(o[n], not_before)) << "pipe " << pipe << " fragment " << k;
    last_read[buffers == 1 ? 0 : draw % 2] =
        std::max(last_read[buffers == 1 ? 0 : draw % 2], s.a3 + kStateReadOffset);
    free = std::max(free, s.l2 + 1);
  }
}

class StateChanges : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(StateChanges, EachDrawHasItsStateAndWaitsForItsCommit) {
  model::Params p;
  p.microarchitecture.state_buffers = std::get<0>(GetParam());
  p.microarchitecture.pipes = std::get<1>(GetParam());
  p.microarchitecture.sink_ready_probability = 0.7;
  const Banded b = banded(p, 64);
  ASSERT_EQ(b.host.changes.size(), 4u);
  SimulationOptions o;
  o.records = true;
  const SimulationResult r = simulate(b.host, p, o);
  EXPECT_EQ(r.records.codes, datapath_codes(b.host, p));
  for (int pipe = 0; pipe < p.microarchitecture.pipes; ++pipe) {
    expect_offers_follow_the_rule(b.host, p, r, pipe);
  }
  EXPECT_EQ(r.state_port.changes, 4 * p.microarchitecture.pipes);
  EXPECT_EQ(r.state_port.writes, 4 * 260 * p.microarchitecture.pipes);
  EXPECT_GT(r.state_held_cycles, 0);
}

INSTANTIATE_TEST_SUITE_P(BuffersAndPipes, StateChanges,
                         ::testing::Combine(::testing::Values(1, 2), ::testing::Values(1, 3)));

TEST(StateChanges, TwoBuffersOverlapTheWritesWithTheDrawBefore) {
  model::Params one;
  model::Params two;
  two.microarchitecture.state_buffers = 2;
  const Banded b1 = banded(one, 64);
  const Banded b2 = banded(two, 64);
  SimulationOptions o;
  o.records = true;
  const SimulationResult r1 = simulate(b1.host, one, o);
  const SimulationResult r2 = simulate(b2.host, two, o);
  // One buffer waits at every change for the last fragment to read the
  // table: from its L2 accept that is at least L_L2 + L_A1 + M + 2 = 3 + 27
  // + 20 + 2 cycles at the defaults, less the one of `free`. Two wait only
  // where the draw before last still reads, which on this scene, whose draws
  // are hundreds of fragments long, never happens.
  EXPECT_GE(r1.state_port.wait_cycles, 4 * 51);
  EXPECT_EQ(r2.state_port.wait_cycles, 0);
  EXPECT_LT(r2.cycles, r1.cycles);
  EXPECT_EQ(r1.records.codes, r2.records.codes);
}

TEST(StateChanges, AFrameOfOneDrawHasNone) {
  const model::Params p;
  Banded b = banded(p, 32);
  b.host.changes.clear();
  const SimulationResult r = simulate(b.host, p, kRecorded);
  EXPECT_EQ(r.state_port.changes, 0);
  EXPECT_EQ(r.state_held_cycles, 0);
}

TEST(StateChanges, StateChangesTravelBetweenTriangles) {
  const model::Params p;
  // Large enough that triangles cover several pixels.
  Banded b = banded(p, 128);
  b.host.changes.clear();
  std::size_t inside = 1;
  while (inside < b.host.fragments.size() &&
         b.host.fragments[inside].triangle != b.host.fragments[inside - 1].triangle) {
    ++inside;
  }
  ASSERT_LT(inside, b.host.fragments.size()) << "no triangle of two fragments";
  const model::PipeState s = model::initial_state(b.host);
  try {
    model::add_state_change(b.host, inside, s, p);
    FAIL() << "a change inside a triangle was taken";
  } catch (const model::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("in the middle of triangle"), std::string::npos);
  }
}

}  // namespace
}  // namespace bm::tlm
