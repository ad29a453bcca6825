#include "bm/model/cordic.hpp"

#include <array>

#include "bm/model/angle.hpp"
#include "bm/model/fixed.hpp"

namespace bm::model {

namespace {

// The most iterations a parameter set may ask for (cordic_iterations is at
// most cordic_frac_bits, at most 30).
constexpr int kMaxIterations = 30;

// cordic_vectoring on N independent operand pairs in one loop: each
// iteration's data dependence is a chain through y, so interleaving the
// lanes lets the CPU run them side by side (A1 converts l' and h' of one
// fragment together). Bit for bit what N calls would give.
template <std::size_t N>
void cordic_lanes(std::array<std::int64_t, N>& x_io, std::array<std::int64_t, N>& y_io,
                  std::array<std::int64_t, N>& angle, const Tables& t, int iterations) {
  // Local copies: through the references the compiler must assume x and y
  // may alias, and keeps them in memory across every step.
  std::array<std::int64_t, N> x = x_io, y = y_io;
  // The direction depends on the data, so a branch would be mispredicted
  // half the time; negate through the sign mask instead (0 or -1). The angle
  // adds every step, less twice the steps taken clockwise (step & mask).
  std::int64_t all_steps = 0;
  std::array<std::int64_t, N> clockwise{};
  // Unrolled so that every shift count is a constant: a shift by a register
  // count costs several micro-operations on common x86 cores.
#pragma GCC unroll 30
  for (int i = 0; i < kMaxIterations; ++i) {
    if (i == iterations) break;
    const std::int64_t step = t.atan[static_cast<std::size_t>(i)];
    all_steps += step;
    for (std::size_t k = 0; k < N; ++k) {
      const std::int64_t dx = y[k] >> i;
      const std::int64_t dy = x[k] >> i;
      const std::int64_t s = y[k] >> 63;
      x[k] += (dx ^ s) - s;
      y[k] -= (dy ^ s) - s;
      clockwise[k] += step & s;
    }
  }
  for (std::size_t k = 0; k < N; ++k) angle[k] += all_steps - 2 * clockwise[k];
  x_io = x;
  y_io = y;
}

// vector_to_angles on N vectors at once. A lane whose operands are both zero
// still runs through the CORDIC (branches on the data would serialize the
// lanes again); its angle is then replaced by 0, and its magnitude stays 0.
template <std::size_t N>
std::array<FxAngles, N> vectors_to_angles(const std::array<FxVec3, N>& v, int in_frac,
                                          const Params& p, const Tables& t) {
  const AngularUnitParams& a = p.angular_unit;
  const int c = a.cordic_frac_bits;
  const int acc_bits = a.angle_bits + a.cordic_guard_bits;
  std::array<std::int64_t, N> x{}, y{}, acc{}, zx{}, zy{}, theta_acc{};
  std::array<bool, N> phi_zero{}, theta_zero{};
  // phi: bring (x, y) into the right half-plane by a half turn, then vector.
  for (std::size_t k = 0; k < N; ++k) {
    x[k] = align_fraction(v[k].x, in_frac, c, a.cordic_rounding);
    y[k] = align_fraction(v[k].y, in_frac, c, a.cordic_rounding);
    phi_zero[k] = x[k] == 0 && y[k] == 0;
    // The sign of x is data too: the half turn through a mask, not a branch.
    const std::int64_t left = x[k] >> 63;
    x[k] = (x[k] ^ left) - left;
    y[k] = (y[k] ^ left) - left;
    acc[k] = left & (std::int64_t{1} << (acc_bits - 1));
  }
  cordic_lanes(x, y, acc, t, a.cordic_iterations);
  // theta = atan2(rho, z) with both scaled by K; a negative z is first
  // turned a quarter circle so that the CORDIC starts with x >= 0.
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t z = align_fraction(v[k].z, in_frac, c, a.cordic_rounding);
    zx[k] = shift_right_rounded(z * t.cordic_gain, c, a.cordic_rounding);
    zy[k] = phi_zero[k] ? 0 : x[k];  // rho
    theta_zero[k] = zx[k] == 0 && zy[k] == 0;
    // (zx, zy) <- (zy, -zx) where zx < 0, selected through the mask.
    const std::int64_t below = zx[k] >> 63;
    const std::int64_t old_x = zx[k];
    zx[k] ^= (zx[k] ^ zy[k]) & below;
    zy[k] ^= (zy[k] ^ -old_x) & below;
    theta_acc[k] = below & (std::int64_t{1} << (acc_bits - 2));
  }
  cordic_lanes(zx, zy, theta_acc, t, a.cordic_iterations);
  const std::int64_t half_circle = std::int64_t{1} << (a.angle_bits - 1);
  std::array<FxAngles, N> out;
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t phi_acc = phi_zero[k] ? 0 : acc[k];
    std::int64_t theta = theta_zero[k] ? 0
                                       : shift_right_rounded(theta_acc[k], a.cordic_guard_bits,
                                                             a.cordic_rounding);
    theta = theta < 0 ? 0 : (theta > half_circle ? half_circle : theta);
    const std::int64_t phi = wrap_angle(
        shift_right_rounded(phi_acc, a.cordic_guard_bits, a.cordic_rounding), a.angle_bits);
    out[k] = {theta, phi};
  }
  return out;
}

}  // namespace

CordicResult cordic_vectoring(std::int64_t x, std::int64_t y, const Tables& t, int iterations) {
  std::array<std::int64_t, 1> xs{x}, ys{y}, angle{0};
  cordic_lanes(xs, ys, angle, t, iterations);
  return {angle[0], xs[0]};
}

FxAngles vector_to_angles(FxVec3 v, int in_frac, const Params& p, const Tables& t) {
  return vectors_to_angles<1>({v}, in_frac, p, t)[0];
}

std::array<FxAngles, 2> vector_pair_to_angles(FxVec3 a, FxVec3 b, int in_frac, const Params& p,
                                              const Tables& t) {
  return vectors_to_angles<2>({a, b}, in_frac, p, t);
}

}  // namespace bm::model
