// Tangent generation on its own: a mirror seam splits the shared vertices, and
// the fallback frame is orthonormal.
#include "bm/scene/tangents.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bm::scene {
namespace {

using golden::Vec3;

void expect_vec(Vec3 actual, Vec3 expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

Vertex at(Vec3 p, double u, double v) {
  Vertex out;
  out.p = p;
  out.n = {0, 0, 1};
  out.uv = {u, v};
  return out;
}

TEST(Tangents, MirrorSeamSplitsTheSharedVertices) {
  // A (0,0) uv (0,1), B (0,1) uv (0,0), C (1,0) uv (1,1), D (-1,0) uv (1,1).
  // Triangle (A, C, B): u grows along +x, v decreases along +y (up the
  // image): t = +x, b = +y = z x x, w = +1.
  // Triangle (A, B, D): u grows along -x (mirrored), up is still +y:
  // t = -x, and z x -x = -y, so w = -1.
  // A and B are used by both: each is split, the copy taking the w = -1 side.
  std::vector<Vertex> v = {at({0, 0, 0}, 0, 1), at({0, 1, 0}, 0, 0), at({1, 0, 0}, 1, 1),
                           at({-1, 0, 0}, 1, 1)};
  std::vector<Triangle> t = {{0, 2, 1}, {0, 1, 3}};
  EXPECT_EQ(generate_tangents(v, t), 2);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(t[0], (Triangle{0, 2, 1}));
  EXPECT_EQ(t[1], (Triangle{4, 5, 3}));  // A's copy is 4, B's 5
  for (const int i : t[0]) {
    expect_vec(v[static_cast<std::size_t>(i)].t, {1, 0, 0});
    EXPECT_EQ(v[static_cast<std::size_t>(i)].w, 1.0);
  }
  for (const int i : t[1]) {
    expect_vec(v[static_cast<std::size_t>(i)].t, {-1, 0, 0});
    EXPECT_EQ(v[static_cast<std::size_t>(i)].w, -1.0);
  }
  expect_vec(v[4].p, v[0].p);
  expect_vec(v[5].p, v[1].p);
}

TEST(Tangents, SmoothTangentsAreAveragedAndOrthogonalToTheNormal) {
  // Two triangles sharing the edge from O (0,0,0) to Y (0,1,0), with u along x
  // in both but the shared vertices' normals tilted to (1,0,1)/sqrt2: the
  // gradient +x is projected onto their tangent plane, (1,0,-1)/sqrt2.
  const double r = std::sqrt(0.5);
  std::vector<Vertex> v = {at({0, 0, 0}, 0, 1), at({1, 0, 0}, 1, 1), at({0, 1, 0}, 0, 0),
                           at({-1, 0, 0}, -1, 1)};
  v[0].n = v[2].n = {r, 0, r};
  std::vector<Triangle> t = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(generate_tangents(v, t), 0);
  expect_vec(v[0].t, {r, 0, -r});
  expect_vec(v[2].t, {r, 0, -r});
  expect_vec(v[1].t, {1, 0, 0});
  for (const Vertex& x : v) EXPECT_EQ(x.w, 1.0);
}

TEST(Tangents, ZeroUvAreaGivesTheFallbackFrame) {
  std::vector<Vertex> v = {at({0, 0, 0}, 0.5, 0.5), at({1, 0, 0}, 0.5, 0.5),
                           at({0, 1, 0}, 0.5, 0.5)};
  std::vector<Triangle> t = {{0, 1, 2}};
  generate_tangents(v, t);
  for (const Vertex& x : v) {
    // n = +z: the least aligned axis is x (ties go to x), already orthogonal.
    expect_vec(x.t, {1, 0, 0});
    EXPECT_EQ(x.w, 1.0);
  }
  const Vec3 n = golden::normalize({1, 2, 3});
  EXPECT_NEAR(golden::dot(any_tangent(n), n), 0.0, 1e-15);
  EXPECT_NEAR(golden::length(any_tangent(n)), 1.0, 1e-15);
}

}  // namespace
}  // namespace bm::scene
