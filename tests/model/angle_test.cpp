#include "bm/model/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bm::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Angle, WrapIsTwosComplementModuloTheCircle) {
  EXPECT_EQ(wrap_angle(0, 8), 0);
  EXPECT_EQ(wrap_angle(127, 8), 127);
  EXPECT_EQ(wrap_angle(128, 8), -128);  // +pi wraps to -pi
  EXPECT_EQ(wrap_angle(-129, 8), 127);
  EXPECT_EQ(wrap_angle(256 + 5, 8), 5);
  EXPECT_EQ(wrap_angle(-256 * 3 - 1, 8), -1);
}

// The low bits read as two's complement, for every width the datapath can
// use and values on both sides of every multiple of the circle.
TEST(Angle, WrapEqualsTheModuloDefinition) {
  for (int bits = 1; bits <= 62; ++bits) {
    const std::int64_t circle = std::int64_t{1} << bits;
    const std::int64_t most = bits <= 60 ? 3 : 1;  // |v| below 2^63
    for (std::int64_t turns = -most; turns <= most; ++turns) {
      for (std::int64_t offset : {std::int64_t{0}, std::int64_t{1}, circle / 2 - 1, circle / 2,
                                  circle / 2 + 1, circle - 1}) {
        const std::int64_t v = turns * circle + offset;
        std::int64_t expected = ((v % circle) + circle) % circle;
        if (expected >= circle / 2) expected -= circle;
        EXPECT_EQ(wrap_angle(v, bits), expected) << v << " on " << bits << " bits";
      }
    }
  }
}

TEST(Angle, DifferenceAcrossTheCutIsTheShortArc) {
  const int bits = 12;
  const std::int64_t a = radians_to_angle(kPi - 0.01, bits);
  const std::int64_t b = radians_to_angle(-kPi + 0.01, bits);
  EXPECT_NEAR(angle_to_radians(wrap_angle(b - a, bits), bits), 0.02, 2 * kPi / 4096);
}

TEST(Angle, RadiansRoundTrip) {
  EXPECT_EQ(radians_to_angle(kPi / 2, 10), 256);
  EXPECT_EQ(radians_to_angle(-kPi / 2, 10), -256);
  EXPECT_EQ(radians_to_angle(kPi, 10), -512);
  EXPECT_DOUBLE_EQ(angle_to_radians(256, 10), kPi / 2);
  for (double r = -3.1; r < 3.1; r += 0.173) {
    EXPECT_NEAR(angle_to_radians(radians_to_angle(r, 14), 14), r, kPi / 16384 + 1e-15);
  }
}

}  // namespace
}  // namespace bm::model
