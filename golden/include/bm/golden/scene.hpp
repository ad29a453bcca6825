#pragma once
// The built-in scenes: a tessellated surface, a camera and a default light.
//
// `flat` is the bump-map preview: an orthographic view of a plane exactly one
// pixel per texel, with the surface frame equal to the identity (t = +x to the
// right, b = +y up the image, n = +z towards the viewer), so pixel (i, j)
// shades texel (i, j). The other scenes are perspective views of a plane, a
// sphere and a torus with z up, seen from -y. `banded` is the torus drawn as
// five draws, bands of rings around the tube, each with its own material
// (ambient 0.05, specular weight 0.1 to 0.5, shininess 1, 7.5, 32, 200 and 1024): the
// multi-material scene, whose state changes between draws. `file` is a scene
// read from a file (the command line imports it and fills a Scene with a mesh
// without a surface); make_scene does not build it.
#include <optional>
#include <string>
#include <vector>

#include "bm/golden/camera.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/mesh.hpp"

namespace bm::golden {

enum class SceneKind { kFlat, kPlane, kSphere, kTorus, kBanded, kFile };

// A draw of a multi-material scene: the triangles from first_triangle up to
// the next part's, shaded with `material`.
struct ScenePart {
  int first_triangle = 0;
  Material material;
  // Back faces are drawn, not culled, and shaded as the surface's other side
  // (fragment_stream.hpp).
  bool double_sided = false;
};

struct Scene {
  SceneKind kind = SceneKind::kFlat;
  Mesh mesh;
  Camera camera;
  Vec3 default_light;  // a direction towards the light: upper left, towards the viewer
  // Empty: one draw in the render settings' material. Otherwise in triangle
  // order, the first at triangle 0; the scene's materials replace the
  // settings'.
  std::vector<ScenePart> parts;
};

// The material triangle t is shaded with.
const Material& material_of(const Scene& scene, int triangle, const Material& settings);
// Whether triangle t's draw is double-sided; false for a scene without parts.
bool double_sided(const Scene& scene, int triangle);

// image_width x image_height is the output size. For `flat` it must equal the
// bump map's size (the caller enforces this), and the plane spans it in world
// units, so one texel is one world unit. Throws InputError for kFile.
Scene make_scene(SceneKind kind, int image_width, int image_height);

std::string to_string(SceneKind kind);
std::optional<SceneKind> parse_scene(const std::string& name);

}  // namespace bm::golden
