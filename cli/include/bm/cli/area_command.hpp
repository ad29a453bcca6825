#pragma once
// `bumpsim area`: the fitted area model's figures of a parameter set, per
// unit instance and for the whole pipe; `bumpsim area fit`, the fit of the
// model's coefficients to synthesized units (scripts/area-fit runs both).
#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace bm::cli {

struct AreaOptions {
  std::string params;
  std::string coefficients;  // default: the committed ones
  std::string units_json;    // the unit instances with their RTL parameters
  // area fit
  std::string samples;
  std::string heldout;
  std::string out;
  std::string report;
};

struct AreaCommands {
  CLI::App* area = nullptr;
  CLI::App* fit = nullptr;
};

AreaCommands add_area_command(CLI::App& app, AreaOptions& options);
void run_area(const AreaCommands& commands, const AreaOptions& options, std::ostream& out);

}  // namespace bm::cli
