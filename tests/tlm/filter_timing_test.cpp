// The filtering A2 in the TLM (TIMING.md section 4): the image is the
// datapath's, bit for bit; A2 issues each fragment's footprint on
// consecutive cycles, so it takes the next fragment that many cycles later,
// and the fragment's data are there only after its last request's.
#include <gtest/gtest.h>

#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tlm/simulator.hpp"
#include "bricks_workload.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

std::unique_ptr<testing::BricksWorkload> sphere(const model::Params& p, int size) {
  return testing::bricks_workload(p, golden::SceneKind::kSphere, size);
}

int taps_of(const model::HostStream& h, const model::HostFragment& f, const model::Params& p) {
  return model::fixed_footprint(*h.mips, f.word.filter, h.edge, p.angular_unit.sampler,
                                model::filter_format(p))
      .count;
}

TEST(FilterTiming, ImagesAreTheDatapathsAndEveryTapIsARequest) {
  for (golden::SamplerMode mode :
       {golden::SamplerMode::kBilinear, golden::SamplerMode::kTrilinear}) {
    for (int cache : {0, 4096}) {
      model::Params p;
      p.angular_unit.sampler = mode;
      p.microarchitecture.cache_bytes = cache;
      p.microarchitecture.pipes = cache ? 2 : 1;
      const auto w = sphere(p, 40);
      const SimulationResult r = simulate(w->host, p, kRecorded);
      const model::FixedRenderResult f =
          model::render_fixed(w->scene, *w->texture, w->bump.edge, w->settings, p, w->mips.get());
      EXPECT_EQ(r.codes.data, f.codes.data) << golden::to_string(mode) << " cache " << cache;
      std::int64_t taps = 0;
      for (const model::HostFragment& h : w->host.fragments) taps += taps_of(w->host, h, p);
      EXPECT_GT(taps, 4 * static_cast<std::int64_t>(w->host.fragments.size()) - 1);
      if (cache == 0) {
        EXPECT_EQ(r.memory_requests, taps);
        EXPECT_EQ(r.memory_bytes, taps * model::texel_bytes(p));
      } else {
        EXPECT_EQ(r.cache_hits + r.cache_misses, taps);
      }
    }
  }
}

// One pipe without a cache: A2 accepts fragment k + 1 no earlier than its
// n[k] requests after fragment k, and fragment k's response comes at least
// M after its last request.
TEST(FilterTiming, FootprintRequestsTakeOneCycleEach) {
  model::Params p;
  p.angular_unit.sampler = golden::SamplerMode::kTrilinear;
  p.microarchitecture.memory_latency = 7;
  p.microarchitecture.memory_bytes_per_cycle = 64;  // the port never paces A2
  const auto w = sphere(p, 32);
  const SimulationResult r = simulate(w->host, p, kRecorded);
  const auto& s = r.records.stamps;
  ASSERT_EQ(s.size(), w->host.fragments.size());
  int eight = 0;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const int n = taps_of(w->host, w->host.fragments[k], p);
    eight += n == 8;
    EXPECT_GE(s[k + 1].a2, s[k].a2 + n) << k;
    EXPECT_GE(s[k].a2_response, s[k].a2 + (n - 1) + 7) << k;
  }
  EXPECT_GT(eight, 100);  // trilinear across two levels is common here
  // The exact spacing holds somewhere: A2 is the bottleneck.
  bool tight = false;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    tight = tight || s[k + 1].a2 == s[k].a2 + taps_of(w->host, w->host.fragments[k], p);
  }
  EXPECT_TRUE(tight);
}

}  // namespace
}  // namespace bm::tlm
