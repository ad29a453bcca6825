#pragma once
// `bumpsim params`: the effective parameter set as JSON, with its derived
// figures (tables and their bytes), as a starting point for a study; or,
// with --describe, what every key means (param_docs.hpp).
#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace bm::cli {

struct ParamsOptions {
  std::string params;  // file; empty: defaults
  std::string out;     // file; empty: standard output
  bool describe = false;  // every key's unit, range, default and meaning
  bool markdown = false;  // --describe as the README's table
};

CLI::App* add_params_command(CLI::App& app, ParamsOptions& options);
void run_params(const ParamsOptions& options, std::ostream& out);

}  // namespace bm::cli
