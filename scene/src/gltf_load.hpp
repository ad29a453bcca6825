#pragma once
// Loading a .gltf or .glb into a tinygltf::Model, safely: a check of the JSON
// before tinygltf sees it (well-formed, file references inside the scene's
// folder and present, embedded images inside their buffers, which tinygltf
// does not check), file access only inside the folder, and images kept
// encoded for texture_image.hpp to decode when a material uses them.
#include <tiny_gltf.h>

#include <string>

#include "bm/scene/import_options.hpp"

namespace bm::scene {

// Images in the returned model hold their encoded bytes in Image::image, with
// width = height = -1 (nothing decoded).
tinygltf::Model load_gltf_model(const std::string& path, bool binary, const ImportOptions& options);

}  // namespace bm::scene
