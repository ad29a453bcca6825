#pragma once
// The angular-form unit (Kugler 1998; Sung Kim, Lee and Park 2001; Ikedo and
// Ohbuchi 2001): A2 decodes the bump texel, A3 computes
//   n'.v = cos th_n cos th_v + sin th_n sin th_v cos(ph_n - ph_v)
//        = ((1 + cos dph) cos(th_n - th_v) + (1 - cos dph) cos(th_n + th_v)) / 2
// for v = l and v = h from one quarter-wave cosine table, raises n'.h to the
// shininess through a power table, and forms the output intensity. No
// vector is normalized. Formats are in DATAPATH.md.
#include <cstdint>

#include "bm/model/fx_vec.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

// A bump texel: theta_n as a code of texel_theta_bits over [0, pi/2), phi_n
// as a signed binary angle of texel_phi_bits.
struct Texel {
  std::int64_t theta = 0;
  std::int64_t phi = 0;
};

// Ambient and specular weights, u1.(coef_frac_bits).
struct ShadeCoefficients {
  std::int64_t ambient = 0;
  std::int64_t specular = 0;
};

// A2: the texel's angles in angle_bits binary angles (left shifts, exact).
FxAngles decode_texel(Texel texel, const Params& p);

// cos of a binary angle from the quarter-wave table, s1.(cos_entry_bits).
std::int64_t cosine_lookup(std::int64_t angle, const Params& p, const Tables& t);

// n'.v from the angles, s2.(shade_frac_bits), shade_rounding, saturated.
std::int64_t angular_dot(FxAngles n, FxAngles v, const Params& p, const Tables& t, bool* saturated);

// max(0, c)^shininess for c in s2.(shade_frac_bits), from the power table
// with linear interpolation between knots; u1.(spec_entry_bits - 1).
std::int64_t specular_power(std::int64_t c, const Params& p, const Tables& t);

// The output code round((ambient + max(0, n'.l) + specular (n'.h)^s) (2^B - 1)),
// saturated to [0, 2^B - 1] with B = output_bits. *dot_saturated is set if a
// dot product saturated, *clipped if the intensity exceeded full scale.
std::int64_t shade(FxAngles n, FxAngles l, FxAngles h, ShadeCoefficients k, const Params& p,
                   const Tables& t, bool* dot_saturated, bool* clipped);

}  // namespace bm::model
