#include "bm/golden/mesh.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {

void require_segments(int segments, int minimum, const char* name, const Surface& s) {
  if (segments < minimum) {
    throw InputError(std::string(name) + " must be at least " + std::to_string(minimum) +
                     " for a " + to_string(s.kind));
  }
}

// A wrapping direction needs three segments to enclose any area; a sphere's v
// needs two so that the two pole rows are not the same row.
void validate_segments(const Surface& s, int segments_u, int segments_v) {
  require_segments(segments_u, wraps_u(s) ? 3 : 1, "segments_u", s);
  const int min_v = wraps_v(s) ? 3 : (s.kind == SurfaceKind::kSphere ? 2 : 1);
  require_segments(segments_v, min_v, "segments_v", s);
}

struct Grid2 {
  int su;
  int sv;
  int index(int k, int l) const { return l * (su + 1) + k; }
};

// The sphere's parameterization degenerates at its poles (n = 0 there), and
// rounding in cos(theta) would scatter the pole row around the true pole.
bool pole_vertex(const Surface& s, int l, int sv, MeshVertex& out) {
  if (s.kind != SurfaceKind::kSphere || (l != 0 && l != sv)) return false;
  const double sign = l == 0 ? -1.0 : 1.0;
  out.p = {0.0, 0.0, sign * s.a};
  out.n = {0.0, 0.0, sign};
  return true;
}

// Seam copies are evaluated at the parameter they wrap to, so that both copies
// go through identical arithmetic and come out bit-identical.
MeshVertex make_vertex(const Surface& s, const Grid2& g, int k, int l) {
  MeshVertex vertex;
  vertex.uv = {static_cast<double>(k) / g.su, static_cast<double>(l) / g.sv};
  if (pole_vertex(s, l, g.sv, vertex)) return vertex;
  const double u = (wraps_u(s) && k == g.su) ? 0.0 : vertex.uv.x;
  const double v = (wraps_v(s) && l == g.sv) ? 0.0 : vertex.uv.y;
  const SurfacePoint sp = evaluate(s, u, v);
  vertex.p = sp.p;
  vertex.n = normalize(sp.n);
  return vertex;
}

// (u, v) counter-clockwise maps to counter-clockwise seen from P_u x P_v, the
// outside. At the south pole the (k, l)-(k+1, l) edge collapses, at the north
// pole the (k, l+1)-(k+1, l+1) edge: keep only the triangle without it.
void add_quad(const Surface& s, const Grid2& g, int k, int l, Mesh& mesh) {
  const int i00 = g.index(k, l), i10 = g.index(k + 1, l);
  const int i01 = g.index(k, l + 1), i11 = g.index(k + 1, l + 1);
  const bool sphere = s.kind == SurfaceKind::kSphere;
  if (!(sphere && l == 0)) mesh.triangles.push_back({i00, i10, i11});
  if (!(sphere && l == g.sv - 1)) mesh.triangles.push_back({i00, i11, i01});
}

}  // namespace

Mesh tessellate(const Surface& surface, int segments_u, int segments_v) {
  validate_segments(surface, segments_u, segments_v);
  const Grid2 g{segments_u, segments_v};
  Mesh mesh;
  mesh.surface = surface;
  mesh.vertices.reserve(static_cast<std::size_t>(g.index(segments_u, segments_v)) + 1);
  for (int l = 0; l <= segments_v; ++l) {
    for (int k = 0; k <= segments_u; ++k) mesh.vertices.push_back(make_vertex(surface, g, k, l));
  }
  mesh.triangles.reserve(2 * static_cast<std::size_t>(segments_u) * segments_v);
  for (int l = 0; l < segments_v; ++l) {
    for (int k = 0; k < segments_u; ++k) add_quad(surface, g, k, l, mesh);
  }
  return mesh;
}

double mesh_area(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec3 p0 = mesh.vertices[tri[0]].p;
    area += 0.5 * length(cross(mesh.vertices[tri[1]].p - p0, mesh.vertices[tri[2]].p - p0));
  }
  return area;
}

double mesh_uv_area(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec2 a = mesh.vertices[tri[1]].uv - mesh.vertices[tri[0]].uv;
    const Vec2 b = mesh.vertices[tri[2]].uv - mesh.vertices[tri[0]].uv;
    area += 0.5 * std::fabs(a.x * b.y - a.y * b.x);
  }
  return area;
}

BoundingSphere bounding_sphere(const Mesh& mesh) {
  BoundingSphere b;
  if (mesh.vertices.empty()) return b;
  Vec3 lo = mesh.vertices.front().p, hi = lo;
  for (const MeshVertex& v : mesh.vertices) {
    lo = {std::fmin(lo.x, v.p.x), std::fmin(lo.y, v.p.y), std::fmin(lo.z, v.p.z)};
    hi = {std::fmax(hi.x, v.p.x), std::fmax(hi.y, v.p.y), std::fmax(hi.z, v.p.z)};
  }
  b.centre = 0.5 * (lo + hi);
  for (const MeshVertex& v : mesh.vertices) b.radius = std::fmax(b.radius, length(v.p - b.centre));
  return b;
}

}  // namespace bm::golden
