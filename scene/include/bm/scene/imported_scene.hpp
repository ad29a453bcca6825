#pragma once
// A scene read from a file, flattened for a rasterizer: one vertex array in
// world space, triangles in drawing order, draws that group them by material,
// materials with their bump maps, an optional camera and the lights.
//
// Conventions of every field, whatever the file format:
// - World space is the file's: glTF's (y up, metres), OBJ's coordinates as they
//   are. Node transforms are applied; nothing is rescaled or recentred.
// - Each primitive's vertices follow the previous primitive's, in the order its
//   kept triangles first use them (vertices no triangle uses are dropped).
// - Triangles are counter-clockwise seen from their front. A glTF node whose
//   world matrix has a negative determinant (a mirror) has its triangles'
//   winding flipped back, as the glTF specification asks.
// - UV: glTF's convention, (0, 0) is the top-left corner of the image, u grows
//   to the right and v grows DOWN the image; texel (x, y) with row y = 0 at the
//   top covers u in [x/W, (x+1)/W], v in [y/H, (y+1)/H]. OBJ's v (which grows
//   up) is converted at import: v = 1 - v_obj.
// - Tangent frame (t, b, n), per vertex, all three unit and world-space:
//     n: the shading normal;
//     t: tangent, along the direction in which u grows (dP/du), orthogonal to n
//        (a file's TANGENT is made orthogonal to n by Gram-Schmidt);
//     b = w * cross(n, t): the bitangent, pointing UP the image, i.e. where v
//        decreases (-dP/dv in this UV convention).
//   w is +1 or -1; w = -1 where the UV mapping is mirrored. This is glTF's TANGENT
//   convention, and the one the normal maps use: a texel's red is along t,
//   green along b (up the image, "+Y up", OpenGL style), blue along n. A
//   consumer builds the rotation into the frame with rows t, b, n.
//   Where a primitive has no UVs, t is any unit vector orthogonal to n (the
//   projection of the axis least aligned with n) and w = +1, so the frame is
//   still orthonormal; such primitives cannot have a bump map.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bm/golden/camera.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/vec.hpp"
#include "bm/scene/texture_image.hpp"

namespace bm::scene {

struct Vertex {
  golden::Vec3 p;   // position
  golden::Vec3 n;   // unit normal
  golden::Vec2 uv;  // the material's bump-map texture coordinates; (0, 0) without UVs
  golden::Vec3 t;   // unit tangent along +u, orthogonal to n
  double w = 1.0;   // handedness: b = w * cross(n, t)
};

// Indices into ImportedScene::vertices.
using Triangle = std::array<int, 3>;

// Triangles [first_triangle, first_triangle + triangle_count), drawn with
// materials[material]. Consecutive primitives with the same material are one draw.
struct Draw {
  int first_triangle = 0;
  int triangle_count = 0;
  int material = 0;
};

enum class BumpKind {
  kHeight,  // one channel (gray, or gray + alpha: alpha ignored): heights in [0, 1]
  kNormal,  // RGB(A): n = 2c - 1 in the tangent frame above (alpha ignored)
};

enum class TextureWrap { kRepeat, kClampToEdge, kMirroredRepeat };

struct BumpMap {
  BumpKind kind = BumpKind::kNormal;
  TextureImage image;
  // glTF normalTexture.scale (x and y of 2c - 1 are multiplied by it); OBJ -bm
  // (heights are multiplied by it). 1 when the file says nothing.
  double scale = 1.0;
  // The TEXCOORD_<n> set the map uses. Vertex::uv holds that set already; kept
  // so a consumer can say which set it was.
  int texcoord = 0;
  TextureWrap wrap_s = TextureWrap::kRepeat;  // along u
  TextureWrap wrap_t = TextureWrap::kRepeat;  // along v
  std::string source;  // the image file, or `images[3]` for an embedded glTF image
};

struct SceneMaterial {
  std::string name;
  // ambient is 0: neither format carries a scalar ambient term the shading
  // equation could use, so it is the renderer's setting. specular and
  // shininess are mapped as documented in gltf_import.hpp and obj_import.hpp;
  // they always pass golden::validate.
  golden::Material shading;
  bool double_sided = false;
  std::optional<BumpMap> bump;
};

struct SceneCamera {
  std::string name;
  int node = -1;  // the glTF node that carries it
  // eye from the node's world transform, target = eye + forward (one unit
  // along the node's -Z), up = the node's +Y. Perspective: fov_y_degrees =
  // yfov in degrees. Orthographic: half_height = ymag. near_plane and
  // far_plane are znear and zfar; a perspective camera without zfar (an
  // infinite projection in glTF) gets far_plane = 2 * (distance from the eye
  // to the scene's bounding sphere's far side), at least 2 * znear, and
  // infinite_far = true.
  golden::Camera camera;
  std::optional<double> aspect_ratio;  // perspective aspectRatio, when the file gives it
  double xmag = 0.0;                   // orthographic half width
  double ymag = 0.0;                   // orthographic half height
  bool infinite_far = false;
};

struct SceneLight {
  std::string name;
  // Directional: v is the direction TOWARDS the light, the node's +Z (the light
  // shines along the node's -Z). Point: v is the node's world position.
  golden::Light light;
  golden::Vec3 color{1.0, 1.0, 1.0};
  double intensity = 1.0;  // glTF units: lux (directional) or candela (point)
  double range = 0.0;      // point lights: 0 = infinite
};

struct ImportSummary {
  int meshes = 0;      // mesh instances drawn (glTF nodes with a mesh; OBJ shapes)
  int primitives = 0;  // primitive instances with triangles (OBJ: shape x material)
  std::int64_t triangles = 0;
  int draws = 0;
  int materials = 0;
  int skipped_point_primitives = 0;  // glTF primitives of mode POINTS; OBJ `p` elements
  int skipped_line_primitives = 0;   // glTF LINES/LINE_LOOP/LINE_STRIP; OBJ `l` elements
  int skipped_spot_lights = 0;
  std::int64_t degenerate_triangles = 0;  // zero world-space area: skipped
  int primitives_with_computed_normals = 0;
  int primitives_with_generated_tangents = 0;
  int textures_loaded = 0;  // images decoded into bump maps
  // A sphere holding every kept vertex: centre of their axis-aligned box,
  // radius = the largest distance of a vertex from it. Zero for an empty scene.
  golden::Vec3 bounds_centre;
  double bounds_radius = 0.0;
};

struct ImportedScene {
  std::vector<Vertex> vertices;
  std::vector<Triangle> triangles;
  std::vector<Draw> draws;
  std::vector<SceneMaterial> materials;
  std::optional<SceneCamera> camera;
  std::vector<SceneLight> lights;
  ImportSummary summary;
};

}  // namespace bm::scene
