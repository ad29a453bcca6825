// Scene files (bm::scene) as the render job's golden scene: the mesh, its
// draws and materials, camera, light and bump map, and the one-line import
// summary every command prints.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bm/cli/image_io.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/golden/error.hpp"
#include "bm/scene/import_scene.hpp"

namespace bm::cli {

namespace {

// ---------------------------------------------------------------------------
// Scene files (bm::scene) as golden scenes.
//
// - Vertices: p and n as imported; uv = (u, 1 - v), since the file's v grows
//   down the image and golden's up; the file's tangent t and handedness w as
//   the mesh's tangents, so b = w (n x t) points up the image, along golden's
//   +v (the `flat` scene's frame: t = +x right, b = +y up). The mesh has no
//   surface: Blinn's method uses each triangle's own P_u and P_v.
// - Draws become the scene's parts, one material each: the file's specular and
//   shininess unless --specular or --shininess is given, --ambient always.
// - Camera: the file's (perspective yfov, orthographic ymag). Its aspect
//   (aspectRatio, or xmag / ymag) sets the image width when --size is not
//   given (512 rows); with --size the image's aspect is used and the summary
//   says the file's was replaced. An orthographic znear of 0 becomes
//   kOrthographicNear * zfar, because golden's camera needs near > 0; it only
//   clips what lies that close to the eye. Without one, the automatic view:
//   the bounding sphere (centre c, radius r) seen from +z (glTF's front),
//   up +y, fov 40 degrees, eye at c + (0, 0, d) with d = r / sin(20 degrees)
//   so that the sphere fills the height, near (d - r) / 2, far 2 (d + r).
// - Light: --light or --point-light; else the file's first light; else the
//   default towards the upper left and the viewer: -right + up - forward of
//   the camera's view.
// - Bump map: --height-map, --normal-map or --bump when given; else the first
//   bump map of the draws' materials, in drawing order; else the built-in
//   default (bricks 256x256). The pipeline holds one texture per frame, so a
//   scene with more distinct maps is drawn with the first and the import
//   summary says so.
// - Back faces are culled, except in the draws of double-sided materials,
//   where they are shaded as the surface's other side (golden::back_side).

constexpr double kOrthographicNear = 1e-6;
constexpr double kAutoFovDegrees = 40.0;
constexpr double kPi = 3.14159265358979323846;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

golden::Camera file_camera(const scene::ImportedScene& imported, const std::string& path,
                           std::string& which) {
  golden::Camera c;
  if (imported.camera) {
    c = imported.camera->camera;
    which = "camera '" + imported.camera->name + "'";
    if (c.orthographic) {
      c.half_height = std::fabs(c.half_height);
      if (!(c.near_plane > 0.0)) c.near_plane = kOrthographicNear * c.far_plane;
    }
  } else {
    const double r = imported.summary.bounds_radius;
    const golden::Vec3 centre = imported.summary.bounds_centre;
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw golden::InputError(path + ": the scene's triangles span no volume to frame");
    }
    const double d = r / std::sin(0.5 * kAutoFovDegrees * kPi / 180.0);
    c.eye = centre + golden::Vec3{0.0, 0.0, d};
    c.target = centre;
    c.up = {0.0, 1.0, 0.0};
    c.fov_y_degrees = kAutoFovDegrees;
    c.near_plane = 0.5 * (d - r);
    c.far_plane = 2.0 * (d + r);
    which = "automatic camera from +z";
  }
  try {
    golden::validate(c);
  } catch (const golden::InputError& e) {
    throw golden::InputError(path + ": " + which + ": " + e.what());
  }
  return c;
}

golden::Mesh file_mesh(const scene::ImportedScene& imported) {
  golden::Mesh mesh;
  mesh.vertices.reserve(imported.vertices.size());
  mesh.tangents.reserve(imported.vertices.size());
  for (const scene::Vertex& v : imported.vertices) {
    mesh.vertices.push_back({v.p, v.n, {v.uv.x, 1.0 - v.uv.y}});
    mesh.tangents.push_back({v.t, v.w});
  }
  mesh.triangles = imported.triangles;
  return mesh;
}

std::vector<golden::ScenePart> file_parts(const scene::ImportedScene& imported,
                                          const RenderOptions& o, const golden::Material& settings,
                                          const std::string& path) {
  std::vector<golden::ScenePart> parts;
  int next = 0;
  for (const scene::Draw& d : imported.draws) {
    if (d.first_triangle != next) {
      throw golden::InputError(path + ": draws do not cover the triangles in order");
    }
    next += d.triangle_count;
    golden::Material m = imported.materials.at(static_cast<std::size_t>(d.material)).shading;
    m.ambient = settings.ambient;
    if (o.specular_given) m.specular = settings.specular;
    if (o.shininess_given) m.shininess = settings.shininess;
    parts.push_back({d.first_triangle, m,
                     imported.materials.at(static_cast<std::size_t>(d.material)).double_sided});
  }
  return parts;
}

// The first bump map in drawing order (its material's index), and how many
// distinct maps the draws use.
int first_bump_material(const scene::ImportedScene& imported, int& distinct) {
  int first = -1;
  std::vector<const scene::BumpMap*> seen;
  for (const scene::Draw& d : imported.draws) {
    const auto& bump = imported.materials.at(static_cast<std::size_t>(d.material)).bump;
    if (!bump) continue;
    if (first < 0) first = d.material;
    const bool same = std::any_of(seen.begin(), seen.end(), [&](const scene::BumpMap* b) {
      return b->source == bump->source && b->kind == bump->kind && b->scale == bump->scale &&
             b->wrap_s == bump->wrap_s && b->wrap_t == bump->wrap_t;
    });
    if (!same) seen.push_back(&*bump);
  }
  distinct = static_cast<int>(seen.size());
  return first;
}

std::string import_summary(const scene::ImportedScene& imported, const std::string& path,
                           const std::string& camera, const std::string& light,
                           const std::string& bump, int distinct_maps) {
  const scene::ImportSummary& s = imported.summary;
  std::ostringstream out;
  out << path << ": " << s.triangles << " triangles, " << s.draws << " draw(s), " << s.materials
      << " material(s); normals computed for " << s.primitives_with_computed_normals
      << " and tangents generated for " << s.primitives_with_generated_tangents << " of "
      << s.primitives << " primitive(s); skipped " << s.skipped_point_primitives << " point and "
      << s.skipped_line_primitives << " line primitive(s), " << s.degenerate_triangles
      << " degenerate triangle(s), " << s.skipped_spot_lights << " spot light(s); " << camera
      << "; " << light << "; bump " << bump;
  if (distinct_maps > 1) {
    out << "; " << distinct_maps
        << " distinct bump maps in the materials: every draw uses the first (one texture per "
           "frame)";
  }
  const auto double_sided =
      std::count_if(imported.materials.begin(), imported.materials.end(),
                    [](const scene::SceneMaterial& m) { return m.double_sided; });
  if (double_sided > 0) {
    out << "; " << double_sided << " double-sided material(s), their back faces drawn";
  }
  return out.str();
}

}  // namespace

bool is_scene_file(const std::string& scene) {
  const std::string s = lower(scene);
  for (const char* ext : {".gltf", ".glb", ".obj"}) {
    const std::string e = ext;
    if (s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

RenderJob prepare_file_render(const RenderOptions& o) {
  RenderJob job;
  job.kind = golden::SceneKind::kFile;
  image_format_of("--out", o.out);
  golden::RenderSettings& s = job.settings;
  parse_shading(o, s);
  const Size image =
      o.size.empty() ? Size{512, 512} : parse_size("--size", o.size, kMaxImageDimension);
  s.width = image.width;
  s.height = image.height;
  std::optional<golden::Light> given;
  if (!o.point_light.empty() || !o.light.empty()) {
    golden::Scene unused;
    given = resolve_light(o, unused);
  }
  if (bump_source_given(o.bump)) load_bump_source(o.bump, {256, 256});  // fail before importing

  const scene::ImportedScene imported = scene::import_scene(o.scene);
  if (imported.triangles.empty()) {
    throw golden::InputError(o.scene + ": the scene has no triangles to draw");
  }
  golden::Scene& sc = job.scene;
  sc.kind = golden::SceneKind::kFile;
  sc.mesh = file_mesh(imported);
  sc.parts = file_parts(imported, o, s.material, o.scene);
  std::string camera;
  sc.camera = file_camera(imported, o.scene, camera);
  // The file camera's aspect (perspective aspectRatio, orthographic
  // xmag / ymag) sets the default image width at 512 rows; a --size of
  // another aspect wins, and the summary says so.
  if (imported.camera) {
    const scene::SceneCamera& fc = *imported.camera;
    std::optional<double> aspect = fc.aspect_ratio;
    if (sc.camera.orthographic && fc.xmag != 0.0 && fc.ymag != 0.0) {
      aspect = std::fabs(fc.xmag / fc.ymag);
    }
    if (aspect && std::isfinite(*aspect) && *aspect > 0.0) {
      if (o.size.empty()) {
        s.width = static_cast<int>(
            std::clamp(std::lround(512.0 * *aspect), 1L, static_cast<long>(kMaxImageDimension)));
        s.height = 512;
      } else if (std::fabs(*aspect * s.height - s.width) >= 1.0) {
        std::ostringstream note;
        note << " (its aspect " << *aspect << " replaced by the image's "
             << static_cast<double>(s.width) / s.height << ")";
        camera += note.str();
      }
    }
  }
  const golden::ViewBasis view = golden::view_basis(sc.camera);
  sc.default_light = -1.0 * view.right + view.up - view.forward;

  std::string light;
  if (given) {
    s.light = *given;
    light = "light from the command line";
  } else if (!imported.lights.empty()) {
    s.light = imported.lights.front().light;
    light = "file light '" + imported.lights.front().name + "'";
  } else {
    s.light = golden::directional_light(sc.default_light);
    light = "default light";
  }

  int distinct = 0;
  const int material = first_bump_material(imported, distinct);
  BumpSource bump;
  std::string which;
  if (bump_source_given(o.bump)) {
    bump = load_bump_source(o.bump, {256, 256});
    which = "from the command line";
    distinct = 0;
  } else if (material >= 0) {
    const scene::SceneMaterial& m = imported.materials[static_cast<std::size_t>(material)];
    bump = bump_source_from_map(*m.bump, m.name, o.bump);
    which = "of material '" + m.name + "'";
  } else {
    bump = load_bump_source(o.bump, {256, 256});
    which = "built-in (no material has a bump map)";
  }
  job.bump_description = bump.description;
  job.texture = golden::make_bump_texture(std::move(bump.gradients), bump.edge);
  job.import_summary = import_summary(imported, o.scene, camera, light, which, distinct);
  return job;
}

void print_import_summary(std::ostream& out, const std::string& command, const RenderJob& job) {
  if (!job.import_summary.empty()) out << command << ": import " << job.import_summary << "\n";
}

}  // namespace bm::cli
