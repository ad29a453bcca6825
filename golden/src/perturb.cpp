#include "bm/golden/perturb.hpp"

namespace bm::golden {

Vec3 blinn_normal(Vec3 pu, Vec3 pv, double fu, double fv) {
  const Vec3 n = cross(pu, pv);
  return n + (fu * cross(n, pv) - fv * cross(n, pu)) / length(n);
}

Vec3 tangent_space_normal(Gradient g) { return normalize(Vec3{-g.fu, -g.fv, 1.0}); }

Gradient parameter_gradient(Gradient per_texel, int map_width, int map_height, double texel_size) {
  return {per_texel.fu * map_width * texel_size, per_texel.fv * map_height * texel_size};
}

}  // namespace bm::golden
