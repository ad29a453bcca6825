// bumpsim-regress: the bumpsim command line with `regress` linked in (the
// Verilated pipelines); bumpsim hands `bumpsim regress ...` to it.
#include <CLI/CLI.hpp>
#include <iostream>

#include "bm/cli/app.hpp"
#include "bm/cli/regress_command.hpp"

int main(int argc, char** argv) {
  bm::cli::RegressOptions options;
  options.command_line.assign(argv, argv + argc);
  return bm::cli::run(argc, argv, std::cout, std::cerr,
                      [&](CLI::App& app, CLI::App*& subcommand) -> bm::cli::CommandRunner {
                        subcommand = bm::cli::add_regress_command(app, options);
                        return [&](std::ostream& out, std::ostream& err) {
                          return bm::cli::run_regress(options, out, err);
                        };
                      });
}
