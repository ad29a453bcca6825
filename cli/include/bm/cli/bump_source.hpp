#pragma once
// Where a command's bump map comes from: a height-map file, a normal-map file
// or a built-in procedural map, and the options that turn it into gradients.
#include <memory>
#include <optional>
#include <string>

#include "bm/cli/option_values.hpp"
#include "bm/golden/gradient.hpp"
#include "bm/golden/gradient_source.hpp"
#include "bm/scene/imported_scene.hpp"

namespace CLI {
class App;
}

namespace bm::cli {

struct BumpSourceOptions {
  std::string height_map;  // file
  std::string normal_map;  // file
  std::string builtin = "bricks";
  std::string filter = "central";
  std::string edge = "wrap";
  std::string bump_scale;  // empty: 4 for height maps, 1 for normal maps
  std::string map_size;    // built-in maps only; empty: the command's default
  // Set when the command line names them (a scene file's own map and wrap
  // modes give way to them only then).
  bool builtin_given = false;
  bool edge_given = false;
};

void add_bump_source_options(CLI::App& command, BumpSourceOptions& options);

struct BumpSource {
  golden::GradientMap gradients;
  golden::Edge edge = golden::Edge::kWrap;
  std::string description;  // for summaries, e.g. "bricks 256x256, central, scale 4"
};

// A bump map read or described but not made: its gradients come a band of
// rows at a time (a built-in map's heights too), so that a consumer that
// converts them as they come holds neither heights nor gradients whole.
class BumpPlan {
 public:
  BumpPlan(std::unique_ptr<golden::GradientSource> gradients, golden::Edge edge,
           std::string description, std::string flat_warning);

  const golden::GradientSource& gradients() const;
  golden::Edge edge() const { return edge_; }
  // E.g. "bricks 256x256, central, scale 4, wrap"; once every row has been
  // made, with the warning that the map is flat if every gradient was 0.
  std::string description() const;

 private:
  std::shared_ptr<const golden::GradientSource> watch_;
  golden::Edge edge_;
  std::string description_;
  std::string flat_warning_;
};

// Loads or describes the map (a file is read now; a built-in map is made as
// its rows are asked for). default_size applies to built-in maps when
// --map-size is not given.
BumpPlan plan_bump_source(const BumpSourceOptions& options, Size default_size);

// The plan's gradients made whole.
BumpSource load_bump_source(const BumpSourceOptions& options, Size default_size);

// True when the options name a file rather than a built-in map.
bool bump_source_is_file(const BumpSourceOptions& options);

// True when the command line chose the bump map (--height-map, --normal-map
// or --bump), which then replaces a scene file's.
bool bump_source_given(const BumpSourceOptions& options);

// A scene file's bump map as gradients, the way load_bump_source reads the
// same image from a file. Height maps: heights = sample (in [0, 1]) times the
// map's scale, then --filter and --bump-scale (default 4). Normal maps:
// n = 2c - 1, x and y times the map's scale (glTF normalTexture.scale), then
// F = (-n_x/n_z, -n_y/n_z) times --bump-scale (default 1); 8-bit samples
// decode exactly as an RGB8 PNG does. Edges: --edge when given, else clamp if
// both of the map's wrap modes clamp, wrap otherwise (mirrored repeat and a
// mix of modes are approximated by wrap, and the description says so).
// material names the material in errors and in the description.
BumpSource bump_source_from_map(const scene::BumpMap& map, const std::string& material,
                                const BumpSourceOptions& options);

}  // namespace bm::cli
