#pragma once
// The hardware boundary. The host and rasterizer (C++, float) hand the
// modelled hardware, per vertex, the tangent frame and the world light and
// half vectors; per fragment, two barycentric weights and the texel address;
// per texel of the bump texture, the perturbed normal as angles; per draw,
// the material weights. These functions are the host's quantization to the
// boundary formats: round to nearest (convergent), saturating.
#include <array>
#include <cstdint>

#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/gradient_source.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/model/angular_texture.hpp"
#include "bm/model/angular_unit.hpp"
#include "bm/model/fx_vec.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

struct VertexWord {
  FxFrame frame;  // s2.(frame_bits - 2)
  FxVec3 l;       // s2.(vector_bits - 2)
  FxVec3 h;
};

// The fragment word's filtering fields (DATAPATH.md 5a): u and v as u0.U
// (v already flipped: 1 - v, rows counted from the top), lambda as u4.Lambda.
struct FilterCoords {
  std::int64_t u = 0;
  std::int64_t v = 0;
  std::int64_t lod = 0;
};

struct FragmentWord {
  std::int64_t w1 = 0;  // u1.(bary_frac_bits)
  std::int64_t w2 = 0;
  int texel_i = 0;  // texture address: column and row (nearest)
  int texel_j = 0;
  FilterCoords filter;  // bilinear and trilinear
};

// round(value * scale) to the nearest integer, ties to even, clamped to
// [lo, hi]: every host quantization. The host quantizes every vertex and two
// weights per fragment, so this skips the general from_double: scaling by
// scale = 2^frac_bits is exact in double, ties go to even as in from_double's
// convergent mode, and the saturation is a clamp to the format's range.
// Finite inputs only (the golden layer guarantees them).
std::int64_t round_convergent_saturated(double value, double scale, std::int64_t lo,
                                        std::int64_t hi);

VertexWord quantize_vertex(const golden::VertexInput& v, const Params& p);
FragmentWord quantize_fragment(const std::array<double, 3>& weights, int texel_i, int texel_j,
                               const Params& p);
// theta code = round(theta / (pi/2) 2^T) saturated to 2^T - 1; phi code =
// round(phi / (2 pi) 2^P) wrapped; from the unit tangent-space normal.
Texel quantize_texel(golden::Vec3 normal, const Params& p);
// Every texel's code, from the tangent-space normal of its gradient (eq. 2),
// on one thread per core (row blocks; a 4096x4096 map is 16.8 million
// texels), as words of texel_word_format(p). The result does not depend on
// the number of threads.
AngularTexture quantize_texture(const golden::GradientMap& gradients, const Params& p);
// The same texels from a source's rows, a block of rows per thread at a
// time: beside the texture, only those blocks' gradients are held. The first
// failing block (in row order) is the one whose exception is rethrown.
AngularTexture quantize_texture(const golden::GradientSource& gradients, const Params& p);
ShadeCoefficients quantize_material(const golden::Material& m, const Params& p);

// The value a code stands for, for error metrics.
double texel_theta_radians(const Texel& t, const Params& p);
double texel_phi_radians(const Texel& t, const Params& p);

}  // namespace bm::model
