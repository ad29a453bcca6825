#include "bm/golden/sampler.hpp"

#include <algorithm>
#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/render.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// Appends the 2x2 bilinear taps of `level`, each weight times `scale`.
void add_bilinear(int width, int height, int level, Vec2 uv, Edge edge, double scale,
                  TexelFootprint& out) {
  const double s = uv.x * width - 0.5;
  const double t = (1.0 - uv.y) * height - 0.5;
  const double i0 = std::floor(s), j0 = std::floor(t);
  const double a = s - i0, b = t - j0;
  const int columns[2] = {resolve_texel_index(i0, width, edge),
                          resolve_texel_index(i0 + 1.0, width, edge)};
  const int rows[2] = {resolve_texel_index(j0, height, edge),
                       resolve_texel_index(j0 + 1.0, height, edge)};
  const double column_weights[2] = {1.0 - a, a};
  const double row_weights[2] = {1.0 - b, b};
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      out.taps[static_cast<std::size_t>(out.count++)] = {
          level, columns[c], rows[r], scale * row_weights[r] * column_weights[c]};
    }
  }
}

void add_bilinear(const MipChain& chain, int level, Vec2 uv, Edge edge, double scale,
                  TexelFootprint& out) {
  const NormalMap& map = chain.level(level);
  add_bilinear(map.width, map.height, level, uv, edge, scale, out);
}

// An azimuth brought into [-pi, pi]; one already there is left exactly as
// it is (atan2's -pi included).
double wrap_azimuth(double phi) {
  return (phi > kPi || phi < -kPi) ? std::remainder(phi, kTwoPi) : phi;
}

// The azimuth of `phi` seen from `reference`: the offset to the same
// direction, in (-pi, pi].
double azimuth_offset(double phi, double reference) {
  const double d = std::remainder(phi - reference, kTwoPi);
  return d <= -kPi ? d + kTwoPi : d;
}

bool at_pole(double theta, double epsilon) { return theta <= epsilon || theta >= kPi - epsilon; }

}  // namespace

TexelFootprint bilinear_footprint(int width, int height, Vec2 uv, Edge edge) {
  if (width < 1 || height < 1) throw InputError("a texture has at least one texel");
  if (!(std::isfinite(uv.x) && std::isfinite(uv.y))) {
    throw InputError("texture coordinate must be finite");
  }
  TexelFootprint out;
  add_bilinear(width, height, 0, uv, edge, 1.0, out);
  return out;
}

int nearest_mip_level(double lambda, int levels) {
  if (levels < 1) throw InputError("a mip chain has at least one level");
  if (!(lambda > 0.5)) return 0;  // NaN too; texel_footprint rejects it first
  const double level = std::ceil(lambda + 0.5) - 1.0;
  return level >= levels - 1 ? levels - 1 : static_cast<int>(level);
}

TexelFootprint texel_footprint(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                               SamplerMode mode) {
  if (chain.levels.empty()) throw InputError("sampling needs a mip chain with levels");
  if (!(std::isfinite(uv.x) && std::isfinite(uv.y))) {
    throw InputError("texture coordinate must be finite");
  }
  if (std::isnan(lambda)) throw InputError("level of detail must not be NaN");
  const int levels = chain.count();
  const double clamped = std::clamp(lambda, 0.0, static_cast<double>(levels - 1));
  TexelFootprint out;
  switch (mode) {
    case SamplerMode::kNearest: {
      const int level = nearest_mip_level(clamped, levels);
      const NormalMap& map = chain.level(level);
      TexelTap& tap = out.taps[0];
      tap.level = level;
      tap.weight = 1.0;
      texel_of(uv, map.width, map.height, edge, tap.i, tap.j);
      out.count = 1;
      break;
    }
    case SamplerMode::kBilinear:
      add_bilinear(chain, nearest_mip_level(clamped, levels), uv, edge, 1.0, out);
      break;
    case SamplerMode::kTrilinear: {
      const double fine = std::floor(clamped);
      const double f = clamped - fine;
      const int level = static_cast<int>(fine);
      if (f == 0.0 || level >= levels - 1) {
        add_bilinear(chain, level, uv, edge, 1.0, out);
      } else {
        add_bilinear(chain, level, uv, edge, 1.0 - f, out);
        add_bilinear(chain, level + 1, uv, edge, f, out);
      }
      break;
    }
  }
  return out;
}

Vec3 blend_vectors(const MipChain& chain, const TexelFootprint& footprint) {
  if (footprint.count < 1) throw InputError("a footprint to blend has at least one texel");
  auto texel = [&](const TexelTap& t) { return chain.level(t.level).at(t.i, t.j); };
  const auto taps = footprint.taps.begin();
  if (footprint.count == 1) return texel(taps[0]);
  Vec3 sum;
  const TexelTap* heaviest = &taps[0];
  for (int k = 0; k < footprint.count; ++k) {
    sum = sum + taps[k].weight * texel(taps[k]);
    if (taps[k].weight > heaviest->weight) heaviest = &taps[k];
  }
  if (length(sum) < tol::kZeroLength) return normalize(texel(*heaviest));
  return normalize(sum);
}

Angles blend_angles(const WeightedAngles* texels, std::size_t count, double pole_epsilon) {
  double total = 0.0, theta = 0.0, voting = 0.0;
  const WeightedAngles* reference = nullptr;
  for (std::size_t k = 0; k < count; ++k) {
    const WeightedAngles& t = texels[k];
    if (!(t.weight >= 0.0) || !std::isfinite(t.weight)) {
      throw InputError("blend weights must be finite and not negative");
    }
    total += t.weight;
    theta += t.weight * t.angles.theta;
    if (t.weight > 0.0 && !at_pole(t.angles.theta, pole_epsilon)) {
      voting += t.weight;
      if (reference == nullptr || t.weight > reference->weight) reference = &t;
    }
  }
  if (!(total > 0.0)) throw InputError("blend weights must not all be 0");
  Angles out;
  out.theta = theta / total;
  if (reference == nullptr) return out;  // every texel at a pole: phi = 0
  double offset = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const WeightedAngles& t = texels[k];
    if (t.weight > 0.0 && !at_pole(t.angles.theta, pole_epsilon)) {
      offset += t.weight * azimuth_offset(t.angles.phi, reference->angles.phi);
    }
  }
  out.phi = wrap_azimuth(reference->angles.phi + offset / voting);
  return out;
}

Angles blend_angles(const MipChain& chain, const TexelFootprint& footprint) {
  if (footprint.count < 1) throw InputError("a footprint to blend has at least one texel");
  std::array<WeightedAngles, 8> texels{};
  for (int k = 0; k < footprint.count; ++k) {
    const TexelTap& t = footprint.taps[static_cast<std::size_t>(k)];
    texels[static_cast<std::size_t>(k)] = {to_angles(chain.level(t.level).at(t.i, t.j)), t.weight};
  }
  return blend_angles(texels.data(), static_cast<std::size_t>(footprint.count));
}

Vec3 sample_vector_domain(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                          SamplerMode mode) {
  return blend_vectors(chain, texel_footprint(chain, uv, lambda, edge, mode));
}

Angles sample_angle_domain(const MipChain& chain, Vec2 uv, double lambda, Edge edge,
                           SamplerMode mode) {
  return blend_angles(chain, texel_footprint(chain, uv, lambda, edge, mode));
}

}  // namespace bm::golden
