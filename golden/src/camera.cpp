#include "bm/golden/camera.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* message) {
  if (!ok) throw InputError(message);
}

void validate_finite(const Camera& c) {
  require(is_finite(c.eye) && is_finite(c.target) && is_finite(c.up),
          "camera eye, target and up must be finite");
  require(std::isfinite(c.fov_y_degrees) && std::isfinite(c.half_height) &&
              std::isfinite(c.near_plane) && std::isfinite(c.far_plane),
          "camera fov, half height and clip planes must be finite");
  // Beyond kMaxCameraCoordinate the projection's products (far * near, and
  // depth times either) leave the doubles, and every vertex would come out
  // infinite; no scene is measured in such units.
  const double m = kMaxCameraCoordinate;
  auto within = [m](Vec3 v) {
    return std::fabs(v.x) <= m && std::fabs(v.y) <= m && std::fabs(v.z) <= m;
  };
  require(within(c.eye) && within(c.target),
          "camera eye and target coordinates must lie within [-1e15, 1e15]");
  require(c.half_height <= m && c.near_plane <= m && c.far_plane <= m,
          "camera half height and clip planes must be at most 1e15");
}

// Only the parameter of the active projection is checked: an orthographic
// camera does not care what its unused fov holds.
void validate_projection(const Camera& c) {
  if (c.orthographic) {
    require(c.half_height > 0.0, "orthographic camera half height must be positive");
  } else {
    require(c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0,
            "camera fov must lie strictly between 0 and 180 degrees");
  }
  require(c.near_plane > 0.0, "camera near plane must be positive");
  require(c.far_plane > c.near_plane, "camera far plane must lie beyond its near plane");
}

// Both vectors are normalized first so that the test does not depend on the
// scene's scale.
void validate_orientation(const Camera& c) {
  const Vec3 view = c.target - c.eye;
  require(length(view) > tol::kZeroLength, "camera eye and target must differ");
  require(length(c.up) > tol::kZeroLength, "camera up must not be zero");
  require(length(cross(normalize(view), normalize(c.up))) > tol::kZeroLength,
          "camera up must not be parallel to the view direction");
}

void require_finite_point(Vec3 world) {
  require(is_finite(world), "projected point must be finite");
}

}  // namespace

void validate(const Camera& camera) {
  validate_finite(camera);
  validate_projection(camera);
  validate_orientation(camera);
}

ViewBasis view_basis(const Camera& camera) {
  validate(camera);
  ViewBasis b;
  b.forward = normalize(camera.target - camera.eye);
  b.right = normalize(cross(b.forward, camera.up));
  b.up = cross(b.right, b.forward);
  return b;
}

ClipVertex project(const Camera& camera, double aspect, Vec3 world) {
  require(std::isfinite(aspect) && aspect > 0.0, "aspect ratio must be a positive finite number");
  require_finite_point(world);
  const ViewBasis b = view_basis(camera);
  const Vec3 d = world - camera.eye;
  const double x = dot(d, b.right), y = dot(d, b.up), depth = dot(d, b.forward);
  const double n = camera.near_plane, f = camera.far_plane;
  if (camera.orthographic) {
    const double h = camera.half_height;
    return {x / (h * aspect), y / h, (2.0 * depth - (f + n)) / (f - n), 1.0};
  }
  const double focal = 1.0 / std::tan(camera.fov_y_degrees * kPi / 360.0);
  // z / w is -1 at depth n and +1 at depth f, as OpenGL's perspective matrix.
  const double z = ((f + n) * depth - 2.0 * f * n) / (f - n);
  return {focal * x / aspect, focal * y, z, depth};
}

Vec3 direction_to_eye(const Camera& camera, Vec3 world) {
  require_finite_point(world);
  const ViewBasis b = view_basis(camera);
  if (camera.orthographic) return -b.forward;
  const Vec3 to_eye = camera.eye - world;
  require(length(to_eye) > tol::kZeroLength, "point coincides with the camera eye");
  return normalize(to_eye);
}

Camera orbit(const Camera& camera, Vec3 centre, double degrees) {
  const Vec3 k = normalize(camera.up);
  const double a = degrees * 3.14159265358979323846 / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  // Rodrigues: v cos a + (k x v) sin a + k (k . v)(1 - cos a).
  auto turn = [&](Vec3 p) {
    const Vec3 v = p - centre;
    return centre + c * v + s * cross(k, v) + (dot(k, v) * (1.0 - c)) * k;
  };
  Camera out = camera;
  out.eye = turn(camera.eye);
  out.target = turn(camera.target);
  return out;
}

}  // namespace bm::golden
