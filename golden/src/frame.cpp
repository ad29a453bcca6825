#include "bm/golden/frame.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

Mat3 rows_matrix(const Frame& f) {
  return {{{f.t.x, f.t.y, f.t.z}, {f.b.x, f.b.y, f.b.z}, {f.n.x, f.n.y, f.n.z}}};
}

Mat3 transpose(const Mat3& m) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  }
  return r;
}

Mat3 columns_matrix(const Frame& f) { return transpose(rows_matrix(f)); }

Vec3 multiply(const Mat3& m, Vec3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Vec3 to_frame(const Frame& f, Vec3 world) {
  return {dot(f.t, world), dot(f.b, world), dot(f.n, world)};
}

Vec3 from_frame(const Frame& f, Vec3 local) {
  return local.x * f.t + local.y * f.b + local.z * f.n;
}

TriangleTangents triangle_tangents(const std::array<Vec3, 3>& p, const std::array<Vec2, 3>& uv) {
  const Vec3 e1 = p[1] - p[0];
  const Vec3 e2 = p[2] - p[0];
  if (length(cross(e1, e2)) < tol::kZeroArea) {
    throw InputError("degenerate triangle: zero area in positions");
  }
  const Vec2 d1 = uv[1] - uv[0];
  const Vec2 d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  if (std::fabs(det) < tol::kZeroArea) {
    throw InputError("degenerate triangle: zero area in texture coordinates");
  }
  // [e1; e2] = [d1; d2] [T; B]  =>  [T; B] = [d1; d2]^-1 [e1; e2]
  const double inv = 1.0 / det;
  return {inv * (d2.y * e1 - d1.y * e2), inv * (d1.x * e2 - d2.x * e1)};
}

Frame orthonormal_frame(Vec3 n, Vec3 tangent, Vec3 bitangent) {
  const Vec3 t_perp = tangent - dot(n, tangent) * n;
  const double len = length(t_perp);
  if (len < tol::kZeroLength * std::fmax(1.0, length(tangent))) {
    throw InputError("tangent is parallel to the normal");
  }
  Frame f;
  f.n = n;
  f.t = t_perp / len;
  const Vec3 nxt = cross(n, f.t);
  const double handedness = dot(nxt, bitangent) < 0.0 ? -1.0 : 1.0;
  f.b = handedness * nxt;
  return f;
}

std::vector<Frame> vertex_frames(const Mesh& mesh) {
  if (!mesh.tangents.empty()) {
    if (mesh.tangents.size() != mesh.vertices.size()) {
      throw InputError("mesh has " + std::to_string(mesh.tangents.size()) + " tangents for " +
                       std::to_string(mesh.vertices.size()) + " vertices");
    }
    std::vector<Frame> frames(mesh.vertices.size());
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Vec3 n = mesh.vertices[k].n;
      const VertexTangent& vt = mesh.tangents[k];
      frames[k] = orthonormal_frame(n, vt.t, vt.w * cross(n, vt.t));
    }
    return frames;
  }
  std::vector<Vec3> tangent(mesh.vertices.size());
  std::vector<Vec3> bitangent(mesh.vertices.size());
  for (const auto& tri : mesh.triangles) {
    const std::array<Vec3, 3> p{mesh.vertices[tri[0]].p, mesh.vertices[tri[1]].p,
                                mesh.vertices[tri[2]].p};
    const std::array<Vec2, 3> uv{mesh.vertices[tri[0]].uv, mesh.vertices[tri[1]].uv,
                                 mesh.vertices[tri[2]].uv};
    const TriangleTangents tt = triangle_tangents(p, uv);
    // Weight by triangle area so that slivers do not dominate a vertex.
    const double area = 0.5 * length(cross(p[1] - p[0], p[2] - p[0]));
    for (int k : tri) {
      tangent[k] = tangent[k] + area * normalize(tt.tangent);
      bitangent[k] = bitangent[k] + area * normalize(tt.bitangent);
    }
  }
  std::vector<Frame> frames(mesh.vertices.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Vec3 n = mesh.vertices[k].n;
    if (length(tangent[k]) == 0.0) {
      // A vertex no triangle uses (a pole copy at u = 1) never reaches the
      // light unit; any frame around its normal will do.
      const Vec3 axis = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      frames[k] = orthonormal_frame(n, axis, cross(n, axis));
      continue;
    }
    frames[k] = orthonormal_frame(n, tangent[k], bitangent[k]);
  }
  return frames;
}

Frame surface_frame(Vec3 pu, Vec3 pv) {
  const Vec3 n = cross(pu, pv);
  const double len_n = length(n);
  const double len_u = length(pu);
  if (len_n < tol::kZeroLength || len_u < tol::kZeroLength) {
    throw InputError("surface frame undefined: P_u and P_v are parallel or zero");
  }
  Frame f;
  f.t = pu / len_u;
  f.n = n / len_n;
  f.b = cross(f.n, f.t);
  return f;
}

}  // namespace bm::golden
