#pragma once
// The Verilated pipeline of any hardware configuration, built after the fact:
// tb/hardware/ (a CMake project of its own, on this build's libraries)
// configured for one parameter file in a folder of the build cache named by
// the hardware's hash (random_hardware.hpp), and built there into a
// bumpsim-regress that holds exactly that configuration. A configuration
// already in the cache is not verilated again (the build only checks that
// it is up to date); concurrent builds of one configuration wait for each
// other (a lock file).
#include <string>

#include "bm/model/params.hpp"

namespace bm::cli {

struct HardwareBuild {
  std::string name;        // the build's name in the runner: hw_<hash>
  std::string dir;         // its folder in the cache
  std::string runner;      // the bumpsim-regress built there
  std::string log;         // CMake's and the compiler's output
  bool verilated = false;  // false: the cache had it already
  double seconds = 0.0;
};

// <this build's binary folder>/hardware.
std::string default_hardware_cache();

// Configures (once) and builds the configuration's runner with `jobs`
// parallel compiles (0: one per core). Throws std::runtime_error naming the log when CMake,
// Verilator or the compiler fails.
HardwareBuild build_hardware(const model::Params& p, const std::string& cache, int jobs);

}  // namespace bm::cli
