#include "bm/model/tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Slack for the double evaluation of the reference values: every entry is
// below 2^24, where a double is good to ~1e-9 LSB after a few operations.
constexpr double kFloatSlack = 1e-6;

struct CosSet {
  int angle_bits, cos_addr_bits, cos_entry_bits;
};

// Exhaustive over every entry of a few cosine tables, from the smallest
// allowed to the largest (2^16 entries; 24-bit entries).
TEST(Tables, CosineEntriesAreRoundedMidpointsBelowOne) {
  for (const CosSet& c : {CosSet{12, 10, 12}, CosSet{12, 8, 12}, CosSet{6, 2, 4},
                          CosSet{18, 16, 16}, CosSet{14, 12, 24}}) {
    SCOPED_TRACE(::testing::Message() << "A " << c.angle_bits << " cos_addr " << c.cos_addr_bits
                                      << " E " << c.cos_entry_bits);
    Params p;
    p.angular_unit.angle_bits = c.angle_bits;
    p.angular_unit.cos_addr_bits = c.cos_addr_bits;
    p.angular_unit.cos_entry_bits = c.cos_entry_bits;
    p.host.texel_theta_bits = std::min(p.host.texel_theta_bits, c.angle_bits - 2);
    p.host.texel_phi_bits = std::min(p.host.texel_phi_bits, c.angle_bits);
    validate(p);
    const Tables t = make_tables(p, 32.0);
    const std::int64_t n = std::int64_t{1} << c.cos_addr_bits;
    const std::int64_t one = std::int64_t{1} << c.cos_entry_bits;
    ASSERT_EQ(static_cast<std::int64_t>(t.cos.size()), n);
    int capped = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      const double exact = std::cos((k + 0.5) * (kPi / 2) / n) * one;
      const std::int64_t e = t.cos[static_cast<std::size_t>(k)];
      // u0.E: the entry must fit E bits, so the spec caps it at 2^E - 1.
      ASSERT_GE(e, 0) << k;
      ASSERT_LT(e, one) << k;
      if (exact >= one - 0.5) {
        // Rounding would give 2^E; the cap costs at most one LSB.
        ASSERT_EQ(e, one - 1) << k;
        ASSERT_LE(std::fabs(e - exact), 1.0) << k;
        ++capped;
      } else {
        ASSERT_LE(std::fabs(e - exact), 0.5 + kFloatSlack) << k;
      }
      if (k > 0) {
        ASSERT_LE(e, t.cos[static_cast<std::size_t>(k - 1)]) << "decreasing at " << k;
      }
    }
    // The cap only ever touches the first few entries near cos 0 = 1:
    // cos(x) >= 1 - 2^-(E+1) needs x <= 2^-(E/2), a handful of buckets.
    EXPECT_LE(capped, std::max<std::int64_t>(1, n / 64));
  }
}

TEST(Tables, CosineDefaultsByHand) {
  // k = 0: cos(0.5 * (pi/2) / 1024) * 4096 = 4095.9988 rounds to 4096, capped
  // to 4095. k = 1023: cos(1023.5 (pi/2)/1024) = sin(0.5 (pi/2)/1024) =
  // 7.6699e-4, times 4096 = 3.14 -> 3. k = 512: cos(512.5 * pi/2048) =
  // cos(pi/4) - sin(pi/4) 7.67e-4 = 0.70657 -> 2894.09 -> 2894.
  const Tables t = make_tables(Params{}, 32.0);
  EXPECT_EQ(t.cos[0], 4095);
  EXPECT_EQ(t.cos[1023], 3);
  EXPECT_EQ(t.cos[512], 2894);
}

TEST(Tables, SpecularKnotsArePowersWithinHalfAnLsb) {
  for (const int addr : {1, 4, 8, 12, 15}) {
    for (const int bits : {4, 12, 24}) {
      for (const double s : {1.0, 2.0, 7.5, 32.0, 100.0, 1024.0}) {
        SCOPED_TRACE(::testing::Message() << "a " << addr << " Es " << bits << " s " << s);
        Params p;
        p.angular_unit.spec_addr_bits = addr;
        p.angular_unit.spec_entry_bits = bits;
        p.angular_unit.shade_frac_bits = std::max(addr, p.angular_unit.shade_frac_bits);
        validate(p);
        const Tables t = make_tables(p, s);
        const std::int64_t n = std::int64_t{1} << addr;
        const std::int64_t one = std::int64_t{1} << (bits - 1);
        ASSERT_EQ(static_cast<std::int64_t>(t.spec.size()), n + 1);
        // First and last knots are exact: 0^s = 0 and 1^s = 1 = 2^(Es-1).
        EXPECT_EQ(t.spec.front(), 0);
        EXPECT_EQ(t.spec.back(), one);
        for (std::int64_t k = 0; k <= n; ++k) {
          const double exact = std::pow(static_cast<double>(k) / static_cast<double>(n), s) *
                               static_cast<double>(one);
          const std::int64_t e = t.spec[static_cast<std::size_t>(k)];
          ASSERT_LE(std::fabs(e - exact), 0.5 + kFloatSlack) << k;
          // u1.(Es-1) holds [0, 2): every knot lies in [0, 1].
          ASSERT_GE(e, 0) << k;
          ASSERT_LE(e, one) << k;
          if (k > 0) {
            ASSERT_GE(e, t.spec[static_cast<std::size_t>(k - 1)]) << k;
          }
        }
      }
    }
  }
}

TEST(Tables, ArctangentEntries) {
  for (const int a : {6, 12, 20}) {
    for (const int g : {0, 4, 8}) {
      for (const int n : {1, 12, 30}) {
        Params p;
        p.angular_unit.angle_bits = a;
        p.angular_unit.cordic_guard_bits = g;
        p.angular_unit.cordic_frac_bits = 30;
        p.angular_unit.cordic_iterations = n;
        p.angular_unit.cos_addr_bits = std::min(p.angular_unit.cos_addr_bits, a - 2);
        p.host.texel_theta_bits = std::min(p.host.texel_theta_bits, a - 2);
        p.host.texel_phi_bits = std::min(p.host.texel_phi_bits, a);
        validate(p);
        const Tables t = make_tables(p, 32.0);
        ASSERT_EQ(static_cast<int>(t.atan.size()), n);
        const double circle = std::ldexp(1.0, a + g);
        // atan(1) = pi/4 is an eighth of a turn: exact, no rounding.
        EXPECT_EQ(t.atan[0], std::int64_t{1} << (a + g - 3));
        for (int k = 0; k < n; ++k) {
          const double exact = std::atan(std::ldexp(1.0, -k)) / (2 * kPi) * circle;
          ASSERT_LE(std::fabs(t.atan[static_cast<std::size_t>(k)] - exact), 0.5 + kFloatSlack)
              << "a " << a << " g " << g << " k " << k;
          ASSERT_GE(t.atan[static_cast<std::size_t>(k)], 0);
        }
      }
    }
  }
  // Defaults by hand, in 2^16 units of a turn: atan(1/2) / (2 pi) * 65536 =
  // 4836.04 -> 4836; atan(2^-11) / (2 pi) * 65536 = 5.093 -> 5.
  const Tables t = make_tables(Params{}, 32.0);
  ASSERT_EQ(t.atan.size(), 12u);
  EXPECT_EQ(t.atan[0], 8192);
  EXPECT_EQ(t.atan[1], 4836);
  EXPECT_EQ(t.atan[11], 5);
}

TEST(Tables, CordicGain) {
  // K_n = prod_{i<n} sqrt(1 + 2^-2i) -> 1.6467602581210654 as n grows; the
  // tail after 30 iterations changes it by ~2^-61, far below 2^-30.
  for (const int c : {4, 16, 30}) {
    for (int n = 1; n <= c; ++n) {
      Params p;
      p.angular_unit.cordic_frac_bits = c;
      p.angular_unit.cordic_iterations = n;
      const Tables t = make_tables(p, 32.0);
      long double k = 1.0L;
      for (int i = 0; i < n; ++i) k *= std::sqrt(1.0L + std::ldexp(1.0L, -2 * i));
      const long double exact = k * std::ldexp(1.0L, c);
      ASSERT_LE(std::fabs(static_cast<long double>(t.cordic_gain) - exact), 0.5L + 1e-9L)
          << "C " << c << " n " << n;
    }
  }
  Params p;
  p.angular_unit.cordic_frac_bits = 30;
  p.angular_unit.cordic_iterations = 30;
  EXPECT_EQ(make_tables(p, 32.0).cordic_gain, std::llround(1.6467602581210654 * (1 << 30)));
  // Defaults: K_12 = 1.64676024... * 2^16 = 107922.5x; one iteration: sqrt 2.
  EXPECT_NEAR(static_cast<double>(make_tables(Params{}, 32.0).cordic_gain), 1.6467602 * 65536,
              0.5 + 0.01);
  p.angular_unit.cordic_iterations = 1;
  EXPECT_EQ(make_tables(p, 32.0).cordic_gain, std::llround(std::sqrt(2.0) * (1 << 30)));
}

TEST(Tables, RsqrtEntriesOnlyWhenRenormalizing) {
  EXPECT_TRUE(make_tables(Params{}, 32.0).rsqrt.empty());
  for (const Renormalize r : {Renormalize::kTable, Renormalize::kNewton}) {
    for (const int a : {3, 8, 12, 16}) {
      for (const int bits : {4, 16, 24}) {
        SCOPED_TRACE(::testing::Message() << "a " << a << " bits " << bits);
        Params p;
        p.light_unit.renormalize = r;
        p.light_unit.renorm_addr_bits = a;
        p.light_unit.renorm_entry_bits = bits;
        validate(p);
        const Tables t = make_tables(p, 32.0);
        const std::int64_t n = std::int64_t{1} << a;
        const double one = std::ldexp(1.0, bits - 2);
        ASSERT_EQ(static_cast<std::int64_t>(t.rsqrt.size()), 3 * n / 4);
        for (std::int64_t k = 0; k < 3 * n / 4; ++k) {
          const double m = (static_cast<double>(k) + n / 4.0 + 0.5) / static_cast<double>(n);
          const double exact = one / std::sqrt(m);
          const std::int64_t e = t.rsqrt[static_cast<std::size_t>(k)];
          ASSERT_LE(std::fabs(e - exact), 0.5 + kFloatSlack) << k;
          // m in (1/4, 1): 1/sqrt(m) in (1, 2), so u2.e holds every entry.
          ASSERT_GE(e, static_cast<std::int64_t>(one)) << k;
          ASSERT_LE(e, static_cast<std::int64_t>(2 * one)) << k;
          if (k > 0) {
            ASSERT_LE(e, t.rsqrt[static_cast<std::size_t>(k - 1)]) << k;
          }
        }
      }
    }
  }
}

TEST(Tables, RsqrtDefaultsByHand) {
  // N = 256, e = 14: k = 0 is m = (64.5)/256 -> 2^14 / sqrt(0.251953125) =
  // 32640.8... -> 32641; k = 191 is m = 255.5/256 -> 16400.0 -> 16400.
  Params p;
  p.light_unit.renormalize = Renormalize::kTable;
  const Tables t = make_tables(p, 32.0);
  ASSERT_EQ(t.rsqrt.size(), 192u);
  EXPECT_EQ(t.rsqrt.front(), std::llround(16384.0 / std::sqrt(64.5 / 256.0)));
  EXPECT_EQ(t.rsqrt.back(), std::llround(16384.0 / std::sqrt(255.5 / 256.0)));
  EXPECT_EQ(t.rsqrt.back(), 16400);
}

TEST(Tables, ShininessOutsideTheRangeIsRejected) {
  const Params p;
  EXPECT_NO_THROW(make_tables(p, 1.0));
  EXPECT_NO_THROW(make_tables(p, 1024.0));
  for (const double s :
       {0.999, 0.0, -1.0, 1024.001, 1e9, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(make_tables(p, s), ParamError) << s;
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Readmemh, HeaderThenOneZeroPaddedHexEntryPerLine) {
  const std::string text = readmemh({0, 1, 0xabc, 4095}, 12, "cosine");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_EQ(lines.size(), 6u);
  // Header: comment lines, which $readmemh skips.
  EXPECT_EQ(lines[0], "// cosine");
  EXPECT_EQ(lines[1], "// 4 entries of 12 bits");
  // ceil(12 / 4) = 3 digits.
  EXPECT_EQ(lines[2], "000");
  EXPECT_EQ(lines[3], "001");
  EXPECT_EQ(lines[4], "abc");
  EXPECT_EQ(lines[5], "fff");
}

TEST(Readmemh, DigitCountIsCeilOfBitsOverFour) {
  for (int bits = 1; bits <= 32; ++bits) {
    const std::int64_t max = (std::int64_t{1} << bits) - 1;
    const std::vector<std::string> lines = lines_of(readmemh({0, max}, bits, "t"));
    ASSERT_EQ(lines.size(), 4u);
    const std::size_t digits = static_cast<std::size_t>((bits + 3) / 4);
    EXPECT_EQ(lines[2], std::string(digits, '0')) << bits;
    ASSERT_EQ(lines[3].size(), digits) << bits;
    EXPECT_EQ(std::stoll(lines[3], nullptr, 16), max) << bits;
  }
  // Every entry of a real table reads back.
  const Tables t = make_tables(Params{}, 32.0);
  const std::vector<std::string> lines = lines_of(readmemh(t.spec, 12, "specular"));
  ASSERT_EQ(lines.size(), t.spec.size() + 2);
  for (std::size_t k = 0; k < t.spec.size(); ++k) {
    ASSERT_EQ(lines[k + 2].size(), 3u);
    ASSERT_EQ(std::stoll(lines[k + 2], nullptr, 16), t.spec[k]) << k;
  }
}

TEST(Readmemh, RejectsNegativeOrTooWideEntries) {
  EXPECT_THROW(readmemh({0, -1}, 12, "t"), ParamError);
  EXPECT_THROW(readmemh({4096}, 12, "t"), ParamError);
  EXPECT_THROW(readmemh({2}, 1, "t"), ParamError);
  EXPECT_NO_THROW(readmemh({4095}, 12, "t"));
  EXPECT_NO_THROW(readmemh({}, 12, "t"));
}

}  // namespace
}  // namespace bm::model
