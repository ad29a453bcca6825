#pragma once
// Everything the host hands the hardware for one frame, in boundary formats:
// the triangles with their vertex words, the visible fragments in drawing
// order (each naming its triangle, pixel and texel), the bump texture, the
// material and the tables. The untimed render, the TLM model's fragment
// source and the RTL harness all consume this one stream.
#include <cstdint>
#include <vector>

#include "bm/golden/raster.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/params.hpp"
#include "bm/model/pipe_state.hpp"
#include "bm/model/tables.hpp"
#include "bm/model/texel_filter.hpp"

namespace bm::model {

struct HostTriangle {
  std::array<int, 3> vertices;  // indices into HostStream::vertices
};

struct HostFragment {
  int triangle = 0;  // index into HostStream::triangles
  FragmentWord word;
  int x = 0;  // pixel
  int y = 0;
  bool writes = true;  // its result reaches the image (the late depth test)
};

// A state change in the command stream: after the fragments before
// `first_fragment` and ahead of it, the host writes `writes` (closed by
// COMMIT) to every pipe; the fragments from first_fragment on, up to the next
// change, are shaded with the state they leave.
struct HostStateChange {
  std::size_t first_fragment = 0;
  std::vector<StateWrite> writes;
  ShadeCoefficients coefficients;
  Tables tables;  // the frame's tables with this draw's power table
};

struct HostStream {
  int width = 0;
  int height = 0;
  golden::Edge edge = golden::Edge::kWrap;
  // Every mesh vertex, quantized once, then each vertex of a back-facing
  // triangle of a double-sided draw again with the frame of its other side
  // (golden::back_side), which that triangle uses.
  std::vector<VertexWord> vertices;
  std::vector<HostTriangle> triangles;  // every triangle of the mesh, by index
  std::vector<HostFragment> fragments;
  // The bump texture, not owned: it must outlive the stream (textures are
  // converted once and shared by every frame that uses them).
  const AngularTexture* texture = nullptr;
  // The texel vectors' mip chain, for a filtering sampler; not owned.
  const VectorMipChain* mips = nullptr;
  // The state of the first draw, loaded before the frame starts, and the
  // fixed tables.
  ShadeCoefficients coefficients;
  Tables tables;
  // Every later draw's state, in stream order (first_fragment never
  // decreases); empty for a single-material frame.
  std::vector<HostStateChange> changes;
  golden::RasterStats raster;
};

// Draw 0 is the first draw; draw d > 0 follows changes[d - 1].
inline const ShadeCoefficients& draw_coefficients(const HostStream& h, std::size_t draw) {
  return draw == 0 ? h.coefficients : h.changes[draw - 1].coefficients;
}
inline const Tables& draw_tables(const HostStream& h, std::size_t draw) {
  return draw == 0 ? h.tables : h.changes[draw - 1].tables;
}

// Appends a change to `state` ahead of fragment `first_fragment`: its writes
// (state_writes) and what they leave. Throws ParamError when first_fragment
// is before the last change's, beyond the stream, or inside a triangle (the
// fragment before it belongs to the same triangle): state changes travel
// between draws, and a draw is whole triangles.
void add_state_change(HostStream& h, std::size_t first_fragment, const PipeState& state,
                      const Params& p);

// The state a frame's initial material and power table make.
PipeState initial_state(const HostStream& h);

// The three vertex words of a triangle, in its vertex order.
std::array<VertexWord, 3> triangle_words(const HostStream& h, int triangle);

// With a filtering sampler (angular_unit.sampler bilinear or trilinear) the
// texel vectors' mip chain `mips` is required (not owned, like the texture):
// each fragment word then carries its quad's (u, v, lambda) (DATAPATH.md 5a).
HostStream build_host_stream(const golden::Scene& scene, const AngularTexture& texture,
                             golden::Edge edge, const golden::RenderSettings& settings,
                             const Params& p, const VectorMipChain* mips = nullptr);

}  // namespace bm::model
