#include "bm/golden/fragment_stream.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/parallel_for.hpp"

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

// Each pixel's nearest triangle (the last whose fragment passed the depth
// test there), in as few bytes a pixel as the mesh's triangle count needs:
// one for a handful of triangles, two for up to 65534, else four. At
// 8192 x 8192 an int grid alone would be 268 MB.
class NearestTriangles {
 public:
  NearestTriangles(int width, int height, std::size_t triangles)
      : width_(static_cast<std::size_t>(width)),
        bytes_(triangles < 0xff ? 1 : triangles < 0xffff ? 2 : 4),
        cells_(width_ * static_cast<std::size_t>(height) * bytes_, 0) {}

  // 0 for none, else 1 + the triangle.
  void set(int x, int y, int triangle) {
    const auto v = static_cast<std::uint32_t>(triangle) + 1;
    std::uint8_t* c = cell(x, y);
    for (std::size_t b = 0; b < bytes_; ++b) c[b] = static_cast<std::uint8_t>(v >> (8 * b));
  }
  bool is(int x, int y, int triangle) const {
    const std::uint8_t* c = cells_.data() + index(x, y);
    std::uint32_t v = 0;
    for (std::size_t b = 0; b < bytes_; ++b) v |= static_cast<std::uint32_t>(c[b]) << (8 * b);
    return v == static_cast<std::uint32_t>(triangle) + 1;
  }

 private:
  std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(x)) * bytes_;
  }
  std::uint8_t* cell(int x, int y) { return cells_.data() + index(x, y); }

  std::size_t width_;
  std::size_t bytes_;
  std::vector<std::uint8_t> cells_;
};

// Pass 1 of the early depth test keeps one band of rows' depths at a time:
// about this many pixels (32 MB of doubles), so that the pass needs the
// nearest-triangle grid and little else whatever the frame's size.
constexpr std::size_t kDepthBandPixels = std::size_t{1} << 22;
constexpr int kDepthBandThreads = 2;

// Rasterizes every triangle in drawing order, culling back faces except in
// double-sided draws; calls emit(triangle, fragment).
void rasterize_scene(const Scene& scene, const std::vector<VertexInput>& vertices, int width,
                     int height, RasterStats& stats, bool derivatives,
                     const std::function<void(int, const Fragment&)>& emit, RowRange rows = {}) {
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
        derivatives, rows);
  }
}

}  // namespace

namespace {

NearestTriangles nearest_triangles(const Scene& scene, const std::vector<VertexInput>& vertices,
                                   int width, int height, std::int64_t& winners) {
  NearestTriangles nearest(width, height, scene.mesh.triangles.size());
  const int band = static_cast<int>(
      std::clamp<std::size_t>(kDepthBandPixels / static_cast<std::size_t>(width), 1,
                              static_cast<std::size_t>(height)));
  const auto bands = static_cast<std::size_t>((height + band - 1) / band);
  // The bands are independent (each its own depth buffer and rows of the
  // grid): two at a time. The first band's error is the serial pass's, as
  // every band meets the same triangles in the same order.
  std::vector<std::int64_t> firsts(bands, 0);
  parallel_for(bands, kDepthBandThreads, [&](std::size_t b) {
    const int first = static_cast<int>(b) * band;
    const int rows = std::min(band, height - first);
    DepthBuffer z(width, rows);
    RasterStats ignored;  // pass 2 counts
    rasterize_scene(
        scene, vertices, width, height, ignored, false,
        [&](int t, const Fragment& f) {
          if (!z.test_and_set(f.x, f.y - first, f.depth)) return;
          if (nearest.is(f.x, f.y, -1)) ++firsts[b];  // the pixel's first
          nearest.set(f.x, f.y, t);
        },
        {first, first + rows});
  });
  winners = 0;
  for (std::int64_t n : firsts) winners += n;
  return nearest;
}

}  // namespace

void for_each_shaded_fragment(const Scene& scene, const std::vector<VertexInput>& vertices,
                              int width, int height, DepthTest depth, RasterStats& stats,
                              const std::function<void(int, const Fragment&, bool)>& visit,
                              bool derivatives, const std::function<void(std::int64_t)>& counted) {
  if (depth == DepthTest::kEarly) {
    // Pass 1 finds each pixel's nearest triangle, the last fragment to pass
    // the depth test there (the first drawn among equals); pass 2 draws again
    // and shades, in drawing order, the fragments of those triangles there.
    // Each pixel is then written once, so written and covered are shaded.
    std::int64_t winners = 0;
    const NearestTriangles nearest = nearest_triangles(scene, vertices, width, height, winners);
    if (counted) counted(winners);
    rasterize_scene(scene, vertices, width, height, stats, derivatives,
                    [&](int t, const Fragment& f) {
                      if (!nearest.is(f.x, f.y, t)) return;
                      ++stats.shaded;
                      ++stats.written;
                      ++stats.covered;
                      visit(t, f, true);
                    });
    return;
  }
  if (counted) {
    RasterStats all;
    rasterize_scene(scene, vertices, width, height, all, false, [](int, const Fragment&) {});
    counted(all.fragments);
  }
  DepthBuffer z(width, height);
  Grid<std::uint8_t> covered(width, height, 0);
  rasterize_scene(scene, vertices, width, height, stats, derivatives, [&](int t, const Fragment& f) {
    const bool passes = z.test_and_set(f.x, f.y, f.depth);
    const bool writes = depth == DepthTest::kNone || passes;
    ++stats.shaded;
    if (writes) {
      ++stats.written;
      if (!covered.at(f.x, f.y)) {
        covered.at(f.x, f.y) = 1;
        ++stats.covered;
      }
    }
    visit(t, f, writes);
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
