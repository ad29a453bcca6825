#pragma once
// The glTF files of the tests, built as JSON so each test can change one
// thing: a 2x2 quad in the z = 0 plane, facing +z, with a 4x4 RGB normal map
// embedded as a data: URI and an orthographic camera that it exactly fills.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene_test_files.hpp"

namespace bm::scene::testing {

struct QuadSpec {
  bool mirrored = false;  // u runs right to left (tangent -x, w = -1)
  bool normals = true;
  bool uvs = true;
  bool tangents = true;
  bool normal_texture = true;
};

// Vertex i of the quad, counter-clockwise seen from +z:
//   0 (-1,-1,0) uv (0,1)   1 (1,-1,0) uv (1,1)   2 (1,1,0) uv (1,0)   3 (-1,1,0) uv (0,0)
// (u mirrored: 1 - u). Triangles (0,1,2) and (0,2,3). The camera node sits at
// (0, 0, 5), looking down -z, orthographic with xmag = ymag = 1, znear 0.5, zfar 10.
nlohmann::json quad_gltf(const QuadSpec& spec = {});

// The buffer of quad_gltf: positions, normals, uvs, tangents (48 + 48 + 32 +
// 64 bytes) and six unsigned-short indices (12 bytes).
Bytes quad_buffer(const QuadSpec& spec = {});

// The normal map: texel (x, y) = (40x + 10, 40y + 20, 255).
std::vector<unsigned char> quad_normal_map_png();

// Calls f and returns the ImportError's message ("" when there is none),
// prefixed with "(not one line) " if it has a line break.
std::string error_of(const std::function<void()>& f);

}  // namespace bm::scene::testing
