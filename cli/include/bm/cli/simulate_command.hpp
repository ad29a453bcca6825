#pragma once
// `bumpsim simulate`: the architects' throughput simulation. One frame of a
// scene (set up exactly as `render --impl fixed` sets it up) runs through the
// TLM model with a micro-architecture from a parameter file; the command
// prints cycles, throughput, per-stage utilization, stalls by cause and FIFO
// occupancy, memory traffic and the datapath's saturation counters, and can
// write the same figures as JSON, the frame, and a VCD of a window of cycles.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bm/cli/render_command.hpp"
#include "bm/cli/what_if.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/cycle_accounting.hpp"
#include "bm/tlm/latency_profile.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm/tlm/trace.hpp"

namespace CLI {
class App;
}

namespace bm::cli {

struct SimulateOptions {
  // Simulate shades with a little ambient and specular light so that the
  // specular tables are exercised; render's defaults have neither.
  SimulateOptions() {
    render.ambient = "0.05";
    render.specular = "0.3";
  }

  RenderOptions render;  // scene, bump map, light, material and size
  std::string config;    // parameter file; empty: the defaults
  std::string report;    // JSON
  std::string image;     // .png or .pfm
  std::string trace;     // .vcd
  std::string trace_window;
  std::string intervals;      // CSV of the interval series
  std::string intervals_svg;  // its plot
  std::string heat_map;       // .png of each pixel's latency
  std::string html;           // the report as one self-contained page
  long long interval = 0;     // cycles per interval; 0: about 200 intervals
  std::string mode = "exact";
  bool compare_modes = false;
  bool allow_long_run = false;  // --allow-long-run: no limit on the expected sink cycles
  bool what_if = false;         // --what-if: rerun with each single change (what_if.hpp)
};

// The sink polls its seeded ready pattern once per cycle until it is high:
// about 1 / sink_ready_probability polls per fragment, so the simulation's
// time grows as fragments / sink_ready_probability, summed over the pipes,
// whatever else the configuration does (every other wait is computed, not
// counted out).
double expected_sink_cycles(std::int64_t fragments, double sink_ready_probability);

// A poll costs about 5 ns. Above kMaxExpectedSinkCycles expected sink
// cycles (about a minute of simulation) simulate refuses to start without
// --allow-long-run; above kLongRunNoticeCycles (about two seconds) it says
// on stderr before the run what to expect and shows its progress from the
// start, because the TLM reports progress every 4096 fragments of a pipe and
// a slow sink can hold back the first report for minutes.
inline constexpr double kMaxExpectedSinkCycles = 1e10;
inline constexpr double kLongRunNoticeCycles = 4e8;

// --compare-modes: both modes' cycle counts for the same frame.
struct ModeComparison {
  bm::tlm::Cycle exact_cycles = 0;
  bm::tlm::Cycle loose_cycles = 0;
  double exact_wall_seconds = 0.0;
  double loose_wall_seconds = 0.0;
  // The loosely-timed mode's cycle error, (loose - exact) / exact, in percent.
  double loose_error_percent() const;
};

// Everything the summary and the JSON report show.
struct SimulationReport {
  std::string setup;             // one line: scene, size, bump map, light
  std::string visibility;        // one line: the depth test and overdraw
  nlohmann::ordered_json scene;  // the same, as JSON
  model::Params params;
  // Host time: reading the scene (import, bump map) before the simulation,
  // and building the frame's stream (vertex set-up, rasterization, depth),
  // which the simulation reads while it is made.
  double import_seconds = 0.0;
  double stream_seconds = 0.0;
  bm::tlm::SimulationResult result;
  bm::tlm::CycleAccounting accounting;  // of result
  bm::tlm::LatencyProfile latency;      // of result (the pixel grid with --heat-map)
  std::optional<ModeComparison> comparison;
  std::vector<WhatIfOutcome> what_if;  // --what-if, ranked; empty without
};

// "A:B", cycles, A < B, B - A at most bm::tlm::kMaxTraceWindowCycles;
// UsageError otherwise.
bm::tlm::TraceWindow parse_trace_window(const std::string& text);

nlohmann::ordered_json report_json(const SimulationReport& report);
void print_report(std::ostream& out, const SimulationReport& report);

// Registers the subcommand; the caller runs run_simulate when it was chosen.
CLI::App* add_simulate_command(CLI::App& app, SimulateOptions& options);

// Checks every option and the parameter file, simulates, and only then
// writes the outputs (all of them or none) and prints the summary on out;
// progress goes to err. Throws UsageError, model::ParamError, FileError or
// golden::InputError.
void run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bm::cli
