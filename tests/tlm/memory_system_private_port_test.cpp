// Today's private per-pipe texture port (TIMING.md section 4) as a
// configuration of the shared memory system: on request streams shaped like
// A2's (one request a cycle at most, at most a2_fifo_depth waiting for their
// responses), private_port_config() answers every request on the cycle
// TexelMemoryTiming plus the in-order term r[k] = max(d[k], r[k-1] + 1) does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/memory_timing.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/texture_layout.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

struct Issued {
  Cycle issue;
  std::uint64_t address;
  Cycle data;   // TexelMemoryTiming's
  Cycle ready;  // with the in-order term
  bool hit;     // TexelMemoryTiming's cache called it a hit
};

// One pipe's stream, closed-loop as A2 issues: a[k] >= a[k-1] + 1 and
// a[k] >= r[k-D] + 1 (a FIFO of D fragments waiting for texels), with random
// extra gaps; addresses walk a 256 x 256 texture of 4-byte texels with short
// steps and occasional jumps, so that a cache sees hits, misses, conflicts
// and hits on lines still in flight.
std::vector<Issued> a2_stream(const model::MicroArchParams& m, std::uint32_t seed, int count) {
  constexpr int kFifo = 24;
  constexpr int kWidth = 256;
  std::mt19937 rng(seed);
  TexelMemoryTiming reference(m);
  std::vector<Issued> out;
  int x = 0;
  int y = 0;
  for (int k = 0; k < count; ++k) {
    const int step = static_cast<int>(rng() % 16);
    if (step == 0) {
      x = static_cast<int>(rng() % kWidth);
      y = static_cast<int>(rng() % kWidth);
    } else if (step < 11) {
      x = (x + 1) % kWidth;
    } else if (step < 14) {
      y = (y + 1) % kWidth;
    } else {
      x = (x + kWidth - 3) % kWidth;
    }
    const std::uint64_t address = (static_cast<std::uint64_t>(y) * kWidth + x) * 4;
    Cycle issue = out.empty() ? 0 : out.back().issue + 1 + (rng() % 4 == 0 ? rng() % 5 : 0);
    if (k >= kFifo) issue = std::max(issue, out[static_cast<std::size_t>(k - kFifo)].ready + 1);
    const std::int64_t hits_before = reference.cache() ? reference.cache()->hits() : 0;
    const Cycle data = reference.data_cycle(issue, address, 4);
    const bool hit = reference.cache() && reference.cache()->hits() > hits_before;
    const Cycle ready = out.empty() ? data : std::max(data, out.back().ready + 1);
    out.push_back({issue, address, data, ready, hit});
  }
  return out;
}

struct Case {
  std::string name;
  model::MicroArchParams m;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"defaults: no cache, 1 pipe", {}});
  model::MicroArchParams narrow;
  narrow.memory_bytes_per_cycle = 1;
  narrow.pipes = 2;
  c.push_back({"no cache, 1 byte a cycle, 2 pipes", narrow});
  model::MicroArchParams cached;
  cached.cache_bytes = 4096;
  c.push_back({"4 KB cache", cached});
  model::MicroArchParams small;
  small.cache_bytes = 256;
  small.cache_ways = 2;
  small.memory_bytes_per_cycle = 2;
  small.memory_latency = 30;
  small.cache_hit_latency = 3;
  small.pipes = 2;
  c.push_back({"256-byte cache, 2 bytes a cycle, 2 pipes", small});
  model::MicroArchParams direct;
  direct.cache_bytes = 1024;
  direct.cache_ways = 1;
  direct.cache_line_bytes = 64;
  direct.memory_latency = 1;
  direct.memory_bytes_per_cycle = 16;
  direct.cache_hit_latency = 1;
  direct.pipes = 3;
  c.push_back({"1 KB direct-mapped, 64-byte lines, latency 1, 3 pipes", direct});
  return c;
}

TEST(MemorySystemPrivatePort, ReproducesTexelMemoryTiming) {
  std::int64_t plain_hits = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const int pipes = c.m.pipes;
    std::vector<std::vector<Issued>> streams;
    for (int p = 0; p < pipes; ++p) {
      streams.push_back(a2_stream(c.m, 1000u + static_cast<std::uint32_t>(p), 6000));
    }
    // All pipes' requests of one cycle together, in cycle order.
    struct Slot {
      int pipe;
      std::size_t k;
    };
    std::map<Cycle, std::vector<Slot>> by_cycle;
    for (int p = 0; p < pipes; ++p) {
      for (std::size_t k = 0; k < streams[static_cast<std::size_t>(p)].size(); ++k) {
        by_cycle[streams[static_cast<std::size_t>(p)][k].issue].push_back({p, k});
      }
    }
    MemorySystem system(private_port_config(c.m));
    std::int64_t merges = 0;
    std::int64_t held = 0;
    int failures = 0;
    for (const auto& [cycle, slots] : by_cycle) {
      std::vector<MemoryRequest> requests;
      for (const Slot& s : slots) {
        requests.push_back({s.pipe, streams[static_cast<std::size_t>(s.pipe)][s.k].address, 4});
      }
      const std::vector<MemoryResponse> got = system.arbitrate(cycle, requests);
      for (std::size_t i = 0; i < slots.size() && failures < 10; ++i) {
        const Issued& want = streams[static_cast<std::size_t>(slots[i].pipe)][slots[i].k];
        const MemoryResponse& r = got[i];
        const bool ok_accept = r.accepted == want.issue;
        const bool ok_ready = r.ready == want.ready;
        // A hit on a line in flight: TexelMemoryTiming times it as a plain
        // hit (issue + hit latency); this model waits for the fill. The
        // response is the same, since the line's own miss is ahead in order.
        const bool merge = r.served_by == ServedBy::kL1Merge;
        const bool ok_data =
            merge ? (want.hit && r.data > want.data && r.data <= r.ready) : r.data == want.data;
        if (!(ok_accept && ok_ready && ok_data)) {
          ADD_FAILURE() << "pipe " << slots[i].pipe << " request " << slots[i].k << " at " << cycle
                        << ": accepted " << r.accepted << ", data " << r.data << " (want "
                        << want.data << "), ready " << r.ready << " (want " << want.ready << ")";
          ++failures;
        }
        merges += merge ? 1 : 0;
        held += want.ready > want.data ? 1 : 0;
      }
    }
    // The counters agree too: TexelMemoryTiming's hits are hits and merges.
    const MemorySystemStats& s = system.stats();
    std::int64_t want_bytes = 0;
    std::int64_t want_requests = 0;
    std::int64_t want_hits = 0;
    for (int p = 0; p < pipes; ++p) {
      TexelMemoryTiming replay(c.m);
      for (const Issued& i : streams[static_cast<std::size_t>(p)]) {
        replay.data_cycle(i.issue, i.address, 4);
      }
      want_bytes += replay.port().bytes_read();
      want_requests += replay.port().requests();
      want_hits += replay.cache() ? replay.cache()->hits() : 0;
    }
    EXPECT_EQ(s.memory.bytes, want_bytes);
    EXPECT_EQ(s.memory.requests, want_requests);
    EXPECT_EQ(s.l1_total().hits + s.l1_total().merges, want_hits);
    EXPECT_EQ(s.l1_total().mshr_stall, 0);
    EXPECT_EQ(s.queue_stall, 0);
    if (c.m.cache_bytes > 0) {
      EXPECT_GT(held, 0);  // hits behind a miss wait: the in-order term is exercised
      EXPECT_GT(merges, 0);
      EXPECT_GT(s.l1_total().misses, 0);
      plain_hits += s.l1_total().hits;
    }
  }
  EXPECT_GT(plain_hits, 0);
}

// The TLM simulator's own A2 requests (the bump-mapped sphere with bricks),
// replayed through the private-port configuration, all pipes together in
// cycle order: each response is the cycle the simulator's A2 received it.
TEST(MemorySystemPrivatePort, ReplaysTheSimulatorsResponses) {
  model::Params cached;
  cached.microarchitecture.cache_bytes = 4096;
  model::Params small;
  small.microarchitecture.cache_bytes = 256;
  small.microarchitecture.memory_bytes_per_cycle = 2;
  small.microarchitecture.memory_latency = 30;
  small.microarchitecture.pipes = 2;
  small.microarchitecture.sink_ready_probability = 0.7;
  for (const model::Params& p : {cached, small}) {
    const int size = 128;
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
    const model::AngularTexture texture = model::quantize_texture(bump.gradients, p);
    const model::HostStream host = model::build_host_stream(scene, texture, edge, settings, p);
    const SimulationResult r = simulate(host, p, kRecorded);
    const int bytes = model::texel_bytes(p);
    const TextureLayout linear{LayoutKind::kLinear, 4};

    std::map<Cycle, std::vector<std::size_t>> by_cycle;
    for (std::size_t k = 0; k < host.fragments.size(); ++k) {
      by_cycle[r.records.stamps[k].a2].push_back(k);
    }
    MemorySystem system(private_port_config(p.microarchitecture));
    int failures = 0;
    for (const auto& [cycle, fragments] : by_cycle) {
      std::vector<MemoryRequest> requests;
      for (std::size_t k : fragments) {
        const model::FragmentWord& f = host.fragments[k].word;
        requests.push_back(
            {static_cast<int>(k % static_cast<std::size_t>(p.microarchitecture.pipes)),
             linear.address(f.texel_i, f.texel_j, 0, bytes, host.texture->width), bytes});
      }
      const std::vector<MemoryResponse> got = system.arbitrate(cycle, requests);
      for (std::size_t i = 0; i < fragments.size() && failures < 10; ++i) {
        if (got[i].ready != r.records.stamps[fragments[i]].a2_response) {
          ADD_FAILURE() << "fragment " << fragments[i] << " at " << cycle << ": ready "
                        << got[i].ready << ", the simulator's "
                        << r.records.stamps[fragments[i]].a2_response;
          ++failures;
        }
      }
    }
    EXPECT_EQ(system.stats().memory.bytes, r.memory_bytes);
    EXPECT_EQ(system.stats().l1_total().misses, r.cache_misses);
  }
}

}  // namespace
}  // namespace bm::tlm
