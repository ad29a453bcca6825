#pragma once
// The host side of the pipeline, shared by every implementation: per-vertex
// set-up (clip position, tangent frame, light and half vectors) and the
// stream of visible fragments in drawing order. A fragment is visible when
// its triangle faces the camera and it passes the depth test at the time it
// is drawn (early depth test), so a later, nearer fragment may overwrite it.
#include <functional>
#include <vector>

#include "bm/golden/frame.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/raster.hpp"
#include "bm/golden/scene.hpp"

namespace bm::golden {

struct VertexInput {
  ClipVertex clip;
  Frame frame;  // from positions and UVs (vertex_frames)
  Vec3 l;       // unit direction towards the light at the vertex, world space
  Vec3 h;       // unit half vector at the vertex, world space
};

std::vector<VertexInput> vertex_inputs(const Scene& scene, const Light& light, int width,
                                       int height);

// Calls visit(triangle index, fragment) for every visible fragment.
void for_each_visible_fragment(const Scene& scene, const std::vector<VertexInput>& vertices,
                               int width, int height, RasterStats& stats,
                               const std::function<void(int, const Fragment&)>& visit);

}  // namespace bm::golden
