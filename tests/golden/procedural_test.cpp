#include "bm/golden/procedural.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bm/golden/error.hpp"

namespace bm::golden {
namespace {

void expect_in_unit_range_and_varied(const HeightMap& h) {
  const auto [lo, hi] = std::minmax_element(h.data.begin(), h.data.end());
  EXPECT_GE(*lo, 0.0);
  EXPECT_LE(*hi, 1.0);
  EXPECT_GT(*hi - *lo, 0.5) << "a bump map should span most of the height range";
}

TEST(Procedural, EveryBuiltinIsInRangeAndDeterministic) {
  for (const std::string& name : builtin_height_map_names()) {
    const auto a = builtin_height_map(name, 128, 96);
    const auto b = builtin_height_map(name, 128, 96);
    ASSERT_TRUE(a.has_value()) << name;
    EXPECT_EQ(a->width, 128);
    EXPECT_EQ(a->height, 96);
    expect_in_unit_range_and_varied(*a);
    EXPECT_EQ(a->data, b->data) << name;
  }
  EXPECT_FALSE(builtin_height_map("marble", 8, 8).has_value());
}

TEST(Procedural, BricksHaveMortarAndFaces) {
  const HeightMap h = bricks(256, 256);
  // Course height 32: the first mortar line runs along row 0, brick faces
  // fill the middle of a course.
  EXPECT_DOUBLE_EQ(h.at(10, 0), 0.0);
  EXPECT_DOUBLE_EQ(h.at(30, 16), 1.0);
  // Running bond: the vertical joint of course 0 at x = 64 is mid-brick in course 1.
  EXPECT_DOUBLE_EQ(h.at(64, 16), 0.0);
  EXPECT_DOUBLE_EQ(h.at(64, 48), 1.0);
}

TEST(Procedural, NoiseTilesAndDependsOnTheSeed) {
  const HeightMap a = noise(128, 64, 1), b = noise(128, 64, 2);
  EXPECT_NE(a.data, b.data);
  // Tiling: the lattice is periodic over the map, so the left and right
  // columns are neighbours; their difference is small, like any neighbours'.
  double max_seam = 0.0, max_step = 0.0;
  for (int j = 0; j < a.height; ++j) {
    max_seam = std::max(max_seam, std::fabs(a.at(0, j) - a.at(a.width - 1, j)));
    for (int i = 1; i < a.width; ++i) {
      max_step = std::max(max_step, std::fabs(a.at(i, j) - a.at(i - 1, j)));
    }
  }
  EXPECT_LE(max_seam, max_step);
}

TEST(Procedural, RipplesAreRadial) {
  const HeightMap h = ripples(64, 64);
  EXPECT_DOUBLE_EQ(h.at(10, 20), h.at(20, 10));
  EXPECT_DOUBLE_EQ(h.at(10, 20), h.at(53, 43));
}

TEST(Procedural, EmptySizeIsRejected) {
  EXPECT_THROW(bricks(0, 10), InputError);
  EXPECT_THROW(noise(10, -1, 1), InputError);
}

}  // namespace
}  // namespace bm::golden
