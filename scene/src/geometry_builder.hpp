#pragma once
// What both readers share once a primitive's arrays are read and checked:
// the world transform, winding, degenerate triangles, flat normals, tangents,
// the triangle limit, the draw list, and the summary at the end.
#include <array>
#include <string>
#include <vector>

#include "bm/scene/import_options.hpp"
#include "bm/scene/imported_scene.hpp"
#include "transform.hpp"

namespace bm::scene {

struct PrimitiveGeometry {
  std::vector<golden::Vec3> positions;          // local space, finite
  std::vector<golden::Vec3> normals;            // empty: none in the file; else unit
  std::vector<golden::Vec2> uvs;                // empty: none
  std::vector<std::array<double, 4>> tangents;  // empty: none; else unit xyz, w = +-1
  std::vector<Triangle> triangles;              // counter-clockwise in local space, in range
};

// Where errors of this primitive are reported.
struct ErrorPlace {
  std::string file;
  std::string element;
};

// Appends the primitive, transformed by `world`, drawn with `material`.
// Missing normals become flat normals (the primitive's vertices unshared);
// missing tangents are generated when there are UVs, else the fallback frame
// (tangents.hpp any_tangent). Counts what it computed, generated and skipped
// in scene.summary. Throws ImportError at `place` when the scene would go
// over options.max_triangles.
void append_primitive(ImportedScene& scene, PrimitiveGeometry geometry, const Mat4& world,
                      int material, const ImportOptions& options, const ErrorPlace& place);

// Throws ImportError at `place` if adding `more` triangles to the scene would
// go over options.max_triangles (a check before reading big index arrays).
void check_triangle_limit(const ImportedScene& scene, std::int64_t more,
                          const ImportOptions& options, const ErrorPlace& place);

// Fills the summary's counts of draws, materials, triangles and the bounding
// sphere from the arrays.
void finish_summary(ImportedScene& scene);

}  // namespace bm::scene
