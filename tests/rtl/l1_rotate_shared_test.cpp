// L1 with three shared rotators (bm_l1_rotate_shared) against
// bm::model::rotate_into_frame, bit for bit, on the cases of
// l1_rotate_cases.hpp that bm_l1_rotate passes too (identity and
// axis-permuting frames, full-scale and saturating inputs, rounding ties,
// random frames and vectors), plus what the shared schedule adds: per-vertex
// flags assembled over its two cycles, back-to-back triangles with and
// without output back-pressure, one accept every second cycle under a
// continuous offer, the documented latency, and ready_o and valid_o cycle for
// cycle against the documented handshake.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Vbm_l1_rotate_shared.h"
#include "bm/tb/clocked_model.hpp"
#include "l1_rotate_cases.hpp"

namespace bm::rtl_test {
namespace {

// bm_l1_rotate_shared's Latency and initiation interval (its header).
constexpr int kLatency = 3;
constexpr int kIi = 2;

using L1SharedUnit = L1RotateUnit<Vbm_l1_rotate_shared, kLatency, kIi>;

L1SharedUnit unit() { return L1SharedUnit::from_config(); }

// One cycle-by-cycle run of the unit, driven here rather than by
// tb::StreamHarness so that every cycle's ready_o and valid_o can be held to
// the handshake rule of the module header:
//   the unit advances on a cycle with ready_i | ~valid_o;
//   ready_o = (ready_i | ~valid_o) & ~busy, busy from the cycle after an
//   accept through the next cycle the unit advances (the h rotations);
//   valid_o rises at the end of the cycle after that one (h' narrowed), so
//   kLatency cycles after the accept when nothing stalls.
// The upstream keeps an offer (valid_i and data) until it is taken and
// drives another triangle's data while it offers nothing; the order tag in
// user_i is the triangle's index.
struct DirectRun {
  std::vector<RotateOutput> outputs;
  std::vector<std::uint64_t> accept_cycles;  // counted from the end of the reset
  std::vector<std::uint64_t> output_cycles;
  std::vector<std::string> errors;
};

DirectRun run_direct(const std::vector<Triangle>& inputs, double valid_probability,
                     double ready_probability, std::uint32_t s) {
  DirectRun run;
  const L1SharedUnit u = unit();
  tb::ClockedModel<Vbm_l1_rotate_shared> m(s);
  Vbm_l1_rotate_shared& io = m.io();
  io.valid_i = 0;
  io.ready_i = 0;
  io.user_i = 0;
  m.reset();
  const std::uint64_t start = m.cycle();
  std::mt19937_64 rng(s);
  std::bernoulli_distribution offer(valid_probability);
  std::bernoulli_distribution accept(ready_probability);
  std::uniform_int_distribution<std::size_t> any(0, inputs.size() - 1);
  const auto error = [&](const std::string& what) {
    if (run.errors.size() < 10)
      run.errors.push_back("cycle " + std::to_string(m.cycle()) + ": " + what);
  };
  // The documented rule's state: busy, the h' narrowing cycle, the output.
  bool busy = false, narrowing = false, valid = false;
  std::size_t next = 0;
  bool offering = false;
  const std::uint64_t limit = 20 * inputs.size() + 1000;
  while (run.outputs.size() < inputs.size() && m.cycle() - start < limit) {
    if (!offering && next < inputs.size() && offer(rng)) {
      offering = true;
      u.drive(io, inputs[next]);
      tb::put_port(io.user_i, static_cast<std::int64_t>(next & 0xffff), 16);
    } else if (!offering) {
      u.drive(io, inputs[any(rng)]);
      tb::put_port(io.user_i, static_cast<std::int64_t>(rng() & 0xffff), 16);
    }
    io.valid_i = offering ? 1 : 0;
    io.ready_i = accept(rng) ? 1 : 0;
    m.settle();

    const bool advance = io.ready_i || !valid;
    if (static_cast<bool>(io.valid_o) != valid) error("valid_o differs from the documented rule");
    if (static_cast<bool>(io.ready_o) != (advance && !busy)) {
      error("ready_o differs from the documented rule");
    }
    const bool in_fire = io.valid_i && io.ready_o;
    if (io.valid_o && io.ready_i) {
      const std::size_t i = run.outputs.size();
      if ((static_cast<std::size_t>(io.user_o) & 0xffff) != (i & 0xffff)) {
        error("output " + std::to_string(i) + " carries the wrong tag");
      }
      run.outputs.push_back(u.sample(io));
      run.output_cycles.push_back(m.cycle() - start);
    }
    if (in_fire) {
      run.accept_cycles.push_back(m.cycle() - start);
      ++next;
      offering = false;
    }
    if (advance) {
      valid = narrowing;
      narrowing = busy;
      busy = in_fire;
    }
    m.tick();
  }
  if (run.outputs.size() != inputs.size()) error("not every triangle came out");
  if (m.failed()) error("an RTL assertion failed (see the log above)");
  return run;
}

void expect_direct_bit_exact(const std::vector<Triangle>& inputs, const DirectRun& run) {
  EXPECT_TRUE(run.errors.empty()) << join(run.errors);
  ASSERT_EQ(run.outputs.size(), inputs.size());
  Mismatches bad;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RotateOutput want = reference(inputs[i]);
    if (!(want == run.outputs[i])) {
      std::ostringstream s;
      s << "triangle " << i << ": rtl [" << run.outputs[i] << "], model [" << want << "]";
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}
TEST(RtlL1RotateShared, DirectedFramesExtremesAndTiesBitExact) {
  directed_frames_extremes_and_ties_bit_exact<L1SharedUnit>(seed(141));
}

TEST(RtlL1RotateShared, IdentityFramePassesTheVectorThrough) {
  identity_frame_passes_the_vector_through<L1SharedUnit>(seed(142));
}

// The flag of vertex k covers l'_k (narrowed on the first cycle after the
// accept) and h'_k (on the second): a vertex saturating only in l, one only
// in h, one in both, one in neither, in every arrangement over the three
// vertices, back to back, so that a flag kept from the previous triangle or
// from the wrong cycle shows. Rows of length about 2 against vectors of
// length about 2 clamp at both ends of s2.(V - 2); l' = -2 exactly fits.
TEST(RtlL1RotateShared, SaturationFlagsPerVertexOverBothCycles) {
  const model::Params& p = config().params;
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  const int vbits = p.light_unit.vertex_bits;
  const std::int64_t fhi = max_raw(fb);
  const std::int64_t vhi = max_raw(vb), vlo = min_raw(vb);
  const std::int64_t u = one(vb);
  const FxFrame long_rows{{fhi, 0, 0}, {0, fhi, 0}, {0, 0, fhi}};
  const FxFrame identity{{one(fb), 0, 0}, {0, one(fb), 0}, {0, 0, one(fb)}};
  // kind: 0 neither, 1 l only (clamps at the top), 2 h only (at the bottom),
  // 3 both (l at the bottom, h at the top).
  const auto vertex = [&](int kind) {
    switch (kind) {
      case 1:
        return VertexWord{long_rows, {vhi, 0, 0}, {u / 2, -u / 4, 0}};
      case 2:
        return VertexWord{long_rows, {0, u / 3, -u / 2}, {0, vlo, 0}};
      case 3:
        return VertexWord{long_rows, {0, 0, vlo}, {vhi, vhi, vhi}};
      default:
        return VertexWord{identity, {vlo, 0, u}, {0, vlo, -u}};
    }
  };
  std::vector<Triangle> inputs;
  std::vector<std::array<int, 3>> kinds;
  for (int code = 0; code < 64; ++code) {
    const std::array<int, 3> k{code & 3, (code >> 2) & 3, (code >> 4) & 3};
    kinds.push_back(k);
    inputs.push_back({vertex(k[0]), vertex(k[1]), vertex(k[2])});
  }
  // The same triangles once more in another order: saturating after clean
  // and clean after saturating.
  for (int code = 0; code < 64; ++code) {
    const int c = (code * 37 + 11) % 64;
    kinds.push_back(kinds[static_cast<std::size_t>(c)]);
    inputs.push_back(inputs[static_cast<std::size_t>(c)]);
  }
  // The vectors do what they are meant to: the model's flags and clamps.
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const RotateOutput want = reference(inputs[i]);
    for (std::size_t k = 0; k < 3; ++k) {
      const int kind = kinds[i][k];
      ASSERT_EQ(want.saturated[k], kind != 0) << i << " " << k;
      if (kind == 0) {
        EXPECT_EQ(want.l[k].x, min_raw(vbits)) << "-2 fits";
      } else if (kind == 1) {
        EXPECT_EQ(want.l[k].x, max_raw(vbits));
      } else if (kind == 2) {
        EXPECT_EQ(want.h[k].y, min_raw(vbits));
      } else {
        EXPECT_EQ(want.l[k].z, min_raw(vbits));
        EXPECT_EQ(want.h[k].x, max_raw(vbits));
      }
    }
  }
  for (const double ready : {1.0, 0.4}) {
    tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(143), 1.0, ready, true));
    const auto result = h.run(inputs);
    expect_bit_exact(inputs, result);
    if (ready == 1.0) expect_steady_rate(result, inputs.size(), kLatency, kIi);
    expect_clean_finish(h);
  }
}

TEST(RtlL1RotateShared, RandomFramesAndVectorsBitExact) {
  random_frames_and_vectors_bit_exact<L1SharedUnit>(seed(144), seed(145));
}

TEST(RtlL1RotateShared, RandomStallsKeepEveryTriangleInOrder) {
  random_stalls_keep_every_triangle_in_order<L1SharedUnit>(seed(146), seed(147));
}

// Triangles offered on every cycle the unit can take one, with the sink
// ready on every cycle, on few, and on most.
TEST(RtlL1RotateShared, BackToBackWithAndWithoutBackPressure) {
  const std::vector<Triangle> inputs = random_triangles(20000, seed(148));
  for (const double ready : {1.0, 0.2, 0.5, 0.9}) {
    tb::StreamHarness<L1SharedUnit> h(unit(), stream_options(seed(149), 1.0, ready, true));
    const auto result = h.run(inputs);
    expect_bit_exact(inputs, result);
    if (ready == 1.0) {
      expect_steady_rate(result, inputs.size(), kLatency, kIi);
    } else {
      expect_latency_at_least(result, kLatency);
      // Half rate is the most: a sink ready on a fraction r of the cycles
      // takes about r per cycle.
      EXPECT_GE(result.cycles, kIi * inputs.size());
    }
    expect_clean_finish(h, " (ready " + std::to_string(ready) + ")");
  }
}

TEST(RtlL1RotateShared, AcceptsOneTriangleEveryTwoCyclesWithTheDocumentedLatency) {
  const std::vector<Triangle> inputs = random_triangles(2000, seed(150));
  const DirectRun run = run_direct(inputs, 1.0, 1.0, seed(151));
  expect_direct_bit_exact(inputs, run);
  ASSERT_EQ(run.accept_cycles.size(), inputs.size());
  ASSERT_EQ(run.output_cycles.size(), inputs.size());
  EXPECT_EQ(run.accept_cycles.front(), 0u) << "the first offer waits";
  for (std::size_t i = 1; i < inputs.size(); ++i) {
    ASSERT_EQ(run.accept_cycles[i] - run.accept_cycles[i - 1], std::uint64_t{kIi}) << i;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    ASSERT_EQ(run.output_cycles[i] - run.accept_cycles[i], std::uint64_t{kLatency}) << i;
  }
}

TEST(RtlL1RotateShared, ReadyAndValidFollowTheDocumentedHandshake) {
  const std::vector<Triangle> inputs = random_triangles(20000, seed(152));
  const std::array<std::array<double, 2>, 4> shapes{
      {{1.0, 0.5}, {0.5, 1.0}, {0.7, 0.3}, {0.9, 0.8}}};
  std::uint32_t s = seed(153);
  for (const auto& shape : shapes) {
    const DirectRun run = run_direct(inputs, shape[0], shape[1], s++);
    expect_direct_bit_exact(inputs, run);
  }
}

TEST(RtlL1RotateShared, AssertionCatchesInputChangedWhileStalled) {
  assertion_catches_input_changed_while_stalled<L1SharedUnit>(seed(154));
}

}  // namespace
}  // namespace bm::rtl_test
