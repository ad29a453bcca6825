#pragma once
// Where a command's bump map comes from: a height-map file, a normal-map file
// or a built-in procedural map, and the options that turn it into gradients.
#include <optional>
#include <string>

#include "bm/cli/option_values.hpp"
#include "bm/golden/gradient.hpp"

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
};

void add_bump_source_options(CLI::App& command, BumpSourceOptions& options);

struct BumpSource {
  golden::GradientMap gradients;
  golden::Edge edge = golden::Edge::kWrap;
  std::string description;  // for summaries, e.g. "bricks 256x256, central, scale 4"
};

// Loads or generates the map. default_size applies to built-in maps when
// --map-size is not given.
BumpSource load_bump_source(const BumpSourceOptions& options, Size default_size);

// True when the options name a file rather than a built-in map.
bool bump_source_is_file(const BumpSourceOptions& options);

}  // namespace bm::cli
