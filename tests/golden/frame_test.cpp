#include "bm/golden/frame.hpp"

#include <gtest/gtest.h>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

void expect_vec_near(Vec3 a, Vec3 b, double tol = tol::kIdentity) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_orthonormal(const Frame& f) {
  EXPECT_NEAR(dot(f.t, f.t), 1.0, tol::kIdentity);
  EXPECT_NEAR(dot(f.b, f.b), 1.0, tol::kIdentity);
  EXPECT_NEAR(dot(f.n, f.n), 1.0, tol::kIdentity);
  EXPECT_NEAR(dot(f.t, f.b), 0.0, tol::kIdentity);
  EXPECT_NEAR(dot(f.t, f.n), 0.0, tol::kIdentity);
  EXPECT_NEAR(dot(f.b, f.n), 0.0, tol::kIdentity);
}

// A triangle of the affine map P(u, v) = origin + u T + v B.
TEST(Frame, TriangleTangentsRecoverTheUvDerivatives) {
  const Vec3 origin{1, 2, 3}, T{2, 0, 0}, B{0, 3, 1};
  const std::array<Vec2, 3> uv{Vec2{0.1, 0.2}, Vec2{0.7, 0.3}, Vec2{0.4, 0.9}};
  std::array<Vec3, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = origin + uv[k].x * T + uv[k].y * B;
  const TriangleTangents tt = triangle_tangents(p, uv);
  expect_vec_near(tt.tangent, T);
  expect_vec_near(tt.bitangent, B);
}

TEST(Frame, GramSchmidtIsOrthonormalWithHandedness) {
  const Vec3 n = normalize(Vec3{0.2, -0.3, 0.9});
  const Vec3 tangent{1.0, 0.4, 0.1};
  const Frame right = orthonormal_frame(n, tangent, cross(n, tangent));
  expect_orthonormal(right);
  expect_vec_near(right.n, n);
  EXPECT_NEAR(dot(cross(right.t, right.b), right.n), 1.0, tol::kIdentity);  // det +1
  // t keeps the tangent's direction within the tangent plane.
  EXPECT_GT(dot(right.t, tangent), 0.0);

  const Frame mirrored = orthonormal_frame(n, tangent, -1.0 * cross(n, tangent));
  expect_orthonormal(mirrored);
  EXPECT_NEAR(dot(cross(mirrored.t, mirrored.b), mirrored.n), -1.0, tol::kIdentity);  // det -1
}

TEST(Frame, RowsRotateIntoTheFrameColumnsRotateBack) {
  const Vec3 n = normalize(Vec3{1, 2, 2});
  const Frame f = orthonormal_frame(n, {0, 0, 1}, cross(n, Vec3{0, 0, 1}));
  // Each frame axis maps to a coordinate axis.
  expect_vec_near(to_frame(f, f.t), {1, 0, 0});
  expect_vec_near(to_frame(f, f.b), {0, 1, 0});
  expect_vec_near(to_frame(f, f.n), {0, 0, 1});
  const Vec3 w{0.3, -1.7, 2.2};
  expect_vec_near(multiply(rows_matrix(f), w), to_frame(f, w));
  expect_vec_near(multiply(columns_matrix(f), to_frame(f, w)), w);
  expect_vec_near(from_frame(f, to_frame(f, w)), w);
  expect_vec_near(to_frame(f, from_frame(f, w)), w);
  // The inverse is the transpose: M M^T = I.
  const Mat3 m = rows_matrix(f), mt = columns_matrix(f);
  EXPECT_EQ(transpose(m), mt);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += m[i][k] * mt[k][j];
      EXPECT_NEAR(s, i == j ? 1.0 : 0.0, tol::kIdentity);
    }
  }
}

TEST(Frame, DegenerateTrianglesAreRejected) {
  const std::array<Vec2, 3> uv{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
  const std::array<Vec3, 3> collinear{Vec3{0, 0, 0}, Vec3{1, 1, 1}, Vec3{2, 2, 2}};
  EXPECT_THROW(triangle_tangents(collinear, uv), InputError);
  const std::array<Vec3, 3> p{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  const std::array<Vec2, 3> flat_uv{Vec2{0, 0}, Vec2{0.5, 0.5}, Vec2{1, 1}};
  try {
    triangle_tangents(p, flat_uv);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("texture coordinates"), std::string::npos);
  }
  EXPECT_THROW(orthonormal_frame({0, 0, 1}, {0, 0, 2}, {0, 1, 0}), InputError);
}

TEST(Frame, SurfaceFrameOfOrthogonalPartials) {
  const Frame f = surface_frame({3, 0, 0}, {0, 0.5, 0});
  expect_vec_near(f.t, {1, 0, 0});
  expect_vec_near(f.b, {0, 1, 0});
  expect_vec_near(f.n, {0, 0, 1});
  EXPECT_THROW(surface_frame({1, 0, 0}, {2, 0, 0}), InputError);
}

TEST(Frame, VertexFramesOfATwoTriangleQuad) {
  // A unit quad in the plane x + z = 0 mapped with u along +y and v along
  // (1, 0, -1)/sqrt(2): the frames must equal that basis at every vertex.
  Mesh m;
  const Vec3 t{0, 1, 0};
  const Vec3 b = normalize(Vec3{1, 0, -1});
  const Vec3 n = cross(t, b);
  for (const Vec2 uv : {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}}) {
    m.vertices.push_back({uv.x * t + uv.y * b, n, uv});
  }
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<Frame> frames = vertex_frames(m);
  ASSERT_EQ(frames.size(), 4u);
  for (const Frame& f : frames) {
    expect_orthonormal(f);
    expect_vec_near(f.t, t);
    expect_vec_near(f.b, b);
    expect_vec_near(f.n, n);
  }
}

}  // namespace
}  // namespace bm::golden
