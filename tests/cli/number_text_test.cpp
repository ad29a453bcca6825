#include "bm/cli/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace bm::cli {
namespace {

TEST(NumberText, FixedAndSi) {
  EXPECT_EQ(fixed(0.99912, 3), "0.999");
  EXPECT_EQ(si(3.8e8, 1), "380.0 M");
  EXPECT_EQ(si(95100, 1), "95.1 k");
  EXPECT_EQ(si(12, 1), "12.0 ");
}

// Integral figures as integers, never in exponent notation; others to the
// digits asked for.
TEST(NumberText, SignificantDigits) {
  EXPECT_EQ(significant(1036270.0, 6), "1036270");
  EXPECT_EQ(significant(2858979.0, 6), "2858979");
  EXPECT_EQ(significant(0.0513575, 6), "0.0513575");
  EXPECT_EQ(significant(0.0513575, 4), "0.05136");
  EXPECT_EQ(significant(1.137, 6), "1.13700");
  EXPECT_EQ(significant(-2.5, 2), "-2.5");
  EXPECT_EQ(significant(1234.5678, 3), "1235");  // no decimals left: rounded
  EXPECT_EQ(significant(0.0, 6), "0");
  EXPECT_EQ(significant(std::numeric_limits<double>::infinity(), 6), "inf");
  EXPECT_EQ(significant(std::nan(""), 6), "nan");
}

}  // namespace
}  // namespace bm::cli
