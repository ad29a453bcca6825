#include "bm/model/angular_unit.hpp"

#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

FxAngles decode_texel(Texel texel, const Params& p) {
  const int a = p.angular_unit.angle_bits;
  return {texel.theta * (std::int64_t{1} << (a - 2 - p.host.texel_theta_bits)),
          texel.phi * (std::int64_t{1} << (a - p.host.texel_phi_bits))};
}

std::int64_t cosine_lookup(std::int64_t angle, const Params& p, const Tables& t) {
  const AngularUnitParams& a = p.angular_unit;
  const std::uint64_t u =
      static_cast<std::uint64_t>(angle) & ((std::uint64_t{1} << a.angle_bits) - 1);
  const int quadrant = static_cast<int>(u >> (a.angle_bits - 2));
  const std::uint64_t offset = u & ((std::uint64_t{1} << (a.angle_bits - 2)) - 1);
  const std::int64_t n = std::int64_t{1} << a.cos_addr_bits;
  std::int64_t k = static_cast<std::int64_t>(offset >> (a.angle_bits - 2 - a.cos_addr_bits));
  // Quadrants 1 and 3 read the table backwards (cos(pi/2 - r) = sin r);
  // midpoint sampling makes the mirrored bucket exactly n - 1 - k.
  if (quadrant & 1) k = n - 1 - k;
  const std::int64_t e = t.cos[static_cast<std::size_t>(k)];
  return (quadrant == 1 || quadrant == 2) ? -e : e;
}

std::int64_t angular_dot(FxAngles n, FxAngles v, const Params& p, const Tables& t,
                         bool* saturated) {
  const AngularUnitParams& a = p.angular_unit;
  const int bits = a.angle_bits;
  const std::int64_t c_dphi = cosine_lookup(wrap_angle(n.phi - v.phi, bits), p, t);
  const std::int64_t c_minus = cosine_lookup(wrap_angle(n.theta - v.theta, bits), p, t);
  const std::int64_t c_plus = cosine_lookup(wrap_angle(n.theta + v.theta, bits), p, t);
  const std::int64_t one = std::int64_t{1} << a.cos_entry_bits;
  // Exact: 2 cos_entry_bits fraction bits, and the halving folds into the shift.
  const std::int64_t twice = (one + c_dphi) * c_minus + (one - c_dphi) * c_plus;
  const std::int64_t rounded =
      align_fraction(twice, 2 * a.cos_entry_bits + 1, a.shade_frac_bits, a.shade_rounding);
  // Saturated to s2.(shade_frac_bits): fit() on that format without its
  // format check (the widths are validated with the parameter set; A3 runs
  // this twice per fragment).
  const std::int64_t hi = (std::int64_t{1} << (a.shade_frac_bits + 1)) - 1;
  const std::int64_t lo = -hi - 1;
  if (rounded >= lo && rounded <= hi) return rounded;
  if (saturated) *saturated = true;
  return rounded < lo ? lo : hi;
}

std::int64_t specular_power(std::int64_t c, const Params& p, const Tables& t) {
  const AngularUnitParams& a = p.angular_unit;
  const std::int64_t one = std::int64_t{1} << a.shade_frac_bits;
  const std::int64_t x = c < 0 ? 0 : (c > one ? one : c);
  const int low = a.shade_frac_bits - a.spec_addr_bits;
  const std::int64_t k = x >> low;
  const std::int64_t f = x & ((std::int64_t{1} << low) - 1);
  const std::int64_t base = t.spec[static_cast<std::size_t>(k)];
  if (f == 0) return base;  // also the knot k = N at x = 1, which has no right neighbour
  const std::int64_t step = t.spec[static_cast<std::size_t>(k + 1)] - base;
  return base + shift_right_rounded(step * f, low, a.shade_rounding);
}

std::int64_t shade(FxAngles n, FxAngles l, FxAngles h, ShadeCoefficients k, const Params& p,
                   const Tables& t, bool* dot_saturated, bool* clipped) {
  const AngularUnitParams& a = p.angular_unit;
  const int s = a.shade_frac_bits;
  const int q = p.host.coef_frac_bits;
  const std::int64_t diffuse = std::max<std::int64_t>(0, angular_dot(n, l, p, t, dot_saturated));
  std::int64_t intensity = align_fraction(k.ambient, q, s, a.shade_rounding) + diffuse;
  if (k.specular != 0) {
    const std::int64_t power = specular_power(angular_dot(n, h, p, t, dot_saturated), p, t);
    intensity += align_fraction(k.specular * power, q + a.spec_entry_bits - 1, s, a.shade_rounding);
  }
  const std::int64_t max_code = (std::int64_t{1} << a.output_bits) - 1;
  const std::int64_t code = shift_right_rounded(intensity * max_code, s, a.output_rounding);
  // Saturated to u(output_bits).0, as fit() on that (validated) format.
  if (code >= 0 && code <= max_code) return code;
  if (clipped) *clipped = true;
  return code < 0 ? 0 : max_code;
}

}  // namespace bm::model
