#include "bm/cli/render_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <utility>
#include <vector>

#include "bm/cli/image_io.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/render.hpp"
#include "bm/scene/import_scene.hpp"

namespace bm::cli {

namespace {

constexpr golden::Method kAllMethods[] = {golden::Method::kBlinn, golden::Method::kPeercy,
                                          golden::Method::kAngular};

struct MethodRun {
  golden::Method method;
  std::string path;
  golden::RenderResult result;
  double milliseconds = 0.0;
  long long clipped = 0;
};

const std::vector<std::string> kBuiltinScenes = {"flat", "plane", "sphere", "torus", "banded"};

golden::Light resolve_light(const RenderOptions& o, const golden::Scene& scene) {
  if (!o.point_light.empty()) {
    return golden::point_light(parse_vec3("--point-light", o.point_light));
  }
  const golden::Vec3 d = o.light.empty() ? scene.default_light : parse_vec3("--light", o.light);
  if (golden::length(d) == 0.0) throw UsageError("--light: the direction has zero length");
  return golden::directional_light(d);
}

Size resolve_image_size(const RenderOptions& o, golden::SceneKind kind, Size map_size) {
  if (kind != golden::SceneKind::kFlat) {
    return o.size.empty() ? Size{512, 512} : parse_size("--size", o.size, kMaxImageDimension);
  }
  // flat draws one pixel per texel.
  if (!o.size.empty()) {
    const Size s = parse_size("--size", o.size, kMaxImageDimension);
    if (s.width != map_size.width || s.height != map_size.height) {
      throw UsageError("--size " + o.size + " differs from the " + std::to_string(map_size.width) +
                       "x" + std::to_string(map_size.height) +
                       " bump map; the flat scene draws one pixel per texel");
    }
  }
  return map_size;
}

// On `flat` a built-in map is generated at the image size (--size) unless
// --map-size says otherwise.
Size default_map_size(const RenderOptions& o, golden::SceneKind kind) {
  if (kind == golden::SceneKind::kFlat && !o.size.empty() && o.bump.map_size.empty()) {
    return parse_size("--size", o.size, kMaxImageDimension);
  }
  return {256, 256};
}

struct Difference {
  double max = 0.0;
  double mean = 0.0;
};

Difference difference(const golden::Image& a, const golden::Image& b) {
  Difference d;
  for (std::size_t k = 0; k < a.data.size(); ++k) {
    const double e = std::fabs(a.data[k] - b.data[k]);
    d.max = std::fmax(d.max, e);
    d.mean += e;
  }
  d.mean /= static_cast<double>(a.data.size());
  return d;
}

double mean_over_covered(const golden::RenderResult& r) {
  double sum = 0.0;
  long long n = 0;
  for (std::size_t k = 0; k < r.image.data.size(); ++k) {
    if (r.covered.data[k]) {
      sum += r.image.data[k];
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

void print_summary(std::ostream& out, const std::vector<MethodRun>& runs,
                   const golden::Image* blinn) {
  out << std::left << std::setw(9) << "method" << std::setw(34) << "file" << std::right
      << std::setw(10) << "fragments" << std::setw(10) << "mean I" << std::setw(14)
      << "max|dI| blinn" << std::setw(15) << "mean|dI| blinn" << std::setw(10) << "ms"
      << "\n";
  for (const MethodRun& r : runs) {
    out << std::left << std::setw(9) << golden::to_string(r.method) << std::setw(34) << r.path
        << std::right << std::setw(10) << r.result.shaded << std::fixed << std::setprecision(4)
        << std::setw(10) << mean_over_covered(r.result);
    if (blinn != nullptr) {
      const Difference d = difference(r.result.image, *blinn);
      out << std::scientific << std::setprecision(2) << std::setw(14) << d.max << std::setw(15)
          << d.mean;
    } else {
      out << std::setw(14) << "-" << std::setw(15) << "-";
    }
    out << std::fixed << std::setprecision(1) << std::setw(10) << r.milliseconds << "\n";
    out.unsetf(std::ios::floatfield);
  }
  for (const MethodRun& r : runs) {
    if (r.clipped > 0) {
      out << "note: " << r.path << ": " << r.clipped
          << " pixels outside [0, 1] clipped to fit 8-bit PNG; write .pfm for exact values\n";
    }
  }
}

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

CLI::Option* add_scene_option(CLI::App& command, std::string& scene,
                              const std::string& description) {
  const CLI::Validator check(
      [](std::string& value) -> std::string {
        if (is_scene_file(value)) return {};
        if (std::find(kBuiltinScenes.begin(), kBuiltinScenes.end(), value) !=
            kBuiltinScenes.end()) {
          return {};
        }
        return "'" + value +
               "' is neither a built-in scene (flat, plane, sphere, torus, banded) nor a scene "
               "file (.gltf, .glb, .obj)";
      },
      "SCENE", "scene");
  return command.add_option("--scene", scene, description)->check(check)->capture_default_str();
}

namespace {

// The light-vector treatment, the depth test and the material of the command
// line, checked.
void parse_shading(const RenderOptions& o, golden::RenderSettings& s) {
  s.light_vector = *golden::parse_light_vector(o.light_vector);
  s.depth = depth_test(o.view);
  s.material.ambient = require_range("--ambient", parse_number("--ambient", o.ambient), 0, 1);
  s.material.specular = require_range("--specular", parse_number("--specular", o.specular), 0, 1);
  s.material.shininess =
      require_range("--shininess", parse_number("--shininess", o.shininess), 1, 1024);
}

}  // namespace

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

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scene with the golden float reference. --method all (the default) renders "
      "every method and compares each with Blinn's.");
  add_bump_source_options(*cmd, o.bump);
  add_scene_option(*cmd, o.scene,
                   "flat (one pixel per texel, frame = identity), plane, sphere, torus, banded "
                   "(the torus as five draws with their own materials; --ambient, --specular and "
                   "--shininess do not apply), or a scene file .gltf, .glb or .obj (its "
                   "materials, camera, first light and first bump map)");
  cmd->add_option("--method", o.method, "blinn, peercy, angular or all")
      ->check(CLI::IsMember({"blinn", "peercy", "angular", "all"}))
      ->capture_default_str();
  cmd->add_option("--light-vector", o.light_vector,
                  "Peercy/angular light vector: exact (per-pixel frame), interpolated, "
                  "renormalized")
      ->check(CLI::IsMember({"exact", "interpolated", "renormalized"}))
      ->capture_default_str();
  auto* light = cmd->add_option("--light", o.light,
                                "Direction towards a directional light, x,y,z (world; on flat "
                                "+x right, +y up, +z to the viewer; default upper left)");
  auto* point = cmd->add_option("--point-light", o.point_light, "Position of a point light, x,y,z");
  light->excludes(point);
  cmd->add_option("--ambient", o.ambient, "Ambient term in [0, 1]")->capture_default_str();
  cmd->add_option("--specular", o.specular,
                  "Specular weight in [0, 1] (replaces a scene file's when given)")
      ->each([&o](const std::string&) { o.specular_given = true; })
      ->capture_default_str();
  cmd->add_option("--shininess", o.shininess,
                  "Specular exponent in [1, 1024] (replaces a scene file's when given)")
      ->each([&o](const std::string&) { o.shininess_given = true; })
      ->capture_default_str();
  cmd->add_option("--size", o.size,
                  "Image size WxH, at most 8192x8192 (default 512x512; on flat the map's size)");
  cmd->add_option("--out", o.out,
                  "Output .png (8-bit) or .pfm (float); with --method all, -<method> is added "
                  "to the name")
      ->capture_default_str();
  cmd->add_option("--impl", o.impl,
                  "golden (float reference) or fixed (the bit-accurate datapath, angular method)")
      ->check(CLI::IsMember({"golden", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--params", o.params, "Datapath parameter file (JSON) for --impl fixed");
  add_view_options(*cmd, o.view);
  return cmd;
}

RenderJob prepare_render(const RenderOptions& o) {
  if (is_scene_file(o.scene)) return prepare_file_render(o);
  // Everything that can be checked before the work starts is checked first.
  RenderJob job;
  job.kind = *golden::parse_scene(o.scene);
  image_format_of("--out", o.out);
  golden::RenderSettings& s = job.settings;
  parse_shading(o, s);
  if (!o.size.empty()) parse_size("--size", o.size, kMaxImageDimension);

  BumpSource bump = load_bump_source(o.bump, default_map_size(o, job.kind));
  job.bump_description = bump.description;
  const Size image = resolve_image_size(o, job.kind, {bump.gradients.width, bump.gradients.height});
  s.width = image.width;
  s.height = image.height;
  job.scene = golden::make_scene(job.kind, image.width, image.height);
  s.light = resolve_light(o, job.scene);
  job.texture = golden::make_bump_texture(std::move(bump.gradients), bump.edge);
  return job;
}

std::string describe(const RenderJob& job, const RenderOptions& o) {
  std::ostringstream out;
  const golden::Light& l = job.settings.light;
  out << "scene " << o.scene << " " << job.settings.width << "x" << job.settings.height << ", bump "
      << job.bump_description << ", "
      << (l.kind == golden::LightKind::kPoint ? "point light at (" : "light towards (") << l.v.x
      << ", " << l.v.y << ", " << l.v.z << ")";
  return out.str();
}

void run_render(const RenderOptions& o, std::ostream& out) {
  if (o.impl == "fixed") {
    run_render_fixed(o, out);
    return;
  }
  if (!o.params.empty()) throw UsageError("--params applies to --impl fixed");
  RenderJob job = prepare_render(o);
  const std::vector<golden::Camera> cameras = frame_cameras(job.scene, o.view);
  const int frames = static_cast<int>(cameras.size());
  golden::RenderSettings& s = job.settings;
  print_import_summary(out, "bumpsim render", job);
  out << "bumpsim render: " << describe(job, o) << ", light vector " << o.light_vector;
  if (frames > 1) out << ", " << frames << " frames";
  out << "\n";

  // All images or none: a failure on a later file or frame removes the
  // earlier ones.
  std::vector<std::string> written;
  long long shaded = 0;
  double milliseconds = 0.0;
  try {
    for (int k = 0; k < frames; ++k) {
      job.scene.camera = cameras[static_cast<std::size_t>(k)];
      std::vector<MethodRun> runs;
      for (golden::Method m : kAllMethods) {
        if (o.method != "all" && o.method != golden::to_string(m)) continue;
        const std::string path = o.method == "all" ? tagged_path(o.out, golden::to_string(m)) : o.out;
        MethodRun run{m, frame_path(path, k, frames), {}};
        s.method = m;
        const auto start = std::chrono::steady_clock::now();
        run.result = golden::render(job.scene, job.texture, s);
        run.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        runs.push_back(std::move(run));
      }
      for (MethodRun& r : runs) {
        r.clipped = write_intensity_image(r.path, r.result.image);
        written.push_back(r.path);
        shaded += r.result.shaded;
        milliseconds += r.milliseconds;
      }
      if (frames > 1) {
        const golden::Camera& c = job.scene.camera;
        out << "bumpsim render:" << frame_label(k, frames) << ", eye (" << c.eye.x << ", "
            << c.eye.y << ", " << c.eye.z << ")\n";
      }
      const golden::Image* blinn =
          runs.front().method == golden::Method::kBlinn ? &runs.front().result.image : nullptr;
      print_summary(out, runs, blinn);
      out << "bumpsim render:" << frame_label(k, frames) << " "
          << describe_visibility(runs.front().result.raster, s.depth) << "\n";
    }
  } catch (...) {
    for (const std::string& path : written) std::remove(path.c_str());
    throw;
  }
  if (frames > 1) {
    out << "bumpsim render: total " << frames << " frames, " << written.size() << " images, "
        << shaded << " fragments shaded, " << std::fixed << std::setprecision(1) << milliseconds
        << " ms\n";
  }
}

}  // namespace bm::cli
