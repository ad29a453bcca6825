#include "bm/model/texel_filter.hpp"

#include <cmath>
#include <string>

#include "bm/golden/error.hpp"
#include "bm/model/cordic.hpp"

namespace bm::model {

namespace {

// A tap's index resolved by the edge mode, as golden's texel_of resolves it
// (the indices are small integers, exact in double).
int resolve(std::int64_t k, int n, golden::Edge edge) {
  return golden::resolve_texel_index(static_cast<double>(k), n, edge);
}

// The 2x2 taps of one level, each bilinear weight times level_weight.
void add_level(const VectorTexture& level, int index, const FilterCoords& c, golden::Edge edge,
               std::int64_t level_weight, const FilterFormat& f, FixedFootprint& out) {
  const int u_bits = f.uv_frac_bits;
  const std::int64_t one = std::int64_t{1} << u_bits;
  // s = u W_L - 1/2 and t = v H_L - 1/2, exact with U fraction bits.
  const std::int64_t s = c.u * level.width - one / 2;
  const std::int64_t t = c.v * level.height - one / 2;
  const std::int64_t i0 = s >> u_bits, j0 = t >> u_bits;  // flooring shifts
  const std::int64_t a = s - (i0 << u_bits), b = t - (j0 << u_bits);
  const int columns[2] = {resolve(i0, level.width, edge), resolve(i0 + 1, level.width, edge)};
  const int rows[2] = {resolve(j0, level.height, edge), resolve(j0 + 1, level.height, edge)};
  const std::int64_t column_weights[2] = {one - a, a};
  const std::int64_t row_weights[2] = {one - b, b};
  for (int r = 0; r < 2; ++r) {
    for (int k = 0; k < 2; ++k) {
      out.taps[static_cast<std::size_t>(out.count++)] = {
          index, columns[k], rows[r], row_weights[r] * column_weights[k] * level_weight};
    }
  }
}

}  // namespace

FilterFormat filter_format(const Params& p) {
  return {p.host.texel_vector_bits, p.host.uv_frac_bits, p.host.lod_frac_bits};
}

void validate(const FilterFormat& f) {
  validate_filter_widths(f.vector_bits, f.uv_frac_bits, f.lod_frac_bits);
}

int blend_frac_bits(const FilterFormat& f) {
  return f.vector_bits - 1 + 2 * f.uv_frac_bits + f.lod_frac_bits;
}

VectorTexel quantize_vector_texel(golden::Vec3 n, const FilterFormat& f) {
  const double scale = std::ldexp(1.0, f.vector_bits - 1);
  const std::int64_t max = (std::int64_t{1} << (f.vector_bits - 1)) - 1;
  auto q = [&](double c) {
    return static_cast<std::int32_t>(round_convergent_saturated(c, scale, -max, max));
  };
  return {q(n.x), q(n.y), q(n.z)};
}

VectorMipChain quantize_mip_chain(const golden::MipChain& chain, const FilterFormat& f) {
  validate(f);
  VectorMipChain out;
  for (const golden::NormalMap& level : chain.levels) {
    VectorTexture t(level.width, level.height);
    for (std::size_t k = 0; k < level.data.size(); ++k) {
      t.data[k] = quantize_vector_texel(level.data[k], f);
    }
    out.levels.push_back(std::move(t));
  }
  return out;
}

VectorMipChain texel_mip_chain(const golden::BumpTexture& bump, const Params& p) {
  return quantize_mip_chain(
      golden::build_mip_chain(golden::normal_map_from_gradients(bump.gradients)), filter_format(p));
}

FilterCoords quantize_filter_coords(golden::Vec2 uv, double lambda, golden::Edge edge, int levels,
                                    const FilterFormat& f) {
  validate(f);
  if (!(std::isfinite(uv.x) && std::isfinite(uv.y))) {
    throw golden::InputError("texture coordinate must be finite");
  }
  if (levels < 1) throw golden::InputError("a mip chain has at least one level");
  const double scale = std::ldexp(1.0, f.uv_frac_bits);
  const std::int64_t one = std::int64_t{1} << f.uv_frac_bits;
  auto coordinate = [&](double x) {
    if (edge == golden::Edge::kWrap) {
      const std::int64_t q = round_convergent_saturated(x - std::floor(x), scale, 0, one);
      return q == one ? 0 : q;
    }
    return round_convergent_saturated(x, scale, 0, one);
  };
  FilterCoords c;
  c.u = coordinate(uv.x);
  c.v = coordinate(1.0 - uv.y);
  const double top = static_cast<double>(levels - 1);
  const double clamped = std::isnan(lambda) ? 0.0 : (lambda < 0.0 ? 0.0 : std::fmin(lambda, top));
  const double lod_scale = std::ldexp(1.0, f.lod_frac_bits);
  c.lod = round_convergent_saturated(clamped, lod_scale, 0,
                                     static_cast<std::int64_t>(levels - 1) << f.lod_frac_bits);
  return c;
}

FixedFootprint fixed_footprint(const VectorMipChain& chain, const FilterCoords& c,
                               golden::Edge edge, golden::SamplerMode mode, const FilterFormat& f) {
  if (chain.levels.empty()) throw golden::InputError("filtering needs a mip chain with levels");
  if (mode == golden::SamplerMode::kNearest) {
    throw golden::InputError("the nearest sampler reads one angular texel, not a footprint");
  }
  const int last = static_cast<int>(chain.levels.size()) - 1;
  const int lb = f.lod_frac_bits;
  const std::int64_t whole = c.lod >> lb;
  const std::int64_t fraction = c.lod - (whole << lb);
  const std::int64_t one = std::int64_t{1} << lb;
  const std::int64_t half = lb > 0 ? one / 2 : 0;
  FixedFootprint out;
  if (mode == golden::SamplerMode::kBilinear) {
    // Nearest level: ties (a fraction of exactly 1/2) go to the finer one.
    int level = static_cast<int>(whole) + (lb > 0 && fraction > half ? 1 : 0);
    if (level > last) level = last;
    add_level(chain.levels[static_cast<std::size_t>(level)], level, c, edge, one, f, out);
    return out;
  }
  const int level = static_cast<int>(whole > last ? last : whole);
  if (fraction == 0 || level >= last) {
    add_level(chain.levels[static_cast<std::size_t>(level)], level, c, edge, one, f, out);
  } else {
    add_level(chain.levels[static_cast<std::size_t>(level)], level, c, edge, one - fraction, f,
              out);
    add_level(chain.levels[static_cast<std::size_t>(level + 1)], level + 1, c, edge, fraction, f,
              out);
  }
  return out;
}

FxVec3 blend_texels(const FixedFootprint& footprint, const std::array<VectorTexel, 8>& texels) {
  FxVec3 acc;
  for (int k = 0; k < footprint.count; ++k) {
    const std::int64_t w = footprint.taps[static_cast<std::size_t>(k)].weight;
    const VectorTexel& t = texels[static_cast<std::size_t>(k)];
    acc.x += w * t.x;
    acc.y += w * t.y;
    acc.z += w * t.z;
  }
  return acc;
}

FxVec3 blend_texels(const VectorMipChain& chain, const FixedFootprint& footprint) {
  std::array<VectorTexel, 8> texels{};
  for (int k = 0; k < footprint.count; ++k) {
    const FixedTap& tap = footprint.taps[static_cast<std::size_t>(k)];
    texels[static_cast<std::size_t>(k)] =
        chain.levels[static_cast<std::size_t>(tap.level)].at(tap.i, tap.j);
  }
  return blend_texels(footprint, texels);
}

std::uint64_t pack_vector_texel(VectorTexel t, int vector_bits) {
  const std::uint64_t mask = (std::uint64_t{1} << vector_bits) - 1;
  return (static_cast<std::uint64_t>(t.x) & mask) |
         ((static_cast<std::uint64_t>(t.y) & mask) << vector_bits) |
         ((static_cast<std::uint64_t>(t.z) & mask) << (2 * vector_bits));
}

VectorTexel unpack_vector_texel(std::uint64_t word, int vector_bits) {
  const std::uint64_t mask = (std::uint64_t{1} << vector_bits) - 1;
  const std::uint64_t sign = std::uint64_t{1} << (vector_bits - 1);
  auto field = [&](int k) {
    const std::uint64_t v = (word >> (k * vector_bits)) & mask;
    return static_cast<std::int32_t>(static_cast<std::int64_t>(v ^ sign) -
                                     static_cast<std::int64_t>(sign));
  };
  return {field(0), field(1), field(2)};
}

FxAngles filtered_texel_angles(const VectorMipChain& chain, const FilterCoords& c,
                               golden::Edge edge, const Params& p, const Tables& t) {
  const FilterFormat f = filter_format(p);
  return vector_to_angles(
      blend_texels(chain, fixed_footprint(chain, c, edge, p.angular_unit.sampler, f)),
      blend_frac_bits(f), p, t);
}

}  // namespace bm::model
