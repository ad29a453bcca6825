// Speed of the Verilated RTL pipeline beside the cycle-accurate TLM model on
// one workload (sphere 256 x 256, bricks, default parameters), in one run:
// fragments per second (items_per_second) and simulated cycles per second
// (cycles_per_second). The goal is the exact TLM model (tlm_exact) at least
// 20x faster than the RTL (rtl_pipeline), as the ratio of their
// items_per_second in one run:
//   rtl_bench --benchmark_filter='tlm_exact|rtl_pipeline'
// (--benchmark_repetitions=5 and the medians where the machine is shared).
//
//   tlm_exact        bm::tlm::simulate, exact mode, on the prepared host stream
//   tlm_loose        the same, loosely timed (approximate cycles; for scale)
//   rtl_pipeline     the Verilated bm_top (build "default") under the harness:
//                    the same stream, memory model and patterns, every
//                    fragment checked by the scoreboard against prepared
//                    expectations
//   rtl_regression   bm::tb::run_regression with one X seed: the above plus
//                    the datapath reference and the TLM run it compares with
#include <benchmark/benchmark.h>

#include <vector>

#include "bm/tb/regression.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm_rtl_pipelines.hpp"
#include "sphere_workload.hpp"

namespace {

using namespace bm;

// The workload and the scoreboard's expectations, prepared once.
struct Expected {
  std::vector<tb::FragmentResult> values;
  std::vector<tb::Cycle> cycles;
};

using Workload = bench::SphereWorkload;
const Workload& workload() { return bench::sphere_workload(); }

const Expected& expected() {
  static const Expected e = [] {
    const Workload& w = workload();
    return Expected{tb::datapath_results(w.host, w.p), tb::tlm_sink_cycles(w.host, w.p)};
  }();
  return e;
}

void report(benchmark::State& state, std::int64_t fragments, std::int64_t cycles) {
  state.SetItemsProcessed(fragments);
  state.counters["cycles_per_second"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}

void tlm_mode(benchmark::State& state, bm::tlm::TimingMode mode) {
  const Workload& w = workload();
  bm::tlm::SimulationOptions options;
  options.mode = mode;
  std::int64_t fragments = 0, cycles = 0;
  for (auto _ : state) {
    const bm::tlm::SimulationResult r = bm::tlm::simulate(w.host, w.p, options);
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.fragments;
    cycles += r.cycles;
  }
  report(state, fragments, cycles);
}

void tlm_exact(benchmark::State& state) { tlm_mode(state, bm::tlm::TimingMode::kExact); }
void tlm_loose(benchmark::State& state) { tlm_mode(state, bm::tlm::TimingMode::kLoose); }

void rtl_pipeline(benchmark::State& state) {
  const Workload& w = workload();
  std::int64_t fragments = 0, cycles = 0;
  for (auto _ : state) {
    tb::Scoreboard board(expected().values, expected().cycles, w.host, w.p);
    tb::PipelineHarness<Vbm_top_default> h(w.host, w.p, board, {});
    const tb::HarnessResult r = h.run();
    if (!board.finish().clean()) state.SkipWithError("the RTL disagrees with the models");
    fragments += r.fragments;
    cycles += r.cycles;
  }
  report(state, fragments, cycles);
}

void rtl_regression(benchmark::State& state) {
  const Workload& w = workload();
  std::string why;
  const tb::RtlBuild* build = tb::find_rtl_build(w.p, why);
  std::int64_t fragments = 0, cycles = 0;
  for (auto _ : state) {
    const tb::RegressionResult r = tb::run_regression(*build, w.host, w.p, {});
    if (!r.clean()) state.SkipWithError("the RTL disagrees with the models");
    fragments += r.fragments;
    cycles += r.seeds.front().harness.cycles;
  }
  report(state, fragments, cycles);
}

BENCHMARK(tlm_exact)->Unit(benchmark::kMillisecond);
BENCHMARK(tlm_loose)->Unit(benchmark::kMillisecond);
BENCHMARK(rtl_pipeline)->Unit(benchmark::kMillisecond);
BENCHMARK(rtl_regression)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
