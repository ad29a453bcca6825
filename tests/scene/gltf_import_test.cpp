// glTF import: geometry, frames, materials, camera, hierarchy, draws, .glb.
// Expected values are worked out by hand in the comments beside them.
#include "bm/scene/gltf_import.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/camera.hpp"
#include "bm/scene/import_scene.hpp"
#include "gltf_fixture.hpp"

namespace bm::scene {
namespace {

using golden::Vec3;
using nlohmann::json;
using testing::QuadSpec;
using testing::TempDir;

void expect_vec(Vec3 actual, Vec3 expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

ImportedScene import_json(const TempDir& dir, const json& j, const ImportOptions& options = {}) {
  return import_scene(dir.write("scene.gltf", j.dump()), options);
}

TEST(GltfImport, QuadFillingAnOrthographicCamera) {
  TempDir dir;
  const ImportedScene s = import_json(dir, testing::quad_gltf());
  ASSERT_EQ(s.vertices.size(), 4u);
  // No transform on the mesh node: world = file positions and UVs.
  const Vec3 p[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const double u[4] = {0, 1, 1, 0};
  const double v[4] = {1, 1, 0, 0};
  for (int i = 0; i < 4; ++i) {
    const Vertex& vx = s.vertices[static_cast<std::size_t>(i)];
    expect_vec(vx.p, p[i]);
    EXPECT_DOUBLE_EQ(vx.uv.x, u[i]);
    EXPECT_DOUBLE_EQ(vx.uv.y, v[i]);
    expect_vec(vx.n, {0, 0, 1});
    expect_vec(vx.t, {1, 0, 0});  // u grows along +x
    EXPECT_EQ(vx.w, 1.0);
    // b = w n x t = z x x = +y: up the image, where v decreases (v = 1 at y = -1).
    expect_vec(vx.w * golden::cross(vx.n, vx.t), {0, 1, 0});
  }
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (Triangle{0, 2, 3}));
  ASSERT_EQ(s.draws.size(), 1u);
  EXPECT_EQ(s.draws[0].first_triangle, 0);
  EXPECT_EQ(s.draws[0].triangle_count, 2);
  EXPECT_EQ(s.draws[0].material, 0);

  // Camera node at (0, 0, 5) with no rotation: forward -z, up +y.
  ASSERT_TRUE(s.camera.has_value());
  const golden::Camera& c = s.camera->camera;
  expect_vec(c.eye, {0, 0, 5});
  expect_vec(c.target, {0, 0, 4});
  expect_vec(c.up, {0, 1, 0});
  EXPECT_TRUE(c.orthographic);
  EXPECT_EQ(c.half_height, 1.0);
  EXPECT_EQ(s.camera->xmag, 1.0);
  EXPECT_EQ(s.camera->ymag, 1.0);
  EXPECT_EQ(c.near_plane, 0.5);
  EXPECT_EQ(c.far_plane, 10.0);
  EXPECT_EQ(s.camera->node, 1);
  // "Exactly fills": with aspect xmag / ymag = 1 the corners project to clip +-1.
  const golden::ClipVertex top_left = golden::project(c, 1.0, {-1, 1, 0});
  EXPECT_NEAR(top_left.x / top_left.w, -1.0, 1e-12);
  EXPECT_NEAR(top_left.y / top_left.w, 1.0, 1e-12);
  const golden::ClipVertex bottom_right = golden::project(c, 1.0, {1, -1, 0});
  EXPECT_NEAR(bottom_right.x / bottom_right.w, 1.0, 1e-12);
  EXPECT_NEAR(bottom_right.y / bottom_right.w, -1.0, 1e-12);

  // Material: roughness 0.5 -> alpha 0.25 -> 2 / 0.0625 - 2 = 30; metallic 0 -> F0 0.04.
  ASSERT_EQ(s.materials.size(), 1u);
  const SceneMaterial& m = s.materials[0];
  EXPECT_EQ(m.name, "bumpy");
  EXPECT_DOUBLE_EQ(m.shading.shininess, 30.0);
  EXPECT_DOUBLE_EQ(m.shading.specular, 0.04);
  EXPECT_EQ(m.shading.ambient, 0.0);
  EXPECT_FALSE(m.double_sided);
  ASSERT_TRUE(m.bump.has_value());
  const BumpMap& b = *m.bump;
  EXPECT_EQ(b.kind, BumpKind::kNormal);
  EXPECT_EQ(b.scale, 0.75);
  EXPECT_EQ(b.texcoord, 0);
  EXPECT_EQ(b.wrap_s, TextureWrap::kClampToEdge);     // 33071
  EXPECT_EQ(b.wrap_t, TextureWrap::kMirroredRepeat);  // 33648
  EXPECT_EQ(b.source, "images[0]");
  EXPECT_EQ(b.image.width, 4);
  EXPECT_EQ(b.image.height, 4);
  EXPECT_EQ(b.image.channels, 3);
  EXPECT_EQ(b.image.source_bits, 8);
  // Texel (1, 2) = (40 + 10, 80 + 20, 255); row 0 is the top of the image.
  EXPECT_DOUBLE_EQ(b.image.at(1, 2, 0), 50.0 / 255.0);
  EXPECT_DOUBLE_EQ(b.image.at(1, 2, 1), 100.0 / 255.0);
  EXPECT_DOUBLE_EQ(b.image.at(3, 0, 2), 1.0);

  const ImportSummary& sum = s.summary;
  EXPECT_EQ(sum.meshes, 1);
  EXPECT_EQ(sum.primitives, 1);
  EXPECT_EQ(sum.triangles, 2);
  EXPECT_EQ(sum.draws, 1);
  EXPECT_EQ(sum.materials, 1);
  EXPECT_EQ(sum.textures_loaded, 1);
  EXPECT_EQ(sum.primitives_with_computed_normals, 0);
  EXPECT_EQ(sum.primitives_with_generated_tangents, 0);
  EXPECT_EQ(sum.degenerate_triangles, 0);
  // Box [-1, 1]^2 x {0}: centre 0, farthest vertex at sqrt(2).
  expect_vec(sum.bounds_centre, {0, 0, 0});
  EXPECT_DOUBLE_EQ(sum.bounds_radius, std::sqrt(2.0));
}

TEST(GltfImport, MirroredUvsGiveNegativeHandedness) {
  TempDir dir;
  QuadSpec spec;
  spec.mirrored = true;
  const ImportedScene s = import_json(dir, testing::quad_gltf(spec));
  for (const Vertex& v : s.vertices) {
    // u = 1 - x-ish: u grows along -x; the file's TANGENT is (-1, 0, 0, -1).
    expect_vec(v.t, {-1, 0, 0});
    EXPECT_EQ(v.w, -1.0);
    // b = -1 * (z x -x) = -1 * (-y) = +y: still up the image.
    expect_vec(v.w * golden::cross(v.n, v.t), {0, 1, 0});
  }
}

TEST(GltfImport, GeneratedTangentsEqualTheGivenOnes) {
  for (const bool mirrored : {false, true}) {
    TempDir dir;
    QuadSpec given;
    given.mirrored = mirrored;
    QuadSpec generated = given;
    generated.tangents = false;
    const ImportedScene a = import_json(dir, testing::quad_gltf(given));
    const ImportedScene b = import_json(dir, testing::quad_gltf(generated));
    EXPECT_EQ(b.summary.primitives_with_generated_tangents, 1);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
      expect_vec(b.vertices[i].t, a.vertices[i].t, 1e-12);
      EXPECT_EQ(b.vertices[i].w, a.vertices[i].w) << "mirrored " << mirrored;
    }
  }
}

TEST(GltfImport, MissingNormalsBecomeFlatNormals) {
  TempDir dir;
  QuadSpec spec;
  spec.normals = false;
  const ImportedScene s = import_json(dir, testing::quad_gltf(spec));
  // Flat normals unshare the vertices: 2 triangles x 3 corners.
  ASSERT_EQ(s.vertices.size(), 6u);
  for (const Vertex& v : s.vertices) expect_vec(v.n, {0, 0, 1});
  EXPECT_EQ(s.summary.primitives_with_computed_normals, 1);
  EXPECT_EQ(s.triangles[1], (Triangle{3, 4, 5}));
  expect_vec(s.vertices[5].p, {-1, 1, 0});  // triangle (0, 2, 3)'s third corner
}

TEST(GltfImport, NoUvsIsFineWithoutABumpMapAndAnErrorWithOne) {
  TempDir dir;
  QuadSpec spec;
  spec.uvs = false;
  spec.tangents = false;
  spec.normal_texture = false;
  const ImportedScene s = import_json(dir, testing::quad_gltf(spec));
  for (const Vertex& v : s.vertices) {
    // The fallback frame: still orthonormal, w = +1.
    EXPECT_NEAR(golden::dot(v.t, v.n), 0.0, 1e-15);
    EXPECT_NEAR(golden::length(v.t), 1.0, 1e-15);
    EXPECT_EQ(v.w, 1.0);
  }
  EXPECT_EQ(s.summary.primitives_with_generated_tangents, 0);

  spec.normal_texture = true;
  const std::string path = dir.write("scene.gltf", testing::quad_gltf(spec).dump());
  EXPECT_EQ(testing::error_of([&] { import_scene(path); }),
            path +
                ": meshes[0].primitives[0]: its material bumpy has a normal texture on "
                "TEXCOORD_0, but the primitive has no TEXCOORD_0 attribute");
}

// Parent: T (10, 0, 0) * R (90 degrees about z) * S (2); child: matrix
// translating by (0, 1, 0), with a triangle (0,0,0), (1,0,0), (0,1,0).
// World p = T R S (p + (0,1,0)); R takes (x, y) to (-y, x):
//   (0,0,0) -> (0,1,0) -> (0,2,0) -> (-2,0,0) -> (8,0,0)
//   (1,0,0) -> (1,1,0) -> (2,2,0) -> (-2,2,0) -> (8,2,0)
//   (0,1,0) -> (0,2,0) -> (0,4,0) -> (-4,0,0) -> (6,0,0)
// The tangent +x turns into +y; the normal +z stays +z.
json triangle_gltf(const json& nodes, const json& scene_nodes) {
  testing::Bytes b;
  b.f32s({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.f32s({0, 0, 1, 0, 0, 1, 0, 0, 1});
  b.f32s({0, 1, 1, 1, 0, 0});
  b.f32s({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1});
  json j;
  j["asset"] = {{"version", "2.0"}};
  j["scenes"] = json::array({{{"nodes", scene_nodes}}});
  j["nodes"] = nodes;
  j["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes",
                        {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}, {"TANGENT", 3}}}}})}}});
  j["buffers"] = json::array({{{"byteLength", b.size()},
                               {"uri", testing::data_uri("application/octet-stream", b.data())}}});
  j["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                  {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 36}},
                                  {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 24}},
                                  {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 48}}});
  j["accessors"] = json::array({
      {{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
      {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}},
      {{"bufferView", 3}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}},
  });
  return j;
}

TEST(GltfImport, TwoLevelHierarchyOfTrsAndMatrix) {
  TempDir dir;
  const double h = std::sqrt(0.5);  // sin 45 = cos 45
  const json nodes = json::array({
      {{"translation", {10.0, 0.0, 0.0}},
       {"rotation", {0.0, 0.0, h, h}},
       {"scale", {2.0, 2.0, 2.0}},
       {"children", {1}}},
      {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1}}, {"mesh", 0}},
  });
  const ImportedScene s = import_json(dir, triangle_gltf(nodes, {0}));
  ASSERT_EQ(s.vertices.size(), 3u);
  expect_vec(s.vertices[0].p, {8, 0, 0});
  expect_vec(s.vertices[1].p, {8, 2, 0});
  expect_vec(s.vertices[2].p, {6, 0, 0});
  for (const Vertex& v : s.vertices) {
    expect_vec(v.n, {0, 0, 1});
    expect_vec(v.t, {0, 1, 0});
    EXPECT_EQ(v.w, 1.0);
  }
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(s.summary.meshes, 1);
}

TEST(GltfImport, NegativeScaleFlipsWindingAndHandedness) {
  TempDir dir;
  // scale (-1, 1, 1): (1,0,0) -> (-1,0,0). The file's triangle (0, 1, 2) is now
  // clockwise seen from +z, so it comes out as (0, 2, 1); the normal is
  // inverse-transpose diag(-1,1,1) (0,0,1) = (0,0,1); the tangent +x becomes -x
  // and w = 1 * sign(det) = -1, so b = -1 * (z x -x) = +y, the mirror of +y.
  const json nodes = json::array({{{"scale", {-1.0, 1.0, 1.0}}, {"mesh", 0}}});
  const ImportedScene s = import_json(dir, triangle_gltf(nodes, {0}));
  // Vertices are appended in the order the kept triangles first use them, so
  // the flipped triangle (0, 2, 1) reads (0, 1, 2) over the vertices
  // (0,0,0), (0,1,0), (-1,0,0).
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  expect_vec(s.vertices[0].p, {0, 0, 0});
  expect_vec(s.vertices[1].p, {0, 1, 0});
  expect_vec(s.vertices[2].p, {-1, 0, 0});
  const Vertex& a = s.vertices[0];
  const Vertex& b = s.vertices[1];
  const Vertex& c = s.vertices[2];
  // Counter-clockwise seen from +z: (0,1,0) x (-1,0,0) = (0,0,1), along n.
  expect_vec(golden::cross(b.p - a.p, c.p - a.p), {0, 0, 1});
  for (const Vertex& v : s.vertices) {
    expect_vec(v.n, {0, 0, 1});
    expect_vec(v.t, {-1, 0, 0});
    EXPECT_EQ(v.w, -1.0);
  }
}

TEST(GltfImport, NonUniformScaleTransformsNormalsByTheInverseTranspose) {
  TempDir dir;
  // Shading normals (1, 0, 1)/sqrt2 under a node scale (2, 1, 1): the inverse
  // transpose diag(1/2, 1, 1) gives (1/2, 0, 1)/sqrt2, normalized (1, 0, 2)/sqrt5
  // (the matrix itself would give (2, 0, 1)/sqrt5, which is not normal to the
  // stretched surface). Positions: (1, 1, 0) -> (2, 1, 0).
  const float r = static_cast<float>(std::sqrt(0.5));
  testing::Bytes b;
  b.f32s({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
  for (int i = 0; i < 4; ++i) b.f32s({r, 0, r});
  b.f32s({0, 1, 1, 1, 1, 0, 0, 0});
  for (int i = 0; i < 4; ++i) b.f32s({1, 0, 0, 1});
  b.u16s({0, 1, 2, 0, 2, 3});
  json j = testing::quad_gltf();
  j["buffers"][0]["uri"] = testing::data_uri("application/octet-stream", b.data());
  j["nodes"][0]["scale"] = {2.0, 1.0, 1.0};
  const ImportedScene s = import_json(dir, j);
  expect_vec(s.vertices[2].p, {2, 1, 0});
  const double k = 1.0 / std::sqrt(5.0);
  // float(sqrt 0.5) is not exact, but x and z share it, so the ratio is exact.
  for (const Vertex& v : s.vertices) expect_vec(v.n, {k, 0, 2 * k}, 1e-15);
  // The file's tangent +x, scaled to (2, 0, 0), is not orthogonal to that
  // normal; Gram-Schmidt: x - (x.n) n with x.n = 1/sqrt5 gives (1 - 1/5, 0, -2/5)
  // = (4, 0, -2)/5, normalized (2, 0, -1)/sqrt5.
  for (const Vertex& v : s.vertices) {
    expect_vec(v.t, {2 * k, 0, -k}, 1e-15);
    EXPECT_EQ(v.w, 1.0);
  }
}

TEST(GltfImport, TwoMaterialsGiveTwoDraws) {
  TempDir dir;
  json j = testing::quad_gltf();
  // The same quad twice: primitive 0 with material 0, primitive 1 with material 1.
  j["meshes"][0]["primitives"].push_back(j["meshes"][0]["primitives"][0]);
  j["meshes"][0]["primitives"][1]["material"] = 1;
  j["materials"].push_back({{"name", "metal"},
                            {"doubleSided", true},
                            {"pbrMetallicRoughness",
                             {{"baseColorFactor", {0.5, 0.5, 0.5, 1.0}},
                              {"metallicFactor", 1.0},
                              {"roughnessFactor", 1.0}}}});
  const ImportedScene s = import_json(dir, j);
  ASSERT_EQ(s.draws.size(), 2u);
  EXPECT_EQ(s.draws[0].first_triangle, 0);
  EXPECT_EQ(s.draws[0].triangle_count, 2);
  EXPECT_EQ(s.draws[0].material, 0);
  EXPECT_EQ(s.draws[1].first_triangle, 2);
  EXPECT_EQ(s.draws[1].triangle_count, 2);
  EXPECT_EQ(s.draws[1].material, 1);
  EXPECT_EQ(s.triangles[2], (Triangle{4, 5, 6}));  // the second primitive's vertices follow
  // metal: roughness 1 -> alpha 1 -> 2 - 2 = 0, clamped to 1; metallic 1 ->
  // F0 = Y(0.5, 0.5, 0.5) = 0.5 (the weights sum to 1).
  const SceneMaterial& metal = s.materials[1];
  EXPECT_DOUBLE_EQ(metal.shading.shininess, 1.0);
  EXPECT_DOUBLE_EQ(metal.shading.specular, 0.5);
  EXPECT_TRUE(metal.double_sided);
  EXPECT_FALSE(metal.bump.has_value());
  EXPECT_EQ(s.summary.primitives, 2);
  EXPECT_EQ(s.summary.draws, 2);
}

TEST(GltfImport, BlinnPhongMapping) {
  // roughness 0.25 -> alpha 1/16 -> 2 * 256 - 2 = 510; metallic 0.5, white:
  // 0.04 * 0.5 + 0.5 * 1 = 0.52.
  const golden::Material m = blinn_phong_from_metallic_roughness(0.5, 0.25, {1, 1, 1});
  EXPECT_DOUBLE_EQ(m.shininess, 510.0);
  EXPECT_DOUBLE_EQ(m.specular, 0.52);
  // roughness 0: the limit is infinite, clamped to 1024.
  EXPECT_EQ(blinn_phong_from_metallic_roughness(0.0, 0.0, {1, 1, 1}).shininess, 1024.0);
}

TEST(GltfImport, PrimitiveWithoutMaterialGetsTheDefault) {
  TempDir dir;
  json j = testing::quad_gltf();
  j["meshes"][0]["primitives"][0].erase("material");
  const ImportedScene s = import_json(dir, j);
  ASSERT_EQ(s.materials.size(), 2u);  // the file's, then "default"
  EXPECT_EQ(s.materials[1].name, "default");
  EXPECT_EQ(s.draws[0].material, 1);
  // Defaults metallic 1, roughness 1, white: specular 1, shininess 1.
  EXPECT_DOUBLE_EQ(s.materials[1].shading.specular, 1.0);
  EXPECT_DOUBLE_EQ(s.materials[1].shading.shininess, 1.0);
}

TEST(GltfImport, StripsFansPointsLinesAndDegenerateTriangles) {
  TempDir dir;
  json j = testing::quad_gltf();
  json prim = j["meshes"][0]["primitives"][0];
  prim.erase("indices");
  json strip = prim;
  strip["mode"] = 5;  // vertices 0 1 2 3: (0, 1, 2), then (1, 3, 2)
  json fan = prim;
  fan["mode"] = 6;  // (1, 2, 0), (2, 3, 0)
  json points = prim;
  points["mode"] = 0;
  json lines = prim;
  lines["mode"] = 1;
  json degenerate = j["meshes"][0]["primitives"][0];
  j["meshes"][0]["primitives"] = json::array({strip, fan, points, lines, degenerate});
  // Indices 0 1 1 (zero area) and 0 2 3.
  j["buffers"][0] = {{"byteLength", 204},
                     {"uri", testing::data_uri("application/octet-stream", [] {
                        testing::Bytes b = testing::quad_buffer();
                        std::vector<unsigned char> d(b.data().begin(), b.data().end() - 12);
                        testing::Bytes idx;
                        idx.u16s({0, 1, 1, 0, 2, 3});
                        d.insert(d.end(), idx.data().begin(), idx.data().end());
                        return d;
                      }())}};
  const ImportedScene s = import_json(dir, j);
  EXPECT_EQ(s.summary.skipped_point_primitives, 1);
  EXPECT_EQ(s.summary.skipped_line_primitives, 1);
  EXPECT_EQ(s.summary.degenerate_triangles, 1);
  ASSERT_EQ(s.triangles.size(), 5u);
  // Each primitive's vertices are appended in use order: the strip's 0..3 are
  // scene vertices 0..3, the fan's 4..7 (first used: 1, 2, 0, 3).
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (Triangle{1, 3, 2}));
  expect_vec(s.vertices[static_cast<std::size_t>(s.triangles[1][1])].p, {-1, 1, 0});
  expect_vec(s.vertices[static_cast<std::size_t>(s.triangles[2][0])].p, {1, -1, 0});
  expect_vec(s.vertices[static_cast<std::size_t>(s.triangles[2][2])].p, {-1, -1, 0});
  // One draw: every primitive has material 0.
  ASSERT_EQ(s.draws.size(), 1u);
  EXPECT_EQ(s.draws[0].triangle_count, 5);
  EXPECT_EQ(s.summary.primitives, 3);
}

TEST(GltfImport, PerspectiveCameraAndPunctualLights) {
  TempDir dir;
  json j = testing::quad_gltf();
  // Camera rotated 90 degrees about y: -z turns into -x, so it looks down -x.
  const double h = std::sqrt(0.5);
  j["cameras"][0] = {{"type", "perspective"},
                     {"perspective", {{"yfov", 0.5}, {"znear", 0.25}, {"aspectRatio", 1.5}}}};
  j["nodes"][1] = {{"camera", 0}, {"translation", {5.0, 0.0, 0.0}}, {"rotation", {0.0, h, 0.0, h}}};
  j["extensionsUsed"] = {"KHR_lights_punctual"};
  j["extensions"]["KHR_lights_punctual"]["lights"] = json::array({
      {{"type", "directional"}, {"intensity", 3.0}, {"color", {1.0, 0.5, 0.25}}},
      {{"type", "point"}},
      {{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}},
  });
  // Directional light node rotated -90 degrees about x: +z turns into +y, so
  // the light shines down (-y) and v, towards the light, is +y.
  j["nodes"].push_back(
      {{"rotation", {-h, 0.0, 0.0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  j["nodes"].push_back({{"translation", {1.0, 2.0, 3.0}},
                        {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  j["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  j["scenes"][0]["nodes"] = {0, 1, 2, 3, 4};
  const ImportedScene s = import_json(dir, j);
  ASSERT_TRUE(s.camera);
  const golden::Camera& c = s.camera->camera;
  EXPECT_FALSE(c.orthographic);
  expect_vec(c.eye, {5, 0, 0});
  expect_vec(c.target, {4, 0, 0});
  expect_vec(c.up, {0, 1, 0});
  EXPECT_DOUBLE_EQ(c.fov_y_degrees, 0.5 * 180.0 / 3.14159265358979323846);
  EXPECT_EQ(c.near_plane, 0.25);
  // No zfar: 2 * (|eye - centre| + radius) = 2 * (5 + sqrt 2).
  EXPECT_TRUE(s.camera->infinite_far);
  EXPECT_DOUBLE_EQ(c.far_plane, 2.0 * (5.0 + std::sqrt(2.0)));
  ASSERT_TRUE(s.camera->aspect_ratio);
  EXPECT_EQ(*s.camera->aspect_ratio, 1.5);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].light.kind, golden::LightKind::kDirectional);
  expect_vec(s.lights[0].light.v, {0, 1, 0});
  EXPECT_EQ(s.lights[0].intensity, 3.0);
  expect_vec(s.lights[0].color, {1.0, 0.5, 0.25});
  EXPECT_EQ(s.lights[1].light.kind, golden::LightKind::kPoint);
  expect_vec(s.lights[1].light.v, {1, 2, 3});
  EXPECT_EQ(s.summary.skipped_spot_lights, 1);
}

TEST(GltfImport, NoScenesDrawsEveryRootNode) {
  TempDir dir;
  // Node 0 is node 1's child; with no `scenes`, node 1 is the only root, and
  // its translation (0, 0, 1) moves the mesh of node 0 with it.
  json j = testing::quad_gltf();
  j.erase("scene");
  j.erase("scenes");
  j["nodes"][1] = {{"translation", {0.0, 0.0, 1.0}}, {"children", {0}}};
  const ImportedScene s = import_json(dir, j);
  EXPECT_FALSE(s.camera.has_value());
  expect_vec(s.vertices[0].p, {-1, -1, 1});
}

TEST(GltfImport, GlbWithAnEmbeddedImage) {
  TempDir dir;
  // The quad buffer, then the PNG in the same binary chunk, padded to 4.
  testing::Bytes bin = testing::quad_buffer();
  const std::vector<unsigned char> png = testing::quad_normal_map_png();
  std::vector<unsigned char> data = bin.data();
  data.insert(data.end(), png.begin(), png.end());
  json j = testing::quad_gltf();
  j["buffers"][0] = {{"byteLength", data.size()}};
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 204}, {"byteLength", png.size()}});
  j["images"][0] = {{"bufferView", 5}, {"mimeType", "image/png"}};
  const std::string path = dir.write("scene.glb", testing::glb_bytes(j.dump(), data));
  const ImportedScene s = import_scene(path);
  ASSERT_EQ(s.vertices.size(), 4u);
  expect_vec(s.vertices[2].p, {1, 1, 0});
  ASSERT_TRUE(s.materials[0].bump);
  EXPECT_DOUBLE_EQ(s.materials[0].bump->image.at(1, 2, 1), 100.0 / 255.0);
  EXPECT_EQ(s.materials[0].bump->source, "images[0]");
  EXPECT_EQ(s.summary.textures_loaded, 1);
}

TEST(GltfImport, ExternalBufferAndImageFiles) {
  TempDir dir;
  json j = testing::quad_gltf();
  dir.write("data/quad.bin", testing::quad_buffer().data());
  dir.write("data/normal map.png", testing::quad_normal_map_png());
  j["buffers"][0]["uri"] = "data/quad.bin";
  j["images"][0]["uri"] = "data/normal%20map.png";  // a URI: the space is escaped
  const ImportedScene s = import_json(dir, j);
  expect_vec(s.vertices[0].p, {-1, -1, 0});
  ASSERT_TRUE(s.materials[0].bump);
  EXPECT_EQ(s.materials[0].bump->source, "data/normal map.png");
  EXPECT_EQ(s.materials[0].bump->image.width, 4);
}

TEST(GltfImport, SixteenBitNormalMapKeepsItsPrecision) {
  TempDir dir;
  std::vector<std::uint16_t> samples(2 * 2 * 3, 32768);
  samples[0] = 40000;  // texel (0, 0) red
  json j = testing::quad_gltf();
  j["images"][0]["uri"] = testing::data_uri("image/png", testing::png_bytes(2, 2, 3, 16, samples));
  const ImportedScene s = import_json(dir, j);
  const TextureImage& image = s.materials[0].bump->image;
  EXPECT_EQ(image.source_bits, 16);
  EXPECT_DOUBLE_EQ(image.at(0, 0, 0), 40000.0 / 65535.0);
  EXPECT_DOUBLE_EQ(image.at(1, 1, 2), 32768.0 / 65535.0);
}

}  // namespace
}  // namespace bm::scene
