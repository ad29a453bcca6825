#pragma once
// `bumpsim angular-map`: convert a height map or a normal map into the bump
// texture format of the angular unit (theta_n, phi_n codes), as a $readmemh
// file of one texel word per line, row 0 (the top row) first.
#include <iosfwd>
#include <string>

#include "bm/cli/bump_source.hpp"

namespace CLI {
class App;
}

namespace bm::cli {

struct AngularMapOptions {
  BumpSourceOptions bump;
  std::string params;
  std::string out;
};

CLI::App* add_angular_map_command(CLI::App& app, AngularMapOptions& options);
void run_angular_map(const AngularMapOptions& options, std::ostream& out);

}  // namespace bm::cli
