// OBJ/MTL import: the v flip, materials from Ns/Ks, map_Bump with -bm,
// computed normals, draws per material, and the line-numbered errors.
#include <gtest/gtest.h>

#include <cmath>

#include "bm/scene/import_scene.hpp"
#include "gltf_fixture.hpp"

namespace bm::scene {
namespace {

using golden::Vec3;
using testing::TempDir;

void expect_vec(Vec3 actual, Vec3 expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

// The glTF test quad again, in OBJ terms: vt (0, 0) is the bottom-left of the
// image in OBJ, so the corner (-1, -1) has vt (0, 0) and must come out with
// the glTF-convention uv (0, 1), exactly as the glTF quad's corner 0.
const char* kQuadObj =
    "# a quad\n"
    "mtllib quad.mtl\n"
    "v -1 -1 0\n"
    "v 1 -1 0\n"
    "v 1 1 0\n"
    "v -1 1 0\n"
    "vt 0 0\n"
    "vt 1 0\n"
    "vt 1 1\n"
    "vt 0 1\n"
    "vn 0 0 1\n"
    "usemtl brick\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n";

const char* kQuadMtl =
    "newmtl brick\n"
    "Ns 50\n"
    "Ks 0.2 0.4 0.6\n"
    "map_Bump -bm 0.5 -clamp on textures/height.png\n";

void write_height_png(const TempDir& dir) {
  // 2x2 gray: 0, 64 / 128, 255 (rows from the top).
  dir.write("textures/height.png", testing::png_bytes(2, 2, 1, 8, {0, 64, 128, 255}));
}

TEST(ObjImport, QuadWithMaterialAndHeightMap) {
  TempDir dir;
  write_height_png(dir);
  dir.write("quad.mtl", kQuadMtl);
  const ImportedScene s = import_scene(dir.write("quad.obj", kQuadObj));
  ASSERT_EQ(s.vertices.size(), 4u);
  // Fan from the first corner: (1 2 3), (1 3 4) -> (0, 1, 2), (0, 2, 3).
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (Triangle{0, 2, 3}));
  const Vec3 p[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  // v' = 1 - v: vt (0,0) (1,0) (1,1) (0,1) -> (0,1) (1,1) (1,0) (0,0).
  const double u[4] = {0, 1, 1, 0};
  const double v[4] = {1, 1, 0, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    expect_vec(s.vertices[i].p, p[i]);
    EXPECT_DOUBLE_EQ(s.vertices[i].uv.x, u[i]);
    EXPECT_DOUBLE_EQ(s.vertices[i].uv.y, v[i]);
    expect_vec(s.vertices[i].n, {0, 0, 1});
    // Generated: u grows along +x, the image's up (OBJ's v) along +y: w = +1.
    expect_vec(s.vertices[i].t, {1, 0, 0});
    EXPECT_EQ(s.vertices[i].w, 1.0);
  }
  ASSERT_EQ(s.materials.size(), 1u);
  const SceneMaterial& m = s.materials[0];
  EXPECT_EQ(m.name, "brick");
  EXPECT_DOUBLE_EQ(m.shading.shininess, 50.0);
  EXPECT_DOUBLE_EQ(m.shading.specular, 0.4);  // (0.2 + 0.4 + 0.6) / 3
  ASSERT_TRUE(m.bump);
  EXPECT_EQ(m.bump->kind, BumpKind::kHeight);
  EXPECT_DOUBLE_EQ(m.bump->scale, 0.5);
  EXPECT_EQ(m.bump->wrap_s, TextureWrap::kClampToEdge);
  EXPECT_EQ(m.bump->wrap_t, TextureWrap::kClampToEdge);
  EXPECT_EQ(m.bump->image.channels, 1);
  EXPECT_DOUBLE_EQ(m.bump->image.at(1, 0, 0), 64.0 / 255.0);
  EXPECT_DOUBLE_EQ(m.bump->image.at(0, 1, 0), 128.0 / 255.0);
  ASSERT_EQ(s.draws.size(), 1u);
  EXPECT_EQ(s.draws[0].triangle_count, 2);
  EXPECT_EQ(s.summary.textures_loaded, 1);
  EXPECT_EQ(s.summary.primitives_with_generated_tangents, 1);
  EXPECT_EQ(s.summary.primitives_with_computed_normals, 0);
  EXPECT_FALSE(s.camera.has_value());
}

TEST(ObjImport, ComputedNormalsTwoMaterialsAndSkippedElements) {
  TempDir dir;
  dir.write("two.mtl",
            "newmtl shiny\nNs 0\nKs 1 1 1\n"
            "newmtl dull\nNs 5000\nKs 0 0 0\n");
  // Two triangles sharing the edge v2-v3: (0,0,0) (1,0,0) (0,1,0) in z = 0,
  // cross product (0,0,1) (twice its area, along +z); and (1,0,0) (0,1,0)
  // (0,0,1) in x + y + z = 1, cross product (-1,1,0) x (-1,0,1) = (1,1,1).
  // The shared v2 and v3 get the sum (1,1,2), normalized /sqrt6.
  const std::string obj =
      "mtllib two.mtl\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 0 1 0\n"
      "v 0 0 1\n"
      "usemtl shiny\n"
      "f 1 2 3\n"
      "usemtl dull\n"
      "f 2 3 4\n"
      "l 1 2\n"
      "p 4\n";
  const ImportedScene s = import_scene(dir.write("two.obj", obj));
  ASSERT_EQ(s.draws.size(), 2u);
  EXPECT_EQ(s.draws[0].material, 0);
  EXPECT_EQ(s.draws[1].material, 1);
  EXPECT_EQ(s.draws[1].first_triangle, 1);
  // Ns 0 -> 1 (clamp), Ns 5000 -> 1024; Ks means 1 and 0.
  EXPECT_EQ(s.materials[0].shading.shininess, 1.0);
  EXPECT_EQ(s.materials[0].shading.specular, 1.0);
  EXPECT_EQ(s.materials[1].shading.shininess, 1024.0);
  EXPECT_EQ(s.materials[1].shading.specular, 0.0);
  const double k = 1.0 / std::sqrt(6.0);
  expect_vec(s.vertices[0].n, {0, 0, 1});      // only in the first face
  expect_vec(s.vertices[1].n, {k, k, 2 * k});  // shared: (1,1,2)/sqrt6
  expect_vec(s.vertices[2].n, {k, k, 2 * k});
  const double r = 1.0 / std::sqrt(3.0);
  expect_vec(s.vertices[5].n, {r, r, r});  // vertex 4, only in the second face
  EXPECT_EQ(s.summary.primitives_with_computed_normals, 2);
  EXPECT_EQ(s.summary.skipped_line_primitives, 1);
  EXPECT_EQ(s.summary.skipped_point_primitives, 1);
  EXPECT_EQ(s.summary.meshes, 1);
  EXPECT_EQ(s.summary.primitives, 2);
  // No UVs and no bump map: the fallback frame.
  for (const Vertex& v : s.vertices) EXPECT_NEAR(golden::dot(v.t, v.n), 0.0, 1e-15);
}

// Files are read in 64 KiB blocks: a scene (and its MTL) whose last lines lie
// past the first block is still read whole.
TEST(ObjImport, FilesLongerThanOneReadBlockAreReadWhole) {
  TempDir dir;
  const std::string padding = "# " + std::string(70000, 'x') + "\n";
  dir.write("long.mtl", padding + "newmtl late\nNs 64\nKs 0.5 0.5 0.5\n");
  const std::string obj = "mtllib long.mtl\n" + padding + "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n" +
                          padding + "usemtl late\nf 1 2 3\nf 2 4 3\n";
  ASSERT_GT(obj.size(), 2u * 65536u);
  const ImportedScene s = import_scene(dir.write("long.obj", obj));
  ASSERT_EQ(s.vertices.size(), 4u);
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (Triangle{1, 3, 2}));
  expect_vec(s.vertices[3].p, {1, 1, 0});
  ASSERT_EQ(s.draws.size(), 1u);
  const SceneMaterial& late = s.materials[static_cast<std::size_t>(s.draws[0].material)];
  EXPECT_EQ(late.name, "late");
  EXPECT_EQ(late.shading.shininess, 64.0);
  EXPECT_EQ(late.shading.specular, 0.5);
}

TEST(ObjImport, TgaNormalMapIsReadTopRowFirst) {
  TempDir dir;
  // An uncompressed 24-bit TGA, 1x2, stored bottom-up (descriptor bit 5 clear),
  // pixels in BGR order: the bottom pixel (10, 20, 30) first, then the top
  // pixel (200, 100, 50). Row 0 of the result is the top of the image.
  std::vector<unsigned char> tga(18, 0);
  tga[2] = 2;   // uncompressed true-colour
  tga[12] = 1;  // width 1
  tga[14] = 2;  // height 2
  tga[16] = 24;
  for (const unsigned char c : {30, 20, 10, 50, 100, 200}) tga.push_back(c);
  dir.write("n.tga", tga);
  dir.write("quad.mtl", "newmtl brick\nnorm -bm 2 n.tga\n");
  const ImportedScene s = import_scene(dir.write("quad.obj", kQuadObj));
  const BumpMap& b = *s.materials[0].bump;
  EXPECT_EQ(b.kind, BumpKind::kNormal);
  EXPECT_EQ(b.image.channels, 3);
  EXPECT_DOUBLE_EQ(b.image.at(0, 0, 0), 200.0 / 255.0);
  EXPECT_DOUBLE_EQ(b.image.at(0, 1, 2), 30.0 / 255.0);
  EXPECT_EQ(b.wrap_s, TextureWrap::kRepeat);  // no -clamp
  EXPECT_EQ(b.scale, 2.0);
}

std::string obj_error(const TempDir& dir, const std::string& obj) {
  const std::string path = dir.write("bad.obj", obj);
  return testing::error_of([&] { import_scene(path); });
}

TEST(ObjImport, LineNumberedErrors) {
  TempDir dir;
  const std::string path = (dir.path() / "bad.obj").string();
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nv 1 x 0\n"), path + ": line 2: 'x' is not a number");
  EXPECT_EQ(obj_error(dir, "v nan 0 0\n"), path + ": line 1: 'v' has a value that is not finite");
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
            path + ": line 4: vertex index 9 is out of range: the file has 3");
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nf -1 -2 -3\n"),
            path + ": line 2: vertex index -2 is out of range: 1 defined before this line");
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nv 1 0 0\nf 1 2\n"),
            path + ": line 3: a face needs at least 3 corners");
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nf 1/a 1 1\n"),
            path + ": line 2: face corner '1/a': 'a' is not an integer");
  EXPECT_EQ(obj_error(dir, "v 0 0 0\nf 0 1 1\n"),
            path + ": line 2: vertex index 0 (OBJ indices start at 1)");
  EXPECT_EQ(obj_error(dir, "vn 0 0 0\n"), path + ": line 1: normal has zero length");
  EXPECT_EQ(
      obj_error(dir, "mtllib none.mtl\n"),
      path + ": mtllib 'none.mtl': file '" + (dir.path() / "none.mtl").string() + "' not found");
  EXPECT_EQ(obj_error(dir, "mtllib ../up.mtl\n"),
            path +
                ": mtllib '../up.mtl': mtllib '../up.mtl' leaves the scene's folder "
                "(ImportOptions::allow_outside_paths)");
}

TEST(ObjImport, BumpMapErrors) {
  TempDir dir;
  const std::string mtl_path = (dir.path() / "quad.mtl").string();
  // Missing texture file.
  dir.write("quad.mtl", kQuadMtl);
  const std::string obj_path = dir.write("quad.obj", kQuadObj);
  EXPECT_EQ(testing::error_of([&] { import_scene(obj_path); }),
            mtl_path + ": newmtl brick: map_Bump: file '" +
                (dir.path() / "textures/height.png").string() + "' not found");
  // A face without vt under a material with a bump map: line 13 is the f line.
  write_height_png(dir);
  std::string obj = kQuadObj;
  obj.replace(obj.find("f 1/1/1 2/2/1 3/3/1 4/4/1"), 25, "f 1//1 2//1 3//1 4//1");
  const std::string no_uv = dir.write("no_uv.obj", obj);
  EXPECT_EQ(testing::error_of([&] { import_scene(no_uv); }),
            no_uv +
                ": line 13: the face has no texture coordinates, but its material brick "
                "has a bump map");
  // `norm` must be RGB: the gray height map is refused.
  dir.write("quad.mtl", "newmtl brick\nnorm textures/height.png\n");
  EXPECT_EQ(testing::error_of([&] { import_scene(obj_path); }),
            mtl_path +
                ": newmtl brick: norm: 'textures/height.png' has 1 channel(s); a normal "
                "map must be RGB or RGBA");
  // Not an image at all.
  dir.write("textures/height.png", std::string("not a png"));
  dir.write("quad.mtl", kQuadMtl);
  const std::string message = testing::error_of([&] { import_scene(obj_path); });
  EXPECT_EQ(message.rfind(mtl_path + ": newmtl brick: map_Bump 'textures/height.png': not a "
                                     "PNG, JPEG or TGA image stb can read (",
                          0),
            0u)
      << message;
}

}  // namespace
}  // namespace bm::scene
