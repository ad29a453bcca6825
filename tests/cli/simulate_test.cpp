#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bm/cli/option_values.hpp"
#include "bm/cli/simulate_command.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tlm/trace.hpp"

namespace bm::cli {
namespace {

using bm::tlm::Cycle;
using bm::tlm::kTracedStages;
using bm::tlm::SimulationResult;
using bm::tlm::StageSignals;
using bm::tlm::TimingMode;
using bm::tlm::TraceWindow;

// ---------------------------------------------------------------------------
// parse_trace_window

TEST(ParseTraceWindow, ReadsBothEnds) {
  const TraceWindow w = parse_trace_window("100:250");
  EXPECT_EQ(w.begin, 100);
  EXPECT_EQ(w.end, 250);
  EXPECT_EQ(parse_trace_window("0:1000000").end, 1000000);
}

TEST(ParseTraceWindow, RejectsMalformedEmptyAndOversizedWindows) {
  for (const char* text : {"", "5", ":5", "5:", "a:b", "-1:5", "1:2:3", " 1:4", "1e3:2e3", "5:5",
                           "6:2", "0:1000001", "99999999999999999:100000000000000000"}) {
    EXPECT_THROW(parse_trace_window(text), UsageError) << "'" << text << "'";
  }
}

// ---------------------------------------------------------------------------
// The simulation behind the reports and traces

struct Frame {
  model::Params params;
  model::AngularTexture texture;
  model::HostStream host;
};

// A small sphere; the micro-architecture is squeezed so that every stall
// cause occurs: shallow A1 and A3 FIFOs, a slow L1, two pipes, a sink that is
// ready two cycles in three.
Frame make_frame() {
  Frame f;
  model::MicroArchParams& m = f.params.microarchitecture;
  m.pipes = 2;
  m.a1.fifo_depth = 6;
  m.a3.fifo_depth = 3;
  m.l1.ii = 3;
  m.sink_ready_probability = 0.67;
  RenderOptions o;
  o.size = "40x40";
  o.ambient = "0.05";
  o.specular = "0.3";
  const RenderJob job = prepare_render(o);
  f.texture = model::quantize_texture(job.texture.gradients, f.params);
  f.host = model::build_host_stream(job.scene, f.texture, job.texture.edge, job.settings, f.params);
  return f;
}

SimulationResult run(const Frame& f, TimingMode mode) {
  bm::tlm::SimulationOptions options;
  options.records = true;
  options.mode = mode;
  return bm::tlm::simulate(f.host, f.params, options);
}

// Every cycle of the run, every pipe and stage.
using Waves = std::vector<std::vector<std::array<StageSignals, kTracedStages>>>;  // [cycle][pipe]

Waves replay_all(const SimulationResult& r, const model::Params& p) {
  bm::tlm::WaveformReplay replay(r, p, {0, r.cycles});
  Waves waves;
  for (Cycle c = 0; c < r.cycles; ++c) {
    replay.advance(c);
    waves.emplace_back();
    for (int pipe = 0; pipe < replay.pipes(); ++pipe) waves.back().push_back(replay.signals(pipe));
  }
  return waves;
}

class WaveformReplayTest : public ::testing::TestWithParam<TimingMode> {
 protected:
  static void SetUpTestSuite() { frame_ = new Frame(make_frame()); }
  static void TearDownTestSuite() {
    delete frame_;
    frame_ = nullptr;
  }
  static Frame* frame_;
};
Frame* WaveformReplayTest::frame_ = nullptr;

TEST_P(WaveformReplayTest, AcceptsMatchTheStageCounts) {
  const SimulationResult r = run(*frame_, GetParam());
  const Waves waves = replay_all(r, frame_->params);
  for (int s = 0; s < kTracedStages; ++s) {
    std::int64_t accepts = 0;
    for (const auto& cycle : waves) {
      for (const auto& pipe : cycle) accepts += pipe[static_cast<std::size_t>(s)].accept;
    }
    EXPECT_EQ(accepts, r.stages[static_cast<std::size_t>(s)].items) << r.stages[s].name;
  }
}

TEST_P(WaveformReplayTest, AcceptImpliesReadyAndUpstreamValid) {
  const SimulationResult r = run(*frame_, GetParam());
  const Waves waves = replay_all(r, frame_->params);
  for (std::size_t c = 0; c < waves.size(); ++c) {
    for (const auto& pipe : waves[c]) {
      for (int s = 0; s < kTracedStages; ++s) {
        const StageSignals& here = pipe[static_cast<std::size_t>(s)];
        if (!here.accept) continue;
        EXPECT_TRUE(here.ready) << "cycle " << c << " stage " << s;
        // L2 takes its fragment from the source and its set-up from L1.
        if (s > 0) {
          EXPECT_TRUE(pipe[static_cast<std::size_t>(s - 1)].valid) << "cycle " << c;
        }
      }
    }
  }
}

TEST_P(WaveformReplayTest, OccupancyStaysWithinTheFifoAndMatchesThePeak) {
  const SimulationResult r = run(*frame_, GetParam());
  const Waves waves = replay_all(r, frame_->params);
  for (int s = 0; s + 1 < kTracedStages; ++s) {
    int most = 0;
    for (const auto& cycle : waves) {
      for (const auto& pipe : cycle) {
        const StageSignals& x = pipe[static_cast<std::size_t>(s)];
        EXPECT_EQ(x.valid, x.occupancy > 0);
        most = std::max(most, x.occupancy);
      }
    }
    const bm::tlm::StageReport& report = r.stages[static_cast<std::size_t>(s)];
    // Both count an item on the cycle it is popped (TIMING.md section 3).
    EXPECT_EQ(most, report.peak_occupancy) << report.name;
    if (GetParam() == TimingMode::kExact) {
      EXPECT_LE(most, report.fifo_depth) << report.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, WaveformReplayTest,
                         ::testing::Values(TimingMode::kExact, TimingMode::kLoose),
                         [](const auto& info) { return bm::tlm::to_string(info.param); });

// In the exact mode the recurrences are work-conserving: a stage that is
// ready while its input FIFO holds an item takes it. This is what makes
// `ready` the complement of the II and credit stalls.
TEST(WaveformReplay, ReadyWithInputMeansAccept) {
  const Frame f = make_frame();
  const SimulationResult r = run(f, TimingMode::kExact);
  const Waves waves = replay_all(r, f.params);
  std::int64_t not_ready_with_input = 0;
  for (std::size_t c = 0; c < waves.size(); ++c) {
    for (const auto& pipe : waves[c]) {
      // From A1 on, a stage's only input is the previous stage's FIFO.
      for (int s = 2; s < kTracedStages; ++s) {
        const StageSignals& here = pipe[static_cast<std::size_t>(s)];
        if (!pipe[static_cast<std::size_t>(s - 1)].valid) continue;
        if (here.ready) {
          EXPECT_TRUE(here.accept) << "cycle " << c << " stage " << s;
        } else {
          ++not_ready_with_input;
        }
      }
    }
  }
  // The squeezed FIFOs and the sink pattern do stall.
  EXPECT_GT(not_ready_with_input, 0);
}

TEST(WaveformReplay, AWindowSeesTheSameSignalsAsTheWholeRun) {
  const Frame f = make_frame();
  const SimulationResult r = run(f, TimingMode::kExact);
  const Waves all = replay_all(r, f.params);
  const TraceWindow w{r.cycles / 3, r.cycles / 3 + 200};
  bm::tlm::WaveformReplay replay(r, f.params, w);
  for (Cycle c = w.begin; c < w.end; ++c) {
    replay.advance(c);
    for (int pipe = 0; pipe < replay.pipes(); ++pipe) {
      for (int s = 0; s < kTracedStages; ++s) {
        const StageSignals& a = replay.signals(pipe)[static_cast<std::size_t>(s)];
        const StageSignals& b = all[static_cast<std::size_t>(c)][static_cast<std::size_t>(pipe)]
                                   [static_cast<std::size_t>(s)];
        ASSERT_EQ(a.accept, b.accept) << "cycle " << c << " stage " << s;
        ASSERT_EQ(a.ready, b.ready) << "cycle " << c << " stage " << s;
        ASSERT_EQ(a.occupancy, b.occupancy) << "cycle " << c << " stage " << s;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// The VCD

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VcdTrace, DeclaresEverySignalAndStopsAtTheWindow) {
  const Frame f = make_frame();
  const SimulationResult r = run(f, TimingMode::kExact);
  const std::string path =
      (std::filesystem::temp_directory_path() / "bm_simulate_test_trace.vcd").string();
  bm::tlm::write_vcd_trace(path, r, f.params, {10, 60});
  const std::string vcd = read_all(path);
  std::remove(path.c_str());
  EXPECT_NE(vcd.find("$timescale"), std::string::npos);
  EXPECT_NE(vcd.find(" clk "), std::string::npos);
  EXPECT_NE(vcd.find(" cycle "), std::string::npos);
  EXPECT_NE(vcd.find("$scope module pipe1 $end"), std::string::npos);
  for (const char* stage : bm::tlm::kTracedStageNames) {
    EXPECT_NE(vcd.find(std::string("$scope module ") + stage + " $end"), std::string::npos);
  }
  for (const char* signal : {" accept ", " valid ", " ready ", " occupancy "}) {
    EXPECT_NE(vcd.find(signal), std::string::npos) << signal;
  }
  // 50 cycles at 2.5 ns: the last rising edge at 49 periods, its falling
  // edge half a period later, and nothing after.
  EXPECT_NE(vcd.find("\n#122500\n"), std::string::npos);
  EXPECT_NE(vcd.find("\n#123750\n"), std::string::npos);
  EXPECT_EQ(vcd.find("\n#125000\n"), std::string::npos);
}

TEST(VcdTrace, RefusesAPathWithoutTheExtension) {
  const Frame f = make_frame();
  const SimulationResult r = run(f, TimingMode::kExact);
  EXPECT_THROW(bm::tlm::write_vcd_trace("trace.txt", r, f.params, {0, 10}), std::invalid_argument);
}

TEST(VcdTrace, NamesAnUnwritableFile) {
  const Frame f = make_frame();
  const SimulationResult r = run(f, TimingMode::kExact);
  try {
    bm::tlm::write_vcd_trace("/nonexistent-dir/t.vcd", r, f.params, {0, 10});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'/nonexistent-dir/t.vcd': cannot write"),
              std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------
// Reports

SimulationReport make_report(TimingMode mode) {
  const Frame f = make_frame();
  SimulationReport report;
  report.setup = "scene sphere 40x40";
  report.scene = {{"name", "sphere"}};
  report.params = f.params;
  report.result = run(f, mode);
  report.accounting = bm::tlm::cycle_accounting(report.result, f.params);
  return report;
}

TEST(SimulationReportJson, HoldsTheFiguresUnderStableKeys) {
  const SimulationReport report = make_report(TimingMode::kExact);
  const nlohmann::ordered_json j = report_json(report);
  for (const char* key :
       {"mode", "approximate", "scene", "fragments", "triangles", "pipes", "cycles",
        "fragments_per_cycle", "fragments_per_cycle_per_pipe", "clock_mhz", "pixels_per_second",
        "stages", "memory", "cache", "datapath_counters", "wall_seconds",
        "simulated_fragments_per_second", "params"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["mode"], "exact");
  EXPECT_EQ(j["approximate"], false);
  EXPECT_EQ(j["cycles"], report.result.cycles);
  EXPECT_EQ(j["fragments"], report.result.fragments);
  EXPECT_TRUE(j["cache"].is_null());
  EXPECT_FALSE(j.contains("mode_comparison"));
  ASSERT_EQ(j["stages"].size(), 6u);
  std::vector<std::string> names;
  for (const auto& s : j["stages"]) {
    names.push_back(s["name"]);
    for (const char* cause : {"ii", "credit", "setup", "memory", "backpressure"}) {
      EXPECT_TRUE(s["item_summed_stall_cycles"].contains(cause)) << cause;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"l1", "l2", "a1", "a2", "a3", "sink"}));
  EXPECT_EQ(j["params"]["microarchitecture"]["pipes"], 2);
  // The squeezed configuration stalls for credits and for the sink.
  EXPECT_GT(j["stages"][4]["item_summed_stall_cycles"]["credit"].get<std::int64_t>(), 0);
  EXPECT_GT(j["stages"][5]["item_summed_stall_cycles"]["backpressure"].get<std::int64_t>(), 0);
  // The cycle accounting: per stage the shares of the frame add up to 100%.
  ASSERT_EQ(j["cycle_accounting"]["stages"].size(), 6u);
  for (const auto& st : j["cycle_accounting"]["stages"]) {
    double sum = 0.0;
    for (const char* use : {"busy", "ii", "blocked", "setup", "memory", "starved"}) {
      sum += st[std::string(use) + "_percent"].get<double>();
    }
    EXPECT_NEAR(sum, 100.0, 1e-9) << st["name"];
  }
  EXPECT_FALSE(j["cycle_accounting"]["bottleneck"]["explanation"].get<std::string>().empty());
}

TEST(SimulationReportJson, ComparesTheModes) {
  SimulationReport report = make_report(TimingMode::kLoose);
  report.comparison = ModeComparison{1000, 990, 0.5, 0.1};
  const nlohmann::ordered_json j = report_json(report);
  EXPECT_EQ(j["mode"], "loose");
  EXPECT_EQ(j["approximate"], true);
  EXPECT_EQ(j["mode_comparison"]["exact_cycles"], 1000);
  EXPECT_EQ(j["mode_comparison"]["loose_cycles"], 990);
  EXPECT_DOUBLE_EQ(j["mode_comparison"]["loose_cycle_error_percent"].get<double>(), -1.0);
}

TEST(SimulationSummary, PrintsEveryStageAndFlagsTheLooseMode) {
  const SimulationReport exact = make_report(TimingMode::kExact);
  std::ostringstream out;
  print_report(out, exact);
  const std::string text = out.str();
  for (const char* needle : {"fragments/cycle", "per pipe", "pixels/s", "stall cycles",
                             "memory:", "datapath saturations", "  l1 ", "  sink "}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle;
  }
  EXPECT_EQ(text.find("approximate"), std::string::npos);
  std::ostringstream loose_out;
  print_report(loose_out, make_report(TimingMode::kLoose));
  EXPECT_NE(loose_out.str().find("approximate"), std::string::npos);
}

TEST(Simulation, TheLooseModeUndercountsOrMatches) {
  const Frame f = make_frame();
  EXPECT_LE(run(f, TimingMode::kLoose).cycles, run(f, TimingMode::kExact).cycles);
}

}  // namespace
}  // namespace bm::cli
