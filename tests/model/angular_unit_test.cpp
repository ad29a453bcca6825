#include "bm/model/angular_unit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "bm/golden/angular.hpp"
#include "bm/golden/light.hpp"

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

double radians(std::int64_t angle, const Params& p) {
  return static_cast<double>(angle) * 2 * kPi / std::ldexp(1.0, p.angular_unit.angle_bits);
}

// ------------------------------------------------------------------ A2

TEST(DecodeTexel, ExactShifts) {
  // Defaults T = P = 10, A = 12: theta << (12 - 2 - 10) = << 0, phi << 2.
  const Params p;
  EXPECT_EQ(decode_texel({0, 0}, p), (FxAngles{0, 0}));
  EXPECT_EQ(decode_texel({1023, 511}, p), (FxAngles{1023, 2044}));
  EXPECT_EQ(decode_texel({512, -512}, p), (FxAngles{512, -2048}));
  EXPECT_EQ(decode_texel({1, -1}, p), (FxAngles{1, -4}));
  // T = 8, P = 7: theta << 2, phi << 5.
  Params q;
  q.host.texel_theta_bits = 8;
  q.host.texel_phi_bits = 7;
  EXPECT_EQ(decode_texel({255, 63}, q), (FxAngles{1020, 2016}));
  EXPECT_EQ(decode_texel({128, -64}, q), (FxAngles{512, -2048}));
  // T = A - 2 and P = A: no shift at all.
  Params r;
  r.host.texel_phi_bits = 12;
  EXPECT_EQ(decode_texel({1000, -2047}, r), (FxAngles{1000, -2047}));
  // The decoded theta spans [0, pi/2): the largest code is a quarter circle
  // minus one texel step.
  EXPECT_LT(decode_texel({1023, 0}, p).theta, 1024);
  EXPECT_EQ(decode_texel({255, 0}, q).theta, 1024 - 4);
}

// --------------------------------------------------------------- cosine

// Cosine lookup bound. The bucket of angle a, of width w = (pi/2) / N rad,
// is sampled at its midpoint m, and |a - m| <= w/2, so |cos a - cos m| =
// 2 |sin((a + m)/2)| |sin((a - m)/2)| <= 2 sin(w/4) (the "sine of half a
// bucket" to first order; 2 sin(w/4) >= sin(w/2)). The entry's rounding
// adds 1/2 lsb. A capped entry (2^E - 1 where cos m 2^E >= 2^E - 1/2) lies
// below cos a 2^E <= 2^E by at most 1 lsb, and above it by at most
// 2 sin(w/4) 2^E - 1/2: hence the max below. In E-bit lsb.
double cosine_bound_lsb(const Params& p) {
  const AngularUnitParams& a = p.angular_unit;
  const double w = (kPi / 2) / std::ldexp(1.0, a.cos_addr_bits);
  const double one = std::ldexp(1.0, a.cos_entry_bits);
  return std::max(2 * std::sin(w / 4) * one + 0.5, 1.0);
}

void check_cosine_exhaustively(const Params& p) {
  const Tables t = make_tables(p, 32.0);
  const int bits = p.angular_unit.angle_bits;
  const std::int64_t n = std::int64_t{1} << bits;
  const double one = std::ldexp(1.0, p.angular_unit.cos_entry_bits);
  const double bound = cosine_bound_lsb(p);
  double worst = 0.0;
  for (std::int64_t a = -n / 2; a < n / 2; ++a) {
    const std::int64_t c = cosine_lookup(a, p, t);
    const double exact = std::cos(radians(a, p)) * one;
    const double err = std::fabs(c - exact);
    worst = std::max(worst, err);
    ASSERT_LE(err, bound) << "angle " << a;
    // s1.E: |c| < 2^E.
    ASSERT_LT(std::abs(c), static_cast<std::int64_t>(one)) << a;
    // Sign per quadrant: u = a mod 2^A; quadrant 0 and 3 >= 0 (right half),
    // 1 and 2 <= 0.
    const std::int64_t u = ((a % n) + n) % n;
    const std::int64_t q = u >> (bits - 2);
    if (q == 0 || q == 3) {
      ASSERT_GE(c, 0) << a;
    } else {
      ASSERT_LE(c, 0) << a;
    }
    // Only the input's residue matters: a and a + 2^A are the same angle.
    ASSERT_EQ(cosine_lookup(a + n, p, t), c) << a;
    ASSERT_EQ(cosine_lookup(a - 3 * n, p, t), c) << a;
    // Half a turn negates exactly (same bucket, quadrant shifted by 2).
    ASSERT_EQ(cosine_lookup(a + n / 2, p, t), -c) << a;
    // The lookup stands for the whole bucket [a0, a0 + w) holding a; its
    // mirror image [-a0 - w, -a0) holds -1 - a. So cos(-1 - a) = cos(a)
    // exactly (the mirrored index N - 1 - k of DATAPATH.md), while
    // cos(-a) = cos(a) holds only to one bucket (see below).
    ASSERT_EQ(cosine_lookup(-1 - a, p, t), c) << a;
    // cos(-a) = cos(a) to within the bound of both (true cosines equal).
    ASSERT_LE(std::abs(cosine_lookup(-a, p, t) - c), 2 * bound) << a;
  }
  std::printf("cosine_lookup A=%d addr=%d E=%d: max error %.3f lsb (bound %.3f)\n", bits,
              p.angular_unit.cos_addr_bits, p.angular_unit.cos_entry_bits, worst, bound);
}

TEST(CosineLookup, ExhaustiveDefaults) {
  // Defaults: w = pi/2048 rad, 2 sin(w/4) 4096 = 3.14 lsb, bound 3.64 lsb.
  // Every 12-bit angle sits at a bucket start (cos_addr_bits = A - 2), so
  // the lookup is cos(a + half a bucket), and the bound is nearly reached.
  check_cosine_exhaustively(Params{});
}

TEST(CosineLookup, ExhaustiveOtherSizes) {
  Params p;
  p.angular_unit.cos_addr_bits = 7;  // 8 angles per bucket
  check_cosine_exhaustively(p);
  p.angular_unit.angle_bits = 16;
  p.angular_unit.cos_addr_bits = 14;
  p.angular_unit.cos_entry_bits = 16;
  check_cosine_exhaustively(p);
  p.angular_unit.angle_bits = 6;
  p.angular_unit.cos_addr_bits = 2;
  p.angular_unit.cos_entry_bits = 4;
  p.host.texel_theta_bits = 4;
  p.host.texel_phi_bits = 6;
  check_cosine_exhaustively(p);
}

TEST(CosineLookup, HandValues) {
  // Defaults: a = 0 reads cos[0] = 4095 (capped); a = 1024 (pi/2) is
  // quadrant 1, offset 0, mirrored to k = 1023: -cos[1023] = -3;
  // a = -1024 is quadrant 3, offset 0 -> k = 1023: +3; a = 2048 or -2048
  // (pi): quadrant 2, k = 0: -4095; a = 512 (pi/4): cos[512] = 2894.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  EXPECT_EQ(cosine_lookup(0, p, t), 4095);
  EXPECT_EQ(cosine_lookup(1024, p, t), -3);
  EXPECT_EQ(cosine_lookup(-1024, p, t), 3);
  EXPECT_EQ(cosine_lookup(2048, p, t), -4095);
  EXPECT_EQ(cosine_lookup(-2048, p, t), -4095);
  EXPECT_EQ(cosine_lookup(512, p, t), 2894);
  EXPECT_EQ(cosine_lookup(-1, p, t), 4095);
  // cos(-1) and cos(1) read adjacent buckets: cos[0] and cos[1].
  EXPECT_EQ(cosine_lookup(1, p, t), t.cos[1]);
  EXPECT_EQ(cosine_lookup(-512, p, t), t.cos[511]);
}

// ------------------------------------------------------------- dot

// angular_dot bound. Each lookup is off by at most eps = cosine_bound_lsb
// 2^-E. With t/2 = ((1 + c_d) c_- + (1 - c_d) c_+) / 2, errors e_d, e_-, e_+
// change t/2 by (e_d (c_- - c_+) + (1 + c_d) e_- + (1 - c_d) e_+ +
// e_d (e_- - e_+)) / 2, where |c_- - c_+| = 2 |sin th_n sin th_v| <= 2 and
// (1 + c_d) + (1 - c_d) = 2: at most 2 eps + eps^2. The narrowing to S bits
// rounds once: 2^-(S+1). Result in S-bit lsb.
double dot_bound_lsb(const Params& p) {
  const double eps = cosine_bound_lsb(p) * std::ldexp(1.0, -p.angular_unit.cos_entry_bits);
  return (2 * eps + eps * eps) * std::ldexp(1.0, p.angular_unit.shade_frac_bits) + 0.5;
}

double exact_dot(FxAngles n, FxAngles v, const Params& p) {
  return golden::angular_cosine({radians(n.theta, p), radians(n.phi, p)},
                                {radians(v.theta, p), radians(v.phi, p)});
}

TEST(AngularDot, RandomAgainstTheFloatFormula) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const double bound = dot_bound_lsb(p);
  // Defaults: eps = 3.64 / 4096; (2 eps + eps^2) 4096 + 0.5 = 7.78 lsb.
  EXPECT_LT(bound, 7.8);
  const double one = std::ldexp(1.0, p.angular_unit.shade_frac_bits);
  std::mt19937_64 rng(42);
  // theta_n in [0, pi/2) (texel range), theta_v in [0, pi], phi anywhere.
  std::uniform_int_distribution<std::int64_t> theta_n(0, 1023), theta_v(0, 2048), phi(-2048, 2047);
  double worst = 0.0, sum = 0.0;
  const int count = 200000;
  for (int k = 0; k < count; ++k) {
    const FxAngles n{theta_n(rng), phi(rng)}, v{theta_v(rng), phi(rng)};
    bool sat = false;
    const std::int64_t d = angular_dot(n, v, p, t, &sat);
    ASSERT_FALSE(sat);
    const double err = std::fabs(d - exact_dot(n, v, p) * one);
    ASSERT_LE(err, bound) << n.theta << "," << n.phi << " . " << v.theta << "," << v.phi;
    worst = std::max(worst, err);
    sum += err;
  }
  std::printf("angular_dot vs float: max %.3f mean %.3f lsb of 2^-12 (bound %.3f)\n", worst,
              sum / count, bound);
}

TEST(AngularDot, PolesMakePhiIrrelevant) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const double one = std::ldexp(1.0, p.angular_unit.shade_frac_bits);
  const double bound = dot_bound_lsb(p);
  // Light at a pole (theta_v = 0 or pi): c_- and c_+ read the same entry
  // (cos(th_n - pi) = cos(th_n + pi), half-turn negation is exact), so
  // c_d drops out of t exactly: the result must not depend on either phi.
  for (const std::int64_t theta_v : {std::int64_t{0}, std::int64_t{2048}}) {
    for (std::int64_t theta_n = 0; theta_n < 1024; theta_n += 31) {
      const std::int64_t ref = angular_dot({theta_n, 0}, {theta_v, 0}, p, t, nullptr);
      EXPECT_NEAR(ref, std::cos(radians(theta_n - theta_v, p)) * one, bound);
      for (std::int64_t pn = -2048; pn < 2048; pn += 301) {
        for (std::int64_t pv = -2048; pv < 2048; pv += 257) {
          ASSERT_EQ(angular_dot({theta_n, pn}, {theta_v, pv}, p, t, nullptr), ref)
              << theta_n << " " << theta_v << " " << pn << " " << pv;
        }
      }
    }
  }
  // Normal at the pole (theta_n = 0): true value cos th_v for every phi. In
  // the datapath c_- = cos(-th_v) and c_+ = cos(th_v) read adjacent buckets
  // (see CosineLookup), so phi leaks in by |c_- - c_+| / 2 at most; every
  // phi stays within the dot bound of cos th_v.
  for (std::int64_t theta_v = 0; theta_v <= 2048; theta_v += 17) {
    for (std::int64_t dphi = -2048; dphi < 2048; dphi += 64) {
      const std::int64_t d = angular_dot({0, dphi}, {theta_v, 0}, p, t, nullptr);
      ASSERT_LE(std::fabs(d - std::cos(radians(theta_v, p)) * one), bound)
          << theta_v << " " << dphi;
    }
  }
}

TEST(AngularDot, PhiWrapsAtPi) {
  // Only wrap(phi_n - phi_v) enters: phi_n = pi - 1 lsb against
  // phi_v = -pi + 1 lsb is a difference of -2 lsb, not 4094.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const double one = std::ldexp(1.0, p.angular_unit.shade_frac_bits);
  for (std::int64_t th = 0; th < 1024; th += 37) {
    for (std::int64_t tv = 0; tv <= 2048; tv += 113) {
      const std::int64_t across = angular_dot({th, 2047}, {tv, -2047}, p, t, nullptr);
      EXPECT_EQ(across, angular_dot({th, -1}, {tv, 1}, p, t, nullptr));
      EXPECT_EQ(across, angular_dot({th, 0}, {tv, 2}, p, t, nullptr));
      EXPECT_NEAR(across, exact_dot({th, 2047}, {tv, -2047}, p) * one, dot_bound_lsb(p));
      // -2048 is pi as much as +2048 would be.
      EXPECT_EQ(angular_dot({th, -2048}, {tv, 0}, p, t, nullptr),
                angular_dot({th, 0}, {tv, -2048}, p, t, nullptr));
    }
  }
}

TEST(AngularDot, OppositeAndGrazingByHand) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  // Light exactly opposite the normal: n at theta 0, l at theta pi.
  // c_- = cos(-pi) = -cos[0] = -4095 and c_+ = cos(pi) = -4095, so
  // t = 8192 (-4095) for any c_d and dot = -4095 (2E + 1 - S = 13 bit shift,
  // exact): -1 + 2^-12, the capped table entry.
  for (const std::int64_t phi : {std::int64_t{0}, std::int64_t{777}, std::int64_t{-2048}}) {
    EXPECT_EQ(angular_dot({0, phi}, {2048, 0}, p, t, nullptr), -4095);
  }
  // Grazing: l at theta pi/2 (1024), n at the pole. c_- = cos(-1024) = +3,
  // c_+ = cos(1024) = -3 (cos[1023] = round(sin(pi/4096) 4096) = 3), so
  // t = (4096 + c_d) 3 - (4096 - c_d) 3 = 6 c_d. With equal phi c_d = 4095:
  // 24570 / 8192 = 2.999 -> 3; with phi a quarter apart c_d = -3: -18/8192 -> 0.
  EXPECT_EQ(angular_dot({0, 0}, {1024, 0}, p, t, nullptr), 3);
  EXPECT_EQ(angular_dot({0, 1024}, {1024, 0}, p, t, nullptr), 0);
  // Both are within the dot bound of the true 0, and round to output code 0.
  const ShadeCoefficients none{0, 0};
  bool ds = false, clipped = false;
  EXPECT_EQ(shade({0, 0}, {1024, 0}, {1024, 0}, none, p, t, &ds, &clipped), 0);
  EXPECT_EQ(shade({0, 0}, {2048, 0}, {2048, 0}, none, p, t, &ds, &clipped), 0);
  EXPECT_FALSE(ds);
  EXPECT_FALSE(clipped);
}

TEST(AngularDot, NarrowingRoundsAndShiftsLeftWhenWide) {
  // With S > 2E + 1 the narrowing is an exact left shift.
  Params p;
  p.angular_unit.shade_frac_bits = 24;
  p.angular_unit.cos_entry_bits = 11;  // 2E + 1 = 23 < S = 24: left shift by 1
  const Tables t = make_tables(p, 32.0);
  const std::int64_t e = t.cos[0];
  // n = l = pole: t = (2^11 + e) e + (2^11 - e) e = 2^12 e; the exact dot is
  // t / 2^23 = e / 2^11, i.e. e << 13 at 24 fraction bits.
  EXPECT_EQ(angular_dot({0, 0}, {0, 0}, p, t, nullptr), e << 13);
}

// ------------------------------------------------------------ specular

// Linear interpolation of f(x) = x^s between knots h = 1/N apart errs by at
// most h^2/8 max|f''| over the interval, f'' = s (s - 1) x^(s-2) <=
// s (s - 1) x1^(s-2) at the right knot x1 (for s >= 2; f'' is decreasing for
// 1 < s < 2, where x0's value is taken). Knots carry 1/2 lsb of rounding,
// the interpolation's product one more rounding of 1/2 lsb. In
// 2^-(Es-1) lsb.
double specular_bound_lsb(double x, double s, const Params& p) {
  const double n = std::ldexp(1.0, p.angular_unit.spec_addr_bits);
  const double x0 = std::floor(x * n) / n, x1 = std::min(1.0, x0 + 1 / n);
  const double f2 = s < 2 ? (x0 > 0 ? s * (s - 1) * std::pow(x0, s - 2) : 0.0)
                          : s * (s - 1) * std::pow(x1, s - 2);
  const double one = std::ldexp(1.0, p.angular_unit.spec_entry_bits - 1);
  // For 1 < s < 2 f'' is unbounded at 0; there the chord error of the first
  // interval is below h^s itself, which bounds it.
  const double interp = (s > 1 && s < 2 && x0 == 0) ? std::pow(1 / n, s) : f2 / (8 * n * n);
  return interp * one + 1.0;
}

TEST(SpecularPower, AgainstPowEverywhere) {
  for (const double s : {1.0, 1.5, 2.0, 8.0, 32.0, 128.0, 1024.0}) {
    const Params p;
    const Tables t = make_tables(p, s);
    const std::int64_t one_s = std::int64_t{1} << p.angular_unit.shade_frac_bits;
    const double one = std::ldexp(1.0, p.angular_unit.spec_entry_bits - 1);
    double worst = 0.0;
    // Every input in [0, 1]: 4097 values.
    for (std::int64_t c = 0; c <= one_s; ++c) {
      const double x = static_cast<double>(c) / one_s;
      const std::int64_t got = specular_power(c, p, t);
      const double err = std::fabs(got - std::pow(x, s) * one);
      worst = std::max(worst, err);
      ASSERT_LE(err, specular_bound_lsb(x, s, p)) << "s " << s << " c " << c;
      ASSERT_GE(got, 0);
      ASSERT_LE(got, static_cast<std::int64_t>(one));
    }
    std::printf("specular_power s=%g: max error %.3f lsb of 2^-11\n", s, worst);
  }
}

TEST(SpecularPower, EndsAndClamping) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const std::int64_t one_s = 4096;  // S = 12
  EXPECT_EQ(specular_power(0, p, t), 0);
  // x = 1: k = N = 256, f = 0: the last knot, 2^11.
  EXPECT_EQ(specular_power(one_s, p, t), 2048);
  // Above 1 clamps to 1, below 0 to 0.
  EXPECT_EQ(specular_power(one_s + 1, p, t), 2048);
  EXPECT_EQ(specular_power(2 * one_s - 1, p, t), 2048);
  EXPECT_EQ(specular_power(-1, p, t), 0);
  EXPECT_EQ(specular_power(-2 * one_s, p, t), 0);
  // On a knot (f = 0) the entry itself: c = 16 k.
  for (std::int64_t k = 0; k <= 256; ++k) {
    EXPECT_EQ(specular_power(16 * k, p, t), t.spec[static_cast<std::size_t>(k)]) << k;
  }
  // Between knots by hand: c = 4095 -> k = 255, f = 15, L = 4.
  // spec[255] + round((2048 - spec[255]) 15 / 16) (half up).
  const std::int64_t s255 = t.spec[255];
  EXPECT_EQ(specular_power(4095, p, t), s255 + ((2048 - s255) * 15 + 8) / 16);
  // Midway between knots 128 and 129 (c = 2056): f = 8, a tie for odd steps.
  const std::int64_t step = t.spec[129] - t.spec[128];
  EXPECT_EQ(specular_power(2056, p, t), t.spec[128] + ((step * 8 + 8) >> 4));
}

// --------------------------------------------------------------- shade

TEST(Shade, PoleDiffuseGivesFullScale) {
  // n = l = h = pole, ambient 0, specular 0. dot: c_d = c_- = c_+ = 4095:
  // t = 8192 * 4095, >> 13 = 4095. I = 4095 (u3.12);
  // code = round(4095 * 255 / 4096) = round(254.94) = 255.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  bool ds = false, clipped = false;
  EXPECT_EQ(shade({0, 0}, {0, 0}, {0, 0}, {0, 0}, p, t, &ds, &clipped), 255);
  EXPECT_FALSE(ds);
  EXPECT_FALSE(clipped);
  // With a 10-bit output: round(4095 * 1023 / 4096) = round(1022.75) = 1023.
  Params q;
  q.angular_unit.output_bits = 10;
  EXPECT_EQ(shade({0, 0}, {0, 0}, {0, 0}, {0, 0}, q, make_tables(q, 32.0), &ds, &clipped), 1023);
}

TEST(Shade, AmbientOnly) {
  // l opposite the normal: D = max(0, -4095) = 0. ambient 0.5 = 512 in
  // u1.10, aligned to S = 12: 2048. code = 2048 * 255 / 4096 = 127.5: a tie,
  // 128 half-up (and convergent), 127 truncated.
  Params p;
  const Tables t = make_tables(p, 32.0);
  const FxAngles pole{0, 0}, down{2048, 0};
  bool ds = false, clipped = false;
  EXPECT_EQ(shade(pole, down, down, {512, 0}, p, t, &ds, &clipped), 128);
  p.angular_unit.output_rounding = Rounding::kTruncate;
  EXPECT_EQ(shade(pole, down, down, {512, 0}, p, t, &ds, &clipped), 127);
  p.angular_unit.output_rounding = Rounding::kConvergent;
  EXPECT_EQ(shade(pole, down, down, {512, 0}, p, t, &ds, &clipped), 128);
  // ambient 0.05 -> round(0.05 * 1024) = 51 -> 204 at S = 12;
  // 204 * 255 / 4096 = 12.70 -> 13.
  p.angular_unit.output_rounding = Rounding::kRoundHalfUp;
  EXPECT_EQ(shade(pole, down, down, {51, 0}, p, t, &ds, &clipped), 13);
  // Zero light and zero ambient: 0.
  EXPECT_EQ(shade(pole, down, down, {0, 0}, p, t, &ds, &clipped), 0);
  // ambient 1.0 (1024) alone: 4096 * 255 / 4096 = 255 exactly, not clipped.
  EXPECT_EQ(shade(pole, down, down, {1024, 0}, p, t, &ds, &clipped), 255);
  EXPECT_FALSE(clipped);
  // Coefficient alignment rounds when Q > S: Q = 14, S = 12.
  Params q;
  q.host.coef_frac_bits = 14;
  const Tables tq = make_tables(q, 32.0);
  // 8190 in u1.14 is 2047.5 S-lsb -> 2048 (half up) -> code 127.5 -> 128.
  EXPECT_EQ(shade(pole, down, down, {8190, 0}, q, tq, &ds, &clipped), 128);
  q.angular_unit.shade_rounding = Rounding::kTruncate;
  q.angular_unit.output_rounding = Rounding::kTruncate;
  // Truncated: 8190 >> 2 = 2047 -> 2047 * 255 >> 12 = 127.
  EXPECT_EQ(shade(pole, down, down, {8190, 0}, q, tq, &ds, &clipped), 127);
}

TEST(Shade, IntensityAboveOneClips) {
  // ambient 1.0 + diffuse 4095/4096: I = 8191 -> 8191 * 255 / 4096 = 509.9
  // -> saturates to 255 and reports the clip.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  bool ds = false, clipped = false;
  EXPECT_EQ(shade({0, 0}, {0, 0}, {2048, 0}, {1024, 0}, p, t, &ds, &clipped), 255);
  EXPECT_TRUE(clipped);
  // Just above one: ambient 1 lsb (4 at S) + diffuse 4095: I = 4099 ->
  // 255.19 -> 255, which fits: no clip. Ambient 3 lsb (12): I = 4107 ->
  // 255.69 -> 256, which clips.
  clipped = false;
  EXPECT_EQ(shade({0, 0}, {0, 0}, {2048, 0}, {1, 0}, p, t, &ds, &clipped), 255);
  EXPECT_FALSE(clipped);
  EXPECT_EQ(shade({0, 0}, {0, 0}, {2048, 0}, {3, 0}, p, t, &ds, &clipped), 255);
  EXPECT_TRUE(clipped);
  // Ambient, diffuse and specular at full scale: I = 1 + 1 + 1 < 8 fits u3.S.
  clipped = false;
  EXPECT_EQ(shade({0, 0}, {0, 0}, {0, 0}, {1024, 1024}, p, t, &ds, &clipped), 255);
  EXPECT_TRUE(clipped);
  EXPECT_FALSE(ds);
}

TEST(Shade, SpecularTermByHand) {
  // n = h = pole, l opposite: D = 0. dot(n, h) = 4095 -> power: k = 255,
  // f = 15 (see SpecularPower). Weight 1.0 = 1024 in u1.10: the product
  // 1024 power has 10 + 11 = 21 fraction bits, aligned to S = 12 by a
  // half-up shift by 9. code = round(I 255 / 4096), half up.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const std::int64_t power = specular_power(4095, p, t);
  const std::int64_t i = (1024 * power + 256) >> 9;
  const std::int64_t code = (i * 255 + 2048) >> 12;
  bool ds = false, clipped = false;
  EXPECT_EQ(shade({0, 0}, {2048, 0}, {0, 0}, {0, 1024}, p, t, &ds, &clipped), code);
  // The table interpolates (255/256)^32 = 0.8823 and 1 at 15/16: 0.9926,
  // against (4095/4096)^32 = 0.9922: both 253 as a code.
  EXPECT_NEAR(code, 255 * std::pow(4095.0 / 4096, 32), 2.0);
  // Specular 0.3 (307): 307 * power >> 9 (half up).
  const std::int64_t i3 = (307 * power + 256) >> 9;
  EXPECT_EQ(shade({0, 0}, {2048, 0}, {0, 0}, {0, 307}, p, t, &ds, &clipped),
            (i3 * 255 + 2048) >> 12);
}

TEST(Shade, ZeroWeightSkipsTheSpecularTerm) {
  // With specular weight 0 the result is ambient + diffuse whatever h is.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<std::int64_t> th(0, 1023), tv(0, 2048), ph(-2048, 2047),
      amb(0, 1024);
  for (int k = 0; k < 5000; ++k) {
    const FxAngles n{th(rng), ph(rng)}, l{tv(rng), ph(rng)};
    const std::int64_t a = amb(rng);
    bool ds = false, clipped = false;
    const std::int64_t ref = shade(n, l, {0, 0}, {a, 0}, p, t, &ds, &clipped);
    ASSERT_EQ(shade(n, l, {tv(rng), ph(rng)}, {a, 0}, p, t, &ds, &clipped), ref);
    // And equals the formula on the diffuse dot.
    const std::int64_t d = std::max<std::int64_t>(0, angular_dot(n, l, p, t, nullptr));
    const std::int64_t i = a * 4 + d;
    ASSERT_EQ(ref, std::min<std::int64_t>(255, (i * 255 + 2048) >> 12));
  }
}

TEST(Shade, RandomAgainstTheFloatShadingEquation) {
  // The output code against round(clamp(I) 255) of the float equation on the
  // same angles. Intensity error: the diffuse dot (dot_bound_lsb 2^-12), the
  // specular weight w times the power's error, which is the slope s x^(s-1)
  // <= s times the dot error plus the table's own error (s (s-1) / (8 N^2)
  // + 1 lsb of 2^-11), plus the specular alignment's rounding 2^-13. Two
  // roundings to a code add 1/2 each.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  const ShadeCoefficients k{51, 307};  // 0.0498, 0.2998
  const golden::Material m{51 / 1024.0, 307 / 1024.0, 32.0};
  const double dot_err = dot_bound_lsb(p) / 4096.0;
  const double table_err = 32.0 * 31.0 / (8.0 * 256 * 256) + 1.0 / 2048;
  const double bound =
      (dot_err + m.specular * (m.shininess * dot_err + table_err) + 1.0 / 8192) * 255 + 1.0;
  // Defaults: (1.9e-3 + 0.3 (0.061 + 2.4e-3) + 1.2e-4) 255 + 1 = 6.4 codes.
  EXPECT_LT(bound, 6.5);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::int64_t> th(0, 1023), tv(0, 2048), ph(-2048, 2047);
  int differ = 0;
  double worst = 0.0;
  const int count = 50000;
  for (int i = 0; i < count; ++i) {
    const FxAngles n{th(rng), ph(rng)}, l{tv(rng), ph(rng)}, h{tv(rng) / 2, ph(rng)};
    bool ds = false, clipped = false;
    const std::int64_t code = shade(n, l, h, k, p, t, &ds, &clipped);
    const double in = std::fmax(0.0, exact_dot(n, l, p));
    const double hn = std::fmax(0.0, exact_dot(n, h, p));
    const double intensity = m.ambient + in + m.specular * std::pow(hn, m.shininess);
    const double ref = std::round(std::clamp(intensity, 0.0, 1.0) * 255);
    ASSERT_LE(std::fabs(code - ref), bound) << i;
    differ += code != ref;
    worst = std::max(worst, std::fabs(code - ref));
  }
  std::printf("shade vs float equation: %.2f%% of codes differ, max %.0f (bound %.2f)\n",
              100.0 * differ / count, worst, bound);
}

}  // namespace
}  // namespace bm::model
