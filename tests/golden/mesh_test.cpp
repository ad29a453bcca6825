#include "bm/golden/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

bool bit_equal(Vec3 a, Vec3 b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }

int index(int su, int k, int l) { return l * (su + 1) + k; }

void expect_input_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected one naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

Vec3 face_cross(const Mesh& m, const std::array<int, 3>& t) {
  const Vec3 p0 = m.vertices[t[0]].p, p1 = m.vertices[t[1]].p, p2 = m.vertices[t[2]].p;
  return cross(p1 - p0, p2 - p0);
}

// Orientation, area and normal checks shared by every surface.
void expect_well_formed(const Mesh& m) {
  for (const MeshVertex& v : m.vertices) {
    EXPECT_NEAR(length(v.n), 1.0, tol::kIdentity);
  }
  for (const auto& t : m.triangles) {
    const Vec3 c = face_cross(m, t);
    EXPECT_GT(length(c), 1e-6) << "zero-area triangle " << t[0] << " " << t[1] << " " << t[2];
    const Vec3 n = m.vertices[t[0]].n + m.vertices[t[1]].n + m.vertices[t[2]].n;
    EXPECT_GT(dot(c, n), 0.0) << "clockwise triangle " << t[0] << " " << t[1] << " " << t[2];
  }
}

TEST(Mesh, PlaneCountsPositionsAndNormals) {
  const Mesh m = tessellate(plane_surface(4.0, 2.0), 3, 2);
  ASSERT_EQ(m.vertices.size(), 4u * 3u);
  EXPECT_EQ(m.triangles.size(), 2u * 3u * 2u);
  EXPECT_EQ(m.surface->kind, SurfaceKind::kPlane);
  const MeshVertex& corner = m.vertices[index(3, 0, 0)];
  EXPECT_DOUBLE_EQ(corner.p.x, -2.0);
  EXPECT_DOUBLE_EQ(corner.p.y, -1.0);
  const MeshVertex& far = m.vertices[index(3, 3, 2)];
  EXPECT_DOUBLE_EQ(far.p.x, 2.0);
  EXPECT_DOUBLE_EQ(far.p.y, 1.0);
  EXPECT_DOUBLE_EQ(far.uv.x, 1.0);
  EXPECT_DOUBLE_EQ(far.uv.y, 1.0);
  for (const MeshVertex& v : m.vertices) {
    EXPECT_EQ(v.n.z, 1.0);
    EXPECT_EQ(v.p.z, 0.0);
  }
  expect_well_formed(m);
}

TEST(Mesh, VerticesFollowTheParameterGrid) {
  const Surface s = torus_surface(2.0, 0.5);
  const Mesh m = tessellate(s, 5, 4);
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < 5; ++k) {
      const MeshVertex& v = m.vertices[index(5, k, l)];
      EXPECT_DOUBLE_EQ(v.uv.x, k / 5.0);
      EXPECT_DOUBLE_EQ(v.uv.y, l / 4.0);
      const SurfacePoint sp = evaluate(s, k / 5.0, l / 4.0);
      EXPECT_TRUE(bit_equal(v.p, sp.p));
      EXPECT_NEAR(dot(v.n, normalize(sp.n)), 1.0, tol::kIdentity);
    }
  }
}

TEST(Mesh, SphereCountsHaveNoPoleDuplicates) {
  const Mesh m = tessellate(sphere_surface(1.5), 8, 5);
  EXPECT_EQ(m.vertices.size(), 9u * 6u);
  // Two triangles per quad except one in each of the two pole rows.
  EXPECT_EQ(m.triangles.size(), 2u * 8u * 5u - 2u * 8u);
  expect_well_formed(m);
}

TEST(Mesh, SpherePolesShareOnePositionAndNormal) {
  const int su = 7, sv = 4;
  const Mesh m = tessellate(sphere_surface(1.5), su, sv);
  for (int k = 0; k <= su; ++k) {
    const MeshVertex& south = m.vertices[index(su, k, 0)];
    const MeshVertex& north = m.vertices[index(su, k, sv)];
    EXPECT_TRUE(bit_equal(south.p, {0.0, 0.0, -1.5}));
    EXPECT_TRUE(bit_equal(south.n, {0.0, 0.0, -1.0}));
    EXPECT_TRUE(bit_equal(north.p, {0.0, 0.0, 1.5}));
    EXPECT_TRUE(bit_equal(north.n, {0.0, 0.0, 1.0}));
    EXPECT_DOUBLE_EQ(south.uv.x, static_cast<double>(k) / su);
  }
}

TEST(Mesh, SphereTrianglesFaceOutwards) {
  const Mesh m = tessellate(sphere_surface(2.0), 24, 12);
  expect_well_formed(m);
  // Independent of the vertex normals: the sphere is centred at the origin.
  for (const auto& t : m.triangles) {
    const Vec3 centroid = (m.vertices[t[0]].p + m.vertices[t[1]].p + m.vertices[t[2]].p) / 3.0;
    EXPECT_GT(dot(face_cross(m, t), centroid), 0.0);
  }
}

TEST(Mesh, SeamCopiesAreBitIdentical) {
  const int su = 6, sv = 5;
  for (const Surface& s : {sphere_surface(1.0), torus_surface(2.0, 0.7)}) {
    const Mesh m = tessellate(s, su, sv);
    for (int l = 0; l <= sv; ++l) {
      const MeshVertex& first = m.vertices[index(su, 0, l)];
      const MeshVertex& last = m.vertices[index(su, su, l)];
      EXPECT_TRUE(bit_equal(first.p, last.p)) << to_string(s.kind) << " row " << l;
      EXPECT_TRUE(bit_equal(first.n, last.n)) << to_string(s.kind) << " row " << l;
      EXPECT_EQ(first.uv.x, 0.0);
      EXPECT_EQ(last.uv.x, 1.0);
    }
  }
}

TEST(Mesh, TorusWrapsInBothDirections) {
  const int su = 5, sv = 3;
  const Mesh m = tessellate(torus_surface(2.0, 0.5), su, sv);
  EXPECT_EQ(m.vertices.size(), 6u * 4u);
  EXPECT_EQ(m.triangles.size(), 2u * 5u * 3u);
  for (int k = 0; k <= su; ++k) {
    const MeshVertex& bottom = m.vertices[index(su, k, 0)];
    const MeshVertex& top = m.vertices[index(su, k, sv)];
    EXPECT_TRUE(bit_equal(bottom.p, top.p)) << k;
    EXPECT_TRUE(bit_equal(bottom.n, top.n)) << k;
    EXPECT_EQ(top.uv.y, 1.0);
  }
  expect_well_formed(m);
}

TEST(Mesh, RejectsTooFewSegments) {
  expect_input_error([] { tessellate(plane_surface(1, 1), 0, 1); }, "segments_u");
  expect_input_error([] { tessellate(plane_surface(1, 1), 1, 0); }, "segments_v");
  expect_input_error([] { tessellate(sphere_surface(1), 2, 4); }, "segments_u");
  expect_input_error([] { tessellate(sphere_surface(1), 3, 1); }, "segments_v");
  expect_input_error([] { tessellate(torus_surface(2, 1), 3, 2); }, "segments_v");
  expect_input_error([] { tessellate(torus_surface(2, 1), -1, 3); }, "segments_u");
  EXPECT_EQ(tessellate(plane_surface(1, 1), 1, 1).triangles.size(), 2u);
  EXPECT_EQ(tessellate(sphere_surface(1), 3, 2).triangles.size(), 6u);
  EXPECT_EQ(tessellate(torus_surface(2, 1), 3, 3).triangles.size(), 18u);
}

}  // namespace
}  // namespace bm::golden
