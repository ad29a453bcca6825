#include "bm/cli/error_maps.hpp"

#include <gtest/gtest.h>

namespace bm::cli {
namespace {

TEST(DivergingColour, WhiteAtZeroBlueBelowRedAbove) {
  const auto eq = [](Rgb8 a, Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  EXPECT_TRUE(eq(diverging_colour(0, 4), {255, 255, 255}));
  EXPECT_TRUE(eq(diverging_colour(4, 4), {255, 0, 0}));
  EXPECT_TRUE(eq(diverging_colour(9, 4), {255, 0, 0}));  // beyond the scale: saturated
  EXPECT_TRUE(eq(diverging_colour(-4, 4), {0, 0, 255}));
  // Half the scale: 255 (1 - 1/2) = 127.5, rounded away from zero.
  EXPECT_TRUE(eq(diverging_colour(2, 4), {255, 128, 128}));
  EXPECT_TRUE(eq(diverging_colour(-2, 4), {128, 128, 255}));
  // A scale below 1 LSB is 1.
  EXPECT_TRUE(eq(diverging_colour(1, 0), {255, 0, 0}));
}

TEST(SignedErrorMap, FixedMinusReferenceOnTheSurface) {
  model::CodeImage fixed(3, 1), ref(3, 1);
  fixed.data = {5, 7, 9};
  ref.data = {6, 7, 1};
  golden::Grid<std::uint8_t> covered(3, 1);
  covered.data = {1, 1, 0};
  const SignedErrorMap m = signed_error_map(fixed, ref, covered);
  EXPECT_EQ(m.error.data, (std::vector<int>{-1, 0, 0}));
  EXPECT_EQ(m.covered.data, covered.data);
}

TEST(ErrorMapPaths, FolderPerPointFilesPerScene) {
  EXPECT_EQ(map_folder_name("cos_addr_bits=6 sampler=a/b"), "cos_addr_bits=6_sampler=a_b");
  EXPECT_EQ(map_folder_name("base"), "base");
  std::vector<model::StudyScene> scenes(2);
  scenes[0].name = "flat/bricks";
  scenes[1].name = "sphere/bricks";
  const std::vector<std::string> p = error_map_paths("m", "x=1", scenes);
  EXPECT_EQ(p, (std::vector<std::string>{"m/x=1/flat-bricks-error.png", "m/x=1/flat-bricks-error.pfm",
                                         "m/x=1/flat-bricks-mask.png", "m/x=1/sphere-bricks-error.png",
                                         "m/x=1/sphere-bricks-error.pfm", "m/x=1/sphere-bricks-mask.png",
                                         "m/x=1/maps.svg"}));
}

}  // namespace
}  // namespace bm::cli
