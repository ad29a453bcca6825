// Throughput of the cycle-accurate TLM model beside the untimed datapath on
// one workload (sphere 256 x 256, bricks 256 x 256, default parameters), in
// one run: fragments per second (items_per_second) and the simulated cycles
// (counter). The goal is the exact mode within 3x of the untimed render.
//
//   untimed_render_fixed   model::render_fixed: rasterization and host
//                          set-up, then the datapath, every iteration
//   build_host_stream      rasterization and host set-up alone
//   simulate_exact         bm::tlm::simulate on the prepared host stream
//   simulate_loose         the same, loosely timed
//   simulate_exact_scene   build_host_stream + simulate exact, end to end
//                          (the like-for-like comparison with render_fixed)
#include <benchmark/benchmark.h>

#include "bm/model/fixed_render.hpp"
#include "bm/tlm/simulator.hpp"
#include "sphere_workload.hpp"

namespace {

using namespace bm;

using Workload = bench::SphereWorkload;
const Workload& workload() { return bench::sphere_workload(); }

void untimed_render_fixed(benchmark::State& state) {
  const Workload& w = workload();
  std::int64_t fragments = 0;
  for (auto _ : state) {
    const model::FixedRenderResult r =
        model::render_fixed(w.scene, w.texture, w.edge, w.settings, w.p);
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.counters.fragments;
  }
  state.SetItemsProcessed(fragments);
}

void build_host_stream(benchmark::State& state) {
  const Workload& w = workload();
  std::int64_t fragments = 0;
  for (auto _ : state) {
    const model::HostStream h =
        model::build_host_stream(w.scene, w.texture, w.edge, w.settings, w.p);
    benchmark::DoNotOptimize(h.fragments.data());
    fragments += static_cast<std::int64_t>(h.fragments.size());
  }
  state.SetItemsProcessed(fragments);
}

void simulate_mode(benchmark::State& state, bm::tlm::TimingMode mode, bool from_scene) {
  const Workload& w = workload();
  bm::tlm::SimulationOptions options;
  options.mode = mode;
  std::int64_t fragments = 0;
  bm::tlm::Cycle cycles = 0;
  for (auto _ : state) {
    bm::tlm::SimulationResult r;
    if (from_scene) {
      const model::HostStream h =
          model::build_host_stream(w.scene, w.texture, w.edge, w.settings, w.p);
      r = bm::tlm::simulate(h, w.p, options);
    } else {
      r = bm::tlm::simulate(w.host, w.p, options);
    }
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.fragments;
    cycles = r.cycles;
  }
  state.SetItemsProcessed(fragments);
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["fragments_per_cycle"] =
      static_cast<double>(w.host.fragments.size()) / static_cast<double>(cycles);
}

void simulate_exact(benchmark::State& state) {
  simulate_mode(state, bm::tlm::TimingMode::kExact, false);
}
void simulate_loose(benchmark::State& state) {
  simulate_mode(state, bm::tlm::TimingMode::kLoose, false);
}
void simulate_exact_scene(benchmark::State& state) {
  simulate_mode(state, bm::tlm::TimingMode::kExact, true);
}

BENCHMARK(untimed_render_fixed)->Unit(benchmark::kMillisecond);
BENCHMARK(build_host_stream)->Unit(benchmark::kMillisecond);
BENCHMARK(simulate_exact)->Unit(benchmark::kMillisecond);
BENCHMARK(simulate_loose)->Unit(benchmark::kMillisecond);
BENCHMARK(simulate_exact_scene)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
