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
#include "bm/model/tables.hpp"

namespace bm::model {

struct HostTriangle {
  std::array<int, 3> vertices;  // indices into HostStream::vertices
};

struct HostFragment {
  int triangle = 0;  // index into HostStream::triangles
  FragmentWord word;
  int x = 0;  // pixel
  int y = 0;
};

struct HostStream {
  int width = 0;
  int height = 0;
  golden::Edge edge = golden::Edge::kWrap;
  std::vector<VertexWord> vertices;     // every mesh vertex, quantized once
  std::vector<HostTriangle> triangles;  // every triangle of the mesh, by index
  std::vector<HostFragment> fragments;
  // The bump texture, not owned: it must outlive the stream (textures are
  // converted once and shared by every frame that uses them).
  const AngularTexture* texture = nullptr;
  ShadeCoefficients coefficients;
  Tables tables;
  golden::RasterStats raster;
};

// The three vertex words of a triangle, in its vertex order.
std::array<VertexWord, 3> triangle_words(const HostStream& h, int triangle);

HostStream build_host_stream(const golden::Scene& scene, const AngularTexture& texture,
                             golden::Edge edge, const golden::RenderSettings& settings,
                             const Params& p);

}  // namespace bm::model
