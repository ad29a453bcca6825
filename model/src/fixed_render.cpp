#include "bm/model/fixed_render.hpp"

#include <cmath>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/shade_stream.hpp"

namespace bm::model {

FixedRenderResult render_fixed(const golden::Scene& scene, const golden::BumpTexture& bump,
                               const golden::RenderSettings& s, const Params& p) {
  validate(p);
  if (p.angular_unit.sampler != golden::SamplerMode::kNearest) {
    const VectorMipChain mips = texel_mip_chain(bump, p);
    return render_fixed(scene, quantize_texture(bump.gradients, p), bump.edge, s, p, &mips);
  }
  return render_fixed(scene, quantize_texture(bump.gradients, p), bump.edge, s, p);
}

FixedRenderResult render_fixed(const golden::Scene& scene, const AngularTexture& texture,
                               golden::Edge edge, const golden::RenderSettings& s, const Params& p,
                               const VectorMipChain* mips) {
  const HostStream h = build_host_stream(scene, texture, edge, s, p, mips);
  FixedRenderResult r;
  r.codes = golden::Grid<std::uint16_t>(s.width, s.height, 0);
  r.covered = golden::Grid<std::uint8_t>(s.width, s.height, 0);
  r.raster = h.raster;
  const double length_scale = std::ldexp(1.0, -(p.light_unit.interp_bits - 2));
  shade_stream(h, p, r.counters,
               [&](const HostFragment& f, const LightAngles& light, std::int64_t code) {
                 if (f.writes) {
                   r.codes.at(f.x, f.y) = static_cast<std::uint16_t>(code);
                   r.covered.at(f.x, f.y) = 1;
                 }
                 if (p.light_unit.domain == Domain::kVector) {
                   const FxVec3 l = light.l_vector;
                   const double len = length_scale * std::sqrt(static_cast<double>(l.x) * l.x +
                                                               static_cast<double>(l.y) * l.y +
                                                               static_cast<double>(l.z) * l.z);
                   r.min_light_length = std::fmin(r.min_light_length, len);
                 }
               });
  return r;
}

}  // namespace bm::model
