// bumpsim. `bumpsim regress ...` runs bumpsim-regress (the same command line
// with the Verilated RTL linked in) from this program's directory, so that
// building bumpsim never waits for the RTL.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "bm/cli/app.hpp"

namespace {

int run_regress_program(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path program =
      (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "bumpsim-regress";
  if (!std::filesystem::exists(program)) {
    std::cerr << "bumpsim: error: regress runs the Verilated RTL, which lives in '"
              << program.string() << "'; build it with scripts/build --target bumpsim-regress\n";
    return 1;
  }
  std::vector<char*> args(argv, argv + argc);
  const std::string name = program.string();
  args[0] = const_cast<char*>(name.c_str());
  args.push_back(nullptr);
  ::execv(name.c_str(), args.data());
  std::cerr << "bumpsim: error: cannot run '" << name << "': " << std::strerror(errno) << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "regress") return run_regress_program(argc, argv);
  return bm::cli::run(argc, argv, std::cout, std::cerr);
}
