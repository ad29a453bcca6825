#pragma once
// The host side of the pipeline, shared by every implementation: per-vertex
// set-up (clip position, tangent frame, light and half vectors) and the
// stream of fragments the bump pipe shades, in drawing order.
//
// Triangles are drawn in mesh order. A back-facing triangle is culled unless
// its draw is double-sided; then it is shaded as the surface's other side
// (back_side). The depth test (less-than, cleared to the far plane) decides
// which rasterized fragments are shaded and which shaded results reach the
// image:
// - early: only each pixel's nearest fragment is shaded, as a rasterizer with
//   an early depth test and a depth pre-pass delivers (ties: the first drawn);
//   every shaded fragment is written.
// - late: every rasterized fragment is shaded, in drawing order; its result
//   is written only if it passes the depth test after shading.
// - none: every rasterized fragment is shaded and written, so the image holds
//   the last one drawn at each pixel.
// early and late leave the same image; late shades the overdraw.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bm/golden/frame.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/raster.hpp"
#include "bm/golden/scene.hpp"

namespace bm::golden {

enum class DepthTest { kEarly, kLate, kNone };

struct VertexInput {
  ClipVertex clip;
  Frame frame;  // from positions and UVs (vertex_frames)
  Vec3 l;       // unit direction towards the light at the vertex, world space
  Vec3 h;       // unit half vector at the vertex, world space
};

std::vector<VertexInput> vertex_inputs(const Scene& scene, const Light& light, int width,
                                       int height);

// The other side of a surface: every axis of the frame reversed. The front's
// perturbed normal n - F_u t - F_v b becomes its negation, the normal of the
// same bumps seen from behind (glTF: a visible back face's normals are
// reversed), and the rotated light and half vectors change sign.
Frame back_side(const Frame& f);

// Calls visit(triangle index, fragment, writes) for every fragment the bump
// pipe shades, in drawing order; writes says whether its result reaches the
// image. Fills stats (raster.hpp), the depth test's counts included. With
// `derivatives` the fragments carry their quad's weight derivatives (for the
// level of detail), else those are 0 (rasterize_triangle). `counted`, when
// given, is called once with the number of fragments to be visited, before
// the first visit.
//
// Memory is O(pixels) and independent of the fragment count: the early test
// draws twice (the first pass finds each pixel's nearest triangle, keeping
// the depths of a band of rows at a time, two bands on two threads, in a
// grid of one, two or four bytes a pixel by the mesh's triangle count; the
// second shades), late and none keep a depth buffer of doubles and a
// covered mask.
void for_each_shaded_fragment(const Scene& scene, const std::vector<VertexInput>& vertices,
                              int width, int height, DepthTest depth, RasterStats& stats,
                              const std::function<void(int, const Fragment&, bool)>& visit,
                              bool derivatives = true,
                              const std::function<void(std::int64_t)>& counted = {});

// The screen-space UV derivatives of the 2x2 quad of fragment f of triangle
// t (raster.hpp: coarse differences at the quad's pixel centres), from the
// triangle's vertex UVs: what the level of detail (mip.hpp) is computed from.
UvDerivatives quad_uv_derivatives(const Scene& scene, int triangle, const Fragment& f);

std::string to_string(DepthTest d);
std::optional<DepthTest> parse_depth_test(const std::string& name);

}  // namespace bm::golden
