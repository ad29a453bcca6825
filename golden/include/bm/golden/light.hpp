#pragma once
// Lights and the Phong-Blinn shading terms shared by every method:
//   I = ambient + max(0, n'.l) + specular * max(0, n'.h)^shininess
// with l the unit direction towards the light and h = normalize(l + e), e the
// unit direction towards the eye. The specular term is not gated by n'.l: a
// hardware shader evaluates both terms independently, and so does the reference.
#include <optional>

#include "bm/golden/vec.hpp"

namespace bm::golden {

enum class LightKind { kDirectional, kPoint };

struct Light {
  LightKind kind = LightKind::kDirectional;
  Vec3 v{0, 0, 1};  // directional: a direction towards the light; point: its position
};

struct Material {
  double ambient = 0.0;
  double specular = 0.0;
  double shininess = 32.0;
};

// Throws InputError for a zero-length or non-finite direction.
Light directional_light(Vec3 towards_light);
Light point_light(Vec3 position);
// Throws InputError for out-of-range terms (negative, non-finite, shininess < 1).
void validate(const Material& m);

// Unit vector from the surface point towards the light. Throws InputError if a
// point light sits on the surface point.
Vec3 light_direction(const Light& light, Vec3 surface_point);

// normalize(l + e); for l = -e (light straight behind the surface, seen from
// the front) the half vector is undefined and e is returned, which shades the
// specular term of a normal facing the viewer: a measure-zero choice.
Vec3 half_vector(Vec3 l, Vec3 e);

// The shading equation on the two cosines.
double shade(double n_dot_l, double n_dot_h, const Material& m);

}  // namespace bm::golden
