#pragma once
// What an import may do and how much it may allocate. The limits bound the
// memory a hostile file can make the importer take; going over one is an
// ImportError that names the limit, never a truncated scene.
#include <cstdint>

namespace bm::scene {

struct ImportOptions {
  // Triangles kept after import (points, lines and degenerate triangles are not
  // counted), over the whole scene. A glTF accessor of more than 3 x
  // max_triangles elements is refused too, before anything is allocated for it.
  std::int64_t max_triangles = 16'000'000;
  // Width and height of every decoded texture image, in texels.
  int max_texture_side = 16384;
  // Files referenced by the scene (buffers, images, the .mtl, textures) must lie
  // in the scene file's folder or below it: no absolute paths, no `..` that
  // climbs above it, no symbolic link that leads out of it. true lifts this.
  bool allow_outside_paths = false;
};

}  // namespace bm::scene
