#pragma once
// The TLM tests' workload: a built-in scene shaded as simulate shades it
// (the scene's light, ambient 0.05, specular 0.3), bricks of map x map
// texels (central differences, scale 4, wrap), the texel texture and, for a
// filtering sampler, the vector mip chain; the host stream points into them.
#include <memory>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/texel_filter.hpp"

namespace bm::testing {

struct BricksWorkload {
  golden::Scene scene;
  golden::RenderSettings settings;
  golden::BumpTexture bump;
  std::unique_ptr<model::AngularTexture> texture;
  std::unique_ptr<model::VectorMipChain> mips;
  model::HostStream host;
};

// The camera may be changed before the stream is built (`adjust`).
template <typename Adjust>
std::unique_ptr<BricksWorkload> bricks_workload(const model::Params& p, golden::SceneKind kind,
                                                int size, int map, Adjust adjust) {
  auto w = std::make_unique<BricksWorkload>();
  w->scene = golden::make_scene(kind, size, size);
  adjust(w->scene);
  w->settings.light = golden::directional_light(w->scene.default_light);
  w->settings.material = {0.05, 0.3, 32.0};
  w->settings.width = w->settings.height = size;
  w->bump = golden::make_bump_texture(
      golden::gradients(golden::bricks(map, map), golden::Filter::kCentral, golden::Edge::kWrap,
                        4.0),
      golden::Edge::kWrap);
  w->texture =
      std::make_unique<model::AngularTexture>(model::quantize_texture(w->bump.gradients, p));
  if (p.angular_unit.sampler != golden::SamplerMode::kNearest) {
    w->mips = std::make_unique<model::VectorMipChain>(model::texel_mip_chain(w->bump, p));
  }
  w->host =
      model::build_host_stream(w->scene, *w->texture, w->bump.edge, w->settings, p, w->mips.get());
  return w;
}

inline std::unique_ptr<BricksWorkload> bricks_workload(const model::Params& p,
                                                       golden::SceneKind kind, int size,
                                                       int map = 64) {
  return bricks_workload(p, kind, size, map, [](golden::Scene&) {});
}

}  // namespace bm::testing
