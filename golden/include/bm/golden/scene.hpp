#pragma once
// The built-in scenes: a tessellated surface, a camera and a default light.
//
// `flat` is the bump-map preview: an orthographic view of a plane exactly one
// pixel per texel, with the surface frame equal to the identity (t = +x to the
// right, b = +y up the image, n = +z towards the viewer), so pixel (i, j)
// shades texel (i, j). The other scenes are perspective views of a plane, a
// sphere and a torus with z up, seen from -y.
#include <optional>
#include <string>

#include "bm/golden/camera.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/mesh.hpp"

namespace bm::golden {

enum class SceneKind { kFlat, kPlane, kSphere, kTorus };

struct Scene {
  SceneKind kind = SceneKind::kFlat;
  Mesh mesh;
  Camera camera;
  Vec3 default_light;  // a direction towards the light: upper left, towards the viewer
};

// image_width x image_height is the output size. For `flat` it must equal the
// bump map's size (the caller enforces this), and the plane spans it in world
// units, so one texel is one world unit.
Scene make_scene(SceneKind kind, int image_width, int image_height);

std::string to_string(SceneKind kind);
std::optional<SceneKind> parse_scene(const std::string& name);

}  // namespace bm::golden
