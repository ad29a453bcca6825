#include "bm/golden/mip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

void expect_vec_near(Vec3 a, Vec3 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_input_error(const NormalMap& map, const std::string& needle) {
  try {
    build_mip_chain(map);
    ADD_FAILURE() << "no InputError, expected one mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Mip, LevelCountsAndSizesFollowOpenGl) {
  EXPECT_EQ(mip_level_count(1, 1), 1);
  EXPECT_EQ(mip_level_count(2, 2), 2);
  EXPECT_EQ(mip_level_count(256, 256), 9);
  EXPECT_EQ(mip_level_count(256, 1), 9);
  EXPECT_EQ(mip_level_count(5, 3), 3);  // 5x3, 2x1, 1x1
  EXPECT_EQ(mip_level_count(1000, 7), 10);
  EXPECT_EQ(next_mip_size(5), 2);
  EXPECT_EQ(next_mip_size(1), 1);
  EXPECT_THROW(mip_level_count(0, 4), InputError);

  const MipChain chain = build_mip_chain(NormalMap(5, 3, Vec3{0, 0, 1}));
  ASSERT_EQ(chain.count(), 3);
  EXPECT_EQ(chain.level(1).width, 2);
  EXPECT_EQ(chain.level(1).height, 1);
  EXPECT_EQ(chain.level(2).width, 1);
  EXPECT_EQ(chain.level(2).height, 1);
}

TEST(Mip, ConstantMapGivesAConstantChain) {
  const Vec3 n = normalize(Vec3{0.3, -0.4, 0.8});
  for (const auto& [w, h] : {std::pair{16, 16}, std::pair{12, 5}, std::pair{7, 1}}) {
    const MipChain chain = build_mip_chain(NormalMap(w, h, n));
    EXPECT_EQ(chain.count(), mip_level_count(w, h));
    for (int k = 0; k < chain.count(); ++k) {
      const NormalMap& level = chain.level(k);
      for (const Vec3& t : level.data) expect_vec_near(t, n, tol::kIdentity);
    }
  }
}

TEST(Mip, LevelZeroIsTheMapUnchanged) {
  NormalMap map(2, 2);
  map.at(0, 0) = {0.0, 0.0, 1.0};
  map.at(1, 0) = {0.6, 0.0, 0.8};
  map.at(0, 1) = {0.0, 0.6, 0.8};
  map.at(1, 1) = {0.0, 0.0, 2.0};  // not unit: kept as given at level 0
  const MipChain chain = build_mip_chain(map);
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(chain.level(0).at(i, j).x, map.at(i, j).x);
      EXPECT_EQ(chain.level(0).at(i, j).y, map.at(i, j).y);
      EXPECT_EQ(chain.level(0).at(i, j).z, map.at(i, j).z);
    }
  }
}

TEST(Mip, TwoByTwoLevelOneIsTheNormalizedAverage) {
  // Sum of the unit vectors: (0.6, 0.6, 1 + 0.8 + 0.8 + 1) = (0.6, 0.6, 3.6);
  // its length sqrt(0.36 + 0.36 + 12.96) = sqrt(13.68).
  NormalMap map(2, 2);
  map.at(0, 0) = {0.0, 0.0, 1.0};
  map.at(1, 0) = {0.6, 0.0, 0.8};
  map.at(0, 1) = {0.0, 0.6, 0.8};
  map.at(1, 1) = {0.0, 0.0, 2.0};  // averaged as the unit vector (0, 0, 1)
  const MipChain chain = build_mip_chain(map);
  ASSERT_EQ(chain.count(), 2);
  const double len = std::sqrt(13.68);
  expect_vec_near(chain.level(1).at(0, 0), {0.6 / len, 0.6 / len, 3.6 / len}, tol::kIdentity);
}

TEST(Mip, OddSizesWeighTheFootprintsOverlap) {
  // 3x1 -> 1x1: all three columns count fully. 5x1 -> 2x1: texel 0 covers
  // columns 0, 1 and half of 2; texel 1 the other half of 2, 3 and 4.
  const Vec3 a{1.0, 0.0, 0.0}, b{0.0, 1.0, 0.0}, c{0.0, 0.0, 1.0};
  NormalMap three(3, 1);
  three.at(0, 0) = a;
  three.at(1, 0) = b;
  three.at(2, 0) = c;
  const MipChain t = build_mip_chain(three);
  ASSERT_EQ(t.count(), 2);
  const double r3 = 1.0 / std::sqrt(3.0);
  expect_vec_near(t.level(1).at(0, 0), {r3, r3, r3}, tol::kIdentity);

  NormalMap five(5, 1, c);
  five.at(0, 0) = a;
  five.at(2, 0) = b;
  const MipChain f = build_mip_chain(five);
  ASSERT_EQ(f.count(), 3);
  // Texel 0: a + c + b/2 = (1, 0.5, 1), length 1.5. Texel 1: b/2 + c + c.
  expect_vec_near(f.level(1).at(0, 0), {1.0 / 1.5, 0.5 / 1.5, 1.0 / 1.5}, tol::kIdentity);
  const double l1 = std::sqrt(0.25 + 4.0);
  expect_vec_near(f.level(1).at(1, 0), {0.0, 0.5 / l1, 2.0 / l1}, tol::kIdentity);
  // Level 2 averages level 1's two texels as they are (both unit).
  const Vec3 sum = normalize(f.level(1).at(0, 0)) + normalize(f.level(1).at(1, 0));
  expect_vec_near(f.level(2).at(0, 0), normalize(sum), tol::kIdentity);
}

TEST(Mip, AChainThatCannotBeBuiltNamesTheProblem) {
  expect_input_error(NormalMap{}, "empty");
  NormalMap zero(4, 4, Vec3{0, 0, 1});
  zero.at(2, 3) = {0.0, 0.0, 0.0};
  expect_input_error(zero, "(2, 3)");
  NormalMap nan(4, 4, Vec3{0, 0, 1});
  nan.at(1, 0).x = std::numeric_limits<double>::quiet_NaN();
  expect_input_error(nan, "(1, 0) is not finite");
  NormalMap opposite(2, 2, Vec3{0, 0, 1});
  opposite.at(1, 0) = {0, 0, -1};
  opposite.at(1, 1) = {0, 0, -1};
  expect_input_error(opposite, "mip level 1 texel (0, 0)");
}

TEST(Mip, LevelOfDetailIsLog2OfTheLongerStep) {
  // One pixel across covers (4, 0) texels, one down (0, 1): rho = 4.
  EXPECT_NEAR(level_of_detail({{4.0 / 64, 0.0}, {0.0, -1.0 / 32}}, 64, 32), 2.0, tol::kIdentity);
  // Euclidean: (3, 4) texels per step is 5.
  EXPECT_NEAR(level_of_detail({{3.0 / 8, 4.0 / 8}, {0.0, 0.0}}, 8, 8), std::log2(5.0),
              tol::kIdentity);
  // The longer of the two steps wins, whichever axis it lies on.
  EXPECT_NEAR(level_of_detail({{0.5 / 16, 0.0}, {0.0, 3.0 / 16}}, 16, 16), std::log2(3.0),
              tol::kIdentity);
  EXPECT_NEAR(level_of_detail({{0.25 / 16, 0.0}, {0.0, 0.25 / 16}}, 16, 16), -2.0, tol::kIdentity);
  EXPECT_EQ(level_of_detail({}, 16, 16), -std::numeric_limits<double>::infinity());
  EXPECT_THROW(level_of_detail({{std::nan(""), 0.0}, {}}, 16, 16), InputError);
  EXPECT_THROW(level_of_detail({}, 0, 16), InputError);
}

}  // namespace
}  // namespace bm::golden
