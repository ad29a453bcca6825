#include "bm/cli/tables_command.hpp"

#include <CLI/CLI.hpp>
#include <ostream>
#include <vector>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/rtl_build.hpp"
#include "bm/model/tables.hpp"

namespace bm::cli {

CLI::App* add_tables_command(CLI::App& app, TablesOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "tables", "Write every datapath table as a $readmemh file for the RTL, and a manifest");
  cmd->add_option("--params", o.params, "Parameter file (JSON)");
  cmd->add_option("--shininess", o.shininess, "Specular exponent the power table is built for")
      ->capture_default_str();
  cmd->add_option("--out-dir", o.out_dir, "Directory for the files (created if missing)")
      ->required();
  return cmd;
}

void run_tables(const TablesOptions& o, std::ostream& out) {
  const model::Params p = load_params(o.params);
  const double shininess =
      require_range("--shininess", parse_number("--shininess", o.shininess), 1, 1024);
  std::vector<model::GeneratedFile> files = model::table_images(p, shininess);
  nlohmann::ordered_json manifest;
  manifest["params"] = model::to_json(p);
  manifest["shininess"] = shininess;
  manifest["cordic_gain"] = model::make_tables(p, shininess).cordic_gain;
  manifest["derived"] = model::derived_json(p);
  for (const model::GeneratedFile& f : files) manifest["files"].push_back(f.name);
  files.push_back({"bm_tables.json", manifest.dump(2) + "\n"});
  for (const std::string& path : write_file_set(o.out_dir, files)) out << "wrote " << path << "\n";
}

}  // namespace bm::cli
