#pragma once
// `bumpsim render`: render a scene with one or every golden method, write the
// images and print a summary that compares each method with Blinn's.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "bm/cli/bump_source.hpp"
#include "bm/cli/input_output_paths.hpp"
#include "bm/cli/view_options.hpp"
#include "bm/golden/render.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace bm::cli {

struct RenderOptions {
  BumpSourceOptions bump;
  std::string scene = "sphere";
  std::string method = "all";
  std::string light_vector = "renormalized";
  std::string light;        // direction towards the light, x,y,z
  std::string point_light;  // position, x,y,z
  std::string ambient = "0";
  std::string specular = "0";
  std::string shininess = "32";
  ViewOptions view;  // depth test, camera, frames
  // Set when the command line names them: only then do they replace a scene
  // file's own specular and shininess (--ambient always applies).
  bool specular_given = false;
  bool shininess_given = false;
  std::string size;  // empty: 512x512, or the map's size on `flat`
  std::string out = "render.png";
  std::string sampler;  // texture filter; empty: nearest (fixed: the parameter set's)
  std::string blend = "vector";     // blend domain of a filtered sample
  int supersample = 1;              // blinn's samples per pixel, per direction
  std::string impl = "golden";  // or "fixed": the bit-accurate datapath
  std::string params;           // parameter file for --impl fixed
};

// How prepare_render makes the bump map: whole (the golden renderers and the
// mip chain read its gradients), or as a plan whose rows the caller converts
// as they come (a built-in scene's map; a scene file's is made whole).
enum class BumpMaking { kWhole, kPlanned };

// A validated render: the scene, the bump texture and the settings.
struct RenderJob {
  golden::SceneKind kind = golden::SceneKind::kFlat;
  golden::Scene scene;
  // Its gradients are empty when the map is planned: `bump_plan` has them.
  golden::BumpTexture texture;
  std::optional<BumpPlan> bump_plan;
  golden::RenderSettings settings;
  std::string bump_description;
  // A scene file's one-line import summary; empty for a built-in scene.
  std::string import_summary;
};

// --point-light, else --light, else the scene's default direction.
golden::Light resolve_light(const RenderOptions& options, const golden::Scene& scene);
// The light-vector treatment, the depth test and the material of the
// command line, checked, into the settings.
void parse_shading(const RenderOptions& options, golden::RenderSettings& settings);

// True when --scene names a scene file: .gltf, .glb or .obj, in any case.
bool is_scene_file(const std::string& scene);

// Registers --scene: a built-in scene's name or a scene file.
CLI::Option* add_scene_option(CLI::App& command, std::string& scene,
                              const std::string& description);

// A scene file as a golden scene (file_scene.cpp documents the mapping):
// the mesh without a surface, its draws, camera, light and bump map. The
// options give the image size, the lights, the material overrides and the
// bump map that replaces the file's.
RenderJob prepare_file_render(const RenderOptions& options);

RenderJob prepare_render(const RenderOptions& options,
                         BumpMaking making = BumpMaking::kWhole);
// One line: scene, size, bump map and light.
std::string describe(const RenderJob& job, const RenderOptions& options);
// For a scene file, "<command>: <import summary>\n"; nothing otherwise.
void print_import_summary(std::ostream& out, const std::string& command, const RenderJob& job);

// The files a render or simulation reads: the bump map, the scene file and
// the parameter file (`params_option` names the last: --params or --config).
std::vector<NamedPath> render_inputs(const RenderOptions& options, const std::string& params_option,
                                     const std::string& params);

// Registers the subcommand; the caller runs run_render when it was chosen.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Validates everything, renders, then writes every output (so a late error
// leaves no file). Throws UsageError, FileError or golden::InputError.
void run_render(const RenderOptions& options, std::ostream& out);

// --impl fixed: the datapath's image, compared with the float angular method
// and with Blinn's reference (render_fixed.cpp).
void run_render_fixed(const RenderOptions& options, std::ostream& out);

}  // namespace bm::cli
