#include "bm/model/param_docs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "bm/model/params_json.hpp"

namespace {

using namespace bm::model;

void keys_of(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      keys_of(*it, key, out);
    } else {
      out.insert(key);
    }
  }
}

// Every key of the parameter file has an entry, and every entry a key.
TEST(ParamDocs, CoverEveryKeyOfTheParameterFile) {
  std::set<std::string> keys;
  keys_of(to_json(Params{}), "", keys);
  ASSERT_GT(keys.size(), 70u);
  std::set<std::string> documented;
  for (const ParamDoc& d : param_docs()) {
    SCOPED_TRACE(d.key);
    EXPECT_TRUE(documented.insert(d.key).second) << "documented twice";
    EXPECT_EQ(keys.count(d.key), 1u) << "names no key of the parameter file";
    EXPECT_FALSE(std::string(d.unit).empty());
    EXPECT_FALSE(std::string(d.range).empty());
    const std::string meaning = d.meaning;
    ASSERT_FALSE(meaning.empty());
    EXPECT_EQ(meaning.back(), '.') << "one sentence";
  }
  for (const std::string& k : keys) EXPECT_EQ(documented.count(k), 1u) << k << " has no entry";
}

// A parameter set with `key` = value, the others at their defaults; the
// message of validate's refusal, or "" when it accepts.
std::string refusal(const std::string& key, long long value) {
  // The cache keys are checked only for a cache that exists, the shared
  // system's only when it is the one in use.
  Params base;
  if (key.rfind("microarchitecture.cache_", 0) == 0) base.microarchitecture.cache_bytes = 4096;
  if (key.rfind("memory_system.", 0) == 0) {
    base.microarchitecture.memory_system.kind = MemorySystemKind::kShared;
    base.microarchitecture.memory_system.l2.bytes = 16384;
  }
  nlohmann::json j = to_json(base);
  nlohmann::json* at = &j;
  std::stringstream path(key);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(path, part, '.')) parts.push_back(part);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) at = &(*at)[parts[i]];
  (*at)[parts.back()] = value;
  try {
    validate(params_from_json(j));
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

// The integer ranges "[lo, hi]" are validate()'s: one step outside either end
// is refused naming the key; at either end the key itself is not what is
// refused (another key's limit may depend on it, e.g. cos_addr_bits on
// angle_bits).
TEST(ParamDocs, IntegerRangesAreTheValidationsLimits) {
  const std::regex plain(R"(\[(-?[0-9]+), (-?[0-9]+)\])");
  int checked = 0;
  for (const ParamDoc& d : param_docs()) {
    std::smatch m;
    const std::string range = d.range;
    if (!std::regex_match(range, m, plain)) continue;
    SCOPED_TRACE(d.key);
    const long long lo = std::stoll(m[1]), hi = std::stoll(m[2]);
    const std::string name = std::string(d.key).substr(std::string(d.key).find('.') + 1);
    EXPECT_NE(refusal(d.key, lo - 1).find(name), std::string::npos) << refusal(d.key, lo - 1);
    EXPECT_NE(refusal(d.key, hi + 1).find(name), std::string::npos) << refusal(d.key, hi + 1);
    for (long long v : {lo, hi}) {
      const std::string why = refusal(d.key, v);
      EXPECT_TRUE(why.empty() || why.rfind(std::string(d.key) + ":", 0) != 0 ||
                  why.find("outside") == std::string::npos)
          << v << ": " << why;
    }
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(ParamDocs, DescriptionsCarryDefaultsAndWhatABuildFixes) {
  Params p;
  p.angular_unit.angle_bits = 14;
  bool angle = false, clock = false;
  for (const ParamDescription& d : describe_params(p)) {
    if (std::string(d.doc.key) == "angular_unit.angle_bits") {
      angle = true;
      EXPECT_EQ(d.default_value, "14");
      EXPECT_TRUE(d.hardware);
    }
    if (std::string(d.doc.key) == "microarchitecture.clock_mhz") {
      clock = true;
      EXPECT_EQ(d.default_value, "400.0");
      EXPECT_FALSE(d.hardware);
    }
  }
  EXPECT_TRUE(angle && clock);
  const std::string text = param_table_text();
  EXPECT_NE(text.find("memory_system.layout_block"), std::string::npos);
  EXPECT_NE(text.find("range power of two in [1, 256]"), std::string::npos);
}

// The README's table is this one, byte for byte, between its markers.
TEST(ParamDocs, ReadmeTableIsGeneratedFromTheDocs) {
  std::ifstream in(BM_README);
  ASSERT_TRUE(in) << BM_README;
  std::stringstream s;
  s << in.rdbuf();
  const std::string readme = s.str();
  const std::string begin = "<!-- parameter table: bumpsim params --describe --markdown -->\n";
  const std::string end = "<!-- end of parameter table -->";
  const auto a = readme.find(begin);
  ASSERT_NE(a, std::string::npos) << "no parameter table in the README";
  const auto b = readme.find(end, a);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(a + begin.size(), b - a - begin.size()), param_table_markdown())
      << "regenerate it with: bumpsim params --describe --markdown";
}

}  // namespace
