#include "bm/cli/params_command.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <ostream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

CLI::App* add_params_command(CLI::App& app, ParamsOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "params",
      "Print the effective datapath parameter set (defaults overridden by --params) as JSON, "
      "with derived figures such as the total table bytes");
  cmd->add_option("--params", o.params, "Parameter file (JSON); only the keys it names change");
  cmd->add_option("--out", o.out, "Write the parameter set (without derived figures) to this file");
  return cmd;
}

void run_params(const ParamsOptions& o, std::ostream& out) {
  const model::Params p = load_params(o.params);
  if (!o.out.empty()) {
    write_text_atomically(o.out, model::to_json(p).dump(2) + "\n");
  }
  nlohmann::ordered_json report;
  report["params"] = model::to_json(p);
  report["derived"] = model::derived_json(p);
  out << report.dump(2) << "\n";
}

}  // namespace bm::cli
