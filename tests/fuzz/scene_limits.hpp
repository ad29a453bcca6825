#pragma once
// The import limits of the scene harnesses: far below the defaults, so that an
// input which makes the importer allocate more than the limits allow shows up
// as an out-of-memory finding, and legitimate large scenes do not.
#include "bm/scene/import_options.hpp"

namespace bm::fuzz {

inline scene::ImportOptions fuzz_import_options() {
  scene::ImportOptions options;
  options.max_triangles = 100000;
  options.max_texture_side = 1024;
  return options;
}

}  // namespace bm::fuzz
