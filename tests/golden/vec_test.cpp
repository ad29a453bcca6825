#include "bm/golden/vec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace bm::golden {
namespace {

// The sum of squares of (1e155, 0, 1e155) is 2e310, beyond the doubles; of
// (1e-200, 0, 1e-200) it is 2e-400, below the subnormals. Both still have a
// length and a direction.
TEST(Vec, LengthOfHugeAndTinyVectors) {
  EXPECT_DOUBLE_EQ(length({1e155, 0.0, 1e155}), std::sqrt(2.0) * 1e155);
  EXPECT_DOUBLE_EQ(length({1e-200, 0.0, 1e-200}), std::sqrt(2.0) * 1e-200);
  EXPECT_DOUBLE_EQ(length({3e300, 4e300, 0.0}), 5e300);
  EXPECT_EQ(length({0.0, 0.0, 0.0}), 0.0);
  // Only a length beyond the doubles is infinite.
  EXPECT_TRUE(std::isinf(length({1.5e308, 1.5e308, 0.0})));
}

TEST(Vec, NormalizeHugeAndTinyVectors) {
  const double r = 1.0 / std::sqrt(2.0);
  for (double s : {1e155, 1e-200, 1e308, 1e-320}) {
    const Vec3 n = normalize({s, 0.0, s});
    EXPECT_NEAR(n.x, r, 1e-15) << s;
    EXPECT_EQ(n.y, 0.0) << s;
    EXPECT_NEAR(n.z, r, 1e-15) << s;
  }
  const Vec3 n = normalize({-1e200, 1e200, 1e200});
  EXPECT_NEAR(n.x, -1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(length(n), 1.0, 1e-15);
}

// In range the plain formula is used, bit for bit.
TEST(Vec, OrdinaryVectorsUseThePlainFormula) {
  for (Vec3 a : {Vec3{0.3, -0.4, 1.2}, Vec3{1e-100, 2e-100, 3e-100}, Vec3{7e140, 1.0, -2e140}}) {
    const double plain = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    EXPECT_EQ(length(a), plain);
    const Vec3 n = normalize(a);
    EXPECT_EQ(n.x, a.x / plain);
    EXPECT_EQ(n.y, a.y / plain);
    EXPECT_EQ(n.z, a.z / plain);
  }
}

}  // namespace
}  // namespace bm::golden
