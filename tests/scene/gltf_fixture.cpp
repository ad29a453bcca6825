// The glTF quad of the tests (see gltf_fixture.hpp).
#include "gltf_fixture.hpp"

#include "bm/scene/import_error.hpp"

namespace bm::scene::testing {

using nlohmann::json;

std::vector<unsigned char> quad_normal_map_png() {
  std::vector<std::uint16_t> samples;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      samples.push_back(static_cast<std::uint16_t>(40 * x + 10));
      samples.push_back(static_cast<std::uint16_t>(40 * y + 20));
      samples.push_back(255);
    }
  }
  return png_bytes(4, 4, 3, 8, samples);
}

Bytes quad_buffer(const QuadSpec& spec) {
  Bytes b;
  b.f32s({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
  for (int i = 0; i < 4; ++i) b.f32s({0, 0, 1});
  const float u[4] = {0, 1, 1, 0};
  const float v[4] = {1, 1, 0, 0};
  for (int i = 0; i < 4; ++i) b.f32s({spec.mirrored ? 1 - u[i] : u[i], v[i]});
  for (int i = 0; i < 4; ++i) {
    if (spec.mirrored) {
      b.f32s({-1, 0, 0, -1});
    } else {
      b.f32s({1, 0, 0, 1});
    }
  }
  b.u16s({0, 1, 2, 0, 2, 3});
  return b;
}

json quad_gltf(const QuadSpec& spec) {
  const Bytes buffer = quad_buffer(spec);
  json j;
  j["asset"] = {{"version", "2.0"}};
  j["scene"] = 0;
  j["scenes"] = json::array({{{"nodes", {0, 1}}}});
  j["nodes"] = json::array({
      {{"mesh", 0}, {"name", "quad"}},
      {{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}},
  });
  j["cameras"] = json::array(
      {{{"type", "orthographic"},
        {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.5}, {"zfar", 10.0}}}}});
  json attributes = {{"POSITION", 0}};
  if (spec.normals) attributes["NORMAL"] = 1;
  if (spec.uvs) attributes["TEXCOORD_0"] = 2;
  if (spec.tangents) attributes["TANGENT"] = 3;
  j["meshes"] = json::array(
      {{{"primitives",
         json::array({{{"attributes", attributes}, {"indices", 4}, {"material", 0}}})}}});
  json material = {{"name", "bumpy"},
                   {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}};
  if (spec.normal_texture) {
    material["normalTexture"] = {{"index", 0}, {"scale", 0.75}};
    j["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    j["samplers"] = json::array({{{"wrapS", 33071}, {"wrapT", 33648}}});
    j["images"] = json::array({{{"uri", data_uri("image/png", quad_normal_map_png())}}});
  }
  j["materials"] = json::array({material});
  j["buffers"] = json::array({{{"byteLength", buffer.size()},
                               {"uri", data_uri("application/octet-stream", buffer.data())}}});
  j["bufferViews"] = json::array({
      {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
      {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}},
      {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 32}},
      {{"buffer", 0}, {"byteOffset", 128}, {"byteLength", 64}},
      {{"buffer", 0}, {"byteOffset", 192}, {"byteLength", 12}},
  });
  j["accessors"] = json::array({
      {{"bufferView", 0},
       {"componentType", 5126},
       {"count", 4},
       {"type", "VEC3"},
       {"min", {-1.0, -1.0, 0.0}},
       {"max", {1.0, 1.0, 0.0}}},
      {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
      {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC4"}},
      {{"bufferView", 4}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
  });
  return j;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ImportError& e) {
    const std::string message = e.what();
    // Every message is one line.
    if (message.find_first_of("\r\n") != std::string::npos) return "(not one line) " + message;
    return message;
  }
  return "";
}

}  // namespace bm::scene::testing
