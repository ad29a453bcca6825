// The option value parsers take the whole text and nothing else.
#include "bm/cli/option_values.hpp"

#include <gtest/gtest.h>

#include <string>

namespace bm::cli {
namespace {

TEST(OptionValues, NumbersAreTheWholeText) {
  EXPECT_DOUBLE_EQ(parse_number("--scale", "1e3"), 1000.0);
  EXPECT_DOUBLE_EQ(parse_number("--scale", "-0.25"), -0.25);
  for (const std::string text : {"", "2x", "nan", "inf", " 1", "1 ", "\t1"}) {
    EXPECT_THROW(parse_number("--scale", text), UsageError) << text;
  }
}

// strtod skips any leading white space, line breaks and form feeds included.
TEST(OptionValues, NoWhiteSpaceOfAnyKind) {
  for (const std::string text : {"\n1", "\r1", "\v1", "\f1", "1\n"}) {
    EXPECT_THROW(parse_number("--scale", text), UsageError) << "'" << text << "'";
  }
  EXPECT_THROW(parse_vec3("--light", "1,\v2,3"), UsageError);
  EXPECT_THROW(parse_number_list("--levels", "0.5,\n1"), UsageError);
}

TEST(OptionValues, Sizes) {
  const Size s = parse_size("--size", "640x480", 8192);
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  for (const std::string text : {"0x1", "1x8193", "\f1x1", "1x1x", "x1", "1x"}) {
    EXPECT_THROW(parse_size("--size", text, 8192), UsageError) << text;
  }
}

}  // namespace
}  // namespace bm::cli
