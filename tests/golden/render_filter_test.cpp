// Texture filtering and supersampling in the golden renderer (render.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

RenderSettings settings(int w, int h, Method m) {
  RenderSettings s;
  s.method = m;
  s.width = w;
  s.height = h;
  s.light = directional_light({-1, 1, 1});
  return s;
}

// A smooth map: h = 0.5 + 0.25 sin(2 pi i / P) sin(2 pi j / P).
BumpTexture smooth_map(int n, int period, double scale) {
  HeightMap h(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      h.at(i, j) = 0.5 + 0.25 * std::sin(2 * kPi * i / period) * std::sin(2 * kPi * j / period);
    }
  }
  return make_bump_texture(gradients(h, Filter::kCentral, Edge::kWrap, scale), Edge::kWrap);
}

// A constant slope: every texel has the same normal, at every level.
BumpTexture slope_map(int n) {
  GradientMap g(n, n);
  for (Gradient& t : g.data) t = {0.3, -0.2};
  return make_bump_texture(std::move(g), Edge::kWrap);
}

double max_difference(const RenderResult& a, const RenderResult& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.image.data.size(); ++k) {
    EXPECT_EQ(a.covered.data[k], b.covered.data[k]);
    m = std::fmax(m, std::fabs(a.image.data[k] - b.image.data[k]));
  }
  return m;
}

// Every filter of a map whose texels all hold one normal returns that normal.
TEST(RenderFilter, AConstantNormalIsTheSameUnderEveryFilter) {
  const Scene scene = make_scene(SceneKind::kSphere, 64, 64);
  const BumpTexture bump = slope_map(32);
  for (Method m : {Method::kPeercy, Method::kAngular}) {
    const RenderResult nearest = render(scene, bump, settings(64, 64, m));
    for (SamplerMode mode : {SamplerMode::kBilinear, SamplerMode::kTrilinear}) {
      for (BlendDomain d : {BlendDomain::kVector, BlendDomain::kAngle}) {
        RenderSettings s = settings(64, 64, m);
        s.sampler = mode;
        s.blend = d;
        EXPECT_LT(max_difference(render(scene, bump, s), nearest), 1e-12)
            << to_string(m) << " " << to_string(mode) << " " << to_string(d);
      }
    }
  }
}

// On flat, one pixel per texel with pixel centres on texel centres: lambda
// is 0 and bilinear reads each texel with weight 1, as nearest does.
TEST(RenderFilter, FlatAtOnePixelPerTexelBilinearIsNearest) {
  const BumpTexture bump = smooth_map(32, 8, 3.0);
  const Scene scene = make_scene(SceneKind::kFlat, 32, 32);
  for (BlendDomain d : {BlendDomain::kVector, BlendDomain::kAngle}) {
    RenderSettings s = settings(32, 32, Method::kPeercy);
    const RenderResult nearest = render(scene, bump, s);
    s.sampler = SamplerMode::kBilinear;
    s.blend = d;
    EXPECT_LT(max_difference(render(scene, bump, s), nearest), 1e-9) << to_string(d);
  }
}

// The two blends agree closely on a smooth, gently sloped map and differ
// on bricks, where texels either side of a groove have opposite azimuths
// (blended as vectors they meet near the pole, as angles they keep their
// tilt).
TEST(RenderFilter, VectorAndAngleBlendsAgreeOnSmoothMapsNotOnGrooves) {
  const Scene scene = make_scene(SceneKind::kPlane, 64, 64);
  RenderSettings s = settings(64, 64, Method::kAngular);
  s.sampler = SamplerMode::kTrilinear;
  auto gap = [&](const BumpTexture& bump) {
    s.blend = BlendDomain::kVector;
    const RenderResult v = render(scene, bump, s);
    s.blend = BlendDomain::kAngle;
    return max_difference(v, render(scene, bump, s));
  };
  EXPECT_LT(gap(smooth_map(256, 64, 0.5)), 1e-2);
  const BumpTexture bricks_map = make_bump_texture(
      gradients(bricks(256, 256), Filter::kCentral, Edge::kWrap, 4.0), Edge::kWrap);
  EXPECT_GT(gap(bricks_map), 0.05);
}

// k x k supersampling is the mean of the covered samples of a render k
// times larger.
TEST(RenderFilter, SupersamplingIsTheMeanOfTheLargerRender) {
  const BumpTexture bump = smooth_map(64, 16, 3.0);
  const Scene scene = make_scene(SceneKind::kSphere, 24, 16);
  RenderSettings s = settings(24, 16, Method::kBlinn);
  s.supersample = 3;
  const RenderResult r = render(scene, bump, s);
  const RenderResult big = render(scene, bump, settings(72, 48, Method::kBlinn));
  long long covered = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 24; ++x) {
      double sum = 0.0;
      int n = 0;
      for (int k = 0; k < 9; ++k) {
        if (big.covered.at(3 * x + k % 3, 3 * y + k / 3)) {
          sum += big.image.at(3 * x + k % 3, 3 * y + k / 3);
          ++n;
        }
      }
      ASSERT_EQ(r.covered.at(x, y), n > 0 ? 1 : 0) << x << "," << y;
      if (n > 0) {
        EXPECT_DOUBLE_EQ(r.image.at(x, y), sum / n);
        ++covered;
      }
    }
  }
  EXPECT_GT(covered, 100);
  EXPECT_EQ(r.shaded, big.shaded);
}

TEST(RenderFilter, SupersamplingOutOfRangeIsRefused) {
  const BumpTexture bump = smooth_map(16, 8, 1.0);
  const Scene scene = make_scene(SceneKind::kSphere, 8, 8);
  RenderSettings s = settings(8, 8, Method::kBlinn);
  for (int k : {0, -1, kMaxSupersample + 1}) {
    s.supersample = k;
    EXPECT_THROW(render(scene, bump, s), InputError) << k;
  }
}

}  // namespace
}  // namespace bm::golden
