#pragma once
// Parametric surfaces with analytic partial derivatives, the input of Blinn's
// perturbation. (u, v) in [0, 1]^2; n = P_u x P_v points outwards (towards the
// viewer for the plane), unnormalized as in Blinn (1978).
#include <string>

#include "bm/golden/vec.hpp"

namespace bm::golden {

enum class SurfaceKind { kPlane, kSphere, kTorus };

struct Surface {
  SurfaceKind kind = SurfaceKind::kPlane;
  // Plane: extent along x (u) and y (v), centred at the origin in z = 0, facing +z.
  // Sphere: radius a, centred at the origin, poles on the z axis (v = 0 south).
  // Torus: major radius a (centre to tube centre), minor radius b, around the z axis.
  double a = 2.0;
  double b = 2.0;
};

struct SurfacePoint {
  Vec3 p;   // position
  Vec3 pu;  // dP/du
  Vec3 pv;  // dP/dv
  Vec3 n;   // P_u x P_v, unnormalized
};

Surface plane_surface(double width, double height);
Surface sphere_surface(double radius);
Surface torus_surface(double major_radius, double minor_radius);

SurfacePoint evaluate(const Surface& s, double u, double v);

// Total area (closed form), used to define the nominal texel size.
double surface_area(const Surface& s);

// True where the parameterization wraps: u on sphere and torus, v on the torus.
bool wraps_u(const Surface& s);
bool wraps_v(const Surface& s);

std::string to_string(SurfaceKind kind);

}  // namespace bm::golden
