// The OBJ importer. The input is the .obj; a line "#--mtl--" splits it, and
// what follows is scene.mtl beside it (else there is no scene.mtl, so a
// mtllib naming it is a missing file); in that, a line "#--tex--" starts the
// bytes of the texture t.png. ImportError is the failure.
#include <cstddef>
#include <cstdint>

#include "bm/scene/import_error.hpp"
#include "bm/scene/import_scene.hpp"
#include "fuzz_files.hpp"
#include "scene_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bm::fuzz::SplitText parts = bm::fuzz::split_at(bm::fuzz::as_text(data, size), "#--mtl--\n");
  const bm::fuzz::SplitText material = bm::fuzz::split_at(parts.tail, "#--tex--\n");
  if (parts.found) {
    bm::fuzz::write_input("scene.mtl", material.head);
  } else {
    bm::fuzz::remove_input("scene.mtl");
  }
  if (material.found) {
    bm::fuzz::write_input("t.png", material.tail);
  } else {
    bm::fuzz::remove_input("t.png");
  }
  const std::string path = bm::fuzz::write_input("scene.obj", parts.head);
  try {
    bm::scene::import_scene(path, bm::fuzz::fuzz_import_options());
  } catch (const bm::scene::ImportError&) {
  }
  return 0;
}
