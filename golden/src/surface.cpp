#include "bm/golden/surface.hpp"

#include <cmath>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {
constexpr double kPi = 3.14159265358979323846;

void require_positive(double x, const char* what) {
  if (!(std::isfinite(x) && x > 0.0)) {
    throw InputError(std::string(what) + " must be a positive finite number");
  }
}
}  // namespace

Surface plane_surface(double width, double height) {
  require_positive(width, "plane width");
  require_positive(height, "plane height");
  return {SurfaceKind::kPlane, width, height};
}

Surface sphere_surface(double radius) {
  require_positive(radius, "sphere radius");
  return {SurfaceKind::kSphere, radius, radius};
}

Surface torus_surface(double major_radius, double minor_radius) {
  require_positive(major_radius, "torus major radius");
  require_positive(minor_radius, "torus minor radius");
  if (!(minor_radius < major_radius)) {
    throw InputError("torus minor radius must be smaller than its major radius");
  }
  return {SurfaceKind::kTorus, major_radius, minor_radius};
}

SurfacePoint evaluate(const Surface& s, double u, double v) {
  SurfacePoint r;
  switch (s.kind) {
    case SurfaceKind::kPlane:
      r.p = {s.a * (u - 0.5), s.b * (v - 0.5), 0.0};
      r.pu = {s.a, 0.0, 0.0};
      r.pv = {0.0, s.b, 0.0};
      break;
    case SurfaceKind::kSphere: {
      const double phi = 2.0 * kPi * u;      // longitude
      const double theta = kPi * (v - 0.5);  // latitude
      const double cp = std::cos(phi), sp = std::sin(phi);
      const double ct = std::cos(theta), st = std::sin(theta);
      r.p = s.a * Vec3{ct * cp, ct * sp, st};
      r.pu = (2.0 * kPi * s.a) * Vec3{-ct * sp, ct * cp, 0.0};
      r.pv = (kPi * s.a) * Vec3{-st * cp, -st * sp, ct};
      break;
    }
    case SurfaceKind::kTorus: {
      const double phi = 2.0 * kPi * u;  // around the z axis
      const double psi = 2.0 * kPi * v;  // around the tube
      const double cp = std::cos(phi), sp = std::sin(phi);
      const double cs = std::cos(psi), ss = std::sin(psi);
      const double ring = s.a + s.b * cs;
      r.p = {ring * cp, ring * sp, s.b * ss};
      r.pu = (2.0 * kPi * ring) * Vec3{-sp, cp, 0.0};
      r.pv = (2.0 * kPi * s.b) * Vec3{-ss * cp, -ss * sp, cs};
      break;
    }
  }
  r.n = cross(r.pu, r.pv);
  return r;
}

double surface_area(const Surface& s) {
  switch (s.kind) {
    case SurfaceKind::kPlane:
      return s.a * s.b;
    case SurfaceKind::kSphere:
      return 4.0 * kPi * s.a * s.a;
    case SurfaceKind::kTorus:
      return 4.0 * kPi * kPi * s.a * s.b;
  }
  return 0.0;
}

bool wraps_u(const Surface& s) { return s.kind != SurfaceKind::kPlane; }
bool wraps_v(const Surface& s) { return s.kind == SurfaceKind::kTorus; }

namespace {
constexpr NameTable<SurfaceKind, 3> kSurfaceNames{{{SurfaceKind::kPlane, "plane"},
                                                   {SurfaceKind::kSphere, "sphere"},
                                                   {SurfaceKind::kTorus, "torus"}}};
}  // namespace

std::string to_string(SurfaceKind kind) { return name_of(kSurfaceNames, kind); }

}  // namespace bm::golden
