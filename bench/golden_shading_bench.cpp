// Golden shading throughput: fragments shaded per second for each method and
// light-vector treatment, on the default sphere scene and on `flat`. Quote
// ratios between rows of one run; absolute rates drift on shared machines.
#include <benchmark/benchmark.h>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"

namespace {

using namespace bm::golden;

void run(benchmark::State& state, SceneKind kind, Method method, LightVector lv) {
  const int size = 256;
  const Scene scene = make_scene(kind, size, size);
  const BumpTexture bump = make_bump_texture(
      gradients(bricks(size, size), Filter::kCentral, Edge::kWrap, 4.0), Edge::kWrap);
  RenderSettings s;
  s.method = method;
  s.light_vector = lv;
  s.width = s.height = size;
  s.light = directional_light(scene.default_light);
  s.material = {0.05, 0.3, 32.0};
  long long fragments = 0;
  for (auto _ : state) {
    const RenderResult r = render(scene, bump, s);
    benchmark::DoNotOptimize(r.image.data.data());
    fragments += r.shaded;
  }
  state.SetItemsProcessed(fragments);
  state.SetLabel("fragments/s = items_per_second");
}

void register_all() {
  for (SceneKind kind : {SceneKind::kSphere, SceneKind::kFlat}) {
    for (Method m : {Method::kBlinn, Method::kPeercy, Method::kAngular}) {
      for (LightVector lv :
           {LightVector::kExact, LightVector::kInterpolated, LightVector::kRenormalized}) {
        if (m == Method::kBlinn && lv != LightVector::kExact) continue;  // Blinn is always exact
        const std::string name = "GoldenShading/" + to_string(kind) + "/" + to_string(m) +
                                 (m == Method::kBlinn ? "" : "/" + to_string(lv));
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
          run(st, kind, m, lv);
        })->Unit(benchmark::kMillisecond);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
