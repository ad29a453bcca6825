#include "bm/cli/quoted_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace bm::cli {
namespace {

using nlohmann::json;

TEST(QuotedTextTest, ShortTextIsKeptWithControlCharactersReplaced) {
  EXPECT_EQ(shortened("twelve"), "twelve");
  EXPECT_EQ(shortened("a\nb\tc"), "a?b?c");
  EXPECT_EQ(shortened(std::string(kQuotedChars, 'x')), std::string(kQuotedChars, 'x'));
}

TEST(QuotedTextTest, LongTextKeepsItsStartAndSaysHowLongItWas) {
  EXPECT_EQ(shortened(std::string(1000, 'x')),
            std::string(kQuotedChars, 'x') + "... (1000 characters)");
}

TEST(QuotedTextTest, ShortJsonIsItsDump) {
  EXPECT_EQ(shortened_json(json(12)), "12");
  EXPECT_EQ(shortened_json(json::parse(R"({"a":[1,2]})")), R"({"a":[1,2]})");
  EXPECT_EQ(shortened_json(json("ab")), "\"ab\"");
}

TEST(QuotedTextTest, AHugeArrayIsCutAndCounted) {
  const json big(std::size_t{200000}, json(1));
  const std::string s = shortened_json(big);
  EXPECT_LT(s.size(), kQuotedChars + 40) << s;
  EXPECT_EQ(s.rfind("[1,1,1,", 0), 0u) << s;
  EXPECT_NE(s.find("... (an array of 200000 values)"), std::string::npos) << s;
}

TEST(QuotedTextTest, AHugeStringAndADeepValueAreCut) {
  const std::string s = shortened_json(json(std::string(1 << 20, 'q')));
  EXPECT_NE(s.find("... (a string of 1048576 characters)"), std::string::npos) << s;
  json deep = json::array();
  for (int k = 0; k < 100000; ++k) deep = json::array({std::move(deep)});
  const std::string d = shortened_json(deep);
  EXPECT_EQ(d, std::string(kQuotedChars, '[') + "... (an array of 1 values)");
}

}  // namespace
}  // namespace bm::cli
