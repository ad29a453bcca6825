#pragma once
// Renders a golden scene through the bit-accurate datapath: the golden
// rasterizer and host set-up produce the boundary words, the datapath shades
// every visible fragment, and the last fragment written to a pixel wins.
#include <cstdint>

#include "bm/golden/render.hpp"
#include "bm/model/params.hpp"
#include "bm/model/pipeline.hpp"
#include "bm/model/texel_filter.hpp"

namespace bm::model {

struct FixedRenderResult {
  golden::Grid<std::uint16_t> codes;  // output codes, 0 where nothing is drawn
  golden::Grid<std::uint8_t> covered;
  golden::RasterStats raster;
  DatapathCounters counters;
  // Smallest |l'| after L2 (vector domain; 1 in the angle domain), in float.
  double min_light_length = 1.0;
};

// settings.method, settings.light_vector and settings.sampler are not used:
// the datapath is the angular method with the light vector interpolated (and,
// as parameterized, renormalized), sampled as angular_unit.sampler says (a
// filter blends texel vectors, DATAPATH.md 5a).
FixedRenderResult render_fixed(const golden::Scene& scene, const golden::BumpTexture& bump,
                               const golden::RenderSettings& settings, const Params& p);

// The same with the bump texture already in the texel format (the host's
// conversion is done once per texture, not per frame).
// With a filtering sampler, `mips` is the texture's texel-vector chain
// (texel_mip_chain).
FixedRenderResult render_fixed(const golden::Scene& scene, const AngularTexture& texture,
                               golden::Edge edge, const golden::RenderSettings& settings,
                               const Params& p, const VectorMipChain* mips = nullptr);

}  // namespace bm::model
