// The glTF importer on a .gltf: the input is the JSON, buffers and images
// embedded as data: URIs or named files. A line "--bin--" splits it, and what
// follows is scene.bin beside it; without one, scene.bin is missing.
// ImportError is the failure.
#include <cstddef>
#include <cstdint>

#include "bm/scene/import_error.hpp"
#include "bm/scene/import_scene.hpp"
#include "fuzz_files.hpp"
#include "scene_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bm::fuzz::SplitText parts =
      bm::fuzz::split_at(bm::fuzz::as_text(data, size), "\n--bin--\n");
  if (parts.found) {
    bm::fuzz::write_input("scene.bin", parts.tail);
  } else {
    bm::fuzz::remove_input("scene.bin");
  }
  const std::string path = bm::fuzz::write_input("scene.gltf", parts.head);
  try {
    bm::scene::import_scene(path, bm::fuzz::fuzz_import_options());
  } catch (const bm::scene::ImportError&) {
  }
  return 0;
}
