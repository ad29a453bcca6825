#pragma once
// glTF materials into SceneMaterial: the Blinn-Phong mapping of
// pbrMetallicRoughness and the normal texture with its sampler and image.
#include <tiny_gltf.h>

#include <map>
#include <string>

#include "bm/scene/import_options.hpp"
#include "bm/scene/imported_scene.hpp"

namespace bm::scene {

class GltfMaterialReader {
 public:
  GltfMaterialReader(const tinygltf::Model& model, const std::string& file,
                     const ImportOptions& options)
      : model_(model), file_(file), options_(options) {}

  SceneMaterial read(int index);
  // The material of primitives that name none.
  static SceneMaterial default_material();
  int textures_loaded() const { return static_cast<int>(decoded_.size()); }

 private:
  BumpMap read_normal_texture(const tinygltf::NormalTextureInfo& info, const std::string& element);
  const TextureImage& decoded_image(int image_index, const std::string& element);

  const tinygltf::Model& model_;
  std::string file_;
  ImportOptions options_;
  std::map<int, TextureImage> decoded_;
};

}  // namespace bm::scene
