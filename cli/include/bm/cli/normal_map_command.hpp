#pragma once
// `bumpsim normal-map`: bake a height map into an RGB8 normal map (OpenGL
// convention), the input format of --normal-map.
#include <iosfwd>
#include <string>

#include "bm/cli/bump_source.hpp"

namespace CLI {
class App;
}

namespace bm::cli {

struct NormalMapOptions {
  BumpSourceOptions bump;
  std::string out;
};

CLI::App* add_normal_map_command(CLI::App& app, NormalMapOptions& options);
void run_normal_map(const NormalMapOptions& options, std::ostream& out);

}  // namespace bm::cli
