#pragma once
// Mip chains of normal maps and the level of detail that picks a level.
//
// The texture unit fetches normals (as angles), so the chain is one of
// normals: each level is built from the one above it by a box filter whose
// texel vectors are averaged as unit vectors and renormalized. The mean of
// the unit vectors is the mean direction of the surface beneath the texel;
// it is shorter than 1 wherever the normals differ, and a level must hold
// unit normals like level 0, hence the renormalization.
//
// Level sizes follow OpenGL's rule for any size, power of two or not: level
// k + 1 is max(1, floor(size_k / 2)) in each axis independently, down to
// 1x1, so a W x H map has 1 + floor(log2(max(W, H))) levels. Texel i of a
// level of width w' covers u in [i / w', (i + 1) / w'), the same interval as
// texel_of addresses (render.hpp); in the w texels of the level above it
// covers [i w / w', (i + 1) w / w'). The box is exactly that footprint: every
// texel above contributes by the length of its overlap (times the same in
// the other axis). For an even size that is the 2x2 box; for an odd one the
// footprint is 2 + 1 / w' texels wide and its end texels count in part (5 ->
// 2: weights 1, 1, 1/2 and 1/2, 1, 1), so no texel is dropped and the chain
// stays centred; a size of 1 stays 1 and its texels are averaged along the
// other axis only. The weights are exact integer ratios.
#include <vector>

#include "bm/golden/normal_map.hpp"
#include "bm/golden/raster.hpp"

namespace bm::golden {

// levels[0] is the map itself, unchanged; levels.back() is 1x1.
struct MipChain {
  std::vector<NormalMap> levels;

  int count() const { return static_cast<int>(levels.size()); }
  const NormalMap& level(int k) const { return levels.at(static_cast<std::size_t>(k)); }
};

// 1 + floor(log2(max(width, height))). Throws InputError unless both are at
// least 1.
int mip_level_count(int width, int height);

// The size of a level below one of size `size`: max(1, floor(size / 2)).
int next_mip_size(int size);

// Taken by value so that a large map moves into level 0 instead of being
// copied. Throws InputError, naming the problem, for an empty map, a texel
// that is not finite or has zero length (named by its column and row), or
// a texel of a lower level whose footprint's normals cancel out (named by
// level, column and row).
MipChain build_mip_chain(NormalMap base);

// The level of detail of a pixel quad, as the OpenGL 4.6 specification
// ("scale factor and level of detail") and Vulkan's (the isotropic
// level-of-detail operation) define it for a texture of width x height texels:
//   rho = max(|(du/dx W, dv/dx H)|, |(du/dy W, dv/dy H)|),  lambda = log2(rho),
// with Euclidean lengths: the larger of the texel distances that one pixel
// step across and one pixel step down the quad cover. The sign of v does not
// matter. -infinity for rho = 0 (a magnified constant), which the sampler
// clamps to level 0. Throws InputError for a non-positive size or
// non-finite derivatives.
double level_of_detail(const UvDerivatives& d, int width, int height);

}  // namespace bm::golden
