#pragma once
// The light unit (Peercy, Airey and Cabral 1997) bit for bit: L1 rotates l
// and h into each vertex's tangent frame, L2 interpolates them across the
// triangle, and an optional stage renormalizes the result. Formats, rounding
// and saturation of every step are in DATAPATH.md.
#include <array>
#include <cstdint>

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

// L2: sum_k w_k v_k. In: s2.(vertex_bits-2) vectors, u1.(bary_frac_bits)
// weights. Out: s2.(interp_bits-2), interp_rounding, saturated.
FxVec3 interpolate(const std::array<FxVec3, 3>& v, const std::array<std::int64_t, 3>& w,
                   const Params& p, bool* saturated);

// Renormalization of an interpolated vector (s2.(interp_bits-2) in and out):
// off returns v; table multiplies by a table 1/sqrt; newton refines the table
// value with one Newton-Raphson step. A zero vector is returned unchanged.
FxVec3 renormalize(FxVec3 v, const Params& p, const Tables& t, bool* saturated);

// L2 in the angle domain (Ikedo and Ohbuchi): theta interpolated directly,
// phi as phi_0 plus the weighted shortest arcs from phi_0, wrapped.
FxAngles interpolate_angles(const std::array<FxAngles, 3>& a, const std::array<std::int64_t, 3>& w,
                            const Params& p);

}  // namespace bm::model
