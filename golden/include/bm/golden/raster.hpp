#pragma once
// Triangle scan conversion as fixed-function hardware does it: snapped
// integer vertex positions, exact integer edge functions, top-left fill rule.
// The reference for coverage, perspective-correct interpolation and depth.
#include <array>
#include <functional>

#include "bm/golden/camera.hpp"
#include "bm/golden/grid.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

// Screen positions are snapped to 1 / 2^kSubpixelBits of a pixel.
inline constexpr int kSubpixelBits = 8;

struct Fragment {
  int x = 0;           // pixel column, 0 at the left
  int y = 0;           // pixel row, 0 at the top
  double depth = 0.0;  // z_ndc, interpolated linearly in screen space
  // Perspective-correct barycentrics of the triangle's vertices, in input
  // order; they sum to 1.
  std::array<double, 3> weights{};
  bool front = true;  // the triangle faces the camera (counter-clockwise on screen)
  // Coarse screen-space derivatives of the weights over the fragment's 2x2
  // quad, for the level of detail (mip.hpp). Quads are aligned at even x and
  // even y; with (x0, y0) the quad's top-left pixel and w(x, y) the
  // perspective-correct barycentrics at the centre of pixel (x, y),
  //   weights_dx = w(x0 + 1, y0) - w(x0, y0)   (the top row)
  //   weights_dy = w(x0, y0 + 1) - w(x0, y0)   (the left column),
  // so every fragment of a quad carries the same values, as a quad-based
  // texture unit sees them. w is evaluated analytically at those centres
  // whether or not the triangle covers them (helper pixels): the triangle's
  // plane extends beyond its edges. Where that extension fails, because
  // interpolated 1 / w is not positive at one of the three centres (it lies
  // beyond the plane's vanishing line, possible only next to triangles seen
  // nearly edge-on), both are instead the exact derivatives of the weights
  // at this fragment's own centre, per pixel step. Zero for a fragment not
  // made by the rasterizer.
  std::array<double, 3> weights_dx{};
  std::array<double, 3> weights_dy{};
};

// Screen-space derivatives of the texture coordinates, per pixel step: dx
// along +x (right), dy along +y (down the image).
struct UvDerivatives {
  Vec2 dx;
  Vec2 dy;
};

// The derivatives of uv = sum_k weights[k] uv[k] from the fragment's weight
// derivatives: exact for the coarse differences, as uv is linear in the
// weights. uv[k] is the texture coordinate of the triangle's vertex k, in the
// caller's order.
UvDerivatives uv_derivatives(const Fragment& f, const std::array<Vec2, 3>& uv);

// Front = counter-clockwise on screen with y up (NDC), i.e. as seen in the image.
enum class CullMode { kNone, kBack, kFront };

struct RasterStats {
  long long triangles_in = 0;
  long long culled = 0;
  long long degenerate = 0;  // zero area after snapping
  long long fragments = 0;   // fragments emitted
  // Filled by the fragment stream (fragment_stream.hpp), not the rasterizer:
  long long back_faces = 0;  // back-facing triangles drawn (double-sided draws)
  long long shaded = 0;      // fragments sent into the bump pipe
  long long written = 0;     // shaded fragments whose result reaches the image
  long long covered = 0;     // pixels drawn at the end of the frame
};

// Shaded fragments per covered pixel: 1 with the early depth test on a scene
// without coincident surfaces, more with late or no depth test; 0 for an
// empty frame.
double overdraw(const RasterStats& s);

// Viewport: pixel x = (x_ndc + 1) / 2 * width, pixel row y = (1 - y_ndc) / 2 *
// height; the centre of pixel (x, y) is at (x + 0.5, y + 0.5). Calls emit for
// every pixel whose centre is covered under the top-left rule and whose depth
// lies in [-1, 1]. No near/far clipping: throws InputError if any vertex has
// w <= 0 or is not finite, or lies outside the guard band (about 2 million
// pixels from the viewport), or if width / height are not in [1, 2^20].
// Without `derivatives` the fragments' weights_dx and weights_dy stay 0: only
// a filtering sampler reads them, and the quad's three extra evaluations are
// most of a fragment's cost.
// `rows` limits the scan to the pixel rows [first, end) (a band of the
// frame, for a pass that keeps per-pixel state of one band at a time); the
// fragments in it are exactly those the whole frame's scan makes there.
struct RowRange {
  int first = 0;
  int end = 1 << 30;
};
void rasterize_triangle(const std::array<ClipVertex, 3>& v, int width, int height, CullMode cull,
                        RasterStats& stats, const std::function<void(const Fragment&)>& emit,
                        bool derivatives = true, RowRange rows = {});

// A z buffer cleared to +infinity, so that every depth in [-1, 1] passes.
class DepthBuffer {
 public:
  DepthBuffer(int width, int height);

  // Less-than test: stores depth and returns true only if it is nearer than
  // the stored one. Throws std::out_of_range outside the buffer.
  bool test_and_set(int x, int y, double depth);
  double depth(int x, int y) const;
  int width() const { return depth_.width; }
  int height() const { return depth_.height; }

 private:
  void check(int x, int y) const;
  Grid<double> depth_;
};

}  // namespace bm::golden
