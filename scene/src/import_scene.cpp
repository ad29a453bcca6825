// import_scene: the reader for the file's extension.
#include "bm/scene/import_scene.hpp"

#include <cctype>
#include <filesystem>

#include "bm/scene/gltf_import.hpp"
#include "bm/scene/import_error.hpp"
#include "bm/scene/obj_import.hpp"

namespace bm::scene {

ImportedScene import_scene(const std::string& path, const ImportOptions& options) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".gltf" || extension == ".glb") return import_gltf(path, options);
  if (extension == ".obj") return import_obj(path, options);
  throw ImportError(path, "",
                    extension.empty() ? "no file extension; scenes are .gltf, .glb or .obj"
                                      : "extension '" + one_line(extension, 50) +
                                            "' is not a scene format (.gltf, .glb or .obj)");
}

}  // namespace bm::scene
