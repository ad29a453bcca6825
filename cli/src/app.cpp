#include "bm/cli/app.hpp"

#include <CLI/CLI.hpp>
#include <new>
#include <ostream>
#include <stdexcept>
#include <string>

#include "bm/cli/angular_map_command.hpp"
#include "bm/cli/area_command.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/memory_context.hpp"
#include "bm/cli/normal_map_command.hpp"
#include "bm/cli/params_command.hpp"
#include "bm/cli/precision_command.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/cli/simulate_command.hpp"
#include "bm/cli/sweep_command.hpp"
#include "bm/cli/tables_command.hpp"
#include "bm/golden/error.hpp"
#include "bm/model/params.hpp"

namespace bm::cli {

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// CLI11 messages may span lines; an error is one line.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
        const LinkedCommand& regress) {
  CLI::App app{"bumpsim: a cycle-accurate model of a bump-mapping pixel pipeline"};
  app.name("bumpsim");
  app.require_subcommand(1);
  RenderOptions render;
  NormalMapOptions normal_map;
  CLI::App* render_cmd = add_render_command(app, render);
  CLI::App* normal_map_cmd = add_normal_map_command(app, normal_map);
  ParamsOptions params;
  CLI::App* params_cmd = add_params_command(app, params);
  TablesOptions tables;
  CLI::App* tables_cmd = add_tables_command(app, tables);
  PrecisionOptions precision;
  CLI::App* precision_cmd = add_precision_command(app, precision);
  AreaOptions area;
  const AreaCommands area_cmds = add_area_command(app, area);
  SweepOptions sweep;
  const SweepCommands sweep_cmds = add_sweep_command(app, sweep);
  AngularMapOptions angular_map;
  CLI::App* angular_map_cmd = add_angular_map_command(app, angular_map);
  SimulateOptions simulate;
  CLI::App* simulate_cmd = add_simulate_command(app, simulate);
  CLI::App* regress_cmd = nullptr;
  CommandRunner run_regress;
  if (regress) {
    run_regress = regress(app, regress_cmd);
  } else {
    // bumpsim's main() hands `bumpsim regress ...` to bumpsim-regress; this
    // entry lists the command in the help and answers when that program is
    // missing.
    regress_cmd = app.add_subcommand(
        "regress",
        "Run frames through the Verilated RTL against the datapath and the TLM model "
        "(bumpsim-regress, built with the RTL)");
    regress_cmd->allow_extras();
    run_regress = [](std::ostream&, std::ostream&) -> bool {
      throw std::runtime_error(
          "regress runs the Verilated RTL, which lives in bumpsim-regress beside bumpsim; "
          "build it with scripts/build --target bumpsim-regress");
    };
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "bumpsim: error: " << one_line(e.what()) << " (see bumpsim --help)\n";
    return kExitUsage;
  }

  try {
    if (*render_cmd) run_render(render, out);
    if (*normal_map_cmd) run_normal_map(normal_map, out);
    if (*params_cmd) run_params(params, out);
    if (*tables_cmd) run_tables(tables, out);
    if (*angular_map_cmd) run_angular_map(angular_map, out);
    if (*precision_cmd) run_precision(precision, out, err);
    if (*area_cmds.area) run_area(area_cmds, area, out);
    if (*sweep_cmds.sweep) run_sweep(sweep_cmds, sweep, out, err);
    if (*simulate_cmd) run_simulate(simulate, out, err);
    if (*regress_cmd && !run_regress(out, err)) return kExitFailure;
  } catch (const model::ParamError& e) {
    err << "bumpsim: error: " << one_line(e.what()) << "\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    err << "bumpsim: error: " << one_line(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    err << "bumpsim: error: " << out_of_memory_message() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << "bumpsim: error: " << one_line(e.what()) << "\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace bm::cli
