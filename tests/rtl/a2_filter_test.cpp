// The filtering A2's combinational pieces against the C++ reference
// (bm/model/texel_filter.hpp, DATAPATH.md section 5a): bm_a2_taps (the
// footprint, bilinear and trilinear) against model::fixed_footprint, tap for
// tap, and bm_vector_to_angles (the conversion of the blend) against
// model::vector_to_angles; hand-computed footprints and angles first, then
// random identities over sizes, edge modes, coordinates and blends.
#include <gtest/gtest.h>
#include <verilated.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "Vbm_a2_taps.h"
#include "Vbm_a2_taps_trilinear.h"
#include "Vbm_vector_to_angles.h"
#include "bm/model/cordic.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tb/ports.hpp"
#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

constexpr int kCoordBits = 16;
constexpr int kLevelBits = 5;

// A combinational unit: inputs in, eval, outputs out.
template <class Model>
class Combinational {
 public:
  Combinational() : context_(std::make_unique<VerilatedContext>()) {
    context_->fatalOnError(false);
    model_ = std::make_unique<Model>(context_.get(), "dut");
    model_->eval();
  }
  Model& io() { return *model_; }
  void eval() { model_->eval(); }

 private:
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
};

// A chain of OpenGL's level sizes (the texels do not matter to the taps).
model::VectorMipChain sized_chain(int width, int height) {
  model::VectorMipChain chain;
  for (;;) {
    chain.levels.emplace_back(width, height);
    if (width == 1 && height == 1) break;
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
  }
  return chain;
}

// The footprint the RTL computes, as model::FixedTap's: tap k is level k / 4,
// row (k / 2) mod 2, column k mod 2, weight row x column x level weight.
template <class Model>
model::FixedFootprint rtl_footprint(Combinational<Model>& m, const model::VectorMipChain& chain,
                                    const model::FilterCoords& c, golden::Edge edge,
                                    const model::FilterFormat& f) {
  auto& io = m.io();
  const int u_bits = f.uv_frac_bits + 1;
  const int lod_bits = f.lod_frac_bits + 4;
  tb::put_port(io.u_i, c.u, u_bits);
  tb::put_port(io.v_i, c.v, u_bits);
  tb::put_port(io.lod_i, c.lod, lod_bits);
  tb::put_port(io.tex_width_i, chain.levels.front().width, kCoordBits);
  tb::put_port(io.tex_height_i, chain.levels.front().height, kCoordBits);
  tb::put_port(io.tex_levels_i, static_cast<std::int64_t>(chain.levels.size()), kLevelBits);
  io.tex_wrap_i = edge == golden::Edge::kWrap ? 1 : 0;
  m.eval();
  const std::int64_t one = std::int64_t{1} << f.uv_frac_bits;
  const int lw_bits = f.lod_frac_bits + 1;
  model::FixedFootprint out;
  out.count = io.two_levels_o ? 8 : 4;
  for (int k = 0; k < out.count; ++k) {
    const int l = k / 4;
    const bool row = ((k / 2) % 2) != 0;
    const bool column = (k % 2) != 0;
    model::FixedTap& t = out.taps[static_cast<std::size_t>(k)];
    t.level = static_cast<int>(tb::unsigned_bits(io.level_o, l * kLevelBits, kLevelBits));
    t.i = static_cast<int>(
        tb::unsigned_bits(column ? io.column1_o : io.column0_o, l * kCoordBits, kCoordBits));
    t.j = static_cast<int>(
        tb::unsigned_bits(row ? io.row1_o : io.row0_o, l * kCoordBits, kCoordBits));
    const std::int64_t a = tb::unsigned_bits(io.frac_a_o, l * f.uv_frac_bits, f.uv_frac_bits);
    const std::int64_t b = tb::unsigned_bits(io.frac_b_o, l * f.uv_frac_bits, f.uv_frac_bits);
    const std::int64_t level_weight = tb::unsigned_bits(io.level_weight_o, l * lw_bits, lw_bits);
    t.weight = (row ? b : one - b) * (column ? a : one - a) * level_weight;
    const std::int64_t width = tb::unsigned_bits(io.level_width_o, l * kCoordBits, kCoordBits);
    EXPECT_EQ(width, chain.levels[static_cast<std::size_t>(t.level)].width) << "level " << t.level;
  }
  return out;
}

std::string describe(const model::FixedFootprint& f) {
  std::ostringstream s;
  for (int k = 0; k < f.count; ++k) {
    const model::FixedTap& t = f.taps[static_cast<std::size_t>(k)];
    s << " [L" << t.level << " " << t.i << "," << t.j << " w" << t.weight << "]";
  }
  return s.str();
}

bool same(const model::FixedFootprint& a, const model::FixedFootprint& b) {
  if (a.count != b.count) return false;
  for (int k = 0; k < a.count; ++k) {
    const model::FixedTap& x = a.taps[static_cast<std::size_t>(k)];
    const model::FixedTap& y = b.taps[static_cast<std::size_t>(k)];
    if (x.level != y.level || x.i != y.i || x.j != y.j || x.weight != y.weight) return false;
  }
  return true;
}

// A 4 x 2 texture (levels 4 x 2, 2 x 1, 1 x 1), bilinear, at u = v = 0 with
// clamped edges: s = -1/2 texel, so i0 = -1 (clamped to 0), i0 + 1 = 0, and
// a = b = 1/2: four taps on texel (0, 0), each a quarter of the weight.
TEST(RtlA2Taps, HandComputedCornerClampsAndWraps) {
  const model::FilterFormat f = model::filter_format(config().params);
  const std::int64_t one = std::int64_t{1} << f.uv_frac_bits;
  const std::int64_t quarter = std::int64_t{1} << (2 * f.uv_frac_bits + f.lod_frac_bits - 2);
  const model::VectorMipChain chain = sized_chain(4, 2);
  Combinational<Vbm_a2_taps> m;
  model::FixedFootprint want;
  want.count = 4;
  for (int k = 0; k < 4; ++k) want.taps[static_cast<std::size_t>(k)] = {0, 0, 0, quarter};
  const model::FilterCoords corner{0, 0, 0};
  EXPECT_TRUE(same(rtl_footprint(m, chain, corner, golden::Edge::kClamp, f), want));
  EXPECT_TRUE(same(model::fixed_footprint(chain, corner, golden::Edge::kClamp,
                                          golden::SamplerMode::kBilinear, f),
                   want));
  // Wrapped, column -1 is column 3 and row -1 is row 1.
  want.taps[0] = {0, 3, 1, quarter};
  want.taps[1] = {0, 0, 1, quarter};
  want.taps[2] = {0, 3, 0, quarter};
  want.taps[3] = {0, 0, 0, quarter};
  const model::FixedFootprint wrapped = rtl_footprint(m, chain, corner, golden::Edge::kWrap, f);
  EXPECT_TRUE(same(wrapped, want)) << describe(wrapped);
  // u = 1 (clamped): s = 4 - 1/2 texels, i0 = 3, i0 + 1 = 4 clamped to 3;
  // v = 3/4: t = 1 texel exactly, j0 = 1, b = 0, row 2 clamped to 1.
  const model::FilterCoords edge{one, 3 * one / 4, 0};
  const std::int64_t half = std::int64_t{1} << (2 * f.uv_frac_bits + f.lod_frac_bits - 1);
  want.taps[0] = {0, 3, 1, half};
  want.taps[1] = {0, 3, 1, half};
  want.taps[2] = {0, 3, 1, 0};
  want.taps[3] = {0, 3, 1, 0};
  const model::FixedFootprint at_edge = rtl_footprint(m, chain, edge, golden::Edge::kClamp, f);
  EXPECT_TRUE(same(at_edge, want)) << describe(at_edge);
}

// Lambda 1.5 exactly: bilinear takes the finer level (a tie), trilinear both
// with half the weight each; at the last level trilinear reads one level.
TEST(RtlA2Taps, HandComputedLevelChoice) {
  const model::FilterFormat f = model::filter_format(config().params);
  ASSERT_GT(f.lod_frac_bits, 0);
  const model::VectorMipChain chain = sized_chain(16, 8);  // 5 levels
  const std::int64_t lod_one = std::int64_t{1} << f.lod_frac_bits;
  const model::FilterCoords tie{std::int64_t{1} << (f.uv_frac_bits - 1),
                                std::int64_t{1} << (f.uv_frac_bits - 1), lod_one + lod_one / 2};
  Combinational<Vbm_a2_taps> bilinear;
  const model::FixedFootprint b = rtl_footprint(bilinear, chain, tie, golden::Edge::kWrap, f);
  ASSERT_EQ(b.count, 4);
  EXPECT_EQ(b.taps[0].level, 1);
  // Level 1 is 8 x 4; u = v = 1/2 puts s = 3.5 texels: columns 3 and 4, a = 1/2.
  EXPECT_EQ(b.taps[0].i, 3);
  EXPECT_EQ(b.taps[1].i, 4);
  EXPECT_EQ(b.taps[0].j, 1);
  EXPECT_EQ(b.taps[2].j, 2);
  Combinational<Vbm_a2_taps_trilinear> trilinear;
  const model::FixedFootprint t = rtl_footprint(trilinear, chain, tie, golden::Edge::kWrap, f);
  ASSERT_EQ(t.count, 8);
  EXPECT_EQ(t.taps[0].level, 1);
  EXPECT_EQ(t.taps[4].level, 2);
  std::int64_t fine = 0, coarse = 0;
  for (int k = 0; k < 4; ++k) fine += t.taps[static_cast<std::size_t>(k)].weight;
  for (int k = 4; k < 8; ++k) coarse += t.taps[static_cast<std::size_t>(k)].weight;
  EXPECT_EQ(fine, std::int64_t{1} << (2 * f.uv_frac_bits + f.lod_frac_bits - 1));
  EXPECT_EQ(coarse, fine);
  const model::FilterCoords last{0, 0, 4 * lod_one};
  const model::FixedFootprint one_level =
      rtl_footprint(trilinear, chain, last, golden::Edge::kWrap, f);
  ASSERT_EQ(one_level.count, 4);
  EXPECT_EQ(one_level.taps[0].level, 4);
  EXPECT_EQ(one_level.taps[0].i, 0);
  EXPECT_EQ(one_level.taps[0].weight,
            std::int64_t{1} << (2 * f.uv_frac_bits + f.lod_frac_bits - 2));
}

template <class Model>
void random_footprints(golden::SamplerMode mode, std::uint32_t fixed_seed) {
  const model::FilterFormat f = model::filter_format(config().params);
  std::mt19937 rng(seed(fixed_seed));
  auto uniform = [&rng](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  };
  Combinational<Model> m;
  Mismatches bad;
  const std::int64_t one = std::int64_t{1} << f.uv_frac_bits;
  for (int n = 0; n < 3000; ++n) {
    // Mostly small sizes (edges and 1-texel levels); now and then one side
    // long (up to the RTL's 65535) and the other short, so that the chain
    // stays small.
    int width = static_cast<int>(uniform(1, 40));
    int height = static_cast<int>(uniform(1, 40));
    if (n % 10 == 0) {
      width = static_cast<int>(uniform(1, 65535));
      height = static_cast<int>(uniform(1, 3));
    } else if (n % 10 == 5) {
      width = static_cast<int>(uniform(1, 3));
      height = static_cast<int>(uniform(1, 65535));
    }
    const model::VectorMipChain chain = sized_chain(width, height);
    const golden::Edge edge = n % 2 == 0 ? golden::Edge::kWrap : golden::Edge::kClamp;
    const std::int64_t top = edge == golden::Edge::kWrap ? one - 1 : one;
    const std::int64_t last = static_cast<std::int64_t>(chain.levels.size() - 1) << f.lod_frac_bits;
    const model::FilterCoords c{uniform(0, top), uniform(0, top), uniform(0, last)};
    const model::FixedFootprint want = model::fixed_footprint(chain, c, edge, mode, f);
    const model::FixedFootprint got = rtl_footprint(m, chain, c, edge, f);
    if (!same(got, want)) {
      std::ostringstream s;
      s << width << "x" << height << " u " << c.u << " v " << c.v << " lod " << c.lod << ": rtl"
        << describe(got) << ", model" << describe(want);
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

TEST(RtlA2Taps, RandomBilinearFootprintsBitExact) {
  random_footprints<Vbm_a2_taps>(golden::SamplerMode::kBilinear, 51);
}

TEST(RtlA2Taps, RandomTrilinearFootprintsBitExact) {
  random_footprints<Vbm_a2_taps_trilinear>(golden::SamplerMode::kTrilinear, 52);
}

// The blend's format: V + 2U + Lambda + 3 bits, V - 1 + 2U + Lambda fraction bits.
int blend_bits(const model::FilterFormat& f) { return model::blend_frac_bits(f) + 4; }

model::FxAngles rtl_angles(Combinational<Vbm_vector_to_angles>& m, model::FxVec3 v, int bits,
                           int angle_bits) {
  auto& io = m.io();
  tb::put_port(io.x_i, v.x, bits);
  tb::put_port(io.y_i, v.y, bits);
  tb::put_port(io.z_i, v.z, bits);
  m.eval();
  return {tb::unsigned_port(io.theta_o, angle_bits), tb::signed_port(io.phi_o, angle_bits)};
}

// A zero blend (texels that cancel) is the pole, theta = phi = 0; the axes
// land within the CORDIC's error of their exact angles (A-bit binary angles:
// 2^(A-1) is pi).
TEST(RtlVectorToAngles, HandComputedDirections) {
  const Config& c = config();
  const model::FilterFormat f = model::filter_format(c.params);
  const int frac = model::blend_frac_bits(f);
  const int a = c.params.angular_unit.angle_bits;
  const std::int64_t unit = std::int64_t{1} << frac;
  const std::int64_t half_turn = std::int64_t{1} << (a - 1);
  Combinational<Vbm_vector_to_angles> m;
  EXPECT_EQ(rtl_angles(m, {0, 0, 0}, blend_bits(f), a), (model::FxAngles{0, 0}));
  struct Case {
    model::FxVec3 v;
    std::int64_t theta, phi;
  };
  for (const Case& k :
       {Case{{0, 0, unit}, 0, 0}, Case{{unit, 0, 0}, half_turn / 2, 0},
        Case{{0, unit, 0}, half_turn / 2, half_turn / 2},
        Case{{0, -unit, 0}, half_turn / 2, -half_turn / 2}, Case{{0, 0, -unit}, half_turn, 0}}) {
    const model::FxAngles got = rtl_angles(m, k.v, blend_bits(f), a);
    EXPECT_LE(std::abs(got.theta - k.theta), 3) << k.v << " theta " << got.theta;
    if (k.v.x != 0 || k.v.y != 0) {
      EXPECT_LE(std::abs(got.phi - k.phi), 3) << k.v << " phi " << got.phi;
    } else {
      EXPECT_EQ(got.phi, 0) << k.v;
    }
    EXPECT_EQ(got, model::vector_to_angles(k.v, frac, c.params, c.tables)) << k.v;
  }
}

// Random blends of unit texels (|v| <= 1) and of anything a blend of
// s1.(V-1) texels can reach, short vectors near the poles included.
TEST(RtlVectorToAngles, RandomBlendsBitExact) {
  const Config& c = config();
  const model::FilterFormat f = model::filter_format(c.params);
  const int frac = model::blend_frac_bits(f);
  const int a = c.params.angular_unit.angle_bits;
  std::mt19937 rng(seed(53));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> shift(0, frac);
  Combinational<Vbm_vector_to_angles> m;
  Mismatches bad;
  for (int n = 0; n < 20000; ++n) {
    // A random direction, its length scaled down by 2^-shift.
    const double scale = std::ldexp(1.0, frac - (n % 4 == 0 ? shift(rng) : 0)) * 0.999;
    const model::FxVec3 v{static_cast<std::int64_t>(unit(rng) * scale),
                          static_cast<std::int64_t>(unit(rng) * scale),
                          static_cast<std::int64_t>(unit(rng) * scale)};
    const model::FxAngles got = rtl_angles(m, v, blend_bits(f), a);
    const model::FxAngles want = model::vector_to_angles(v, frac, c.params, c.tables);
    if (!(got == want)) {
      std::ostringstream s;
      s << v << ": rtl " << got << ", model " << want;
      bad.add(s.str());
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

}  // namespace
}  // namespace bm::rtl_test
