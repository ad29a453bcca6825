// L2 (bm_l2_interpolate) against bm::model::first_weight and interpolate, bit
// for bit: l', h' and the saturation flag for the corner weights, weights
// summing to more than one (w0 clamps to 0), opposite vectors, full scale,
// rounding ties, random triangles and weights, and random stalls.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "Vbm_l2_interpolate.h"
#include "bm/model/light_unit.hpp"
#include "bm/tb/stream_harness.hpp"
#include "l2_cases.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

using model::FxVec3;

using Fragment = L2Fragment<FxVec3>;  // l'_k, h'_k from L1: s2.(V - 2)

struct InterpOutput {
  FxVec3 l;
  FxVec3 h;
  bool saturated = false;

  bool operator==(const InterpOutput& o) const {
    return l == o.l && h == o.h && saturated == o.saturated;
  }
};

std::ostream& operator<<(std::ostream& os, const InterpOutput& o) {
  return os << "l' " << o.l << " h' " << o.h << (o.saturated ? " sat" : "");
}

constexpr int kLatency = 3;  // bm_l2_interpolate's Latency

struct L2Unit {
  using Model = Vbm_l2_interpolate;
  using Input = Fragment;
  using Output = InterpOutput;
  int vertex_bits;
  int weight_bits;
  int interp_bits;

  void drive(Model& m, const Input& f) const {
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        const auto& l = f.l[static_cast<std::size_t>(k)];
        const auto& h = f.h[static_cast<std::size_t>(k)];
        tb::put_field(m.light_i, 3 * k + c, vertex_bits, c == 0 ? l.x : (c == 1 ? l.y : l.z));
        tb::put_field(m.half_i, 3 * k + c, vertex_bits, c == 0 ? h.x : (c == 1 ? h.y : h.z));
      }
    }
    tb::put_port(m.w1_i, f.w1, weight_bits);
    tb::put_port(m.w2_i, f.w2, weight_bits);
  }
  Output sample(const Model& m) const {
    Output o;
    o.l = {tb::signed_field(m.light_o, 0, interp_bits), tb::signed_field(m.light_o, 1, interp_bits),
           tb::signed_field(m.light_o, 2, interp_bits)};
    o.h = {tb::signed_field(m.half_o, 0, interp_bits), tb::signed_field(m.half_o, 1, interp_bits),
           tb::signed_field(m.half_o, 2, interp_bits)};
    o.saturated = m.saturated_o != 0;
    return o;
  }
  int latency() const { return kLatency; }
};

L2Unit unit() {
  const model::Params& p = config().params;
  return {p.light_unit.vertex_bits, p.host.bary_frac_bits + 1, p.light_unit.interp_bits};
}

InterpOutput reference(const Fragment& f) {
  const model::Params& p = config().params;
  const std::array<std::int64_t, 3> w = weights_of(f);
  InterpOutput o;
  o.l = model::interpolate(f.l, w, p, &o.saturated);
  o.h = model::interpolate(f.h, w, p, &o.saturated);
  return o;
}

struct Coverage {
  int saturated = 0;
  int w0_clamped = 0;
  int ties = 0;  // exact acc halfway between two results of the narrowing
};

// Counts the components of a fragment whose exact sum is a rounding tie.
int ties_of(const Fragment& f) {
  const model::Params& p = config().params;
  const int shift =
      p.host.bary_frac_bits + (p.light_unit.vertex_bits - 2) - (p.light_unit.interp_bits - 2);
  if (shift <= 0) return 0;
  const std::int64_t mask = (std::int64_t{1} << shift) - 1;
  const std::int64_t half = std::int64_t{1} << (shift - 1);
  const std::array<std::int64_t, 3> w = weights_of(f);
  int n = 0;
  for (const auto* v : {&f.l, &f.h}) {
    std::int64_t acc[3] = {0, 0, 0};
    for (std::size_t k = 0; k < 3; ++k) {
      acc[0] += w[k] * (*v)[k].x;
      acc[1] += w[k] * (*v)[k].y;
      acc[2] += w[k] * (*v)[k].z;
    }
    for (std::int64_t a : acc) n += (a & mask) == half ? 1 : 0;
  }
  return n;
}

Coverage expect_bit_exact(const std::vector<Fragment>& inputs,
                          const tb::StreamResult<InterpOutput>& result) {
  Coverage cov;
  const std::int64_t one = std::int64_t{1} << config().params.host.bary_frac_bits;
  const auto counted_reference = [&](const Fragment& f) {
    const InterpOutput want = reference(f);
    cov.saturated += want.saturated ? 1 : 0;
    cov.w0_clamped += f.w1 + f.w2 > one ? 1 : 0;
    cov.ties += ties_of(f);
    return want;
  };
  expect_each_output(inputs, result, counted_reference,
                     [&](std::size_t i, const InterpOutput& want) {
                       return describe_mismatch("fragment", i, inputs[i], result.outputs[i], want);
                     });
  return cov;
}

std::int64_t max_raw(int bits) { return (std::int64_t{1} << (bits - 1)) - 1; }
std::int64_t min_raw(int bits) { return -(std::int64_t{1} << (bits - 1)); }

// Three distinct triangles' worth of vertex values: unit axes, the format's
// extremes, and odd small values.
std::vector<std::array<FxVec3, 3>> probe_triangles() {
  const int vb = config().params.light_unit.vertex_bits;
  const std::int64_t u = std::int64_t{1} << (vb - 2);
  const std::int64_t lo = min_raw(vb);
  const std::int64_t hi = max_raw(vb);
  return {{{{u, 0, 0}, {0, u, 0}, {0, 0, u}}},
          {{{-u, 0, 0}, {0, -u, 0}, {0, 0, -u}}},
          {{{hi, lo, hi}, {lo, hi, lo}, {hi, hi, lo}}},
          {{{lo, lo, lo}, {lo, lo, lo}, {lo, lo, lo}}},
          {{{hi, hi, hi}, {hi, hi, hi}, {hi, hi, hi}}},
          {{{1, -1, 3}, {-5, 7, -9}, {u / 3, -u / 5, u / 7}}}};
}

std::vector<Fragment> directed_fragments() {
  const model::Params& p = config().params;
  const int W = p.host.bary_frac_bits;
  const std::int64_t one = std::int64_t{1} << W;
  const std::int64_t wmax = (std::int64_t{1} << (W + 1)) - 1;
  const int vb = p.light_unit.vertex_bits;
  const std::int64_t u = std::int64_t{1} << (vb - 2);
  // The corners (1,0,0), (0,1,0), (0,0,1) return a vertex; the centre and
  // the edge midpoints mix; w1 + w2 > 1 (up to both at the u1.W maximum)
  // clamps w0 to 0 and, at full scale, saturates.
  const std::vector<std::pair<std::int64_t, std::int64_t>> weights{
      {0, 0},       {one, 0},           {0, one},     {one / 3, one / 3}, {one / 2, 0},
      {0, one / 2}, {one / 2, one / 2}, {one - 1, 0}, {one, 1},           {one / 2 + 1, one / 2},
      {one, one},   {wmax, 0},          {0, wmax},    {wmax, wmax},       {1, 1}};
  std::vector<Fragment> out;
  const auto triangles = probe_triangles();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const auto& [w1, w2] : weights) {
      Fragment f;
      f.l = triangles[t];
      f.h = triangles[(t + 1) % triangles.size()];
      f.w1 = w1;
      f.w2 = w2;
      out.push_back(f);
    }
  }
  // Opposite vectors interpolate to zero: v and -v with equal weights, on
  // each pair of vertices.
  const std::array<FxVec3, 3> opposite_pairs[] = {
      {{{u, -u / 2, 3}, {-u, u / 2, -3}, {max_raw(vb), 0, 0}}},
      {{{u - 1, 1, -u}, {max_raw(vb), 0, 0}, {1 - u, -1, u}}},
      {{{max_raw(vb), 0, 0}, {7, -u, u / 4}, {-7, u, -u / 4}}}};
  const std::pair<std::int64_t, std::int64_t> halves[] = {
      {one / 2, 0}, {0, one / 2}, {one / 2, one / 2}};
  for (int k = 0; k < 3; ++k) {
    Fragment f;
    f.l = opposite_pairs[k];
    f.h = opposite_pairs[(k + 1) % 3];
    f.w1 = halves[k].first;
    f.w2 = halves[k].second;
    out.push_back(f);
  }
  // Rounding ties: acc = w v with w v = 2^(s-1) b, b odd, s the narrowing
  // shift, is an exact half; a second weight of 1 LSB on +-1 LSB nudges it
  // just above or below.
  const int shift = W + (vb - 2) - (p.light_unit.interp_bits - 2);
  if (shift > 0) {
    const int weight_power = std::min(shift - 1, W);
    const std::int64_t w = std::int64_t{1} << weight_power;
    const std::int64_t scale = std::int64_t{1} << (shift - 1 - weight_power);
    for (std::int64_t b = -9; b <= 9; b += 2) {
      for (std::int64_t nudge : {-1, 0, 1}) {
        const std::int64_t v = b * scale;
        if (v < min_raw(vb) || v > max_raw(vb)) continue;
        Fragment f;
        // w1 on vertex 1, 1 LSB of weight on vertex 2, w0 = 1 - w1 - 1 on
        // a zero vertex 0.
        f.w1 = w;
        f.w2 = 1;
        f.l = {{{0, 0, 0}, {v, -v, v + 2 * scale}, {nudge, -nudge, 0}}};
        f.h = {{{0, 0, 0}, {-v, v - 2 * scale, v}, {-nudge, nudge, nudge}}};
        out.push_back(f);
      }
    }
  }
  return out;
}

std::int64_t quantize(double x, int bits) {
  const auto q = static_cast<std::int64_t>(std::llround(std::ldexp(x, bits - 2)));
  return std::clamp(q, min_raw(bits), max_raw(bits));
}

std::vector<Fragment> random_fragments(std::size_t n, std::uint32_t s) {
  const model::Params& p = config().params;
  const int W = p.host.bary_frac_bits;
  const int vb = p.light_unit.vertex_bits;
  std::mt19937_64 rng(s);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<std::int64_t> any_vertex(min_raw(vb), max_raw(vb));
  std::uniform_int_distribution<int> kind(0, 9);
  const auto unit_vector = [&]() {
    double v[3] = {g(rng), g(rng), g(rng)};
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return FxVec3{quantize(v[0] / norm, vb), quantize(v[1] / norm, vb), quantize(v[2] / norm, vb)};
  };
  std::vector<Fragment> out;
  out.reserve(n);
  while (out.size() < n) {
    Fragment f;
    const int k = kind(rng);
    for (int v = 0; v < 3; ++v) {
      if (k <= 6) {
        f.l[static_cast<std::size_t>(v)] = unit_vector();  // what L1 sends for unit inputs
        f.h[static_cast<std::size_t>(v)] = unit_vector();
      } else {
        f.l[static_cast<std::size_t>(v)] = {any_vertex(rng), any_vertex(rng), any_vertex(rng)};
        f.h[static_cast<std::size_t>(v)] = {any_vertex(rng), any_vertex(rng), any_vertex(rng)};
      }
    }
    random_weights(rng, W, f);
    out.push_back(f);
  }
  return out;
}

TEST(RtlL2Interpolate, DirectedWeightsVectorsAndTiesBitExact) {
  const std::vector<Fragment> inputs = directed_fragments();
  tb::StreamHarness<L2Unit> h(unit(), stream_options(seed(51)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated, 0) << "no directed case saturates";
  EXPECT_GT(cov.w0_clamped, 0);
  EXPECT_GE(cov.ties, 50) << "too few rounding ties";
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

TEST(RtlL2Interpolate, CornerWeightsReturnAVertexAndOppositesCancel) {
  // Independent of the model: at a corner the result is that vertex
  // re-expressed with I - 2 fraction bits, and v, -v with equal weights give
  // exactly zero.
  const model::Params& p = config().params;
  const int W = p.host.bary_frac_bits;
  const std::int64_t one = std::int64_t{1} << W;
  const int vb = p.light_unit.vertex_bits;
  const int ib = p.light_unit.interp_bits;
  const std::int64_t u = std::int64_t{1} << (vb - 2);
  const std::array<FxVec3, 3> tri{{{u, 0, 0}, {0, -u / 2, 0}, {0, 0, u / 4}}};
  std::vector<Fragment> inputs;
  for (const auto& [w1, w2] : {std::pair<std::int64_t, std::int64_t>{0, 0}, {one, 0}, {0, one}}) {
    inputs.push_back({tri, tri, w1, w2});
  }
  const std::array<FxVec3, 3> opposite{{{u / 2, -u / 4, u}, {-u / 2, u / 4, -u}, {u, u, u}}};
  inputs.push_back({opposite, opposite, one / 2, 0});
  tb::StreamHarness<L2Unit> h(unit(), stream_options(seed(52)));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  ASSERT_EQ(result.outputs.size(), inputs.size());
  const auto realign = [&](std::int64_t c) {
    return ib >= vb ? c * (std::int64_t{1} << (ib - vb)) : c / (std::int64_t{1} << (vb - ib));
  };
  for (std::size_t k = 0; k < 3; ++k) {
    const FxVec3 want{realign(tri[k].x), realign(tri[k].y), realign(tri[k].z)};
    EXPECT_EQ(result.outputs[k].l, want) << k;
    EXPECT_FALSE(result.outputs[k].saturated);
  }
  EXPECT_EQ(result.outputs[3].l, (FxVec3{0, 0, 0}));
  EXPECT_EQ(result.outputs[3].h, (FxVec3{0, 0, 0}));
}

TEST(RtlL2Interpolate, RandomTrianglesAndWeightsBitExact) {
  const std::vector<Fragment> inputs = random_fragments(150000, seed(53));
  tb::StreamHarness<L2Unit> h(unit(), stream_options(seed(54)));
  const auto result = h.run(inputs);
  const Coverage cov = expect_bit_exact(inputs, result);
  EXPECT_GT(cov.saturated, 0);
  EXPECT_GT(cov.w0_clamped, 0);
  expect_steady_rate(result, inputs.size(), kLatency);
  expect_clean_finish(h);
}

TEST(RtlL2Interpolate, RandomStallsKeepEveryFragmentInOrder) {
  const std::vector<Fragment> inputs = random_fragments(30000, seed(55));
  tb::StreamHarness<L2Unit> h(unit(), stream_options(seed(56), 0.6, 0.5, true));
  const auto result = h.run(inputs);
  expect_bit_exact(inputs, result);
  expect_latency_at_least(result, kLatency);
  expect_clean_finish(h);
}

TEST(RtlL2Interpolate, AssertionCatchesInputChangedWhileStalled) {
  const L2Unit u = unit();
  const tb::StalledChange r = tb::change_input_while_stalled<Vbm_l2_interpolate>(
      seed(57), [&](Vbm_l2_interpolate& io) { u.drive(io, Fragment{}); },
      [](Vbm_l2_interpolate& io) { io.w2_i ^= 1; });
  expect_stalled_change_caught(r);
}

}  // namespace
}  // namespace bm::rtl_test
