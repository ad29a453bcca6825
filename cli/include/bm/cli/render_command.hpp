#pragma once
// `bumpsim render`: render a scene with one or every golden method, write the
// images and print a summary that compares each method with Blinn's.
#include <iosfwd>
#include <string>

#include "bm/cli/bump_source.hpp"
#include "bm/golden/render.hpp"

namespace CLI {
class App;
}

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
  std::string size;  // empty: 512x512, or the map's size on `flat`
  std::string out = "render.png";
  std::string impl = "golden";  // or "fixed": the bit-accurate datapath
  std::string params;           // parameter file for --impl fixed
};

// A validated render: the scene, the bump texture and the settings.
struct RenderJob {
  golden::SceneKind kind = golden::SceneKind::kFlat;
  golden::Scene scene;
  golden::BumpTexture texture;
  golden::RenderSettings settings;
  std::string bump_description;
};

RenderJob prepare_render(const RenderOptions& options);
// One line: scene, size, bump map and light.
std::string describe(const RenderJob& job, const RenderOptions& options);

// Registers the subcommand; the caller runs run_render when it was chosen.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Validates everything, renders, then writes every output (so a late error
// leaves no file). Throws UsageError, FileError or golden::InputError.
void run_render(const RenderOptions& options, std::ostream& out);

// --impl fixed: the datapath's image, compared with the float angular method
// and with Blinn's reference (render_fixed.cpp).
void run_render_fixed(const RenderOptions& options, std::ostream& out);

}  // namespace bm::cli
