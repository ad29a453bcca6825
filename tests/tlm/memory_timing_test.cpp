// The texture memory's latency arithmetic of TIMING.md section 4 in plain
// C++ (MemoryPort, CacheTags, TexelMemoryTiming): cases derived by hand, and
// the identity with the TLM model, whose texture memory and texel cache
// modules time their transactions with the same classes.
#include "bm/tlm/memory_timing.hpp"
// The header is for the RTL harness too: it must not pull in SystemC.
#if defined(SYSTEMC_INCLUDED) || defined(SYSTEMC_VERSION)
#error "memory_timing.hpp includes SystemC"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

// ---------------------------------------------------------------------------
// MemoryPort: start = max(issue, free), free = start + ceil(n / W), data =
// start + M.

TEST(MemoryPort, LoneRequestArrivesAfterTheLatency) {
  MemoryPort port(20, 4);
  EXPECT_EQ(port.serve(7, 4), 27);
  EXPECT_EQ(port.bytes_read(), 4);
  EXPECT_EQ(port.requests(), 1);
}

TEST(MemoryPort, RequestsWiderThanThePortQueue) {
  // M = 10, W = 4, 6-byte requests: each holds the port ceil(6/4) = 2 cycles.
  //   issue  start          free  data = start + 10
  //   0      0              2     10
  //   0      max(0, 2) = 2  4     12
  //   1      max(1, 4) = 4  6     14
  //   5      max(5, 6) = 6  8     16
  //   20     20             22    30   (the port was idle from 8)
  MemoryPort port(10, 4);
  EXPECT_EQ(port.serve(0, 6), 10);
  EXPECT_EQ(port.serve(0, 6), 12);
  EXPECT_EQ(port.serve(1, 6), 14);
  EXPECT_EQ(port.serve(5, 6), 16);
  EXPECT_EQ(port.serve(20, 6), 30);
  EXPECT_EQ(port.bytes_read(), 30);
  EXPECT_EQ(port.requests(), 5);
}

TEST(MemoryPort, PortCyclesRoundUp) {
  // W = 3: a 4-byte request holds ceil(4/3) = 2 cycles, a 3-byte one 1, a
  // 32-byte line 11. M = 1. Issues all at 0:
  //   4 bytes: start 0, free 2, data 1
  //   3 bytes: start 2, free 3, data 3
  //   32 bytes: start 3, free 14, data 4
  //   1 byte: start 14, free 15, data 15
  MemoryPort port(1, 3);
  EXPECT_EQ(port.serve(0, 4), 1);
  EXPECT_EQ(port.serve(0, 3), 3);
  EXPECT_EQ(port.serve(0, 32), 4);
  EXPECT_EQ(port.serve(0, 1), 15);
  EXPECT_EQ(port.bytes_read(), 40);
}

TEST(MemoryPort, RejectsNonsense) {
  EXPECT_THROW(MemoryPort(0, 4), std::invalid_argument);
  EXPECT_THROW(MemoryPort(20, 0), std::invalid_argument);
  MemoryPort port(20, 4);
  EXPECT_THROW(port.serve(0, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// CacheTags: line = address / line bytes, set = line mod sets, LRU within a
// set, allocate on miss.

void expect_lookup(const CacheTags::Lookup& got, bool hit, std::uint64_t set, int way) {
  EXPECT_EQ(got.hit, hit);
  EXPECT_EQ(got.set, set);
  EXPECT_EQ(got.way, way);
}

TEST(CacheTags, HitMissAndLruEviction) {
  // 64 bytes of 16-byte lines, 2 ways: 2 sets. Lines 0, 2, 4 fall in set 0,
  // line 1 in set 1.
  //   address line set  result                         set 0 after (LRU first)
  //   0       0    0    miss, way 0 (empty)            {0}
  //   36      2    0    miss, way 1 (empty)            {0, 2}
  //   20      1    1    miss, way 0 of set 1           {0, 2}
  //   4       0    0    hit, way 0                     {2, 0}
  //   64      4    0    miss, evicts line 2 in way 1   {0, 4}
  //   40      2    0    miss, evicts line 0 in way 0   {4, 2}
  //   30      1    1    hit, way 0 of set 1            {4, 2}
  //   15      0    0    miss, evicts line 4 in way 1   {2, 0}
  CacheTags tags(64, 16, 2);
  EXPECT_EQ(tags.line_bytes(), 16);
  expect_lookup(tags.lookup(0), false, 0, 0);
  expect_lookup(tags.lookup(36), false, 0, 1);
  expect_lookup(tags.lookup(20), false, 1, 0);
  expect_lookup(tags.lookup(4), true, 0, 0);
  expect_lookup(tags.lookup(64), false, 0, 1);
  expect_lookup(tags.lookup(40), false, 0, 0);
  expect_lookup(tags.lookup(30), true, 1, 0);
  expect_lookup(tags.lookup(15), false, 0, 1);
  EXPECT_EQ(tags.hits(), 2);
  EXPECT_EQ(tags.misses(), 6);
}

TEST(CacheTags, DirectMappedConflict) {
  // 4 sets of one 32-byte line: addresses 0 and 128 (lines 0 and 4) share
  // set 0 and evict each other; address 44 (line 1) sits in set 1.
  CacheTags tags(128, 32, 1);
  expect_lookup(tags.lookup(0), false, 0, 0);
  expect_lookup(tags.lookup(128), false, 0, 0);
  expect_lookup(tags.lookup(44), false, 1, 0);
  expect_lookup(tags.lookup(0), false, 0, 0);
  expect_lookup(tags.lookup(40), true, 1, 0);
  EXPECT_EQ(tags.hits(), 1);
  EXPECT_EQ(tags.misses(), 4);
}

TEST(CacheTags, RejectsAPartialSet) {
  EXPECT_THROW(CacheTags(100, 32, 2), std::invalid_argument);
  EXPECT_THROW(CacheTags(32, 32, 2), std::invalid_argument);
  EXPECT_THROW(CacheTags(64, 0, 2), std::invalid_argument);
  EXPECT_THROW(CacheTags(64, 32, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// TexelMemoryTiming.

TEST(TexelMemoryTiming, WithoutCacheEveryTexelGoesToMemory) {
  // M = 10, W = 2, 4-byte texels: 2 port cycles each. Issues 0, 1, 2, 3, 4,
  // 30, 31: starts 0, 2, 4, 6, 8 (the port is the bottleneck), then 30 and
  // 32; data = start + 10.
  model::MicroArchParams m;
  m.memory_latency = 10;
  m.memory_bytes_per_cycle = 2;
  TexelMemoryTiming t(m);
  EXPECT_EQ(t.cache(), nullptr);
  const std::vector<Cycle> issue = {0, 1, 2, 3, 4, 30, 31};
  const std::vector<Cycle> data = {10, 12, 14, 16, 18, 40, 42};
  for (std::size_t k = 0; k < issue.size(); ++k) {
    EXPECT_EQ(t.data_cycle(issue[k], 4 * k, 4), data[k]) << k;
  }
  EXPECT_EQ(t.port().bytes_read(), 28);
  EXPECT_EQ(t.port().requests(), 7);
}

TEST(TexelMemoryTiming, CacheHitsMissesAndLineReads) {
  // 64-byte cache of 16-byte lines, 2 ways (2 sets), hit latency 2; M = 10,
  // W = 4, so a line read holds the port 4 cycles. 4-byte texels.
  //   issue address line set  lookup                 start/free  data
  //   0     0       0    0    miss {0}               0 / 4       0 + 10 + 2 = 12
  //   1     4       0    0    hit                                1 + 2 = 3
  //   2     36      2    0    miss {0, 2}            4 / 8       16
  //   3     64      4    0    miss, evicts 0 (LRU)   8 / 12      20
  //   4     0       0    0    miss, evicts 2         12 / 16     24
  //   30    68      4    0    hit                                32
  //   31    20      1    1    miss                   31 / 35     43
  // Five line reads of 16 bytes: 80 bytes, 5 requests; 2 hits.
  model::MicroArchParams m;
  m.memory_latency = 10;
  m.memory_bytes_per_cycle = 4;
  m.cache_bytes = 64;
  m.cache_line_bytes = 16;
  m.cache_ways = 2;
  m.cache_hit_latency = 2;
  TexelMemoryTiming t(m);
  ASSERT_NE(t.cache(), nullptr);
  const std::vector<Cycle> issue = {0, 1, 2, 3, 4, 30, 31};
  const std::vector<std::uint64_t> address = {0, 4, 36, 64, 0, 68, 20};
  const std::vector<Cycle> data = {12, 3, 16, 20, 24, 32, 43};
  for (std::size_t k = 0; k < issue.size(); ++k) {
    EXPECT_EQ(t.data_cycle(issue[k], address[k], 4), data[k]) << k;
  }
  EXPECT_EQ(t.cache()->hits(), 2);
  EXPECT_EQ(t.cache()->misses(), 5);
  EXPECT_EQ(t.port().bytes_read(), 80);
  EXPECT_EQ(t.port().requests(), 5);
}

// ---------------------------------------------------------------------------
// Identity with the TLM model: replaying each pipe's requests (the A2 accept
// cycles of its fragments, in order) through a fresh TexelMemoryTiming gives
// data cycles d with a2_response[k] = max(d[k], a2_response[k-1] + 1).

struct Workload {
  std::unique_ptr<model::AngularTexture> texture;  // the stream points here
  model::HostStream host;
};

// The bump-mapped sphere with bricks, as the scene tests set it up.
std::unique_ptr<Workload> sphere(int size, const model::Params& p) {
  auto w = std::make_unique<Workload>();
  const golden::Edge edge = golden::Edge::kWrap;
  const golden::Scene scene = golden::make_scene(golden::SceneKind::kSphere, size, size);
  golden::RenderSettings settings;
  settings.method = golden::Method::kAngular;
  settings.light_vector = golden::LightVector::kInterpolated;
  settings.light = golden::directional_light(scene.default_light);
  settings.material = {0.05, 0.3, 32.0};
  settings.width = settings.height = size;
  const golden::BumpTexture bump = golden::make_bump_texture(
      golden::gradients(golden::bricks(size, size), golden::Filter::kCentral, edge, 4.0), edge);
  w->texture = std::make_unique<model::AngularTexture>(model::quantize_texture(bump.gradients, p));
  w->host = model::build_host_stream(scene, *w->texture, edge, settings, p);
  return w;
}

struct Replay {
  std::int64_t bytes = 0;
  std::int64_t requests = 0;
  std::int64_t hits = 0;
  std::int64_t misses = 0;
  std::int64_t held = 0;  // responses later than their data, held for order
};

Replay expect_replay_matches(const model::HostStream& h, const model::Params& p,
                             const SimulationResult& r) {
  const model::MicroArchParams& m = p.microarchitecture;
  const int bytes = model::texel_bytes(p);
  Replay out;
  for (int pipe = 0; pipe < m.pipes; ++pipe) {
    SCOPED_TRACE("pipe " + std::to_string(pipe));
    TexelMemoryTiming memory(m);
    Cycle previous = std::numeric_limits<Cycle>::min() / 2;
    int failures = 0;
    for (std::size_t k = static_cast<std::size_t>(pipe); k < h.fragments.size() && failures < 5;
         k += static_cast<std::size_t>(m.pipes)) {
      const model::FragmentWord& f = h.fragments[k].word;
      const std::uint64_t address =
          (static_cast<std::uint64_t>(f.texel_j) * static_cast<std::uint64_t>(h.texture->width) +
           static_cast<std::uint64_t>(f.texel_i)) *
          static_cast<std::uint64_t>(bytes);
      const StageStamps& s = r.records.stamps[k];
      const Cycle d = memory.data_cycle(s.a2, address, bytes);
      const Cycle response = std::max(d, previous + 1);
      if (s.a2_response != response) {
        ADD_FAILURE() << "fragment " << k << ": a2 " << s.a2 << ", data " << d << ", response "
                      << s.a2_response << ", expected " << response;
        ++failures;
      }
      if (s.a2_response > d) ++out.held;
      previous = s.a2_response;
    }
    out.bytes += memory.port().bytes_read();
    out.requests += memory.port().requests();
    if (memory.cache() != nullptr) {
      out.hits += memory.cache()->hits();
      out.misses += memory.cache()->misses();
    }
  }
  EXPECT_EQ(out.bytes, r.memory_bytes);
  EXPECT_EQ(out.requests, r.memory_requests);
  EXPECT_EQ(out.hits, r.cache_hits);
  EXPECT_EQ(out.misses, r.cache_misses);
  return out;
}

struct Config {
  std::string name;
  model::Params p;
};

std::vector<Config> configs() {
  std::vector<Config> c;
  c.push_back({"defaults", {}});
  model::Params narrow;  // 4-byte texels through a 1-byte port: the port paces A2
  narrow.microarchitecture.memory_bytes_per_cycle = 1;
  narrow.microarchitecture.pipes = 2;
  c.push_back({"no cache, 1 byte per cycle, 2 pipes", narrow});
  model::Params cached;
  cached.microarchitecture.cache_bytes = 4096;
  c.push_back({"4 KB cache", cached});
  model::Params small;  // many misses, each a 32-byte line through a 2-byte port
  small.microarchitecture.cache_bytes = 256;
  small.microarchitecture.cache_ways = 2;
  small.microarchitecture.memory_bytes_per_cycle = 2;
  small.microarchitecture.memory_latency = 30;
  small.microarchitecture.cache_hit_latency = 3;
  small.microarchitecture.pipes = 2;
  small.microarchitecture.sink_ready_probability = 0.7;
  c.push_back({"256-byte cache, 2 bytes per cycle, 2 pipes, slow sink", small});
  return c;
}

TEST(TexelMemoryTiming, ReplayOfTheModelsRequestsGivesItsResponses) {
  for (const Config& c : configs()) {
    SCOPED_TRACE(c.name);
    const auto w = sphere(128, c.p);
    ASSERT_GT(w->host.fragments.size(), 1000u);
    const SimulationResult r = simulate(w->host, c.p, kRecorded);
    const Replay replay = expect_replay_matches(w->host, c.p, r);
    if (c.p.microarchitecture.cache_bytes > 0) {
      // Hits behind a miss wait for it: the in-order term is exercised.
      EXPECT_GT(replay.held, 0);
      EXPECT_GT(replay.misses, 0);
      EXPECT_GT(replay.hits, 0);
    }
  }
}

}  // namespace
}  // namespace bm::tlm
