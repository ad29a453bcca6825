#pragma once
// Triangle meshes: tessellated from a parametric surface, or given as they are
// (a scene file). Every vertex keeps its (u, v); a tessellated mesh keeps its
// surface, so a renderer can evaluate it exactly at any fragment. A mesh
// without a surface is the piecewise-linear surface of its triangles.
//
// Texture coordinates are golden's: v grows UP the image (texel row
// floor((1 - v) H)), so +v is the bitangent's direction.
#include <array>
#include <optional>
#include <vector>

#include "bm/golden/surface.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

struct MeshVertex {
  Vec3 p;   // position
  Vec3 n;   // unit outward normal
  Vec2 uv;  // texture coordinates
};

// A tangent given with the vertex (a scene file's): t unit along +u and
// orthogonal to n; the bitangent is w (n x t), along +v, with the handedness
// w = -1 where the mapping is mirrored.
struct VertexTangent {
  Vec3 t;
  double w = 1.0;
};

struct Mesh {
  // The surface the mesh approximates; none for a mesh given as triangles.
  std::optional<Surface> surface;
  std::vector<MeshVertex> vertices;
  // Empty, or one per vertex: then the vertex frames are built from them
  // instead of from the triangles' UV gradients (vertex_frames).
  std::vector<VertexTangent> tangents;
  // Counter-clockwise seen from outside (the side n points to).
  std::vector<std::array<int, 3>> triangles;
};

// A grid of segments_u x segments_v quads over (u, v). Seams and poles share
// bit-identical positions so that shared edges rasterize watertight; pole
// rows emit one triangle per quad, never a zero-area one.
Mesh tessellate(const Surface& surface, int segments_u, int segments_v);

// The sum of the triangles' areas.
double mesh_area(const Mesh& mesh);
// The sum of the triangles' areas in texture space: 1 when the UVs cover
// the unit square once, n when the texture repeats n times over the mesh.
double mesh_uv_area(const Mesh& mesh);

// A sphere around every vertex: the centre of their bounding box and the
// largest distance from it. Radius 0 for a mesh of one point or none.
struct BoundingSphere {
  Vec3 centre;
  double radius = 0.0;
};
BoundingSphere bounding_sphere(const Mesh& mesh);

}  // namespace bm::golden
