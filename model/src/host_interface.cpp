#include "bm/model/host_interface.hpp"

#include <cmath>

#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::int64_t to_signed(double x, int bits) {
  return from_double(x, signed_format(bits, 2), Rounding::kConvergent, Overflow::kSaturate).raw;
}

FxVec3 to_signed(golden::Vec3 v, int bits) {
  return {to_signed(v.x, bits), to_signed(v.y, bits), to_signed(v.z, bits)};
}

std::int64_t to_unit_interval(double x, int frac_bits) {
  return from_double(x, unsigned_format(frac_bits + 1, 1), Rounding::kConvergent,
                     Overflow::kSaturate)
      .raw;
}

// Barycentrics are quantized twice per fragment, so they skip the general
// from_double: scaling by 2^frac_bits is exact in double, and ties go to even
// as in from_double's convergent mode. Inputs are clamped to [0, 1] first,
// which is the saturation of u1.F.
std::int64_t weight_to_unit_interval(double w, double scale) {
  const double x = (w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w)) * scale;
  const double floor_x = std::floor(x);
  const auto r = static_cast<std::int64_t>(floor_x);
  const double rest = x - floor_x;
  if (rest > 0.5 || (rest == 0.5 && (r & 1))) return r + 1;
  return r;
}

}  // namespace

VertexWord quantize_vertex(const golden::VertexInput& v, const Params& p) {
  const int fb = p.host.frame_bits, vb = p.host.vector_bits;
  return {{to_signed(v.frame.t, fb), to_signed(v.frame.b, fb), to_signed(v.frame.n, fb)},
          to_signed(v.l, vb),
          to_signed(v.h, vb)};
}

FragmentWord quantize_fragment(const std::array<double, 3>& weights, int texel_i, int texel_j,
                               const Params& p) {
  const double scale = std::ldexp(1.0, p.host.bary_frac_bits);
  return {weight_to_unit_interval(weights[1], scale), weight_to_unit_interval(weights[2], scale),
          texel_i, texel_j};
}

Texel quantize_texel(golden::Vec3 n, const Params& p) {
  const double theta = std::atan2(std::hypot(n.x, n.y), n.z);
  const int tb = p.host.texel_theta_bits;
  const std::int64_t max_code = (std::int64_t{1} << tb) - 1;
  const std::int64_t code =
      from_double(theta / (kPi / 2) * std::ldexp(1.0, tb), Format{62, 62, true},
                  Rounding::kConvergent, Overflow::kSaturate)
          .raw;
  return {code < 0 ? 0 : (code > max_code ? max_code : code),
          radians_to_angle(std::atan2(n.y, n.x), p.host.texel_phi_bits)};
}

AngularTexture quantize_texture(const golden::NormalMap& normals, const Params& p) {
  AngularTexture t(normals.width, normals.height);
  for (std::size_t k = 0; k < normals.data.size(); ++k)
    t.data[k] = quantize_texel(normals.data[k], p);
  return t;
}

ShadeCoefficients quantize_material(const golden::Material& m, const Params& p) {
  return {to_unit_interval(m.ambient, p.host.coef_frac_bits),
          to_unit_interval(m.specular, p.host.coef_frac_bits)};
}

double texel_theta_radians(const Texel& t, const Params& p) {
  return static_cast<double>(t.theta) * (kPi / 2) / std::ldexp(1.0, p.host.texel_theta_bits);
}

double texel_phi_radians(const Texel& t, const Params& p) {
  return angle_to_radians(t.phi, p.host.texel_phi_bits);
}

}  // namespace bm::model
