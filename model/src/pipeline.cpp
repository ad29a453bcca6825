#include "bm/model/pipeline.hpp"

#include "bm/model/cordic.hpp"
#include "bm/model/light_unit.hpp"

namespace bm::model {

TriangleState setup_triangle(const std::array<VertexWord, 3>& v, const Params& p, const Tables& t,
                             DatapathCounters& c) {
  TriangleState s;
  for (int k = 0; k < 3; ++k) {
    bool sat = false;
    s.l[k] = rotate_into_frame(v[k].frame, v[k].l, p, &sat);
    s.h[k] = rotate_into_frame(v[k].frame, v[k].h, p, &sat);
    c.l1_saturated += sat;
    if (p.light_unit.domain == Domain::kAngle) {
      const int frac = p.light_unit.vertex_bits - 2;
      const std::array<FxAngles, 2> lh = vector_pair_to_angles(s.l[k], s.h[k], frac, p, t);
      s.l_angles[k] = lh[0];
      s.h_angles[k] = lh[1];
    }
  }
  ++c.triangles;
  return s;
}

LightVectors l2_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p,
                         const Tables& t, DatapathCounters& c) {
  const std::array<std::int64_t, 3> w{first_weight(f.w1, f.w2, p), f.w1, f.w2};
  ++c.fragments;
  LightVectors out;
  if (p.light_unit.domain == Domain::kAngle) {
    out.l_angles = interpolate_angles(tri.l_angles, w, p);
    out.h_angles = interpolate_angles(tri.h_angles, w, p);
    return out;
  }
  bool sat = false;
  out.l = interpolate(tri.l, w, p, &sat);
  out.h = interpolate(tri.h, w, p, &sat);
  c.l2_saturated += sat;
  out.l_interpolated = out.l;
  if (p.light_unit.renormalize == Renormalize::kOff) return out;  // the common case, no calls
  bool renorm_sat = false;
  out.l = renormalize(out.l, p, t, &renorm_sat);
  out.h = renormalize(out.h, p, t, &renorm_sat);
  c.renorm_saturated += renorm_sat;
  return out;
}

LightAngles a1_fragment(const LightVectors& v, const Params& p, const Tables& t) {
  LightAngles out;
  if (p.light_unit.domain == Domain::kAngle) {
    out.l = v.l_angles;
    out.h = v.h_angles;
    return out;
  }
  const int frac = p.light_unit.interp_bits - 2;
  const std::array<FxAngles, 2> lh = vector_pair_to_angles(v.l, v.h, frac, p, t);
  out.l = lh[0];
  out.h = lh[1];
  out.l_vector = v.l_interpolated;
  return out;
}

LightAngles light_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p,
                           const Tables& t, DatapathCounters& c) {
  return a1_fragment(l2_fragment(tri, f, p, t, c), p, t);
}

std::int64_t shade_fragment(const LightAngles& light, Texel texel, ShadeCoefficients k,
                            const Params& p, const Tables& t, DatapathCounters& c) {
  return shade_fragment(light, decode_texel(texel, p), k, p, t, c);
}

std::int64_t shade_fragment(const LightAngles& light, FxAngles texel, ShadeCoefficients k,
                            const Params& p, const Tables& t, DatapathCounters& c) {
  bool dot_sat = false, clipped = false;
  const std::int64_t code = shade(texel, light.l, light.h, k, p, t, &dot_sat, &clipped);
  c.a3_saturated += dot_sat;
  c.output_clipped += clipped;
  return code;
}

}  // namespace bm::model
