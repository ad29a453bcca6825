#include "bm/tlm/trace.hpp"

#include <sysc/tracing/sc_tracing_ids.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <systemc>

#include "bm/tlm/patterns.hpp"
#include "bm/tlm/sim_context.hpp"

namespace bm::tlm {

namespace {

enum StageIndex { kL1, kL2, kA1, kA2, kA3, kSink };

constexpr std::string_view kVcdExtension = ".vcd";

// One stage's four traced wires.
struct StageWires {
  explicit StageWires(const std::string& prefix)
      : accept((prefix + "_accept").c_str()),
        valid((prefix + "_valid").c_str()),
        ready((prefix + "_ready").c_str()),
        occupancy((prefix + "_occupancy").c_str()) {}
  sc_core::sc_signal<bool> accept;
  sc_core::sc_signal<bool> valid;
  sc_core::sc_signal<bool> ready;
  sc_core::sc_signal<int> occupancy;
};

// Steps through the window one clock period at a time. The values of cycle c
// are written on its rising edge, so a viewer shows them for the whole cycle.
class ReplayModule : public sc_core::sc_module {
 public:
  ReplayModule(sc_core::sc_module_name name, WaveformReplay& replay, TraceWindow window,
               sc_core::sc_time period, sc_core::sc_trace_file* file)
      : sc_core::sc_module(name),
        clk("clk"),
        cycle("cycle"),
        replay_(replay),
        window_(window),
        period_(period) {
    sc_core::sc_trace(file, clk, "clk");
    sc_core::sc_trace(file, cycle, "cycle");
    for (int p = 0; p < replay.pipes(); ++p) {
      for (int s = 0; s < kTracedStages; ++s) {
        const std::string stage = kTracedStageNames[static_cast<std::size_t>(s)];
        wires_.push_back(std::make_unique<StageWires>("p" + std::to_string(p) + "_" + stage));
        StageWires& w = *wires_.back();
        // Dots make VCD scopes: pipe0 > l1 > accept.
        const std::string scope = "pipe" + std::to_string(p) + "." + stage + ".";
        sc_core::sc_trace(file, w.accept, scope + "accept");
        sc_core::sc_trace(file, w.valid, scope + "valid");
        sc_core::sc_trace(file, w.ready, scope + "ready");
        sc_core::sc_trace(file, w.occupancy, scope + "occupancy");
      }
    }
    SC_HAS_PROCESS(ReplayModule);
    cycle_ = window_.begin;
    SC_METHOD(run);
  }

  sc_core::sc_signal<bool> clk;
  sc_core::sc_signal<sc_dt::uint64> cycle;

 private:
  // An SC_METHOD stepping half a period per activation (no coroutine stack):
  // the rising half writes cycle c's signals, the falling half lowers clk.
  void run() {
    if (rising_) {
      if (cycle_ >= window_.end) return;
      replay_.advance(cycle_);
      clk.write(true);
      cycle.write(static_cast<sc_dt::uint64>(cycle_));
      std::size_t w = 0;
      for (int p = 0; p < replay_.pipes(); ++p) {
        for (const StageSignals& s : replay_.signals(p)) {
          StageWires& out = *wires_[w++];
          out.accept.write(s.accept);
          out.valid.write(s.valid);
          out.ready.write(s.ready);
          out.occupancy.write(s.occupancy);
        }
      }
    } else {
      clk.write(false);
      // Stop after the last falling edge, so no time step follows the window.
      if (++cycle_ >= window_.end) return;
    }
    rising_ = !rising_;
    next_trigger(period_ / 2.0);
  }

  bool rising_ = true;
  Cycle cycle_ = 0;
  WaveformReplay& replay_;
  TraceWindow window_;
  sc_core::sc_time period_;
  std::vector<std::unique_ptr<StageWires>> wires_;
};

}  // namespace

WaveformReplay::WaveformReplay(const model::Params& params, TimingMode mode, TraceWindow window)
    : window_(window), m_(params.microarchitecture) {
  const model::MicroArchParams& m = m_;
  seed_ = static_cast<std::uint64_t>(m.seed);
  sink_ready_probability_ = m.sink_ready_probability;
  // Without credits (loosely timed) every FIFO is taken as infinite.
  const bool credits = mode == TimingMode::kExact;
  const std::array<model::StageTiming, kTracedStages> timing = {
      m.l1, m.l2,
      m.a1, model::StageTiming{1, 1, m.a2_fifo_depth},
      m.a3, model::StageTiming{0, 1, 0}};
  const auto pipes = static_cast<std::size_t>(m.pipes);
  pipes_.resize(pipes);
  for (std::size_t p = 0; p < pipes; ++p) {
    PipeTrack& track = pipes_[p];
    track.pipe = static_cast<int>(p);
    for (int s = 0; s < kTracedStages; ++s) {
      StageTrack& st = track.stages[static_cast<std::size_t>(s)];
      st.ii = timing[static_cast<std::size_t>(s)].ii;
      st.depth = credits ? timing[static_cast<std::size_t>(s)].fifo_depth : 0;
    }
  }
}

WaveformReplay::WaveformReplay(const SimulationResult& result, const model::Params& params,
                               TraceWindow window)
    : WaveformReplay(params, result.mode, window) {
  const std::vector<StageStamps>& stamps = result.records.stamps;
  const std::size_t pipes = pipes_.size();
  for (std::size_t k = 0; k < stamps.size(); ++k) add(static_cast<int>(k % pipes), stamps[k]);
  finish();
}

void WaveformReplay::add(int pipe, const StageStamps& f) {
  const model::MicroArchParams& m = m_;
  PipeTrack& track = pipes_[static_cast<std::size_t>(pipe)];
  auto& t = track.stages;
  if (f.l1 >= 0) {
    // A triangle's set-up leaves the L1 FIFO when L2 takes its last fragment.
    if (track.in_triangle) add(t[kL1], track.triangle);
    track.triangle = {f.l1, f.l1 + m.l1.latency, f.l2};
    track.in_triangle = true;
  }
  track.triangle.pop = f.l2;
  add(t[kL2], {f.l2, f.l2 + m.l2.latency, f.a1});
  add(t[kA1], {f.a1, f.a1 + m.a1.latency, f.a2});
  add(t[kA2], {f.a2, f.a2_response, f.a3});
  add(t[kA3], {f.a3, f.a3 + m.a3.latency, f.sink});
  add(t[kSink], {f.sink, f.sink, f.sink});
}

void WaveformReplay::finish() {
  for (PipeTrack& track : pipes_) {
    if (track.in_triangle) add(track.stages[kL1], track.triangle);
    track.in_triangle = false;
  }
}

void WaveformReplay::add(StageTrack& s, const Item& item) {
  // An item gone before the window matters only through its accept, for the
  // initiation interval of the first accept in the window.
  if (item.pop < window_.begin) {
    s.accept_before = item.accept;
    return;
  }
  if (item.accept >= window_.end) return;
  s.items.push_back(item);
}

void WaveformReplay::advance(Cycle c) {
  for (PipeTrack& track : pipes_) {
    for (int s = 0; s < kTracedStages; ++s) {
      StageTrack& st = track.stages[static_cast<std::size_t>(s)];
      const std::vector<Item>& items = st.items;
      while (st.accepted < items.size() && items[st.accepted].accept < c) ++st.accepted;
      while (st.arrived < items.size() && items[st.arrived].done <= c) ++st.arrived;
      while (st.popped < items.size() && items[st.popped].pop < c) ++st.popped;
      StageSignals& out = track.now[static_cast<std::size_t>(s)];
      out.accept = st.accepted < items.size() && items[st.accepted].accept == c;
      if (s == kSink) {
        out.ready = pattern_event(seed_, sink_stream(track.pipe), static_cast<std::uint64_t>(c),
                                  sink_ready_probability_);
        continue;
      }
      // Items popped before c left no trace in the counts that follow: each
      // was counted as accepted and as arrived before it was popped.
      const Cycle last = st.accepted > 0 ? items[st.accepted - 1].accept : st.accept_before;
      const bool by_ii = last < 0 || c >= last + st.ii;
      const bool by_credit =
          st.depth == 0 || st.accepted - st.popped < static_cast<std::size_t>(st.depth);
      out.ready = by_ii && by_credit;
      out.occupancy = static_cast<int>(st.arrived - st.popped);
      out.valid = out.occupancy > 0;
    }
  }
}

void write_vcd_trace(const std::string& path, const SimulationResult& result,
                     const model::Params& params, TraceWindow window) {
  WaveformReplay replay(result, params, window);
  write_vcd_trace(path, replay, params, window);
}

void write_vcd_trace(const std::string& path, WaveformReplay& replay,
                     const model::Params& params, TraceWindow window) {
  if (path.size() <= kVcdExtension.size() ||
      path.compare(path.size() - kVcdExtension.size(), kVcdExtension.size(), kVcdExtension) != 0) {
    throw std::invalid_argument("write_vcd_trace: '" + path + "' does not end in .vcd");
  }
  if (window.begin < 0 || window.end <= window.begin ||
      window.end - window.begin > kMaxTraceWindowCycles) {
    throw std::invalid_argument("write_vcd_trace: bad window");
  }
  // SystemC reports an unopenable trace file only from inside the
  // simulation, as a multi-line report; opening it here first gives the
  // usual one-line error.
  if (std::FILE* f = std::fopen(path.c_str(), "w")) {
    std::fclose(f);
  } else {
    throw std::runtime_error("'" + path + "': cannot write: " + std::strerror(errno));
  }
  fresh_simulation_context();
  const sc_core::sc_time period(1e3 / params.microarchitecture.clock_mhz, sc_core::SC_NS);
  sc_core::sc_trace_file* file =
      sc_core::sc_create_vcd_trace_file(path.substr(0, path.size() - kVcdExtension.size()).c_str());
  // SystemC notes the time unit on stdout, default or set; the unit is
  // stated in the file's header anyway, and stdout is the command's summary.
  sc_core::sc_report_handler::set_actions(sc_core::SC_ID_TRACING_TIMESCALE_UNIT_,
                                          sc_core::SC_DO_NOTHING);
  file->set_time_unit(1, sc_core::SC_PS);
  // The trace file reads the module's signals until it is closed, so the
  // module outlives it.
  auto module = std::make_unique<ReplayModule>("trace_replay", replay, window, period, file);
  try {
    sc_core::sc_start();
  } catch (const std::exception& e) {
    sc_core::sc_close_vcd_trace_file(file);
    std::remove(path.c_str());
    throw std::runtime_error("'" + path + "': cannot write the trace: " + e.what());
  }
  sc_core::sc_close_vcd_trace_file(file);
}

}  // namespace bm::tlm
