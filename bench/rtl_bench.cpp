// Speed of the Verilated RTL pipeline beside the cycle-accurate TLM model on
// one workload (sphere 256 x 256, bricks, default parameters), in one run:
// fragments per second (items_per_second) and simulated cycles per second
// (cycles_per_second). The goal is the TLM model at least 10x faster than
// the RTL.
//
//   tlm_exact        bm::tlm::simulate, exact mode, on the prepared host stream
//   rtl_pipeline     the Verilated bm_top (build "default") under the harness:
//                    the same stream, memory model and patterns, every
//                    fragment checked by the scoreboard against prepared
//                    expectations
//   rtl_regression   bm::tb::run_regression with one X seed: the above plus
//                    the datapath reference and the TLM run it compares with
#include <benchmark/benchmark.h>

#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tb/regression.hpp"
#include "bm/tlm/simulator.hpp"
#include "bm_rtl_pipelines.hpp"

namespace {

using namespace bm;

struct Workload {
  model::Params p;
  golden::Scene scene;
  golden::RenderSettings settings;
  golden::Edge edge = golden::Edge::kWrap;
  model::AngularTexture texture;
  model::HostStream host;
  std::vector<tb::FragmentResult> values;
  std::vector<tb::Cycle> cycles;
};

const Workload& workload() {
  static const std::unique_ptr<Workload> w = [] {
    auto w = std::make_unique<Workload>();
    const int size = 256;
    w->scene = golden::make_scene(golden::SceneKind::kSphere, size, size);
    w->settings.width = w->settings.height = size;
    w->settings.light = golden::directional_light(w->scene.default_light);
    w->settings.material = {0.05, 0.3, 32.0};
    w->settings.method = golden::Method::kAngular;
    w->settings.light_vector = golden::LightVector::kInterpolated;
    const golden::BumpTexture bump = golden::make_bump_texture(
        golden::gradients(golden::bricks(256, 256), golden::Filter::kCentral, w->edge, 4.0),
        w->edge);
    w->texture = model::quantize_texture(bump.normals, w->p);
    w->host = model::build_host_stream(w->scene, w->texture, w->edge, w->settings, w->p);
    w->values = tb::datapath_results(w->host, w->p);
    w->cycles = tb::tlm_sink_cycles(w->host, w->p);
    return w;
  }();
  return *w;
}

void report(benchmark::State& state, std::int64_t fragments, std::int64_t cycles) {
  state.SetItemsProcessed(fragments);
  state.counters["cycles_per_second"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}

void tlm_exact(benchmark::State& state) {
  const Workload& w = workload();
  std::int64_t fragments = 0, cycles = 0;
  for (auto _ : state) {
    const bm::tlm::SimulationResult r = bm::tlm::simulate(w.host, w.p, {});
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.fragments;
    cycles += r.cycles;
  }
  report(state, fragments, cycles);
}

void rtl_pipeline(benchmark::State& state) {
  const Workload& w = workload();
  std::int64_t fragments = 0, cycles = 0;
  for (auto _ : state) {
    tb::Scoreboard board(w.values, w.cycles, {tb::pipe_stimulus(w.host, w.p, 0)});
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
BENCHMARK(rtl_pipeline)->Unit(benchmark::kMillisecond);
BENCHMARK(rtl_regression)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
