#pragma once
// `bumpsim sweep`: a design-space study (study.hpp) run on the local cores or
// on a Slurm cluster, its results in a SQLite database (study_db.hpp), CSV,
// JSON, plots and the Pareto-optimal points.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "bm/cli/study_area.hpp"

namespace bm::cli {

struct SweepOptions {
  std::string study;   // the study's folder
  std::string config;  // base parameter file
  std::vector<std::string> sweeps;
  std::string scenes = "sphere";
  std::string size = "256x256";
  std::size_t samples = 0;  // 0: the full product
  std::uint64_t seed = 1;
  std::string engine = "local";
  int jobs = 0;   // local workers; 0: the cores
  int tasks = 0;  // slurm array tasks; 0: one per 8 points
  std::string partition;
  std::string time = "01:00:00";
  std::string mem = "2G";
  bool no_wait = false;
  bool yes = false;
  bool force = false;
  bool retry_failed = false;
  std::string csv;
  std::string json;
  std::vector<std::string> plots;  // "x=KEY,y=FIGURE"
  std::string plot_out = "sweep.svg";
  std::string pareto;  // "x=COST,y=FIGURE" (cost minimised, figure maximised)
  std::string pareto_out = "pareto.svg";
  StudyAreaOptions area;  // --area, --area-cache (sweep and sweep collect)
  // sweep task (run by the engines)
  std::size_t task = 0;
  std::size_t task_count = 1;
  // sweep collect
  std::string collect_study;
};

// Points above which a study needs --yes.
inline constexpr std::size_t kSweepConfirmPoints = 2000;

struct SweepCommands {
  CLI::App* sweep = nullptr;
  CLI::App* task = nullptr;
  CLI::App* collect = nullptr;
};

SweepCommands add_sweep_command(CLI::App& app, SweepOptions& options);
void run_sweep(const SweepCommands& commands, const SweepOptions& options, std::ostream& out,
               std::ostream& err);

// The Pareto-optimal rows: no other row has a cost at most and a figure at
// least as large, one of them strictly. Rows without both are left out.
std::vector<std::size_t> pareto_front(const std::vector<double>& cost,
                                      const std::vector<double>& figure);

}  // namespace bm::cli
