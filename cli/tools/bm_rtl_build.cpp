// bm_rtl_build: the files of one hardware build of the RTL, from a parameter
// file: one Verilator parameter file (-f) per module the harness verilates
// and the table images they name (bm::model::rtl_build_files). With
// --package it (re)writes the SystemVerilog package of defaults, and with
// --registers the page of the configuration registers.
//
//   bm_rtl_build --params P.json [--shininess S] --out-dir DIR
//   bm_rtl_build --package rtl/bm_pkg.sv --registers rtl/REGISTERS.md
//
// CMake builds and runs it while configuring, because Verilator elaborates
// (and so reads the -G values) at configure time (verilate()). Files whose
// content is already there are left untouched, so a reconfigure rebuilds
// nothing that did not change. Errors are one line naming the key.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bm/cli/atomic_file.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/pipe_state.hpp"
#include "bm/model/rtl_build.hpp"

namespace {

bm::model::Params read_params(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("'" + path + "': cannot read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error("'" + path + "': not JSON: " + e.what());
  }
  try {
    return bm::model::params_from_json(j);
  } catch (const bm::model::ParamError& e) {
    throw std::runtime_error("'" + path + "': " + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The Verilator parameter files and table images of one RTL build"};
  std::string params_file, out_dir, package, registers;
  double shininess = 32.0;
  app.add_option("--params", params_file, "Parameter file (JSON)");
  app.add_option("--shininess", shininess, "Specular exponent of the power table")
      ->check(CLI::Range(1.0, 1024.0));
  app.add_option("--out-dir", out_dir, "Directory for the build's files");
  app.add_option("--package", package, "Write the SystemVerilog package (rtl/bm_pkg.sv) here");
  app.add_option("--registers", registers, "Write the register map (rtl/REGISTERS.md) here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    const auto write_one = [](const std::string& file, const std::string& content) {
      const std::filesystem::path path(file);
      const std::string dir = path.parent_path().empty() ? "." : path.parent_path().string();
      bm::cli::write_file_set(dir, {{path.filename().string(), content}}, true);
    };
    if (!package.empty()) write_one(package, bm::model::rtl_package());
    if (!registers.empty()) {
      write_one(registers, bm::model::register_map_markdown(bm::model::Params{}));
    }
    if (!out_dir.empty()) {
      const bm::model::Params p =
          params_file.empty() ? bm::model::Params{} : read_params(params_file);
      const std::string dir = std::filesystem::absolute(out_dir).lexically_normal().string();
      bm::cli::write_file_set(dir, bm::model::rtl_build_files(p, shininess, dir), true);
    } else if (package.empty() && registers.empty()) {
      throw std::runtime_error("give --out-dir, --package or --registers");
    }
  } catch (const std::exception& e) {
    std::cerr << "bm_rtl_build: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
