#include "bm/golden/light.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

Light directional_light(Vec3 towards_light) {
  if (!is_finite(towards_light)) throw InputError("light direction is not finite");
  // Any non-zero direction will do: it is only normalized (without overflow
  // or underflow, vec.hpp), so 1e-200 or 1e300 components give a direction.
  if (length(towards_light) == 0.0) {
    throw InputError("light direction has zero length");
  }
  return {LightKind::kDirectional, normalize(towards_light)};
}

Light point_light(Vec3 position) {
  if (!is_finite(position)) throw InputError("point light position is not finite");
  return {LightKind::kPoint, position};
}

void validate(const Material& m) {
  auto check = [](double x, double lo, double hi, const char* name, const char* range) {
    if (!(std::isfinite(x) && x >= lo && x <= hi)) {
      throw InputError(std::string(name) + " must be in " + range + ", got " + std::to_string(x));
    }
  };
  check(m.ambient, 0.0, 1.0, "ambient", "[0, 1]");
  check(m.specular, 0.0, 1.0, "specular", "[0, 1]");
  check(m.shininess, 1.0, 1024.0, "shininess", "[1, 1024]");
}

Vec3 light_direction(const Light& light, Vec3 surface_point) {
  if (light.kind == LightKind::kDirectional) return light.v;
  const Vec3 d = light.v - surface_point;
  if (length(d) < tol::kZeroLength) throw InputError("point light lies on the surface");
  return normalize(d);
}

Vec3 half_vector(Vec3 l, Vec3 e) {
  const Vec3 s = l + e;
  if (length(s) < tol::kZeroLength) return e;
  return normalize(s);
}

double shade(double n_dot_l, double n_dot_h, const Material& m) {
  const double diffuse = std::fmax(0.0, n_dot_l);
  const double spec =
      m.specular > 0.0 ? m.specular * std::pow(std::fmax(0.0, n_dot_h), m.shininess) : 0.0;
  return m.ambient + diffuse + spec;
}

}  // namespace bm::golden
