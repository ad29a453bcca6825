#include "bm/model/cordic.hpp"

#include <algorithm>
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

// cordic_lanes on eight 32-bit lanes in one SIMD vector (GCC's vector
// extension: two SSE2 registers on x86-64, one AVX2 register where the CPU
// has it, NEON on ARM), when every value the iterations can reach fits: with
// x >= 0 and |x|, |y| <= 2^29 the vector's length is at most 2^29.5 and
// grows by the CORDIC gain (< 1.65) to below 2^30.2, and the floor shifts add
// at most one a step; each of x and y stays within its length. The angle's
// clockwise sum is at most the sum of the steps. Otherwise the 64-bit lanes.
// Add, subtract, xor and arithmetic shift of values that fit give the same
// bits in 32 as in 64 bits, so the result is cordic_lanes' whichever way it
// goes.
constexpr std::size_t kSimdLanes = 8;
using Lanes32 = std::int32_t __attribute__((vector_size(4 * kSimdLanes)));

constexpr std::int64_t kLane32Operand = std::int64_t{1} << 29;

// The iterations' angle steps: their sum, and the sum of their magnitudes
// (the bound on the clockwise sum), once per conversion.
struct StepSums {
  std::int64_t sum = 0;
  std::int64_t magnitude = 0;
};

StepSums step_sums(const Tables& t, int iterations) {
  StepSums s;
  for (int i = 0; i < iterations; ++i) {
    const std::int64_t step = t.atan[static_cast<std::size_t>(i)];
    s.sum += step;
    s.magnitude += step < 0 ? -step : step;
  }
  return s;
}

bool fits_lanes32(const std::array<std::int64_t, kSimdLanes>& x,
                  const std::array<std::int64_t, kSimdLanes>& y, const StepSums& steps) {
  if (steps.magnitude > kLane32Operand) return false;
  bool fits = true;
  for (std::size_t k = 0; k < kSimdLanes; ++k) {
    fits &=
        x[k] >= 0 && x[k] <= kLane32Operand && y[k] >= -kLane32Operand && y[k] <= kLane32Operand;
  }
  return fits;
}

// The iterations on the lanes; compiled twice, for the baseline instruction
// set and for AVX2, and inlined into each.
[[gnu::always_inline]] inline void cordic_steps32(Lanes32& x_io, Lanes32& y_io,
                                                  Lanes32& clockwise_io, const std::int64_t* atan,
                                                  int iterations) {
  Lanes32 x = x_io, y = y_io, clockwise = clockwise_io;
#pragma GCC unroll 30
  for (int i = 0; i < kMaxIterations; ++i) {
    if (i == iterations) break;
    const auto step = static_cast<std::int32_t>(atan[i]);
    const Lanes32 dx = y >> i;
    const Lanes32 dy = x >> i;
    const Lanes32 s = y >> 31;
    // x + ((dx ^ s) - s) and y - ((dy ^ s) - s) regrouped so that each is
    // two steps after s, not three: the chain through y sets the pace.
    x = (x - s) + (dx ^ s);
    y = (y + s) - (dy ^ s);
    clockwise += s & step;
  }
  x_io = x;
  y_io = y;
  clockwise_io = clockwise;
}

void cordic_steps32_baseline(Lanes32& x, Lanes32& y, Lanes32& clockwise, const std::int64_t* atan,
                             int iterations) {
  cordic_steps32(x, y, clockwise, atan, iterations);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
[[gnu::target("avx2")]] void cordic_steps32_avx2(Lanes32& x, Lanes32& y, Lanes32& clockwise,
                                                 const std::int64_t* atan, int iterations) {
  cordic_steps32(x, y, clockwise, atan, iterations);
}

bool has_avx2() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return yes;
}
#endif

void cordic_lanes_simd(std::array<std::int64_t, kSimdLanes>& x_io,
                       std::array<std::int64_t, kSimdLanes>& y_io,
                       std::array<std::int64_t, kSimdLanes>& angle, const Tables& t, int iterations,
                       const StepSums& steps) {
  if (!fits_lanes32(x_io, y_io, steps)) {
    cordic_lanes(x_io, y_io, angle, t, iterations);
    return;
  }
  Lanes32 x, y, clockwise{};
  for (std::size_t k = 0; k < kSimdLanes; ++k) {
    x[k] = static_cast<std::int32_t>(x_io[k]);
    y[k] = static_cast<std::int32_t>(y_io[k]);
  }
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (has_avx2()) {
    cordic_steps32_avx2(x, y, clockwise, t.atan.data(), iterations);
  } else {
    cordic_steps32_baseline(x, y, clockwise, t.atan.data(), iterations);
  }
#else
  cordic_steps32_baseline(x, y, clockwise, t.atan.data(), iterations);
#endif
  for (std::size_t k = 0; k < kSimdLanes; ++k) {
    x_io[k] = x[k];
    y_io[k] = y[k];
    angle[k] += steps.sum - 2 * static_cast<std::int64_t>(clockwise[k]);
  }
}

// The CORDIC core of lanes_to_angles: 64-bit lanes, or 32-bit SIMD lanes
// where they give the same bits.
enum class Lanes { k64, kSimd };

template <Lanes L, std::size_t N>
void run_cordic(std::array<std::int64_t, N>& x, std::array<std::int64_t, N>& y,
                std::array<std::int64_t, N>& angle, const Tables& t, int iterations,
                const StepSums& steps) {
  if constexpr (L == Lanes::kSimd) {
    static_assert(N == kSimdLanes, "one SIMD vector of lanes");
    cordic_lanes_simd(x, y, angle, t, iterations, steps);
  } else {
    cordic_lanes(x, y, angle, t, iterations);
  }
}

// vector_to_angles on N vectors at once: vector(k) gives lane k's, and
// put(k, angles) takes its angles. A lane whose operands are both zero still
// runs through the CORDIC (branches on the data would serialize the lanes
// again); its angle is then replaced by 0, and its magnitude stays 0.
template <Lanes L, std::size_t N, typename Vector, typename Put>
void lanes_to_angles(Vector vector, Put put, int in_frac, const Params& p, const Tables& t) {
  const AngularUnitParams& a = p.angular_unit;
  const int c = a.cordic_frac_bits;
  const int acc_bits = a.angle_bits + a.cordic_guard_bits;
  // Not value-initialized: every lane is set below, and clearing the arrays
  // first (a string store) costs more than the loops that fill them.
  std::array<std::int64_t, N> x, y, z, acc, zx, zy, theta_acc;
  std::array<bool, N> phi_zero, theta_zero;
  // phi: bring (x, y) into the right half-plane by a half turn, then vector.
  for (std::size_t k = 0; k < N; ++k) {
    const FxVec3 v = vector(k);
    x[k] = align_fraction(v.x, in_frac, c, a.cordic_rounding);
    y[k] = align_fraction(v.y, in_frac, c, a.cordic_rounding);
    z[k] = align_fraction(v.z, in_frac, c, a.cordic_rounding);
    phi_zero[k] = x[k] == 0 && y[k] == 0;
    // The sign of x is data too: the half turn through a mask, not a branch.
    const std::int64_t left = x[k] >> 63;
    x[k] = (x[k] ^ left) - left;
    y[k] = (y[k] ^ left) - left;
    acc[k] = left & (std::int64_t{1} << (acc_bits - 1));
  }
  const StepSums steps = L == Lanes::kSimd ? step_sums(t, a.cordic_iterations) : StepSums{};
  run_cordic<L>(x, y, acc, t, a.cordic_iterations, steps);
  // theta = atan2(rho, z) with both scaled by K; a negative z is first
  // turned a quarter circle so that the CORDIC starts with x >= 0.
  for (std::size_t k = 0; k < N; ++k) {
    zx[k] = shift_right_rounded(z[k] * t.cordic_gain, c, a.cordic_rounding);
    zy[k] = phi_zero[k] ? 0 : x[k];  // rho
    theta_zero[k] = zx[k] == 0 && zy[k] == 0;
    // (zx, zy) <- (zy, -zx) where zx < 0, selected through the mask.
    const std::int64_t below = zx[k] >> 63;
    const std::int64_t old_x = zx[k];
    zx[k] ^= (zx[k] ^ zy[k]) & below;
    zy[k] ^= (zy[k] ^ -old_x) & below;
    theta_acc[k] = below & (std::int64_t{1} << (acc_bits - 2));
  }
  run_cordic<L>(zx, zy, theta_acc, t, a.cordic_iterations, steps);
  const std::int64_t half_circle = std::int64_t{1} << (a.angle_bits - 1);
  for (std::size_t k = 0; k < N; ++k) {
    const std::int64_t phi_acc = phi_zero[k] ? 0 : acc[k];
    std::int64_t theta =
        theta_zero[k] ? 0
                      : shift_right_rounded(theta_acc[k], a.cordic_guard_bits, a.cordic_rounding);
    theta = theta < 0 ? 0 : (theta > half_circle ? half_circle : theta);
    const std::int64_t phi = wrap_angle(
        shift_right_rounded(phi_acc, a.cordic_guard_bits, a.cordic_rounding), a.angle_bits);
    put(k, FxAngles{theta, phi});
  }
}

}  // namespace

CordicResult cordic_vectoring(std::int64_t x, std::int64_t y, const Tables& t, int iterations) {
  std::array<std::int64_t, 1> xs{x}, ys{y}, angle{0};
  cordic_lanes(xs, ys, angle, t, iterations);
  return {angle[0], xs[0]};
}

FxAngles vector_to_angles(FxVec3 v, int in_frac, const Params& p, const Tables& t) {
  FxAngles out;
  lanes_to_angles<Lanes::k64, 1>([&](std::size_t) { return v; },
                                 [&](std::size_t, FxAngles angles) { out = angles; }, in_frac, p,
                                 t);
  return out;
}

std::array<FxAngles, 2> vector_pair_to_angles(FxVec3 a, FxVec3 b, int in_frac, const Params& p,
                                              const Tables& t) {
  std::array<FxAngles, 2> out;
  lanes_to_angles<Lanes::k64, 2>([&](std::size_t k) { return k == 0 ? a : b; },
                                 [&](std::size_t k, FxAngles angles) { out[k] = angles; }, in_frac,
                                 p, t);
  return out;
}

void vectors_to_angles(const FxVec3* const* v, std::size_t n, int in_frac, const Params& p,
                       const Tables& t, FxAngles* const* out) {
  // Groups of kVectorGroup; the last is padded with zero vectors, whose
  // angles are dropped.
  for (std::size_t first = 0; first < n; first += kVectorGroup) {
    const std::size_t count = std::min(kVectorGroup, n - first);
    const FxVec3* const* group = v + first;
    FxAngles* const* group_out = out + first;
    lanes_to_angles<Lanes::kSimd, kVectorGroup>(
        [&](std::size_t k) { return k < count ? *group[k] : FxVec3{}; },
        [&](std::size_t k, FxAngles angles) {
          if (k < count) *group_out[k] = angles;
        },
        in_frac, p, t);
  }
}

}  // namespace bm::model
