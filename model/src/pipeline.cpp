#include "bm/model/pipeline.hpp"

#include <algorithm>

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

void l2_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p, const Tables& t,
                 DatapathCounters& c, LightVectors& out) {
  const std::array<std::int64_t, 3> w{first_weight(f.w1, f.w2, p), f.w1, f.w2};
  ++c.fragments;
  if (p.light_unit.domain == Domain::kAngle) {
    out = {
        {}, {}, {}, interpolate_angles(tri.l_angles, w, p), interpolate_angles(tri.h_angles, w, p)};
    return;
  }
  bool sat = false;
  const FxVec3 l = interpolate(tri.l, w, p, &sat);
  const FxVec3 h = interpolate(tri.h, w, p, &sat);
  c.l2_saturated += sat;
  if (p.light_unit.renormalize == Renormalize::kOff) {  // the common case
    out = {l, h, l, {}, {}};
    return;
  }
  bool renorm_sat = false;
  const FxVec3 l_unit = renormalize(l, p, t, &renorm_sat);
  const FxVec3 h_unit = renormalize(h, p, t, &renorm_sat);
  c.renorm_saturated += renorm_sat;
  out = {l_unit, h_unit, l, {}, {}};
}

LightVectors l2_fragment(const TriangleState& tri, const FragmentWord& f, const Params& p,
                         const Tables& t, DatapathCounters& c) {
  LightVectors out;
  l2_fragment(tri, f, p, t, c, out);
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

void a1_fragments(const LightVectors* const* v, std::size_t n, const Params& p, const Tables& t,
                  LightAngles* const* out) {
  if (p.light_unit.domain == Domain::kAngle) {
    for (std::size_t k = 0; k < n; ++k) *out[k] = a1_fragment(*v[k], p, t);
    return;
  }
  const int frac = p.light_unit.interp_bits - 2;
  constexpr std::size_t kFragments = kVectorGroup / 2;  // l' and h' each
  for (std::size_t first = 0; first < n; first += kFragments) {
    const std::size_t count = std::min(kFragments, n - first);
    std::array<const FxVec3*, kVectorGroup> vectors;
    std::array<FxAngles*, kVectorGroup> angles;
    for (std::size_t k = 0; k < count; ++k) {
      const LightVectors& in = *v[first + k];
      LightAngles& o = *out[first + k];
      vectors[2 * k] = &in.l;
      vectors[2 * k + 1] = &in.h;
      angles[2 * k] = &o.l;
      angles[2 * k + 1] = &o.h;
      o.l_vector = in.l_interpolated;
    }
    vectors_to_angles(vectors.data(), 2 * count, frac, p, t, angles.data());
  }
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
