#include "bm/cli/sweep.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bm/cli/option_values.hpp"

namespace bm::cli {
namespace {

using nlohmann::json;

// The message of the UsageError that parse_sweep(spec) throws, or "" if none.
std::string parse_error(const std::string& spec) {
  try {
    parse_sweep(spec);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

std::string expand_error(const json& base, const std::vector<SweepAxis>& axes) {
  try {
    expand_points(base, axes);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

json base_params() {
  return json::parse(R"({
    "angular_unit": {"angle_bits": 10, "table_size": 256},
    "light_unit": {"renormalize": "off", "scale": 1.5, "dither": false},
    "name": "base"
  })");
}

// ---------------------------------------------------------------------------
// parse_sweep

TEST(SweepParse, InclusiveIntegerRange) {
  const SweepAxis axis = parse_sweep("angular_unit.angle_bits=8:14");
  EXPECT_EQ(axis.key, "angular_unit.angle_bits");
  ASSERT_EQ(axis.values.size(), 7u);
  for (int k = 0; k < 7; ++k) {
    EXPECT_TRUE(axis.values[k].is_number_integer());
    EXPECT_EQ(axis.values[k].get<int>(), 8 + k);
  }
}

TEST(SweepParse, RangeWithStep) {
  EXPECT_EQ(parse_sweep("k=8:14:2").values, (std::vector<json>{8, 10, 12, 14}));
  // The end need not be reached exactly.
  EXPECT_EQ(parse_sweep("k=8:13:2").values, (std::vector<json>{8, 10, 12}));
  EXPECT_EQ(parse_sweep("k=-3:3:3").values, (std::vector<json>{-3, 0, 3}));
}

TEST(SweepParse, RangeNearTheIntegerLimits) {
  EXPECT_EQ(parse_sweep("k=-9000000000000000000:9000000000000000000:9000000000000000000").values,
            (std::vector<json>{-9000000000000000000LL, 0, 9000000000000000000LL}));
}

TEST(SweepParse, SingleValueRange) {
  EXPECT_EQ(parse_sweep("k=5:5").values, (std::vector<json>{5}));
}

TEST(SweepParse, StringList) {
  const SweepAxis axis = parse_sweep("light_unit.renormalize=off,table");
  EXPECT_EQ(axis.key, "light_unit.renormalize");
  EXPECT_EQ(axis.values, (std::vector<json>{"off", "table"}));
  EXPECT_TRUE(axis.values[0].is_string());
}

TEST(SweepParse, NumberListKeepsIntegersIntegral) {
  const SweepAxis axis = parse_sweep("k=0.5,1,2,-4,1e3");
  ASSERT_EQ(axis.values.size(), 5u);
  EXPECT_TRUE(axis.values[0].is_number_float());
  EXPECT_DOUBLE_EQ(axis.values[0].get<double>(), 0.5);
  EXPECT_TRUE(axis.values[1].is_number_integer());
  EXPECT_EQ(axis.values[1].get<int>(), 1);
  EXPECT_TRUE(axis.values[2].is_number_integer());
  EXPECT_EQ(axis.values[3].get<int>(), -4);
  EXPECT_TRUE(axis.values[4].is_number_float());
  EXPECT_DOUBLE_EQ(axis.values[4].get<double>(), 1000.0);
}

TEST(SweepParse, BooleansAndWordsThatLookNumeric) {
  const SweepAxis axis = parse_sweep("k=true,false,inf,nan,0x10");
  EXPECT_EQ(axis.values, (std::vector<json>{true, false, "inf", "nan", "0x10"}));
  EXPECT_TRUE(axis.values[0].is_boolean());
}

TEST(SweepParse, SingleItemIsAList) {
  EXPECT_EQ(parse_sweep("k=table").values, (std::vector<json>{"table"}));
  EXPECT_EQ(parse_sweep("k=7").values, (std::vector<json>{7}));
}

TEST(SweepParse, IgnoresSurroundingWhitespace) {
  const SweepAxis axis = parse_sweep(" a.b = off , table ");
  EXPECT_EQ(axis.key, "a.b");
  EXPECT_EQ(axis.values, (std::vector<json>{"off", "table"}));
}

TEST(SweepParse, OnlyTheFirstEqualsSplits) {
  EXPECT_EQ(parse_sweep("k=a=b").values, (std::vector<json>{"a=b"}));
}

TEST(SweepParse, MissingEquals) {
  const std::string e = parse_error("angular_unit.angle_bits");
  EXPECT_NE(e.find("--sweep"), std::string::npos) << e;
  EXPECT_NE(e.find("missing '='"), std::string::npos) << e;
  EXPECT_NE(e.find("'angular_unit.angle_bits'"), std::string::npos) << e;
}

TEST(SweepParse, EmptyKey) {
  const std::string e = parse_error("=1,2");
  EXPECT_NE(e.find("empty key"), std::string::npos) << e;
  EXPECT_NE(e.find("'=1,2'"), std::string::npos) << e;
  EXPECT_NE(parse_error(" =1").find("empty key"), std::string::npos);
}

TEST(SweepParse, EmptyKeyComponent) {
  for (const char* spec : {"a..b=1", ".a=1", "a.=1"}) {
    const std::string e = parse_error(spec);
    EXPECT_NE(e.find("empty component"), std::string::npos) << spec << ": " << e;
  }
}

TEST(SweepParse, EmptyValue) {
  for (const char* spec : {"k=", "k=  ", "k=1,,2", "k=1,", "k=,1"}) {
    const std::string e = parse_error(spec);
    EXPECT_NE(e.find("empty value"), std::string::npos) << spec << ": " << e;
    EXPECT_NE(e.find(std::string("'") + spec + "'"), std::string::npos) << e;
  }
}

TEST(SweepParse, RangeStartAfterEnd) {
  const std::string e = parse_error("k=14:8");
  EXPECT_NE(e.find("bad range"), std::string::npos) << e;
  EXPECT_NE(e.find("start 14 is greater than end 8"), std::string::npos) << e;
  EXPECT_NE(e.find("'k=14:8'"), std::string::npos) << e;
}

TEST(SweepParse, RangeStepNotPositive) {
  EXPECT_NE(parse_error("k=8:14:0").find("step 0 is not positive"), std::string::npos);
  EXPECT_NE(parse_error("k=8:14:-1").find("step -1 is not positive"), std::string::npos);
}

TEST(SweepParse, RangeNonIntegerBounds) {
  EXPECT_NE(parse_error("k=0.5:4").find("start '0.5' is not an integer"), std::string::npos);
  EXPECT_NE(parse_error("k=1:x").find("end 'x' is not an integer"), std::string::npos);
  EXPECT_NE(parse_error("k=1:4:1.5").find("step '1.5' is not an integer"), std::string::npos);
  EXPECT_NE(parse_error("k=:4").find("start '' is not an integer"), std::string::npos);
  EXPECT_NE(parse_error("k=1:99999999999999999999").find("not an integer"), std::string::npos);
}

TEST(SweepParse, RangeWrongShape) {
  const std::string e = parse_error("k=1:2:3:4");
  EXPECT_NE(e.find("bad range"), std::string::npos) << e;
  EXPECT_NE(e.find("start:end"), std::string::npos) << e;
}

TEST(SweepParse, TooManyValues) {
  EXPECT_EQ(parse_sweep("k=1:10000").values.size(), 10000u);
  const std::string e = parse_error("k=0:10000");
  EXPECT_NE(e.find("too many values"), std::string::npos) << e;
  EXPECT_NE(e.find("10001"), std::string::npos) << e;
  // The count is computed without overflow even for the widest range.
  EXPECT_NE(parse_error("k=-9223372036854775808:9223372036854775807").find("too many values"),
            std::string::npos);

  std::string list = "k=0";
  for (int k = 1; k <= 10000; ++k) list += "," + std::to_string(k);
  EXPECT_NE(parse_error(list).find("too many values"), std::string::npos);
}

TEST(SweepParse, RepeatedListValue) {
  const std::string e = parse_error("k=off,table,off");
  EXPECT_NE(e.find("'off' appears twice"), std::string::npos) << e;
  // 2 and 2.0 are the same number.
  EXPECT_NE(parse_error("k=2,2.0").find("appears twice"), std::string::npos);
}

TEST(SweepParse, NumberOutOfRange) {
  EXPECT_NE(parse_error("k=1e999").find("'1e999'"), std::string::npos);
  EXPECT_NE(parse_error("k=1e999").find("out of range"), std::string::npos);
}

// ---------------------------------------------------------------------------
// expand_points

TEST(SweepExpand, NoAxesGivesTheBase) {
  const std::vector<json> points = expand_points(base_params(), {});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0], base_params());
}

TEST(SweepExpand, OneAxisSetsTheKeyAndKeepsTheRest) {
  const std::vector<json> points =
      expand_points(base_params(), {parse_sweep("angular_unit.angle_bits=8:10")});
  ASSERT_EQ(points.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    json expected = base_params();
    expected["angular_unit"]["angle_bits"] = 8 + k;
    EXPECT_EQ(points[k], expected);
  }
}

TEST(SweepExpand, CartesianProductLastAxisFastest) {
  const std::vector<json> points =
      expand_points(base_params(), {parse_sweep("angular_unit.angle_bits=8:10"),
                                    parse_sweep("light_unit.renormalize=off,table"),
                                    parse_sweep("light_unit.dither=false,true")});
  ASSERT_EQ(points.size(), 12u);
  std::size_t n = 0;
  for (int bits = 8; bits <= 10; ++bits) {
    for (const char* renormalize : {"off", "table"}) {
      for (const bool dither : {false, true}) {
        const json& p = points[n++];
        EXPECT_EQ(p["angular_unit"]["angle_bits"], bits);
        EXPECT_EQ(p["light_unit"]["renormalize"], renormalize);
        EXPECT_EQ(p["light_unit"]["dither"], dither);
        EXPECT_EQ(p["angular_unit"]["table_size"], 256);
        EXPECT_EQ(p["name"], "base");
      }
    }
  }
}

TEST(SweepExpand, IntegersAndFloatsAreBothNumbers) {
  const std::vector<json> points = expand_points(
      base_params(),
      {parse_sweep("light_unit.scale=0.5,1,2"), parse_sweep("angular_unit.table_size=64.0,128")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[2]["light_unit"]["scale"], 1);
  EXPECT_EQ(points[5]["light_unit"]["scale"], 2);
}

TEST(SweepExpand, TopLevelKey) {
  const std::vector<json> points = expand_points(base_params(), {parse_sweep("name=a,b")});
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1]["name"], "b");
}

TEST(SweepExpand, UnknownKey) {
  const std::string e = expand_error(base_params(), {parse_sweep("angular_unit.angel_bits=8")});
  EXPECT_NE(e.find("--sweep: unknown parameter 'angular_unit.angel_bits'"), std::string::npos) << e;
  // The neighbours are listed to make the typo obvious.
  EXPECT_NE(e.find("angle_bits"), std::string::npos) << e;

  EXPECT_NE(expand_error(base_params(), {parse_sweep("x.y=1")}).find("unknown parameter 'x.y'"),
            std::string::npos);
  // Through a value that is not an object.
  EXPECT_NE(expand_error(base_params(), {parse_sweep("name.x=1")}).find("unknown parameter"),
            std::string::npos);
}

TEST(SweepExpand, TypeMismatch) {
  const std::string e = expand_error(base_params(), {parse_sweep("angular_unit.angle_bits=off")});
  EXPECT_NE(e.find("'angular_unit.angle_bits'"), std::string::npos) << e;
  EXPECT_NE(e.find("is a number"), std::string::npos) << e;
  EXPECT_NE(e.find("value 'off' is a string"), std::string::npos) << e;

  const std::string b = expand_error(base_params(), {parse_sweep("light_unit.dither=1")});
  EXPECT_NE(b.find("is a bool, but value '1' is a number"), std::string::npos) << b;
  const std::string s = expand_error(base_params(), {parse_sweep("light_unit.renormalize=true")});
  EXPECT_NE(s.find("is a string, but value 'true' is a bool"), std::string::npos) << s;
}

TEST(SweepExpand, ObjectsCannotBeSwept) {
  const std::string e = expand_error(base_params(), {parse_sweep("angular_unit=1,2")});
  EXPECT_NE(e.find("'angular_unit' is an object"), std::string::npos) << e;
}

TEST(SweepExpand, SameKeyTwice) {
  const std::string e = expand_error(base_params(), {parse_sweep("angular_unit.angle_bits=8"),
                                                     parse_sweep("angular_unit.angle_bits=9")});
  EXPECT_NE(e.find("'angular_unit.angle_bits' is swept twice"), std::string::npos) << e;
}

TEST(SweepExpand, AxisWithoutValues) {
  const std::string e = expand_error(base_params(), {SweepAxis{"name", {}}});
  EXPECT_NE(e.find("'name' has no values"), std::string::npos) << e;
}

TEST(SweepExpand, TooManyPoints) {
  const json base = json::parse(R"({"a": 0, "b": 0, "c": 0})");
  // 100 x 1000 = 100000 is the limit itself.
  EXPECT_EQ(expand_points(base, {parse_sweep("a=1:100"), parse_sweep("b=1:1000")}).size(), 100000u);
  const std::string e = expand_error(
      base, {parse_sweep("a=1:1000"), parse_sweep("b=1:1000"), parse_sweep("c=1:1000")});
  EXPECT_NE(e.find("more than 100000 points"), std::string::npos) << e;
}

// ---------------------------------------------------------------------------
// point_label

TEST(SweepLabel, LastComponentsInAxisOrder) {
  const std::vector<SweepAxis> axes = {parse_sweep("angular_unit.angle_bits=8:10"),
                                       parse_sweep("light_unit.renormalize=off,table")};
  const std::vector<json> points = expand_points(base_params(), axes);
  EXPECT_EQ(point_label(axes, points[0]), "angle_bits=8 renormalize=off");
  EXPECT_EQ(point_label(axes, points[5]), "angle_bits=10 renormalize=table");
}

TEST(SweepLabel, NumbersAndBools) {
  const std::vector<SweepAxis> axes = {parse_sweep("light_unit.scale=0.25"),
                                       parse_sweep("light_unit.dither=true"),
                                       parse_sweep("name=x")};
  EXPECT_EQ(point_label(axes, expand_points(base_params(), axes)[0]),
            "scale=0.25 dither=true name=x");
}

TEST(SweepLabel, NoAxesIsEmpty) { EXPECT_EQ(point_label({}, base_params()), ""); }

TEST(SweepLabel, ClashingLastComponentsKeepMoreOfTheKey) {
  const json base = json::parse(R"({"a": {"bits": 1}, "b": {"bits": 2}, "bits": 3})");
  const std::vector<SweepAxis> axes = {parse_sweep("a.bits=8"), parse_sweep("b.bits=9"),
                                       parse_sweep("bits=10")};
  EXPECT_EQ(point_label(axes, expand_points(base, axes)[0]), "a.bits=8 b.bits=9 bits=10");
}

TEST(SweepLabel, MissingKeyThrows) {
  EXPECT_THROW(point_label({parse_sweep("x.y=1")}, base_params()), std::invalid_argument);
}

}  // namespace
}  // namespace bm::cli
