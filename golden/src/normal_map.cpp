#include "bm/golden/normal_map.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/golden/perturb.hpp"

namespace bm::golden {

namespace {
std::uint8_t encode_channel(double x) {
  const double code = std::nearbyint((x + 1.0) * 127.5);
  return static_cast<std::uint8_t>(code < 0.0 ? 0.0 : (code > 255.0 ? 255.0 : code));
}
double decode_channel(std::uint8_t c) { return 2.0 * c / 255.0 - 1.0; }
}  // namespace

NormalMap normal_map_from_gradients(const GradientMap& g) {
  NormalMap n(g.width, g.height);
  for (std::size_t k = 0; k < g.data.size(); ++k) n.data[k] = tangent_space_normal(g.data[k]);
  return n;
}

Rgb8 encode_rgb8(Vec3 n) { return {encode_channel(n.x), encode_channel(n.y), encode_channel(n.z)}; }

Vec3 decode_rgb8(Rgb8 c) {
  return {decode_channel(c[0]), decode_channel(c[1]), decode_channel(c[2])};
}

Gradient gradient_from_normal(Vec3 n) {
  if (!(n.z > 0.0)) throw InputError("normal does not point out of the surface (n_z <= 0)");
  return {-n.x / n.z, -n.y / n.z};
}

GradientMap gradients_from_rgb8(const Grid<Rgb8>& texels) {
  if (texels.empty()) throw InputError("normal map is empty");
  GradientMap g(texels.width, texels.height);
  for (int j = 0; j < texels.height; ++j) {
    for (int i = 0; i < texels.width; ++i) {
      const Vec3 n = decode_rgb8(texels.at(i, j));
      if (!(n.z > 0.0)) {
        throw InputError("normal map texel (" + std::to_string(i) + ", " + std::to_string(j) +
                         ") points into the surface (blue <= 127)");
      }
      g.at(i, j) = gradient_from_normal(n);
    }
  }
  return g;
}

}  // namespace bm::golden
