#pragma once
// Tangent frames (t, b, n) and the two ways a frame acts on a vector.
//
// A frame is an orthonormal basis, i.e. a rotation matrix M whose inverse is
// its transpose. Stored in the ROWS of M, the frame takes a world vector into
// the frame: M l = (t.l, b.l, n.l). Stored in the COLUMNS (M^T), it takes a
// frame vector back to the world: M^T l' = l'_x t + l'_y b + l'_z n.
#include <array>
#include <vector>

#include "bm/golden/mesh.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

struct Frame {
  Vec3 t{1, 0, 0};  // tangent: direction of increasing u
  Vec3 b{0, 1, 0};  // bitangent: handedness * (n x t), along increasing v
  Vec3 n{0, 0, 1};  // normal
};

// A 3x3 matrix, row-major.
using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 rows_matrix(const Frame& f);     // rows t, b, n: world -> frame
Mat3 columns_matrix(const Frame& f);  // columns t, b, n: frame -> world
Mat3 transpose(const Mat3& m);
Vec3 multiply(const Mat3& m, Vec3 v);

Vec3 to_frame(const Frame& f, Vec3 world);    // rows_matrix(f) * world
Vec3 from_frame(const Frame& f, Vec3 local);  // columns_matrix(f) * local

// Unnormalized tangent and bitangent of one triangle from its positions and
// UVs: the solution of [p1-p0; p2-p0] = [duv1; duv2] [T; B]. Throws InputError
// if the triangle has zero area in positions or in UVs.
struct TriangleTangents {
  Vec3 tangent;    // dP/du over the triangle
  Vec3 bitangent;  // dP/dv over the triangle
};
TriangleTangents triangle_tangents(const std::array<Vec3, 3>& p, const std::array<Vec2, 3>& uv);

// Gram-Schmidt: t = normalize(tangent - (n.tangent) n), b = s (n x t) with the
// handedness s = sign((n x t) . bitangent). n must be unit. Throws InputError
// if the tangent is parallel to n.
Frame orthonormal_frame(Vec3 n, Vec3 tangent, Vec3 bitangent);

// Per-vertex frames of a mesh. With mesh.tangents: orthonormal_frame(n, t,
// w (n x t)) at each vertex. Otherwise the triangle tangents (weighted by
// area, which the unnormalized cross product carries) accumulated at each
// vertex, then Gram-Schmidt against the vertex normal. Throws InputError if
// mesh.tangents is neither empty nor one per vertex.
std::vector<Frame> vertex_frames(const Mesh& mesh);

// The exact frame of a parametric surface at a point: t = P_u/|P_u|,
// n = (P_u x P_v)/|.|, b = n x t (right-handed because n = P_u x P_v).
Frame surface_frame(Vec3 pu, Vec3 pv);

}  // namespace bm::golden
