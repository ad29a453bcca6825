// The glTF importer on a binary .glb (header, JSON chunk, BIN chunk).
// ImportError is the failure.
#include <cstddef>
#include <cstdint>

#include "bm/scene/import_error.hpp"
#include "bm/scene/import_scene.hpp"
#include "fuzz_files.hpp"
#include "scene_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bm::fuzz::write_input("scene.glb", bm::fuzz::as_text(data, size));
  try {
    bm::scene::import_scene(path, bm::fuzz::fuzz_import_options());
  } catch (const bm::scene::ImportError&) {
  }
  return 0;
}
