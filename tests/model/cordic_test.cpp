#include "bm/model/cordic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Defaults: A = 12 (quarter circle 1024, half 2048), n = 12, C = 16, G = 4.
// Inputs below are s2.16 (F_in = 16 = C, so the alignment is exact).
constexpr int kIn = 16;
constexpr std::int64_t kOne = std::int64_t{1} << kIn;

// For failure messages (gtest cannot find an operator<< in this unnamed
// namespace by argument-dependent lookup).
std::string show(FxVec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

TEST(CordicVectoring, HandComputedIterations) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  // atan table in 2^16 units of a turn: 8192 4836 2555 1297 651 326 163 81 41 20 10 5.
  //
  // (1, 0): y = 0 >= 0 first, so (1, -1), acc 8192. From then on y = -1 and
  // -1 >> i = -1 (flooring), so x grows by one per step while x_old >> i = 0
  // leaves y at -1: x = 12 and acc = 8192 - (4836 + ... + 5) = 8192 - 9985.
  // A vector one lsb long is all rounding: its angle is -9.8 degrees.
  CordicResult r = cordic_vectoring(1, 0, t, 12);
  EXPECT_EQ(r.angle, -1793);
  EXPECT_EQ(r.magnitude, 12);
  // (65536, 0), step by step:
  //  i  y>=0  x       y       acc
  //  0  yes   65536   -65536  8192
  //  1  no    98304   -32768  3356
  //  2  no    106496  -8192   801
  //  3  no    107520  5120    -496
  //  4  yes   107840  -1600   155
  //  5  no    107890  1770    -171
  //  6  yes   107917  85      -8
  //  7  yes   107917  -758    73
  //  8  no    107920  -337    32
  //  9  no    107921  -127    12
  // 10  no    107922  -22     2
  // 11  no    107923  30      -3
  // K 65536 = 107922.5: the magnitude is K |(x, y)| to the lsb.
  r = cordic_vectoring(65536, 0, t, 12);
  EXPECT_EQ(r.angle, -3);
  EXPECT_EQ(r.magnitude, 107923);
  // Fewer iterations stop early: after i = 0..3 the accumulator is -496.
  EXPECT_EQ(cordic_vectoring(65536, 0, t, 4).angle, -496);
  EXPECT_EQ(cordic_vectoring(65536, 0, t, 4).magnitude, 107520);
}

// A-bit binary angle of a double angle in radians (not rounded).
double to_units(double radians, const Params& p) {
  return radians / (2 * kPi) * std::ldexp(1.0, p.angular_unit.angle_bits);
}

// Error bounds, in radians, for an input of length r whose (x, y) part has
// length rxy, given with in_frac fraction bits.
//
// Each vectoring CORDIC: with exact arithmetic the residual angle after n
// iterations is at most atan(2^-(n-1)) (the start lies within the
// convergence range, +-90 degrees after the pre-rotation). The datapath floors
// the shifted operands: iterations 1 .. n-1 each add an error below one lsb
// (2^-C) to x and to y, at most sqrt(2) 2^-C, to a vector at least as long as
// the input (the micro-rotations only grow it), so the angle of the
// remaining vector moves by at most (n-1) sqrt(2) 2^-C / |input|. The
// accumulated angle adds up n table entries, each within half an
// accumulator lsb: n/2 2^-G angle lsb; the final rounding to A bits adds half
// an lsb. Aligning an input with more than C fraction bits rounds each
// component by up to half a C lsb.
//
// phi: the input is (x, y), |input| = rxy.
// theta: the input is (X, Y) = (round(z K_raw), rho), |input| ~ K r. Its
// error against the exact (K z, K rxy): X's rounding (1/2 lsb), K_raw's
// (|z|/2 lsb) and z's alignment (K/2 lsb); rho carries the phi CORDIC's
// datapath and alignment errors, amplified by at most K, plus
// K rxy (1 - cos beta) for the phi residual beta. Moving the input point by d
// turns it by at most d / |input|.
struct Bounds {
  double phi, theta;
};
Bounds angle_bounds(double r, double rxy, double z, const Params& p, int in_frac = kIn) {
  const AngularUnitParams& a = p.angular_unit;
  const int n = a.cordic_iterations;
  const double lsb_c = std::ldexp(1.0, -a.cordic_frac_bits);
  const double lsb_a = 2 * kPi / std::ldexp(1.0, a.angle_bits);
  const double k = 1.6467602581210654;
  const double align = in_frac > a.cordic_frac_bits ? 0.5 * lsb_c : 0.0;
  const double residual = std::atan(std::ldexp(1.0, -(n - 1)));
  const double accumulate = (n / 2.0 * std::ldexp(1.0, -a.cordic_guard_bits) + 0.5) * lsb_a;
  const double datapath = (n - 1) * std::sqrt(2.0) * lsb_c + std::sqrt(2.0) * align;
  const double phi_datapath = rxy > 0 ? datapath / rxy : 2 * kPi;
  const double beta = std::min(kPi / 2, residual + phi_datapath);
  const double rho_error = datapath * k + k * rxy * (1 - std::cos(beta));
  const double x_error = (0.5 + 0.5 * std::fabs(z)) * lsb_c + k * align;
  const double theta_datapath = ((n - 1) * std::sqrt(2.0) * lsb_c + rho_error + x_error) / (k * r);
  return {residual + phi_datapath + accumulate, residual + theta_datapath + accumulate};
}

struct Measured {
  FxAngles got;
  double theta_err, phi_err;      // A-bit lsb
  double theta_bound, phi_bound;  // A-bit lsb
  bool in_range;                  // theta in [0, pi], phi in [-pi, pi)
};

// One vector against atan2 in double: the errors and their bounds in lsb.
Measured measure(FxVec3 v, const Params& p, const Tables& t) {
  const double x = std::ldexp(static_cast<double>(v.x), -kIn);
  const double y = std::ldexp(static_cast<double>(v.y), -kIn);
  const double z = std::ldexp(static_cast<double>(v.z), -kIn);
  const double rxy = std::hypot(x, y);
  const double r = std::hypot(rxy, z);
  const FxAngles a = vector_to_angles(v, kIn, p, t);
  const double circle = std::ldexp(1.0, p.angular_unit.angle_bits);
  const double theta = to_units(std::atan2(rxy, z), p);
  const double phi = to_units(std::atan2(y, x), p);
  const Bounds b = angle_bounds(r, rxy, z, p);
  // phi compared modulo the circle (+pi and -pi are the same angle).
  return {a,
          std::fabs(a.theta - theta),
          std::fabs(std::remainder(a.phi - phi, circle)),
          to_units(b.theta, p),
          to_units(b.phi, p),
          a.theta >= 0 && a.theta <= circle / 2 && a.phi >= -circle / 2 && a.phi < circle / 2};
}

#define ASSERT_WITHIN_BOUNDS(m, v)                                                          \
  do {                                                                                      \
    ASSERT_TRUE((m).in_range) << show(v) << " -> " << (m).got.theta << ", " << (m).got.phi; \
    ASSERT_LE((m).theta_err, (m).theta_bound) << show(v) << " theta " << (m).got.theta;     \
    ASSERT_LE((m).phi_err, (m).phi_bound) << show(v) << " phi " << (m).got.phi;             \
  } while (0)

TEST(VectorToAngles, Axes) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  // Lengths 1, 0.05, 1.5 and the full scale 2 - lsb.
  for (const std::int64_t m : {kOne, kOne / 20, kOne * 3 / 2, 2 * kOne - 1}) {
    SCOPED_TRACE(::testing::Message() << "length raw " << m);
    // +x: theta a quarter circle, phi 0.
    EXPECT_EQ(vector_to_angles({m, 0, 0}, kIn, p, t), (FxAngles{1024, 0}));
    // +y: phi a quarter circle.
    EXPECT_EQ(vector_to_angles({0, m, 0}, kIn, p, t), (FxAngles{1024, 1024}));
    // -x: phi half a circle, which wraps to -2048 (pi == -pi).
    EXPECT_EQ(vector_to_angles({-m, 0, 0}, kIn, p, t), (FxAngles{1024, -2048}));
    // -y: phi minus a quarter.
    EXPECT_EQ(vector_to_angles({0, -m, 0}, kIn, p, t), (FxAngles{1024, -1024}));
    // +z pole: theta 0; (x, y) = 0 gives phi 0.
    EXPECT_EQ(vector_to_angles({0, 0, m}, kIn, p, t), (FxAngles{0, 0}));
    // -z pole: theta half a circle (pi), phi 0.
    EXPECT_EQ(vector_to_angles({0, 0, -m}, kIn, p, t), (FxAngles{2048, 0}));
  }
  // The most negative component, -2.
  EXPECT_EQ(vector_to_angles({-2 * kOne, 0, 0}, kIn, p, t), (FxAngles{1024, -2048}));
  EXPECT_EQ(vector_to_angles({0, 0, -2 * kOne}, kIn, p, t), (FxAngles{2048, 0}));
}

TEST(VectorToAngles, ZeroVectorAndPoles) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  // The zero vector maps to (0, 0), as atan2(0, 0) = 0 does.
  EXPECT_EQ(vector_to_angles({0, 0, 0}, kIn, p, t), (FxAngles{0, 0}));
  // (x, y) = 0 with z != 0: phi 0, even for the smallest z.
  EXPECT_EQ(vector_to_angles({0, 0, 1}, kIn, p, t), (FxAngles{0, 0}));
  EXPECT_EQ(vector_to_angles({0, 0, -1}, kIn, p, t), (FxAngles{2048, 0}));
  EXPECT_EQ(vector_to_angles({0, 0, 12345}, kIn, p, t).phi, 0);
}

TEST(VectorToAngles, DiagonalsByHand) {
  const Params p;
  const Tables t = make_tables(p, 32.0);
  // Octant diagonals: phi = 512 (45 degrees), theta of (1, 1, sqrt 2) = 45
  // degrees = 512; of (1, 1, 0) a quarter; (1, 0, 1) theta 512, phi 0;
  // (-1, -1, -sqrt 2): phi -135 degrees = -1536, theta 135 degrees = 1536.
  const std::int64_t h = kOne / 2;
  const std::int64_t s = std::llround(kOne / std::sqrt(2.0));
  EXPECT_EQ(vector_to_angles({h, h, s}, kIn, p, t), (FxAngles{512, 512}));
  EXPECT_EQ(vector_to_angles({s, s, 0}, kIn, p, t), (FxAngles{1024, 512}));
  EXPECT_EQ(vector_to_angles({s, 0, s}, kIn, p, t), (FxAngles{512, 0}));
  EXPECT_EQ(vector_to_angles({-h, -h, -s}, kIn, p, t), (FxAngles{1536, -1536}));
  EXPECT_EQ(vector_to_angles({-h, h, -s}, kIn, p, t), (FxAngles{1536, 1536}));
}

TEST(VectorToAngles, RandomVectorsAgainstAtan2) {
  // 120000 vectors of random direction (uniform on the sphere) and length
  // 0.05 .. 1.5, against atan2 in double within angle_bounds. At length 1
  // the bounds are ~1.4 lsb for phi (atan(2^-11) = 0.32 lsb residual,
  // 0.16 lsb datapath, 0.375 lsb table, 0.5 lsb rounding), growing as 1/r for
  // short vectors (4.6 lsb at 0.05).
  const Params p;
  const Tables t = make_tables(p, 32.0);
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> len(0.05, 1.5);
  double max_theta = 0.0, max_phi = 0.0, sum_theta = 0.0, sum_phi = 0.0;
  const int count = 120000;
  for (int k = 0; k < count; ++k) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double l = len(rng) * kOne / dl;
    const FxVec3 v{std::llround(d[0] * l), std::llround(d[1] * l), std::llround(d[2] * l)};
    const Measured m = measure(v, p, t);
    ASSERT_WITHIN_BOUNDS(m, v);
    max_theta = std::max(max_theta, m.theta_err);
    max_phi = std::max(max_phi, m.phi_err);
    sum_theta += m.theta_err;
    sum_phi += m.phi_err;
  }
  std::printf(
      "CORDIC vs atan2 over %d vectors: theta max %.3f mean %.3f lsb, phi max %.3f "
      "mean %.3f lsb\n",
      count, max_theta, sum_theta / count, max_phi, sum_phi / count);
  // The mean error is the unbiased part: half an lsb of rounding and
  // small residuals, well under one lsb.
  EXPECT_LT(sum_theta / count, 0.5);
  EXPECT_LT(sum_phi / count, 0.5);
}

TEST(VectorToAngles, RandomUnitVectorsWithinTwoLsb) {
  // For unit vectors the bound of angle_bounds is below 2 lsb for both
  // angles (phi only where |(x, y)| >= 1/2; below that phi's bound grows
  // as 1 / rxy).
  const Params p;
  const Tables t = make_tables(p, 32.0);
  std::mt19937_64 rng(99);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const FxVec3 v{std::llround(d[0] / dl * kOne), std::llround(d[1] / dl * kOne),
                   std::llround(d[2] / dl * kOne)};
    const Measured m = measure(v, p, t);
    ASSERT_WITHIN_BOUNDS(m, v);
    ASSERT_LE(m.theta_bound, 2.0) << show(v);
    ASSERT_LE(m.theta_err, 2.0) << show(v);
    if (std::hypot(d[0], d[1]) / dl >= 0.5) {
      ASSERT_LE(m.phi_err, 2.0) << show(v);
    }
  }
}

TEST(VectorToAngles, OtherParameterSetsWithinTheirBounds) {
  // The bounds hold for any widths: fewer iterations (n = 8), a narrower
  // datapath (C = 12 < F_in = 16, so the input is rounded), no guard bits,
  // 10- and 16-bit angles.
  struct Set {
    int angle_bits, iterations, frac_bits, guard_bits;
    Rounding rounding;
  };
  for (const Set& s :
       {Set{10, 8, 12, 0, Rounding::kTruncate}, Set{16, 16, 20, 6, Rounding::kConvergent},
        Set{12, 12, 16, 4, Rounding::kTruncate}, Set{8, 6, 16, 2, Rounding::kRoundHalfUp}}) {
    SCOPED_TRACE(::testing::Message() << "A " << s.angle_bits << " n " << s.iterations << " C "
                                      << s.frac_bits << " G " << s.guard_bits);
    Params p;
    p.angular_unit.angle_bits = s.angle_bits;
    p.angular_unit.cordic_iterations = s.iterations;
    p.angular_unit.cordic_frac_bits = s.frac_bits;
    p.angular_unit.cordic_guard_bits = s.guard_bits;
    p.angular_unit.cordic_rounding = s.rounding;
    p.angular_unit.cos_addr_bits = std::min(10, s.angle_bits - 2);
    p.host.texel_theta_bits = std::min(10, s.angle_bits - 2);
    p.host.texel_phi_bits = std::min(10, s.angle_bits);
    validate(p);
    const Tables t = make_tables(p, 32.0);
    std::mt19937_64 rng(static_cast<std::uint64_t>(s.angle_bits * 100 + s.iterations));
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> len(0.05, 1.5);
    for (int k = 0; k < 20000; ++k) {
      double d[3] = {g(rng), g(rng), g(rng)};
      const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double l = len(rng) * kOne / dl;
      const FxVec3 v{std::llround(d[0] * l), std::llround(d[1] * l), std::llround(d[2] * l)};
      const Measured m = measure(v, p, t);
      ASSERT_WITHIN_BOUNDS(m, v);
    }
  }
}

// A CORDIC configuration of the side-by-side conversion tests.
struct ConversionSet {
  int iterations, frac_bits, in_frac;
  Rounding rounding;
};

Params conversion_params(const ConversionSet& s) {
  Params p;
  p.angular_unit.cordic_iterations = s.iterations;
  p.angular_unit.cordic_frac_bits = s.frac_bits;
  p.angular_unit.cordic_rounding = s.rounding;
  validate(p);
  return p;
}

// What those tests convert: zero vectors, poles, negative x or z, `random`
// vectors of components up to twice unit length (one = 1.0) and 200 of at
// most 2 LSBs, drawn from rng.
std::vector<FxVec3> conversion_vectors(std::int64_t one, int random, std::mt19937_64& rng) {
  std::vector<FxVec3> vs = {{0, 0, 0},    {0, 0, one},  {0, 0, -one}, {one, 0, 0},
                            {-one, 0, 0}, {0, -one, 0}, {-1, 1, -1},  {1, 0, 0}};
  std::uniform_int_distribution<std::int64_t> c(-2 * one, 2 * one);
  std::uniform_int_distribution<std::int64_t> small(-2, 2);
  for (int k = 0; k < random; ++k) vs.push_back({c(rng), c(rng), c(rng)});
  for (int k = 0; k < 200; ++k) vs.push_back({small(rng), small(rng), small(rng)});
  return vs;
}

TEST(VectorPairToAngles, EqualsTwoSingleConversions) {
  // The pair runs both CORDICs in one loop; every lane must still give what
  // vector_to_angles gives alone, zero vectors, poles and negative x or z
  // included, and whatever the other lane holds.
  using Set = ConversionSet;
  for (const Set& s : {Set{12, 16, 16, Rounding::kRoundHalfUp}, Set{8, 12, 16, Rounding::kTruncate},
                       Set{16, 20, 14, Rounding::kConvergent}}) {
    SCOPED_TRACE(::testing::Message() << "n " << s.iterations << " C " << s.frac_bits);
    const Params p = conversion_params(s);
    const Tables t = make_tables(p, 32.0);
    std::mt19937_64 rng(11);
    const std::vector<FxVec3> vs = conversion_vectors(std::int64_t{1} << s.in_frac, 4000, rng);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const FxVec3 a = vs[i];
      const FxVec3 b = vs[(i * 7 + 3) % vs.size()];
      const std::array<FxAngles, 2> pair = vector_pair_to_angles(a, b, s.in_frac, p, t);
      const FxAngles alone_a = vector_to_angles(a, s.in_frac, p, t);
      const FxAngles alone_b = vector_to_angles(b, s.in_frac, p, t);
      ASSERT_EQ(pair[0], alone_a) << show(a) << " beside " << show(b);
      ASSERT_EQ(pair[1], alone_b) << show(b) << " beside " << show(a);
    }
  }
}

TEST(VectorsToAngles, EqualsSingleConversions) {
  // The batch runs kVectorGroup CORDICs side by side in 32-bit SIMD lanes
  // when every value fits them, else in 64-bit lanes; either way each vector
  // must get what vector_to_angles gives it alone: zero vectors, poles,
  // negative x or z, batches that fill no whole group, and operands too
  // large for 32-bit lanes (30 CORDIC fraction bits, or vectors beyond the
  // s2 range) beside ones that fit.
  using Set = ConversionSet;
  for (const Set& s :
       {Set{12, 16, 16, Rounding::kRoundHalfUp}, Set{8, 12, 16, Rounding::kTruncate},
        Set{16, 20, 14, Rounding::kConvergent}, Set{30, 30, 16, Rounding::kRoundHalfUp},
        Set{24, 27, 25, Rounding::kConvergent}}) {
    SCOPED_TRACE(::testing::Message() << "n " << s.iterations << " C " << s.frac_bits);
    const Params p = conversion_params(s);
    const Tables t = make_tables(p, 32.0);
    const std::int64_t one = std::int64_t{1} << s.in_frac;
    std::mt19937_64 rng(23);
    std::vector<FxVec3> vs = conversion_vectors(one, 3000, rng);
    std::uniform_int_distribution<std::int64_t> c(-2 * one, 2 * one);
    // As large as keeps z times the gain inside 64 bits.
    const int large_bits = std::min(40, 60 - s.frac_bits - std::max(0, s.frac_bits - s.in_frac));
    std::uniform_int_distribution<std::int64_t> large(-(std::int64_t{1} << large_bits),
                                                      std::int64_t{1} << large_bits);
    for (int k = 0; k < 100; ++k) vs.push_back({large(rng), c(rng), large(rng)});
    std::vector<const FxVec3*> in;
    for (const FxVec3& v : vs) in.push_back(&v);
    std::vector<FxAngles> got(vs.size());
    std::vector<FxAngles*> out;
    for (FxAngles& a : got) out.push_back(&a);
    // Batches of 1 to 2 kVectorGroup + 1 vectors, one after another.
    std::size_t first = 0;
    for (std::size_t n = 1; first < vs.size(); n = n % (2 * kVectorGroup + 1) + 1) {
      const std::size_t count = std::min(n, vs.size() - first);
      vectors_to_angles(in.data() + first, count, s.in_frac, p, t, out.data() + first);
      first += count;
    }
    for (std::size_t i = 0; i < vs.size(); ++i) {
      ASSERT_EQ(got[i], vector_to_angles(vs[i], s.in_frac, p, t)) << show(vs[i]) << " at " << i;
    }
  }
}

TEST(VectorToAngles, LengthIndependence) {
  // v and v / 2 (exact: even components) have the same true angles, so their
  // results differ by at most the sum of their bounds.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> len(0.1, 1.5);
  const double circle = std::ldexp(1.0, p.angular_unit.angle_bits);
  double max_dt = 0, max_dp = 0;
  for (int k = 0; k < 20000; ++k) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double l = len(rng) * kOne / dl / 2;
    const FxVec3 half{std::llround(d[0] * l), std::llround(d[1] * l), std::llround(d[2] * l)};
    const FxVec3 full{2 * half.x, 2 * half.y, 2 * half.z};
    const FxAngles a = vector_to_angles(full, kIn, p, t);
    const FxAngles b = vector_to_angles(half, kIn, p, t);
    const double x = std::ldexp(static_cast<double>(half.x), -kIn);
    const double y = std::ldexp(static_cast<double>(half.y), -kIn);
    const double z = std::ldexp(static_cast<double>(half.z), -kIn);
    const double rxy = std::hypot(x, y), r = std::hypot(rxy, z);
    const Bounds bf = angle_bounds(2 * r, 2 * rxy, 2 * z, p);
    const Bounds bh = angle_bounds(r, rxy, z, p);
    const double dt = std::fabs(static_cast<double>(a.theta - b.theta));
    const double dp = std::fabs(std::remainder(static_cast<double>(a.phi - b.phi), circle));
    ASSERT_LE(dt, to_units(bf.theta + bh.theta, p)) << show(full);
    ASSERT_LE(dp, to_units(bf.phi + bh.phi, p)) << show(full);
    max_dt = std::max(max_dt, dt);
    if (rxy > 0.25) max_dp = std::max(max_dp, dp);
  }
  std::printf("CORDIC v vs v/2: theta max diff %.0f lsb, phi max diff %.0f lsb (|xy| > 0.25)\n",
              max_dt, max_dp);
}

TEST(VectorToAngles, VertexFormatInput) {
  // The angle domain converts l' per vertex with V - 2 = 14 fraction bits: a
  // left shift by 2 into the CORDIC's 16. The same vector at 16 bits gives
  // the same angles.
  const Params p;
  const Tables t = make_tables(p, 32.0);
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<std::int64_t> c(-16384, 16384);
  for (int k = 0; k < 2000; ++k) {
    const FxVec3 v{c(rng), c(rng), c(rng)};
    EXPECT_EQ(vector_to_angles(v, 14, p, t),
              vector_to_angles({4 * v.x, 4 * v.y, 4 * v.z}, 16, p, t))
        << show(v);
  }
}

}  // namespace
}  // namespace bm::model
