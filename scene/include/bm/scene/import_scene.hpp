#pragma once
// The entry point of scene import: picks the reader by the file's extension
// (case-insensitive): .gltf and .glb (glTF 2.0, gltf_import.hpp), .obj
// (Wavefront OBJ with its MTL files, obj_import.hpp). Any other extension is an
// ImportError naming it.
#include <string>

#include "bm/scene/import_options.hpp"
#include "bm/scene/imported_scene.hpp"

namespace bm::scene {

ImportedScene import_scene(const std::string& path, const ImportOptions& options = {});

}  // namespace bm::scene
