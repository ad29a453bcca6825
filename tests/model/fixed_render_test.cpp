#include "bm/model/fixed_render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include "bm/golden/procedural.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/metrics.hpp"

namespace bm::model {
namespace {

using golden::SceneKind;

constexpr int kSize = 128;
constexpr int kOutputBits = 8;

enum class Map { kBricks, kNoise };

golden::HeightMap height_map(Map m, int size) {
  return m == Map::kBricks ? golden::bricks(size, size) : golden::noise(size, size, 1);
}

golden::BumpTexture bump_texture(Map m, int size, double scale) {
  return golden::make_bump_texture(
      golden::gradients(height_map(m, size), golden::Filter::kCentral, golden::Edge::kWrap, scale),
      golden::Edge::kWrap);
}

// The standard set-up of the precision study: golden angular method with the
// light vector interpolated (the datapath's own treatment), material ambient
// 0.05, specular 0.3, shininess 32, the scene's default directional light.
golden::RenderSettings standard_settings(const golden::Scene& scene) {
  golden::RenderSettings s;
  s.method = golden::Method::kAngular;
  s.light_vector = golden::LightVector::kInterpolated;
  s.light = golden::directional_light(scene.default_light);
  s.material = {0.05, 0.3, 32.0};
  s.width = kSize;
  s.height = kSize;
  return s;
}

struct Comparison {
  golden::RenderResult golden;
  FixedRenderResult fixed;
  CodeError error;
};

// Renders both, checks what must hold for any input (coverage, counters,
// code range), and returns the comparison.
Comparison render_both(const golden::Scene& scene, const golden::BumpTexture& bump,
                       const golden::RenderSettings& s, const Params& p,
                       const golden::RenderResult* golden_result = nullptr) {
  Comparison c;
  c.golden = golden_result ? *golden_result : golden::render(scene, bump, s);
  c.fixed = render_fixed(scene, bump, s, p);
  c.error = compare_codes(c.fixed.codes, reference_codes(c.golden.image, kOutputBits),
                          c.golden.covered, kOutputBits);
  // Same rasterizer: the same pixels, the same fragment stream.
  EXPECT_EQ(c.fixed.covered.data, c.golden.covered.data);
  EXPECT_EQ(c.fixed.counters.fragments, c.golden.shaded);
  EXPECT_EQ(c.fixed.raster.fragments, c.golden.raster.fragments);
  EXPECT_EQ(c.fixed.raster.culled, c.golden.raster.culled);
  EXPECT_GT(c.fixed.counters.fragments, 0);
  EXPECT_GT(c.fixed.counters.triangles, 0);
  EXPECT_LE(c.fixed.counters.triangles, c.fixed.raster.triangles_in);
  // Unit light and half vectors through unit frames never saturate L1 or L2,
  // and n'.v in s2.S cannot (|t/2| < 1).
  EXPECT_EQ(c.fixed.counters.l1_saturated, 0);
  EXPECT_EQ(c.fixed.counters.l2_saturated, 0);
  EXPECT_EQ(c.fixed.counters.renorm_saturated, 0);
  EXPECT_EQ(c.fixed.counters.a3_saturated, 0);
  EXPECT_LE(c.fixed.counters.output_clipped, c.fixed.counters.fragments);
  const std::int64_t max_code = (std::int64_t{1} << kOutputBits) - 1;
  for (std::size_t k = 0; k < c.fixed.codes.data.size(); ++k) {
    EXPECT_LE(c.fixed.codes.data[k], max_code);
    if (!c.fixed.covered.data[k]) {
      EXPECT_EQ(c.fixed.codes.data[k], 0) << k;
    }
  }
  EXPECT_EQ(c.error.pixels, std::count(c.golden.covered.data.begin(), c.golden.covered.data.end(),
                                       std::uint8_t{1}));
  // With the vector domain, |l'| after L2 is the golden's min length to
  // the quantization (1e-3 covers s2.14 vertices and s2.16 interpolation).
  if (p.light_unit.domain == Domain::kVector) {
    EXPECT_NEAR(c.fixed.min_light_length, c.golden.min_light_length, 1e-3);
  }
  return c;
}

void print(const std::string& what, const Comparison& c) {
  std::printf(
      "%-34s pixels %6lld  max %3.0f  mean %.4f  exact %6.2f%%  within1 %6.2f%%  PSNR %5.1f dB  "
      "clipped %lld\n",
      what.c_str(), static_cast<long long>(c.error.pixels), c.error.max_abs, c.error.mean_abs,
      c.error.exact_percent, c.error.within_one_percent, c.error.psnr_db,
      static_cast<long long>(c.fixed.counters.output_clipped));
}

struct SceneCase {
  SceneKind scene;
  Map map;
  int map_size;
};

std::string name(const SceneCase& c) {
  return golden::to_string(c.scene) + "_" + (c.map == Map::kBricks ? "bricks" : "noise") +
         std::to_string(c.map_size);
}

class StandardScene : public ::testing::TestWithParam<SceneCase> {};

TEST(FixedRender, DefaultTablesWithinTheBudget) {
  // 16.75 KB, the table memory of Sung Kim et al. 2001.
  EXPECT_LE(total_table_bytes(Params{}), 16.75 * 1024);
}

// The accuracy targets of DATAPATH.md section 8 for the default parameter
// set, and for the two renormalizing variants (which only move |l'| to 1,
// to which the angular unit is insensitive, so they must meet the same
// targets). Asserted: >= 99% of pixels within +-1 LSB, PSNR >= 45 dB, and
// the maximum error of section 8 ("100% of pixels within +-1 LSB"). The
// worst-case budget (cosine tables, the 12-bit angles of l', h' and the
// texel, the CORDIC residual, two roundings to a code) exceeds one code, so
// the maximum is an observed property of these scenes rather than a proven
// bound; it is asserted because DATAPATH.md states it.
TEST_P(StandardScene, DefaultParametersMeetTheTargets) {
  const SceneCase sc = GetParam();
  const golden::Scene scene = golden::make_scene(sc.scene, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(sc.map, sc.map_size, 4.0);
  const golden::RenderSettings s = standard_settings(scene);
  const golden::RenderResult g = golden::render(scene, bump, s);
  for (const Renormalize r : {Renormalize::kOff, Renormalize::kTable, Renormalize::kNewton}) {
    SCOPED_TRACE(to_string(r));
    Params p;
    p.light_unit.renormalize = r;
    const Comparison c = render_both(scene, bump, s, p, &g);
    print(name(sc) + " " + to_string(r), c);
    EXPECT_GE(c.error.within_one_percent, 99.0);
    EXPECT_GE(c.error.psnr_db, 45.0);
    EXPECT_LE(c.error.max_abs, 1.0);
  }
}

// Ikedo and Ohbuchi's angle-domain interpolation: theta and phi are
// interpolated linearly instead of the vectors, which the golden does not
// do. The difference is a property of the method, not of rounding: it grows
// with the angle between a triangle's vertex directions and near the pole
// of l', where phi turns fast, so no +-1 LSB bound follows from the widths.
// With the standard scenes' directional light the vertex directions of a
// triangle are close and the bound is looser only in the maximum: asserted
// 99% within +-1 LSB and 50 dB (measured >= 99.76% and >= 55.7 dB, maximum
// error 6 codes on the torus with bricks).
TEST_P(StandardScene, AngleDomainStaysWithinALooserBound) {
  const SceneCase sc = GetParam();
  const golden::Scene scene = golden::make_scene(sc.scene, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(sc.map, sc.map_size, 4.0);
  const golden::RenderSettings s = standard_settings(scene);
  Params p;
  p.light_unit.domain = Domain::kAngle;
  const Comparison c = render_both(scene, bump, s, p);
  print(name(sc) + " angle domain", c);
  EXPECT_EQ(c.fixed.min_light_length, 1.0);
  EXPECT_GE(c.error.within_one_percent, 99.0);
  EXPECT_GE(c.error.psnr_db, 50.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, StandardScene,
                         ::testing::Values(SceneCase{SceneKind::kFlat, Map::kBricks, kSize},
                                           SceneCase{SceneKind::kFlat, Map::kNoise, kSize},
                                           SceneCase{SceneKind::kPlane, Map::kBricks, 256},
                                           SceneCase{SceneKind::kPlane, Map::kNoise, 256},
                                           SceneCase{SceneKind::kSphere, Map::kBricks, 256},
                                           SceneCase{SceneKind::kSphere, Map::kNoise, 256},
                                           SceneCase{SceneKind::kTorus, Map::kBricks, 256},
                                           SceneCase{SceneKind::kTorus, Map::kNoise, 256}),
                         [](const ::testing::TestParamInfo<SceneCase>& info) {
                           return name(info.param);
                         });

// ------------------------------------------------------------- visibility

// The torus seen from a little above its plane hides the inside of its far
// side behind the near tube. Early depth shades each pixel's nearest
// fragment; late shades every fragment and writes the nearest; both leave
// the same codes, since a fragment's code does not depend on which others
// are shaded.
TEST(FixedRenderVisibility, LateShadesTheOverdrawAndWritesWhatEarlyWrites) {
  golden::Scene scene = golden::make_scene(SceneKind::kTorus, kSize, kSize);
  scene.camera.eye = {0.0, -6.0, 1.2};
  const golden::BumpTexture bump = bump_texture(Map::kBricks, 256, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.depth = golden::DepthTest::kEarly;
  const Comparison early = render_both(scene, bump, s, Params{});
  s.depth = golden::DepthTest::kLate;
  const Comparison late = render_both(scene, bump, s, Params{});
  s.depth = golden::DepthTest::kNone;
  const Comparison none = render_both(scene, bump, s, Params{});
  EXPECT_EQ(early.fixed.raster.shaded, early.fixed.raster.covered);
  EXPECT_GT(late.fixed.raster.shaded, early.fixed.raster.shaded);
  EXPECT_EQ(late.fixed.raster.shaded, late.fixed.raster.fragments);
  EXPECT_EQ(late.fixed.counters.fragments, late.fixed.raster.shaded);
  EXPECT_LT(late.fixed.raster.written, late.fixed.raster.shaded);
  EXPECT_GT(golden::overdraw(late.fixed.raster), 1.0);
  EXPECT_EQ(late.fixed.codes.data, early.fixed.codes.data);
  EXPECT_EQ(late.fixed.covered.data, early.fixed.covered.data);
  // Without a depth test the far side drawn later shows through.
  EXPECT_NE(none.fixed.codes.data, early.fixed.codes.data);
  EXPECT_GE(late.error.within_one_percent, 99.0);
  EXPECT_GE(none.error.within_one_percent, 99.0);
}

// The flat quad seen from behind in a double-sided draw: the host gives its
// triangles the other side's vertex words, and the datapath meets the
// accuracy targets against the golden's back-face shading.
TEST(FixedRenderVisibility, DoubleSidedBackFacesMeetTheTargets) {
  golden::Scene scene = golden::make_scene(SceneKind::kFlat, kSize, kSize);
  scene.camera.eye = {0.0, 0.0, -10.0};
  const golden::BumpTexture bump = bump_texture(Map::kBricks, kSize, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.light = golden::directional_light({1.0, 1.0, -1.0});
  scene.parts = {{0, s.material, false}};
  EXPECT_EQ(render_fixed(scene, bump, s, Params{}).counters.fragments, 0);
  scene.parts[0].double_sided = true;
  const Comparison c = render_both(scene, bump, s, Params{});
  EXPECT_EQ(c.fixed.raster.back_faces, 2);
  EXPECT_EQ(c.fixed.counters.fragments, kSize * kSize);
  EXPECT_GE(c.error.within_one_percent, 99.0);
  EXPECT_GE(c.error.psnr_db, 45.0);
  const HostStream h = build_host_stream(scene, quantize_texture(bump.gradients, Params{}),
                                         bump.edge, s, Params{});
  EXPECT_EQ(h.vertices.size(), 2 * scene.mesh.vertices.size());
  for (const HostTriangle& t : h.triangles) {
    for (int v : t.vertices) EXPECT_GE(v, static_cast<int>(scene.mesh.vertices.size()));
  }
}

// ------------------------------------------------------------- extremes

TEST(FixedRenderExtremes, MaximalGradients) {
  // Bump scale 1000: every textured normal lies within a fraction of a
  // degree of the surface plane, where theta_n's code saturates at
  // 2^T - 1 (one theta step below pi/2) and the golden's exact normal does
  // not; one step is pi/2048 rad, at most 0.39 codes of diffuse error, so the
  // +-1 LSB target still applies.
  const golden::Scene scene = golden::make_scene(SceneKind::kFlat, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, kSize, 1000.0);
  const golden::RenderSettings s = standard_settings(scene);
  const Comparison c = render_both(scene, bump, s, Params{});
  print("flat bricks scale 1000", c);
  EXPECT_GE(c.error.within_one_percent, 99.0);
  EXPECT_GE(c.error.psnr_db, 45.0);
}

TEST(FixedRenderExtremes, GrazingLight) {
  // The light in the surface plane: theta_l = pi/2 exactly, so n'.l is the
  // tilt of each bump towards the light, and the flat areas (pole normals)
  // shade to cos(pi/2) = 0, which the datapath reads as 3 / 4096 (see
  // AngularDot.OppositeAndGrazingByHand), still code 0.
  const golden::Scene scene = golden::make_scene(SceneKind::kFlat, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, kSize, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.light = golden::directional_light({-1.0, 1.0, 0.0});
  const Comparison c = render_both(scene, bump, s, Params{});
  print("flat bricks grazing light", c);
  EXPECT_GE(c.error.within_one_percent, 99.0);
  EXPECT_GE(c.error.psnr_db, 45.0);
}

TEST(FixedRenderExtremes, LightOppositeTheNormal) {
  // l = (0, 0, -1): n'.l = -n_z < 0 for every texel, so with ambient 0 the
  // diffuse term is 0 everywhere. The specular weight is 0 too: the golden
  // half vector of l = -e is e itself (light.hpp), which would light every
  // normal facing the viewer.
  const golden::Scene scene = golden::make_scene(SceneKind::kFlat, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, kSize, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.light = golden::directional_light({0.0, 0.0, -1.0});
  s.material = {0.0, 0.0, 32.0};
  const Comparison c = render_both(scene, bump, s, Params{});
  print("flat bricks light from below", c);
  EXPECT_EQ(c.error.pixels, kSize * kSize);
  for (std::uint16_t code : c.fixed.codes.data) ASSERT_EQ(code, 0);
  EXPECT_EQ(c.error.max_abs, 0.0);
  // With the specular term the half vector is +z: compare with the golden.
  s.material = {0.0, 0.3, 32.0};
  const Comparison d = render_both(scene, bump, s, Params{});
  print("flat bricks light from below, spec", d);
  EXPECT_GE(d.error.within_one_percent, 99.0);
}

TEST(FixedRenderExtremes, PointLightCloseToTheSphere) {
  // 0.3 from the surface of the r = 1.5 sphere, on the side facing the
  // camera: l turns by tens of degrees across the lit triangles near the
  // light and |l'| shortens a lot after L2; both paths interpolate the same
  // vertex vectors and the angular unit ignores length, so the +-1 LSB
  // target holds.
  const golden::Scene scene = golden::make_scene(SceneKind::kSphere, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, 256, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.light = golden::point_light({-0.6, -1.6, 0.6});
  const golden::RenderResult g = golden::render(scene, bump, s);
  EXPECT_LT(g.min_light_length, 0.99) << "the set-up must shorten l'";
  for (const Renormalize r : {Renormalize::kOff, Renormalize::kTable, Renormalize::kNewton}) {
    Params p;
    p.light_unit.renormalize = r;
    const Comparison c = render_both(scene, bump, s, p, &g);
    print("sphere point light 0.3 away " + to_string(r), c);
    EXPECT_GE(c.error.within_one_percent, 99.0);
    EXPECT_GE(c.error.psnr_db, 45.0);
  }
  // The angle domain interpolates theta and phi linearly, the golden the
  // vectors: near the light the vertex directions of a triangle are tens of
  // degrees apart and the two interpolations part, by up to ~46 codes on a
  // few pixels (measured), a property of the method, not of rounding. The
  // bulk stays close: asserted 95% within +-1 LSB and 45 dB (measured
  // 97.8%, 48.1 dB).
  Params p;
  p.light_unit.domain = Domain::kAngle;
  const Comparison c = render_both(scene, bump, s, p, &g);
  print("sphere point light 0.3 away angle", c);
  EXPECT_GE(c.error.within_one_percent, 95.0);
  EXPECT_GE(c.error.psnr_db, 45.0);
}

}  // namespace
}  // namespace bm::model

namespace bm::model {
namespace {

// The filtering A2 (DATAPATH.md 5a) against golden's vector blend with the
// same sampler: the quantization of texel vectors, u, v and lambda stays
// within a few LSBs. Trilinear blends across the level boundary, so a
// lambda rounded to 1/16 moves its weights only a little; bilinear picks one
// level, and a rounded lambda can pick the other one (measured below).
TEST(FixedRenderFilter, FiltersFollowGoldensVectorBlend) {
  const golden::Scene scene = golden::make_scene(SceneKind::kSphere, kSize, kSize);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, 256, 4.0);
  for (golden::SamplerMode mode : {golden::SamplerMode::kBilinear, golden::SamplerMode::kTrilinear}) {
    golden::RenderSettings s = standard_settings(scene);
    s.sampler = mode;
    s.blend = golden::BlendDomain::kVector;
    Params p;
    p.angular_unit.sampler = mode;
    const Comparison c = render_both(scene, bump, s, p);
    if (mode == golden::SamplerMode::kTrilinear) {
      EXPECT_GE(c.error.within_one_percent, 99.0);
      EXPECT_GE(c.error.psnr_db, 45.0);
      EXPECT_LE(c.error.max_abs, 3.0);
    } else {
      // Where lambda lies within half a lambda LSB of a level's boundary
      // (l + 1/2) the rounded lambda picks the other level: 3.6% of the
      // pixels here at 4 fraction bits. With 8 they are 16 times fewer.
      EXPECT_GE(c.error.within_one_percent, 95.0);
      Params fine = p;
      fine.host.lod_frac_bits = 8;
      const Comparison f = render_both(scene, bump, s, fine);
      EXPECT_GE(f.error.within_one_percent, 99.5);
      EXPECT_GT(f.error.within_one_percent, c.error.within_one_percent);
    }
    // Filtering changes the image: it is not the nearest render.
    Params nearest;
    EXPECT_NE(render_fixed(scene, bump, s, nearest).codes.data, c.fixed.codes.data);
  }
}

TEST(FixedRenderFilter, AFilterWithoutAMipChainIsRefused) {
  const golden::Scene scene = golden::make_scene(SceneKind::kSphere, 16, 16);
  const golden::BumpTexture bump = bump_texture(Map::kBricks, 32, 4.0);
  golden::RenderSettings s = standard_settings(scene);
  s.width = s.height = 16;
  Params p;
  p.angular_unit.sampler = golden::SamplerMode::kBilinear;
  const AngularTexture texture = quantize_texture(bump.gradients, p);
  try {
    build_host_stream(scene, texture, bump.edge, s, p);
    ADD_FAILURE() << "no ParamError";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("angular_unit.sampler"), std::string::npos);
  }
}

}  // namespace
}  // namespace bm::model
