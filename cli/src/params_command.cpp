#include "bm/cli/params_command.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <ostream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/param_docs.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

CLI::App* add_params_command(CLI::App& app, ParamsOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "params",
      "Print the effective datapath parameter set (defaults overridden by --params) as JSON, "
      "with derived figures such as the total table bytes");
  cmd->add_option("--params", o.params, "Parameter file (JSON); only the keys it names change");
  cmd->add_option("--out", o.out, "Write the parameter set (without derived figures) to this file");
  cmd->add_flag("--describe", o.describe,
                "Print every key with its unit, range, default (of --params), whether a verilated "
                "build fixes it, and its meaning");
  cmd->add_flag("--markdown", o.markdown, "With --describe: as the README's Markdown table");
  return cmd;
}

void run_params(const ParamsOptions& o, std::ostream& out) {
  if (o.markdown && !o.describe) throw UsageError("--markdown: only with --describe");
  const model::Params p = load_params(o.params);
  if (o.describe) {
    if (!o.out.empty()) throw UsageError("--describe prints the keys; it writes no --out file");
    out << (o.markdown ? model::param_table_markdown(p) : model::param_table_text(p));
    return;
  }
  if (!o.out.empty()) {
    write_text_atomically(o.out, model::to_json(p).dump(2) + "\n");
  }
  nlohmann::ordered_json report;
  report["params"] = model::to_json(p);
  report["derived"] = model::derived_json(p);
  out << report.dump(2) << "\n";
}

}  // namespace bm::cli
