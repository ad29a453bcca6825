#include "bm/model/cordic.hpp"

#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

CordicResult cordic_vectoring(std::int64_t x, std::int64_t y, const Tables& t, int iterations) {
  std::int64_t angle = 0;
  for (int i = 0; i < iterations; ++i) {
    const std::int64_t dx = y >> i;
    const std::int64_t dy = x >> i;
    // The direction depends on the data, so a branch would be mispredicted
    // half the time; negate through the sign mask instead (0 or -1).
    const std::int64_t s = y >> 63;
    x += (dx ^ s) - s;
    y -= (dy ^ s) - s;
    angle += (t.atan[static_cast<std::size_t>(i)] ^ s) - s;
  }
  return {angle, x};
}

FxAngles vector_to_angles(FxVec3 v, int in_frac, const Params& p, const Tables& t) {
  const AngularUnitParams& a = p.angular_unit;
  const int c = a.cordic_frac_bits;
  const int acc_bits = a.angle_bits + a.cordic_guard_bits;
  std::int64_t x = align_fraction(v.x, in_frac, c, a.cordic_rounding);
  std::int64_t y = align_fraction(v.y, in_frac, c, a.cordic_rounding);
  const std::int64_t z = align_fraction(v.z, in_frac, c, a.cordic_rounding);

  // phi: bring (x, y) into the right half-plane by a half turn, then vector.
  std::int64_t phi_acc = 0, rho = 0;
  if (x != 0 || y != 0) {
    if (x < 0) {
      x = -x;
      y = -y;
      phi_acc = std::int64_t{1} << (acc_bits - 1);
    }
    const CordicResult r = cordic_vectoring(x, y, t, a.cordic_iterations);
    phi_acc += r.angle;
    rho = r.magnitude;
  }
  // theta = atan2(rho, z) with both scaled by K; a negative z is first
  // turned a quarter circle so that the CORDIC starts with x >= 0.
  std::int64_t theta_acc = 0;
  std::int64_t zx = shift_right_rounded(z * t.cordic_gain, c, a.cordic_rounding);
  std::int64_t zy = rho;
  if (zx != 0 || zy != 0) {
    if (zx < 0) {
      const std::int64_t old_x = zx;
      zx = zy;
      zy = -old_x;
      theta_acc = std::int64_t{1} << (acc_bits - 2);
    }
    theta_acc += cordic_vectoring(zx, zy, t, a.cordic_iterations).angle;
  }
  const std::int64_t half_circle = std::int64_t{1} << (a.angle_bits - 1);
  std::int64_t theta = shift_right_rounded(theta_acc, a.cordic_guard_bits, a.cordic_rounding);
  theta = theta < 0 ? 0 : (theta > half_circle ? half_circle : theta);
  const std::int64_t phi = wrap_angle(
      shift_right_rounded(phi_acc, a.cordic_guard_bits, a.cordic_rounding), a.angle_bits);
  return {theta, phi};
}

}  // namespace bm::model
