#pragma once
// Reading glTF accessors with every range checked here, not trusted to
// tinygltf: the accessor and bufferView indices, the bufferView inside its
// buffer, the stride, the accessor's last element inside its bufferView,
// component types, finiteness, and index values against the vertex count.
#include <tiny_gltf.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bm::scene {

struct AccessorUse {
  std::string file;
  std::string user;                        // the referencing element, e.g. meshes[0].primitives[1]
  std::string semantic;                    // POSITION, NORMAL, TEXCOORD_0, TANGENT, indices
  int type = 0;                            // TINYGLTF_TYPE_VEC2 / VEC3 / VEC4 / SCALAR
  bool allow_normalized_unsigned = false;  // TEXCOORD: normalized UNSIGNED_BYTE/SHORT too
  std::size_t max_count = 0;               // refuse larger accessors (a memory bound)
};

// Elements as doubles, components beyond `type` zero. Every value finite.
std::vector<std::array<double, 4>> read_float_accessor(const tinygltf::Model& model, int index,
                                                       const AccessorUse& use);

// Index values, each < vertex_count.
std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index,
                                               const AccessorUse& use, std::size_t vertex_count);

// The accessor's element count, after checking the index is in range.
std::size_t accessor_count(const tinygltf::Model& model, int index, const AccessorUse& use);

}  // namespace bm::scene
