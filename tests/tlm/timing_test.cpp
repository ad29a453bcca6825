// The TLM model's cycle stamps on synthetic host streams, against the
// recurrences of TIMING.md: closed forms derived by hand for simple cases,
// and an independent evaluation of the equations for random configurations.
//
// Default micro-architecture (params.hpp): L1 {L 4, II 2, D 32}, L2 {3, 1, 4},
// A1 {27, 1, 28}, A3 {5, 1, 6}, a2_fifo_depth 24, memory latency M = 20,
// 4 bytes per cycle, no cache, texels of ceil((10 + 10) / 8) = 3 bytes stored
// at a 4-byte stride.
// For a lone fragment offered at 0 (TIMING.md sections 3-5):
//   L1 accepts its triangle at 0, the set-up leaves at 0 + 4 = 4;
//   L2 accepts at max(o, 4) = 4, A1 at 4 + 3 = 7, A2 at 7 + 27 = 34;
//   the texel arrives at 34 + 20 = 54 = r; A3 accepts at 54; the sink at
//   54 + 5 = 59. Latency 4 + 3 + 27 + 20 + 5 = 59.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/model/pipeline.hpp"
#include "bm/tlm/patterns.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/source_module.hpp"

namespace bm::tlm {
namespace {

constexpr Cycle kLatency = 59;  // L_L1 + L_L2 + L_A1 + M + L_A3 at the defaults
constexpr int kImageSize = 256;

// ---------------------------------------------------------------------------
// Synthetic host streams.

struct FragmentSpec {
  int triangle = 0;
  int i = 0;  // texel column
  int j = 0;  // texel row
};

// A host stream that owns its texture (HostStream only points to it); the
// texture is on the heap, so copies of the stream stay valid.
struct SyntheticStream : model::HostStream {
  std::shared_ptr<const model::AngularTexture> owned_texture;
};

// A frame of the given fragments: three vertices with identity frames and
// unit light and half vectors, every triangle on those three vertices, a
// texture of tex_w x tex_h texels whose codes vary with (i, j), the standard
// material {0.05, 0.3, 32}. Fragment k lands on pixel (k mod 256, k / 256
// mod 256), so pixels are overwritten only beyond 65536 fragments.
SyntheticStream synthetic_stream(const model::Params& p, int tex_w, int tex_h,
                                 const std::vector<FragmentSpec>& fragments) {
  SyntheticStream h;
  h.width = kImageSize;
  h.height = kImageSize;
  h.edge = golden::Edge::kWrap;
  const std::int64_t theta_codes = std::int64_t{1} << p.host.texel_theta_bits;
  const std::int64_t phi_codes = std::int64_t{1} << p.host.texel_phi_bits;
  auto texture = std::make_shared<model::AngularTexture>(tex_w, tex_h, model::texel_word_format(p));
  for (int j = 0; j < tex_h; ++j) {
    for (int i = 0; i < tex_w; ++i) {
      // phi codes are signed, [-2^(P-1), 2^(P-1)).
      texture->set(
          i, j, {(37 * i + 101 * j) % theta_codes, (53 * i + 17 * j) % phi_codes - phi_codes / 2});
    }
  }
  h.texture = texture.get();
  h.owned_texture = std::move(texture);
  h.coefficients = model::quantize_material({0.05, 0.3, 32.0}, p);
  h.tables = model::make_tables(p, 32.0);
  const golden::Vec3 lights[3] = {{0.6, 0.0, 0.8}, {0.0, 0.6, 0.8}, {0.0, 0.0, 1.0}};
  for (const golden::Vec3& l : lights) {
    golden::VertexInput v;  // identity frame
    v.l = l;
    v.h = golden::normalize(l + golden::Vec3{0.0, 0.0, 1.0});
    h.vertices.push_back(model::quantize_vertex(v, p));
  }
  int triangles = 0;
  for (const FragmentSpec& f : fragments) triangles = std::max(triangles, f.triangle + 1);
  h.triangles.assign(static_cast<std::size_t>(triangles), model::HostTriangle{{0, 1, 2}});
  for (std::size_t k = 0; k < fragments.size(); ++k) {
    const FragmentSpec& f = fragments[k];
    const int x = static_cast<int>(k % kImageSize);
    const int y = static_cast<int>(k / kImageSize % kImageSize);
    h.fragments.push_back(
        {f.triangle, model::quantize_fragment({0.5, 0.25, 0.25}, f.i, f.j, p), x, y});
  }
  h.raster.fragments = static_cast<long long>(fragments.size());
  return h;
}

// n fragments of one triangle on a 4 x 4 texture, texels in raster order.
SyntheticStream one_triangle(const model::Params& p, int n) {
  std::vector<FragmentSpec> f;
  for (int k = 0; k < n; ++k) f.push_back({0, k % 4, k / 4 % 4});
  return synthetic_stream(p, 4, 4, f);
}

// Triangles of `per_triangle` fragments each, n fragments in all.
SyntheticStream triangles_of(const model::Params& p, int n, int per_triangle) {
  std::vector<FragmentSpec> f;
  for (int k = 0; k < n; ++k) f.push_back({k / per_triangle, k % 4, k / 4 % 4});
  return synthetic_stream(p, 4, 4, f);
}

SimulationResult run(const model::HostStream& h, const model::Params& p,
                     TimingMode mode = TimingMode::kExact) {
  SimulationOptions o;
  o.records = true;
  o.mode = mode;
  return simulate(h, p, o);
}

const StageReport& stage(const SimulationResult& r, const std::string& name) {
  for (const StageReport& s : r.stages) {
    if (s.name == name) return s;
  }
  ADD_FAILURE() << "no stage " << name;
  static const StageReport none;
  return none;
}

// The output code of every fragment straight from the datapath, in frame
// order (set-up once per triangle run, as the pipe does).
std::vector<std::int64_t> datapath_codes(const model::HostStream& h, const model::Params& p) {
  std::vector<std::int64_t> codes;
  model::DatapathCounters c;
  model::TriangleState tri;
  int current = -1;
  for (const model::HostFragment& f : h.fragments) {
    if (f.triangle != current) {
      tri = model::setup_triangle(model::triangle_words(h, f.triangle), p, h.tables, c);
      current = f.triangle;
    }
    const model::LightAngles light = model::light_fragment(tri, f.word, p, h.tables, c);
    codes.push_back(model::shade_fragment(light, h.texture->at(f.word.texel_i, f.word.texel_j),
                                          h.coefficients, p, h.tables, c));
  }
  return codes;
}

// With p pipes, fragment k is pipe-local fragment k / p of pipe k mod p;
// datapath codes do not depend on the pipe (set-up per triangle per pipe).
void expect_codes(const model::HostStream& h, const model::Params& p, const SimulationResult& r) {
  EXPECT_EQ(r.records.codes, datapath_codes(h, p));
}

// ---------------------------------------------------------------------------
// An independent evaluation of TIMING.md sections 2-6, fragment by fragment.

constexpr Cycle kNone = std::numeric_limits<Cycle>::min() / 4;

struct RefStage {
  std::int64_t items = 0;
  Cycle ii_stall = 0;
  Cycle credit_stall = 0;
  Cycle setup_stall = 0;
  Cycle memory_stall = 0;
  Cycle backpressure_stall = 0;
  int peak = 0;
  double utilization = 0.0;
};

struct Reference {
  std::vector<StageStamps> stamps;
  Cycle cycles = 0;
  std::int64_t triangles = 0;
  RefStage l1, l2, a1, a2, a3, sink;
  std::int64_t memory_bytes = 0;
  std::int64_t memory_requests = 0;
  std::int64_t hits = 0;
  std::int64_t misses = 0;
};

// a = max(in, by_ii, by_credit), the split of a - in into the interval's
// part and the credit's part beyond it (TIMING.md section 6).
Cycle accept(Cycle in, Cycle by_ii, Cycle by_credit, RefStage& s) {
  Cycle a = in;
  if (by_ii > a) {
    s.ii_stall += by_ii - a;
    a = by_ii;
  }
  if (by_credit > a) {
    s.credit_stall += by_credit - a;
    a = by_credit;
  }
  ++s.items;
  return a;
}

// The most items in a FIFO on one cycle (TIMING.md section 3): item k counts
// on the cycles done[k] <= c <= pop[k], its pop cycle included. Arrivals and
// pops are in order, so the count peaks on an arrival cycle.
int peak_occupancy(const std::vector<Cycle>& done, const std::vector<Cycle>& pop) {
  int peak = 0;
  std::size_t gone = 0;  // items popped before the current arrival's cycle
  for (std::size_t n = 0; n < done.size(); ++n) {
    while (gone < n && pop[gone] < done[n]) ++gone;
    peak = std::max(peak, static_cast<int>(n - gone) + 1);
  }
  return peak;
}

struct RefCache {
  struct Way {
    bool valid = false;
    std::uint64_t line = 0;
    std::uint64_t last_use = 0;
  };
  std::uint64_t sets = 1;
  int ways = 1;
  std::vector<Way> tags;
  std::uint64_t uses = 0;

  // LRU, allocate on miss; true on a hit.
  bool access(std::uint64_t line) {
    Way* set = &tags[(line % sets) * static_cast<std::uint64_t>(ways)];
    ++uses;
    for (int w = 0; w < ways; ++w) {
      if (set[w].valid && set[w].line == line) {
        set[w].last_use = uses;
        return true;
      }
    }
    Way* victim = &set[0];
    for (int w = 0; w < ways; ++w) {
      if (!set[w].valid) {
        victim = &set[w];
        break;
      }
      if (set[w].last_use < victim->last_use) victim = &set[w];
    }
    *victim = {true, line, uses};
    return false;
  }
};

Cycle ceil_div(Cycle a, Cycle b) { return (a + b - 1) / b; }

Reference reference(const model::HostStream& h, const model::Params& p, bool credits) {
  const model::MicroArchParams& m = p.microarchitecture;
  const auto seed = static_cast<std::uint64_t>(m.seed);
  const Cycle texel_bytes = model::texel_bytes(p);
  Reference ref;
  ref.stamps.assign(h.fragments.size(), {});
  Cycle last_sink = -1;
  for (int pipe = 0; pipe < m.pipes; ++pipe) {
    std::vector<std::size_t> frame;  // this pipe's fragments, frame indices
    for (std::size_t k = static_cast<std::size_t>(pipe); k < h.fragments.size();
         k += static_cast<std::size_t>(m.pipes)) {
      frame.push_back(k);
    }
    const std::size_t n_frags = frame.size();
    std::vector<Cycle> o(n_frags), l2(n_frags), a1(n_frags), a2(n_frags), r(n_frags), a3(n_frags),
        sink(n_frags);
    std::vector<Cycle> l1_accept, l1_pop;  // per triangle in this pipe
    RefStage l1s, l2s, a1s, a2s, a3s, sinks;
    RefCache cache;
    if (m.cache_bytes > 0) {
      cache.ways = m.cache_ways;
      cache.sets = static_cast<std::uint64_t>(m.cache_bytes / (m.cache_line_bytes * m.cache_ways));
      cache.tags.assign(cache.sets * static_cast<std::uint64_t>(cache.ways), {});
    }
    Cycle memory_free = 0;
    int last_triangle = -1;
    // Loosely timed, A2 and A3 keep their credits (their pops follow from
    // the arrivals: StageTimer::bound_pops_by); L1, L2 and A1 drop theirs.
    const auto credit = [&](const std::vector<Cycle>& pops, std::size_t n, int depth,
                            bool kept_loose = false) {
      return (credits || kept_loose) && n >= static_cast<std::size_t>(depth)
                 ? pops[n - static_cast<std::size_t>(depth)] + 1
                 : kNone;
    };
    for (std::size_t n = 0; n < n_frags; ++n) {
      const model::HostFragment& f = h.fragments[frame[n]];
      StageStamps& s = ref.stamps[frame[n]];
      // Section 2: o[0] = b(0), o[n] = o[n-1] + interval + b(n).
      const Cycle bubble =
          pattern_event(seed, source_stream(pipe), n, m.source_bubble_probability) ? 1 : 0;
      o[n] = n == 0 ? bubble : o[n - 1] + m.source_interval + bubble;
      s.offer = o[n];
      // L1, per triangle; the previous triangle's set-up is popped when L2
      // accepts its last fragment.
      if (f.triangle != last_triangle) {
        if (!l1_accept.empty()) l1_pop.push_back(l2[n - 1]);
        const std::size_t t = l1_accept.size();
        const Cycle by_ii = t == 0 ? kNone : l1_accept[t - 1] + m.l1.ii;
        l1_accept.push_back(accept(o[n], by_ii, credit(l1_pop, t, m.l1.fifo_depth), l1s));
        s.l1 = l1_accept.back();
        last_triangle = f.triangle;
      }
      // L2: not before the set-up has left L1.
      const Cycle in_l2 = std::max(o[n], l1_accept.back() + m.l1.latency);
      l2s.setup_stall += in_l2 - o[n];
      l2[n] =
          accept(in_l2, n == 0 ? kNone : l2[n - 1] + m.l2.ii, credit(a1, n, m.l2.fifo_depth), l2s);
      s.l2 = l2[n];
      // A1, popped by A2.
      a1[n] = accept(l2[n] + m.l2.latency, n == 0 ? kNone : a1[n - 1] + m.a1.ii,
                     credit(a2, n, m.a1.fifo_depth), a1s);
      s.a1 = a1[n];
      // A2: one request per cycle, its FIFO popped by A3.
      a2[n] = accept(a1[n] + m.a1.latency, n == 0 ? kNone : a2[n - 1] + 1,
                     credit(a3, n, m.a2_fifo_depth, true), a2s);
      s.a2 = a2[n];
      const std::uint64_t address = (static_cast<std::uint64_t>(f.word.texel_j) *
                                         static_cast<std::uint64_t>(h.texture->width) +
                                     static_cast<std::uint64_t>(f.word.texel_i)) *
                                    static_cast<std::uint64_t>(texel_bytes);
      Cycle data = 0;
      const auto memory = [&](Cycle bytes) {
        const Cycle start = std::max(a2[n], memory_free);
        memory_free = start + ceil_div(bytes, m.memory_bytes_per_cycle);
        ref.memory_bytes += bytes;
        ++ref.memory_requests;
        return start + m.memory_latency;
      };
      if (m.cache_bytes == 0) {
        data = memory(texel_bytes);
      } else if (cache.access(address / static_cast<std::uint64_t>(m.cache_line_bytes))) {
        ++ref.hits;
        data = a2[n] + m.cache_hit_latency;
      } else {
        ++ref.misses;
        data = memory(m.cache_line_bytes) + m.cache_hit_latency;
      }
      r[n] = n == 0 ? data : std::max(data, r[n - 1] + 1);
      a2s.memory_stall +=
          r[n] - (a2[n] + (m.cache_bytes > 0 ? m.cache_hit_latency : m.memory_latency));
      s.a2_response = r[n];
      // A3, popped by the sink.
      a3[n] = accept(r[n], n == 0 ? kNone : a3[n - 1] + m.a3.ii,
                     credit(sink, n, m.a3.fifo_depth, true), a3s);
      s.a3 = a3[n];
      // Sink: the first ready cycle.
      Cycle c = std::max(a3[n] + m.a3.latency, n == 0 ? kNone : sink[n - 1] + 1);
      while (!pattern_event(seed, sink_stream(pipe), static_cast<std::uint64_t>(c),
                            m.sink_ready_probability)) {
        ++c;
      }
      sink[n] = c;
      ++sinks.items;
      sinks.backpressure_stall += sink[n] - (a3[n] + m.a3.latency);
      s.sink = sink[n];
    }
    if (n_frags > 0) last_sink = std::max(last_sink, sink.back());
    // FIFO occupancy: arrivals at a + L (A2: r), pops by the next stage.
    const auto plus = [](const std::vector<Cycle>& v, Cycle d) {
      std::vector<Cycle> out;
      for (Cycle c : v) out.push_back(c + d);
      return out;
    };
    l1s.peak = peak_occupancy(plus(l1_accept, m.l1.latency), l1_pop);
    l2s.peak = peak_occupancy(plus(l2, m.l2.latency), a1);
    a1s.peak = peak_occupancy(plus(a1, m.a1.latency), a2);
    a2s.peak = peak_occupancy(r, a3);
    a3s.peak = peak_occupancy(plus(a3, m.a3.latency), sink);
    const std::pair<RefStage*, RefStage*> sum[] = {{&ref.l1, &l1s}, {&ref.l2, &l2s},
                                                   {&ref.a1, &a1s}, {&ref.a2, &a2s},
                                                   {&ref.a3, &a3s}, {&ref.sink, &sinks}};
    for (const auto& [to, from] : sum) {
      to->items += from->items;
      to->ii_stall += from->ii_stall;
      to->credit_stall += from->credit_stall;
      to->setup_stall += from->setup_stall;
      to->memory_stall += from->memory_stall;
      to->backpressure_stall += from->backpressure_stall;
      to->peak = std::max(to->peak, from->peak);
    }
  }
  ref.cycles = last_sink + 1;
  ref.triangles = ref.l1.items;
  // Utilization = items x II / cycles, averaged over pipes.
  const double pipes_cycles = static_cast<double>(m.pipes) * static_cast<double>(ref.cycles);
  ref.l1.utilization = static_cast<double>(ref.l1.items) * m.l1.ii / pipes_cycles;
  ref.l2.utilization = static_cast<double>(ref.l2.items) * m.l2.ii / pipes_cycles;
  ref.a1.utilization = static_cast<double>(ref.a1.items) * m.a1.ii / pipes_cycles;
  ref.a2.utilization = static_cast<double>(ref.a2.items) / pipes_cycles;
  ref.a3.utilization = static_cast<double>(ref.a3.items) * m.a3.ii / pipes_cycles;
  ref.sink.utilization = static_cast<double>(ref.sink.items) / pipes_cycles;
  return ref;
}

void expect_stamps_eq(const StageStamps& got, const StageStamps& want, std::size_t k) {
  EXPECT_EQ(got.offer, want.offer) << "fragment " << k;
  EXPECT_EQ(got.l1, want.l1) << "fragment " << k;
  EXPECT_EQ(got.l2, want.l2) << "fragment " << k;
  EXPECT_EQ(got.a1, want.a1) << "fragment " << k;
  EXPECT_EQ(got.a2, want.a2) << "fragment " << k;
  EXPECT_EQ(got.a2_response, want.a2_response) << "fragment " << k;
  EXPECT_EQ(got.a3, want.a3) << "fragment " << k;
  EXPECT_EQ(got.sink, want.sink) << "fragment " << k;
}

// Every stamp of every fragment, the cycle count and the memory traffic.
void expect_matches_reference(const SimulationResult& r, const Reference& ref) {
  EXPECT_EQ(r.cycles, ref.cycles);
  EXPECT_EQ(r.triangles, ref.triangles);
  EXPECT_EQ(r.memory_bytes, ref.memory_bytes);
  EXPECT_EQ(r.memory_requests, ref.memory_requests);
  EXPECT_EQ(r.cache_hits, ref.hits);
  EXPECT_EQ(r.cache_misses, ref.misses);
  ASSERT_EQ(r.records.stamps.size(), ref.stamps.size());
  int failures = 0;
  for (std::size_t k = 0; k < ref.stamps.size() && failures < 5; ++k) {
    const StageStamps& a = r.records.stamps[k];
    const StageStamps& b = ref.stamps[k];
    if (a.offer != b.offer || a.l1 != b.l1 || a.l2 != b.l2 || a.a1 != b.a1 || a.a2 != b.a2 ||
        a.a2_response != b.a2_response || a.a3 != b.a3 || a.sink != b.sink) {
      expect_stamps_eq(a, b, k);
      ++failures;
    }
  }
}

// The stall split, utilization and peak occupancy of TIMING.md section 6,
// except the sink's backpressure stall (SinkBackpressureStallIsSinkMinusA3Done).
void expect_statistics_match(const SimulationResult& r, const Reference& ref) {
  const std::pair<const char*, const RefStage*> stages[] = {{"l1", &ref.l1}, {"l2", &ref.l2},
                                                            {"a1", &ref.a1}, {"a2", &ref.a2},
                                                            {"a3", &ref.a3}, {"sink", &ref.sink}};
  for (const auto& [name, want] : stages) {
    SCOPED_TRACE(name);
    const StageReport& got = stage(r, name);
    EXPECT_EQ(got.items, want->items);
    EXPECT_EQ(got.ii_stall, want->ii_stall);
    EXPECT_EQ(got.credit_stall, want->credit_stall);
    EXPECT_EQ(got.setup_stall, want->setup_stall);
    EXPECT_EQ(got.memory_stall, want->memory_stall);
    EXPECT_NEAR(got.utilization, want->utilization, 1e-12);
    // Loosely timed too: the occupancy of the loose stamps.
    if (std::string(name) != "sink") {
      EXPECT_EQ(got.peak_occupancy, want->peak);
    }
  }
}

model::Params defaults() { return {}; }

// ---------------------------------------------------------------------------
// Closed forms.

TEST(Timing, LoneFragmentLatency) {
  const model::Params p = defaults();
  const SyntheticStream h = one_triangle(p, 1);
  const SimulationResult r = run(h, p);
  ASSERT_EQ(r.records.stamps.size(), 1u);
  // The stamps of the file comment: 0, 0, 4, 7, 34, 54, 54, 59.
  const StageStamps& s = r.records.stamps[0];
  EXPECT_EQ(s.offer, 0);
  EXPECT_EQ(s.l1, 0);
  EXPECT_EQ(s.l2, 4);
  EXPECT_EQ(s.a1, 7);
  EXPECT_EQ(s.a2, 34);
  EXPECT_EQ(s.a2_response, 54);
  EXPECT_EQ(s.a3, 54);
  EXPECT_EQ(s.sink, 59);
  EXPECT_EQ(s.sink - s.offer, kLatency);
  // cycles = 1 + the last sink accept.
  EXPECT_EQ(r.cycles, 60);
  EXPECT_EQ(r.fragments, 1);
  EXPECT_EQ(r.triangles, 1);
  EXPECT_EQ(r.memory_requests, 1);
  EXPECT_EQ(r.memory_bytes, 4);  // one 20-bit texel at a 4-byte stride
  // The texel arrives exactly M after the request: no memory stall; no
  // set-up stall beyond L1's 4 cycles (L2 in = 4, offer 0: 4).
  EXPECT_EQ(stage(r, "a2").memory_stall, 0);
  EXPECT_EQ(stage(r, "l2").setup_stall, 4);
  expect_codes(h, p, r);
}

TEST(Timing, LatencyFollowsEveryStageParameter) {
  // L_L1 + L_L2 + L_A1 + M + L_A3 for other values: 2 + 5 + 9 + 7 + 3 = 26.
  model::Params p = defaults();
  p.microarchitecture.l1.latency = 2;
  p.microarchitecture.l2 = {5, 1, 6};
  p.microarchitecture.a1 = {9, 1, 10};
  p.microarchitecture.memory_latency = 7;
  p.microarchitecture.a3 = {3, 1, 4};
  const SimulationResult r = run(one_triangle(p, 1), p);
  EXPECT_EQ(r.records.stamps[0].sink - r.records.stamps[0].offer, 26);
  EXPECT_EQ(r.cycles, 27);
}

TEST(Timing, BackToBackFragmentsOfOneTriangle) {
  // o[k] = k. L2 waits for the set-up until 4, then takes one per cycle:
  // l2[k] = max(k, 4, l2[k-1] + 1) = 4 + k. Every FIFO has D >= L + 1 (L2 4
  // for 3, A1 28 for 27, A3 6 for 5, A2 24 for a 20-cycle round trip), so
  // nothing stalls downstream: a1 = 7 + k, a2 = 34 + k, r = a3 = 54 + k,
  // sink = 59 + k. The last sink accept is latency + N - 1, cycles latency + N.
  const model::Params p = defaults();
  constexpr int kN = 500;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.offer, k);
    ASSERT_EQ(s.l1, k == 0 ? 0 : -1);
    ASSERT_EQ(s.l2, 4 + k);
    ASSERT_EQ(s.a1, 7 + k);
    ASSERT_EQ(s.a2, 34 + k);
    ASSERT_EQ(s.a2_response, 54 + k);
    ASSERT_EQ(s.a3, 54 + k);
    ASSERT_EQ(s.sink, 59 + k);
  }
  EXPECT_EQ(r.records.stamps.back().sink, kLatency + kN - 1);
  EXPECT_EQ(r.cycles, kLatency + kN);
  EXPECT_DOUBLE_EQ(r.fragments_per_cycle, static_cast<double>(kN) / (kLatency + kN));
  // At 400 MHz: fragments / cycles x 4e8.
  EXPECT_DOUBLE_EQ(r.pixels_per_second, r.fragments_per_cycle * 400e6);
  for (const StageReport& st : r.stages) EXPECT_EQ(st.credit_stall, 0) << st.name;
  EXPECT_EQ(stage(r, "sink").backpressure_stall, 0);
  // l2 in = max(k, 4): fragments 0..3 wait 4, 3, 2, 1 for the set-up.
  EXPECT_EQ(stage(r, "l2").setup_stall, 10);
  // Utilization of A1 = 500 x 1 / 559.
  EXPECT_DOUBLE_EQ(stage(r, "a1").utilization, 500.0 / 559.0);
  // Each item is popped the cycle it is done, so it is in the FIFO on that
  // cycle alone: peak occupancy 1.
  EXPECT_EQ(stage(r, "a1").peak_occupancy, 1);
  EXPECT_EQ(r.memory_bytes, 4 * kN);
  expect_codes(h, p, r);
}

TEST(Timing, ShallowA1FifoCapsThroughput) {
  // a1_fifo_depth D = 5 < L + 1 = 28. A2 pops each A1 item when it is done,
  // p[A1][k] = a1[k] + 27, so a1[k] >= a1[k-5] + 28: five accepts on
  // consecutive cycles, then a wait. Upstream keeps up (the fifth of each
  // group, k = 5q + 4, waits in L2 for the credit of k - 4 = 5q, l2 =
  // a1[5q] + 1, and reaches A1 at l2 + 3 = a1[5q] + 4, just in time), so for
  // k = 5q + j: a1 = 7 + 28q + j, five per 28 cycles = D / (L + 1).
  // Downstream nothing stalls: a2 = a1 + 27, r = a3 = a2 + 20, sink = a3 + 5.
  // N = 100: the last, k = 99 = 5 x 19 + 4, leaves at 59 + 532 + 4 = 595.
  model::Params p = defaults();
  p.microarchitecture.a1.fifo_depth = 5;
  constexpr int kN = 100;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
    const Cycle a1 = 7 + 28 * (k / 5) + k % 5;
    ASSERT_EQ(s.a1, a1) << k;
    ASSERT_EQ(s.a2, a1 + 27) << k;
    ASSERT_EQ(s.a2_response, a1 + 47) << k;
    ASSERT_EQ(s.a3, a1 + 47) << k;
    ASSERT_EQ(s.sink, a1 + 52) << k;
  }
  EXPECT_EQ(r.cycles, 596);
  EXPECT_GT(stage(r, "a1").credit_stall, 0);
  // The five credits are taken by items still in A1's pipeline; the output
  // FIFO itself never holds more than one (A2 pops each on arrival).
  EXPECT_EQ(stage(r, "a1").peak_occupancy, 1);
  expect_matches_reference(r, reference(h, p, true));
  expect_codes(h, p, r);
}

TEST(Timing, A3FifoOfOneSerializesOnTheSink) {
  // a3_fifo_depth 1 < L + 1 = 6: a3[k] >= sink[k-1] + 1, and with the sink
  // always ready sink[k] = a3[k] + 5, so one fragment per 6 cycles:
  // a3[k] = 54 + 6k (its texel, at r <= 54 + 6k, is never late), sink =
  // 59 + 6k. N = 50: the last leaves at 59 + 294 = 353, cycles 354.
  model::Params p = defaults();
  p.microarchitecture.a3.fifo_depth = 1;
  constexpr int kN = 50;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    ASSERT_EQ(r.records.stamps[static_cast<std::size_t>(k)].a3, 54 + 6 * k) << k;
    ASSERT_EQ(r.records.stamps[static_cast<std::size_t>(k)].sink, 59 + 6 * k) << k;
  }
  EXPECT_EQ(r.cycles, 354);
  expect_matches_reference(r, reference(h, p, true));
}

TEST(Timing, A3FifoOfOneWithSlowSink) {
  // a3_fifo_depth 1 and a sink ready with probability 0.5 (seed 3): as
  // above a3[k] = sink[k-1] + 1 (the texels are early), and the sink takes
  // the first ready cycle from a3[k] + 5 on:
  //   sink[0] = first ready c >= 59, sink[k] = first ready c >= sink[k-1] + 6.
  model::Params p = defaults();
  p.microarchitecture.a3.fifo_depth = 1;
  p.microarchitecture.sink_ready_probability = 0.5;
  p.microarchitecture.seed = 3;
  constexpr int kN = 80;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  const auto first_ready = [](Cycle c) {
    while (!pattern_event(3, sink_stream(0), static_cast<std::uint64_t>(c), 0.5)) ++c;
    return c;
  };
  Cycle sink = first_ready(59);
  for (std::size_t k = 0; k < kN; ++k) {
    if (k > 0) sink = first_ready(sink + 6);
    ASSERT_EQ(r.records.stamps[k].sink, sink) << k;
    if (k > 0) {
      ASSERT_EQ(r.records.stamps[k].a3, r.records.stamps[k - 1].sink + 1) << k;
    }
  }
  EXPECT_EQ(r.cycles, sink + 1);
  expect_matches_reference(r, reference(h, p, true));
}

TEST(Timing, SinkBackpressureWithDeepFifos) {
  // Sink ready with probability 0.5, seed 7, every FIFO deeper than the
  // frame (4096): nothing backs up, a3[k] = 54 + k as in
  // BackToBackFragmentsOfOneTriangle, and the sink takes
  //   sink[k] = first ready c >= max(59 + k, sink[k-1] + 1).
  model::Params p = defaults();
  auto& m = p.microarchitecture;
  m.sink_ready_probability = 0.5;
  m.seed = 7;
  m.l1.fifo_depth = m.l2.fifo_depth = m.a1.fifo_depth = m.a3.fifo_depth = m.a2_fifo_depth = 4096;
  constexpr int kN = 1000;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  Cycle sink = -1;
  for (std::size_t k = 0; k < kN; ++k) {
    Cycle c = std::max(59 + static_cast<Cycle>(k), sink + 1);
    while (!pattern_event(7, sink_stream(0), static_cast<std::uint64_t>(c), 0.5)) ++c;
    sink = c;
    ASSERT_EQ(r.records.stamps[k].a3, 54 + static_cast<Cycle>(k)) << k;
    ASSERT_EQ(r.records.stamps[k].sink, sink) << k;
  }
  EXPECT_EQ(r.cycles, sink + 1);
  // About one fragment per two cycles.
  EXPECT_NEAR(r.fragments_per_cycle, 0.5, 0.05);
}

TEST(Timing, SinkBackpressureWithDefaultFifos) {
  // The same sink with the default FIFOs: the A3 FIFO (6) fills and the
  // stall backs up to A2, A1 and L2; the reference evaluates the credit
  // terms. The exact mode can only be slower than with deep FIFOs.
  model::Params p = defaults();
  p.microarchitecture.sink_ready_probability = 0.5;
  p.microarchitecture.seed = 7;
  constexpr int kN = 1000;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  const Reference ref = reference(h, p, true);
  expect_matches_reference(r, ref);
  expect_statistics_match(r, ref);
  EXPECT_GT(stage(r, "a3").credit_stall, 0);
  EXPECT_EQ(stage(r, "a3").peak_occupancy, 6);
  // The loosely-timed mode drops the credits: the deep-FIFO stamps.
  const SimulationResult loose = run(h, p, TimingMode::kLoose);
  expect_matches_reference(loose, reference(h, p, false));
  EXPECT_LE(loose.cycles, r.cycles);
}

// A2 accept of fragment k with a2_fifo_depth D and memory latency M = 20,
// fragments back to back (a1 done at 34 + k). A3 pops each fragment when its
// texel arrives, p[A2][k] = a2[k] + 20, so a2[k] >= a2[k-D] + 21: for D <= 21,
// D requests on consecutive cycles per M + 1 = 21 cycles,
//   a2[k] = 34 + 21 floor(k / D) + k mod D;
// for D >= M + 1 the interval (one per cycle) already implies the credit,
// a2[k] = 34 + k. (A1, D = L + 1 = 28, keeps up: a2 rises by at least one
// per fragment, so A1's credit a2[k-28] + 1 plus its 27 cycles is <= a2[k].)
Cycle a2_accept(Cycle k, Cycle depth) {
  return depth >= 21 ? 34 + k : 34 + 21 * (k / depth) + k % depth;
}

TEST(Timing, A2FifoDepthHidesMemoryLatency) {
  constexpr int kN = 420;
  double previous = 0.0;
  for (int depth = 1; depth <= 22; ++depth) {
    SCOPED_TRACE("a2_fifo_depth " + std::to_string(depth));
    model::Params p = defaults();
    p.microarchitecture.a2_fifo_depth = depth;
    const SyntheticStream h = one_triangle(p, kN);
    const SimulationResult r = run(h, p);
    for (Cycle k = 0; k < kN; ++k) {
      const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
      ASSERT_EQ(s.a2, a2_accept(k, depth)) << k;
      ASSERT_EQ(s.a2_response, a2_accept(k, depth) + 20) << k;
      ASSERT_EQ(s.sink, a2_accept(k, depth) + 25) << k;
    }
    EXPECT_EQ(r.cycles, a2_accept(kN - 1, depth) + 26);
    if (depth == 1) {
      // One fragment per M + 1 = 21 cycles: 34 + 21 x 419 + 26 = 8859.
      EXPECT_EQ(r.cycles, 8859);
    }
    if (depth >= 21) {
      // One per cycle after the fill: latency + N.
      EXPECT_EQ(r.cycles, kLatency + kN);
    } else {
      EXPECT_GT(r.fragments_per_cycle, previous);
    }
    EXPECT_GE(r.fragments_per_cycle, previous);
    previous = r.fragments_per_cycle;
  }
}

TEST(Timing, MemoryBandwidthSetsTheFetchInterval) {
  // A 4-byte texel (20 bits at a power-of-two stride) through a port of W
  // bytes per cycle occupies it ceil(4/W) cycles: start[k] = 34 + ceil(4/W) k
  // once the port is the bottleneck (the A2 FIFO of 24 and A1 absorb the
  // difference), the texel arrives 20 later, and sink = 59 + ceil(4/W) k.
  // cycles = 60 + ceil(4/W)(N - 1).
  constexpr int kN = 300;
  for (int w : {1, 2, 3, 4}) {
    SCOPED_TRACE("memory_bytes_per_cycle " + std::to_string(w));
    const Cycle interval = (4 + w - 1) / w;
    model::Params p = defaults();
    p.microarchitecture.memory_bytes_per_cycle = w;
    const SyntheticStream h = one_triangle(p, kN);
    const SimulationResult r = run(h, p);
    for (Cycle k = 0; k < kN; ++k) {
      const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
      ASSERT_EQ(s.a2_response, 54 + interval * k) << k;
      ASSERT_EQ(s.sink, 59 + interval * k) << k;
    }
    EXPECT_EQ(r.cycles, 60 + interval * (kN - 1));
    EXPECT_EQ(r.memory_bytes, 4 * kN);
    EXPECT_EQ(r.memory_requests, kN);
    expect_matches_reference(r, reference(h, p, true));
  }
}

model::Params with_cache(int bytes, int line, int ways) {
  model::Params p = defaults();
  p.microarchitecture.cache_bytes = bytes;
  p.microarchitecture.cache_line_bytes = line;
  p.microarchitecture.cache_ways = ways;
  return p;
}

TEST(Timing, CacheOneLineOneMissThenHits) {
  // 256-byte cache, 32-byte lines, 2 ways (4 sets), hit latency 2. Every
  // fragment reads one of texels 0..7 of row 0, addresses 0..28 (+3 bytes):
  // all in line 0. Requests issue at a2 = 34 + k.
  //   k = 0 misses: the line (32 bytes, 8 port cycles) from 34, data at
  //     34 + 20 + 2 = 56 = r[0];
  //   k >= 1 hit: data at a2 + 2 = 36 + k, but responses stay in order,
  //     r[k] = max(36 + k, r[k-1] + 1) = 56 + k.
  // A3 accepts at r (A2's credit a3[k-24] + 1 = 33 + k never binds), the
  // sink at 61 + k; cycles 61 + N. Memory stall per fragment r - (a2 + 2) =
  // 20.
  const model::Params p = with_cache(256, 32, 2);
  constexpr int kN = 200;
  std::vector<FragmentSpec> f;
  for (int k = 0; k < kN; ++k) f.push_back({0, k % 8, 0});
  const SyntheticStream h = synthetic_stream(p, 16, 4, f);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.a2, 34 + k) << k;
    ASSERT_EQ(s.a2_response, 56 + k) << k;
    ASSERT_EQ(s.sink, 61 + k) << k;
  }
  EXPECT_EQ(r.cycles, 61 + kN);
  EXPECT_EQ(r.cache_misses, 1);
  EXPECT_EQ(r.cache_hits, kN - 1);
  EXPECT_DOUBLE_EQ(static_cast<double>(r.cache_hits) / (r.cache_hits + r.cache_misses),
                   199.0 / 200.0);
  EXPECT_EQ(r.memory_bytes, 32);
  EXPECT_EQ(r.memory_requests, 1);
  EXPECT_EQ(stage(r, "a2").memory_stall, 20 * kN);
  expect_matches_reference(r, reference(h, p, true));
  expect_codes(h, p, r);
}

TEST(Timing, CacheLruEvictionInATwoWaySet) {
  // One set of two ways (64 bytes, 32-byte lines). Texture 32 x 2, 4-byte
  // texels: texel 0 is in line A = 0, texel 11 (address 44) in line B = 1,
  // texel 22 (88) in line C = 2. Lines A B A C A B C B:
  //   k a2  lookup             memory start/free  data  r   sink = r + 5
  //   0 34  A miss {A}         34 / 42            56    56  61
  //   1 35  B miss {A,B}       42 / 50            64    64  69
  //   2 36  A hit (B now LRU)                     38    65  70
  //   3 37  C miss, evicts B   50 / 58            72    72  77
  //   4 38  A hit (C LRU)                         40    73  78
  //   5 39  B miss, evicts C   58 / 66            80    80  85
  //   6 40  C miss, evicts A   66 / 74            88    88  93
  //   7 41  B hit                                 43    89  94
  // (a miss: data = start + 20 + 2; a hit: a2 + 2; r[k] = max(data,
  // r[k-1] + 1).) Five misses, three hits, 5 x 32 bytes; cycles 95. First-in
  // first-out replacement would evict A at k = 3 and miss at k = 4.
  const model::Params p = with_cache(64, 32, 2);
  const int a = 0, b = 11, c = 22;
  const std::vector<FragmentSpec> f = {{0, a, 0}, {0, b, 0}, {0, a, 0}, {0, c, 0},
                                       {0, a, 0}, {0, b, 0}, {0, c, 0}, {0, b, 0}};
  const SyntheticStream h = synthetic_stream(p, 32, 2, f);
  const SimulationResult r = run(h, p);
  const std::vector<Cycle> response = {56, 64, 65, 72, 73, 80, 88, 89};
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(r.records.stamps[k].a2, 34 + static_cast<Cycle>(k)) << k;
    EXPECT_EQ(r.records.stamps[k].a2_response, response[k]) << k;
    EXPECT_EQ(r.records.stamps[k].sink, response[k] + 5) << k;
  }
  EXPECT_EQ(r.cache_misses, 5);
  EXPECT_EQ(r.cache_hits, 3);
  EXPECT_EQ(r.memory_bytes, 160);
  EXPECT_EQ(r.cycles, 95);
  expect_codes(h, p, r);
}

TEST(Timing, CacheSetIsLineModuloSets) {
  // Direct mapped, 4 sets of one 32-byte line (128 bytes): set = line mod 4.
  // Texel 32 (address 128) is in line 4, set 0, like texel 0 (line 0);
  // texel 11 (address 44) is in line 1, set 1. Lines 0 4 0: every access
  // misses (4 evicts 0); lines 0 1 0: the third hits.
  {
    const model::Params p = with_cache(128, 32, 1);
    const SyntheticStream h = synthetic_stream(p, 32, 2, {{0, 0, 0}, {0, 0, 1}, {0, 0, 0}});
    // Texel (0, 1) is index 32.
    const SimulationResult r = run(h, p);
    EXPECT_EQ(r.cache_misses, 3);
    EXPECT_EQ(r.cache_hits, 0);
    expect_codes(h, p, r);
  }
  {
    const model::Params p = with_cache(128, 32, 1);
    const SyntheticStream h = synthetic_stream(p, 32, 2, {{0, 0, 0}, {0, 11, 0}, {0, 0, 0}});
    const SimulationResult r = run(h, p);
    EXPECT_EQ(r.cache_misses, 2);
    EXPECT_EQ(r.cache_hits, 1);
    expect_codes(h, p, r);
  }
}

TEST(Timing, CacheServesTexelsAtEveryAddress) {
  // Texels sit at a power-of-two stride (TIMING.md section 4), so none
  // straddles two lines: texel 10 (bytes 40..43) lies inside line 1. With a
  // 3-byte stride it would span bytes 30..32, across lines 0 and 1.
  const model::Params p = with_cache(256, 32, 2);
  const SyntheticStream h = synthetic_stream(p, 16, 4, {{0, 10, 0}});
  SimulationResult r;
  ASSERT_NO_THROW(r = run(h, p));
  expect_codes(h, p, r);
}

TEST(Timing, OneFragmentTrianglesAtL1IiTwo) {
  // Every fragment its own triangle, offered at k. L1 (II 2) accepts
  // triangle k at max(k, l1[k-1] + 2) = 2k (its FIFO of 32 has credits: the
  // pop of triangle k - 32 is l2[k-32] = 2k - 60); the set-up leaves at
  // 2k + 4, so l2 = 2k + 4, a1 = 2k + 7, a2 = 2k + 34, r = a3 = 2k + 54,
  // sink = 2k + 59: one fragment per 2 cycles, cycles 2(N - 1) + 60.
  // L1 holds triangle k 2k - k = k cycles for its interval (sum N(N-1)/2),
  // and L2 waits 2k + 4 - k = k + 4 for the set-up (sum N(N-1)/2 + 4N).
  const model::Params p = defaults();
  constexpr int kN = 100;
  const SyntheticStream h = triangles_of(p, kN, 1);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.offer, k);
    ASSERT_EQ(s.l1, 2 * k);
    ASSERT_EQ(s.l2, 2 * k + 4);
    ASSERT_EQ(s.a1, 2 * k + 7);
    ASSERT_EQ(s.a2, 2 * k + 34);
    ASSERT_EQ(s.a3, 2 * k + 54);
    ASSERT_EQ(s.sink, 2 * k + 59);
  }
  EXPECT_EQ(r.cycles, 2 * (kN - 1) + 60);
  EXPECT_EQ(r.triangles, kN);
  EXPECT_EQ(stage(r, "l1").items, kN);
  EXPECT_EQ(stage(r, "l1").ii_stall, kN * (kN - 1) / 2);
  EXPECT_EQ(stage(r, "l1").credit_stall, 0);
  EXPECT_EQ(stage(r, "l2").setup_stall, kN * (kN - 1) / 2 + 4 * kN);
  EXPECT_EQ(stage(r, "l2").ii_stall, 0);
  // L1 utilization: 100 triangles x II 2 / 258 cycles.
  EXPECT_DOUBLE_EQ(stage(r, "l1").utilization, 200.0 / 258.0);
  expect_codes(h, p, r);
}

TEST(Timing, L1FifoOfOneWaitsForTheSetUpToLeave) {
  // One-fragment triangles with l1_fifo_depth 1: triangle k's set-up leaves
  // the FIFO when L2 accepts its fragment, l2[k] = l1[k] + 4, so
  // l1[k] >= l2[k-1] + 1 = l1[k-1] + 5: one triangle per L + 1 = 5 cycles,
  // l1 = 5k, sink = 5k + 59.
  model::Params p = defaults();
  p.microarchitecture.l1.fifo_depth = 1;
  constexpr int kN = 60;
  const SyntheticStream h = triangles_of(p, kN, 1);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    ASSERT_EQ(r.records.stamps[static_cast<std::size_t>(k)].l1, 5 * k);
    ASSERT_EQ(r.records.stamps[static_cast<std::size_t>(k)].sink, 5 * k + 59);
  }
  EXPECT_EQ(r.cycles, 5 * (kN - 1) + 60);
  expect_matches_reference(r, reference(h, p, true));
}

TEST(Timing, SourceIntervalTwo) {
  // o[k] = 2k. L2: l2[k] = max(2k, 4, l2[k-1] + 1) = max(4 + k, 2k): the
  // set-up delays fragments 0..3, then the source sets the pace. Downstream
  // is never the bottleneck: sink = l2 + 3 + 27 + 20 + 5 = l2 + 55. N = 200:
  // the last leaves at 398 + 55 = 453, cycles 454 = 2N + 54.
  model::Params p = defaults();
  p.microarchitecture.source_interval = 2;
  constexpr int kN = 200;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  for (Cycle k = 0; k < kN; ++k) {
    const StageStamps& s = r.records.stamps[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.offer, 2 * k);
    ASSERT_EQ(s.l2, std::max(4 + k, 2 * k));
    ASSERT_EQ(s.sink, std::max(4 + k, 2 * k) + 55);
  }
  EXPECT_EQ(r.cycles, 2 * kN + 54);
  // 200 / 454: one per two cycles once the pipeline is full.
  EXPECT_DOUBLE_EQ(r.fragments_per_cycle, 200.0 / 454.0);
}

TEST(Timing, SourceBubblesFollowOfferCycles) {
  // Bubbles with probability 0.3, seed 5. Each pipe draws its own on stream
  // 2 x pipe: o[0] = b(0), o[n] = o[n-1] + 1 + b(n). A pipe's fragments form
  // one triangle run (set-up at o[0] + 4), so l2[n] = max(o[n], o[0] + 4,
  // l2[n-1] + 1) and, nothing downstream stalling, sink = l2 + 55.
  for (int pipes : {1, 2}) {
    SCOPED_TRACE("pipes " + std::to_string(pipes));
    model::Params p = defaults();
    p.microarchitecture.source_bubble_probability = 0.3;
    p.microarchitecture.seed = 5;
    p.microarchitecture.pipes = pipes;
    constexpr int kN = 600;
    const SyntheticStream h = one_triangle(p, kN);
    const SimulationResult r = run(h, p);
    Cycle last_sink = -1;
    for (int pipe = 0; pipe < pipes; ++pipe) {
      const std::size_t per_pipe = kN / static_cast<std::size_t>(pipes);
      const std::vector<Cycle> offers = offer_cycles(p.microarchitecture, pipe, per_pipe);
      Cycle o = 0, l2 = 0;
      for (std::size_t n = 0; n < per_pipe; ++n) {
        const Cycle b = pattern_event(5, source_stream(pipe), n, 0.3) ? 1 : 0;
        o = n == 0 ? b : o + 1 + b;
        ASSERT_EQ(offers[n], o) << n;
        const StageStamps& s =
            r.records.stamps[n * static_cast<std::size_t>(pipes) + static_cast<std::size_t>(pipe)];
        ASSERT_EQ(s.offer, o) << n;
        l2 = n == 0 ? o + 4 : std::max(o, l2 + 1);
        ASSERT_EQ(s.l2, l2) << n;
        ASSERT_EQ(s.sink, l2 + 55) << n;
      }
      last_sink = std::max(last_sink, l2 + 55);
    }
    EXPECT_EQ(r.cycles, last_sink + 1);
    // A mean offer interval of 1.3 cycles: about N / pipes x 1.3 + 59 cycles.
    EXPECT_NEAR(static_cast<double>(r.cycles), kN / pipes * 1.3 + 59, 0.05 * kN / pipes);
  }
}

TEST(Timing, ThroughputScalesWithPipes) {
  // N = 40000 fragments in triangles of 200. Fragment k goes to pipe k mod P
  // as pipe-local fragment n = k / P; each pipe sees runs of 200 / P
  // fragments per triangle, and its L1 (II 2) has the next set-up ready long
  // before L2 needs it (l1 of a run starting at n is n, its set-up leaves at
  // n + 4 = the L2 slot of fragment n anyway). So every pipe runs as
  // BackToBackFragmentsOfOneTriangle: offer n, sink 59 + n, and cycles =
  // 59 + N / P: 40059, 20059, 10059 for 1, 2, 4 pipes, i.e. 0.9985, 1.9941
  // and 3.9765 fragments per cycle, within 1% of P.
  constexpr int kN = 40000;
  const model::Params base = defaults();
  const SyntheticStream h = triangles_of(base, kN, 200);
  for (int pipes : {1, 2, 4}) {
    SCOPED_TRACE("pipes " + std::to_string(pipes));
    model::Params p = base;
    p.microarchitecture.pipes = pipes;
    const SimulationResult r = run(h, p);
    EXPECT_EQ(r.cycles, 59 + kN / pipes);
    EXPECT_NEAR(r.fragments_per_cycle, pipes, 0.01 * pipes);
    // Triangle set-ups: each of the 200 triangles enters every pipe.
    EXPECT_EQ(r.triangles, 200 * pipes);
    for (std::size_t k = 0; k < kN; ++k) {
      const Cycle n = static_cast<Cycle>(k) / pipes;
      const StageStamps& s = r.records.stamps[k];
      ASSERT_EQ(s.offer, n) << k;
      ASSERT_EQ(s.sink, 59 + n) << k;
      // The first fragment of a triangle in its pipe carries the L1 stamp.
      ASSERT_EQ(s.l1 >= 0, static_cast<int>(k % 200) < pipes) << k;
    }
  }
}

TEST(Timing, PipeAssignmentIsFragmentIndexModuloPipes) {
  // Three pipes with source bubbles: fragment k must carry the offer cycle
  // of pipe k mod 3's own pattern at pipe-local index k / 3.
  model::Params p = defaults();
  p.microarchitecture.pipes = 3;
  p.microarchitecture.source_bubble_probability = 0.4;
  constexpr int kN = 300;
  const SyntheticStream h = one_triangle(p, kN);
  const SimulationResult r = run(h, p);
  for (int pipe = 0; pipe < 3; ++pipe) {
    const std::vector<Cycle> offers = offer_cycles(p.microarchitecture, pipe, kN / 3);
    for (std::size_t n = 0; n < kN / 3; ++n) {
      ASSERT_EQ(r.records.stamps[3 * n + static_cast<std::size_t>(pipe)].offer, offers[n]) << n;
    }
  }
  // The three pipes' patterns differ (else the test would prove nothing).
  EXPECT_NE(offer_cycles(p.microarchitecture, 0, 100), offer_cycles(p.microarchitecture, 1, 100));
  expect_matches_reference(r, reference(h, p, true));
  expect_codes(h, p, r);
}

// ---------------------------------------------------------------------------
// Random configurations against the reference evaluation.

struct RandomCase {
  model::Params p;
  SyntheticStream h;
};

RandomCase random_case(std::mt19937& rng, bool cache) {
  const auto uniform = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  RandomCase c;
  model::MicroArchParams& m = c.p.microarchitecture;
  const auto stage_timing = [&](int max_latency, int max_ii) {
    model::StageTiming t;
    t.latency = uniform(1, max_latency);
    t.ii = uniform(1, max_ii);
    t.fifo_depth = uniform(1, t.latency + 2);
    return t;
  };
  m.pipes = uniform(1, 3);
  m.source_interval = uniform(1, 2);
  m.source_bubble_probability = uniform(0, 1) == 1 ? 0.3 : 0.0;
  m.l1 = stage_timing(6, 4);
  m.l2 = stage_timing(5, 2);
  m.a1 = stage_timing(16, 2);
  m.a3 = stage_timing(6, 2);
  m.memory_latency = uniform(1, 25);
  m.a2_fifo_depth = uniform(1, m.memory_latency + 3);
  m.memory_bytes_per_cycle = uniform(1, 5);
  m.sink_ready_probability = uniform(0, 1) == 1 ? 0.6 : 1.0;
  m.seed = uniform(0, 1000);
  if (cache) {
    // 2-byte texels, so that no texel straddles two lines.
    c.p.host.texel_theta_bits = 8;
    c.p.host.texel_phi_bits = 8;
    m.cache_line_bytes = 4 << uniform(0, 3);
    m.cache_ways = 1 << uniform(0, 2);
    m.cache_bytes = m.cache_line_bytes * m.cache_ways * (1 << uniform(0, 3));
    m.cache_hit_latency = uniform(1, 3);
  }
  std::vector<FragmentSpec> f;
  for (int t = 0; f.size() < 400; ++t) {
    const int n = uniform(1, 20);
    for (int k = 0; k < n; ++k) f.push_back({t, uniform(0, 15), uniform(0, 7)});
  }
  c.h = synthetic_stream(c.p, 16, 8, f);
  return c;
}

TEST(Timing, RandomConfigurationsMatchTheRecurrences) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const bool cache = trial % 2 == 1;
    const RandomCase c = random_case(rng, cache);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_NO_THROW(model::validate(c.p));
    const SimulationResult exact = run(c.h, c.p);
    const Reference ref = reference(c.h, c.p, true);
    expect_matches_reference(exact, ref);
    expect_statistics_match(exact, ref);
    expect_codes(c.h, c.p, exact);
    // Loosely timed: the same recurrences without the credit terms.
    const SimulationResult loose = run(c.h, c.p, TimingMode::kLoose);
    const Reference loose_ref = reference(c.h, c.p, false);
    expect_matches_reference(loose, loose_ref);
    expect_statistics_match(loose, loose_ref);
    expect_codes(c.h, c.p, loose);
    EXPECT_LE(loose.cycles, exact.cycles);
    if (HasFailure()) break;
  }
}

TEST(Timing, SinkBackpressureStallIsSinkMinusA3Done) {
  // TIMING.md section 6: "at the sink the backpressure stall is a[sink][k] -
  // (a[A3][k] + L_A3)", summed over fragments. The model counts only the
  // cycles after max(a[A3][k] + L_A3, a[sink][k-1] + 1), which leaves out
  // the cycles a fragment waited behind an earlier one that the sink had
  // not yet taken.
  model::Params p = defaults();
  p.microarchitecture.sink_ready_probability = 0.5;
  p.microarchitecture.seed = 7;
  const SyntheticStream h = one_triangle(p, 1000);
  const SimulationResult r = run(h, p);
  Cycle expected = 0;
  for (const StageStamps& s : r.records.stamps) expected += s.sink - (s.a3 + 5);
  EXPECT_EQ(stage(r, "sink").backpressure_stall, expected);
  EXPECT_EQ(stage(r, "sink").backpressure_stall, reference(h, p, true).sink.backpressure_stall);
}

TEST(Timing, SinkBackpressureStallWithoutQueueingBehindTheSink) {
  // Where no fragment ever waits behind an earlier one at the sink (a3 FIFO
  // of 1: a3[k] = sink[k-1] + 1, so a3[k] + 5 > sink[k-1] + 1), both readings
  // of the backpressure stall agree: sum of sink - (a3 + 5).
  model::Params p = defaults();
  p.microarchitecture.a3.fifo_depth = 1;
  p.microarchitecture.sink_ready_probability = 0.5;
  p.microarchitecture.seed = 3;
  const SyntheticStream h = one_triangle(p, 80);
  const SimulationResult r = run(h, p);
  Cycle expected = 0;
  for (const StageStamps& s : r.records.stamps) expected += s.sink - (s.a3 + 5);
  EXPECT_GT(expected, 0);
  EXPECT_EQ(stage(r, "sink").backpressure_stall, expected);
}

TEST(Timing, ManySimulationsInOneProcess) {
  // Each call has its own SystemC context: the same run twice gives the
  // same result, and a different configuration in between does not leak.
  const model::Params p = defaults();
  const SyntheticStream h = one_triangle(p, 50);
  const SimulationResult first = run(h, p);
  model::Params other = defaults();
  other.microarchitecture.pipes = 2;
  other.microarchitecture.memory_latency = 3;
  run(h, other);
  const SimulationResult again = run(h, p);
  EXPECT_EQ(first.cycles, again.cycles);
  EXPECT_EQ(first.records.codes, again.records.codes);
  for (std::size_t k = 0; k < first.records.stamps.size(); ++k) {
    EXPECT_EQ(first.records.stamps[k].sink, again.records.stamps[k].sink);
  }
}

TEST(Timing, ReportsProgress) {
  const model::Params p = defaults();
  const SyntheticStream h = one_triangle(p, 5000);
  SimulationOptions o;
  o.records = true;
  std::int64_t last_done = -1, total = 0;
  o.progress = [&](std::int64_t done, std::int64_t all) {
    EXPECT_GE(done, last_done);
    last_done = done;
    total = all;
  };
  simulate(h, p, o);
  EXPECT_EQ(last_done, 5000);
  EXPECT_EQ(total, 5000);
}

// ---------------------------------------------------------------------------
// Invalid configurations.

template <typename F>
std::string param_error(F&& f) {
  try {
    f();
  } catch (const model::ParamError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParamError";
  return "";
}

void expect_rejected(const model::Params& p, const std::string& key) {
  SCOPED_TRACE(key);
  const std::string validated = param_error([&] { model::validate(p); });
  EXPECT_EQ(validated.rfind(key + ": ", 0), 0u) << validated;
  // simulate() refuses it the same way, before it builds anything.
  const SyntheticStream h = one_triangle(model::Params{}, 1);
  const std::string simulated = param_error([&] { run(h, p); });
  EXPECT_EQ(simulated, validated);
}

TEST(Timing, InvalidConfigurationsNameTheKey) {
  const std::string k = "microarchitecture.";
  using Edit = void (*)(model::MicroArchParams&);
  const std::pair<Edit, std::string> cases[] = {
      {[](model::MicroArchParams& m) { m.l1.latency = 0; }, k + "l1_latency"},
      {[](model::MicroArchParams& m) { m.a1.latency = -3; }, k + "a1_latency"},
      {[](model::MicroArchParams& m) { m.a3.latency = 0; }, k + "a3_latency"},
      {[](model::MicroArchParams& m) { m.l2.ii = 0; }, k + "l2_ii"},
      {[](model::MicroArchParams& m) { m.l1.ii = -1; }, k + "l1_ii"},
      {[](model::MicroArchParams& m) { m.a3.fifo_depth = 0; }, k + "a3_fifo_depth"},
      {[](model::MicroArchParams& m) { m.l2.fifo_depth = -2; }, k + "l2_fifo_depth"},
      {[](model::MicroArchParams& m) { m.a2_fifo_depth = 0; }, k + "a2_fifo_depth"},
      {[](model::MicroArchParams& m) { m.memory_latency = 0; }, k + "memory_latency"},
      {[](model::MicroArchParams& m) { m.memory_latency = -5; }, k + "memory_latency"},
      {[](model::MicroArchParams& m) { m.memory_bytes_per_cycle = 0; },
       k + "memory_bytes_per_cycle"},
      {[](model::MicroArchParams& m) { m.source_interval = 0; }, k + "source_interval"},
      {[](model::MicroArchParams& m) { m.pipes = 0; }, k + "pipes"},
      {[](model::MicroArchParams& m) { m.sink_ready_probability = 0.0; },
       k + "sink_ready_probability"},
      {[](model::MicroArchParams& m) { m.sink_ready_probability = 1.5; },
       k + "sink_ready_probability"},
      {[](model::MicroArchParams& m) { m.source_bubble_probability = 1.0; },
       k + "source_bubble_probability"},
      {[](model::MicroArchParams& m) { m.source_bubble_probability = -0.1; },
       k + "source_bubble_probability"},
      // 192 = 32 x 2 x 3 sets: not a power of two.
      {[](model::MicroArchParams& m) { m.cache_bytes = 192; }, k + "cache_bytes"},
      // Not a multiple of line x ways.
      {[](model::MicroArchParams& m) { m.cache_bytes = 100; }, k + "cache_bytes"},
      {[](model::MicroArchParams& m) {
         m.cache_bytes = 96;
         m.cache_line_bytes = 24;
         m.cache_ways = 2;
       },
       k + "cache_line_bytes"},
      // A 2-byte line holds less than one 4-byte texel.
      {[](model::MicroArchParams& m) {
         m.cache_bytes = 64;
         m.cache_line_bytes = 2;
       },
       k + "cache_line_bytes"},
      {[](model::MicroArchParams& m) {
         m.cache_bytes = 256;
         m.cache_ways = 0;
       },
       k + "cache_ways"},
      {[](model::MicroArchParams& m) {
         m.cache_bytes = 256;
         m.cache_hit_latency = 0;
       },
       k + "cache_hit_latency"},
      {[](model::MicroArchParams& m) { m.clock_mhz = 0.0; }, k + "clock_mhz"},
      {[](model::MicroArchParams& m) { m.seed = -1; }, k + "seed"},
  };
  for (const auto& [edit, key] : cases) {
    model::Params p;
    edit(p.microarchitecture);
    expect_rejected(p, key);
  }
}

TEST(Timing, BoundaryConfigurationsAreValid) {
  // The smallest legal values: latency, II and depth 1, a cache of one
  // line of one texel (2-byte texels, 8 + 8 bits), sink probability just
  // above 0.
  model::Params p;
  p.host.texel_theta_bits = 8;
  p.host.texel_phi_bits = 8;
  model::MicroArchParams& m = p.microarchitecture;
  m.l1 = m.l2 = m.a1 = m.a3 = {1, 1, 1};
  m.a2_fifo_depth = 1;
  m.memory_latency = 1;
  m.memory_bytes_per_cycle = 1;
  m.cache_bytes = 2;
  m.cache_line_bytes = 2;
  m.cache_ways = 1;
  m.sink_ready_probability = 0.01;
  EXPECT_NO_THROW(model::validate(p));
  const SyntheticStream h = one_triangle(p, 20);
  SimulationResult r;
  ASSERT_NO_THROW(r = run(h, p));
  expect_matches_reference(r, reference(h, p, true));
  expect_codes(h, p, r);
}

}  // namespace
}  // namespace bm::tlm
