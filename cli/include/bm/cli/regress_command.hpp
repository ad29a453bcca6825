#pragma once
// `bumpsim regress`: the RTL regression. Each frame (the standard scenes,
// directed corner cases, constrained-random words) runs through the
// Verilated pipeline built for the parameter set, fed from the shared host
// stream, memory model and seeded patterns; the scoreboard compares every
// fragment with the datapath's value and the TLM model's sink cycle. Prints
// fragments compared and value and cycle mismatches per frame and X seed;
// on a mismatch, the first few in full and an FST waveform around the
// first. Exits non-zero on any mismatch.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "bm/cli/view_options.hpp"

namespace CLI {
class App;
}

namespace bm::cli {

struct RegressOptions {
  std::vector<std::string> scenes;  // flat, plane, sphere, torus, banded, corners, random, all
  std::string shininess = "32";     // the first draw's power table (not banded's)
  std::string size = "128x128";     // the scenes' image size
  ViewOptions view;                 // the scenes' depth test, camera, frames
  std::string params;               // parameter file; empty: defaults
  int seeds = 2;                    // X seeds 1 .. N, whose results must agree
  std::string backpressure;         // probability the sink is not ready on a cycle
  std::string bubbles;              // probability of a source bubble per fragment
  int pattern_seed = -1;            // microarchitecture.seed; -1: the parameter set's
  int random_triangles = 400;
  long long reset_at = -1;     // reset mid-frame on this cycle, then run the frame
  std::string wave_dir = ".";  // where a mismatch's waveform goes
  std::string report;          // JSON
  std::string coverage_dir;    // use the coverage build; its points go here
  // Hardware no build here has: verilated into the build cache, then run.
  bool verilate = false;
  std::string build_cache;  // empty: default_hardware_cache() (hardware_build.hpp)
  int build_jobs = 0;       // parallel compiles of a verilation; 0: the cores
  // --random-hardware N (random_hardware_regress.hpp); 0: off.
  int random_hardware = 0;
  std::uint64_t seed = 1;  // of the draw
  std::string engine = "local";
  int jobs = 1;  // local: regressions at once (verilations are one at a time)
  std::string out_dir = "random-hardware";
  std::string partition;  // slurm
  std::string time = "02:00:00";
  std::string mem = "4G";
  // The command line (argv), so that a regression can be handed on to the
  // program built for its hardware.
  std::vector<std::string> command_line;
};

CLI::App* add_regress_command(CLI::App& app, RegressOptions& options);
// True when every frame and seed is clean. Throws UsageError (bad options, no
// RTL build for the parameters) before anything runs.
bool run_regress(const RegressOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bm::cli
