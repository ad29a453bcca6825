// The fragment stream's depth test (early, late, none), the overdraw it
// reports, and double-sided draws: back faces drawn and shaded as the
// surface's other side.
#include <gtest/gtest.h>

#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"

namespace bm::golden {
namespace {

constexpr int kSide = 16;
constexpr Method kMethods[] = {Method::kBlinn, Method::kPeercy, Method::kAngular};

// The flat scene's quad (16 x 16 world units, one pixel each, at z = 0),
// drawn under the default ambient `a` as its own part.
Scene quad_scene(double ambient) {
  Scene s = make_scene(SceneKind::kFlat, kSide, kSide);
  s.kind = SceneKind::kFile;
  s.mesh.surface.reset();
  s.parts = {{0, {ambient, 0.0, 8.0}}};
  return s;
}

// Two quads: A at z = 0 covering the whole view, B at z = 1 (nearer the
// camera at z = 10) shifted right by 8, so that it covers the right half.
// b_first draws B before A. Each has its own ambient, so the image tells
// which one a pixel shows.
Scene overlapping(bool b_first) {
  const Scene a = quad_scene(0.2);
  Mesh b = a.mesh;
  for (MeshVertex& v : b.vertices) v.p = v.p + Vec3{8.0, 0.0, 1.0};
  const Mesh& first = b_first ? b : a.mesh;
  const Mesh& second = b_first ? a.mesh : b;
  Scene s = a;
  s.mesh = first;
  const int offset = static_cast<int>(first.vertices.size());
  s.mesh.vertices.insert(s.mesh.vertices.end(), second.vertices.begin(), second.vertices.end());
  for (auto tri : second.triangles) {
    for (int& k : tri) k += offset;
    s.mesh.triangles.push_back(tri);
  }
  const Material ma{0.2, 0.0, 8.0}, mb{0.6, 0.0, 8.0};
  s.parts = {{0, b_first ? mb : ma},
             {static_cast<int>(first.triangles.size()), b_first ? ma : mb}};
  return s;
}

BumpTexture flat_texture() {
  return make_bump_texture(GradientMap(kSide, kSide), Edge::kClamp);
}

RenderSettings settings(Method m, DepthTest d) {
  RenderSettings s;
  s.method = m;
  s.depth = d;
  s.width = kSide;
  s.height = kSide;
  s.light = directional_light({0.0, 0.0, 1.0});  // n.l = 1 on both quads
  return s;
}

// Every pixel of A shows ambient 0.2 + 1; B's right half 0.6 + 1.
double expected(int x, bool b_wins) { return (x >= kSide / 2 && b_wins) ? 1.6 : 1.2; }

TEST(DepthTest, EarlyShadesOnlyTheNearestFragmentOfEachPixel) {
  for (bool b_first : {false, true}) {
    const RenderResult r =
        render(overlapping(b_first), flat_texture(), settings(Method::kPeercy, DepthTest::kEarly));
    EXPECT_EQ(r.raster.fragments, 256 + 128);
    EXPECT_EQ(r.raster.shaded, 256);
    EXPECT_EQ(r.shaded, 256);
    EXPECT_EQ(r.raster.written, 256);
    EXPECT_EQ(r.raster.covered, 256);
    EXPECT_DOUBLE_EQ(overdraw(r.raster), 1.0);
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        EXPECT_DOUBLE_EQ(r.image.at(x, y), expected(x, true)) << x << "," << y;
      }
    }
  }
}

TEST(DepthTest, LateShadesEveryFragmentAndWritesTheNearest) {
  for (bool b_first : {false, true}) {
    const RenderResult early =
        render(overlapping(b_first), flat_texture(), settings(Method::kPeercy, DepthTest::kEarly));
    const RenderResult late =
        render(overlapping(b_first), flat_texture(), settings(Method::kPeercy, DepthTest::kLate));
    EXPECT_EQ(late.raster.shaded, 384);
    EXPECT_EQ(late.raster.covered, 256);
    EXPECT_DOUBLE_EQ(overdraw(late.raster), 1.5);
    // A drawn first: every fragment passes at its time. B first: A's 128
    // behind it fail after shading.
    EXPECT_EQ(late.raster.written, b_first ? 256 : 384);
    EXPECT_EQ(late.image.data, early.image.data);
  }
}

TEST(DepthTest, NoneWritesTheLastFragmentDrawn) {
  for (bool b_first : {false, true}) {
    const RenderResult r =
        render(overlapping(b_first), flat_texture(), settings(Method::kAngular, DepthTest::kNone));
    EXPECT_EQ(r.raster.shaded, 384);
    EXPECT_EQ(r.raster.written, 384);
    EXPECT_EQ(r.raster.covered, 256);
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        EXPECT_NEAR(r.image.at(x, y), expected(x, !b_first), 1e-12) << x << "," << y;
      }
    }
  }
}

TEST(DepthTest, NamesRoundTrip) {
  for (DepthTest d : {DepthTest::kEarly, DepthTest::kLate, DepthTest::kNone}) {
    EXPECT_EQ(parse_depth_test(to_string(d)), d);
  }
  EXPECT_FALSE(parse_depth_test("Early").has_value());
}

TEST(BackSide, ReversesEveryAxis) {
  const Frame f{{1, 0, 0}, {0, 0.6, 0.8}, {0, -0.8, 0.6}};
  const Frame b = back_side(f);
  EXPECT_EQ(b.t.x, -1.0);
  EXPECT_EQ(b.b.y, -0.6);
  EXPECT_EQ(b.b.z, -0.8);
  EXPECT_EQ(b.n.y, 0.8);
  EXPECT_EQ(b.n.z, -0.6);
}

// h(i, j) = i / 16 with the central difference and scale 8: F_u = 0.5 away
// from the left and right edges, so the front's n' is along (-0.5, 0, 1).
BumpTexture ramp_texture() {
  HeightMap h(kSide, kSide);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) h.at(i, j) = static_cast<double>(i) / kSide;
  }
  return make_bump_texture(gradients(h, Filter::kCentral, Edge::kClamp, 8.0), Edge::kClamp);
}

Scene seen_from_behind(bool double_sided) {
  Scene s = quad_scene(0.1);
  s.mesh.surface = make_scene(SceneKind::kFlat, kSide, kSide).mesh.surface;
  s.camera.eye = {0.0, 0.0, -10.0};
  s.parts[0].double_sided = double_sided;
  s.parts[0].material.specular = 0.4;
  return s;
}

TEST(DoubleSided, BackFacesAreCulledUnlessTheDrawIsDoubleSided) {
  RenderSettings s = settings(Method::kPeercy, DepthTest::kEarly);
  const RenderResult culled = render(seen_from_behind(false), ramp_texture(), s);
  EXPECT_EQ(culled.raster.culled, 2);
  EXPECT_EQ(culled.raster.shaded, 0);
  EXPECT_DOUBLE_EQ(overdraw(culled.raster), 0.0);
  const RenderResult drawn = render(seen_from_behind(true), ramp_texture(), s);
  EXPECT_EQ(drawn.raster.culled, 0);
  EXPECT_EQ(drawn.raster.back_faces, 2);
  EXPECT_EQ(drawn.raster.shaded, kSide * kSide);
}

// Seen from behind, the quad is the front view turned 180 degrees about y:
// pixel x shows what the front shows at 15 - x, with the light, the eye and
// the bumped normal all turned with it. So the back view lit along
// (0.5, 0, -1), towards the viewer behind, equals the front view lit along
// (-0.5, 0, 1), mirrored: n'.l is 1 in both away from the edges.
TEST(DoubleSided, TheBackShadesAsTheFrontTurnedAround) {
  for (Method m : kMethods) {
    for (LightVector lv :
         {LightVector::kExact, LightVector::kInterpolated, LightVector::kRenormalized}) {
      RenderSettings s = settings(m, DepthTest::kEarly);
      s.light_vector = lv;
      Scene front = seen_from_behind(true);
      front.camera.eye = {0.0, 0.0, 10.0};
      s.light = directional_light({-0.5, 0.0, 1.0});
      const RenderResult f = render(front, ramp_texture(), s);
      s.light = directional_light({0.5, 0.0, -1.0});
      const RenderResult b = render(seen_from_behind(true), ramp_texture(), s);
      ASSERT_EQ(b.raster.shaded, kSide * kSide);
      for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
          EXPECT_NEAR(b.image.at(x, y), f.image.at(kSide - 1 - x, y), 1e-9)
              << to_string(m) << " " << to_string(lv) << " at " << x << "," << y;
        }
      }
      // Away from the clamped edges n'.l = 1: ambient + 1 + specular.
      EXPECT_GT(b.image.at(kSide / 2, kSide / 2), 1.1 - 1e-9) << to_string(m);
    }
  }
}

}  // namespace
}  // namespace bm::golden
