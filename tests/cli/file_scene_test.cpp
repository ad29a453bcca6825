// Scene files as scenes of render and simulate: a glTF quad that exactly
// fills an orthographic view draws what the built-in flat scene draws; a
// mirrored mapping flips the bump's x gradient; the datapath and the TLM model
// agree on a file scene; materials become draws; a file's normal map decodes
// as --normal-map does; bad files are one-line errors with no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bm/cli/app.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/golden/error.hpp"

namespace bm::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class FileSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("bm_file_scene_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }

  // Runs bumpsim with the arguments; returns the exit status.
  int bumpsim(const std::vector<std::string>& args) {
    std::vector<const char*> argv{"bumpsim"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    out_.str("");
    err_.str("");
    return run(static_cast<int>(argv.size()), argv.data(), out_, err_);
  }

  fs::path dir_;
  std::ostringstream out_;
  std::ostringstream err_;
};

std::string read_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s : {18, 12, 6, 0}) out += k[(v >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    for (int s : {18, 12, 6}) out += k[(v >> s) & 63];
    out += "=";
  }
  return out;
}

void put_f32(std::string& b, float v) {
  unsigned char raw[4];
  std::memcpy(raw, &v, 4);
  b.append(reinterpret_cast<const char*>(raw), 4);
}

struct QuadSpec {
  int width = 16;  // world units: one per pixel of a width x height image
  int height = 16;
  bool mirrored = false;  // u runs right to left: tangent -x, w = -1
  bool tangents = true;
  bool camera = true;
  double znear = 1.0;
  // One material per half of the quad when two are given: {name, roughness,
  // normal texture uri ("" for none), normal scale}.
  struct Material {
    std::string name;
    double roughness;
    std::string normal_uri;
    double normal_scale;
  };
  std::vector<Material> materials = {{"only", 0.5, "", 1.0}};
};

// The flat scene's quad as glTF: corners (-W/2, -H/2), (W/2, -H/2),
// (-W/2, H/2), (W/2, H/2), triangles (0, 1, 3) and (0, 3, 2) as golden's
// tessellation orders them, UVs in glTF's convention (v down), normal +z, an
// orthographic camera at z = 10 with ymag = H/2 looking down -z.
std::string quad_gltf(const QuadSpec& q) {
  const float w = 0.5f * static_cast<float>(q.width), h = 0.5f * static_cast<float>(q.height);
  const float p[4][3] = {{-w, -h, 0}, {w, -h, 0}, {-w, h, 0}, {w, h, 0}};
  const float golden_uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  std::string b;
  for (const auto& v : p) {
    for (float c : v) put_f32(b, c);
  }
  for (int k = 0; k < 4; ++k) {
    for (float c : {0.f, 0.f, 1.f}) put_f32(b, c);
  }
  for (const auto& uv : golden_uv) {
    put_f32(b, q.mirrored ? 1.f - uv[0] : uv[0]);
    put_f32(b, 1.f - uv[1]);
  }
  const float sign = q.mirrored ? -1.f : 1.f;
  for (int k = 0; k < 4; ++k) {
    for (float c : {sign, 0.f, 0.f, sign}) put_f32(b, c);
  }
  for (std::uint16_t i : {0, 1, 3, 0, 3, 2}) {
    b.push_back(static_cast<char>(i & 0xff));
    b.push_back(static_cast<char>(i >> 8));
  }
  json g;
  g["asset"] = {{"version", "2.0"}};
  g["buffers"] = json::array(
      {{{"byteLength", b.size()}, {"uri", "data:application/octet-stream;base64," + base64(b)}}});
  const int offsets[5] = {0, 48, 96, 128, 192};
  const int lengths[5] = {48, 48, 32, 64, 12};
  for (int k = 0; k < 5; ++k) {
    g["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offsets[k]}, {"byteLength", lengths[k]}});
  }
  g["accessors"] =
      json::array({{{"bufferView", 0},
                    {"componentType", 5126},
                    {"count", 4},
                    {"type", "VEC3"},
                    {"min", {-w, -h, 0}},
                    {"max", {w, h, 0}}},
                   {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                   {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                   {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC4"}},
                   {{"bufferView", 4}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
                   {{"bufferView", 4},
                    {"byteOffset", 0},
                    {"componentType", 5123},
                    {"count", 3},
                    {"type", "SCALAR"}},
                   {{"bufferView", 4},
                    {"byteOffset", 6},
                    {"componentType", 5123},
                    {"count", 3},
                    {"type", "SCALAR"}}});
  json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}};
  if (q.tangents) attributes["TANGENT"] = 3;
  json primitives = json::array();
  if (q.materials.size() == 1) {
    primitives.push_back({{"attributes", attributes}, {"indices", 4}, {"material", 0}});
  } else {
    primitives.push_back({{"attributes", attributes}, {"indices", 5}, {"material", 0}});
    primitives.push_back({{"attributes", attributes}, {"indices", 6}, {"material", 1}});
  }
  g["meshes"] = json::array({{{"primitives", primitives}}});
  for (const QuadSpec::Material& m : q.materials) {
    json jm = {
        {"name", m.name},
        {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", m.roughness}}}};
    if (!m.normal_uri.empty()) {
      const int index = static_cast<int>(g["images"].size());
      g["images"].push_back({{"uri", m.normal_uri}});
      g["textures"].push_back({{"source", index}});
      jm["normalTexture"] = {{"index", index}, {"scale", m.normal_scale}};
    }
    g["materials"].push_back(jm);
  }
  g["nodes"] = json::array({{{"mesh", 0}}});
  if (q.camera) {
    g["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 10}}});
    g["cameras"] = json::array(
        {{{"type", "orthographic"},
          {"orthographic", {{"xmag", w}, {"ymag", h}, {"znear", q.znear}, {"zfar", 20.0}}}}});
    g["scenes"] = json::array({{{"nodes", {0, 1}}}});
  } else {
    g["scenes"] = json::array({{{"nodes", {0}}}});
  }
  g["scene"] = 0;
  return g.dump();
}

// A PGM (P2) of heights h(i, j) = i / 16 (maxval 16): with the central
// difference and --bump-scale 8, F_u = 0.5 per texel away from the left and
// right edges, F_v = 0.
std::string ramp_pgm(int w, int h) {
  std::string s = "P2\n" + std::to_string(w) + " " + std::to_string(h) + "\n16\n";
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) s += std::to_string(i % 17) + (i + 1 < w ? " " : "\n");
  }
  return s;
}

// A PGM with bumps in both directions.
std::string bumpy_pgm(int w, int h) {
  std::string s = "P2\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      s += std::to_string((i * 37 + j * j * 11 + i * j * 5) % 256) + (i + 1 < w ? " " : "\n");
    }
  }
  return s;
}

const char* const kMethods[] = {"blinn", "peercy", "angular"};

TEST_F(FileSceneTest, OrthographicQuadRendersAsTheFlatScene) {
  const std::string map = write("h.pgm", bumpy_pgm(16, 16));
  const std::string quad = write("quad.gltf", quad_gltf({}));
  for (const char* ext : {".pfm", ".png"}) {
    for (const char* lv : {"exact", "interpolated", "renormalized"}) {
      ASSERT_EQ(bumpsim({"render", "--scene", "flat", "--height-map", map, "--light-vector", lv,
                         "--out", path(std::string("flat") + ext)}),
                0)
          << err_.str();
      // The file's material (specular 0.04) gives way to the command line's.
      ASSERT_EQ(bumpsim({"render", "--scene", quad, "--height-map", map, "--size", "16x16",
                         "--light-vector", lv, "--specular", "0", "--shininess", "32", "--out",
                         path(std::string("quad") + ext)}),
                0)
          << err_.str();
      EXPECT_NE(out_.str().find("import " + quad + ": 2 triangles, 1 draw(s), 1 material(s)"),
                std::string::npos)
          << out_.str();
      for (const char* m : kMethods) {
        const std::string a = read_bytes(path(std::string("flat-") + m + ext));
        const std::string b = read_bytes(path(std::string("quad-") + m + ext));
        ASSERT_GT(a.size(), 256u);
        EXPECT_EQ(a, b) << m << " " << lv << " " << ext;
      }
    }
  }
  // Not a trivial image: the bumps shade.
  const golden::Image img = read_pfm(path("quad-blinn.pfm"));
  double lo = 1.0, hi = 0.0;
  for (double v : img.data) {
    lo = std::fmin(lo, v);
    hi = std::fmax(hi, v);
  }
  EXPECT_GT(hi - lo, 0.2);
}

// u mirrored: pixel i shows texel 15 - i and the tangent points to -x, so the
// ramp's F_u = 0.5 tilts the world normal to (+0.5, 0, 1)/|.| instead of
// (-0.5, 0, 1)/|.|. Towards the light (1, 0, 1)/sqrt(2) that is I =
// 1.5/(sqrt(1.25) sqrt(2)) = 3/sqrt(10) against 0.5/(sqrt(1.25) sqrt(2)) =
// 1/sqrt(10). Without TANGENT the importer's generated tangents (w = -1 from
// the mirrored UVs) give the same.
TEST_F(FileSceneTest, MirroredUvsFlipTheXGradientInWorldSpace) {
  const std::string map = write("ramp.pgm", ramp_pgm(16, 16));
  struct Case {
    std::string name;
    QuadSpec spec;
    double expected;
  };
  QuadSpec plain, mirrored, mirrored_untangented;
  mirrored.mirrored = true;
  mirrored_untangented.mirrored = true;
  mirrored_untangented.tangents = false;
  const Case cases[] = {{"plain", plain, 1.0 / std::sqrt(10.0)},
                        {"mirrored", mirrored, 3.0 / std::sqrt(10.0)},
                        {"mirrored_no_tangents", mirrored_untangented, 3.0 / std::sqrt(10.0)}};
  for (const Case& c : cases) {
    const std::string scene = write(c.name + ".gltf", quad_gltf(c.spec));
    ASSERT_EQ(bumpsim({"render", "--scene", scene, "--height-map", map, "--bump-scale", "8",
                       "--edge", "clamp", "--size", "16x16", "--light", "1,0,1", "--specular", "0",
                       "--out", path(c.name + ".pfm")}),
              0)
        << err_.str();
    if (!c.spec.tangents) {
      EXPECT_NE(out_.str().find("tangents generated for 1 of 1"), std::string::npos) << out_.str();
    }
    for (const char* m : kMethods) {
      const golden::Image img = read_pfm(path(c.name + "-" + m + ".pfm"));
      EXPECT_NEAR(img.at(6, 9), c.expected, 1e-6) << c.name << " " << m;
      EXPECT_NEAR(img.at(9, 2), c.expected, 1e-6) << c.name << " " << m;
    }
  }
}

TEST_F(FileSceneTest, FixedRenderAndSimulateAgreeByteForByte) {
  const std::string map = write("h.pgm", bumpy_pgm(32, 32));
  QuadSpec q;
  q.width = 40;
  q.height = 24;
  const std::string scene = write("quad.gltf", quad_gltf(q));
  ASSERT_EQ(bumpsim({"render", "--impl", "fixed", "--scene", scene, "--height-map", map, "--size",
                     "40x24", "--ambient", "0.05", "--out", path("fixed.png")}),
            0)
      << err_.str();
  ASSERT_EQ(bumpsim({"simulate", "--scene", scene, "--height-map", map, "--size", "40x24",
                     "--image", path("sim.png")}),
            0)
      << err_.str();
  EXPECT_NE(out_.str().find("bumpsim simulate: import " + scene), std::string::npos) << out_.str();
  const std::string a = read_bytes(path("fixed.png"));
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, read_bytes(path("sim.png")));
}

TEST_F(FileSceneTest, TwoMaterialsAreTwoDrawsWithTheirShininess) {
  QuadSpec q;
  // roughness r: shininess = 2 / r^4 - 2 (gltf_import.hpp): 0.5 -> 30, 0.25 -> 510.
  q.materials = {{"rough", 0.5, "", 1.0}, {"smooth", 0.25, "", 1.0}};
  const std::string scene = write("two.gltf", quad_gltf(q));
  RenderOptions o;
  o.scene = scene;
  o.ambient = "0.1";
  o.size = "16x16";
  RenderJob job = prepare_render(o);
  ASSERT_EQ(job.scene.parts.size(), 2u);
  EXPECT_EQ(job.scene.parts[0].first_triangle, 0);
  EXPECT_EQ(job.scene.parts[1].first_triangle, 1);
  EXPECT_DOUBLE_EQ(job.scene.parts[0].material.shininess, 30.0);
  EXPECT_DOUBLE_EQ(job.scene.parts[1].material.shininess, 510.0);
  EXPECT_DOUBLE_EQ(job.scene.parts[0].material.specular, 0.04);
  EXPECT_DOUBLE_EQ(job.scene.parts[1].material.ambient, 0.1);
  EXPECT_NE(job.import_summary.find("2 triangles, 2 draw(s), 2 material(s)"), std::string::npos)
      << job.import_summary;
  // --shininess and --specular, given, replace every material's.
  o.shininess = "7";
  o.shininess_given = true;
  o.specular = "0.5";
  o.specular_given = true;
  job = prepare_render(o);
  for (const golden::ScenePart& p : job.scene.parts) {
    EXPECT_DOUBLE_EQ(p.material.shininess, 7.0);
    EXPECT_DOUBLE_EQ(p.material.specular, 0.5);
  }
}

TEST_F(FileSceneTest, MaterialNormalMapDecodesAsTheNormalMapOption) {
  Rgb8Image texels(4, 4);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      texels.at(i, j) = {static_cast<std::uint8_t>(40 * i + 10),
                         static_cast<std::uint8_t>(40 * j + 20), 255};
    }
  }
  write_png(path("n.png"), texels);
  QuadSpec q;
  q.materials = {{"bumpy", 0.5, "n.png", 2.0}};
  const std::string scene = write("quad.gltf", quad_gltf(q));
  RenderOptions from_file;
  from_file.scene = scene;
  const RenderJob a = prepare_render(from_file);
  RenderOptions from_option;
  from_option.scene = "sphere";
  from_option.bump.normal_map = path("n.png");
  from_option.bump.bump_scale = "2";  // the glTF scale 2 multiplies n_x and n_y, so F too
  const RenderJob b = prepare_render(from_option);
  ASSERT_EQ(a.texture.gradients.width, 4);
  ASSERT_EQ(a.texture.gradients.data.size(), b.texture.gradients.data.size());
  for (std::size_t k = 0; k < a.texture.gradients.data.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.texture.gradients.data[k].fu, b.texture.gradients.data[k].fu) << k;
    EXPECT_DOUBLE_EQ(a.texture.gradients.data[k].fv, b.texture.gradients.data[k].fv) << k;
  }
  // Texel (0, 0): red 10 -> n_x = 20/255 - 1, times 2; F_u = -2 n_x / n_z.
  const double nx = 2.0 * 10 / 255.0 - 1.0, nz = 2.0 * 255 / 255.0 - 1.0;
  EXPECT_NEAR(a.texture.gradients.at(0, 0).fu, -2.0 * nx / nz, 1e-12);
  EXPECT_NE(a.import_summary.find("bump of material 'bumpy'"), std::string::npos);
}

// An OBJ material's `bump` gray image gives the heights --height-map reads
// from the same file, and so the same gradients.
TEST_F(FileSceneTest, ObjBumpMapReadsAsTheHeightMapOption) {
  Gray8Image heights(8, 4);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 8; ++i)
      heights.at(i, j) = static_cast<std::uint8_t>((i * 29 + j * 71) % 256);
  }
  write_png(path("h.png"), heights);
  write("quad.mtl", "newmtl rough\nKs 0.2 0.4 0.6\nNs 12\nbump -clamp on h.png\n");
  RenderOptions from_file;
  from_file.scene = write("quad.obj",
                          "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl rough\nf 1/1 2/2 3/3 4/4\n");
  const RenderJob a = prepare_render(from_file);
  RenderOptions from_option;
  from_option.scene = "sphere";
  from_option.bump.height_map = path("h.png");
  from_option.bump.edge = "clamp";
  const RenderJob b = prepare_render(from_option);
  ASSERT_EQ(a.texture.gradients.width, 8);
  ASSERT_EQ(a.texture.gradients.height, 4);
  EXPECT_EQ(a.texture.edge, golden::Edge::kClamp);
  for (std::size_t k = 0; k < a.texture.gradients.data.size(); ++k) {
    EXPECT_EQ(a.texture.gradients.data[k].fu, b.texture.gradients.data[k].fu) << k;
    EXPECT_EQ(a.texture.gradients.data[k].fv, b.texture.gradients.data[k].fv) << k;
  }
  ASSERT_EQ(a.scene.parts.size(), 1u);
  EXPECT_DOUBLE_EQ(a.scene.parts[0].material.specular, 0.4);
  EXPECT_DOUBLE_EQ(a.scene.parts[0].material.shininess, 12.0);
  EXPECT_NE(a.import_summary.find("2 triangles, 1 draw(s)"), std::string::npos) << a.import_summary;
}

TEST_F(FileSceneTest, MoreThanOneBumpMapIsSaidAndTheFirstIsUsed) {
  Rgb8Image flat_normal(2, 2, {128, 128, 255});
  Rgb8Image tilted(2, 2, {200, 128, 255});
  write_png(path("a.png"), flat_normal);
  write_png(path("b.png"), tilted);
  QuadSpec q;
  q.materials = {{"first", 0.5, "a.png", 1.0}, {"second", 0.5, "b.png", 1.0}};
  RenderOptions o;
  o.scene = write("quad.gltf", quad_gltf(q));
  const RenderJob job = prepare_render(o);
  EXPECT_NE(job.import_summary.find("2 distinct bump maps"), std::string::npos)
      << job.import_summary;
  EXPECT_NE(job.bump_description.find("a.png"), std::string::npos) << job.bump_description;
  EXPECT_NEAR(job.texture.gradients.at(1, 1).fu, -(2.0 * 128 / 255.0 - 1.0), 1e-12);
}

TEST_F(FileSceneTest, OrthographicZnearZeroAndTheAutomaticCamera) {
  QuadSpec q;
  q.znear = 0.0;
  RenderOptions o;
  o.scene = write("znear0.gltf", quad_gltf(q));
  RenderJob job = prepare_render(o);
  EXPECT_DOUBLE_EQ(job.scene.camera.near_plane, 20.0 * 1e-6);
  EXPECT_TRUE(job.scene.camera.orthographic);

  // No camera: the bounding sphere (centre 0, radius sqrt(2) * 8) from +z,
  // fov 40 degrees, at d = r / sin(20 degrees).
  q.camera = false;
  o.scene = write("nocamera.gltf", quad_gltf(q));
  job = prepare_render(o);
  const double r = 8.0 * std::sqrt(2.0);
  const double d = r / std::sin(20.0 * 3.14159265358979323846 / 180.0);
  EXPECT_FALSE(job.scene.camera.orthographic);
  EXPECT_NEAR(job.scene.camera.eye.z, d, 1e-9 * d);
  EXPECT_DOUBLE_EQ(job.scene.camera.fov_y_degrees, 40.0);
  EXPECT_NEAR(job.scene.camera.near_plane, 0.5 * (d - r), 1e-9 * d);
  EXPECT_NE(job.import_summary.find("automatic camera"), std::string::npos);
  // The default light: upper left, towards the viewer.
  EXPECT_LT(job.settings.light.v.x, 0.0);
  EXPECT_GT(job.settings.light.v.y, 0.0);
  EXPECT_GT(job.settings.light.v.z, 0.0);
}

// The orthographic camera of a 32 x 16 quad has xmag 16 and ymag 8: without
// --size the image is 1024 x 512, its aspect; a square --size wins and the
// summary says the file's aspect was replaced.
TEST_F(FileSceneTest, TheFileCamerasAspectSetsTheDefaultImageWidth) {
  QuadSpec q;
  q.width = 32;
  RenderOptions o;
  o.scene = write("wide.gltf", quad_gltf(q));
  RenderJob job = prepare_render(o);
  EXPECT_EQ(job.settings.width, 1024);
  EXPECT_EQ(job.settings.height, 512);
  EXPECT_EQ(job.import_summary.find("replaced"), std::string::npos);
  o.size = "16x16";
  job = prepare_render(o);
  EXPECT_EQ(job.settings.width, 16);
  EXPECT_NE(job.import_summary.find("its aspect 2 replaced by the image's 1"), std::string::npos)
      << job.import_summary;
  o.size = "64x32";
  job = prepare_render(o);
  EXPECT_EQ(job.import_summary.find("replaced"), std::string::npos);
}

TEST_F(FileSceneTest, ExtensionsInAnyCaseAreSceneFiles) {
  EXPECT_TRUE(is_scene_file("a/b.GLTF"));
  EXPECT_TRUE(is_scene_file("x.Glb"));
  EXPECT_TRUE(is_scene_file("x.obj"));
  EXPECT_FALSE(is_scene_file(".obj"));
  EXPECT_FALSE(is_scene_file("sphere"));
  EXPECT_FALSE(is_scene_file("x.objx"));
}

TEST_F(FileSceneTest, BadFilesAreOneLineErrorsWithNoOutput) {
  write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  write("empty.obj", "# nothing\n");
  const std::vector<std::vector<std::string>> runs = {
      {"render", "--scene", path("broken.gltf"), "--out", path("r.png")},
      {"render", "--scene", path("missing.glb"), "--out", path("r.png")},
      {"render", "--scene", path("empty.obj"), "--method", "blinn", "--out", path("r.png")},
      {"render", "--impl", "fixed", "--scene", path("broken.gltf"), "--out", path("r.png")},
      {"simulate", "--scene", path("broken.gltf"), "--image", path("r.png"), "--report",
       path("r.json")}};
  for (const auto& args : runs) {
    EXPECT_EQ(bumpsim(args), 1) << args[2] << ": " << err_.str();
    const std::string e = err_.str();
    EXPECT_EQ(e.rfind("bumpsim: error: ", 0), 0u) << e;
    EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
    EXPECT_TRUE(out_.str().empty()) << out_.str();
    for (const char* f : {"r.png", "r-blinn.png", "r-peercy.png", "r-angular.png", "r.json"}) {
      EXPECT_FALSE(fs::exists(path(f))) << f;
    }
  }
  // Not a scene name nor a scene file: bad usage.
  EXPECT_EQ(bumpsim({"render", "--scene", path("x.stl"), "--out", path("r.png")}), 2);
  EXPECT_NE(err_.str().find(".gltf, .glb, .obj"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace bm::cli
