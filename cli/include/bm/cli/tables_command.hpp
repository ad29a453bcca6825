#pragma once
// `bumpsim tables`: every datapath table as a $readmemh file for the RTL,
// from the same generator the model uses, plus a JSON manifest.
#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace bm::cli {

struct TablesOptions {
  std::string params;
  std::string shininess = "32";
  std::string out_dir;
};

CLI::App* add_tables_command(CLI::App& app, TablesOptions& options);
void run_tables(const TablesOptions& options, std::ostream& out);

}  // namespace bm::cli
