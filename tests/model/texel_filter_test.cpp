#include "bm/model/texel_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bm/golden/angular.hpp"
#include "bm/golden/error.hpp"
#include "bm/model/angle.hpp"
#include "bm/model/cordic.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TexelFilter, VectorTexelsByHand) {
  const FilterFormat f;  // V = 8: s1.7, +-127
  const VectorTexel a = quantize_vector_texel({1.0, 0.0, -1.0}, f);
  EXPECT_EQ(a.x, 127);  // 128 saturates one LSB short
  EXPECT_EQ(a.y, 0);
  EXPECT_EQ(a.z, -127);
  // 0.5 * 128 = 64; 0.70710678 * 128 = 90.51 -> 91; -0.3 * 128 = -38.4 -> -38.
  const VectorTexel b = quantize_vector_texel({0.5, -0.3, 0.70710678}, f);
  EXPECT_EQ(b.x, 64);
  EXPECT_EQ(b.y, -38);
  EXPECT_EQ(b.z, 91);
  // Ties to even: 0.5 / 128 * 128 = 0.5 -> 0; 1.5 / 128 -> 2.
  EXPECT_EQ(quantize_vector_texel({0.5 / 128, 1.5 / 128, 2.5 / 128}, f).x, 0);
  EXPECT_EQ(quantize_vector_texel({0.5 / 128, 1.5 / 128, 2.5 / 128}, f).y, 2);
  EXPECT_EQ(quantize_vector_texel({0.5 / 128, 1.5 / 128, 2.5 / 128}, f).z, 2);
}

TEST(TexelFilter, FragmentWordByHand) {
  FilterFormat f;
  f.uv_frac_bits = 4;  // sixteenths
  f.lod_frac_bits = 4;
  using golden::Edge;
  FilterCoords c = quantize_filter_coords({0.25, 0.25}, 1.3, Edge::kWrap, 5, f);
  EXPECT_EQ(c.u, 4);     // 0.25 * 16
  EXPECT_EQ(c.v, 12);    // (1 - 0.25) * 16: rows from the top
  EXPECT_EQ(c.lod, 21);  // 1.3 * 16 = 20.8
  c = quantize_filter_coords({1.25, -0.75}, -2.0, Edge::kWrap, 5, f);
  EXPECT_EQ(c.u, 4);  // frac(1.25)
  EXPECT_EQ(c.v, 12);  // frac(1.75)
  EXPECT_EQ(c.lod, 0);  // magnification
  c = quantize_filter_coords({0.999, 0.5}, 10.0, Edge::kWrap, 3, f);
  EXPECT_EQ(c.u, 0);    // 15.98 rounds to 16, which wraps to 0
  EXPECT_EQ(c.lod, 32);  // clamped to the last level, 2
  c = quantize_filter_coords({1.3, 1.2}, std::nan(""), Edge::kClamp, 3, f);
  EXPECT_EQ(c.u, 16);  // clamped to 1
  EXPECT_EQ(c.v, 0);   // 1 - 1.2 clamped to 0
  EXPECT_EQ(c.lod, 0);
  EXPECT_THROW(quantize_filter_coords({std::nan(""), 0.0}, 0.0, Edge::kWrap, 3, f),
               golden::InputError);
}

golden::NormalMap random_normals(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> theta(0.0, 1.2), phi(-kPi, kPi);
  golden::NormalMap m(w, h);
  for (golden::Vec3& n : m.data) n = golden::from_angles({theta(rng), phi(rng)});
  return m;
}

// Given the quantized coordinates, the datapath reads golden's taps with
// golden's weights exactly: the weights are dyadic fractions, exact in
// double.
TEST(TexelFilter, TapsAreGoldensTapsWithItsWeights) {
  const golden::MipChain chain = golden::build_mip_chain(random_normals(24, 10, 3));
  const FilterFormat f;
  const VectorMipChain q = quantize_mip_chain(chain, f);
  ASSERT_EQ(q.levels.size(), chain.levels.size());
  const double unit = std::ldexp(1.0, 2 * f.uv_frac_bits + f.lod_frac_bits);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1.5, 2.5), lod(-1.0, 5.5);
  int checked = 0;
  for (golden::Edge edge : {golden::Edge::kWrap, golden::Edge::kClamp}) {
    for (golden::SamplerMode mode : {golden::SamplerMode::kBilinear, golden::SamplerMode::kTrilinear}) {
      for (int k = 0; k < 400; ++k) {
        const FilterCoords c = quantize_filter_coords({coord(rng), coord(rng)}, lod(rng), edge,
                                                      chain.count(), f);
        const golden::Vec2 uv{std::ldexp(static_cast<double>(c.u), -f.uv_frac_bits),
                              1.0 - std::ldexp(static_cast<double>(c.v), -f.uv_frac_bits)};
        const double lambda = std::ldexp(static_cast<double>(c.lod), -f.lod_frac_bits);
        const golden::TexelFootprint want = golden::texel_footprint(chain, uv, lambda, edge, mode);
        const FixedFootprint got = fixed_footprint(q, c, edge, mode, f);
        ASSERT_EQ(got.count, want.count);
        std::int64_t sum = 0;
        for (int t = 0; t < got.count; ++t) {
          const FixedTap& g = got.taps[static_cast<std::size_t>(t)];
          const golden::TexelTap& w = want.taps[static_cast<std::size_t>(t)];
          EXPECT_EQ(g.level, w.level);
          EXPECT_EQ(g.i, w.i);
          EXPECT_EQ(g.j, w.j);
          EXPECT_EQ(static_cast<double>(g.weight) / unit, w.weight);
          sum += g.weight;
        }
        EXPECT_EQ(static_cast<double>(sum), unit);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 1600);
}

// The blend, turned into angles by A1's CORDIC, against golden's vector
// blend of the float texels: within the texels' quantization and the
// CORDIC's error.
TEST(TexelFilter, BlendedAnglesFollowGoldensVectorBlend) {
  const golden::MipChain chain = golden::build_mip_chain(random_normals(32, 32, 5));
  FilterFormat f;
  f.vector_bits = 12;
  const VectorMipChain q = quantize_mip_chain(chain, f);
  const Params p;
  const Tables tables = make_tables(p, 32.0);
  const int a = p.angular_unit.angle_bits;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(0.0, 1.0), lod(0.0, 4.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const golden::SamplerMode mode =
        k % 2 ? golden::SamplerMode::kTrilinear : golden::SamplerMode::kBilinear;
    const FilterCoords c =
        quantize_filter_coords({coord(rng), coord(rng)}, lod(rng), golden::Edge::kWrap,
                               chain.count(), f);
    const golden::Vec2 uv{std::ldexp(static_cast<double>(c.u), -f.uv_frac_bits),
                          1.0 - std::ldexp(static_cast<double>(c.v), -f.uv_frac_bits)};
    const double lambda = std::ldexp(static_cast<double>(c.lod), -f.lod_frac_bits);
    const golden::Vec3 want = golden::sample_vector_domain(chain, uv, lambda, golden::Edge::kWrap, mode);
    const FxAngles got = vector_to_angles(
        blend_texels(q, fixed_footprint(q, c, golden::Edge::kWrap, mode, f)), blend_frac_bits(f),
        p, tables);
    const golden::Vec3 v = golden::from_angles(
        {angle_to_radians(got.theta, a), angle_to_radians(got.phi, a)});
    worst = std::fmax(worst, std::acos(std::fmin(1.0, golden::dot(v, want))));
  }
  // One angle LSB is 2 pi / 4096 = 0.0015 rad; the CORDIC and the 12-bit
  // texels keep the blend's direction within 2 (measured: 0.0014 rad).
  EXPECT_LT(worst, 2 * 2 * kPi / 4096) << worst;
  EXPECT_GT(worst, 0.0);
}

TEST(TexelFilter, WidthsThatCannotWorkAreRefused) {
  auto refused = [](FilterFormat f, const std::string& key) {
    try {
      validate(f);
      ADD_FAILURE() << "accepted " << key;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  FilterFormat f;
  f.vector_bits = 3;
  refused(f, "host.texel_vector_bits");
  f = {};
  f.uv_frac_bits = 25;
  refused(f, "host.uv_frac_bits");
  f = {};
  f.lod_frac_bits = 9;
  refused(f, "host.lod_frac_bits");
  f = {16, 24, 8};  // 15 + 48 + 8 = 71 fraction bits
  refused(f, "exceed 52");
  EXPECT_NO_THROW(validate(FilterFormat{}));
  EXPECT_THROW(fixed_footprint(VectorMipChain{}, {}, golden::Edge::kWrap,
                               golden::SamplerMode::kBilinear, FilterFormat{}),
               golden::InputError);
}

}  // namespace
}  // namespace bm::model
