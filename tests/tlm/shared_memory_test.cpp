// The simulator on the shared memory system (TIMING.md section 11): the
// pipes' requests reach bm::tlm::MemorySystem in cycle order, so replaying
// the simulator's own A2 requests through a fresh system gives the cycles
// its A2 received; the texels come from one laid-out copy of the texture,
// so the image is the datapath's whatever the layout; and a shared system
// built like the private port times a single pipe exactly as that port does.
#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/memory_system_config.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/texel_address_map.hpp"
#include "bricks_workload.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

std::unique_ptr<testing::BricksWorkload> workload(const model::Params& p, golden::SceneKind kind,
                                                  int size) {
  return testing::bricks_workload(p, kind, size);
}

model::Params shared(int pipes) {
  model::Params p;
  p.microarchitecture.pipes = pipes;
  model::MemorySystemParams& ms = p.microarchitecture.memory_system;
  ms.kind = model::MemorySystemKind::kShared;
  ms.l1 = {1024, 32, 2, model::Replacement::kLru, 2, 4};
  ms.l2 = {16384, 64, 4, model::Replacement::kLru, 6, 8};
  ms.bytes_per_cycle = 8;
  ms.queue_depth = 4;
  ms.dram = {4, 1024, 15, 35};
  return p;
}

// The linear texel addresses A2 sends for fragment k, in order.
std::vector<std::uint64_t> linear_addresses(const model::HostStream& host,
                                            const model::HostFragment& f, const model::Params& p) {
  const auto bytes = static_cast<std::uint64_t>(model::texel_bytes(p));
  if (host.mips == nullptr) {
    return {(static_cast<std::uint64_t>(f.word.texel_j) * host.texture->width + f.word.texel_i) *
            bytes};
  }
  std::vector<std::uint64_t> bases{0};
  for (const model::VectorTexture& l : host.mips->levels) {
    bases.push_back(bases.back() + l.data.size() * bytes);
  }
  const model::FixedFootprint taps = model::fixed_footprint(
      *host.mips, f.word.filter, host.edge, p.angular_unit.sampler, model::filter_format(p));
  std::vector<std::uint64_t> out;
  for (int k = 0; k < taps.count; ++k) {
    const model::FixedTap& t = taps.taps[static_cast<std::size_t>(k)];
    const auto w =
        static_cast<std::uint64_t>(host.mips->levels[static_cast<std::size_t>(t.level)].width);
    out.push_back(bases[static_cast<std::size_t>(t.level)] +
                  (static_cast<std::uint64_t>(t.j) * w + static_cast<std::uint64_t>(t.i)) * bytes);
  }
  return out;
}

// Nearest sampling, one request per fragment on its A2 accept cycle: the
// simulator's requests replayed through a fresh system, all pipes' requests
// of a cycle together, answer on the cycles the simulator's A2 received them.
TEST(SharedMemory, ReplaysTheSimulatorsRequestsInCycleOrder) {
  for (model::LayoutKind layout : {model::LayoutKind::kLinear, model::LayoutKind::kMorton}) {
    for (int pipes : {2, 3}) {
      model::Params p = shared(pipes);
      p.microarchitecture.memory_system.layout = layout;
      p.microarchitecture.sink_ready_probability = 0.7;
      const auto w = workload(p, golden::SceneKind::kSphere, 96);
      const SimulationResult r = simulate(w->host, p, kRecorded);
      ASSERT_TRUE(r.memory_system.has_value());
      const TexelAddressMap map = texel_address_map(w->host, p);
      std::map<Cycle, std::vector<std::size_t>> by_cycle;
      for (std::size_t k = 0; k < w->host.fragments.size(); ++k) {
        by_cycle[r.records.stamps[k].a2].push_back(k);
      }
      MemorySystem system(memory_system_config(p));
      int failures = 0;
      for (const auto& [cycle, fragments] : by_cycle) {
        std::vector<MemoryRequest> requests;
        for (std::size_t k : fragments) {
          const std::uint64_t a = linear_addresses(w->host, w->host.fragments[k], p)[0];
          requests.push_back({static_cast<int>(k % static_cast<std::size_t>(pipes)), map.map(a),
                              model::texel_bytes(p)});
        }
        const std::vector<MemoryResponse> got = system.arbitrate(cycle, requests);
        for (std::size_t i = 0; i < fragments.size() && failures < 10; ++i) {
          if (got[i].ready != r.records.stamps[fragments[i]].a2_response) {
            ADD_FAILURE() << pipes << " pipes, " << model::to_string(layout) << ": fragment "
                          << fragments[i] << " at " << cycle << ": ready " << got[i].ready
                          << ", the simulator's " << r.records.stamps[fragments[i]].a2_response;
            ++failures;
          }
        }
      }
      EXPECT_EQ(system.stats().requests, r.memory_system->requests);
      EXPECT_EQ(system.stats().memory.bytes, r.memory_system->memory.bytes);
      EXPECT_EQ(system.stats().l2.hits, r.memory_system->l2.hits);
      // The shared bus is what limits these pipes: the arbiter held requests.
      EXPECT_GT(r.memory_system->accept_delay.total(), 0);
    }
  }
}

// The texels come from the laid-out copy: every layout, every sampler, the
// image is the datapath's.
TEST(SharedMemory, ImagesAreTheDatapathsInEveryLayout) {
  for (golden::SamplerMode mode :
       {golden::SamplerMode::kNearest, golden::SamplerMode::kTrilinear}) {
    for (model::LayoutKind layout :
         {model::LayoutKind::kLinear, model::LayoutKind::kBlocked, model::LayoutKind::kMorton}) {
      model::Params p = shared(2);
      p.angular_unit.sampler = mode;
      p.microarchitecture.memory_system.layout = layout;
      p.microarchitecture.memory_system.layout_block = 8;
      const auto w = workload(p, golden::SceneKind::kPlane, 48);
      const SimulationResult r = simulate(w->host, p, kRecorded);
      const model::FixedRenderResult f =
          model::render_fixed(w->scene, *w->texture, w->bump.edge, w->settings, p, w->mips.get());
      EXPECT_EQ(r.codes.data, f.codes.data)
          << golden::to_string(mode) << " " << model::to_string(layout);
    }
  }
}

// One pipe through a shared system built as the private port (section 11.8:
// one latency, the queue and MSHRs at their limits) is timed as that port.
TEST(SharedMemory, ASharedSystemLikeThePrivatePortTimesOnePipeAlike) {
  for (golden::SamplerMode mode : {golden::SamplerMode::kNearest, golden::SamplerMode::kBilinear}) {
    model::Params priv;
    priv.angular_unit.sampler = mode;
    priv.microarchitecture.cache_bytes = 2048;
    priv.microarchitecture.memory_latency = 25;
    priv.microarchitecture.memory_bytes_per_cycle = 8;
    model::Params sh = priv;
    sh.microarchitecture.cache_bytes = 0;
    model::MemorySystemParams& ms = sh.microarchitecture.memory_system;
    ms.kind = model::MemorySystemKind::kShared;
    static_cast<model::MemoryHierarchyParams&>(ms) = private_port_config(priv.microarchitecture);
    const auto w = workload(priv, golden::SceneKind::kSphere, 64);
    const SimulationResult a = simulate(w->host, priv, kRecorded);
    const SimulationResult b = simulate(w->host, sh, kRecorded);
    ASSERT_EQ(a.records.stamps.size(), b.records.stamps.size());
    EXPECT_EQ(a.cycles, b.cycles);
    for (std::size_t k = 0; k < a.records.stamps.size(); ++k) {
      ASSERT_EQ(a.records.stamps[k].a2_response, b.records.stamps[k].a2_response)
          << golden::to_string(mode) << " fragment " << k;
      ASSERT_EQ(a.records.stamps[k].sink, b.records.stamps[k].sink) << k;
    }
    EXPECT_EQ(a.cache_hits + a.cache_misses, b.memory_system->l1_total().requests);
    EXPECT_EQ(a.codes.data, b.codes.data);
  }
}

// Filtering through the shared system: a fragment's requests are presented
// one a cycle, each no earlier than the cycle after the previous was
// accepted, so the replay needs the per-request cycles; what the simulator
// can show is that every tap went through the system.
TEST(SharedMemory, EveryTapOfAFilteringSamplerIsARequest) {
  model::Params p = shared(2);
  p.angular_unit.sampler = golden::SamplerMode::kBilinear;
  const auto w = workload(p, golden::SceneKind::kSphere, 48);
  const SimulationResult r = simulate(w->host, p, kRecorded);
  std::int64_t taps = 0;
  for (const model::HostFragment& f : w->host.fragments) {
    taps += static_cast<std::int64_t>(linear_addresses(w->host, f, p).size());
  }
  EXPECT_EQ(r.memory_system->requests, taps);
  EXPECT_EQ(r.memory_system->l1_total().requests, taps);
}

// Hakura and Gupta's (1997) qualitative results on the plane seen at an
// angle and turned 30 degrees about the vertical, so that texel rows run
// diagonally across the screen.
struct Locality {
  double l1_hit_rate;
  double texel_bytes_per_fragment;
  double memory_bytes_per_fragment;
};

Locality locality(golden::SamplerMode mode, model::LayoutKind layout, int l1_bytes) {
  model::Params p;
  p.angular_unit.sampler = mode;
  model::MemorySystemParams& ms = p.microarchitecture.memory_system;
  ms.kind = model::MemorySystemKind::kShared;
  ms.l1.bytes = l1_bytes;
  ms.layout = layout;
  const auto w =
      testing::bricks_workload(p, golden::SceneKind::kPlane, 96, 128, [](golden::Scene& scene) {
        scene.camera.eye = {2.5, -4.33, 4.0};
        scene.camera.target = {0.0, 0.0, 0.0};
        scene.camera.up = {0.0, 0.0, 1.0};
      });
  const SimulationResult r = simulate(w->host, p, kRecorded);
  const double fragments = static_cast<double>(r.fragments);
  const CacheStats l1 = r.memory_system->l1_total();
  return {l1.hit_rate(), static_cast<double>(l1.bytes_requested) / fragments,
          static_cast<double>(r.memory_system->memory.bytes) / fragments};
}

TEST(SharedMemoryLocality, TiledLayoutsBeatLinearOnARotatedPlane) {
  const Locality linear =
      locality(golden::SamplerMode::kBilinear, model::LayoutKind::kLinear, 1024);
  const Locality blocked =
      locality(golden::SamplerMode::kBilinear, model::LayoutKind::kBlocked, 1024);
  const Locality morton =
      locality(golden::SamplerMode::kBilinear, model::LayoutKind::kMorton, 1024);
  EXPECT_GT(blocked.l1_hit_rate, linear.l1_hit_rate + 0.05);
  EXPECT_GT(morton.l1_hit_rate, linear.l1_hit_rate + 0.05);
  EXPECT_LT(blocked.memory_bytes_per_fragment, 0.5 * linear.memory_bytes_per_fragment);
  // The layout moves texels, not requests.
  EXPECT_DOUBLE_EQ(blocked.texel_bytes_per_fragment, linear.texel_bytes_per_fragment);
}

TEST(SharedMemoryLocality, TrilinearAsksForMoreThanBilinearAndBilinearThanNearest) {
  const auto at = [](golden::SamplerMode m) {
    return locality(m, model::LayoutKind::kBlocked, 4096);
  };
  const Locality nearest = at(golden::SamplerMode::kNearest);
  const Locality bilinear = at(golden::SamplerMode::kBilinear);
  const Locality trilinear = at(golden::SamplerMode::kTrilinear);
  EXPECT_DOUBLE_EQ(nearest.texel_bytes_per_fragment, 4.0);    // one 4-byte word
  EXPECT_DOUBLE_EQ(bilinear.texel_bytes_per_fragment, 16.0);  // four
  EXPECT_GT(trilinear.texel_bytes_per_fragment, 16.0);        // eight where lambda > 0
  EXPECT_LE(trilinear.texel_bytes_per_fragment, 32.0);
  EXPECT_GT(trilinear.memory_bytes_per_fragment, bilinear.memory_bytes_per_fragment);
}

TEST(SharedMemoryLocality, HitRateRisesWithTheCacheSizeUntilTheWorkingSetFits) {
  double last = 0.0;
  std::vector<double> rates;
  for (int bytes : {256, 1024, 4096, 16384, 65536, 262144}) {
    rates.push_back(
        locality(golden::SamplerMode::kTrilinear, model::LayoutKind::kBlocked, bytes).l1_hit_rate);
    EXPECT_GE(rates.back(), last) << bytes << " bytes";
    last = rates.back();
  }
  EXPECT_GT(rates[2], rates[0] + 0.02);
  // The whole 128x128 chain (about 87 KiB of 4-byte texels) fits in 256 KiB:
  // only the compulsory misses are left, and doubling again changes little.
  EXPECT_LT(rates[5] - rates[4], rates[1] - rates[0]);
}

// The loosely-timed mode on the shared memory system, on the standard
// scenes: A2's and A3's credits are kept (TIMING.md section 8), so the
// memory latency A2's FIFO must cover and a slow sink limit it as they limit
// the exact mode; within 2% of exact cycles.
TEST(SharedMemory, LooseIsWithinTwoPercentOfExactOnTheStandardScenes) {
  model::Params slow = shared(2);
  slow.microarchitecture.sink_ready_probability = 0.5;
  slow.microarchitecture.memory_system.dram = {4, 1024, 100, 200};
  model::Params trilinear = shared(3);
  trilinear.angular_unit.sampler = golden::SamplerMode::kTrilinear;
  trilinear.microarchitecture.memory_system.layout = model::LayoutKind::kBlocked;
  for (const model::Params& p : {shared(1), shared(2), slow, trilinear}) {
    for (golden::SceneKind kind : {golden::SceneKind::kFlat, golden::SceneKind::kPlane,
                                   golden::SceneKind::kSphere, golden::SceneKind::kTorus}) {
      const auto w = workload(p, kind, 64);
      SimulationOptions loose;
      loose.records = true;
      loose.mode = TimingMode::kLoose;
      const double exact = static_cast<double>(simulate(w->host, p, kRecorded).cycles);
      const double approximate = static_cast<double>(simulate(w->host, p, loose).cycles);
      EXPECT_NEAR(approximate / exact, 1.0, 0.02)
          << golden::to_string(kind) << ", " << p.microarchitecture.pipes << " pipes: loose "
          << approximate << ", exact " << exact;
    }
  }
}

TEST(SharedMemory, ThePrivatePortReportsNoMemorySystem) {
  model::Params p;
  const auto w = workload(p, golden::SceneKind::kSphere, 32);
  EXPECT_FALSE(simulate(w->host, p, kRecorded).memory_system.has_value());
}

}  // namespace
}  // namespace bm::tlm
