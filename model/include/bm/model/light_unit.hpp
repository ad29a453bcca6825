#pragma once
// The light unit (Peercy, Airey and Cabral 1997) bit for bit: L1 rotates l
// and h into each vertex's tangent frame, L2 interpolates them across the
// triangle, and an optional stage renormalizes the result. Formats, rounding
// and saturation of every step are in DATAPATH.md.
#include <array>
#include <cstdint>

#include "bm/model/fixed.hpp"
#include "bm/model/fx_vec.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

// L1: l' = M v. In: rows of M in s2.(frame_bits-2), v in s2.(vector_bits-2).
// Out: s2.(vertex_bits-2), vertex_rounding, saturated. *saturated is set if
// any component saturated.
FxVec3 rotate_into_frame(const FxFrame& m, FxVec3 v, const Params& p, bool* saturated);

// w0 = max(0, 1 - w1 - w2) in u1.(bary_frac_bits), so the weights sum to one
// exactly whatever the host rounded.
std::int64_t first_weight(std::int64_t w1, std::int64_t w2, const Params& p);

namespace detail {
// Narrowing of an exact intermediate with `from_frac` fraction bits to the
// signed format s2.(bits-2): rounded right shift, then saturation.
// (fit() with Overflow::kSaturate on Format{bits, 2, true}, without its
// format check: the widths are validated with the parameter set, and this is
// the light unit's hot path.)
inline std::int64_t narrow(std::int64_t raw, int from_frac, int bits, Rounding r, bool* saturated) {
  const int to_frac = bits - 2;
  const std::int64_t shifted = align_fraction(raw, from_frac, to_frac, r);
  const std::int64_t hi = (std::int64_t{1} << (bits - 1)) - 1;
  const std::int64_t lo = -hi - 1;
  if (shifted >= lo && shifted <= hi) return shifted;
  if (saturated) *saturated = true;
  return shifted < lo ? lo : hi;
}

inline FxVec3 narrow(FxVec3 v, int from_frac, int bits, Rounding r, bool* saturated) {
  return {narrow(v.x, from_frac, bits, r, saturated), narrow(v.y, from_frac, bits, r, saturated),
          narrow(v.z, from_frac, bits, r, saturated)};
}
}  // namespace detail

// L2: sum_k w_k v_k. In: s2.(vertex_bits-2) vectors, u1.(bary_frac_bits)
// weights. Out: s2.(interp_bits-2), interp_rounding, saturated. Inline: L2
// calls it twice per fragment, and a call returns the vector through memory.
inline FxVec3 interpolate(const std::array<FxVec3, 3>& v, const std::array<std::int64_t, 3>& w,
                          const Params& p, bool* saturated) {
  FxVec3 acc;
  for (int k = 0; k < 3; ++k) {
    acc.x += w[k] * v[k].x;
    acc.y += w[k] * v[k].y;
    acc.z += w[k] * v[k].z;
  }
  const int frac = p.host.bary_frac_bits + (p.light_unit.vertex_bits - 2);
  return detail::narrow(acc, frac, p.light_unit.interp_bits, p.light_unit.interp_rounding,
                        saturated);
}

// Renormalization of an interpolated vector (s2.(interp_bits-2) in and out):
// off returns v; table multiplies by a table 1/sqrt; newton refines the table
// value with one Newton-Raphson step. A zero vector is returned unchanged.
FxVec3 renormalize(FxVec3 v, const Params& p, const Tables& t, bool* saturated);

// L2 in the angle domain (Ikedo and Ohbuchi): theta interpolated directly,
// phi as phi_0 plus the weighted shortest arcs from phi_0, wrapped.
FxAngles interpolate_angles(const std::array<FxAngles, 3>& a, const std::array<std::int64_t, 3>& w,
                            const Params& p);

}  // namespace bm::model
