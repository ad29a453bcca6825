#include "bm/model/host_interface.hpp"

#include <cmath>
#include <vector>

#include "bm/golden/parallel_for.hpp"
#include "bm/golden/perturb.hpp"
#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

std::int64_t round_convergent_saturated(double value, double scale, std::int64_t lo,
                                        std::int64_t hi) {
  const double x = value * scale;  // scale = 2^frac_bits: exact
  if (!(x > static_cast<double>(lo))) return lo;
  if (!(x < static_cast<double>(hi))) return hi;
  const double floor_x = std::floor(x);
  const auto r = static_cast<std::int64_t>(floor_x);
  const double rest = x - floor_x;
  const std::int64_t rounded = (rest > 0.5 || (rest == 0.5 && (r & 1))) ? r + 1 : r;
  return rounded > hi ? hi : rounded;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// s2.(bits - 2)
struct SignedQuantizer {
  explicit SignedQuantizer(int bits)
      : scale(std::ldexp(1.0, bits - 2)), half_range(std::int64_t{1} << (bits - 1)) {}
  std::int64_t operator()(double x) const {
    return round_convergent_saturated(x, scale, -half_range, half_range - 1);
  }
  FxVec3 operator()(golden::Vec3 v) const { return {(*this)(v.x), (*this)(v.y), (*this)(v.z)}; }
  double scale;
  std::int64_t half_range;
};

// u1.frac_bits
std::int64_t to_unit_interval(double x, int frac_bits) {
  return round_convergent_saturated(x, std::ldexp(1.0, frac_bits), 0,
                                    (std::int64_t{2} << frac_bits) - 1);
}

}  // namespace

VertexWord quantize_vertex(const golden::VertexInput& v, const Params& p) {
  const SignedQuantizer frame(p.host.frame_bits), vector(p.host.vector_bits);
  return {{frame(v.frame.t), frame(v.frame.b), frame(v.frame.n)}, vector(v.l), vector(v.h)};
}

FragmentWord quantize_fragment(const std::array<double, 3>& weights, int texel_i, int texel_j,
                               const Params& p) {
  const double scale = std::ldexp(1.0, p.host.bary_frac_bits);
  const std::int64_t max_weight = (std::int64_t{2} << p.host.bary_frac_bits) - 1;
  return {round_convergent_saturated(weights[1], scale, 0, max_weight),
          round_convergent_saturated(weights[2], scale, 0, max_weight), texel_i, texel_j, {}};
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

namespace {

// Rows of gradients per block: a block's gradients are 16 bytes a texel, so
// an 8192-texel row block holds 4 MB, and a source's block makes two rows of
// heights beyond its own (3% more at 64 rows).
constexpr int kQuantizeBlockRows = 64;

// Texels of rows [first, end) from their gradients, row-major from `g`.
void quantize_rows(AngularTexture& t, int first, int end, const golden::Gradient* g,
                   const Params& p) {
  for (int j = first; j < end; ++j) {
    for (int i = 0; i < t.width; ++i, ++g) {
      t.set(i, j, quantize_texel(golden::tangent_space_normal(*g), p));
    }
  }
}

}  // namespace

AngularTexture quantize_texture(const golden::GradientMap& gradients, const Params& p) {
  AngularTexture t(gradients.width, gradients.height, texel_word_format(p));
  const auto width = static_cast<std::size_t>(gradients.width);
  golden::parallel_rows(gradients.height, [&](int first, int end) {
    quantize_rows(t, first, end, gradients.data.data() + static_cast<std::size_t>(first) * width,
                  p);
  });
  return t;
}

AngularTexture quantize_texture(const golden::GradientSource& gradients, const Params& p) {
  AngularTexture t(gradients.width(), gradients.height(), texel_word_format(p));
  const auto width = static_cast<std::size_t>(gradients.width());
  golden::parallel_rows(
      gradients.height(),
      [&](int first, int end) {
        std::vector<golden::Gradient> block(static_cast<std::size_t>(end - first) * width);
        gradients.rows(first, end, block.data());
        quantize_rows(t, first, end, block.data(), p);
      },
      kQuantizeBlockRows);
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
