#include "bm/cli/tables_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/tables.hpp"

namespace bm::cli {

namespace {

struct TableFile {
  std::string name;
  std::string content;
};

}  // namespace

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
  const model::Tables t = model::make_tables(p, shininess);
  const model::AngularUnitParams& a = p.angular_unit;

  std::vector<TableFile> files{
      {"bm_cos.memh", model::readmemh(t.cos, a.cos_entry_bits,
                                      "quarter-wave cosine at bucket midpoints, u0." +
                                          std::to_string(a.cos_entry_bits))},
      {"bm_spec.memh", model::readmemh(t.spec, a.spec_entry_bits,
                                       "x^" + o.shininess + " at " + std::to_string(t.spec.size()) +
                                           " knots, u1." + std::to_string(a.spec_entry_bits - 1))},
      {"bm_atan.memh", model::readmemh(t.atan, a.angle_bits + a.cordic_guard_bits,
                                       "CORDIC atan(2^-i) in 2^" +
                                           std::to_string(a.angle_bits + a.cordic_guard_bits) +
                                           " units of a turn")}};
  files.push_back(
      {"bm_gain.memh", model::readmemh({t.cordic_gain}, a.cordic_frac_bits + 2,
                                       "CORDIC gain K, u2." + std::to_string(a.cordic_frac_bits))});
  if (!t.rsqrt.empty()) {
    files.push_back(
        {"bm_rsqrt.memh", model::readmemh(t.rsqrt, p.light_unit.renorm_entry_bits,
                                          "1/sqrt(m), m in [1/4, 1), u2." +
                                              std::to_string(p.light_unit.renorm_entry_bits - 2))});
  }
  nlohmann::ordered_json manifest;
  manifest["params"] = model::to_json(p);
  manifest["shininess"] = shininess;
  manifest["cordic_gain"] = t.cordic_gain;
  manifest["derived"] = model::derived_json(p);
  for (const TableFile& f : files) manifest["files"].push_back(f.name);
  files.push_back({"bm_tables.json", manifest.dump(2) + "\n"});

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw std::runtime_error("'" + o.out_dir + "': cannot create: " + ec.message());
  std::vector<std::string> written;
  try {
    for (const TableFile& f : files) {
      const std::string path = (std::filesystem::path(o.out_dir) / f.name).string();
      write_text_atomically(path, f.content);
      written.push_back(path);
    }
  } catch (...) {
    for (const std::string& path : written) std::remove(path.c_str());
    throw;
  }
  for (const std::string& path : written) out << "wrote " << path << "\n";
}

}  // namespace bm::cli
