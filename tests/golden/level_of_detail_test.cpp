// The quad derivatives the rasterizer hands in with every fragment, and the
// level of detail the fragment stream's UV derivatives give on planes whose
// texel footprint is known analytically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/mip.hpp"
#include "bm/golden/raster.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Triangle = std::array<ClipVertex, 3>;

// The clip vertex that lands on screen position (sx, sy) in pixels, y down.
ClipVertex at_pixel(double sx, double sy, int width, int height, double w = 1.0) {
  const double x_ndc = 2.0 * sx / width - 1.0, y_ndc = 1.0 - 2.0 * sy / height;
  return {x_ndc * w, y_ndc * w, 0.0, w};
}

std::vector<Fragment> rasterize(const Triangle& t, int width, int height) {
  RasterStats stats;
  std::vector<Fragment> out;
  rasterize_triangle(t, width, height, CullMode::kNone, stats,
                     [&](const Fragment& f) { out.push_back(f); });
  return out;
}

// Unit ray from the eye through screen point (sx, sy) (pixels, y down).
Vec3 screen_ray(const Camera& c, double sx, double sy, int width, int height) {
  const ViewBasis b = view_basis(c);
  const double t = std::tan(c.fov_y_degrees * kPi / 360.0);
  const double x_ndc = 2.0 * sx / width - 1.0, y_ndc = 1.0 - 2.0 * sy / height;
  const double aspect = static_cast<double>(width) / height;
  return normalize(b.forward + (x_ndc * t * aspect) * b.right + (y_ndc * t) * b.up);
}

// Where the ray from the eye through (sx, sy) meets the plane through p with
// normal n.
Vec3 hit(const Camera& c, double sx, double sy, int width, int height, Vec3 p, Vec3 n) {
  const Vec3 ray = screen_ray(c, sx, sy, width, height);
  return c.eye + (dot(p - c.eye, n) / dot(ray, n)) * ray;
}

// Signed barycentrics of a point in the plane of triangle p.
std::array<double, 3> barycentrics(const std::array<Vec3, 3>& p, Vec3 q) {
  const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  const double nn = dot(n, n);
  const double w0 = dot(cross(p[1] - q, p[2] - q), n) / nn;
  const double w1 = dot(cross(p[2] - q, p[0] - q), n) / nn;
  return {w0, w1, 1.0 - w0 - w1};
}

// --- Quad derivatives from the rasterizer -------------------------------------

TEST(QuadDerivatives, ScreenLinearAttributesGetTheirGradient) {
  // Equal w: an attribute linear in screen space has coarse differences equal
  // to its gradient, at every fragment, whether or not the quad's top-left,
  // top-right and bottom-left pixels are covered.
  const int w = 64, h = 48;
  const std::array<std::pair<double, double>, 3> s = {{{2.25, 3.5}, {20.5, 45.0}, {60.75, 10.125}}};
  auto attribute = [](double sx, double sy) { return 0.7 * sx - 1.3 * sy + 2.0; };
  for (double clip_w : {1.0, 2.5}) {
    Triangle t;
    for (int i = 0; i < 3; ++i) t[i] = at_pixel(s[i].first, s[i].second, w, h, clip_w);
    const std::vector<Fragment> fragments = rasterize(t, w, h);
    ASSERT_GT(fragments.size(), 500u);
    for (const Fragment& f : fragments) {
      double ax = 0.0, ay = 0.0, sxx = 0.0, syy = 0.0, sum_x = 0.0, sum_y = 0.0;
      for (int i = 0; i < 3; ++i) {
        ax += f.weights_dx[i] * attribute(s[i].first, s[i].second);
        ay += f.weights_dy[i] * attribute(s[i].first, s[i].second);
        sxx += f.weights_dx[i] * s[i].first;
        syy += f.weights_dy[i] * s[i].second;
        sum_x += f.weights_dx[i];
        sum_y += f.weights_dy[i];
      }
      EXPECT_NEAR(ax, 0.7, 1e-12);
      EXPECT_NEAR(ay, -1.3, 1e-12);
      EXPECT_NEAR(sxx, 1.0, 1e-12);
      EXPECT_NEAR(syy, 1.0, 1e-12);
      EXPECT_NEAR(sum_x, 0.0, tol::kIdentity);
      EXPECT_NEAR(sum_y, 0.0, tol::kIdentity);
    }
  }
}

TEST(QuadDerivatives, PerspectiveDifferencesAtTheQuadsPixelCentres) {
  // A triangle at very different depths, its vertices unprojected from the
  // sub-pixel lattice so that snapping moves nothing. The expected weights
  // at the quad's top-left, top-right and bottom-left centres come from
  // intersecting their eye rays with the triangle's plane.
  Camera cam;
  cam.eye = {0.3, -0.2, 4.0};
  cam.target = {0.1, 0.2, 0.0};
  cam.up = {0.0, 1.0, 0.0};
  cam.fov_y_degrees = 50.0;
  const int w = 80, h = 60;
  const double aspect = static_cast<double>(w) / h;
  const std::array<std::array<double, 3>, 3> screen_depth = {
      {{10.0, 8.0, 1.5}, {30.0, 55.0, 3.2}, {70.0, 15.0, 9.0}}};
  std::array<Vec3, 3> p;
  Triangle t;
  for (int i = 0; i < 3; ++i) {
    const auto [sx, sy, depth] = screen_depth[i];
    p[i] = cam.eye + (depth / dot(screen_ray(cam, sx, sy, w, h), view_basis(cam).forward)) *
                         screen_ray(cam, sx, sy, w, h);
    t[i] = project(cam, aspect, p[i]);
  }
  const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  auto weights_at = [&](int x, int y) {
    return barycentrics(p, hit(cam, x + 0.5, y + 0.5, w, h, p[0], n));
  };
  const std::vector<Fragment> fragments = rasterize(t, w, h);
  ASSERT_GT(fragments.size(), 500u);
  std::map<std::pair<int, int>, const Fragment*> first_of_quad;
  int quads_with_helpers = 0;
  for (const Fragment& f : fragments) {
    const int x0 = f.x & ~1, y0 = f.y & ~1;
    const auto tl = weights_at(x0, y0), tr = weights_at(x0 + 1, y0), bl = weights_at(x0, y0 + 1);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(f.weights_dx[i], tr[i] - tl[i], 1e-9) << f.x << "," << f.y;
      EXPECT_NEAR(f.weights_dy[i], bl[i] - tl[i], 1e-9) << f.x << "," << f.y;
    }
    const auto [it, inserted] = first_of_quad.insert({{x0, y0}, &f});
    if (!inserted) {
      // Every fragment of a quad carries the same values, bit for bit.
      EXPECT_EQ(f.weights_dx, it->second->weights_dx);
      EXPECT_EQ(f.weights_dy, it->second->weights_dy);
    }
    if (std::min({tl[0], tl[1], tl[2], tr[0], tr[1], tr[2], bl[0], bl[1], bl[2]}) < 0.0) {
      ++quads_with_helpers;
    }
  }
  EXPECT_GT(quads_with_helpers, 10);  // the edges' quads use pixels outside
}

TEST(QuadDerivatives, BeyondTheVanishingLineTheFragmentsOwnDerivativesStandIn) {
  // w = 4, 1, 4 at screen (1, 0), (2, 0), (1, 2): interpolated 1 / w is
  // 0.625 at the centre of pixel (1, 0), the only one covered, and -0.125 at
  // its quad's top-left centre (0.5, 0.5), beyond the vanishing line. The
  // fragment gets the exact derivatives at its own centre.
  const int w = 4, h = 4;
  const std::array<std::array<double, 3>, 3> v = {
      {{1.0, 0.0, 4.0}, {2.0, 0.0, 1.0}, {1.0, 2.0, 4.0}}};
  Triangle t;
  for (int i = 0; i < 3; ++i) t[i] = at_pixel(v[i][0], v[i][1], w, h, v[i][2]);
  // Screen-space barycentrics over q = b / w anywhere on the screen.
  auto q_at = [&](double sx, double sy) {
    const double b1 = sx - 1.0, b2 = sy / 2.0, b0 = 1.0 - b1 - b2;
    return std::array<double, 3>{b0 / v[0][2], b1 / v[1][2], b2 / v[2][2]};
  };
  auto weights = [&](double sx, double sy) {
    const auto q = q_at(sx, sy);
    const double sum = q[0] + q[1] + q[2];
    return std::array<double, 3>{q[0] / sum, q[1] / sum, q[2] / sum};
  };
  const auto q_corner = q_at(0.5, 0.5);
  ASSERT_NEAR(q_corner[0] + q_corner[1] + q_corner[2], -0.125, tol::kIdentity);
  const std::vector<Fragment> fragments = rasterize(t, w, h);
  ASSERT_EQ(fragments.size(), 1u);
  const Fragment& f = fragments[0];
  EXPECT_EQ(f.x, 1);
  EXPECT_EQ(f.y, 0);
  const double step = 1e-5;
  for (int i = 0; i < 3; ++i) {
    const double dx = (weights(1.5 + step, 0.5)[i] - weights(1.5 - step, 0.5)[i]) / (2 * step);
    const double dy = (weights(1.5, 0.5 + step)[i] - weights(1.5, 0.5 - step)[i]) / (2 * step);
    EXPECT_TRUE(std::isfinite(f.weights_dx[i]));
    EXPECT_NEAR(f.weights_dx[i], dx, 1e-8);
    EXPECT_NEAR(f.weights_dy[i], dy, 1e-8);
  }
  // Not a trivial answer: by hand, d w_1 / dx = (1 - 0.8 * 0.75) / 0.625
  // and d w_2 / dy = 0.125 / 0.625.
  EXPECT_NEAR(f.weights_dx[1], 0.64, tol::kIdentity);
  EXPECT_NEAR(f.weights_dy[2], 0.2, tol::kIdentity);
}

TEST(QuadDerivatives, UvDerivativesAreTheWeightedVertexUvs) {
  Fragment f;
  f.weights_dx = {0.25, -0.5, 0.25};
  f.weights_dy = {0.0, 0.125, -0.125};
  const UvDerivatives d = uv_derivatives(f, {Vec2{0.0, 1.0}, Vec2{2.0, 0.0}, Vec2{1.0, 3.0}});
  EXPECT_DOUBLE_EQ(d.dx.x, -0.75);
  EXPECT_DOUBLE_EQ(d.dx.y, 1.0);
  EXPECT_DOUBLE_EQ(d.dy.x, 0.125);
  EXPECT_DOUBLE_EQ(d.dy.y, -0.375);
  // A fragment not made by the rasterizer has none: lambda = -infinity.
  EXPECT_EQ(uv_derivatives(Fragment{}, {Vec2{}, Vec2{1, 0}, Vec2{0, 1}}).dx.x, 0.0);
}

// --- Level of detail on planes --------------------------------------------------

// A quad of two triangles with the given corners (counter-clockwise seen from
// the side `normal` points to) and UVs, seen by `camera`.
Scene plane_scene(const std::array<Vec3, 4>& corners, const std::array<Vec2, 4>& uv,
                  const Camera& camera) {
  Scene s;
  s.kind = SceneKind::kFile;
  s.camera = camera;
  s.default_light = {0.0, 0.0, 1.0};
  const Vec3 normal = normalize(cross(corners[1] - corners[0], corners[2] - corners[0]));
  for (int k = 0; k < 4; ++k) s.mesh.vertices.push_back({corners[k], normal, uv[k]});
  s.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

struct StreamedLod {
  int x;
  int y;
  UvDerivatives d;
  double lambda;
};

std::vector<StreamedLod> stream_lods(const Scene& scene, int width, int height, int texture_w,
                                     int texture_h) {
  const std::vector<VertexInput> inputs =
      vertex_inputs(scene, directional_light({0.0, 0.0, 1.0}), width, height);
  RasterStats stats;
  std::vector<StreamedLod> out;
  for_each_shaded_fragment(scene, inputs, width, height, DepthTest::kEarly, stats,
                           [&](int t, const Fragment& f, bool) {
                             const UvDerivatives d = quad_uv_derivatives(scene, t, f);
                             out.push_back({f.x, f.y, d, level_of_detail(d, texture_w, texture_h)});
                           });
  return out;
}

// Orthographic, looking down -z at the square [0, side]^2 from above, one
// world unit per pixel.
Camera top_down(int side) {
  Camera c;
  c.eye = {side / 2.0, side / 2.0, 50.0};
  c.target = {side / 2.0, side / 2.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.orthographic = true;
  c.half_height = side / 2.0;
  c.far_plane = 200.0;
  return c;
}

TEST(LevelOfDetail, FacingPlaneWithFourTexelsPerPixelAcross) {
  // u spans the 16 pixels with a 64-texel width, v the 16 rows with 16: one
  // pixel step covers 4 texels in u and 1 in v, so lambda = log2 4 = 2.
  const int side = 16;
  const Scene scene = plane_scene({Vec3{0, 0, 0}, Vec3{16, 0, 0}, Vec3{16, 16, 0}, Vec3{0, 16, 0}},
                                  {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}, top_down(side));
  const std::vector<StreamedLod> lods = stream_lods(scene, side, side, 4 * side, side);
  ASSERT_EQ(lods.size(), static_cast<std::size_t>(side * side));
  for (const StreamedLod& l : lods) {
    EXPECT_NEAR(l.d.dx.x, 1.0 / side, tol::kIdentity);
    EXPECT_NEAR(l.d.dx.y, 0.0, tol::kIdentity);
    EXPECT_NEAR(l.d.dy.x, 0.0, tol::kIdentity);
    EXPECT_NEAR(l.d.dy.y, -1.0 / side, tol::kIdentity);  // v grows up the image
    EXPECT_NEAR(l.lambda, 2.0, 1e-12) << l.x << "," << l.y;
  }
}

TEST(LevelOfDetail, PlaneTiltedBy60DegreesStretchesVByTwo) {
  // The plane turned by 60 degrees about the x axis: its length 2 * side
  // along the tilt projects onto the side rows of the image, so one pixel
  // down covers 1 / cos 60 = 2 world units of it and one pixel across 1. At
  // `base` texels per world unit in both directions, rho = 2 base.
  const int side = 16;
  const double tilt = kPi / 3.0, length = side / std::cos(tilt);
  const Vec3 along{0.0, std::cos(tilt), -std::sin(tilt)};
  const Scene scene =
      plane_scene({Vec3{0, 0, 0}, Vec3{16, 0, 0}, Vec3{16, 0, 0} + length * along, length * along},
                  {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}, top_down(side));
  for (double base : {1.0, 1.5, 2.0}) {
    const int tw = static_cast<int>(base * side);
    const int th = static_cast<int>(std::lround(base * length));
    const std::vector<StreamedLod> lods = stream_lods(scene, side, side, tw, th);
    ASSERT_EQ(lods.size(), static_cast<std::size_t>(side * side));
    for (const StreamedLod& l : lods) {
      EXPECT_NEAR(l.d.dx.x * tw, base, 1e-9);
      EXPECT_NEAR(-l.d.dy.y * th, 2.0 * base, 1e-9);
      EXPECT_NEAR(l.lambda, std::log2(2.0 * base), 1e-9) << l.x << "," << l.y;
    }
  }
}

TEST(LevelOfDetail, PerspectiveGroundPlaneMatchesRayCastQuads) {
  // A ground plane seen at a grazing angle, its corners unprojected from the
  // sub-pixel lattice onto z = 0 so that snapping moves nothing; u, v are
  // affine in (x, y). The expected lambda of each fragment comes from the
  // UVs where the eye rays through its quad's top-left, top-right and
  // bottom-left pixel centres hit the plane.
  Camera cam;
  cam.eye = {0.0, -6.0, 3.0};
  cam.target = {0.0, 0.0, 0.0};
  cam.up = {0.0, 0.0, 1.0};
  cam.fov_y_degrees = 50.0;
  const int w = 64, h = 48, tw = 64, th = 64;
  const Vec3 origin{0.0, 0.0, 0.0}, up{0.0, 0.0, 1.0};
  auto ground = [&](double sx, double sy) { return hit(cam, sx, sy, w, h, origin, up); };
  auto uv_of = [](Vec3 p) { return Vec2{(p.x + 8.0) / 16.0, (p.y + 2.0) / 24.0}; };
  const std::array<Vec3, 4> corners = {ground(4.0, 46.0), ground(60.0, 46.0), ground(60.0, 3.0),
                                       ground(4.0, 3.0)};
  const std::array<Vec2, 4> uv = {uv_of(corners[0]), uv_of(corners[1]), uv_of(corners[2]),
                                  uv_of(corners[3])};
  const Scene scene = plane_scene(corners, uv, cam);
  const std::vector<StreamedLod> lods = stream_lods(scene, w, h, tw, th);
  ASSERT_GT(lods.size(), 2000u);
  double lowest = 1e9, highest = -1e9;
  for (const StreamedLod& l : lods) {
    const int x0 = l.x & ~1, y0 = l.y & ~1;
    const Vec2 tl = uv_of(ground(x0 + 0.5, y0 + 0.5));
    const Vec2 tr = uv_of(ground(x0 + 1.5, y0 + 0.5));
    const Vec2 bl = uv_of(ground(x0 + 0.5, y0 + 1.5));
    const double expected = level_of_detail({tr - tl, bl - tl}, tw, th);
    EXPECT_NEAR(l.lambda, expected, 1e-9) << l.x << "," << l.y;
    lowest = std::min(lowest, l.lambda);
    highest = std::max(highest, l.lambda);
  }
  // Foreground magnified, the rows near the horizon minified several levels.
  EXPECT_LT(lowest, 0.0);
  EXPECT_GT(highest, 3.0);
}

TEST(LevelOfDetail, FacingPlaneInPerspectiveHasOneFootprint) {
  // A plane perpendicular to the view axis at distance d: every pixel spans
  // 2 d tan(fov / 2) / rows world units, whatever its position.
  Camera cam;
  cam.eye = {0.0, 0.0, 10.0};
  cam.target = {0.0, 0.0, 0.0};
  cam.up = {0.0, 1.0, 0.0};
  cam.fov_y_degrees = 40.0;
  const int w = 32, h = 32, tw = 512, th = 512;
  const double d = 10.0, size = 2.0;  // the plane spans [-2, 2]^2, UVs over 4 world units
  const Scene scene = plane_scene(
      {Vec3{-size, -size, 0}, Vec3{size, -size, 0}, Vec3{size, size, 0}, Vec3{-size, size, 0}},
      {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}, cam);
  const double world_per_pixel = 2.0 * d * std::tan(cam.fov_y_degrees * kPi / 360.0) / h;
  const double expected = std::log2(world_per_pixel * tw / (2.0 * size));
  const std::vector<StreamedLod> lods = stream_lods(scene, w, h, tw, th);
  ASSERT_GT(lods.size(), 100u);
  // Snapping moves the corners by up to 1/512 pixel of a plane about 18
  // pixels across: a relative footprint error of about 1e-4.
  for (const StreamedLod& l : lods) EXPECT_NEAR(l.lambda, expected, 5e-4) << l.x << "," << l.y;
}

}  // namespace
}  // namespace bm::golden
