#include "bm/model/light_unit.hpp"

#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

namespace {

std::int64_t dot(FxVec3 a, FxVec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

int bit_length(std::uint64_t v) {
  int n = 0;
  while (v) {
    ++n;
    v >>= 1;
  }
  return n;
}

std::int64_t shift_left_or_right(std::int64_t v, int left) {
  return left >= 0 ? v * (std::int64_t{1} << left) : (v >> -left);
}

}  // namespace

FxVec3 rotate_into_frame(const FxFrame& m, FxVec3 v, const Params& p, bool* saturated) {
  const FxVec3 exact{dot(m.t, v), dot(m.b, v), dot(m.n, v)};
  const int frac = (p.host.frame_bits - 2) + (p.host.vector_bits - 2);
  return detail::narrow(exact, frac, p.light_unit.vertex_bits, p.light_unit.vertex_rounding,
                        saturated);
}

std::int64_t first_weight(std::int64_t w1, std::int64_t w2, const Params& p) {
  const std::int64_t one = std::int64_t{1} << p.host.bary_frac_bits;
  const std::int64_t w0 = one - w1 - w2;
  return w0 < 0 ? 0 : w0;
}

FxVec3 renormalize(FxVec3 v, const Params& p, const Tables& t, bool* saturated) {
  const LightUnitParams& l = p.light_unit;
  if (l.renormalize == Renormalize::kOff) return v;
  const int in_frac = l.interp_bits - 2;
  const std::int64_t q = dot(v, v);  // |v|^2 with 2 in_frac fraction bits
  if (q == 0) return v;
  // m = q 4^s in [1/4, 1), held with 2 in_frac fraction bits.
  const int e = 2 * in_frac - bit_length(static_cast<std::uint64_t>(q));
  const int s = e >= 0 ? e / 2 : -((1 - e) / 2);  // floor(e / 2)
  const std::int64_t m = shift_left_or_right(q, 2 * s);
  const int a = l.renorm_addr_bits;
  const std::int64_t index = (m >> (2 * in_frac - a)) - (std::int64_t{1} << (a - 2));
  const int ef = l.renorm_entry_bits - 2;  // fraction bits of 1/sqrt entries
  std::int64_t r = t.rsqrt[static_cast<std::size_t>(index)];
  if (l.renormalize == Renormalize::kNewton) {
    // y1 = y0 (3 - m y0^2) / 2, each product narrowed back to ef fraction bits.
    const std::int64_t m_e = align_fraction(m, 2 * in_frac, ef, l.renorm_rounding);
    const std::int64_t y2 = shift_right_rounded(r * r, ef, l.renorm_rounding);
    const std::int64_t my2 = shift_right_rounded(m_e * y2, ef, l.renorm_rounding);
    const std::int64_t three = std::int64_t{3} << ef;
    r = shift_right_rounded(r * (three - my2), ef + 1, l.renorm_rounding);
  }
  // v / |v| = v r 2^s: the product has in_frac + ef fraction bits, and the
  // factor 2^s moves the binary point.
  const FxVec3 prod{v.x * r, v.y * r, v.z * r};
  return detail::narrow(prod, in_frac + ef - s, l.interp_bits, l.renorm_rounding, saturated);
}

FxAngles interpolate_angles(const std::array<FxAngles, 3>& a, const std::array<std::int64_t, 3>& w,
                            const Params& p) {
  const int bits = p.angular_unit.angle_bits;
  const int bf = p.host.bary_frac_bits;
  const Rounding r = p.light_unit.interp_rounding;
  const std::int64_t theta =
      shift_right_rounded(w[0] * a[0].theta + w[1] * a[1].theta + w[2] * a[2].theta, bf, r);
  const std::int64_t d1 = wrap_angle(a[1].phi - a[0].phi, bits);
  const std::int64_t d2 = wrap_angle(a[2].phi - a[0].phi, bits);
  const std::int64_t phi =
      wrap_angle(a[0].phi + shift_right_rounded(w[1] * d1 + w[2] * d2, bf, r), bits);
  return {theta, phi};
}

}  // namespace bm::model
