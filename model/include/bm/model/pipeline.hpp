#pragma once
// The datapath stages composed in pipeline order, per triangle and per
// fragment. Every implementation with timing (the TLM model) calls these, so
// the arithmetic exists once.
//   vector domain: L1 (per vertex) -> L2 -> renormalize -> A1 -> A3
//   angle domain:  L1 -> A1 (per vertex) -> L2 on angles -> A3
#include <array>
#include <cstddef>
#include <cstdint>

#include "bm/model/angular_unit.hpp"
#include "bm/model/host_interface.hpp"
#include "bm/model/params.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

// Saturation and clipping events by stage: the datapath saturates as
// specified and never wraps, and these counts make every event visible.
struct DatapathCounters {
  std::int64_t triangles = 0;
  std::int64_t fragments = 0;
  std::int64_t l1_saturated = 0;
  std::int64_t l2_saturated = 0;
  std::int64_t renorm_saturated = 0;
  std::int64_t a3_saturated = 0;
  std::int64_t output_clipped = 0;
};

// What L1 leaves for a triangle: l' and h' per vertex (vector domain), or
// their angles (angle domain).
struct TriangleState {
  std::array<FxVec3, 3> l{};
  std::array<FxVec3, 3> h{};
  std::array<FxAngles, 3> l_angles{};
  std::array<FxAngles, 3> h_angles{};
};

TriangleState setup_triangle(const std::array<VertexWord, 3>& v, const Params& p, const Tables& t,
                             DatapathCounters& c);

// What L2 (and renormalization) leaves for one fragment: l' and h' as
// vectors (vector domain), or already as angles (angle domain).
struct LightVectors {
  FxVec3 l;
  FxVec3 h;
  FxVec3 l_interpolated;  // l' after L2, before renormalization (vector domain)
  FxAngles l_angles;      // angle domain
  FxAngles h_angles;
};
LightVectors l2_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p,
                         const Tables& t, DatapathCounters& c);
// The same into `out`: a caller that keeps the vectors in place (the TLM's
// token) does not copy them out of a temporary just written.
void l2_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p, const Tables& t,
                 DatapathCounters& c, LightVectors& out);

// A1 for one fragment: the angles of l' and h' (a pass-through in the angle
// domain, where A1 ran per vertex).
struct LightAngles {
  FxAngles l;
  FxAngles h;
  FxVec3 l_vector;  // l' after L2, before renormalization (vector domain only)
};
LightAngles a1_fragment(const LightVectors& v, const Params& p, const Tables& t);
// a1_fragment of *v[0], ..., *v[n-1] into *out[0], ..., *out[n-1], bit for
// bit, the CORDICs of several fragments side by side (vectors_to_angles).
void a1_fragments(const LightVectors* const* v, std::size_t n, const Params& p, const Tables& t,
                  LightAngles* const* out);

// L2 then A1.
LightAngles light_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p,
                           const Tables& t, DatapathCounters& c);

// A2 + A3: the output code of one fragment.
std::int64_t shade_fragment(const LightAngles& light, Texel texel, ShadeCoefficients k,
                            const Params& p, const Tables& t, DatapathCounters& c);
// The same from the texel's angles (the filtering A2's blend).
std::int64_t shade_fragment(const LightAngles& light, FxAngles texel, ShadeCoefficients k,
                            const Params& p, const Tables& t, DatapathCounters& c);

}  // namespace bm::model
