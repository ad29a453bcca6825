#include "bm/model/light_unit.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace bm::model {
namespace {

// s2.14 (frame, host vectors, l' per vertex with the defaults).
constexpr std::int64_t kOne14 = 1 << 14;
// s2.16 (interpolated l' with the defaults).
constexpr std::int64_t kOne16 = 1 << 16;
constexpr std::int64_t kMax16 = (1 << 17) - 1;  // +2 - lsb in s2.16
constexpr std::int64_t kMin16 = -(1 << 17);     // -2 in s2.16

const FxFrame kIdentity{{kOne14, 0, 0}, {0, kOne14, 0}, {0, 0, kOne14}};

// For failure messages (gtest cannot find an operator<< in this unnamed
// namespace by argument-dependent lookup).
std::string show(FxVec3 v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

double length(FxVec3 v, int frac) {
  const double x = std::ldexp(static_cast<double>(v.x), -frac);
  const double y = std::ldexp(static_cast<double>(v.y), -frac);
  const double z = std::ldexp(static_cast<double>(v.z), -frac);
  return std::sqrt(x * x + y * y + z * z);
}

// ---------------------------------------------------------------- L1 rotate

TEST(LightUnitRotate, IdentityFrameReturnsTheVector) {
  // M v = 2^14 v with 28 fraction bits, narrowed by 14: exact.
  const Params p;
  for (const FxVec3 v : {FxVec3{kOne14, 0, 0}, FxVec3{-12345, 6789, 1}, FxVec3{32767, -32768, 0}}) {
    bool sat = false;
    EXPECT_EQ(rotate_into_frame(kIdentity, v, p, &sat), v) << show(v);
    EXPECT_FALSE(sat);
  }
}

TEST(LightUnitRotate, IdentityFrameRequantizesToNarrowerVertexFormat) {
  // vertex_bits 12: s2.10, the product's 28 fraction bits narrowed by 18, i.e.
  // v (14 fraction bits) divided by 16 with convergent rounding.
  Params p;
  p.light_unit.vertex_bits = 12;
  bool sat = false;
  // 1000 / 16 = 62.5 -> 62 (even); 1016 / 16 = 63.5 -> 64 (even);
  // -1000 / 16 = -62.5 -> -62; 1001 / 16 = 62.5625 -> 63.
  EXPECT_EQ(rotate_into_frame(kIdentity, {1000, 1016, -1000}, p, &sat), (FxVec3{62, 64, -62}));
  EXPECT_EQ(rotate_into_frame(kIdentity, {1001, 0, kOne14}, p, &sat), (FxVec3{63, 0, 1024}));
  EXPECT_FALSE(sat);
  // vertex_bits 20: s2.18, an exact left shift by 4.
  p.light_unit.vertex_bits = 20;
  EXPECT_EQ(rotate_into_frame(kIdentity, {1000, -3, kOne14}, p, &sat),
            (FxVec3{16000, -48, kOne14 * 16}));
  EXPECT_FALSE(sat);
}

TEST(LightUnitRotate, NinetyDegreesAboutZ) {
  // Tangent t = +y, bitangent b = -x, normal n = +z (a frame turned 90
  // degrees about z): l' = (t.l, b.l, n.l) = (l_y, -l_x, l_z).
  const FxFrame m{{0, kOne14, 0}, {-kOne14, 0, 0}, {0, 0, kOne14}};
  const Params p;
  bool sat = false;
  EXPECT_EQ(rotate_into_frame(m, {kOne14, 0, 0}, p, &sat), (FxVec3{0, -kOne14, 0}));
  EXPECT_EQ(rotate_into_frame(m, {0, kOne14, 0}, p, &sat), (FxVec3{kOne14, 0, 0}));
  EXPECT_EQ(rotate_into_frame(m, {1111, -2222, 3333}, p, &sat), (FxVec3{-2222, -1111, 3333}));
  EXPECT_FALSE(sat);
}

TEST(LightUnitRotate, FortyFiveDegreeFrameByHand) {
  // 1/sqrt(2) in s2.14: 0.70710678 * 16384 = 11585.24 -> 11585.
  // t = (c, c, 0), b = (-c, c, 0), n = (0, 0, 1); l = (c, 0, c).
  //   t.l = 11585^2 = 134212225 (28 fraction bits). / 2^14 = 8191.664:
  //     floor 8191, remainder 134212225 - 8191 * 16384 = 10881 > 8192 -> 8192.
  //   b.l = -134212225: floor -8192, remainder 5503 < 8192 -> -8192.
  //   n.l = 16384 * 11585 -> exactly 11585.
  const std::int64_t c = 11585;
  const FxFrame m{{c, c, 0}, {-c, c, 0}, {0, 0, kOne14}};
  const Params p;
  bool sat = false;
  EXPECT_EQ(rotate_into_frame(m, {c, 0, c}, p, &sat), (FxVec3{8192, -8192, 11585}));
  EXPECT_FALSE(sat);
}

TEST(LightUnitRotate, RoundingModesAtAnExactTie) {
  // Row t = (1/2, 0, 0): t.v = 2^13 v_x with 28 fraction bits, narrowed by
  // 14 bits: v_x / 2, a tie for every odd v_x.
  const FxFrame m{{kOne14 / 2, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  struct Case {
    std::int64_t vx, truncate, half_up, convergent;
  };
  for (const Case& k : {Case{1, 0, 1, 0}, Case{3, 1, 2, 2}, Case{-1, -1, 0, 0},
                        Case{-3, -2, -1, -2}, Case{5, 2, 3, 2}, Case{4, 2, 2, 2}}) {
    Params p;
    p.light_unit.vertex_rounding = Rounding::kTruncate;
    EXPECT_EQ(rotate_into_frame(m, {k.vx, 0, 0}, p, nullptr).x, k.truncate) << k.vx;
    p.light_unit.vertex_rounding = Rounding::kRoundHalfUp;
    EXPECT_EQ(rotate_into_frame(m, {k.vx, 0, 0}, p, nullptr).x, k.half_up) << k.vx;
    p.light_unit.vertex_rounding = Rounding::kConvergent;
    EXPECT_EQ(rotate_into_frame(m, {k.vx, 0, 0}, p, nullptr).x, k.convergent) << k.vx;
  }
}

TEST(LightUnitRotate, NonUnitInputSaturates) {
  // All components at +2 - lsb (32767). Through the 45-degree frame:
  //   t.v = 2 * 11585 * 32767 / 2^14 = 46339.6 > 32767 -> saturates to 32767;
  //   b.v = 0; n.v = 32767 (fits).
  const std::int64_t c = 11585;
  const FxFrame m{{c, c, 0}, {-c, c, 0}, {0, 0, kOne14}};
  const Params p;
  bool sat = false;
  EXPECT_EQ(rotate_into_frame(m, {32767, 32767, 32767}, p, &sat), (FxVec3{32767, 0, 32767}));
  EXPECT_TRUE(sat);
  // The negative end: -2 in every component -> t.v = -46341 -> -32768.
  sat = false;
  EXPECT_EQ(rotate_into_frame(m, {-32768, -32768, -32768}, p, &sat), (FxVec3{-32768, 0, -32768}));
  EXPECT_TRUE(sat);
  // The flag is sticky: a later in-range call does not clear it.
  EXPECT_EQ(rotate_into_frame(kIdentity, {1, 2, 3}, p, &sat), (FxVec3{1, 2, 3}));
  EXPECT_TRUE(sat);
  // A null flag is allowed.
  EXPECT_EQ(rotate_into_frame(m, {32767, 32767, 32767}, p, nullptr).x, 32767);
}

TEST(LightUnitRotate, RandomUnitVectorsNeverSaturate) {
  // A rotation of a unit vector has components in [-1, 1]; quantization of
  // the frame and vector to s2.14 (0.5 lsb each, 3 terms) can take a
  // component past 1 by a few lsb only, far below 2.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Params p;
  auto q = [](double x) { return static_cast<std::int64_t>(std::nearbyint(x * kOne14)); };
  for (int k = 0; k < 2000; ++k) {
    // A random rotation from two random unit vectors (Gram-Schmidt).
    double a[3] = {u(rng), u(rng), u(rng)}, b[3] = {u(rng), u(rng), u(rng)};
    double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& x : a) x /= la;
    const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for (int i = 0; i < 3; ++i) b[i] -= d * a[i];
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    for (double& x : b) x /= lb;
    const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]};
    double v[3] = {u(rng), u(rng), u(rng)};
    const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (double& x : v) x /= lv;
    const FxFrame m{
        {q(a[0]), q(a[1]), q(a[2])}, {q(b[0]), q(b[1]), q(b[2])}, {q(c[0]), q(c[1]), q(c[2])}};
    bool sat = false;
    const FxVec3 r = rotate_into_frame(m, {q(v[0]), q(v[1]), q(v[2])}, p, &sat);
    ASSERT_FALSE(sat);
    // Each component: the exact rotation plus at most 3 (0.5 + 0.5) lsb of
    // input quantization (|M| <= 1, |v| <= 1) plus 0.5 lsb of narrowing.
    const double exact[3] = {a[0] * v[0] + a[1] * v[1] + a[2] * v[2],
                             b[0] * v[0] + b[1] * v[1] + b[2] * v[2],
                             c[0] * v[0] + c[1] * v[1] + c[2] * v[2]};
    const std::int64_t got[3] = {r.x, r.y, r.z};
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(got[i], exact[i] * kOne14, 3.5 + 1e-6);
  }
}

// ------------------------------------------------------------ first weight

TEST(LightUnitWeights, FirstWeightMakesTheSumOne) {
  const Params p;  // u1.16: one is 65536
  EXPECT_EQ(first_weight(0, 0, p), 65536);
  EXPECT_EQ(first_weight(16384, 16384, p), 32768);
  EXPECT_EQ(first_weight(21845, 21845, p), 21846);
  EXPECT_EQ(first_weight(65536, 0, p), 0);
  EXPECT_EQ(first_weight(30000, 35536, p), 0);
  for (std::int64_t w1 = 0; w1 <= 65536; w1 += 4099) {
    for (std::int64_t w2 = 0; w1 + w2 <= 65536; w2 += 3001) {
      EXPECT_EQ(first_weight(w1, w2, p) + w1 + w2, 65536);
    }
  }
  // Host rounding can make w1 + w2 exceed one: w0 clamps to 0, never negative.
  EXPECT_EQ(first_weight(32769, 32768, p), 0);
  EXPECT_EQ(first_weight(131071, 131071, p), 0);
  Params q;
  q.host.bary_frac_bits = 8;
  EXPECT_EQ(first_weight(100, 100, q), 56);
  EXPECT_EQ(first_weight(200, 100, q), 0);
}

// --------------------------------------------------------- L2 interpolate

TEST(LightUnitInterpolate, IdenticalVectorsReturnTheVector) {
  // Weights summing to 2^16: acc = 2^16 v with 16 + 14 fraction bits; to s2.16
  // that is a right shift by 14, i.e. v << 2 exactly (16 fraction bits).
  const Params p;
  const FxVec3 v{-12345, 16384, 777};
  for (const std::array<std::int64_t, 3> w : {std::array<std::int64_t, 3>{65536, 0, 0},
                                              {21846, 21845, 21845},
                                              {1, 2, 65533},
                                              {0, 0, 65536}}) {
    bool sat = false;
    EXPECT_EQ(interpolate({v, v, v}, w, p, &sat), (FxVec3{v.x * 4, v.y * 4, v.z * 4}));
    EXPECT_FALSE(sat);
  }
  // interp_bits = vertex_bits: the same format, the same raw values.
  Params q;
  q.light_unit.interp_bits = 16;
  EXPECT_EQ(interpolate({v, v, v}, {21846, 21845, 21845}, q, nullptr), v);
}

TEST(LightUnitInterpolate, EdgeMidpointByHand) {
  // w = (1/2, 1/2, 0) between +x and +y: (0.5, 0.5, 0), length 0.707 (the
  // shortening of interpolated unit vectors). In s2.16: 32768.
  const Params p;
  const FxVec3 x{kOne14, 0, 0}, y{0, kOne14, 0}, z{0, 0, kOne14};
  EXPECT_EQ(interpolate({x, y, z}, {32768, 32768, 0}, p, nullptr), (FxVec3{32768, 32768, 0}));
  // Centroid-ish: w = (21846, 21845, 21845) -> each component w_k 2^14 >> 14.
  EXPECT_EQ(interpolate({x, y, z}, {21846, 21845, 21845}, p, nullptr),
            (FxVec3{21846, 21845, 21845}));
}

TEST(LightUnitInterpolate, RoundingAtTheMidpoint) {
  // interp_bits 16: acc has 30 fraction bits, s2.14 keeps 14: shift by 16.
  // w = (1/2, 1/2): acc = 2^15 (a + b), i.e. (a + b) / 2 with a tie when
  // a + b is odd.
  Params p;
  p.light_unit.interp_bits = 16;
  const std::array<std::int64_t, 3> w{32768, 32768, 0};
  const FxVec3 a{1, 2, -1}, b{0, 1, -2}, c{};
  // (1 + 0) / 2 = 0.5, (2 + 1) / 2 = 1.5, (-1 - 2) / 2 = -1.5.
  p.light_unit.interp_rounding = Rounding::kConvergent;
  EXPECT_EQ(interpolate({a, b, c}, w, p, nullptr), (FxVec3{0, 2, -2}));
  p.light_unit.interp_rounding = Rounding::kRoundHalfUp;
  EXPECT_EQ(interpolate({a, b, c}, w, p, nullptr), (FxVec3{1, 2, -1}));
  p.light_unit.interp_rounding = Rounding::kTruncate;
  EXPECT_EQ(interpolate({a, b, c}, w, p, nullptr), (FxVec3{0, 1, -2}));
}

TEST(LightUnitInterpolate, OppositeVectorsGiveZero) {
  const Params p;
  const FxVec3 v{9000, -7000, 11000}, minus_v{-9000, 7000, -11000};
  bool sat = false;
  EXPECT_EQ(interpolate({v, minus_v, v}, {32768, 32768, 0}, p, &sat), (FxVec3{0, 0, 0}));
  EXPECT_FALSE(sat);
}

TEST(LightUnitInterpolate, WeightsAboveOneSaturate) {
  // w1 = w2 = 1 (the host's rounding gone wrong) on 1.5: acc = 3 -> above
  // the s2.16 range, saturates; -1.5 -> -3 saturates to -2.
  const Params p;
  const FxVec3 v{kOne14 * 3 / 2, -kOne14 * 3 / 2, 0};
  bool sat = false;
  EXPECT_EQ(interpolate({v, v, v}, {0, 65536, 65536}, p, &sat), (FxVec3{kMax16, kMin16, 0}));
  EXPECT_TRUE(sat);
}

// ----------------------------------------------------------- renormalize

Tables tables_for(const Params& p) { return make_tables(p, 32.0); }

TEST(LightUnitRenormalize, OffIsTheIdentity) {
  const Params p;
  const Tables t = tables_for(p);
  for (const FxVec3 v : {FxVec3{1, 2, 3}, FxVec3{kMax16, kMin16, 0}, FxVec3{}}) {
    bool sat = false;
    EXPECT_EQ(renormalize(v, p, t, &sat), v);
    EXPECT_FALSE(sat);
  }
}

// Length error bounds, with f = interp_bits - 2 fraction bits of the vector,
// a = renorm_addr_bits address bits, e = renorm_entry_bits - 2 fraction
// bits of the 1/sqrt entries. A rounding of the datapath errs by half an lsb
// in the nearest modes and by up to a whole lsb when truncating (the table
// entries themselves are always rounded to nearest).
double rounding_lsb(const Params& p) {
  return p.light_unit.renorm_rounding == Rounding::kTruncate ? 1.0 : 0.5;
}

// table: m = |v|^2 4^s in [1/4, 1) selects the bucket [m0, m0 + 1/N),
// N = 2^a, whose entry is y = 1/sqrt(m_mid) of its midpoint. The output length
// is |v| 2^s y = sqrt(m) y = sqrt(m / m_mid) = sqrt(1 + eta) with
// m = m_mid (1 + eta), |eta| <= (1/(2N)) / m_mid <= 2/N, and
// |sqrt(1 + eta) - 1| <= |eta| / (2 sqrt(1 - |eta|)) <= (1/N) / sqrt(1 - 2/N).
// The entry's rounding adds 2^-(e+1) relative (y >= 1), and rounding each
// output component to f bits adds at most sqrt(3) r 2^-f to the length.
double table_relative_error(const Params& p) {
  const double n = std::ldexp(1.0, p.light_unit.renorm_addr_bits);
  return (1.0 / n) / std::sqrt(1.0 - 2.0 / n) +
         std::ldexp(1.0, -(p.light_unit.renorm_entry_bits - 1));
}
double output_rounding(const Params& p) {
  return std::sqrt(3.0) * rounding_lsb(p) * std::ldexp(1.0, -(p.light_unit.interp_bits - 2));
}
double table_bound(const Params& p) { return table_relative_error(p) + output_rounding(p); }

// newton: y1 = y0 (3 - m y0^2) / 2 with y0 = (1 + eps) / sqrt(m) gives
// y1 sqrt(m) = 1 - 3/2 eps^2 - 1/2 eps^3: relative error <= 1.5 eps^2 +
// 0.5 |eps|^3 with eps the table's relative error. The four roundings at e
// bits, r lsb each: m_e's times y2 <= 4 gives 4 r lsb in t, y2's times
// m_e < 1 gives r, t's own r: |dt| <= 6 r lsb; y1 moves by y0/2 <= 1 times
// that, plus its own r: 7 r 2^-e relative (y1 >= ~1). Plus the output
// components' rounding as above.
double newton_bound(const Params& p) {
  const int e = p.light_unit.renorm_entry_bits - 2;
  const double eps = table_relative_error(p);
  return 1.5 * eps * eps + 0.5 * eps * eps * eps + 7 * rounding_lsb(p) * std::ldexp(1.0, -e) +
         output_rounding(p);
}

void expect_unit_after_renormalize(Params p, Renormalize mode, int count) {
  p.light_unit.renormalize = mode;
  const double bound = mode == Renormalize::kTable ? table_bound(p) : newton_bound(p);
  const int f = p.light_unit.interp_bits - 2;
  const double one = std::ldexp(1.0, f);
  const Tables t = tables_for(p);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> len(0.3, 1.2);
  double worst = 0.0, worst_dir = 0.0;
  for (int k = 0; k < count; ++k) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double l = len(rng);
    const FxVec3 v{std::llround(d[0] / dl * l * one), std::llround(d[1] / dl * l * one),
                   std::llround(d[2] / dl * l * one)};
    bool sat = false;
    const FxVec3 r = renormalize(v, p, t, &sat);
    ASSERT_FALSE(sat) << show(v);
    const double rl = length(r, f);
    worst = std::max(worst, std::fabs(rl - 1.0));
    ASSERT_LE(std::fabs(rl - 1.0), bound) << show(v) << " -> " << show(r);
    // The direction is kept: every component is scaled by the same y 2^s, so
    // the angle to v comes from rounding the components only (output_rounding
    // against a vector of length >= 1 - bound).
    const double vl = length(v, f);
    const double cosang = (static_cast<double>(v.x) * r.x + static_cast<double>(v.y) * r.y +
                           static_cast<double>(v.z) * r.z) /
                          (vl * rl * one * one);
    const double ang = std::acos(std::min(1.0, cosang));
    worst_dir = std::max(worst_dir, ang);
    // (1e-7: acos near 1 loses half the digits of the double cosine.)
    ASSERT_LE(ang, output_rounding(p) / (1 - bound) + 1e-7) << show(v);
  }
  std::printf(
      "renormalize %s (I %d, a %d, entry %d): max | |v| - 1 | = %.3g (bound %.3g), max angle "
      "%.3g rad\n",
      to_string(mode).c_str(), p.light_unit.interp_bits, p.light_unit.renorm_addr_bits,
      p.light_unit.renorm_entry_bits, worst, bound, worst_dir);
}

TEST(LightUnitRenormalize, TableBringsShortVectorsToUnitLength) {
  Params p;
  p.light_unit.renormalize = Renormalize::kTable;
  // Defaults: 1/256 / sqrt(1 - 2/256) + 2^-15 + sqrt(3) 2^-17 = 3.97e-3.
  const double bound = table_bound(p);
  EXPECT_LT(bound, 4.0e-3);
  expect_unit_after_renormalize(p, Renormalize::kTable, 20000);
}

TEST(LightUnitRenormalize, NewtonBringsShortVectorsToUnitLength) {
  Params p;
  p.light_unit.renormalize = Renormalize::kNewton;
  // Defaults: 1.5 (3.95e-3)^2 + 3.5 2^-14 + sqrt(3) 2^-17 = 2.5e-4, about
  // sixteen times tighter than the table alone.
  const double bound = newton_bound(p);
  EXPECT_LT(bound, 2.6e-4);
  expect_unit_after_renormalize(p, Renormalize::kNewton, 20000);
}

TEST(LightUnitRenormalize, OtherWidthsWithinTheirBounds) {
  // The derivation holds for any widths: the smallest and largest
  // addresses, narrow and wide entries and vectors, and other roundings.
  struct Set {
    int interp_bits, addr_bits, entry_bits;
    Rounding rounding;
  };
  for (const Set& s :
       {Set{12, 3, 8, Rounding::kConvergent}, Set{26, 16, 24, Rounding::kRoundHalfUp},
        Set{18, 6, 12, Rounding::kTruncate}, Set{20, 12, 20, Rounding::kConvergent},
        Set{8, 5, 10, Rounding::kRoundHalfUp}}) {
    Params p;
    p.light_unit.interp_bits = s.interp_bits;
    p.light_unit.renorm_addr_bits = s.addr_bits;
    p.light_unit.renorm_entry_bits = s.entry_bits;
    p.light_unit.renorm_rounding = s.rounding;
    for (const Renormalize mode : {Renormalize::kTable, Renormalize::kNewton}) {
      SCOPED_TRACE(::testing::Message() << to_string(mode) << " I " << s.interp_bits << " a "
                                        << s.addr_bits << " entry " << s.entry_bits);
      validate(p);
      expect_unit_after_renormalize(p, mode, 3000);
    }
  }
}

TEST(LightUnitRenormalize, ZeroVectorUnchanged) {
  for (const Renormalize mode : {Renormalize::kTable, Renormalize::kNewton}) {
    Params p;
    p.light_unit.renormalize = mode;
    const Tables t = tables_for(p);
    bool sat = false;
    EXPECT_EQ(renormalize({0, 0, 0}, p, t, &sat), (FxVec3{0, 0, 0}));
    EXPECT_FALSE(sat);
  }
}

TEST(LightUnitRenormalize, FullScaleAndTinyInputsNeitherWrapNorSaturate) {
  // The output of a renormalization is a unit vector, so with any valid
  // table it fits s2.f (|component| <= 1 + bound < 2): full-scale inputs
  // (|v| up to 2 sqrt(3), so s < 0 and m is a right shift of |v|^2) must come
  // out as unit vectors with their signs, neither wrapped nor saturated.
  // The same for the smallest non-zero inputs (s large, m a left shift).
  for (const Renormalize mode : {Renormalize::kTable, Renormalize::kNewton}) {
    Params p;
    p.light_unit.renormalize = mode;
    const Tables t = tables_for(p);
    const double bound = mode == Renormalize::kTable ? table_bound(p) : newton_bound(p);
    const double r3 = 1.0 / std::sqrt(3.0);
    struct Case {
      FxVec3 v;
      double ux, uy, uz;  // expected unit vector
    };
    for (const Case& c :
         {Case{{kMax16, kMax16, kMax16}, r3, r3, r3}, Case{{kMin16, kMin16, kMin16}, -r3, -r3, -r3},
          Case{{kMin16, 0, 0}, -1, 0, 0}, Case{{0, kMax16, 0}, 0, 1, 0},
          Case{{kMax16, kMin16, kMax16}, r3, -r3, r3}, Case{{0, 0, 1}, 0, 0, 1},
          Case{{0, -1, 0}, 0, -1, 0}, Case{{1, 1, 1}, r3, r3, r3},
          Case{{-1, 1, -1}, -r3, r3, -r3}}) {
      SCOPED_TRACE(::testing::Message() << to_string(mode) << " " << show(c.v));
      bool sat = false;
      const FxVec3 r = renormalize(c.v, p, t, &sat);
      EXPECT_FALSE(sat);
      // Each component within the length bound of the exact unit vector, plus
      // half an lsb (the tiny inputs are exact multiples of the direction).
      const double tol = bound + std::ldexp(1.0, -17);
      EXPECT_NEAR(std::ldexp(static_cast<double>(r.x), -16), c.ux, tol) << show(r);
      EXPECT_NEAR(std::ldexp(static_cast<double>(r.y), -16), c.uy, tol) << show(r);
      EXPECT_NEAR(std::ldexp(static_cast<double>(r.z), -16), c.uz, tol) << show(r);
    }
  }
}

TEST(LightUnitRenormalize, UnitInputStaysUnitOnTheBucketEdges) {
  // |v|^2 exactly 1/4, 1/2 and 1 (the ends of the m range and its even/odd
  // exponent boundary): m = 1/4 -> index 0, m just below 1 -> the last entry.
  for (const Renormalize mode : {Renormalize::kTable, Renormalize::kNewton}) {
    Params p;
    p.light_unit.renormalize = mode;
    const Tables t = tables_for(p);
    const double bound = mode == Renormalize::kTable ? table_bound(p) : newton_bound(p);
    for (const FxVec3 v :
         {FxVec3{kOne16, 0, 0}, FxVec3{kOne16 / 2, 0, 0}, FxVec3{kOne16 / 2, kOne16 / 2, 0},
          FxVec3{kOne16 - 1, 0, 0}, FxVec3{0, 0, 2 * kOne16 - 1}, FxVec3{0, 0, 2 * kOne16 / 3}}) {
      const FxVec3 r = renormalize(v, p, t, nullptr);
      EXPECT_NEAR(length(r, 16), 1.0, bound)
          << to_string(mode) << " " << show(v) << " -> " << show(r);
    }
  }
}

// ------------------------------------------------------ angle-domain L2

TEST(LightUnitInterpolateAngles, PhiWrapTakesTheShortArc) {
  // A = 12: pi - 1 lsb = 2047, -pi + 1 lsb = -2047. d1 = wrap(-2047 - 2047)
  // = wrap(-4094) = +2: the short arc across the cut. Midpoint:
  // 2047 + 1 = 2048 -> wraps to -2048 = -pi (+-pi), not 0.
  const Params p;
  const FxAngles a0{100, 2047}, a1{300, -2047}, a2{0, 0};
  const FxAngles mid = interpolate_angles({a0, a1, a2}, {32768, 32768, 0}, p);
  EXPECT_EQ(mid.phi, -2048);
  EXPECT_EQ(mid.theta, 200);
  // A quarter of the way: 2047 + round(0.5) (convergent: 0) = 2047;
  // three quarters: 2047 + round(1.5) = 2047 + 2 -> -2047.
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {49152, 16384, 0}, p).phi, 2047);
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {16384, 49152, 0}, p).phi, -2047);
  // Wider: pi - 0.1 and -pi + 0.1 rad. The midpoint is within one lsb of pi.
  const std::int64_t e = 67;  // 0.1 rad = 65.2 lsb of 2 pi / 4096
  const FxAngles b0{0, 2048 - e}, b1{0, -2048 + e};
  const FxAngles m = interpolate_angles({b0, b1, a2}, {32768, 32768, 0}, p);
  EXPECT_EQ(m.phi, -2048);
  // All three vertices around the cut.
  const FxAngles c0{0, -2040}, c1{0, 2040}, c2{0, -2030};
  // d1 = wrap(2040 + 2040) = -16, d2 = 10; w = 1/4, 1/4, 1/2 -> -4 + 5 = +1.
  EXPECT_EQ(interpolate_angles({c0, c1, c2}, {16384, 16384, 32768}, p).phi, -2039);
}

TEST(LightUnitInterpolateAngles, ThetaIsInterpolatedPlainly) {
  const Params p;
  const FxAngles a0{0, 0}, a1{1024, 0}, a2{2048, 0};
  // theta = w . (0, 1024, 2048) / 2^16.
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {65536, 0, 0}, p).theta, 0);
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {0, 0, 65536}, p).theta, 2048);
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {21846, 21845, 21845}, p).theta, 1024);
  // w = (1/2, 1/4, 1/4): 0.25 * 1024 + 0.25 * 2048 = 768.
  EXPECT_EQ(interpolate_angles({a0, a1, a2}, {32768, 16384, 16384}, p).theta, 768);
  // Rounding: theta0 = 1, theta1 = 0, w = 1/2 -> 0.5: convergent 0, half-up 1.
  Params q;
  const FxAngles t0{1, 0}, t1{0, 0};
  EXPECT_EQ(interpolate_angles({t0, t1, t1}, {32768, 32768, 0}, q).theta, 0);
  q.light_unit.interp_rounding = Rounding::kRoundHalfUp;
  EXPECT_EQ(interpolate_angles({t0, t1, t1}, {32768, 32768, 0}, q).theta, 1);
  // Theta is never wrapped: pi stays pi (2048 would wrap to -pi as a phi).
  EXPECT_EQ(interpolate_angles({a2, a2, a2}, {21846, 21845, 21845}, p).theta, 2048);
}

TEST(LightUnitInterpolateAngles, RandomAgainstFloat) {
  // phi within half an lsb (the one rounding) of phi0 plus the weighted short
  // arcs computed in double.
  const Params p;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::int64_t> phi(-2048, 2047), theta(0, 2048), w(0, 65536);
  for (int k = 0; k < 20000; ++k) {
    const std::array<FxAngles, 3> a{FxAngles{theta(rng), phi(rng)}, FxAngles{theta(rng), phi(rng)},
                                    FxAngles{theta(rng), phi(rng)}};
    const std::int64_t w1 = w(rng), w2 = std::min<std::int64_t>(w(rng), 65536 - w1);
    const std::array<std::int64_t, 3> ws{65536 - w1 - w2, w1, w2};
    const FxAngles r = interpolate_angles(a, ws, p);
    auto arc = [](std::int64_t d) {
      d = ((d % 4096) + 4096) % 4096;
      return d >= 2048 ? d - 4096 : d;
    };
    const double exact_phi = a[0].phi + (ws[1] * static_cast<double>(arc(a[1].phi - a[0].phi)) +
                                         ws[2] * static_cast<double>(arc(a[2].phi - a[0].phi))) /
                                            65536.0;
    const double dphi = std::remainder(r.phi - exact_phi, 4096.0);
    ASSERT_LE(std::fabs(dphi), 0.5) << k;
    ASSERT_GE(r.phi, -2048);
    ASSERT_LT(r.phi, 2048);
    const double exact_theta =
        (ws[0] * static_cast<double>(a[0].theta) + ws[1] * static_cast<double>(a[1].theta) +
         ws[2] * static_cast<double>(a[2].theta)) /
        65536.0;
    ASSERT_LE(std::fabs(r.theta - exact_theta), 0.5) << k;
  }
}

}  // namespace
}  // namespace bm::model
