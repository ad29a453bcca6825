// Meshes without a parametric surface (a scene file's): Blinn on the
// triangles' own P_u and P_v, the file's tangents in the vertex frames, and
// mirrored texture mappings.
#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/frame.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"

namespace bm::golden {
namespace {

constexpr Method kMethods[] = {Method::kBlinn, Method::kPeercy, Method::kAngular};
constexpr LightVector kTreatments[] = {LightVector::kExact, LightVector::kInterpolated,
                                       LightVector::kRenormalized};
constexpr int kSide = 16;

// The flat scene's quad as a scene file gives it: no surface; with tangents
// t = +x, w = +1 (or, mirrored, u = 1 - u, t = -x, w = -1) unless without.
Scene flat_as_file(bool mirrored, bool with_tangents) {
  Scene s = make_scene(SceneKind::kFlat, kSide, kSide);
  s.kind = SceneKind::kFile;
  s.mesh.surface.reset();
  for (MeshVertex& v : s.mesh.vertices) {
    if (mirrored) v.uv.x = 1.0 - v.uv.x;
    if (with_tangents) {
      s.mesh.tangents.push_back({{mirrored ? -1.0 : 1.0, 0.0, 0.0}, mirrored ? -1.0 : 1.0});
    }
  }
  return s;
}

// h(i, j) = i / 16: with the central difference and scale 8, F_u = 0.5 per
// texel away from the left and right edges, F_v = 0.
BumpTexture ramp_texture() {
  HeightMap h(kSide, kSide);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) h.at(i, j) = static_cast<double>(i) / kSide;
  }
  return make_bump_texture(gradients(h, Filter::kCentral, Edge::kClamp, 8.0), Edge::kClamp);
}

BumpTexture bricks_texture() {
  const HeightMap h = *builtin_height_map("bricks", kSide, kSide);
  return make_bump_texture(gradients(h, Filter::kCentral, Edge::kWrap, 4.0), Edge::kWrap);
}

RenderSettings settings(Method m, LightVector lv, Vec3 towards_light) {
  RenderSettings s;
  s.method = m;
  s.light_vector = lv;
  s.width = kSide;
  s.height = kSide;
  s.light = directional_light(towards_light);
  s.material = {0.0, 0.3, 16.0};
  return s;
}

TEST(MeshArea, IsTheSumOfTheTriangles) {
  EXPECT_DOUBLE_EQ(mesh_area(make_scene(SceneKind::kFlat, 12, 5).mesh), 60.0);
  // A tessellated sphere of radius 1.5 is inscribed: a little under 4 pi r^2.
  const double sphere = mesh_area(make_scene(SceneKind::kSphere, 8, 8).mesh);
  EXPECT_LT(sphere, 4.0 * 3.14159265358979 * 2.25);
  EXPECT_GT(sphere, 0.99 * 4.0 * 3.14159265358979 * 2.25);
}

TEST(VertexFrames, UseTheMeshTangentsAndTheirHandedness) {
  Mesh m = make_scene(SceneKind::kFlat, 4, 4).mesh;
  m.tangents.assign(m.vertices.size(), {{0.0, 1.0, 0.0}, -1.0});
  const std::vector<Frame> frames = vertex_frames(m);
  ASSERT_EQ(frames.size(), m.vertices.size());
  for (const Frame& f : frames) {
    EXPECT_EQ(f.t.y, 1.0);
    // b = w (n x t) = -(z x y) = +x
    EXPECT_DOUBLE_EQ(f.b.x, 1.0);
    EXPECT_DOUBLE_EQ(f.n.z, 1.0);
  }
  m.tangents.pop_back();
  EXPECT_THROW(vertex_frames(m), InputError);
}

TEST(MakeScene, RefusesTheFileKind) {
  EXPECT_THROW(make_scene(SceneKind::kFile, 8, 8), InputError);
  EXPECT_EQ(to_string(SceneKind::kFile), "file");
}

// The quad without its surface is the same plane: every method and light
// treatment renders what the parametric flat scene renders.
TEST(MeshScene, FlatQuadWithoutSurfaceRendersAsFlat) {
  const BumpTexture bump = bricks_texture();
  const Scene flat = make_scene(SceneKind::kFlat, kSide, kSide);
  for (bool with_tangents : {true, false}) {
    const Scene file = flat_as_file(false, with_tangents);
    for (Method m : kMethods) {
      for (LightVector lv : kTreatments) {
        const RenderSettings s = settings(m, lv, {-1, 1, 1});
        const RenderResult a = render(flat, bump, s);
        const RenderResult b = render(file, bump, s);
        ASSERT_EQ(b.shaded, kSide * kSide);
        for (std::size_t k = 0; k < a.image.data.size(); ++k) {
          ASSERT_NEAR(a.image.data[k], b.image.data[k], 1e-12)
              << to_string(m) << " " << to_string(lv) << " pixel " << k;
        }
      }
    }
  }
}

// UVs over [0, 2]^2 repeat the texture 2 x 2 times, so an 8 x 8 map tiled
// over the quad shows what the 16 x 16 map of the same texels, tiled,
// shows; one texel still spans one world unit, and Blinn's displacement per
// texel keeps its size: UV area 4 (the texel size is sqrt(256 / (4 * 64)) = 1).
TEST(MeshScene, RepeatedUvsKeepBlinnsTexelSize) {
  Scene tiled = flat_as_file(false, true);
  for (MeshVertex& v : tiled.mesh.vertices) v.uv = 2.0 * v.uv;
  EXPECT_DOUBLE_EQ(mesh_uv_area(tiled.mesh), 4.0);
  EXPECT_DOUBLE_EQ(mesh_uv_area(flat_as_file(false, true).mesh), 1.0);
  const HeightMap small = *builtin_height_map("bricks", kSide / 2, kSide / 2);
  HeightMap big(kSide, kSide);
  for (int j = 0; j < kSide; ++j) {
    for (int i = 0; i < kSide; ++i) big.at(i, j) = small.at(i % (kSide / 2), j % (kSide / 2));
  }
  const BumpTexture small_bump =
      make_bump_texture(gradients(small, Filter::kCentral, Edge::kWrap, 4.0), Edge::kWrap);
  const BumpTexture big_bump =
      make_bump_texture(gradients(big, Filter::kCentral, Edge::kWrap, 4.0), Edge::kWrap);
  const Scene once = flat_as_file(false, true);
  for (Method m : kMethods) {
    const RenderSettings s = settings(m, LightVector::kExact, {-1, 1, 1});
    const RenderResult a = render(tiled, small_bump, s);
    const RenderResult b = render(once, big_bump, s);
    for (std::size_t k = 0; k < a.image.data.size(); ++k) {
      ASSERT_NEAR(a.image.data[k], b.image.data[k], 1e-12) << to_string(m) << " pixel " << k;
    }
  }
}

// u mirrored: texel i shows at pixel 15 - i and +u points to -x, so the
// bump's x gradient flips sign in world space. With the ramp (F_u = 0.5) the
// world normal is (+0.5, 0, 1)/|.| instead of (-0.5, 0, 1)/|.|; towards the
// light (1, 0, 1)/sqrt(2), I = 1.5 / (sqrt(1.25) sqrt(2)) = 3/sqrt(10)
// mirrored and 0.5 / (sqrt(1.25) sqrt(2)) = 1/sqrt(10) not.
TEST(MeshScene, MirroredMappingFlipsTheXGradientInWorldSpace) {
  const BumpTexture bump = ramp_texture();
  for (bool with_tangents : {true, false}) {
    const Scene mirrored = flat_as_file(true, with_tangents);
    const Scene plain = flat_as_file(false, with_tangents);
    for (Method m : kMethods) {
      for (LightVector lv : kTreatments) {
        RenderSettings s = settings(m, lv, {1, 0, 1});
        s.material = {};
        const RenderResult a = render(mirrored, bump, s);
        const RenderResult b = render(plain, bump, s);
        EXPECT_NEAR(a.image.at(6, 9), 3.0 / std::sqrt(10.0), 1e-12) << to_string(m);
        EXPECT_NEAR(b.image.at(6, 9), 1.0 / std::sqrt(10.0), 1e-12) << to_string(m);
      }
    }
  }
}

// In general: the mirrored quad lit from (x, y, z) is the flat scene lit
// from (-x, y, z), mirrored left to right, pixel for pixel.
TEST(MeshScene, MirroredQuadIsTheMirrorImageOfFlat) {
  const BumpTexture bump = bricks_texture();
  const Scene flat = make_scene(SceneKind::kFlat, kSide, kSide);
  const Scene mirrored = flat_as_file(true, true);
  for (Method m : kMethods) {
    const RenderResult a = render(mirrored, bump, settings(m, LightVector::kExact, {-1, 0.5, 1}));
    const RenderResult b = render(flat, bump, settings(m, LightVector::kExact, {1, 0.5, 1}));
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i) {
        ASSERT_NEAR(a.image.at(i, j), b.image.at(kSide - 1 - i, j), 1e-12)
            << to_string(m) << " (" << i << ", " << j << ")";
      }
    }
  }
}

// A triangle with no UV area has no P_u, P_v: it is shaded with its
// interpolated normal, unperturbed, by Blinn and by the exact treatment.
TEST(MeshScene, TrianglesWithoutUvAreaShadeUnperturbed) {
  Scene s = flat_as_file(false, true);
  for (MeshVertex& v : s.mesh.vertices) v.uv = {0.25, 0.75};
  const BumpTexture bump = ramp_texture();
  RenderSettings rs = settings(Method::kBlinn, LightVector::kExact, {1, 0, 1});
  rs.material = {};
  const RenderResult r = render(s, bump, rs);
  EXPECT_NEAR(r.image.at(3, 3), 1.0 / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace bm::golden
