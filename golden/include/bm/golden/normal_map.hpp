#pragma once
// Tangent-space normal maps (Kilgard 2000) in the OpenGL convention: an RGB8
// texel c encodes n = 2c/255 - 1, red is +u (right), green is +v (up the
// image), blue is +n (out of the surface).
#include <array>
#include <cstdint>

#include "bm/golden/gradient.hpp"
#include "bm/golden/grid.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

using NormalMap = Grid<Vec3>;  // unit tangent-space normals
using Rgb8 = std::array<std::uint8_t, 3>;

NormalMap normal_map_from_gradients(const GradientMap& g);

// Nearest code per channel: round((n + 1) * 255 / 2), clamped to [0, 255].
Rgb8 encode_rgb8(Vec3 n);
Vec3 decode_rgb8(Rgb8 c);

// The gradient a normal encodes: F_u = -n_x/n_z, F_v = -n_y/n_z (the inverse
// of eq. 2). Throws InputError when n_z <= 0: such a normal points into the
// surface and no height field produces it.
Gradient gradient_from_normal(Vec3 n);

// Decodes an RGB8 normal map to the gradients the renderers consume. The
// message of an InputError names the offending texel.
GradientMap gradients_from_rgb8(const Grid<Rgb8>& texels);

}  // namespace bm::golden
