// Turning a read primitive into world-space vertices, triangles and a draw.
#include "geometry_builder.hpp"

#include <algorithm>
#include <cmath>

#include "bm/scene/import_error.hpp"
#include "bm/scene/tangents.hpp"

namespace bm::scene {

using golden::Vec3;

namespace {

Vec3 face_normal(const std::vector<Vertex>& v, const Triangle& t) {
  const Vec3 p0 = v[static_cast<std::size_t>(t[0])].p;
  return golden::cross(v[static_cast<std::size_t>(t[1])].p - p0,
                       v[static_cast<std::size_t>(t[2])].p - p0);
}

// Each triangle gets three vertices of its own with its face normal.
void make_flat(std::vector<Vertex>& vertices, std::vector<Triangle>& triangles) {
  std::vector<Vertex> flat;
  flat.reserve(triangles.size() * 3);
  for (Triangle& t : triangles) {
    const Vec3 n = golden::normalize(face_normal(vertices, t));
    for (int& index : t) {
      Vertex v = vertices[static_cast<std::size_t>(index)];
      v.n = n;
      index = static_cast<int>(flat.size());
      flat.push_back(v);
    }
  }
  vertices = std::move(flat);
}

}  // namespace

void check_triangle_limit(const ImportedScene& scene, std::int64_t more,
                          const ImportOptions& options, const ErrorPlace& place) {
  const auto total = static_cast<std::int64_t>(scene.triangles.size()) + more;
  if (more > options.max_triangles || total > options.max_triangles) {
    throw ImportError(place.file, place.element,
                      "the scene would have " + std::to_string(total) +
                          " triangles, over the limit of " + std::to_string(options.max_triangles) +
                          " (ImportOptions::max_triangles)");
  }
}

void append_primitive(ImportedScene& scene, PrimitiveGeometry g, const Mat4& world, int material,
                      const ImportOptions& options, const ErrorPlace& place) {
  const VectorTransform xf = vector_transform(world);
  const bool mirror = xf.det < 0.0;
  const bool singular = !(xf.det != 0.0) || !std::isfinite(xf.det);
  const bool has_normals = !g.normals.empty();
  const bool has_uvs = !g.uvs.empty();
  const bool has_tangents = !g.tangents.empty();

  std::vector<Vertex> vertices(g.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    Vertex& v = vertices[i];
    v.p = transform_point(world, g.positions[i]);
    if (!golden::is_finite(v.p)) {
      throw ImportError(
          place.file, place.element,
          "vertex " + std::to_string(i) + " is not finite after the node transform (overflow)");
    }
    if (has_uvs) v.uv = g.uvs[i];
    if (has_normals && !singular) v.n = golden::normalize(transform_normal(xf, g.normals[i]));
    if (has_tangents && !singular) {
      const auto& t = g.tangents[i];
      // M t stays orthogonal to M^-T n when t is orthogonal to n; files do not
      // always keep that, so t is made orthogonal to the normal it is used
      // with (Gram-Schmidt), and replaced when it is parallel to it.
      const Vec3 along = transform_direction(world, Vec3{t[0], t[1], t[2]});
      const Vec3 n = has_normals ? v.n : Vec3{};
      const Vec3 ortho = along - golden::dot(n, along) * n;
      const double len = golden::length(ortho);
      v.t = len > 1e-12 * golden::length(along) ? ortho / len
                                                : (has_normals ? any_tangent(n) : Vec3{1, 0, 0});
      v.w = (t[3] < 0.0 ? -1.0 : 1.0) * (mirror ? -1.0 : 1.0);
    }
  }

  // Winding back to counter-clockwise for mirrors, then degenerate triangles out.
  std::vector<Triangle> kept;
  kept.reserve(g.triangles.size());
  std::int64_t degenerate = 0;
  for (Triangle t : g.triangles) {
    if (mirror) std::swap(t[1], t[2]);
    const Vec3 n = face_normal(vertices, t);
    if (singular || !(golden::dot(n, n) > 0.0)) {
      ++degenerate;
      continue;
    }
    kept.push_back(t);
  }
  scene.summary.degenerate_triangles += degenerate;
  if (kept.empty()) return;
  check_triangle_limit(scene, static_cast<std::int64_t>(kept.size()), options, place);

  if (!has_normals) {
    make_flat(vertices, kept);
    ++scene.summary.primitives_with_computed_normals;
    if (has_tangents) {
      for (Vertex& v : vertices) {
        const Vec3 ortho = v.t - golden::dot(v.n, v.t) * v.n;
        const double len = golden::length(ortho);
        v.t = len > 1e-12 ? ortho / len : any_tangent(v.n);
      }
    }
  } else {
    // Only the vertices the kept triangles use go out.
    std::vector<int> remap(vertices.size(), -1);
    std::vector<Vertex> used;
    for (Triangle& t : kept) {
      for (int& index : t) {
        auto& r = remap[static_cast<std::size_t>(index)];
        if (r < 0) {
          r = static_cast<int>(used.size());
          used.push_back(vertices[static_cast<std::size_t>(index)]);
        }
        index = r;
      }
    }
    vertices = std::move(used);
  }

  if (!has_tangents) {
    if (has_uvs) {
      generate_tangents(vertices, kept);
      ++scene.summary.primitives_with_generated_tangents;
    } else {
      for (Vertex& v : vertices) {
        v.t = any_tangent(v.n);
        v.w = 1.0;
      }
    }
  }

  const auto offset = static_cast<int>(scene.vertices.size());
  const auto first = static_cast<int>(scene.triangles.size());
  scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
  for (Triangle t : kept) {
    for (int& index : t) index += offset;
    scene.triangles.push_back(t);
  }
  const auto count = static_cast<int>(kept.size());
  if (!scene.draws.empty() && scene.draws.back().material == material &&
      scene.draws.back().first_triangle + scene.draws.back().triangle_count == first) {
    scene.draws.back().triangle_count += count;
  } else {
    scene.draws.push_back(Draw{first, count, material});
  }
  ++scene.summary.primitives;
}

void finish_summary(ImportedScene& scene) {
  ImportSummary& s = scene.summary;
  s.triangles = static_cast<std::int64_t>(scene.triangles.size());
  s.draws = static_cast<int>(scene.draws.size());
  s.materials = static_cast<int>(scene.materials.size());
  if (scene.vertices.empty()) {
    s.bounds_centre = {};
    s.bounds_radius = 0.0;
    return;
  }
  Vec3 lo = scene.vertices.front().p;
  Vec3 hi = lo;
  for (const Vertex& v : scene.vertices) {
    lo = {std::min(lo.x, v.p.x), std::min(lo.y, v.p.y), std::min(lo.z, v.p.z)};
    hi = {std::max(hi.x, v.p.x), std::max(hi.y, v.p.y), std::max(hi.z, v.p.z)};
  }
  s.bounds_centre = 0.5 * (lo + hi);
  double r2 = 0.0;
  for (const Vertex& v : scene.vertices) {
    const Vec3 d = v.p - s.bounds_centre;
    r2 = std::max(r2, golden::dot(d, d));
  }
  s.bounds_radius = std::sqrt(r2);
}

}  // namespace bm::scene
