#include "bm/golden/scene.hpp"

#include <algorithm>
#include <iterator>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {
constexpr int kTorusSegmentsU = 128;
constexpr int kTorusSegmentsV = 64;
}  // namespace

Scene make_scene(SceneKind kind, int image_width, int image_height) {
  if (image_width < 1 || image_height < 1) throw InputError("image size must be at least 1x1");
  if (kind == SceneKind::kFile) throw InputError("a file scene is imported, not built");
  Scene s;
  s.kind = kind;
  Camera& c = s.camera;
  c.eye = {0.0, -6.0, 3.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 0.0, 1.0};
  c.fov_y_degrees = 35.0;
  c.near_plane = 0.5;
  c.far_plane = 50.0;
  s.default_light = {-1.0, -1.0, 1.0};
  switch (kind) {
    case SceneKind::kFlat:
      s.mesh = tessellate(plane_surface(image_width, image_height), 1, 1);
      c.orthographic = true;
      c.eye = {0.0, 0.0, 10.0};
      c.up = {0.0, 1.0, 0.0};
      c.half_height = 0.5 * image_height;
      c.near_plane = 1.0;
      c.far_plane = 20.0;
      s.default_light = {-1.0, 1.0, 1.0};
      break;
    case SceneKind::kPlane:
      s.mesh = tessellate(plane_surface(4.0, 4.0), 16, 16);
      c.eye = {0.0, -5.0, 4.0};
      c.fov_y_degrees = 45.0;
      break;
    case SceneKind::kSphere:
      s.mesh = tessellate(sphere_surface(1.5), 96, 48);
      break;
    case SceneKind::kTorus:
    case SceneKind::kBanded:
      s.mesh = tessellate(torus_surface(1.6, 0.7), kTorusSegmentsU, kTorusSegmentsV);
      c.eye = {0.0, -5.5, 4.5};
      c.fov_y_degrees = 40.0;
      break;
    case SceneKind::kFile:  // refused above
      break;
  }
  if (kind == SceneKind::kBanded) {
    // Triangles come row by row (v outer, two per quad), so a band of rows
    // is a range of triangles.
    const Material bands[] = {{0.05, 0.1, 1.0},
                              {0.05, 0.2, 7.5},
                              {0.05, 0.3, 32.0},
                              {0.05, 0.4, 200.0},
                              {0.05, 0.5, 1024.0}};
    const int count = static_cast<int>(std::size(bands));
    for (int b = 0; b < count; ++b) {
      s.parts.push_back({b * kTorusSegmentsV / count * 2 * kTorusSegmentsU, bands[b]});
    }
  }
  return s;
}

namespace {
// The part triangle t belongs to; scene.parts must not be empty.
const ScenePart& part_of(const Scene& scene, int triangle) {
  const auto after =
      std::upper_bound(scene.parts.begin(), scene.parts.end(), triangle,
                       [](int t, const ScenePart& part) { return t < part.first_triangle; });
  return *std::prev(after);
}
}  // namespace

const Material& material_of(const Scene& scene, int triangle, const Material& settings) {
  return scene.parts.empty() ? settings : part_of(scene, triangle).material;
}

bool double_sided(const Scene& scene, int triangle) {
  return !scene.parts.empty() && part_of(scene, triangle).double_sided;
}

namespace {
constexpr NameTable<SceneKind, 6> kSceneNames{{{SceneKind::kFlat, "flat"},
                                               {SceneKind::kPlane, "plane"},
                                               {SceneKind::kSphere, "sphere"},
                                               {SceneKind::kTorus, "torus"},
                                               {SceneKind::kBanded, "banded"},
                                               {SceneKind::kFile, "file"}}};
}  // namespace

std::string to_string(SceneKind kind) { return name_of(kSceneNames, kind); }
std::optional<SceneKind> parse_scene(const std::string& name) {
  return value_of(kSceneNames, name);
}

}  // namespace bm::golden
