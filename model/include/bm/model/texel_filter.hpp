#pragma once
// The filtering A2 of DATAPATH.md section 5a, bit for bit: texels held as
// vectors, the host's fragment word (u, v, lambda), the level and tap
// selection with fixed-point weights, and the exact blend that A1's CORDIC
// (vector_to_angles) turns into the texel's angles. The float counterpart is
// golden's sampler (sampler.hpp, vector domain), which this follows tap for
// tap.
#include <array>
#include <cstdint>
#include <vector>

#include "bm/golden/mip.hpp"
#include "bm/golden/render.hpp"
#include "bm/golden/sampler.hpp"
#include "bm/model/fx_vec.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

// The widths of section 5a: V (host.texel_vector_bits), U
// (host.uv_frac_bits) and Lambda (host.lod_frac_bits).
struct FilterFormat {
  int vector_bits = 8;
  int uv_frac_bits = 16;
  int lod_frac_bits = 4;
};

// The widths of a parameter set.
FilterFormat filter_format(const Params& p);

// Throws ParamError naming the width (validate_filter_widths, params.hpp):
// V in [4, 16], U in [4, 24], Lambda in [0, 8], and the blend's fraction
// bits V - 1 + 2U + Lambda at most 52, so that the blend (with its sign and
// 3 integer bits) fits 64 bits.
void validate(const FilterFormat& f);

// The blend's fraction bits: V - 1 + 2U + Lambda.
int blend_frac_bits(const FilterFormat& f);

// A texel as three s1.(V-1) components.
struct VectorTexel {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
};
using VectorTexture = golden::Grid<VectorTexel>;

struct VectorMipChain {
  std::vector<VectorTexture> levels;  // level 0 first
};

// Each component round(c 2^(V-1)), convergent, saturated to
// +-(2^(V-1) - 1) (a unit component of 1 saturates one LSB short).
VectorTexel quantize_vector_texel(golden::Vec3 n, const FilterFormat& f);
// Every level of golden's float chain, quantized.
VectorMipChain quantize_mip_chain(const golden::MipChain& chain, const FilterFormat& f);
// The host's conversion of a bump map: golden's chain of its normals (eq. 2
// of each gradient), quantized with the parameter set's widths.
VectorMipChain texel_mip_chain(const golden::BumpTexture& bump, const Params& p);

// The host's quantization (section 5a): wrap takes the fractional parts
// (a value that rounds to 1 becomes 0), clamp clamps to [0, 1]; lambda is
// clamped to [0, levels - 1] (a NaN or -infinity from a degenerate quad is
// 0). Throws InputError for a non-finite uv.
FilterCoords quantize_filter_coords(golden::Vec2 uv, double lambda, golden::Edge edge,
                                    int levels, const FilterFormat& f);

// One texel read: level, column, row (resolved by the edge mode) and its
// weight, the tap's bilinear weight (u1.2U) times its level's (u1.Lambda):
// 2U + Lambda fraction bits; a footprint's weights sum to 2^(2U + Lambda).
struct FixedTap {
  int level = 0;
  int i = 0;
  int j = 0;
  std::int64_t weight = 0;
};
struct FixedFootprint {
  std::array<FixedTap, 8> taps{};
  int count = 0;
};

// The taps of section 5a for a bilinear or trilinear sampler, in golden's
// footprint order. Throws InputError for nearest (not a filter) or an empty
// chain.
FixedFootprint fixed_footprint(const VectorMipChain& chain, const FilterCoords& c,
                               golden::Edge edge, golden::SamplerMode mode, const FilterFormat& f);

// Sum of weight x texel per component, exact, with blend_frac_bits(f)
// fraction bits: the input of vector_to_angles.
FxVec3 blend_texels(const VectorMipChain& chain, const FixedFootprint& footprint);
// The same from the footprint's texels as fetched, texels[k] for tap k.
FxVec3 blend_texels(const FixedFootprint& footprint, const std::array<VectorTexel, 8>& texels);

// The texel word in memory: x | y << V | z << 2V, each component V bits of
// two's complement (DATAPATH.md 5a), and back (sign-extended).
std::uint64_t pack_vector_texel(VectorTexel t, int vector_bits);
VectorTexel unpack_vector_texel(std::uint64_t word, int vector_bits);

// The whole filtering A2 for one fragment: footprint, blend, and A1's
// vector_to_angles of the blend, the texel's angles for A3.
FxAngles filtered_texel_angles(const VectorMipChain& chain, const FilterCoords& c,
                               golden::Edge edge, const Params& p, const Tables& t);

}  // namespace bm::model
