// glTF bad input: every case gets one line "FILE: <element>: <problem>", and
// none makes the importer read outside its arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "bm/scene/import_scene.hpp"
#include "gltf_fixture.hpp"

namespace bm::scene {
namespace {

using nlohmann::json;
using testing::TempDir;

class GltfErrors : public ::testing::Test {
 protected:
  std::string error(const json& j, const ImportOptions& options = {}) {
    dir_.write("scene.gltf", j.dump());
    return testing::error_of([&] { import_scene(path_, options); });
  }
  // The quad's buffer with `patch` applied to its bytes.
  static std::string buffer_uri(const std::function<void(std::vector<unsigned char>&)>& patch) {
    std::vector<unsigned char> bytes = testing::quad_buffer().data();
    patch(bytes);
    return testing::data_uri("application/octet-stream", bytes);
  }
  std::string at(const std::string& rest) const { return path_ + ": " + rest; }

  TempDir dir_;
  std::string path_ = (dir_.path() / "scene.gltf").string();
  json quad_ = testing::quad_gltf();
};

TEST_F(GltfErrors, MalformedJson) {
  dir_.write("scene.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  ,\n}\n");
  EXPECT_EQ(testing::error_of([&] { import_scene(path_); }),
            at("line 3, column 3: malformed JSON: syntax error while parsing object key - "
               "unexpected ','; expected string literal"));
}

// nlohmann reports a number beyond a double as out_of_range, not as a parse
// error; it is malformed JSON all the same, in a .gltf and in a .glb.
TEST_F(GltfErrors, NumberBeyondDouble) {
  dir_.write("scene.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"scale\":[1e400,1,1]}]}");
  EXPECT_EQ(testing::error_of([&] { import_scene(path_); }),
            at("malformed JSON: number overflow parsing '1e400'"));
  const std::string glb = dir_.write("scene.glb", testing::glb_bytes("[-9e999]", {}));
  EXPECT_EQ(testing::error_of([&] { import_scene(glb); }),
            glb + ": malformed JSON: number overflow parsing '-9e999'");
}

TEST_F(GltfErrors, MissingFiles) {
  EXPECT_EQ(testing::error_of([&] { import_scene((dir_.path() / "none.gltf").string()); }),
            (dir_.path() / "none.gltf").string() + ": file not found or not a regular file");
  json j = quad_;
  j["buffers"][0]["uri"] = "quad.bin";
  EXPECT_EQ(error(j),
            at("buffers[0]: file '" + (dir_.path() / "quad.bin").string() + "' not found"));
  j = quad_;
  j["images"][0]["uri"] = "maps/normal.png";
  EXPECT_EQ(error(j),
            at("images[0]: file '" + (dir_.path() / "maps/normal.png").string() + "' not found"));
}

TEST_F(GltfErrors, PathsOutsideTheScenesFolder) {
  TempDir outside;
  const std::string bin = outside.write("quad.bin", testing::quad_buffer().data());
  json j = quad_;
  j["buffers"][0]["uri"] = bin;
  EXPECT_EQ(error(j), at("buffers[0]: uri '" + bin +
                         "' is an absolute path; files must lie in the scene's folder "
                         "(ImportOptions::allow_outside_paths)"));
  j["buffers"][0]["uri"] = "sub/../../x.bin";
  EXPECT_EQ(error(j), at("buffers[0]: uri 'sub/../../x.bin' leaves the scene's folder "
                         "(ImportOptions::allow_outside_paths)"));
  // A `..` that stays inside is fine.
  dir_.write("data/quad.bin", testing::quad_buffer().data());
  j["buffers"][0]["uri"] = "data/../data/quad.bin";
  EXPECT_EQ(error(j), "");
  // allow_outside_paths lifts the rule.
  ImportOptions options;
  options.allow_outside_paths = true;
  j["buffers"][0]["uri"] = bin;
  EXPECT_EQ(error(j, options), "");
}

TEST_F(GltfErrors, AccessorAndIndexRanges) {
  json j = quad_;
  j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
  EXPECT_EQ(error(j), at("meshes[0].primitives[0]: POSITION names accessor 7, but there are 5 "
                         "accessors"));
  // Index 9 in element 2 of the indices (byte 192 + 2 * 2).
  j = quad_;
  j["buffers"][0]["uri"] = buffer_uri([](auto& b) { b[196] = 9; });
  EXPECT_EQ(error(j), at("accessors[4]: index 9 at element 2 is out of range: "
                         "meshes[0].primitives[0] has 4 vertices"));
  // Five positions need 4 * 12 + 12 = 60 bytes; the bufferView has 48.
  j = quad_;
  j["accessors"][0]["count"] = 5;
  EXPECT_EQ(error(j), at("accessors[0]: needs 60 bytes of bufferViews[0], which has 48 "
                         "(byteOffset 0, count 5, stride 12)"));
  j = quad_;
  j["accessors"][0]["byteOffset"] = 4;
  EXPECT_EQ(error(j), at("accessors[0]: needs 52 bytes of bufferViews[0], which has 48 "
                         "(byteOffset 4, count 4, stride 12)"));
  // The bufferView itself runs past the 204-byte buffer: 48 + 160 = 208.
  j = quad_;
  j["bufferViews"][0]["byteOffset"] = 48;
  j["bufferViews"][0]["byteLength"] = 160;
  EXPECT_EQ(error(j), at("bufferViews[0]: bytes 48 to 48+160 lie beyond the end of buffers[0] "
                         "(204 bytes)"));
  j = quad_;
  j["accessors"][1]["bufferView"] = 9;
  EXPECT_EQ(error(j), at("accessors[1]: bufferView 9 does not exist (5 bufferViews)"));
  j = quad_;
  j["accessors"][0]["type"] = "VEC2";
  EXPECT_EQ(error(j), at("accessors[0]: POSITION of meshes[0].primitives[0] must be VEC3 of "
                         "FLOAT, not VEC2 of FLOAT"));
  j = quad_;
  j["accessors"][1]["count"] = 3;
  EXPECT_EQ(error(j), at("meshes[0].primitives[0]: NORMAL has 3 elements, POSITION 4"));
  j = quad_;
  j["bufferViews"][0]["byteStride"] = 8;
  EXPECT_EQ(error(j), at("bufferViews[0]: byteStride 8 is smaller than an element of "
                         "accessors[0] (12 bytes)"));
}

TEST_F(GltfErrors, NonFinitePositions) {
  json j = quad_;
  // Vertex 1's y (byte 16) is NaN; then vertex 3's x (byte 36) infinite.
  j["buffers"][0]["uri"] = buffer_uri([](auto& b) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&b[16], &nan, 4);
  });
  EXPECT_EQ(error(j), at("accessors[0]: POSITION element 1 is not finite"));
  j["buffers"][0]["uri"] = buffer_uri([](auto& b) {
    const float inf = std::numeric_limits<float>::infinity();
    std::memcpy(&b[36], &inf, 4);
  });
  EXPECT_EQ(error(j), at("accessors[0]: POSITION element 3 is not finite"));
}

TEST_F(GltfErrors, PrimitiveModesAndLimits) {
  json j = quad_;
  j["meshes"][0]["primitives"][0]["mode"] = 7;
  EXPECT_EQ(error(j), at("meshes[0].primitives[0]: mode 7 is not a glTF primitive mode"));
  ImportOptions options;
  options.max_triangles = 1;
  EXPECT_EQ(error(quad_, options),
            at("meshes[0].primitives[0]: the scene would have 2 triangles, over the limit of 1 "
               "(ImportOptions::max_triangles)"));
  options = {};
  options.max_texture_side = 3;
  EXPECT_EQ(error(quad_, options),
            at("materials[0].normalTexture: images[0]: image is 4x4, over the limit of 3 texels "
               "a side (ImportOptions::max_texture_side)"));
}

TEST_F(GltfErrors, MaterialsAndTextures) {
  json j = quad_;
  j["materials"][0]["normalTexture"]["index"] = 5;
  EXPECT_EQ(error(j), at("materials[0].normalTexture: texture 5 does not exist (1 textures)"));
  j = quad_;
  j["meshes"][0]["primitives"][0]["material"] = 3;
  EXPECT_EQ(error(j), at("meshes[0].primitives[0]: material 3 does not exist (1 materials)"));
  j = quad_;
  j["images"][0]["uri"] =
      testing::data_uri("image/png", testing::png_bytes(2, 2, 1, 8, {0, 1, 2, 3}));
  EXPECT_EQ(error(j), at("materials[0].normalTexture: images[0] has 1 channel(s); a normal "
                         "texture must be RGB or RGBA"));
  j = quad_;
  j["samplers"][0]["wrapS"] = 1234;
  EXPECT_EQ(error(j), at("samplers[0]: wrapS 1234 is not REPEAT (10497), CLAMP_TO_EDGE (33071) "
                         "or MIRRORED_REPEAT (33648)"));
  // An embedded image whose bufferView runs past its buffer (tinygltf would
  // read beyond the buffer's end here): 200 + 8 > 204.
  j = quad_;
  j["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 200}, {"byteLength", 8}});
  j["images"][0] = {{"bufferView", 5}, {"mimeType", "image/png"}};
  EXPECT_EQ(error(j), at("bufferViews[5]: bytes 200+8 of image 0 lie beyond the end of "
                         "buffers[0] (204 bytes)"));
}

TEST_F(GltfErrors, NodesAndScenes) {
  json j = quad_;
  j["nodes"][0]["children"] = {1};
  j["nodes"][1]["children"] = {0};
  // Depth first from root 0: 0, its child 1, 1's child 0 again.
  EXPECT_EQ(error(j), at("nodes[0]: is reached twice from the scene's roots (glTF nodes form "
                         "trees: a cycle, or a node with two parents)"));
  j = quad_;
  j["nodes"][0]["children"] = {4};
  EXPECT_EQ(error(j), at("nodes[0]: child 4 does not exist (2 nodes)"));
  j = quad_;
  j["scene"] = 2;
  EXPECT_EQ(error(j), at("scene: scene 2 does not exist (1 scenes)"));
  j = quad_;
  j["nodes"][0]["rotation"] = {0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(error(j), at("nodes[0]: rotation is a zero quaternion"));
  j = quad_;
  j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  EXPECT_EQ(error(j), at("extensionsRequired: extension 'KHR_draco_mesh_compression' is not "
                         "supported"));
}

TEST_F(GltfErrors, BadGlb) {
  const std::string glb =
      dir_.write("scene.glb", std::string("glTX\x02\0\0\0", 8) + std::string(16, '\0'));
  EXPECT_EQ(testing::error_of([&] { import_scene(glb); }),
            glb + ": GLB header: magic is not 'glTF'");
  dir_.write("scene.glb", std::string("glTF\x01\0\0\0", 8) + std::string(16, '\0'));
  EXPECT_EQ(testing::error_of([&] { import_scene(glb); }),
            glb + ": GLB header: version 1 is not 2");
  std::vector<unsigned char> bytes = testing::glb_bytes(quad_.dump(), {});
  bytes[8] = 0xff;  // total length far beyond the file
  bytes[9] = 0xff;
  dir_.write("scene.glb", bytes);
  EXPECT_EQ(testing::error_of([&] { import_scene(glb); }).rfind(glb + ": GLB header: length ", 0),
            0u);
}

}  // namespace
}  // namespace bm::scene
