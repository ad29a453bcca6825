// A real scene at 1920 x 1080 with trilinear filtering: the cycle-accurate
// TLM model beside the untimed datapath on the same frame, in one run. The
// scene is the glTF torus scripts/make-scene writes (200,000 triangles, a
// 1024 x 1024 normal map; the build generates it, or BM_FILTER_SCENE names
// another .glb/.gltf/.obj). The goal is simulate within 3x of the untimed
// render: compare simulate_exact_* with untimed_render_fixed.
//
//   untimed_render_fixed        model::render_fixed with the mip chain:
//                               rasterization, set-up, the filtering datapath
//   simulate_exact_private      build_host_stream + bm::tlm::simulate, exact,
//                               each pipe's private port with a 4 KiB cache
//   simulate_exact_shared       the same through the shared memory system
//                               (memory_system.kind shared: 4 KiB L1, blocked
//                               layout), 2 pipes
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "bm/cli/render_command.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tlm/simulator.hpp"

#ifndef BM_FILTER_SCENE_DEFAULT
#error "BM_FILTER_SCENE_DEFAULT: the generated scene's path"
#endif

namespace {

using namespace bm;

struct FilterWorkload {
  cli::RenderJob job;
  model::Params p;
  std::unique_ptr<model::AngularTexture> texture;
  std::unique_ptr<model::VectorMipChain> mips;
};

const FilterWorkload& workload() {
  static const std::unique_ptr<FilterWorkload> w = [] {
    auto w = std::make_unique<FilterWorkload>();
    const char* path = std::getenv("BM_FILTER_SCENE");
    cli::RenderOptions o;
    o.scene = path != nullptr ? path : BM_FILTER_SCENE_DEFAULT;
    o.size = "1920x1080";
    o.ambient = "0.05";
    o.specular = "0.3";
    w->job = cli::prepare_file_render(o);
    w->job.settings.method = golden::Method::kAngular;
    w->job.settings.light_vector = golden::LightVector::kInterpolated;
    w->p.angular_unit.sampler = golden::SamplerMode::kTrilinear;
    w->p.microarchitecture.cache_bytes = 4096;
    w->job.settings.sampler = w->p.angular_unit.sampler;
    w->texture = std::make_unique<model::AngularTexture>(
        model::quantize_texture(w->job.texture.gradients, w->p));
    w->mips = std::make_unique<model::VectorMipChain>(model::texel_mip_chain(w->job.texture, w->p));
    std::cerr << "filter_scene_bench: " << o.scene << " at 1920x1080, trilinear\n";
    return w;
  }();
  return *w;
}

void untimed_render_fixed(benchmark::State& state) {
  const FilterWorkload& w = workload();
  std::int64_t fragments = 0;
  for (auto _ : state) {
    const model::FixedRenderResult r = model::render_fixed(
        w.job.scene, *w.texture, w.job.texture.edge, w.job.settings, w.p, w.mips.get());
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.counters.fragments;
  }
  state.SetItemsProcessed(fragments);
}

void simulate_exact(benchmark::State& state, bool shared) {
  const FilterWorkload& w = workload();
  model::Params p = w.p;
  if (shared) {
    p.microarchitecture.cache_bytes = 0;
    p.microarchitecture.pipes = 2;
    p.microarchitecture.memory_system.kind = model::MemorySystemKind::kShared;
    p.microarchitecture.memory_system.layout = model::LayoutKind::kBlocked;
  }
  std::int64_t fragments = 0;
  bm::tlm::Cycle cycles = 0;
  for (auto _ : state) {
    const model::HostStream h = model::build_host_stream(
        w.job.scene, *w.texture, w.job.texture.edge, w.job.settings, p, w.mips.get());
    const bm::tlm::SimulationResult r = bm::tlm::simulate(h, p, {});
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.fragments;
    cycles = r.cycles;
  }
  state.SetItemsProcessed(fragments);
  state.counters["cycles"] = static_cast<double>(cycles);
}

void simulate_exact_private(benchmark::State& state) { simulate_exact(state, false); }
void simulate_exact_shared(benchmark::State& state) { simulate_exact(state, true); }

BENCHMARK(untimed_render_fixed)->Unit(benchmark::kMillisecond);
BENCHMARK(simulate_exact_private)->Unit(benchmark::kMillisecond);
BENCHMARK(simulate_exact_shared)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
