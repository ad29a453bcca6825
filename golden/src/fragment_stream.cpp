#include "bm/golden/fragment_stream.hpp"

#include <array>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"

namespace bm::golden {

std::vector<VertexInput> vertex_inputs(const Scene& scene, const Light& light, int width,
                                       int height) {
  if (width < 1 || height < 1) throw InputError("image size must be at least 1x1");
  validate(scene.camera);
  const std::vector<Frame> frames = vertex_frames(scene.mesh);
  const double aspect = static_cast<double>(width) / height;
  std::vector<VertexInput> out(scene.mesh.vertices.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Vec3 p = scene.mesh.vertices[k].p;
    const Vec3 l = light_direction(light, p);
    out[k] = {project(scene.camera, aspect, p), frames[k], l,
              half_vector(l, direction_to_eye(scene.camera, p))};
  }
  return out;
}

Frame back_side(const Frame& f) { return {-f.t, -f.b, -f.n}; }

namespace {

// An early-depth candidate without its derivatives (kept apart, and only
// when asked for): a large frame holds millions of them.
struct Drawn {
  int triangle = 0;
  int x = 0;
  int y = 0;
  bool front = true;
  double depth = 0.0;
  std::array<double, 3> weights{};
};

struct DrawnDerivatives {
  std::array<double, 3> dx{};
  std::array<double, 3> dy{};
};

// Rasterizes every triangle in drawing order, culling back faces except in
// double-sided draws; calls emit(triangle, fragment).
void rasterize_scene(const Scene& scene, const std::vector<VertexInput>& vertices, int width,
                     int height, RasterStats& stats, bool derivatives,
                     const std::function<void(int, const Fragment&)>& emit) {
  const auto& triangles = scene.mesh.triangles;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const int index = static_cast<int>(t);
    bool counted = false;
    rasterize_triangle(
        {vertices[tri[0]].clip, vertices[tri[1]].clip, vertices[tri[2]].clip}, width, height,
        double_sided(scene, index) ? CullMode::kNone : CullMode::kBack, stats,
        [&](const Fragment& f) {
          if (!f.front && !counted) {
            ++stats.back_faces;
            counted = true;
          }
          emit(index, f);
        },
        derivatives);
  }
}

}  // namespace

void for_each_shaded_fragment(const Scene& scene, const std::vector<VertexInput>& vertices,
                              int width, int height, DepthTest depth, RasterStats& stats,
                              const std::function<void(int, const Fragment&, bool)>& visit,
                              bool derivatives) {
  DepthBuffer z(width, height);
  Grid<std::uint8_t> covered(width, height, 0);
  auto shade = [&](int t, const Fragment& f, bool writes) {
    ++stats.shaded;
    if (writes) {
      ++stats.written;
      if (!covered.at(f.x, f.y)) {
        covered.at(f.x, f.y) = 1;
        ++stats.covered;
      }
    }
    visit(t, f, writes);
  };
  if (depth == DepthTest::kEarly) {
    // The fragments that pass at their time are the candidates; the last to
    // pass at a pixel is its nearest (the first drawn among equals).
    std::vector<Drawn> candidates;
    std::vector<DrawnDerivatives> candidate_derivatives;
    Grid<int> nearest(width, height, -1);
    rasterize_scene(scene, vertices, width, height, stats, derivatives,
                    [&](int t, const Fragment& f) {
                      if (!z.test_and_set(f.x, f.y, f.depth)) return;
                      nearest.at(f.x, f.y) = t;
                      candidates.push_back({t, f.x, f.y, f.front, f.depth, f.weights});
                      if (derivatives) candidate_derivatives.push_back({f.weights_dx, f.weights_dy});
                    });
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const Drawn& d = candidates[k];
      if (nearest.at(d.x, d.y) != d.triangle) continue;
      Fragment f;
      f.x = d.x;
      f.y = d.y;
      f.depth = d.depth;
      f.weights = d.weights;
      f.front = d.front;
      if (derivatives) {
        f.weights_dx = candidate_derivatives[k].dx;
        f.weights_dy = candidate_derivatives[k].dy;
      }
      shade(d.triangle, f, true);
    }
    return;
  }
  rasterize_scene(scene, vertices, width, height, stats, derivatives, [&](int t, const Fragment& f) {
    const bool passes = z.test_and_set(f.x, f.y, f.depth);
    shade(t, f, depth == DepthTest::kNone || passes);
  });
}

UvDerivatives quad_uv_derivatives(const Scene& scene, int triangle, const Fragment& f) {
  const auto& tri = scene.mesh.triangles.at(static_cast<std::size_t>(triangle));
  const auto& v = scene.mesh.vertices;
  return uv_derivatives(f, {v.at(tri[0]).uv, v.at(tri[1]).uv, v.at(tri[2]).uv});
}

namespace {
constexpr NameTable<DepthTest, 3> kDepthNames{
    {{DepthTest::kEarly, "early"}, {DepthTest::kLate, "late"}, {DepthTest::kNone, "none"}}};
}  // namespace

std::string to_string(DepthTest d) { return name_of(kDepthNames, d); }
std::optional<DepthTest> parse_depth_test(const std::string& name) {
  return value_of(kDepthNames, name);
}

}  // namespace bm::golden
