#pragma once
// Look-at cameras and their projection to homogeneous clip coordinates, in
// the OpenGL convention that the rasterizer consumes.
#include "bm/golden/vec.hpp"

namespace bm::golden {

struct Camera {
  Vec3 eye;
  Vec3 target;
  Vec3 up;
  bool orthographic = false;
  double fov_y_degrees = 40.0;  // perspective: full vertical field of view
  double half_height = 1.0;     // orthographic: half the view height in world units
  double near_plane = 0.1;      // distances along the view direction
  double far_plane = 100.0;
};

// Visible when -w <= x, y, z <= w and w > 0; z / w = -1 on the near plane,
// +1 on the far plane. Perspective w is the view-space depth, orthographic w = 1.
struct ClipVertex {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

// Orthonormal, right-handed: right x up = -forward, so that the view looks
// down -z of (right, up, -forward) as in OpenGL.
struct ViewBasis {
  Vec3 right;
  Vec3 up;       // the camera's up, orthogonalized against forward
  Vec3 forward;  // unit vector from eye to target
};

// The largest magnitude of an eye or target coordinate, half height or clip
// plane: beyond it the projection overflows the doubles.
constexpr double kMaxCameraCoordinate = 1e15;

// Throws InputError: non-finite field, a coordinate or plane beyond
// kMaxCameraCoordinate, eye == target, up zero or parallel to
// the view direction, perspective fov not in (0, 180), orthographic
// half_height <= 0, near <= 0, far <= near.
void validate(const Camera& camera);

ViewBasis view_basis(const Camera& camera);

// aspect = viewport width / height.
ClipVertex project(const Camera& camera, double aspect, Vec3 world);

// Unit vector from the point towards the viewer; for an orthographic camera
// the viewer is at infinity, so this is -forward everywhere.
Vec3 direction_to_eye(const Camera& camera, Vec3 world);

// The camera turned by `degrees` about the axis through `centre` along its
// up vector (counter-clockwise seen from above): eye and target move, up
// stays. A camera path's frames are orbits of one camera.
Camera orbit(const Camera& camera, Vec3 centre, double degrees);

}  // namespace bm::golden
