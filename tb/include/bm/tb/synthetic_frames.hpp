#pragma once
// Frames that no scene produces, in the host's boundary formats: directed
// corner cases and constrained-random words over every input field. They go
// through the same harness, scoreboard and TLM model as the scenes.
#include <cstdint>
#include <memory>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"

namespace bm::tb {

// The stream refers to the texture (and, for a filtering sampler, the mip
// chain), so they live together (not movable).
struct SyntheticFrame {
  model::AngularTexture texture;
  model::VectorMipChain mips;
  model::HostStream host;
  SyntheticFrame() = default;
  SyntheticFrame(const SyntheticFrame&) = delete;
  SyntheticFrame& operator=(const SyntheticFrame&) = delete;
};

// Zero and full-scale vectors, lights grazing and behind the surface, l and
// h on the poles (theta 0 and pi, and zero x, y with the smallest z either
// side) and across the phi wrap (-x, with y just either side of 0, and just
// below +pi), frames whose rows add up past full scale (L1 and L2
// saturate) and frames of rows 1/2 (L1's dot products of the smallest
// vectors are ties, decided by the vertex rounding), corner barycentrics (each vertex, w1 + w2 = 2, which clamps
// w0), the extreme texels (theta 0 and full, phi most negative and most
// positive, and normals near the tangent plane at phi = +-pi/2, where a
// one-LSB error of a light's phi near +-pi moves the code), and the full
// range of the material weights; every light and
// frame with every fragment corner. With a filtering sampler the texels are
// a 4 x 2 vector mip chain (3 levels, clamped edges) of extreme components
// (full scale either way, zero, opposite texels that cancel), read at the
// corners of u, v (0, 1/2 a texel, the edges, exactly 1) and lambda (0, the
// ties, the last level).
std::unique_ptr<SyntheticFrame> corner_frame(const model::Params& p, double shininess);

// `triangles` triangles of 1 to 16 fragments; every field uniform over its
// whole range from the seed (frames and vectors of any length, weights in
// [0, 2], any texel of a random 61 x 47 texture), and state changes at random
// triangle boundaries (random materials, shininess in [1, 1024]). With a
// filtering sampler: a random 61 x 47 vector mip chain (6 levels, wrapped
// edges, any components) and u, v, lambda uniform over their ranges.
std::unique_ptr<SyntheticFrame> random_frame(const model::Params& p, double shininess,
                                             std::uint64_t seed, int triangles);

}  // namespace bm::tb
