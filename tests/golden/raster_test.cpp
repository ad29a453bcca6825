#include "bm/golden/raster.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bm/golden/error.hpp"
#include "bm/golden/mesh.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Triangle = std::array<ClipVertex, 3>;
using PixelSet = std::set<std::pair<int, int>>;

// The clip vertex that lands on screen position (sx, sy) in pixels, y down.
ClipVertex at_pixel(double sx, double sy, int width, int height, double z = 0.0, double w = 1.0) {
  const double x_ndc = 2.0 * sx / width - 1.0, y_ndc = 1.0 - 2.0 * sy / height;
  return {x_ndc * w, y_ndc * w, z * w, w};
}

std::vector<Fragment> rasterize(const Triangle& t, int width, int height,
                                CullMode cull = CullMode::kNone, RasterStats* stats = nullptr) {
  RasterStats local;
  std::vector<Fragment> out;
  rasterize_triangle(t, width, height, cull, stats ? *stats : local,
                     [&](const Fragment& f) { out.push_back(f); });
  return out;
}

PixelSet pixels(const std::vector<Fragment>& fragments) {
  PixelSet s;
  for (const Fragment& f : fragments) s.insert({f.x, f.y});
  return s;
}

// Per-pixel coverage counts of a list of screen-space triangles.
Grid<int> coverage(const std::vector<Triangle>& triangles, int width, int height,
                   CullMode cull = CullMode::kNone) {
  Grid<int> count(width, height, 0);
  RasterStats stats;
  for (const Triangle& t : triangles) {
    rasterize_triangle(t, width, height, cull, stats, [&](const Fragment& f) {
      ASSERT_TRUE(f.x >= 0 && f.x < width && f.y >= 0 && f.y < height);
      ++count.at(f.x, f.y);
    });
  }
  return count;
}

std::vector<Triangle> project_mesh(const Mesh& m, const Camera& c, int width, int height) {
  std::vector<ClipVertex> clip;
  for (const MeshVertex& v : m.vertices) {
    clip.push_back(project(c, static_cast<double>(width) / height, v.p));
  }
  std::vector<Triangle> out;
  for (const auto& t : m.triangles) out.push_back({clip[t[0]], clip[t[1]], clip[t[2]]});
  return out;
}

// Unit ray from the eye through the centre of pixel (x, y).
Vec3 pixel_ray(const Camera& c, int x, int y, int width, int height) {
  const ViewBasis b = view_basis(c);
  const double t = std::tan(c.fov_y_degrees * kPi / 360.0);
  const double x_ndc = 2.0 * (x + 0.5) / width - 1.0, y_ndc = 1.0 - 2.0 * (y + 0.5) / height;
  const double aspect = static_cast<double>(width) / height;
  return normalize(b.forward + (x_ndc * t * aspect) * b.right + (y_ndc * t) * b.up);
}

Camera look_at(Vec3 eye, Vec3 up = {0.0, 0.0, 1.0}) {
  Camera c;
  c.eye = eye;
  c.target = {0.0, 0.0, 0.0};
  c.up = up;
  return c;
}

void expect_input_error(const Triangle& t, const std::string& needle, int width = 16,
                        int height = 16) {
  RasterStats stats;
  int emitted = 0;
  try {
    rasterize_triangle(t, width, height, CullMode::kNone, stats,
                       [&](const Fragment&) { ++emitted; });
    ADD_FAILURE() << "no InputError, expected one mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_EQ(emitted, 0);
  EXPECT_EQ(stats.triangles_in, 0);
}

// --- Hand-computed coverage -------------------------------------------------

TEST(Raster, RightTriangleCoversTheCentresBelowItsHypotenuse) {
  // Legs on pixel boundaries, hypotenuse x + y = 4 through the centres with
  // x + y = 3: those lie on a bottom-right edge and are left out.
  const int w = 8, h = 8;
  const Triangle t{at_pixel(0, 0, w, h), at_pixel(0, 4, w, h), at_pixel(4, 0, w, h)};
  PixelSet expected;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (x + y <= 2) expected.insert({x, y});
    }
  }
  EXPECT_EQ(pixels(rasterize(t, w, h)), expected);
  EXPECT_EQ(rasterize(t, w, h).size(), 6u);
}

TEST(Raster, CentresOnTopAndLeftEdgesAreIncluded) {
  // Legs through pixel centres: the top edge y = 0.5 and the left edge x = 0.5
  // keep their centres, the hypotenuse x + y = 5 does not.
  const int w = 8, h = 8;
  const Triangle t{at_pixel(0.5, 0.5, w, h), at_pixel(0.5, 4.5, w, h), at_pixel(4.5, 0.5, w, h)};
  PixelSet expected;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      if (x + y <= 3) expected.insert({x, y});
    }
  }
  EXPECT_EQ(pixels(rasterize(t, w, h)), expected);
}

TEST(Raster, CentresOnBottomAndRightEdgesAreExcluded) {
  // The mirror image: right edge x = 4.5 and bottom edge y = 4.5 lose their
  // centres, and the hypotenuse, now a left edge, keeps them.
  const int w = 8, h = 8;
  const Triangle t{at_pixel(4.5, 0.5, w, h), at_pixel(0.5, 4.5, w, h), at_pixel(4.5, 4.5, w, h)};
  PixelSet expected;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      if (x + y >= 4) expected.insert({x, y});
    }
  }
  EXPECT_EQ(pixels(rasterize(t, w, h)), expected);
}

TEST(Raster, QuadSharedDiagonalCoversEachCentreOnce) {
  // A square whose sides and both possible diagonals all run through pixel
  // centres, in both windings: every centre of the 4 x 4 block exactly once.
  const int w = 8, h = 8;
  const ClipVertex a = at_pixel(0.5, 0.5, w, h), b = at_pixel(4.5, 0.5, w, h);
  const ClipVertex c = at_pixel(4.5, 4.5, w, h), d = at_pixel(0.5, 4.5, w, h);
  const std::vector<std::vector<Triangle>> quads = {{{a, d, c}, {a, c, b}},
                                                    {{a, c, d}, {a, b, c}},
                                                    {{a, d, b}, {b, d, c}},
                                                    {{b, d, a}, {b, c, d}}};
  for (const auto& quad : quads) {
    const Grid<int> count = coverage(quad, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        EXPECT_EQ(count.at(x, y), (x < 4 && y < 4) ? 1 : 0) << x << "," << y;
      }
    }
  }
}

TEST(Raster, FanAroundAPixelCentreCoversItOnce) {
  // Eight triangles meet at the centre of pixel (4, 4); their spokes run
  // horizontally, vertically and diagonally through further centres.
  const int w = 10, h = 10;
  const std::array<std::pair<double, double>, 8> ring = {{{1.5, 1.5},
                                                          {1.5, 4.5},
                                                          {1.5, 7.5},
                                                          {4.5, 7.5},
                                                          {7.5, 7.5},
                                                          {7.5, 4.5},
                                                          {7.5, 1.5},
                                                          {4.5, 1.5}}};
  const ClipVertex centre = at_pixel(4.5, 4.5, w, h);
  std::vector<Triangle> fan;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto [x0, y0] = ring[i];
    const auto [x1, y1] = ring[(i + 1) % ring.size()];
    fan.push_back({centre, at_pixel(x0, y0, w, h), at_pixel(x1, y1, w, h)});
  }
  const Grid<int> count = coverage(fan, w, h, CullMode::kBack);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool inside = x >= 1 && x <= 6 && y >= 1 && y <= 6;
      EXPECT_EQ(count.at(x, y), inside ? 1 : 0) << x << "," << y;
    }
  }
}

TEST(Raster, JitteredGridIsWatertight) {
  // Interior vertices move on the sub-pixel lattice, often onto pixel centres
  // and edges; the border stays on the viewport so every pixel is inside.
  const int w = 43, h = 31, nx = 9, ny = 7;
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> jitter(-300, 300), coin(0, 1);
  for (int round = 0; round < 20; ++round) {
    std::vector<ClipVertex> v;
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        double sx = static_cast<double>(i) * w / nx, sy = static_cast<double>(j) * h / ny;
        if (i > 0 && i < nx && j > 0 && j < ny) {
          const double step = coin(rng) ? 1.0 / 256.0 : 0.5;
          sx = std::round(sx / step) * step + jitter(rng) / 256.0;
          sy = std::round(sy / step) * step + jitter(rng) / 256.0;
          if (coin(rng)) sx = std::floor(sx) + 0.5;
          if (coin(rng)) sy = std::floor(sy) + 0.5;
        }
        v.push_back(at_pixel(sx, sy, w, h));
      }
    }
    std::vector<Triangle> triangles;
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const ClipVertex& a = v[j * (nx + 1) + i];
        const ClipVertex& b = v[j * (nx + 1) + i + 1];
        const ClipVertex& c = v[(j + 1) * (nx + 1) + i + 1];
        const ClipVertex& d = v[(j + 1) * (nx + 1) + i];
        if (coin(rng)) {
          triangles.push_back({a, c, b});
          triangles.push_back({a, d, c});
        } else {
          triangles.push_back({a, d, b});
          triangles.push_back({b, d, c});
        }
      }
    }
    RasterStats stats;
    for (const Triangle& t : triangles)
      rasterize_triangle(t, w, h, CullMode::kBack, stats, [](const Fragment&) {});
    ASSERT_EQ(stats.culled + stats.degenerate, 0) << "the jitter folded the grid";
    const Grid<int> count = coverage(triangles, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) ASSERT_EQ(count.at(x, y), 1) << x << "," << y;
    }
  }
}

// --- Interpolation ----------------------------------------------------------

TEST(Raster, WeightsReproduceScreenLinearAttributesExactly) {
  // Vertices on the sub-pixel lattice, so snapping moves nothing; with equal w
  // the perspective correction must cancel, whatever that w is.
  const int w = 64, h = 48;
  const std::array<std::pair<double, double>, 3> s = {{{2.25, 3.5}, {20.5, 45.0}, {60.75, 10.125}}};
  const std::array<double, 3> z = {-0.5, 0.25, 0.75};
  auto attribute = [](double sx, double sy) { return 0.7 * sx - 1.3 * sy + 2.0; };
  for (double clip_w : {1.0, 2.5}) {
    Triangle t;
    for (int i = 0; i < 3; ++i) t[i] = at_pixel(s[i].first, s[i].second, w, h, z[i], clip_w);
    const std::vector<Fragment> fragments = rasterize(t, w, h);
    ASSERT_GT(fragments.size(), 500u);
    for (const Fragment& f : fragments) {
      const auto& b = f.weights;
      EXPECT_NEAR(b[0] + b[1] + b[2], 1.0, tol::kIdentity);
      double a = 0.0, sx = 0.0, sy = 0.0, depth = 0.0;
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(b[i], -tol::kIdentity);
        a += b[i] * attribute(s[i].first, s[i].second);
        sx += b[i] * s[i].first;
        sy += b[i] * s[i].second;
        depth += b[i] * z[i];
      }
      EXPECT_NEAR(sx, f.x + 0.5, 1e-12);
      EXPECT_NEAR(sy, f.y + 0.5, 1e-12);
      EXPECT_NEAR(a, attribute(f.x + 0.5, f.y + 0.5), 1e-12);
      EXPECT_NEAR(f.depth, depth, 1e-12);
    }
  }
}

TEST(Raster, PerspectiveWeightsReproduceWorldPositions) {
  Camera cam = look_at({0.3, -0.2, 4.0}, {0.0, 1.0, 0.0});
  cam.target = {0.1, 0.2, 0.0};
  cam.fov_y_degrees = 50.0;
  const int w = 80, h = 60;
  const double aspect = static_cast<double>(w) / h;
  const ViewBasis basis = view_basis(cam);
  const double tan_half = std::tan(cam.fov_y_degrees * kPi / 360.0);
  // Unproject lattice-aligned screen points at very different depths, so the
  // projected vertices need no snapping and the correction is large.
  const std::array<std::array<double, 3>, 3> screen_depth = {
      {{10.0, 8.0, 1.5}, {30.0, 55.0, 3.2}, {70.0, 15.0, 9.0}}};
  std::array<Vec3, 3> p;
  Triangle t;
  for (int i = 0; i < 3; ++i) {
    const auto [sx, sy, depth] = screen_depth[i];
    const double x_ndc = 2.0 * sx / w - 1.0, y_ndc = 1.0 - 2.0 * sy / h;
    p[i] = cam.eye + depth * (basis.forward + (x_ndc * tan_half * aspect) * basis.right +
                              (y_ndc * tan_half) * basis.up);
    t[i] = project(cam, aspect, p[i]);
  }
  const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  const std::vector<Fragment> fragments = rasterize(t, w, h);
  ASSERT_GT(fragments.size(), 500u);
  double largest_correction = 0.0;
  for (const Fragment& f : fragments) {
    const Vec3 ray = pixel_ray(cam, f.x, f.y, w, h);
    const Vec3 hit = cam.eye + (dot(p[0] - cam.eye, n) / dot(ray, n)) * ray;
    const Vec3 interpolated = f.weights[0] * p[0] + f.weights[1] * p[1] + f.weights[2] * p[2];
    EXPECT_NEAR(interpolated.x, hit.x, 1e-9);
    EXPECT_NEAR(interpolated.y, hit.y, 1e-9);
    EXPECT_NEAR(interpolated.z, hit.z, 1e-9);
    const ClipVertex c = project(cam, aspect, hit);
    EXPECT_NEAR(f.depth, c.z / c.w, 1e-9);
    EXPECT_NEAR(f.weights[0] + f.weights[1] + f.weights[2], 1.0, tol::kIdentity);
    // Undoing the correction gives the screen-linear weights, which must differ.
    const double sum = f.weights[0] * t[0].w + f.weights[1] * t[1].w + f.weights[2] * t[2].w;
    const double screen_linear = f.weights[0] * t[0].w / sum;
    largest_correction = std::max(largest_correction, std::abs(screen_linear - f.weights[0]));
  }
  EXPECT_GT(largest_correction, 0.05);
}

TEST(Raster, WeightsFollowTheCallersVertexOrder) {
  const int w = 16, h = 16;
  const ClipVertex a = at_pixel(1, 1, w, h), b = at_pixel(1, 15, w, h), c = at_pixel(15, 1, w, h);
  for (const Triangle& t : {Triangle{a, b, c}, Triangle{a, c, b}}) {
    for (const Fragment& f : rasterize(t, w, h)) {
      // Weight of the vertex at (1, 1) falls with x + y, whichever winding.
      EXPECT_NEAR(f.weights[0], 1.0 - (f.x + 0.5 - 1.0 + f.y + 0.5 - 1.0) / 14.0, 1e-12);
    }
  }
}

// --- Closed and shared-edge meshes ------------------------------------------

TEST(Raster, TessellatedPlaneCoversEveryPixelOnce) {
  const int w = 97, h = 61;
  const double aspect = static_cast<double>(w) / h;
  Camera cam = look_at({0.0, 0.0, 5.0}, {0.0, 1.0, 0.0});
  cam.orthographic = true;
  cam.half_height = 1.0;
  const Mesh m = tessellate(plane_surface(2.0 * aspect, 2.0), 7, 5);
  const std::vector<Triangle> triangles = project_mesh(m, cam, w, h);
  const Grid<int> all = coverage(triangles, w, h);
  const Grid<int> front = coverage(triangles, w, h, CullMode::kBack);
  const Grid<int> back = coverage(triangles, w, h, CullMode::kFront);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      ASSERT_EQ(all.at(x, y), 1) << x << "," << y;
      ASSERT_EQ(front.at(x, y), 1) << x << "," << y;
      ASSERT_EQ(back.at(x, y), 0) << x << "," << y;
    }
  }
}

// The convex polyhedron contains the ball of its smallest face distance.
double inscribed_radius(const Mesh& m) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Vec3 p0 = m.vertices[t[0]].p;
    const Vec3 n = normalize(cross(m.vertices[t[1]].p - p0, m.vertices[t[2]].p - p0));
    r = std::min(r, dot(n, p0));
  }
  return r;
}

TEST(Raster, TessellatedSphereIsWatertight) {
  const int w = 101, h = 77;
  const double radius = 1.0, margin = 0.01;
  const Mesh m = tessellate(sphere_surface(radius), 24, 12);
  const double inner = inscribed_radius(m);
  ASSERT_GT(inner, 0.95);
  // Generic, straight onto the north pole (all 24 pole triangles meet at the
  // centre pixel's centre), and onto the u = 0 seam.
  for (const Camera& cam : {look_at({3.1, -2.2, 1.7}), look_at({0.0, 0.0, 4.0}, {0.0, 1.0, 0.0}),
                            look_at({4.0, 0.0, 0.3})}) {
    const std::vector<Triangle> triangles = project_mesh(m, cam, w, h);
    const Grid<int> front = coverage(triangles, w, h, CullMode::kBack);
    const Grid<int> back = coverage(triangles, w, h, CullMode::kFront);
    const Grid<int> all = coverage(triangles, w, h);
    int covered = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        ASSERT_LE(front.at(x, y), 1) << x << "," << y;
        ASSERT_EQ(front.at(x, y), back.at(x, y)) << x << "," << y;
        ASSERT_EQ(all.at(x, y), front.at(x, y) + back.at(x, y));
        const double miss = length(cross(cam.eye, pixel_ray(cam, x, y, w, h)));
        if (miss < inner - margin) {
          ASSERT_EQ(front.at(x, y), 1) << "hole at " << x << "," << y;
        }
        if (miss > radius + margin) {
          ASSERT_EQ(front.at(x, y), 0) << x << "," << y;
        }
        covered += front.at(x, y);
      }
    }
    EXPECT_GT(covered, 1000);
  }
}

// Closest approach of a ray to the torus core circle, sampled finely enough
// (the distance is 1-Lipschitz along the ray) to be within half a step.
double core_distance(const Surface& torus, Vec3 eye, Vec3 ray, double step) {
  const double reach = length(eye) + torus.a + torus.b;
  double best = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t < reach; t += step) {
    const Vec3 p = eye + t * ray;
    const double ring = std::sqrt(p.x * p.x + p.y * p.y) - torus.a;
    best = std::min(best, std::sqrt(ring * ring + p.z * p.z));
  }
  return best;
}

TEST(Raster, TessellatedTorusIsWatertight) {
  const int w = 101, h = 77;
  const Surface torus = torus_surface(2.0, 0.7);
  const Mesh m = tessellate(torus, 32, 16);
  // The mesh stays within about 0.015 of the surface; rays clearly inside or
  // outside the tube must hit or miss it.
  const double step = 0.005, margin = 0.06;
  for (const Camera& cam : {look_at({5.0, -1.5, 2.5}), look_at({0.5, -0.3, 6.0}, {0.0, 1.0, 0.0}),
                            look_at({7.0, 0.0, 0.0})}) {
    const std::vector<Triangle> triangles = project_mesh(m, cam, w, h);
    const Grid<int> front = coverage(triangles, w, h, CullMode::kBack);
    const Grid<int> back = coverage(triangles, w, h, CullMode::kFront);
    const Grid<int> all = coverage(triangles, w, h);
    int covered = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        ASSERT_EQ(front.at(x, y), back.at(x, y)) << x << "," << y;
        ASSERT_EQ(all.at(x, y), front.at(x, y) + back.at(x, y));
        ASSERT_EQ(all.at(x, y) % 2, 0) << x << "," << y;
        const double d = core_distance(torus, cam.eye, pixel_ray(cam, x, y, w, h), step);
        if (d < torus.b - margin) {
          ASSERT_GE(front.at(x, y), 1) << "hole at " << x << "," << y;
        }
        if (d > torus.b + margin) {
          ASSERT_EQ(all.at(x, y), 0) << x << "," << y;
        }
        covered += front.at(x, y) > 0;
      }
    }
    EXPECT_GT(covered, 500);
  }
}

// --- Culling, depth range, viewport -----------------------------------------

TEST(Raster, CullsByScreenWinding) {
  const int w = 16, h = 16;
  // Counter-clockwise as seen in the image (y up): front facing.
  const Triangle ccw{at_pixel(2, 14, w, h), at_pixel(14, 14, w, h), at_pixel(8, 2, w, h)};
  const Triangle cw{ccw[0], ccw[2], ccw[1]};
  RasterStats stats;
  EXPECT_FALSE(rasterize(ccw, w, h, CullMode::kBack, &stats).empty());
  EXPECT_TRUE(rasterize(ccw, w, h, CullMode::kFront, &stats).empty());
  EXPECT_TRUE(rasterize(cw, w, h, CullMode::kBack, &stats).empty());
  EXPECT_FALSE(rasterize(cw, w, h, CullMode::kFront, &stats).empty());
  EXPECT_EQ(pixels(rasterize(cw, w, h)), pixels(rasterize(ccw, w, h)));
  EXPECT_EQ(stats.triangles_in, 4);
  EXPECT_EQ(stats.culled, 2);
  EXPECT_EQ(stats.degenerate, 0);
}

TEST(Raster, ClipsToTheViewportAndTheDepthRange) {
  const int w = 8, h = 6;
  // Covers the whole viewport and beyond.
  Triangle big{at_pixel(-20, -20, w, h, 0.5), at_pixel(-20, 40, w, h, 0.5),
               at_pixel(40, -20, w, h, 0.5)};
  RasterStats stats;
  EXPECT_EQ(rasterize(big, w, h, CullMode::kNone, &stats).size(), static_cast<std::size_t>(w * h));
  EXPECT_EQ(stats.fragments, w * h);
  for (ClipVertex& v : big) v.z = 1.5;
  EXPECT_TRUE(rasterize(big, w, h).empty());
  // Depth from -3 on the left to +3 on the right: only the middle third stays.
  const Triangle ramp{at_pixel(0, 0, w, h, -3.0), at_pixel(0, 40, w, h, -3.0),
                      at_pixel(8, -40, w, h, 3.0)};
  for (const Fragment& f : rasterize(ramp, w, h)) {
    EXPECT_GE(f.depth, -1.0);
    EXPECT_LE(f.depth, 1.0);
  }
  EXPECT_FALSE(rasterize(ramp, w, h).empty());
  // Entirely off screen.
  const Triangle away{at_pixel(20, 1, w, h), at_pixel(20, 5, w, h), at_pixel(25, 1, w, h)};
  EXPECT_TRUE(rasterize(away, w, h).empty());
}

// --- Depth buffer -----------------------------------------------------------

TEST(DepthBuffer, KeepsTheNearestOfTwoOverlappingTriangles) {
  const int w = 16, h = 16;
  const Triangle near{at_pixel(0, 0, w, h, -0.3), at_pixel(0, 12, w, h, -0.3),
                      at_pixel(12, 0, w, h, -0.3)};
  const Triangle far{at_pixel(2, 2, w, h, 0.2), at_pixel(2, 16, w, h, 0.2),
                     at_pixel(16, 2, w, h, 0.2)};
  const PixelSet near_pixels = pixels(rasterize(near, w, h));
  const PixelSet far_pixels = pixels(rasterize(far, w, h));
  for (const bool near_first : {true, false}) {
    DepthBuffer depth(w, h);
    Grid<int> id(w, h, -1);
    const std::array<std::pair<const Triangle*, int>, 2> order =
        near_first ? std::array<std::pair<const Triangle*, int>, 2>{{{&near, 0}, {&far, 1}}}
                   : std::array<std::pair<const Triangle*, int>, 2>{{{&far, 1}, {&near, 0}}};
    for (const auto& [t, tag] : order) {
      for (const Fragment& f : rasterize(*t, w, h)) {
        if (depth.test_and_set(f.x, f.y, f.depth)) id.at(f.x, f.y) = tag;
      }
    }
    int overlap = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const bool in_near = near_pixels.count({x, y}) > 0;
        const bool in_far = far_pixels.count({x, y}) > 0;
        overlap += in_near && in_far;
        EXPECT_EQ(id.at(x, y), in_near ? 0 : (in_far ? 1 : -1)) << x << "," << y;
        if (in_near) {
          EXPECT_NEAR(depth.depth(x, y), -0.3, tol::kIdentity);
        }
      }
    }
    EXPECT_GT(overlap, 20);
  }
}

TEST(DepthBuffer, LessThanTestAndBounds) {
  DepthBuffer d(3, 2);
  EXPECT_EQ(d.width(), 3);
  EXPECT_EQ(d.height(), 2);
  EXPECT_EQ(d.depth(2, 1), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(d.test_and_set(2, 1, 1.0));  // the far plane still passes
  EXPECT_FALSE(d.test_and_set(2, 1, 1.0));
  EXPECT_FALSE(d.test_and_set(2, 1, std::nan("")));
  EXPECT_TRUE(d.test_and_set(2, 1, -0.5));
  EXPECT_EQ(d.depth(2, 1), -0.5);
  EXPECT_EQ(d.depth(0, 0), std::numeric_limits<double>::infinity());
  EXPECT_THROW(d.test_and_set(3, 0, 0.0), std::out_of_range);
  EXPECT_THROW(d.depth(0, -1), std::out_of_range);
  EXPECT_THROW(DepthBuffer(0, 4), InputError);
}

// --- Degenerate and invalid input -------------------------------------------

TEST(Raster, ZeroAreaTrianglesAreCountedAndEmitNothing) {
  const int w = 16, h = 16;
  const std::vector<Triangle> degenerate = {
      {at_pixel(1, 1, w, h), at_pixel(5, 5, w, h), at_pixel(9.5, 9.5, w, h)},  // collinear
      {at_pixel(3, 3, w, h), at_pixel(3, 3, w, h), at_pixel(9, 3, w, h)},      // repeated vertex
      // Distinct before snapping, one sub-pixel point after.
      {at_pixel(4.5, 4.5, w, h), at_pixel(4.5001, 4.5, w, h), at_pixel(4.5, 4.5001, w, h)},
  };
  RasterStats stats;
  for (const Triangle& t : degenerate) {
    EXPECT_TRUE(rasterize(t, w, h, CullMode::kBack, &stats).empty());
  }
  EXPECT_EQ(stats.triangles_in, 3);
  EXPECT_EQ(stats.degenerate, 3);
  EXPECT_EQ(stats.culled, 0);
  EXPECT_EQ(stats.fragments, 0);
}

TEST(Raster, RejectsInvalidTriangles) {
  const Triangle ok{at_pixel(1, 1, 16, 16), at_pixel(1, 9, 16, 16), at_pixel(9, 1, 16, 16)};
  for (int i = 0; i < 3; ++i) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
      Triangle t = ok;
      t[i].y = bad;
      expect_input_error(t, "finite");
      t = ok;
      t[i].w = bad;
      expect_input_error(t, "finite");
    }
    for (double w : {0.0, -1.0}) {
      Triangle t = ok;
      t[i].w = w;
      expect_input_error(t, "triangle crosses the eye plane");
    }
  }
  Triangle huge = ok;
  huge[1].x = 1e12;
  expect_input_error(huge, "guard band");
  expect_input_error(ok, "viewport", 0, 16);
  expect_input_error(ok, "viewport", 16, -3);
}

}  // namespace
}  // namespace bm::golden
