// Fixed-point datapath render throughput beside the float golden render of
// the same method (angular), scene and settings, in one run: fragments per
// second (items_per_second). The goal is the fixed path within 2x of float.
#include <benchmark/benchmark.h>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/fixed_render.hpp"

namespace {

using namespace bm;

struct Workload {
  golden::Scene scene;
  golden::BumpTexture bump;
  golden::RenderSettings settings;
};

Workload make_workload(golden::SceneKind kind) {
  const int size = 256;
  Workload w{golden::make_scene(kind, size, size),
             golden::make_bump_texture(
                 golden::gradients(golden::bricks(256, 256), golden::Filter::kCentral,
                                   golden::Edge::kWrap, 4.0),
                 golden::Edge::kWrap),
             {}};
  w.settings.width = w.settings.height = size;
  w.settings.light = golden::directional_light(w.scene.default_light);
  w.settings.material = {0.05, 0.3, 32.0};
  w.settings.method = golden::Method::kAngular;
  w.settings.light_vector = golden::LightVector::kInterpolated;
  return w;
}

void golden_angular(benchmark::State& state, golden::SceneKind kind) {
  const Workload w = make_workload(kind);
  long long fragments = 0;
  for (auto _ : state) {
    const golden::RenderResult r = golden::render(w.scene, w.bump, w.settings);
    benchmark::DoNotOptimize(r.image.data.data());
    fragments += r.shaded;
  }
  state.SetItemsProcessed(fragments);
}

void fixed_datapath(benchmark::State& state, golden::SceneKind kind) {
  const Workload w = make_workload(kind);
  const model::Params p;
  // Like the golden BumpTexture, the texel-format texture is prepared once.
  const model::AngularTexture texture = model::quantize_texture(w.bump.gradients, p);
  long long fragments = 0;
  for (auto _ : state) {
    const model::FixedRenderResult r =
        model::render_fixed(w.scene, texture, w.bump.edge, w.settings, p);
    benchmark::DoNotOptimize(r.codes.data.data());
    fragments += r.counters.fragments;
  }
  state.SetItemsProcessed(fragments);
}

BENCHMARK_CAPTURE(golden_angular, sphere, golden::SceneKind::kSphere)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fixed_datapath, sphere, golden::SceneKind::kSphere)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(golden_angular, flat, golden::SceneKind::kFlat)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(fixed_datapath, flat, golden::SceneKind::kFlat)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
