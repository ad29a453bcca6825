#pragma once
// Triangle meshes tessellated from a parametric surface. Every vertex keeps
// its (u, v), so a renderer can evaluate the surface exactly at any fragment.
#include <array>
#include <vector>

#include "bm/golden/surface.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

struct MeshVertex {
  Vec3 p;   // position
  Vec3 n;   // unit outward normal
  Vec2 uv;  // texture coordinates
};

struct Mesh {
  Surface surface;  // the surface the mesh approximates
  std::vector<MeshVertex> vertices;
  // Counter-clockwise seen from outside (the side n points to).
  std::vector<std::array<int, 3>> triangles;
};

// A grid of segments_u x segments_v quads over (u, v). Seams and poles share
// bit-identical positions so that shared edges rasterize watertight; pole
// rows emit one triangle per quad, never a zero-area one.
Mesh tessellate(const Surface& surface, int segments_u, int segments_v);

}  // namespace bm::golden
