#include "bm/golden/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

Camera perspective_camera() {
  Camera c;
  c.eye = {3.0, -4.0, 2.0};
  c.target = {0.5, 0.25, -0.5};
  c.up = {0.0, 0.0, 1.0};
  c.fov_y_degrees = 50.0;
  return c;
}

Camera orthographic_camera() {
  Camera c = perspective_camera();
  c.orthographic = true;
  c.half_height = 2.5;
  return c;
}

Vec3 ndc(const ClipVertex& c) { return {c.x / c.w, c.y / c.w, c.z / c.w}; }

void expect_invalid(const Camera& c, const std::string& needle) {
  try {
    validate(c);
    ADD_FAILURE() << "no InputError, expected one mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Camera, BasisIsOrthonormalAndRightHanded) {
  const ViewBasis b = view_basis(perspective_camera());
  EXPECT_NEAR(length(b.right), 1.0, tol::kIdentity);
  EXPECT_NEAR(length(b.up), 1.0, tol::kIdentity);
  EXPECT_NEAR(length(b.forward), 1.0, tol::kIdentity);
  EXPECT_NEAR(dot(b.right, b.up), 0.0, tol::kIdentity);
  EXPECT_NEAR(dot(b.up, b.forward), 0.0, tol::kIdentity);
  EXPECT_NEAR(dot(cross(b.right, b.up), b.forward), -1.0, tol::kIdentity);
  EXPECT_GT(b.up.z, 0.0);  // the world up stays up
}

TEST(Camera, TargetProjectsToTheCentre) {
  for (const Camera& c : {perspective_camera(), orthographic_camera()}) {
    const Vec3 p = ndc(project(c, 1.6, c.target));
    EXPECT_NEAR(p.x, 0.0, tol::kIdentity);
    EXPECT_NEAR(p.y, 0.0, tol::kIdentity);
    EXPECT_GT(p.z, -1.0);
    EXPECT_LT(p.z, 1.0);
  }
}

TEST(Camera, UpAxisProjectsToPositiveY) {
  for (const Camera& c : {perspective_camera(), orthographic_camera()}) {
    const Vec3 above = c.target + 0.3 * view_basis(c).up;
    const Vec3 right = c.target + 0.3 * view_basis(c).right;
    const Vec3 a = ndc(project(c, 1.6, above)), r = ndc(project(c, 1.6, right));
    EXPECT_GT(a.y, 0.0);
    EXPECT_NEAR(a.x, 0.0, tol::kIdentity);
    EXPECT_GT(r.x, 0.0);
    EXPECT_NEAR(r.y, 0.0, tol::kIdentity);
  }
}

TEST(Camera, OrthographicMapsHalfHeightToTheTopEdge) {
  const Camera c = orthographic_camera();
  const ViewBasis b = view_basis(c);
  const double aspect = 1.6;
  const Vec3 corner = c.target + c.half_height * b.up + c.half_height * aspect * b.right;
  const ClipVertex clip = project(c, aspect, corner);
  EXPECT_EQ(clip.w, 1.0);
  EXPECT_NEAR(clip.y, 1.0, tol::kIdentity);
  EXPECT_NEAR(clip.x, 1.0, tol::kIdentity);
  // Depth is linear along the view direction: near -> -1, far -> +1.
  EXPECT_NEAR(project(c, aspect, c.eye + c.near_plane * b.forward).z, -1.0, tol::kIdentity);
  EXPECT_NEAR(project(c, aspect, c.eye + c.far_plane * b.forward).z, 1.0, tol::kIdentity);
}

TEST(Camera, PerspectiveMapsTheFieldOfViewToTheEdges) {
  const Camera c = perspective_camera();
  const ViewBasis b = view_basis(c);
  const double aspect = 1.6, depth = 3.0;
  const double half = depth * std::tan(c.fov_y_degrees * kPi / 360.0);
  const Vec3 corner = c.eye + depth * b.forward + half * b.up + half * aspect * b.right;
  const Vec3 p = ndc(project(c, aspect, corner));
  EXPECT_NEAR(p.x, 1.0, tol::kIdentity);
  EXPECT_NEAR(p.y, 1.0, tol::kIdentity);
  EXPECT_NEAR(ndc(project(c, aspect, c.eye + c.near_plane * b.forward)).z, -1.0, tol::kIdentity);
  EXPECT_NEAR(ndc(project(c, aspect, c.eye + c.far_plane * b.forward)).z, 1.0, 1e-10);
}

TEST(Camera, PerspectiveWIsTheViewDepth) {
  const Camera c = perspective_camera();
  const ViewBasis b = view_basis(c);
  for (const Vec3 p : {Vec3{0.0, 0.0, 0.0}, Vec3{1.0, 2.0, -1.0}, Vec3{-2.0, 3.0, 0.5}}) {
    EXPECT_NEAR(project(c, 1.3, p).w, dot(p - c.eye, b.forward), tol::kIdentity);
  }
}

TEST(Camera, DepthIncreasesWithDistance) {
  for (const Camera& c : {perspective_camera(), orthographic_camera()}) {
    const ViewBasis b = view_basis(c);
    const Vec3 offset = 0.2 * b.right - 0.1 * b.up;
    double previous = -2.0;
    for (double d = 0.15; d < 90.0; d *= 1.5) {
      const double z = ndc(project(c, 1.0, c.eye + d * b.forward + offset)).z;
      EXPECT_GT(z, previous) << "depth " << d;
      previous = z;
    }
  }
}

TEST(Camera, DirectionToEye) {
  const Camera c = perspective_camera();
  const Vec3 p{1.0, 1.0, 0.0};
  const Vec3 d = direction_to_eye(c, p);
  EXPECT_NEAR(length(d), 1.0, tol::kIdentity);
  EXPECT_NEAR(length(cross(d, c.eye - p)), 0.0, tol::kIdentity);
  EXPECT_GT(dot(d, c.eye - p), 0.0);
  const Camera o = orthographic_camera();
  const Vec3 expected = -view_basis(o).forward;
  for (const Vec3 q : {p, Vec3{-3.0, 5.0, 1.0}}) {
    const Vec3 e = direction_to_eye(o, q);
    EXPECT_EQ(e.x, expected.x);
    EXPECT_EQ(e.y, expected.y);
    EXPECT_EQ(e.z, expected.z);
  }
  EXPECT_THROW(direction_to_eye(c, c.eye), InputError);
}

TEST(Camera, ValidationErrors) {
  Camera c = perspective_camera();
  c.target = c.eye;
  expect_invalid(c, "eye and target");
  c = perspective_camera();
  c.up = c.target - c.eye;
  expect_invalid(c, "parallel");
  c.up = {0.0, 0.0, 0.0};
  expect_invalid(c, "up");
  for (double fov : {0.0, 180.0, -10.0, 200.0}) {
    c = perspective_camera();
    c.fov_y_degrees = fov;
    expect_invalid(c, "fov");
  }
  c = orthographic_camera();
  c.half_height = 0.0;
  expect_invalid(c, "half height");
  c = perspective_camera();
  c.near_plane = 0.0;
  expect_invalid(c, "near");
  c.near_plane = 2.0;
  c.far_plane = 2.0;
  expect_invalid(c, "far");
  c = perspective_camera();
  c.eye.x = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(c, "finite");
  c = perspective_camera();
  c.far_plane = std::numeric_limits<double>::infinity();
  expect_invalid(c, "finite");
  // Beyond 1e15 the projection would overflow: refused, not projected to inf.
  c = perspective_camera();
  c.eye = {1e200, 0.0, 1e200};
  expect_invalid(c, "within [-1e15, 1e15]");
  c = perspective_camera();
  c.target.y = -2e15;
  expect_invalid(c, "within [-1e15, 1e15]");
  c = perspective_camera();
  c.far_plane = 1e16;
  expect_invalid(c, "at most 1e15");
  c = perspective_camera();
  c.eye = {1e14, 0.0, 1e14};
  c.far_plane = 1e15;
  EXPECT_NO_THROW(validate(c));
  EXPECT_THROW(project(perspective_camera(), 0.0, {}), InputError);
  EXPECT_THROW(project(perspective_camera(), 1.0, {0.0, std::nan(""), 0.0}), InputError);
  EXPECT_NO_THROW(validate(perspective_camera()));
  // An orthographic camera ignores its (unused) field of view.
  c = orthographic_camera();
  c.fov_y_degrees = 0.0;
  EXPECT_NO_THROW(validate(c));
}

}  // namespace
}  // namespace bm::golden
