#pragma once
// Texture filtering of a normal mip chain (mip.hpp): which texels a sample
// reads with which weights, and two ways to blend them into one normal.
//
// Modes, as OpenGL's minification filters (the level of detail lambda is
// first clamped to [0, levels - 1]):
// - nearest:   one texel, texel_of (render.hpp) in the nearest level
//              (NEAREST_MIPMAP_NEAREST). At level 0 this is exactly today's
//              single-texel lookup, so lambda <= 0.5 reproduces it.
// - bilinear:  the 2x2 texels around the sample in the nearest level
//              (LINEAR_MIPMAP_NEAREST).
// - trilinear: bilinear in levels floor(lambda) and floor(lambda) + 1,
//              weighted 1 - f and f with f = lambda - floor(lambda)
//              (LINEAR_MIPMAP_LINEAR); 4 texels of one level when f = 0 or
//              at the last level, so magnification (lambda <= 0) is level 0
//              bilinear.
// The nearest level is 0 for lambda <= 1/2 and ceil(lambda + 1/2) - 1 above,
// OpenGL's rule (halves round down).
//
// Addressing agrees with texel_of: texel (i, j) of a W x H level spans u in
// [i / W, (i + 1) / W) and 1 - v in [j / H, (j + 1) / H), its centre is at
// ((i + 1/2) / W, 1 - (j + 1/2) / H). Bilinear takes s = u W - 1/2 and
// t = (1 - v) H - 1/2, texels i0 = floor(s), i0 + 1 and j0 = floor(t), j0 + 1
// with weights (1 - a, a) x (1 - b, b), a = s - i0, b = t - j0; indices
// outside the level wrap (modulo the size) or clamp (to the first or last
// texel) by the edge mode, as texel_of does. A sample at a texel centre has
// weight 1 on that texel.
//
// Blending, the two candidates the hardware is chosen between:
// - vector domain: sum of weight x texel vector, renormalized (a single
//   texel is returned as it is). Should the sum vanish (antipodal texels in
//   equal parts) the texel of largest weight stands in.
// - angle domain: the texels' angles (angular.hpp: to_angles) blended
//   directly, as a unit holding only (theta, phi) would.
//   theta = sum of weight x theta over all texels: theta is well defined
//     everywhere, the poles included.
//   phi: a texel within kPoleEpsilon of a pole (theta <= eps or
//     theta >= pi - eps) has no meaningful azimuth (Kugler's concern: at
//     the pole every phi names the same direction), so it does not vote; the
//     others' weights are rescaled to sum to 1. The reference is the voting
//     texel of largest weight (the first among equals); every other phi is
//     unwrapped to within (-pi, pi] of the reference's before blending, so
//     texels either side of the cut at +-pi blend across it (pi - 0.1 and
//     -pi + 0.1 half and half give pi, not 0). The blend is brought back
//     into [-pi, pi]. If no texel votes (all at a pole), phi = 0.
//   The two ways agree to second order in the texels' spread away from the
//   poles. Near a pole the spread of phi is large even for close normals, so
//   there they differ to first order (bounded by the texels' theta), and
//   for far-apart normals they differ outright: opposite azimuths at equal
//   theta blend to the pole as vectors but to theta as angles.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "bm/golden/angular.hpp"
#include "bm/golden/gradient.hpp"
#include "bm/golden/mip.hpp"
#include "bm/golden/sampler_mode.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {


// Within this many radians of a pole a texel's phi does not vote.
inline constexpr double kPoleEpsilon = 1e-9;

// One texel read: level, column i, row j (already resolved by the edge
// mode) and its weight.
struct TexelTap {
  int level = 0;
  int i = 0;
  int j = 0;
  double weight = 0.0;
};

// The texels a sample reads, in order: level by level (finer first), in
// each the rows j0, j0 + 1 and in each row the columns i0, i0 + 1. 1 tap
// (nearest), 4 (bilinear, or trilinear on one level) or 8 (trilinear);
// taps of weight 0 are kept, as the hardware fetches them all. The weights
// sum to 1.
struct TexelFootprint {
  std::array<TexelTap, 8> taps{};
  int count = 0;
};

// The 2x2 bilinear taps of a single width x height texture (level 0), as
// bilinear addresses them: how blinn interpolates its gradients.
TexelFootprint bilinear_footprint(int width, int height, Vec2 uv, Edge edge);

// The level nearest to lambda, as described above, in [0, levels - 1].
int nearest_mip_level(double lambda, int levels);

// Throws InputError for an empty chain, a non-finite uv or a NaN lambda
// (+-infinity clamps).
TexelFootprint texel_footprint(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                               SamplerMode mode);

// The two blends of a footprint's texels.
Vec3 blend_vectors(const MipChain& chain, const TexelFootprint& footprint);
Angles blend_angles(const MipChain& chain, const TexelFootprint& footprint);

// The angle-domain rule on its own: count texels' angles and weights
// (weights >= 0, not all 0; they need not sum to 1).
struct WeightedAngles {
  Angles angles;
  double weight = 0.0;
};
Angles blend_angles(const WeightedAngles* texels, std::size_t count,
                    double pole_epsilon = kPoleEpsilon);

// texel_footprint, then blend_vectors: a unit normal.
Vec3 sample_vector_domain(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                          SamplerMode mode);
// texel_footprint, then blend_angles: the normal as angles (from_angles gives
// the unit vector).
Angles sample_angle_domain(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                           SamplerMode mode);


}  // namespace bm::golden
