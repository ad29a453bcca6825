#include "bm/golden/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {

using Fixed = std::int64_t;

constexpr Fixed kOne = Fixed{1} << kSubpixelBits;  // one pixel in sub-pixel units
constexpr Fixed kHalf = kOne / 2;
constexpr int kMaxViewport = 1 << 20;
// Snapped coordinates stay within +-2^29 so that every edge function (a
// difference of two products of coordinate differences up to 2^30) stays
// below 2^61 and cannot overflow int64.
constexpr double kGuardBand = static_cast<double>(Fixed{1} << 29);

struct ScreenVertex {
  Fixed x;  // sub-pixel units, y down
  Fixed y;
  double z_ndc;
  double inv_w;
};

void validate_inputs(const std::array<ClipVertex, 3>& v, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxViewport || height > kMaxViewport) {
    throw InputError("viewport size must be between 1 and 2^20 pixels");
  }
  for (const ClipVertex& c : v) {
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))) {
      throw InputError("triangle vertex must be finite");
    }
  }
  for (const ClipVertex& c : v) {
    if (!(c.w > 0.0)) throw InputError("triangle crosses the eye plane");
  }
}

Fixed snap(double subpixels) {
  if (!(std::abs(subpixels) <= kGuardBand)) {
    throw InputError("triangle vertex lies outside the rasterizer guard band");
  }
  return std::llround(subpixels);
}

// Every triangle sharing a clip vertex goes through this same arithmetic, so
// a shared vertex snaps to the same integer point in all of them.
ScreenVertex to_screen(const ClipVertex& c, int width, int height) {
  const double x_ndc = c.x / c.w, y_ndc = c.y / c.w;
  const double sx = (x_ndc + 1.0) * 0.5 * width * static_cast<double>(kOne);
  const double sy = (1.0 - y_ndc) * 0.5 * height * static_cast<double>(kOne);
  return {snap(sx), snap(sy), c.z / c.w, 1.0 / c.w};
}

// cross(p - a, b - a) in y-down screen coordinates: positive when p lies on
// the interior side of a -> b for a triangle that is counter-clockwise as
// seen in the image (y up).
Fixed edge(const ScreenVertex& a, const ScreenVertex& b, Fixed px, Fixed py) {
  return (px - a.x) * (b.y - a.y) - (py - a.y) * (b.x - a.x);
}

// Top-left rule, for edge a -> b of a triangle counter-clockwise in the image
// (interior on the left of a -> b with y up). A sample exactly on an edge is
// inside only if the edge is
//   a top edge:  horizontal with the interior below it (it runs right to
//                left: dy == 0, dx < 0 in y-down units), or
//   a left edge: not horizontal with the interior to its right (it runs
//                down the image: dy > 0 in y-down units).
// This equals sampling a hair right of and a hair below the centre, at
// (x + e, y + e^2) in y-down units for an infinitesimal e > 0. Such a point
// lies on no edge, so the two triangles sharing an edge, which run it in
// opposite directions, never both take and never both miss a sample on it,
// and the triangles meeting at a vertex on a sample take it exactly once.
bool top_left(const ScreenVertex& a, const ScreenVertex& b) {
  const Fixed dx = b.x - a.x, dy = b.y - a.y;
  return dy > 0 || (dy == 0 && dx < 0);
}

bool covers(Fixed e, bool is_top_left) { return e > 0 || (e == 0 && is_top_left); }

// Integer division truncates towards zero; the bounding box of a triangle
// left of or above the viewport needs the floor.
Fixed floor_div(Fixed a, Fixed b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Pixel indices of the first centre (k * kOne + kHalf) at or after s and of
// the last at or before s, clamped to the viewport (an empty range if none).
int first_centre_at_or_after(Fixed s, int size) {
  const Fixed k = -floor_div(-(s - kHalf), kOne);
  return static_cast<int>(std::clamp<Fixed>(k, 0, size));
}
int last_centre_at_or_before(Fixed s, int size) {
  const Fixed k = floor_div(s - kHalf, kOne);
  return static_cast<int>(std::clamp<Fixed>(k, -1, size - 1));
}

// The triangle after snapping, turned counter-clockwise; order maps its
// vertices back to the caller's.
struct Setup {
  std::array<ScreenVertex, 3> s;
  std::array<int, 3> order;
  Fixed area;                    // twice the area in sub-pixel units squared, > 0
  std::array<bool, 3> top_left;  // of the edge opposite each vertex
  bool front = true;             // counter-clockwise on screen
};

// Barycentrics are exact integer ratios in screen space; depth is affine in
// screen space, while attributes are affine in 1 / w.
Fragment shade(const Setup& t, int x, int y, const std::array<Fixed, 3>& e) {
  Fragment f;
  f.x = x;
  f.y = y;
  f.front = t.front;
  std::array<double, 3> q{};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double b = static_cast<double>(e[i]) / static_cast<double>(t.area);
    f.depth += b * t.s[i].z_ndc;
    q[i] = b * t.s[i].inv_w;
    sum += q[i];
  }
  for (int i = 0; i < 3; ++i) f.weights[t.order[i]] = q[i] / sum;
  return f;
}

// The centre of pixel k, in sub-pixel units.
Fixed centre(int k) { return Fixed{k} * kOne + kHalf; }

// The perspective-correct barycentrics at (px, py), in the set-up's vertex
// order, from the edge functions of the triangle's plane, which extend beyond
// its edges; as shade() computes them inside. False where interpolated 1 / w
// (the sum of b_i / w_i) is not positive: the point lies on or beyond the
// plane's vanishing line and has no texture coordinate.
bool plane_weights(const Setup& t, Fixed px, Fixed py, std::array<double, 3>& w) {
  std::array<double, 3> q{};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Fixed e = edge(t.s[(i + 1) % 3], t.s[(i + 2) % 3], px, py);
    q[i] = static_cast<double>(e) / static_cast<double>(t.area) * t.s[i].inv_w;
    sum += q[i];
  }
  if (!(sum > 0.0)) return false;
  for (int i = 0; i < 3; ++i) w[i] = q[i] / sum;
  return true;
}

// Weight derivatives in the set-up's vertex order.
struct WeightDerivatives {
  std::array<double, 3> dx{};
  std::array<double, 3> dy{};
  bool coarse = true;  // the quad's differences, shared by its fragments
};

// The exact derivatives of w_i = q_i / S at (px, py) per pixel step, where
// q_i = b_i / w_i is linear in screen space: w_i' = (q_i' - w_i S') / S.
WeightDerivatives exact_derivatives(const Setup& t, Fixed px, Fixed py) {
  std::array<double, 3> q{}, qx{}, qy{};
  double sum = 0.0, sum_x = 0.0, sum_y = 0.0;
  const double area = static_cast<double>(t.area);
  for (int i = 0; i < 3; ++i) {
    const ScreenVertex& a = t.s[(i + 1) % 3];
    const ScreenVertex& b = t.s[(i + 2) % 3];
    const double e = static_cast<double>(edge(a, b, px, py));
    // d e / d px = b.y - a.y and d e / d py = a.x - b.x, per sub-pixel unit.
    q[i] = e / area * t.s[i].inv_w;
    qx[i] = static_cast<double>((b.y - a.y) * kOne) / area * t.s[i].inv_w;
    qy[i] = static_cast<double>((a.x - b.x) * kOne) / area * t.s[i].inv_w;
    sum += q[i];
    sum_x += qx[i];
    sum_y += qy[i];
  }
  WeightDerivatives d;
  d.coarse = false;
  for (int i = 0; i < 3; ++i) {
    const double w = q[i] / sum;
    d.dx[i] = (qx[i] - w * sum_x) / sum;
    d.dy[i] = (qy[i] - w * sum_y) / sum;
  }
  return d;
}

// Fragment.weights_dx / weights_dy for the fragment at pixel (x, y), which
// the triangle covers (so that 1 / w is positive at its own centre).
WeightDerivatives quad_derivatives(const Setup& t, int x, int y) {
  const int x0 = x & ~1, y0 = y & ~1;
  std::array<double, 3> top_left{}, top_right{}, bottom_left{};
  if (!plane_weights(t, centre(x0), centre(y0), top_left) ||
      !plane_weights(t, centre(x0 + 1), centre(y0), top_right) ||
      !plane_weights(t, centre(x0), centre(y0 + 1), bottom_left)) {
    return exact_derivatives(t, centre(x), centre(y));
  }
  WeightDerivatives d;
  for (int i = 0; i < 3; ++i) {
    d.dx[i] = top_right[i] - top_left[i];
    d.dy[i] = bottom_left[i] - top_left[i];
  }
  return d;
}

bool inside(const Setup& t, Fixed px, Fixed py, std::array<Fixed, 3>& e) {
  for (int i = 0; i < 3; ++i) {
    e[i] = edge(t.s[(i + 1) % 3], t.s[(i + 2) % 3], px, py);
    if (!covers(e[i], t.top_left[i])) return false;
  }
  return true;
}

// Visits the pixel centres of the bounding box clipped to the viewport.
void scan(const Setup& t, int width, int height, RowRange rows, RasterStats& stats,
          const std::function<void(const Fragment&)>& emit, bool derivatives) {
  const auto [min_x, max_x] = std::minmax({t.s[0].x, t.s[1].x, t.s[2].x});
  const auto [min_y, max_y] = std::minmax({t.s[0].y, t.s[1].y, t.s[2].y});
  const int x0 = first_centre_at_or_after(min_x, width);
  const int x1 = last_centre_at_or_before(max_x, width);
  const int y0 = std::max(rows.first, first_centre_at_or_after(min_y, height));
  const int y1 = std::min(rows.end - 1, last_centre_at_or_before(max_y, height));
  std::array<Fixed, 3> e{};
  // The two fragments of a quad's row share its coarse derivatives.
  WeightDerivatives quad;
  int quad_x = -1, quad_y = -1;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!inside(t, centre(x), centre(y), e)) continue;
      Fragment f = shade(t, x, y, e);
      // A negated range test, so that a NaN depth is skipped as well.
      if (!(f.depth >= -1.0 && f.depth <= 1.0)) continue;
      if (!derivatives) {
        ++stats.fragments;
        emit(f);
        continue;
      }
      if (!(quad.coarse && quad_x == x / 2 && quad_y == y / 2)) {
        quad = quad_derivatives(t, x, y);
        quad_x = x / 2;
        quad_y = y / 2;
      }
      for (int i = 0; i < 3; ++i) {
        f.weights_dx[t.order[i]] = quad.dx[i];
        f.weights_dy[t.order[i]] = quad.dy[i];
      }
      ++stats.fragments;
      emit(f);
    }
  }
}

bool culled(CullMode cull, bool front) {
  return (cull == CullMode::kBack && !front) || (cull == CullMode::kFront && front);
}

// False, with the reason counted, for a triangle that cannot cover anything.
bool set_up(CullMode cull, RasterStats& stats, Setup& t) {
  const Fixed signed_area = edge(t.s[1], t.s[2], t.s[0].x, t.s[0].y);
  if (signed_area == 0) {
    ++stats.degenerate;
    return false;
  }
  const bool front = signed_area > 0;
  t.front = front;
  if (culled(cull, front)) {
    ++stats.culled;
    return false;
  }
  if (!front) {
    std::swap(t.s[1], t.s[2]);
    std::swap(t.order[1], t.order[2]);
  }
  t.area = front ? signed_area : -signed_area;
  for (int i = 0; i < 3; ++i) t.top_left[i] = top_left(t.s[(i + 1) % 3], t.s[(i + 2) % 3]);
  return true;
}

}  // namespace

void rasterize_triangle(const std::array<ClipVertex, 3>& v, int width, int height, CullMode cull,
                        RasterStats& stats, const std::function<void(const Fragment&)>& emit,
                        bool derivatives, RowRange rows) {
  validate_inputs(v, width, height);
  Setup t;
  t.order = {0, 1, 2};
  for (int i = 0; i < 3; ++i) t.s[i] = to_screen(v[i], width, height);
  ++stats.triangles_in;  // only now: a rejected triangle leaves the stats alone
  if (set_up(cull, stats, t)) scan(t, width, height, rows, stats, emit, derivatives);
}

UvDerivatives uv_derivatives(const Fragment& f, const std::array<Vec2, 3>& uv) {
  UvDerivatives d;
  for (int k = 0; k < 3; ++k) {
    d.dx = d.dx + f.weights_dx[k] * uv[k];
    d.dy = d.dy + f.weights_dy[k] * uv[k];
  }
  return d;
}

double overdraw(const RasterStats& s) {
  return s.covered > 0 ? static_cast<double>(s.shaded) / static_cast<double>(s.covered) : 0.0;
}

DepthBuffer::DepthBuffer(int width, int height) {
  if (width < 1 || height < 1) throw InputError("depth buffer size must be positive");
  depth_ = Grid<double>(width, height, std::numeric_limits<double>::infinity());
}

void DepthBuffer::check(int x, int y) const {
  if (x < 0 || y < 0 || x >= depth_.width || y >= depth_.height) {
    throw std::out_of_range("depth buffer access outside the buffer");
  }
}

bool DepthBuffer::test_and_set(int x, int y, double depth) {
  check(x, y);
  double& stored = depth_.at(x, y);
  if (!(depth < stored)) return false;
  stored = depth;
  return true;
}

double DepthBuffer::depth(int x, int y) const {
  check(x, y);
  return depth_.at(x, y);
}

}  // namespace bm::golden
