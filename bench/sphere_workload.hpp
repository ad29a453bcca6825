#pragma once
// The benchmarks' shared workload: the sphere at 256 x 256 with bricks 256 x
// 256 (central filter, bump scale 4, wrap), the scene's default light,
// ambient 0.05, specular 0.3, shininess 32, default parameters; the scene,
// settings and texel-format texture prepared once. The host stream points to
// the texture, so the workload stays where it is built.
#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"

namespace bm::bench {

struct SphereWorkload {
  model::Params p;
  golden::Scene scene;
  golden::RenderSettings settings;
  golden::Edge edge = golden::Edge::kWrap;
  model::AngularTexture texture;
  model::HostStream host;
};

inline const SphereWorkload& sphere_workload() {
  static const std::unique_ptr<SphereWorkload> w = [] {
    auto w = std::make_unique<SphereWorkload>();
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
    w->texture = model::quantize_texture(bump.gradients, w->p);
    w->host = model::build_host_stream(w->scene, w->texture, w->edge, w->settings, w->p);
    return w;
  }();
  return *w;
}

}  // namespace bm::bench
