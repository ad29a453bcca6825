#include "bm/cli/simulate_command.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <tuple>
#include <vector>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/heat_map.hpp"
#include "bm/cli/html_report.hpp"
#include "bm/cli/image_io.hpp"
#include "bm/cli/intensity_image.hpp"
#include "bm/cli/memory_context.hpp"
#include "bm/cli/memory_report.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/output_set.hpp"
#include "bm/cli/parallel.hpp"
#include "bm/cli/params_file.hpp"
#include "bm/cli/svg_plot.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/streamed_host.hpp"
#include "bm/model/params_json.hpp"
#include "bm/tlm/cycle_accounting.hpp"
#include "bm/tlm/interval_series.hpp"

namespace bm::cli {

namespace {

using bm::tlm::Cycle;
using bm::tlm::SimulationResult;
using bm::tlm::StageReport;
using bm::tlm::TimingMode;
using nlohmann::ordered_json;

// Progress appears only for runs that will take a while, so the default run
// of scripts/run prints none. Whether a run is long is judged from its rate
// over its first 50 ms, because Progress measures time from its own
// construction: creating it late would misstate the elapsed time, and in a
// log it would print the tenths already done all at once.
constexpr double kProgressJudgedAfterSeconds = 0.05;
constexpr double kProgressForRunsOverSeconds = 2.0;
// Progress counts thousands of fragments: a frame has up to 2^26 of them,
// and Progress advances one unit per call.
constexpr std::int64_t kFragmentsPerUnit = 1000;

// A Progress (parallel.hpp) fed from SimulationOptions::progress, for long
// runs only.
class SimulationProgress {
 public:
  // known_long: the estimate (expected_sink_cycles) already says the run is
  // long, so the progress starts with it instead of being judged.
  SimulationProgress(std::ostream& err, std::string what, bool known_long, std::int64_t fragments)
      : err_(err), what_(std::move(what)), start_(std::chrono::steady_clock::now()) {
    if (known_long) {
      progress_ = std::make_unique<Progress>(err_, what_, units(fragments), stderr_is_interactive(),
                                             "k fragments");
    }
  }

  void update(std::int64_t done, std::int64_t total) {
    if (!progress_) {
      if (judged_) return;
      // The rate is measured from the first report on, so that the set-up
      // before the first fragment does not count as simulation.
      const auto now = std::chrono::steady_clock::now();
      if (!first_report_) {
        first_report_ = now;
        first_done_ = done;
        return;
      }
      const double measured = std::chrono::duration<double>(now - *first_report_).count();
      if (measured < kProgressJudgedAfterSeconds) return;
      judged_ = true;
      if (done <= first_done_) return;
      const double left =
          measured / static_cast<double>(done - first_done_) * static_cast<double>(total - done);
      const double elapsed = std::chrono::duration<double>(now - start_).count();
      if (elapsed + left < kProgressForRunsOverSeconds) return;
      progress_ = std::make_unique<Progress>(err_, what_, units(total), stderr_is_interactive(),
                                             "k fragments");
    }
    const std::size_t target = done >= total ? units(total) : units_down(done);
    while (units_done_ < target) {
      progress_->advance();
      ++units_done_;
    }
  }

  void finish() {
    if (progress_) progress_->finish();
  }

 private:
  static std::size_t units(std::int64_t fragments) {
    return static_cast<std::size_t>((fragments + kFragmentsPerUnit - 1) / kFragmentsPerUnit);
  }
  static std::size_t units_down(std::int64_t fragments) {
    return static_cast<std::size_t>(fragments / kFragmentsPerUnit);
  }

  std::ostream& err_;
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  std::optional<std::chrono::steady_clock::time_point> first_report_;
  std::int64_t first_done_ = 0;
  bool judged_ = false;
  std::unique_ptr<Progress> progress_;
  std::size_t units_done_ = 0;
};

// What a run reads of its fragments' stamps as they leave the pipes, in
// place of per-fragment records: the cycle accounting, and when asked the
// interval series and the trace window.
struct RunReaders {
  RunReaders(const model::Params& p, TimingMode mode, bool intervals, Cycle interval,
             std::optional<bm::tlm::TraceWindow> trace, int width, int height, bool heat_map)
      : accounting(p), latency(width, height, heat_map) {
    if (intervals) series.emplace(p, interval);
    if (trace) replay.emplace(p, mode, *trace);
  }
  void add(int pipe, const bm::tlm::StageStamps& s, const model::HostFragment& f) {
    accounting.add(pipe, s);
    latency.add(s, f.x, f.y);
    if (series) series->add(s);
    if (replay) replay->add(pipe, s);
  }
  bm::tlm::CycleAccountant accounting;
  bm::tlm::LatencyProfiler latency;
  std::optional<bm::tlm::IntervalAccumulator> series;
  std::optional<bm::tlm::WaveformReplay> replay;
};

SimulationResult run_mode(model::FragmentFeed& feed, const model::Params& p, TimingMode mode,
                          std::ostream& err, const std::string& what, bool known_long,
                          RunReaders* readers) {
  SimulationProgress progress(err, what, known_long, feed.fragments());
  bm::tlm::SimulationOptions options;
  options.mode = mode;
  options.progress = [&](std::int64_t done, std::int64_t total) { progress.update(done, total); };
  if (readers != nullptr) {
    options.on_fragment = [readers](int pipe, const bm::tlm::StageStamps& s,
                                    const model::HostFragment& f) { readers->add(pipe, s, f); };
  }
  SimulationResult r = bm::tlm::simulate(feed, p, options);
  progress.finish();
  return r;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

ordered_json counters_json(const model::DatapathCounters& c) {
  ordered_json j;
  j["l1_saturated"] = c.l1_saturated;
  j["l2_saturated"] = c.l2_saturated;
  j["renorm_saturated"] = c.renorm_saturated;
  j["a3_saturated"] = c.a3_saturated;
  j["output_clipped"] = c.output_clipped;
  return j;
}

ordered_json stage_json(const StageReport& s) {
  ordered_json j;
  j["name"] = s.name;
  j["items"] = s.items;
  j["utilization_percent"] = 100.0 * s.utilization;
  // Summed over items (fragment-cycles): a queue of n items waiting one cycle
  // counts n. The cycle accounting partitions the frame's cycles instead.
  j["item_summed_stall_cycles"] = {{"ii", s.ii_stall},
                                   {"credit", s.credit_stall},
                                   {"setup", s.setup_stall},
                                   {"memory", s.memory_stall},
                                   {"backpressure", s.backpressure_stall}};
  j["peak_occupancy"] = s.peak_occupancy;
  j["fifo_depth"] = s.fifo_depth;
  return j;
}

// SystemC appends ".vcd" to the name it is given, so the temporary ends in
// ".vcd" (write_vcd_trace strips it again); its messages name the target.
void write_trace(OutputSet& files, const std::string& path, bm::tlm::WaveformReplay& replay,
                 const model::Params& p, bm::tlm::TraceWindow window) {
  files.write(
      path,
      [&](const std::string& temp) {
        try {
          bm::tlm::write_vcd_trace(temp, replay, p, window);
        } catch (const std::exception& e) {
          std::string message = e.what();
          const std::size_t at = message.find(temp);
          if (at != std::string::npos) message.replace(at, temp.size(), path);
          throw FileError(message);
        }
      },
      ".vcd");
}

std::string light_json_kind(const golden::Light& l) {
  return l.kind == golden::LightKind::kPoint ? "point" : "directional";
}

// Refuses a frame whose sink would poll beyond kMaxExpectedSinkCycles
// (unless --allow-long-run), and says on stderr what to expect of one beyond
// kLongRunNoticeCycles. True for a long run, whose progress then starts at
// once.
bool check_run_length(std::int64_t fragments, const model::Params& p, const SimulateOptions& o,
                      std::ostream& err, const std::string& label) {
  const double probability = p.microarchitecture.sink_ready_probability;
  const double cycles = expected_sink_cycles(fragments, probability) * (o.compare_modes ? 2 : 1);
  if (cycles <= kLongRunNoticeCycles) return false;
  std::ostringstream estimate;
  estimate << std::setprecision(3) << "microarchitecture.sink_ready_probability " << probability
           << ": about " << cycles << " sink cycles expected for " << fragments << " fragments"
           << (o.compare_modes ? " in both modes" : "") << " (fragments / probability)";
  if (cycles > kMaxExpectedSinkCycles && !o.allow_long_run) {
    estimate << ", beyond the limit of " << kMaxExpectedSinkCycles
             << "; raise the probability, shrink the frame, or pass --allow-long-run";
    throw UsageError(estimate.str());
  }
  err << "bumpsim simulate" << label << ": " << estimate.str() << "; this run is long\n";
  return true;
}

}  // namespace

double expected_sink_cycles(std::int64_t fragments, double sink_ready_probability) {
  return static_cast<double>(fragments) / sink_ready_probability;
}

double ModeComparison::loose_error_percent() const {
  return exact_cycles > 0 ? 100.0 * static_cast<double>(loose_cycles - exact_cycles) / exact_cycles
                          : 0.0;
}

bm::tlm::TraceWindow parse_trace_window(const std::string& text) {
  const auto bad = [&] {
    return UsageError("--trace-window: expected A:B, cycles from A to before B, got '" + text +
                      "'");
  };
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw bad();
  const auto cycle = [&](const std::string& part) {
    // Digits only: no sign, no spaces, no exponent; at most 15 of them so the
    // value stays exact and far from overflow.
    if (part.empty() || part.size() > 15 ||
        part.find_first_not_of("0123456789") != std::string::npos) {
      throw bad();
    }
    return static_cast<Cycle>(std::stoll(part));
  };
  const bm::tlm::TraceWindow w{cycle(text.substr(0, colon)), cycle(text.substr(colon + 1))};
  if (w.begin >= w.end) {
    throw UsageError("--trace-window: " + text + " is empty; A must be less than B");
  }
  if (w.end - w.begin > bm::tlm::kMaxTraceWindowCycles) {
    throw UsageError("--trace-window: " + text + " spans " + std::to_string(w.end - w.begin) +
                     " cycles; at most " + std::to_string(bm::tlm::kMaxTraceWindowCycles));
  }
  return w;
}

// Throughput, memory busy and how full A2's and A3's FIFOs were, per pipe,
// over the frame: every series a share in [0, 1].
PlotSpec interval_plot(const bm::tlm::IntervalSeries& s, const model::Params& p,
                       const std::string& scene) {
  const model::MicroArchParams& m = p.microarchitecture;
  PlotSpec spec;
  spec.title = "bumpsim simulate: " + scene + ", " + std::to_string(m.pipes) + " pipe(s), " +
               std::to_string(s.interval) + "-cycle intervals";
  spec.x_label = "cycle";
  spec.y_label = "share (per pipe)";
  PlotSeries done{"fragments per cycle per pipe", {}};
  PlotSeries busy{"memory bus busy", {}};
  PlotSeries a2{"A2 FIFO fill (fetching or waiting for A3)", {}};
  PlotSeries a3{"A3 FIFO fill waiting for the sink", {}};
  for (const bm::tlm::IntervalRow& r : s.rows) {
    const double x = 0.5 * static_cast<double>(r.start + r.end);
    const double cycles = static_cast<double>(r.end - r.start);
    done.points.push_back({x, static_cast<double>(r.fragments_done) / cycles / m.pipes});
    busy.points.push_back({x, r.memory_busy});
    a2.points.push_back({x, (r.fetch + r.a3_input) / m.pipes / m.a2_fifo_depth});
    a3.points.push_back({x, r.sink / m.pipes / m.a3.fifo_depth});
  }
  spec.series = {done, busy, a2, a3};
  return spec;
}

ordered_json cycle_accounting_json(const bm::tlm::CycleAccounting& a) {
  ordered_json stages = ordered_json::array();
  for (const bm::tlm::StageAccounting& s : a.stages) {
    ordered_json j;
    j["name"] = s.stage;
    for (int u = 0; u < bm::tlm::kCycleUses; ++u) {
      const auto use = static_cast<bm::tlm::CycleUse>(u);
      j[bm::tlm::to_string(use) + "_percent"] = 100.0 * s.share(use);
    }
    stages.push_back(j);
  }
  return {{"stages", stages},
          {"bottleneck",
           {{"stage", a.bottleneck.stage},
            {"cause", bm::tlm::to_string(a.bottleneck.use)},
            {"percent", 100.0 * a.bottleneck.share},
            {"explanation", a.bottleneck.explanation}}}};
}

void print_cycle_accounting(std::ostream& out, const bm::tlm::CycleAccounting& a) {
  out << "  cycle accounting, % of the frame's cycles (all pipes); each row adds up to 100:\n";
  out << "  " << std::left << std::setw(6) << "stage" << std::right;
  for (int u = 0; u < bm::tlm::kCycleUses; ++u) {
    out << std::setw(9) << bm::tlm::to_string(static_cast<bm::tlm::CycleUse>(u));
  }
  out << "\n";
  for (const bm::tlm::StageAccounting& s : a.stages) {
    out << "  " << std::left << std::setw(6) << s.stage << std::right;
    for (int u = 0; u < bm::tlm::kCycleUses; ++u) {
      out << std::setw(9) << fixed(100.0 * s.share(static_cast<bm::tlm::CycleUse>(u)), 1);
    }
    out << "\n";
  }
  out << "  bottleneck: " << a.bottleneck.explanation << "\n";
}

ordered_json latency_json(const bm::tlm::LatencyProfile& l) {
  ordered_json bins = ordered_json::array();
  for (const bm::tlm::LatencyBin& b : l.histogram) {
    bins.push_back({{"from", b.from}, {"to", b.to}, {"fragments", b.fragments}});
  }
  return {{"mean", l.mean}, {"min", l.min},       {"median", l.p50},
          {"p99", l.p99},   {"max", l.max},       {"histogram", bins}};
}

void print_latency(std::ostream& out, const bm::tlm::LatencyProfile& l) {
  out << "  latency in the pipe, L2 to sink (cycles): mean " << fixed(l.mean, 1) << ", median " << l.p50
      << ", 99th percentile " << l.p99 << ", min " << l.min << ", max " << l.max << "\n";
}

ordered_json report_json(const SimulationReport& r) {
  const SimulationResult& s = r.result;
  const model::MicroArchParams& m = r.params.microarchitecture;
  ordered_json j;
  j["mode"] = bm::tlm::to_string(s.mode);
  j["approximate"] = s.mode == TimingMode::kLoose;
  j["scene"] = r.scene;
  j["fragments"] = s.fragments;
  j["triangles"] = s.triangles;
  j["pipes"] = m.pipes;
  j["cycles"] = s.cycles;
  j["fragments_per_cycle"] = s.fragments_per_cycle;
  j["fragments_per_cycle_per_pipe"] = s.fragments_per_cycle / m.pipes;
  j["clock_mhz"] = m.clock_mhz;
  j["pixels_per_second"] = s.pixels_per_second;
  for (const StageReport& st : s.stages) j["stages"].push_back(stage_json(st));
  j["memory"] = {{"bytes", s.memory_bytes},
                 {"requests", s.memory_requests},
                 {"bytes_per_fragment", ratio(static_cast<double>(s.memory_bytes), s.fragments)},
                 {"port_busy_percent", 100.0 * memory_busy_share(s, r.params)}};
  if (m.cache_bytes > 0) {
    j["cache"] = {
        {"hits", s.cache_hits},
        {"misses", s.cache_misses},
        {"hit_rate_percent", 100.0 * ratio(static_cast<double>(s.cache_hits),
                                           static_cast<double>(s.cache_hits + s.cache_misses))}};
  } else {
    j["cache"] = nullptr;
  }
  j["cycle_accounting"] = cycle_accounting_json(r.accounting);
  j["latency"] = latency_json(r.latency);
  j["memory_system"] = memory_system_json(s);
  j["bound"] = verdict_json(bound_verdict(s, r.params, &r.accounting.bottleneck));
  if (!r.what_if.empty()) j["what_if"] = what_if_json(r.what_if);
  j["datapath_counters"] = counters_json(s.counters);
  // The state changes between draws (TIMING.md section 10), summed over pipes.
  j["state_changes"] = {{"changes", s.state_port.changes},
                        {"writes", s.state_port.writes},
                        {"state_buffers", m.state_buffers},
                        {"port_wait_cycles", s.state_port.wait_cycles},
                        {"held_fragment_cycles", s.state_held_cycles}};
  if (r.comparison) {
    const ModeComparison& c = *r.comparison;
    j["mode_comparison"] = {{"exact_cycles", c.exact_cycles},
                            {"loose_cycles", c.loose_cycles},
                            {"loose_cycle_error_percent", c.loose_error_percent()},
                            {"exact_wall_seconds", c.exact_wall_seconds},
                            {"loose_wall_seconds", c.loose_wall_seconds}};
  }
  j["wall_seconds"] = s.wall_seconds;
  j["host_seconds"] = {{"import", r.import_seconds}, {"stream", r.stream_seconds}};
  j["simulated_fragments_per_second"] = ratio(static_cast<double>(s.fragments), s.wall_seconds);
  j["params"] = model::to_json(r.params);
  return j;
}

void print_report(std::ostream& out, const SimulationReport& r) {
  const SimulationResult& s = r.result;
  const model::MicroArchParams& m = r.params.microarchitecture;
  const bool loose = s.mode == TimingMode::kLoose;
  out << "bumpsim simulate: " << r.setup << "\n";
  if (!r.visibility.empty()) out << "  " << r.visibility << "\n";
  out << "  " << bm::tlm::to_string(s.mode) << " timing, " << m.pipes
      << (m.pipes == 1 ? " pipe" : " pipes") << " at " << fixed(m.clock_mhz, 0) << " MHz\n"
      << "  " << s.fragments << " fragments, " << s.triangles << " triangle set-ups, " << s.cycles
      << " cycles\n"
      << "  " << fixed(s.fragments_per_cycle, 3) << " fragments/cycle ("
      << fixed(s.fragments_per_cycle / m.pipes, 3) << " per pipe), "
      // Enough digits to compare runs near a target (1.083 against 1.137 G).
      << si(s.pixels_per_second, 3) << "pixels/s\n";

  // Stall sums grow with queues, to billions on a long frame: wide columns.
  constexpr int kStall = 12;
  out << "  " << std::left << std::setw(6) << "stage" << std::right << std::setw(10) << "items"
      << std::setw(7) << "util%"
      << "  stall cycles:" << std::setw(kStall - 2) << "II" << std::setw(kStall) << "credit"
      << std::setw(kStall) << "setup" << std::setw(kStall) << "memory" << std::setw(kStall)
      << "sink" << std::setw(kStall) << "peak/depth"
      << "\n";
  for (const StageReport& st : s.stages) {
    const bool is_sink = st.name == "sink";
    // At least one space between cells, even past 11 digits.
    const auto cell = [&](bool applies, Cycle v) {
      out << ' ' << std::setw(kStall - 1) << (applies ? std::to_string(v) : std::string("-"));
    };
    out << "  " << std::left << std::setw(6) << st.name << std::right << std::setw(10) << st.items
        << std::setw(7) << fixed(100.0 * st.utilization, 1) << std::setw(13) << "";
    cell(!is_sink, st.ii_stall);
    cell(!is_sink, st.credit_stall);
    cell(st.name == "l2", st.setup_stall);
    cell(st.name == "a2", st.memory_stall);
    cell(is_sink, st.backpressure_stall);
    out << std::setw(kStall)
        << (is_sink ? std::string("-")
                    : std::to_string(st.peak_occupancy) + "/" + std::to_string(st.fifo_depth))
        << "\n";
  }

  out << "  (the stall columns are summed over items, in fragment-cycles)\n";
  print_cycle_accounting(out, r.accounting);
  print_latency(out, r.latency);

  out << "  memory: " << s.memory_bytes << " bytes in " << s.memory_requests << " requests, "
      << fixed(ratio(static_cast<double>(s.memory_bytes), s.fragments), 2)
      << " bytes/fragment, port busy " << fixed(100.0 * memory_busy_share(s, r.params), 1) << "%\n";
  if (m.cache_bytes > 0) {
    const std::int64_t lookups = s.cache_hits + s.cache_misses;
    out << "  cache: " << m.cache_bytes << " bytes, hit rate "
        << fixed(100.0 * ratio(static_cast<double>(s.cache_hits), static_cast<double>(lookups)), 2)
        << "% (" << s.cache_hits << " hits, " << s.cache_misses << " misses)\n";
  }
  print_memory_system(out, s);
  print_verdict(out, bound_verdict(s, r.params, &r.accounting.bottleneck));
  if (!r.what_if.empty()) print_what_if(out, r.what_if, s.mode);
  if (s.state_port.changes > 0) {
    out << "  state changes: " << s.state_port.changes << " over the pipes, " << s.state_port.writes
        << " writes; the configuration port waited " << s.state_port.wait_cycles << " cycles for "
        << (m.state_buffers == 1 ? "the pipe to drain" : "the other buffer")
        << ", and draws' first fragments were held " << s.state_held_cycles
        << " cycles (stall cause: state)\n";
  }
  const model::DatapathCounters& c = s.counters;
  out << "  datapath saturations: L1 " << c.l1_saturated << ", L2 " << c.l2_saturated
      << ", renormalize " << c.renorm_saturated << ", A3 " << c.a3_saturated
      << "; output clipped at full scale " << c.output_clipped << "\n";
  out << "  simulated in " << fixed(s.wall_seconds, 2) << " s, "
      << si(ratio(static_cast<double>(s.fragments), s.wall_seconds), 1)
      << "fragments/s; host: import " << fixed(r.import_seconds, 2) << " s, stream (set-up, "
      << "raster, depth) " << fixed(r.stream_seconds, 2) << " s, "
      << fixed(100.0 * ratio(r.import_seconds + r.stream_seconds, s.wall_seconds), 1)
      << "% of the simulation\n";
  if (loose) {
    out << "  note: loosely timed (the FIFOs of L1, L2 and A1 taken as infinite): the figures "
           "are approximate and "
        << (r.result.memory_system ? "the cycles may be off either way (shared memory system)"
                                   : "the cycles can only be undercounted")
        << "\n";
  }
  if (r.comparison) {
    const ModeComparison& cmp = *r.comparison;
    out << "  modes: exact " << cmp.exact_cycles << " cycles in "
        << fixed(cmp.exact_wall_seconds, 2) << " s, loose " << cmp.loose_cycles << " cycles in "
        << fixed(cmp.loose_wall_seconds, 2) << " s; loose cycle error "
        << fixed(cmp.loose_error_percent(), 3) << "%\n";
  }
}

CLI::App* add_simulate_command(CLI::App& app, SimulateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Throughput simulation: one frame through the cycle-accurate TLM model; prints cycles, "
      "throughput, stalls by cause, FIFO occupancy and memory traffic. The scene options are "
      "render's, but the defaults shade with --ambient 0.05 --specular 0.3.");
  cmd->add_option("--config", o.config,
                  "Parameter file (JSON, as --params elsewhere); its microarchitecture section "
                  "holds latencies, FIFO depths, pipes, clock, memory, cache and sink "
                  "backpressure. Default: the default parameters");
  add_bump_source_options(*cmd, o.render.bump);
  RenderOptions& r = o.render;
  add_scene_option(*cmd, r.scene,
                   "flat, plane, sphere, torus, banded (the torus as five draws with their own "
                   "materials, and state changes between them), or a scene file .gltf, .glb or "
                   ".obj (as render draws it)");
  auto* light = cmd->add_option("--light", r.light,
                                "Direction towards a directional light, x,y,z (default upper "
                                "left)");
  auto* point = cmd->add_option("--point-light", r.point_light, "Position of a point light, x,y,z");
  light->excludes(point);
  cmd->add_option("--ambient", r.ambient, "Ambient term in [0, 1]")->capture_default_str();
  cmd->add_option("--specular", r.specular,
                  "Specular weight in [0, 1] (replaces a scene file's when given)")
      ->each([&r](const std::string&) { r.specular_given = true; })
      ->capture_default_str();
  cmd->add_option("--shininess", r.shininess,
                  "Specular exponent in [1, 1024] (replaces a scene file's when given)")
      ->each([&r](const std::string&) { r.shininess_given = true; })
      ->capture_default_str();
  cmd->add_option("--size", r.size,
                  "Image size WxH, at most 8192x8192 (default 512x512; on flat the map's size)");
  add_view_options(*cmd, r.view);
  cmd->add_option("--mode", o.mode,
                  "exact (every recurrence) or loose (no FIFO credits, temporal decoupling: "
                  "faster, approximate)")
      ->check(CLI::IsMember({"exact", "loose"}))
      ->capture_default_str();
  cmd->add_flag("--compare-modes", o.compare_modes,
                "Also run the other mode and report the loose mode's cycle error against exact");
  // The last --report and --image count, so that arguments to scripts/run
  // can redirect the files it names.
  cmd->add_option("--report", o.report, "Write the figures as JSON, with the effective parameters")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cmd->add_option("--image", o.image,
                  "Write the frame: .png (8-bit output codes) or .pfm (code / (2^B - 1)); the "
                  "same bytes as render --impl fixed")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  auto* trace = cmd->add_option("--trace", o.trace,
                                "Write a VCD (.vcd) of accept, valid, ready and occupancy per "
                                "pipe and stage over --trace-window");
  auto* window = cmd->add_option("--trace-window", o.trace_window,
                                 "Cycles A:B to trace, from A to before B, at most 1000000");
  trace->needs(window);
  window->needs(trace);
  cmd->add_option("--intervals", o.intervals,
                  "Write the interval series as CSV (.csv): per --interval cycles, the fragments "
                  "done, the mean fragments waiting at each stage and in A2's fetch, and memory "
                  "busy");
  cmd->add_option("--intervals-svg", o.intervals_svg,
                  "Plot the interval series (.svg): throughput, memory busy and FIFO fill over "
                  "the frame");
  cmd->add_option("--heat-map", o.heat_map,
                  "Write the frame coloured by each pixel's latency, L2 to sink (.png; frames "
                  "up to 4096x4096): dark at the smallest, yellow at the 99th percentile");
  cmd->add_option("--html", o.html,
                  "Write the report as one self-contained HTML page (.html; frames up to "
                  "4096x4096): the pipeline, cycle accounting, interval series, latency "
                  "histogram, heat map, frame and parameters");
  cmd->add_option("--interval", o.interval,
                  "Cycles per interval of --intervals, a multiple of 16 (default: about 200 "
                  "intervals)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--what-if", o.what_if,
                "Rerun the frame with each single change an architect would try (one more pipe, "
                "FIFOs 50% deeper, twice the memory bandwidth, twice the cache, half the memory "
                "latency, a stage fully pipelined, an always-ready sink) and rank them by speed-up");
  cmd->add_flag("--allow-long-run", o.allow_long_run,
                "Run even when the expected sink cycles (fragments / sink_ready_probability) "
                "exceed 1e10, about a minute of simulation; without it such a run is refused");
  return cmd;
}

void run_simulate(const SimulateOptions& o, std::ostream& out, std::ostream& err) {
  // Everything that can be checked is checked before the run.
  const TimingMode mode = o.mode == "loose" ? TimingMode::kLoose : TimingMode::kExact;
  bm::tlm::TraceWindow window;
  if (!o.trace.empty()) {
    if (!ends_with(o.trace, ".vcd")) {
      throw UsageError("--trace: '" + o.trace + "' must end in .vcd");
    }
    window = parse_trace_window(o.trace_window);
  }
  const model::Params p = load_params(o.config);
  const int bits = p.angular_unit.output_bits;
  if (!o.image.empty() && image_format_of("--image", o.image) == ImageFormat::kPng && bits > 8) {
    throw UsageError("--image: an 8-bit PNG cannot hold " + std::to_string(bits) +
                     "-bit output codes; write .pfm");
  }
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"--report", o.report},
      {"--image", o.image},
      {"--trace", o.trace},
      {"--intervals", o.intervals},
      {"--intervals-svg", o.intervals_svg},
      {"--heat-map", o.heat_map},
      {"--html", o.html}};
  for (const auto& [option, path, extension] :
       {std::tuple{"--intervals", o.intervals, ".csv"},
        std::tuple{"--intervals-svg", o.intervals_svg, ".svg"},
        std::tuple{"--heat-map", o.heat_map, ".png"},
        std::tuple{"--html", o.html, ".html"}}) {
    if (!path.empty() && lower_extension(path) != extension) {
      throw UsageError(std::string(option) + ": '" + path + "' must end in " + extension);
    }
  }
  if (o.interval % bm::tlm::kBusyGrain != 0) {
    throw UsageError("--interval: " + std::to_string(o.interval) + " cycles is not a multiple of " +
                     std::to_string(bm::tlm::kBusyGrain));
  }
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    for (std::size_t b = a + 1; b < outputs.size(); ++b) {
      if (!outputs[a].second.empty() && outputs[a].second == outputs[b].second) {
        throw UsageError(outputs[a].first + " and " + outputs[b].first + " name the same file '" +
                         outputs[a].second + "'");
      }
    }
  }
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto import_start = std::chrono::steady_clock::now();
  std::optional<MemoryContext> phase;
  phase.emplace("importing the scene and its bump map (" + o.render.scene + ")");
  // A nearest sampler reads nothing of the bump map but its texels, so the
  // map is converted as its rows are made (on flat it is the frame's size);
  // a filtering sampler's mip chain is made from the whole map.
  const bool nearest = p.angular_unit.sampler == golden::SamplerMode::kNearest;
  RenderJob job = prepare_render(o.render, nearest ? BumpMaking::kPlanned : BumpMaking::kWhole);
  const std::vector<golden::Camera> cameras = frame_cameras(job.scene, o.render.view);
  const int frames = static_cast<int>(cameras.size());
  if (frames > 1 && o.what_if) {
    throw UsageError("--what-if: reruns one frame; it cannot be combined with --frames " +
                     std::to_string(frames));
  }
  if (frames > 1 && !o.trace.empty()) {
    throw UsageError("--trace: traces one frame; it cannot be combined with --frames " +
                     std::to_string(frames));
  }
  for (const auto& [option, path] :
       {std::pair{"--intervals", o.intervals}, std::pair{"--intervals-svg", o.intervals_svg},
        std::pair{"--heat-map", o.heat_map}, std::pair{"--html", o.html}}) {
    if (frames > 1 && !path.empty()) {
      throw UsageError(std::string(option) +
                       ": describes one frame; it cannot be combined with --frames " +
                       std::to_string(frames));
    }
  }
  if (!o.heat_map.empty()) check_heat_map_size("--heat-map", job.settings.width, job.settings.height);
  if (!o.html.empty()) check_heat_map_size("--html", job.settings.width, job.settings.height);
  for (const auto& [option, path] : outputs) require_writable_directory(option, path);
  std::vector<NamedPath> files_written = {{"--report", o.report},
                                          {"--trace", o.trace},
                                          {"--intervals", o.intervals},
                                          {"--intervals-svg", o.intervals_svg},
                                          {"--heat-map", o.heat_map},
                                          {"--html", o.html}};
  if (!o.image.empty()) {
    for (int k = 0; k < frames; ++k)
      files_written.push_back({"--image", frame_path(o.image, k, frames)});
  }
  refuse_overwriting_inputs(files_written, render_inputs(o.render, "--config", o.config));

  // The stream refers to the texture, which therefore outlives it.
  const int map_width =
      job.bump_plan ? job.bump_plan->gradients().width() : job.texture.gradients.width;
  const int map_height =
      job.bump_plan ? job.bump_plan->gradients().height() : job.texture.gradients.height;
  phase.emplace("converting the " + std::to_string(map_width) + "x" + std::to_string(map_height) +
                " bump map to texels");
  const model::AngularTexture texture =
      job.bump_plan ? model::quantize_texture(job.bump_plan->gradients(), p)
                    : model::quantize_texture(job.texture.gradients, p);
  if (job.bump_plan) {
    job.bump_description = job.bump_plan->description();  // now that every row is made
    job.bump_plan.reset();
  }
  // A filtering sampler reads the texel vectors' mip chain instead.
  std::optional<model::VectorMipChain> mips;
  if (p.angular_unit.sampler != golden::SamplerMode::kNearest) {
    mips = model::texel_mip_chain(job.texture, p);
  }
  // The texels (and the chain) are all the frames read of the bump map: its
  // gradients, if made whole, go.
  job.texture.gradients = golden::GradientMap();
  const double import_seconds = seconds_since(import_start);  // with the texture's conversion
  // All outputs or none: they appear together once the last one is written.
  OutputSet files;
  nlohmann::ordered_json frame_reports = nlohmann::json::array();
  std::int64_t total_fragments = 0;
  bm::tlm::Cycle total_cycles = 0;
  double total_wall = 0.0;
  {
    for (int k = 0; k < frames; ++k) {
      job.scene.camera = cameras[static_cast<std::size_t>(k)];
      const std::string label = frame_label(k, frames);
      phase.emplace("rasterizing the " + std::to_string(job.settings.width) + "x" +
                    std::to_string(job.settings.height) + " frame into the host stream");
      // The stream is rasterized on a thread of its own while the
      // simulation reads it, a chunk at a time, so the frame's fragments are
      // never held at once; a second run (--compare-modes) draws it again.
      const auto stream = [&] {
        return std::make_unique<model::StreamedHost>(job.scene, texture, job.texture.edge,
                                                     job.settings, p, mips ? &*mips : nullptr);
      };
      std::unique_ptr<model::StreamedHost> host = stream();
      const std::int64_t fragments = host->fragments();
      const bool long_run = check_run_length(fragments, p, o, err, label);
      SimulationReport report;
      report.import_seconds = k == 0 ? import_seconds : 0.0;
      report.setup = describe(job, o.render);
      const golden::Light& l = job.settings.light;
      const golden::Camera& c = job.scene.camera;
      report.scene = {{"name", o.render.scene},
                      {"width", job.settings.width},
                      {"height", job.settings.height},
                      {"bump", job.bump_description},
                      {"light", {{"kind", light_json_kind(l)}, {"vector", {l.v.x, l.v.y, l.v.z}}}},
                      {"ambient", job.settings.material.ambient},
                      {"specular", job.settings.material.specular},
                      {"shininess", job.settings.material.shininess},
                      {"camera",
                       {{"eye", {c.eye.x, c.eye.y, c.eye.z}},
                        {"target", {c.target.x, c.target.y, c.target.z}},
                        {"up", {c.up.x, c.up.y, c.up.z}}}}};
      if (frames > 1) report.scene["frame"] = k;
      report.params = p;
      phase.emplace("simulating " + std::to_string(fragments) + " fragments on " +
                    std::to_string(p.microarchitecture.pipes) + " pipe(s)");
      const bool series_wanted =
          !o.intervals.empty() || !o.intervals_svg.empty() || !o.html.empty();
      RunReaders readers(p, mode, series_wanted, static_cast<Cycle>(o.interval),
                         o.trace.empty() ? std::nullopt : std::optional{window},
                         job.settings.width, job.settings.height,
                         !o.heat_map.empty() || !o.html.empty());
      report.result = run_mode(*host, p, mode, err, "simulate" + label, long_run, &readers);
      report.accounting = readers.accounting.finish(report.result.cycles);
      report.latency = readers.latency.finish();
      report.stream_seconds = host->raster_seconds();
      const golden::RasterStats v = host->host().raster;
      host.reset();
      report.scene["visibility"] = {{"depth", golden::to_string(job.settings.depth)},
                                    {"rasterized", v.fragments},
                                    {"shaded", v.shaded},
                                    {"written", v.written},
                                    {"covered_pixels", v.covered},
                                    {"overdraw", golden::overdraw(v)},
                                    {"back_faces_culled", v.culled},
                                    {"back_faces_drawn", v.back_faces}};
      report.visibility = describe_visibility(v, job.settings.depth);
      if (!job.import_summary.empty()) report.scene["import"] = job.import_summary;
      if (o.compare_modes) {
        const TimingMode other =
            mode == TimingMode::kExact ? TimingMode::kLoose : TimingMode::kExact;
        std::unique_ptr<model::StreamedHost> again = stream();
        const SimulationResult second =
            run_mode(*again, p, other, err,
                     "simulate" + label + " (" + bm::tlm::to_string(other) + ")", long_run,
                     nullptr);
        const SimulationResult& exact = mode == TimingMode::kExact ? report.result : second;
        const SimulationResult& loose = mode == TimingMode::kExact ? second : report.result;
        report.comparison =
            ModeComparison{exact.cycles, loose.cycles, exact.wall_seconds, loose.wall_seconds};
      }
      if (o.what_if) {
        report.what_if = run_what_if(
            p, report.result.cycles, [&](const model::Params& q, const std::string& name) {
              model::StreamedHost again(job.scene, texture, job.texture.edge, job.settings, q,
                                        mips ? &*mips : nullptr);
              return run_mode(again, q, mode, err, "simulate" + label + " (what if: " + name + ")",
                              long_run, nullptr)
                  .cycles;
            });
      }
      if (!o.image.empty()) {
        write_code_image(files, "--image", frame_path(o.image, k, frames), report.result.codes,
                         bits);
      }
      if (!o.trace.empty()) {
        if (window.begin >= report.result.cycles) {
          throw UsageError("--trace-window: " + o.trace_window + " starts after the run, whose " +
                           "last cycle is " + std::to_string(report.result.cycles - 1) +
                           "; nothing would be traced");
        }
        readers.replay->finish();
        write_trace(files, o.trace, *readers.replay, p, window);
      }
      std::optional<Rgb8Image> heat;
      if (report.latency.pixel_max) {
        heat = heat_map_image(*report.latency.pixel_max, report.latency.min, report.latency.p99);
        report.latency.pixel_max.reset();
        if (!o.heat_map.empty()) write_png(files, o.heat_map, *heat);
      }
      if (series_wanted) {
        const bm::tlm::IntervalSeries series = readers.series->finish(report.result);
        if (!o.intervals.empty()) write_text(files, o.intervals, bm::tlm::interval_csv(series));
        if (!o.intervals_svg.empty()) {
          write_svg(files, o.intervals_svg, interval_plot(series, p, o.render.scene));
        }
        if (!o.html.empty()) {
          HtmlFigures figures;
          figures.interval_svg = render_svg(interval_plot(series, p, o.render.scene));
          figures.frame = code_image_gray(report.result.codes, bits);
          figures.heat_map = std::move(heat);
          write_text(files, o.html, html_report(report, figures));
        }
      }
      if (k == 0) print_import_summary(out, "bumpsim simulate", job);
      if (frames == 1) {
        print_report(out, report);
        if (!o.trace.empty()) {
          const bm::tlm::Cycle last = std::min(window.end, report.result.cycles) - 1;
          out << "  traced cycles " << window.begin << " to " << last << " of "
              << report.result.cycles;
          if (window.end > report.result.cycles) {
            out << " (the window asked for up to " << window.end - 1 << "; the run ends at "
                << report.result.cycles - 1 << ")";
          }
          out << "\n";
        }
        if (!o.heat_map.empty()) {
          out << "  heat map: latency " << report.latency.min << " cycles (dark) to "
              << report.latency.p99 << " (the 99th percentile, yellow; above it full scale); "
              << "grey: no fragment\n";
        }
      } else {
        const SimulationResult& r = report.result;
        out << "bumpsim simulate:" << label << ": eye (" << c.eye.x << ", " << c.eye.y << ", "
            << c.eye.z << "), " << r.fragments << " fragments, " << r.cycles << " cycles, "
            << fixed(r.fragments_per_cycle, 3) << " fragments/cycle, overdraw "
            << fixed(golden::overdraw(v), 3) << ", " << fixed(r.wall_seconds, 2) << " s\n";
      }
      total_fragments += report.result.fragments;
      total_cycles += report.result.cycles;
      total_wall += report.result.wall_seconds;
      frame_reports.push_back(report_json(report));
    }
    if (!o.report.empty()) {
      nlohmann::ordered_json j;
      if (frames == 1) {
        j = frame_reports[0];
      } else {
        j["frames"] = frame_reports;
        j["total"] = {
            {"frames", frames},
            {"fragments", total_fragments},
            {"cycles", total_cycles},
            {"fragments_per_cycle",
             total_cycles > 0 ? static_cast<double>(total_fragments) / total_cycles : 0.0},
            {"wall_seconds", total_wall}};
      }
      write_text(files, o.report, j.dump(2) + "\n");
    }
  }
  const std::vector<std::string> written = files.paths();
  files.commit();

  if (frames > 1) {
    out << "bumpsim simulate: total " << frames << " frames, " << total_fragments << " fragments, "
        << total_cycles << " cycles, "
        << fixed(total_cycles > 0 ? static_cast<double>(total_fragments) / total_cycles : 0.0, 3)
        << " fragments/cycle, " << fixed(total_wall, 2) << " s\n";
  }
  if (!written.empty()) {
    out << "  wrote";
    for (std::size_t k = 0; k < written.size(); ++k) out << (k ? ", " : " ") << written[k];
    out << "\n";
  }
}

}  // namespace bm::cli
