#pragma once
// Per-vertex tangents from positions, normals and UVs, for the frame
// convention of imported_scene.hpp (t along +u, b = w cross(n, t) up the image).
//
// The method follows MikkTSpace (Mikkelsen 2008) in its main steps:
//  1. corners with bit-identical position, normal and UV are one vertex for the
//     accumulation, whatever the index buffer says (so a non-indexed mesh gets
//     smooth tangents, as MikkTSpace's welding gives);
//  2. per triangle, the UV gradients of position, s = dP/du and g = -dP/dv
//     (up the image), from the edge vectors and UV differences (Lengyel);
//  3. per corner, s is projected onto the plane of the vertex normal,
//     normalized, weighted by the corner's angle and summed, separately for
//     the two handednesses: the triangle's sign(dot(cross(n_f, s), g)), n_f its
//     geometric normal (counter-clockwise), so that its three corners agree;
//  4. t is the normalized sum; a vertex whose triangles disagree in
//     handedness is split into two vertices, one per sign (a mirror seam).
// It differs from MikkTSpace in that: triangles whose UVs have zero area,
// and corners whose projected s is zero, contribute nothing (MikkTSpace gives
// them a tangent from their neighbours); vertices with no contribution get the
// fallback frame (any t orthogonal to n, w = +1); the magnitudes of s and g
// are not kept; and tangent groups are not further split by the angle between
// face tangents (MikkTSpace's fAngularThreshold test).
#include <vector>

#include "bm/scene/imported_scene.hpp"

namespace bm::scene {

// Sets t and w of every vertex the triangles use (vertices no triangle uses
// get the fallback frame). May append vertices (the mirror-seam splits) and
// rewrite triangle indices accordingly. Normals must be unit length, and every
// index in range. Returns the number of vertices appended.
int generate_tangents(std::vector<Vertex>& vertices, std::vector<Triangle>& triangles);

// A unit vector orthogonal to the unit vector n: the projection of the
// coordinate axis least aligned with n.
golden::Vec3 any_tangent(golden::Vec3 n);

}  // namespace bm::scene
