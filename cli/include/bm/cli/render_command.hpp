#pragma once
// `bumpsim render`: render a scene with one or every golden method, write the
// images and print a summary that compares each method with Blinn's.
#include <iosfwd>
#include <string>

#include "bm/cli/bump_source.hpp"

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
};

// Registers the subcommand; the caller runs run_render when it was chosen.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Validates everything, renders, then writes every output (so a late error
// leaves no file). Throws UsageError, FileError or golden::InputError.
void run_render(const RenderOptions& options, std::ostream& out);

}  // namespace bm::cli
