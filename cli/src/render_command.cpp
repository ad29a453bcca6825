#include "bm/cli/render_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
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
#include "bm/cli/memory_context.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/render.hpp"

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

// Over the pixels both images cover: a supersampled reference covers a few
// edge pixels more than a one-sample render.
Difference difference(const golden::RenderResult& a, const golden::RenderResult& b) {
  Difference d;
  long long n = 0;
  for (std::size_t k = 0; k < a.image.data.size(); ++k) {
    if (!a.covered.data[k] || !b.covered.data[k]) continue;
    const double e = std::fabs(a.image.data[k] - b.image.data[k]);
    d.max = std::fmax(d.max, e);
    d.mean += e;
    ++n;
  }
  if (n > 0) d.mean /= static_cast<double>(n);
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
                   const golden::RenderResult* blinn) {
  out << std::left << std::setw(9) << "method" << std::setw(34) << "file" << std::right
      << std::setw(10) << "fragments" << std::setw(10) << "mean I" << std::setw(14)
      << "max|dI| blinn" << std::setw(15) << "mean|dI| blinn" << std::setw(10) << "ms"
      << "\n";
  for (const MethodRun& r : runs) {
    out << std::left << std::setw(9) << golden::to_string(r.method) << std::setw(34) << r.path
        << std::right << std::setw(10) << r.result.shaded << std::fixed << std::setprecision(4)
        << std::setw(10) << mean_over_covered(r.result);
    if (blinn != nullptr) {
      const Difference d = difference(r.result, *blinn);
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

}  // namespace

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

golden::Light resolve_light(const RenderOptions& o, const golden::Scene& scene) {
  if (!o.point_light.empty()) {
    return golden::point_light(parse_vec3("--point-light", o.point_light));
  }
  const golden::Vec3 d = o.light.empty() ? scene.default_light : parse_vec3("--light", o.light);
  if (golden::length(d) == 0.0) throw UsageError("--light: the direction has zero length");
  return golden::directional_light(d);
}

// The light-vector treatment, the depth test and the material of the command
// line, checked.
void parse_shading(const RenderOptions& o, golden::RenderSettings& s) {
  s.light_vector = *golden::parse_light_vector(o.light_vector);
  s.depth = depth_test(o.view);
  s.material.ambient = require_range("--ambient", parse_number("--ambient", o.ambient), 0, 1);
  s.material.specular = require_range("--specular", parse_number("--specular", o.specular), 0, 1);
  s.material.shininess =
      require_range("--shininess", parse_number("--shininess", o.shininess), 1, 1024);
  s.sampler =
      o.sampler.empty() ? golden::SamplerMode::kNearest : *golden::parse_sampler_mode(o.sampler);
  s.blend = *golden::parse_blend_domain(o.blend);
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
  cmd->add_option("--sampler", o.sampler,
                  "Texture filter of peercy and angular: nearest (default), bilinear or "
                  "trilinear (mip chain of the normal map, level of detail per 2x2 quad); with "
                  "--impl fixed it replaces the parameter set's angular_unit.sampler")
      ->check(CLI::IsMember({"nearest", "bilinear", "trilinear"}));
  cmd->add_option("--blend", o.blend,
                  "How a filtered sample blends its texels: vector (renormalized) or angle "
                  "(theta, phi blended directly)")
      ->check(CLI::IsMember({"vector", "angle"}))
      ->capture_default_str();
  cmd->add_option("--supersample", o.supersample,
                  "Blinn's samples per pixel in each direction, 1 to 16: the filtered reference "
                  "(each pixel the mean of K x K samples)")
      ->check(CLI::Range(1, golden::kMaxSupersample))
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

RenderJob prepare_render(const RenderOptions& o, BumpMaking making) {
  if (is_scene_file(o.scene)) return prepare_file_render(o);
  // Everything that can be checked before the work starts is checked first.
  RenderJob job;
  job.kind = *golden::parse_scene(o.scene);
  image_format_of("--out", o.out);
  golden::RenderSettings& s = job.settings;
  parse_shading(o, s);
  if (!o.size.empty()) parse_size("--size", o.size, kMaxImageDimension);

  BumpPlan plan = plan_bump_source(o.bump, default_map_size(o, job.kind));
  const golden::GradientSource& source = plan.gradients();
  const Size image = resolve_image_size(o, job.kind, {source.width(), source.height()});
  s.width = image.width;
  s.height = image.height;
  job.scene = golden::make_scene(job.kind, image.width, image.height);
  s.light = resolve_light(o, job.scene);
  if (making == BumpMaking::kPlanned) {
    job.texture.edge = plan.edge();
    job.bump_description = plan.description();  // without the flat warning until it is made
    job.bump_plan.emplace(std::move(plan));
  } else {
    golden::GradientMap gradients = golden::gradient_map(source);
    job.bump_description = plan.description();
    job.texture = golden::make_bump_texture(std::move(gradients), plan.edge());
  }
  return job;
}

std::vector<NamedPath> render_inputs(const RenderOptions& o, const std::string& params_option,
                                     const std::string& params) {
  return {{"--height-map", o.bump.height_map},
          {"--normal-map", o.bump.normal_map},
          {"--scene", is_scene_file(o.scene) ? o.scene : std::string()},
          {params_option, params}};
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

namespace {

// --supersample, checked against the image size it multiplies.
int supersample_factor(const RenderOptions& o, const golden::RenderSettings& s) {
  const int k = o.supersample;
  if (static_cast<long long>(s.width) * k > kMaxImageDimension ||
      static_cast<long long>(s.height) * k > kMaxImageDimension) {
    throw UsageError("--supersample " + std::to_string(k) + ": " + std::to_string(s.width) + "x" +
                     std::to_string(s.height) + " samples " + std::to_string(k) +
                     " times over exceed " + std::to_string(kMaxImageDimension) + " per side");
  }
  return k;
}

}  // namespace

void run_render(const RenderOptions& o, std::ostream& out) {
  const MemoryContext phase("rendering " + o.scene + (o.size.empty() ? "" : " at " + o.size));
  if (o.impl == "fixed") {
    run_render_fixed(o, out);
    return;
  }
  if (!o.params.empty()) throw UsageError("--params applies to --impl fixed");
  RenderJob job = prepare_render(o);
  const std::vector<golden::Camera> cameras = frame_cameras(job.scene, o.view);
  const int frames = static_cast<int>(cameras.size());
  golden::RenderSettings& s = job.settings;
  const int supersample = supersample_factor(o, s);
  print_import_summary(out, "bumpsim render", job);
  out << "bumpsim render: " << describe(job, o) << ", light vector " << o.light_vector;
  if (s.sampler != golden::SamplerMode::kNearest) {
    out << ", sampler " << golden::to_string(s.sampler) << " (" << o.blend << " blend)";
  }
  if (supersample > 1) out << ", blinn " << supersample << "x" << supersample << " supersampled";
  if (frames > 1) out << ", " << frames << " frames";
  out << "\n";

  // Checked before the work: every file this run will write.
  std::vector<NamedPath> outputs;
  for (int k = 0; k < frames; ++k) {
    for (golden::Method m : kAllMethods) {
      if (o.method != "all" && o.method != golden::to_string(m)) continue;
      const std::string path = o.method == "all" ? tagged_path(o.out, golden::to_string(m)) : o.out;
      outputs.push_back({"--out", frame_path(path, k, frames)});
    }
  }
  refuse_overwriting_inputs(outputs, render_inputs(o, "--params", o.params));

  // All images or none: they appear together when the last one is written.
  OutputSet files;
  long long shaded = 0;
  double milliseconds = 0.0;
  for (int k = 0; k < frames; ++k) {
    job.scene.camera = cameras[static_cast<std::size_t>(k)];
    std::vector<MethodRun> runs;
    for (golden::Method m : kAllMethods) {
      if (o.method != "all" && o.method != golden::to_string(m)) continue;
      const std::string path = o.method == "all" ? tagged_path(o.out, golden::to_string(m)) : o.out;
      MethodRun run{m, frame_path(path, k, frames), {}};
      s.method = m;
      s.supersample = m == golden::Method::kBlinn ? supersample : 1;
      const auto start = std::chrono::steady_clock::now();
      run.result = golden::render(job.scene, job.texture, s);
      run.milliseconds =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      runs.push_back(std::move(run));
    }
    for (MethodRun& r : runs) {
      r.clipped = write_intensity_image(files, r.path, r.result.image);
      shaded += r.result.shaded;
      milliseconds += r.milliseconds;
    }
    if (frames > 1) {
      const golden::Camera& c = job.scene.camera;
      out << "bumpsim render:" << frame_label(k, frames) << ", eye (" << c.eye.x << ", " << c.eye.y
          << ", " << c.eye.z << ")\n";
    }
    const golden::RenderResult* blinn =
        runs.front().method == golden::Method::kBlinn ? &runs.front().result : nullptr;
    print_summary(out, runs, blinn);
    out << "bumpsim render:" << frame_label(k, frames) << " "
        << describe_visibility(runs.front().result.raster, s.depth) << "\n";
  }
  const std::size_t images = files.paths().size();
  files.commit();
  if (frames > 1) {
    out << "bumpsim render: total " << frames << " frames, " << images << " images, " << shaded
        << " fragments shaded, " << std::fixed << std::setprecision(1) << milliseconds << " ms\n";
  }
}

}  // namespace bm::cli
