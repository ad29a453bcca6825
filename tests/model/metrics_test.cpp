#include "bm/model/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "bm/golden/angular.hpp"

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

CodeImage image(int w, int h, const std::vector<std::uint16_t>& v) {
  CodeImage c(w, h);
  c.data = v;
  return c;
}

golden::Grid<std::uint8_t> mask(int w, int h, const std::vector<std::uint8_t>& v) {
  golden::Grid<std::uint8_t> m(w, h);
  m.data = v;
  return m;
}

TEST(CompareCodes, TinyImageByHand) {
  // Differences 0, 1, 5, 0: max 5, mean 6/4 = 1.5, exact 2/4, within one 3/4,
  // MSE (0 + 1 + 25 + 0)/4 = 6.5, PSNR = 10 log10(255^2 / 6.5) =
  // 10 log10(10003.85) = 40.0017 dB.
  const CodeImage test = image(2, 2, {10, 12, 20, 0});
  const CodeImage ref = image(2, 2, {10, 11, 25, 0});
  const CodeError e = compare_codes(test, ref, mask(2, 2, {1, 1, 1, 1}), 8);
  EXPECT_EQ(e.pixels, 4);
  EXPECT_DOUBLE_EQ(e.max_abs, 5.0);
  EXPECT_DOUBLE_EQ(e.mean_abs, 1.5);
  EXPECT_DOUBLE_EQ(e.exact_percent, 50.0);
  EXPECT_DOUBLE_EQ(e.within_one_percent, 75.0);
  EXPECT_NEAR(e.psnr_db, 40.0017, 1e-4);
  EXPECT_NEAR(e.psnr_db, 10 * std::log10(65025 / 6.5), 1e-12);
  // The error is symmetric in its arguments.
  const CodeError f = compare_codes(ref, test, mask(2, 2, {1, 1, 1, 1}), 8);
  EXPECT_DOUBLE_EQ(f.max_abs, e.max_abs);
  EXPECT_DOUBLE_EQ(f.psnr_db, e.psnr_db);
}

// Signed errors test - reference: 0, +1, -5, 0 (and a masked +9): bias
// -4/4 = -1, histogram from -5: one at -5, two at 0, one at +1.
TEST(CompareCodes, BiasAndSignedHistogramByHand) {
  const CodeImage test = image(5, 1, {10, 12, 20, 0, 9});
  const CodeImage ref = image(5, 1, {10, 11, 25, 0, 0});
  const CodeError e = compare_codes(test, ref, mask(5, 1, {1, 1, 1, 1, 0}), 8);
  EXPECT_DOUBLE_EQ(e.mean_signed, -1.0);
  EXPECT_EQ(e.histogram_min, -5);
  EXPECT_EQ(e.histogram, (std::vector<std::int64_t>{1, 0, 0, 0, 0, 2, 1}));
  EXPECT_EQ(e.pixels_with_error(-5), 1);
  EXPECT_EQ(e.pixels_with_error(0), 2);
  EXPECT_EQ(e.pixels_with_error(9), 0);  // masked
  EXPECT_EQ(e.pixels_with_error(-6), 0);
  // The other direction mirrors it.
  const CodeError f = compare_codes(ref, test, mask(5, 1, {1, 1, 1, 1, 0}), 8);
  EXPECT_DOUBLE_EQ(f.mean_signed, 1.0);
  EXPECT_EQ(f.histogram_min, -1);
  EXPECT_EQ(f.pixels_with_error(5), 1);
  // Full-scale 16-bit errors both ways fit the histogram.
  const CodeError g =
      compare_codes(image(2, 1, {65535, 0}), image(2, 1, {0, 65535}), mask(2, 1, {1, 1}), 16);
  EXPECT_EQ(g.histogram_min, -65535);
  EXPECT_EQ(g.histogram.size(), 2u * 65535 + 1);
  EXPECT_EQ(g.pixels_with_error(65535), 1);
  EXPECT_EQ(g.pixels_with_error(-65535), 1);
}

TEST(CompareCodes, MaskExcludesPixels) {
  // Masking out the pixel that differs by 5 (and a wildly different
  // uncovered one): differences 0, 1, 0 over 3 pixels. MSE 1/3,
  // PSNR = 10 log10(65025 * 3) = 52.902 dB.
  const CodeImage test = image(3, 2, {10, 12, 20, 0, 255, 7});
  const CodeImage ref = image(3, 2, {10, 11, 25, 0, 0, 7});
  const CodeError e = compare_codes(test, ref, mask(3, 2, {1, 1, 0, 1, 0, 0}), 8);
  EXPECT_EQ(e.pixels, 3);
  EXPECT_DOUBLE_EQ(e.max_abs, 1.0);
  EXPECT_DOUBLE_EQ(e.mean_abs, 1.0 / 3);
  EXPECT_NEAR(e.exact_percent, 200.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(e.within_one_percent, 100.0);
  EXPECT_NEAR(e.psnr_db, 52.902, 1e-3);
  // Any non-zero mask value counts as covered.
  const CodeError g = compare_codes(test, ref, mask(3, 2, {9, 255, 0, 1, 0, 0}), 8);
  EXPECT_EQ(g.pixels, 3);
  EXPECT_DOUBLE_EQ(g.psnr_db, e.psnr_db);
}

TEST(CompareCodes, IdenticalIsInfinitePsnr) {
  const CodeImage a = image(2, 2, {1, 2, 3, 255});
  const CodeError e = compare_codes(a, a, mask(2, 2, {1, 1, 1, 1}), 8);
  EXPECT_EQ(e.pixels, 4);
  EXPECT_EQ(e.max_abs, 0.0);
  EXPECT_EQ(e.mean_abs, 0.0);
  EXPECT_EQ(e.exact_percent, 100.0);
  EXPECT_EQ(e.within_one_percent, 100.0);
  EXPECT_EQ(e.psnr_db, std::numeric_limits<double>::infinity());
  // Differences only outside the mask: still identical.
  const CodeImage b = image(2, 2, {1, 2, 3, 0});
  EXPECT_EQ(compare_codes(a, b, mask(2, 2, {1, 1, 1, 0}), 8).psnr_db,
            std::numeric_limits<double>::infinity());
}

TEST(CompareCodes, EmptyMaskAndOtherWidths) {
  const CodeImage a = image(2, 1, {1, 2}), b = image(2, 1, {5, 9});
  const CodeError e = compare_codes(a, b, mask(2, 1, {0, 0}), 8);
  EXPECT_EQ(e.pixels, 0);
  EXPECT_EQ(e.max_abs, 0.0);
  EXPECT_EQ(e.within_one_percent, 0.0);
  // 10-bit peak 1023: one pixel off by 2, one exact: MSE 2,
  // PSNR = 10 log10(1023^2 / 2) = 57.18 dB.
  const CodeImage c = image(2, 1, {1000, 3}), d = image(2, 1, {1002, 3});
  EXPECT_NEAR(compare_codes(c, d, mask(2, 1, {1, 1}), 10).psnr_db,
              10 * std::log10(1023.0 * 1023.0 / 2), 1e-12);
  EXPECT_NEAR(compare_codes(c, d, mask(2, 1, {1, 1}), 10).psnr_db, 57.18, 0.01);
}

TEST(ReferenceCodes, RoundsAndClamps) {
  golden::Image in(8, 1);
  in.data = {-0.5, 0.0, 0.5, 1.0, 1.5, 0.2, 0.998, 0.002};
  // 0.5 * 255 = 127.5 rounds half away from zero to 128; 0.2 * 255 = 51;
  // 0.998 * 255 = 254.49 -> 254; 0.002 * 255 = 0.51 -> 1. Out of [0, 1]
  // clamps.
  const CodeImage c = reference_codes(in, 8);
  EXPECT_EQ(c.width, 8);
  EXPECT_EQ(c.height, 1);
  EXPECT_EQ(c.data, (std::vector<std::uint16_t>{0, 0, 128, 255, 255, 51, 254, 1}));
  // 4 bits: 15 codes: 0.5 -> 7.5 -> 8; 0.2 -> 3; 0.998 -> 14.97 -> 15.
  EXPECT_EQ(reference_codes(in, 4).data, (std::vector<std::uint16_t>{0, 0, 8, 15, 15, 3, 15, 0}));
  // 16 bits: 65535 codes.
  EXPECT_EQ(reference_codes(in, 16).data[3], 65535);
  EXPECT_EQ(reference_codes(in, 16).data[2], 32768);
}

TEST(Percentile, NearestRank) {
  // Nearest rank: the ceil(p/100 n)-th smallest, the smallest for p = 0.
  const std::vector<double> v{35, 20, 50, 15, 40};  // sorted: 15 20 35 40 50
  EXPECT_EQ(percentile(v, 0), 15);
  EXPECT_EQ(percentile(v, 5), 15);   // rank ceil(0.25) = 1
  EXPECT_EQ(percentile(v, 20), 15);  // rank 1
  EXPECT_EQ(percentile(v, 30), 20);  // rank ceil(1.5) = 2
  EXPECT_EQ(percentile(v, 40), 20);  // rank 2
  EXPECT_EQ(percentile(v, 50), 35);  // rank ceil(2.5) = 3
  EXPECT_EQ(percentile(v, 99), 50);  // rank ceil(4.95) = 5
  EXPECT_EQ(percentile(v, 100), 50);
  EXPECT_EQ(percentile({7}, 50), 7);
  EXPECT_EQ(percentile({}, 50), 0);
  // 100 values 1..100: rank ceil(p) for p = 99.5 and 0.5.
  std::vector<double> w;
  for (int k = 100; k >= 1; --k) w.push_back(k);
  EXPECT_EQ(percentile(w, 99.5), 100);
  EXPECT_EQ(percentile(w, 0.5), 1);
  EXPECT_EQ(percentile(w, 99), 99);
  EXPECT_EQ(percentile(w, 50), 50);
}

// BUG (model/src/metrics.cpp:72): the rank is computed as
// ceil(p / 100.0 * n), and p / 100.0 is inexact in binary: for n = 100 and
// p = 7, 14, 28, 55, 56, p / 100.0 * 100 is one ulp above the integer, so
// the rank is p + 1 and the p-th percentile of 1..100 comes out as p + 1
// (e.g. percentile(1..100, 7) = 8, expected 7 by nearest rank: the
// ceil(7/100 * 100) = 7th smallest). ceil(p * n / 100.0) is exact whenever
// p * n is an integer. Disabled until the code is fixed.
TEST(Percentile, IntegerRanksAreExact) {
  std::vector<double> w;
  for (int k = 100; k >= 1; --k) w.push_back(k);
  for (int p = 1; p <= 100; ++p) EXPECT_EQ(percentile(w, p), p) << "p = " << p;
  // 200 values: the p-th percentile is the (2p)-th smallest.
  std::vector<double> v;
  for (int k = 1; k <= 200; ++k) v.push_back(k);
  for (int p = 1; p <= 100; ++p) EXPECT_EQ(percentile(v, p), 2 * p) << "p = " << p;
}

TEST(TexelNormalError, ZeroOnTheCodeGrid) {
  // Normals whose angles are exact codes: theta = c (pi/2) / 2^T,
  // phi = d 2 pi / 2^P. The quantization returns the same codes, so the
  // error is only the double rounding of the trigonometry (~1e-6 degrees).
  const Params p;
  golden::NormalMap m(32, 16);
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 32; ++i) {
      const double theta = (j * 61 % 1024) * (kPi / 2) / 1024;
      const double phi = ((i * 37 + j) % 1024 - 512) * 2 * kPi / 1024;
      m.at(i, j) = golden::from_angles({theta, phi});
    }
  }
  const AngleError e = texel_normal_error(m, p);
  EXPECT_LT(e.max_degrees, 1e-5);
  EXPECT_LE(e.p99_degrees, e.max_degrees);
  // Length does not matter: the normal is normalized first.
  for (auto& n : m.data) n = 3.0 * n;
  EXPECT_LT(texel_normal_error(m, p).max_degrees, 1e-5);
}

TEST(TexelNormalError, BoundedByTheCodeResolution) {
  // Rounding theta to a code of (pi/2) / 2^T errs by at most half a step,
  // phi by half of 2 pi / 2^P. Moving along the meridian by d_theta and then
  // along the parallel by sin(theta) d_phi reaches the quantized normal, so
  // the angle between them is at most d_theta + d_phi. Defaults:
  // 90/2048 + 360/2048 = 0.22 degrees.
  for (const int bits : {6, 8, 10}) {
    Params p;
    p.host.texel_theta_bits = bits;
    p.host.texel_phi_bits = bits;
    const double bound = 90.0 / std::ldexp(1.0, bits + 1) + 360.0 / std::ldexp(1.0, bits + 1);
    std::mt19937_64 rng(static_cast<std::uint64_t>(bits));
    std::uniform_real_distribution<double> g(-3.0, 3.0);
    golden::NormalMap m(64, 64);
    for (auto& n : m.data) n = golden::normalize({-g(rng), -g(rng), 1.0});
    const AngleError e = texel_normal_error(m, p);
    EXPECT_LE(e.max_degrees, bound) << bits;
    EXPECT_GT(e.max_degrees, bound / 10) << "random normals do hit the quantization";
    EXPECT_LE(e.p99_degrees, e.max_degrees);
  }
  // theta just below pi/2 rounds to 2^T, saturates to 2^T - 1: one whole
  // theta step (plus half a phi step) then.
  Params p;
  golden::NormalMap m(1, 1);
  m.at(0, 0) = golden::normalize({1.0, 0.0, 1e-6});
  const AngleError e = texel_normal_error(m, p);
  EXPECT_NEAR(e.max_degrees, 90.0 / 1024, 1e-3);
  EXPECT_LE(e.max_degrees, 90.0 / 1024 + 360.0 / 2048);
  EXPECT_EQ(texel_normal_error(golden::NormalMap{}, p).max_degrees, 0.0);
}

}  // namespace
}  // namespace bm::model
