#include "bm/cli/svg_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

// A minimal XML check for what render_svg emits: every start tag is closed in
// order, every '&' starts one of the five predefined entities, and no text
// holds a bare '<' or '>'. Returns "" if fine, else what is wrong.
std::string xml_problem(const std::string& svg) {
  std::vector<std::string> open;
  std::size_t pos = 0;
  while (pos < svg.size()) {
    const char c = svg[pos];
    if (c == '&') {
      bool known = false;
      for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
        known = known || svg.compare(pos, std::char_traits<char>::length(entity), entity) == 0;
      }
      if (!known) return "bare '&' at " + std::to_string(pos);
      ++pos;
      continue;
    }
    if (c == '>') return "bare '>' at " + std::to_string(pos);
    if (c != '<') {
      ++pos;
      continue;
    }
    const std::size_t end = svg.find('>', pos);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(pos);
    const std::string tag = svg.substr(pos + 1, end - pos - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside tag at " + std::to_string(pos);
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) {
        return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">");
      }
      open.pop_back();
    } else if (tag.empty() || !std::isalpha(static_cast<unsigned char>(tag[0]))) {
      return "odd tag '" + tag + "'";
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n/")));
    }
    pos = end + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  return "";
}

void expect_well_formed(const std::string& svg) {
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 40);
  std::string trimmed = svg;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) {
    trimmed.pop_back();
  }
  ASSERT_GE(trimmed.size(), 6u);
  EXPECT_EQ(trimmed.substr(trimmed.size() - 6), "</svg>");
  EXPECT_EQ(xml_problem(svg), "");
}

void expect_no_nan(const std::string& svg) {
  std::string lower = svg;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  EXPECT_EQ(lower.find("nan"), std::string::npos) << svg;
  EXPECT_EQ(lower.find("inf"), std::string::npos) << svg;
}

// The contents of the <text> elements inside <g class="...">.
std::vector<std::string> texts_in_group(const std::string& svg, const std::string& cls) {
  const std::size_t begin = svg.find("<g class=\"" + cls + "\"");
  if (begin == std::string::npos) return {};
  const std::size_t end = svg.find("</g>", begin);
  std::vector<std::string> texts;
  for (std::size_t pos = svg.find("<text", begin); pos < end; pos = svg.find("<text", pos)) {
    const std::size_t open_end = svg.find('>', pos) + 1;
    const std::size_t close = svg.find("</text>", open_end);
    texts.push_back(svg.substr(open_end, close - open_end));
    pos = close;
  }
  return texts;
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = haystack.find(needle); pos != std::string::npos;
       pos = haystack.find(needle, pos + 1)) {
    ++n;
  }
  return n;
}

PlotSpec psnr_plot() {
  PlotSpec spec;
  spec.title = "PSNR against angle bits";
  spec.x_label = "angle bits";
  spec.y_label = "PSNR (dB)";
  spec.series = {{"renormalize=off", {{8, 20.3}, {10, 31.0}, {12, 40.2}, {14, 48.7}}},
                 {"renormalize=table", {{8, 24.1}, {10, 35.5}, {12, 44.0}, {14, 47.9}}}};
  spec.y_reference_lines = {40.0};
  return spec;
}

using Labels = std::vector<std::string>;

TEST(SvgPlot, WellFormedWithTitleLabelsAndLegend) {
  const std::string svg = render_svg(psnr_plot());
  expect_well_formed(svg);
  expect_no_nan(svg);
  EXPECT_NE(svg.find(">PSNR against angle bits</text>"), std::string::npos);
  EXPECT_NE(svg.find(">angle bits</text>"), std::string::npos);
  EXPECT_NE(svg.find(">PSNR (dB)</text>"), std::string::npos);
  EXPECT_EQ(texts_in_group(svg, "legend"), (Labels{"renormalize=off", "renormalize=table"}));
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  // Four markers per series plus one per legend entry.
  EXPECT_EQ(count(svg, "<circle"), 10u);
  EXPECT_NE(svg.find("width=\"800\" height=\"500\""), std::string::npos);
}

TEST(SvgPlot, SeriesHaveDistinctColours) {
  PlotSpec spec;
  for (int k = 0; k < 10; ++k) spec.series.push_back({"s" + std::to_string(k), {{0, k}, {1, k}}});
  const std::string svg = render_svg(spec);
  std::set<std::string> colours;
  for (std::size_t pos = svg.find("<polyline"); pos != std::string::npos;
       pos = svg.find("<polyline", pos + 1)) {
    const std::size_t at = svg.find("stroke=\"", pos) + 8;
    colours.insert(svg.substr(at, svg.find('"', at) - at));
  }
  EXPECT_EQ(colours.size(), 10u);
  expect_well_formed(svg);
}

TEST(SvgPlot, EscapesSpecialCharacters) {
  PlotSpec spec;
  spec.title = "a & b < c > d \"e\" 'f'";
  spec.x_label = "<x>";
  spec.y_label = "y&y";
  spec.series = {{"</text><script>", {{1, 2}, {3, 4}}}};
  const std::string svg = render_svg(spec);
  expect_well_formed(svg);
  EXPECT_NE(svg.find("a &amp; b &lt; c &gt; d &quot;e&quot; &apos;f&apos;"), std::string::npos);
  EXPECT_NE(svg.find("&lt;x&gt;"), std::string::npos);
  EXPECT_NE(svg.find("y&amp;y"), std::string::npos);
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_EQ(texts_in_group(svg, "legend"), (Labels{"&lt;/text&gt;&lt;script&gt;"}));
}

TEST(SvgPlot, DropsControlCharacters) {
  PlotSpec spec;
  spec.title = std::string("a\x01") + "b";
  const std::string svg = render_svg(spec);
  EXPECT_NE(svg.find(">ab</text>"), std::string::npos);
}

TEST(SvgPlot, LinearTicksZeroToTen) {
  PlotSpec spec;
  spec.series = {{"s", {{0, 0}, {10, 1}}}};
  const std::string svg = render_svg(spec);
  EXPECT_EQ(texts_in_group(svg, "x-ticks"), (Labels{"0", "2", "4", "6", "8", "10"}));
  EXPECT_EQ(texts_in_group(svg, "y-ticks"), (Labels{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(SvgPlot, LinearTicksExtendToNiceValues) {
  const std::string svg = render_svg(psnr_plot());
  EXPECT_EQ(texts_in_group(svg, "x-ticks"), (Labels{"8", "10", "12", "14"}));
  EXPECT_EQ(texts_in_group(svg, "y-ticks"), (Labels{"20", "30", "40", "50"}));

  PlotSpec spec;
  spec.series = {{"s", {{-3, 0.013}, {97, 0.051}}}};
  const std::string other = render_svg(spec);
  EXPECT_EQ(texts_in_group(other, "x-ticks"), (Labels{"-20", "0", "20", "40", "60", "80", "100"}));
  EXPECT_EQ(texts_in_group(other, "y-ticks"),
            (Labels{"0.01", "0.02", "0.03", "0.04", "0.05", "0.06"}));
}

TEST(SvgPlot, LogTicksAreDecades) {
  PlotSpec spec;
  spec.log_x = true;
  spec.log_y = true;
  spec.series = {{"s", {{1, 0.001}, {1000, 0.1}}}};
  const std::string svg = render_svg(spec);
  expect_well_formed(svg);
  EXPECT_EQ(texts_in_group(svg, "x-ticks"), (Labels{"1", "10", "100", "1000"}));
  EXPECT_EQ(texts_in_group(svg, "y-ticks"), (Labels{"0.001", "0.01", "0.1"}));
}

TEST(SvgPlot, LogTicksBetweenDecades) {
  PlotSpec spec;
  spec.log_x = true;
  spec.series = {{"s", {{3, 1}, {450, 2}}}};
  EXPECT_EQ(texts_in_group(render_svg(spec), "x-ticks"), (Labels{"1", "10", "100", "1000"}));
}

TEST(SvgPlot, WideLogRangeKeepsFewLabels) {
  PlotSpec spec;
  spec.log_y = true;
  spec.series = {{"s", {{0, 1e-20}, {1, 1e20}}}};
  const std::string svg = render_svg(spec);
  const Labels y = texts_in_group(svg, "y-ticks");
  EXPECT_LE(y.size(), 11u);
  EXPECT_EQ(y.front(), "1e-20");
  EXPECT_EQ(y.back(), "1e20");
  expect_no_nan(svg);
}

TEST(SvgPlot, LogAxisRejectsZeroAndNegatives) {
  PlotSpec spec;
  spec.log_x = true;
  spec.series = {{"good", {{1, 1}}}, {"bad series", {{0, 1}, {1, 2}}}};
  try {
    render_svg(spec);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'bad series'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("logarithmic x axis"), std::string::npos) << e.what();
  }

  PlotSpec y_spec;
  y_spec.log_y = true;
  y_spec.series = {{"neg", {{1, -5}}}};
  EXPECT_THROW(render_svg(y_spec), std::invalid_argument);

  PlotSpec reference;
  reference.log_y = true;
  reference.y_reference_lines = {0.0};
  EXPECT_THROW(render_svg(reference), std::invalid_argument);
}

TEST(SvgPlot, NegativeValuesAreFineOnLinearAxes) {
  PlotSpec spec;
  spec.log_x = true;
  spec.series = {{"s", {{1, -5}, {10, -1}}}};
  expect_well_formed(render_svg(spec));
}

TEST(SvgPlot, SinglePoint) {
  PlotSpec spec;
  spec.series = {{"one", {{12, 40}}}};
  for (const bool log : {false, true}) {
    spec.log_x = spec.log_y = log;
    const std::string svg = render_svg(spec);
    expect_well_formed(svg);
    expect_no_nan(svg);
    EXPECT_EQ(count(svg, "<polyline"), 0u);
    EXPECT_EQ(count(svg, "<circle"), 2u);  // the point and its legend marker
    EXPECT_GE(texts_in_group(svg, "x-ticks").size(), 2u);
    EXPECT_GE(texts_in_group(svg, "y-ticks").size(), 2u);
  }
}

TEST(SvgPlot, ConstantSeries) {
  for (const double v : {0.0, 5.0, 10.0, -3.0, 1e-30, 1e30}) {
    PlotSpec spec;
    spec.series = {{"flat", {{1, v}, {2, v}, {3, v}}}};
    spec.log_y = v > 0;
    const std::string svg = render_svg(spec);
    expect_well_formed(svg);
    expect_no_nan(svg);
    EXPECT_GE(texts_in_group(svg, "y-ticks").size(), 2u) << v;
  }
}

TEST(SvgPlot, EmptySeriesAreSkipped) {
  PlotSpec spec = psnr_plot();
  spec.series.insert(spec.series.begin(), PlotSeries{"nothing here", {}});
  const std::string svg = render_svg(spec);
  EXPECT_EQ(svg.find("nothing here"), std::string::npos);
  EXPECT_EQ(texts_in_group(svg, "legend").size(), 2u);
}

TEST(SvgPlot, NoDataAtAll) {
  const std::string svg = render_svg(PlotSpec{});
  expect_well_formed(svg);
  expect_no_nan(svg);
  EXPECT_EQ(svg.find("class=\"legend\""), std::string::npos);
}

TEST(SvgPlot, ReferenceLinesAreDashedLabelledAndInRange) {
  PlotSpec spec;
  spec.series = {{"s", {{0, 20}, {1, 30}}}};
  spec.y_reference_lines = {45.0, 22.5};
  const std::string svg = render_svg(spec);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"6 4\""), 2u);
  EXPECT_EQ(texts_in_group(svg, "reference"), (Labels{"45"}));
  EXPECT_NE(svg.find(">22.5</text>"), std::string::npos);
  EXPECT_EQ(texts_in_group(svg, "y-ticks").back(), "45");

  spec.y_reference_lines = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(render_svg(spec), std::invalid_argument);
}

TEST(SvgPlot, NonFinitePointsBreakTheLine) {
  PlotSpec spec;
  const double inf = std::numeric_limits<double>::infinity();
  spec.series = {{"s", {{8, 30}, {9, 35}, {10, inf}, {11, 45}, {12, 50}}}};
  const std::string svg = render_svg(spec);
  expect_well_formed(svg);
  expect_no_nan(svg);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "<circle"), 5u);  // four points and the legend marker
}

TEST(SvgPlot, ExtremeValuesStayFinite) {
  PlotSpec spec;
  spec.series = {{"s", {{1e-300, 1e300}, {2e-300, 2e300}}}};
  const std::string svg = render_svg(spec);
  expect_well_formed(svg);
  expect_no_nan(svg);

  spec.series = {
      {"s", {{0, std::numeric_limits<double>::lowest()}, {1, std::numeric_limits<double>::max()}}}};
  EXPECT_THROW(render_svg(spec), std::invalid_argument);
}

TEST(SvgPlot, RejectsTinySizes) {
  PlotSpec spec;
  spec.width = 50;
  EXPECT_THROW(render_svg(spec), std::invalid_argument);
  spec.width = 800;
  spec.height = 0;
  EXPECT_THROW(render_svg(spec), std::invalid_argument);
}

TEST(SvgPlot, SmallestSizeStillWellFormed) {
  PlotSpec spec = psnr_plot();
  spec.width = 200;
  spec.height = 150;
  spec.series[0].name = std::string(200, 'n');
  const std::string svg = render_svg(spec);
  expect_well_formed(svg);
  expect_no_nan(svg);
  EXPECT_EQ(svg.find("=\"-"), std::string::npos) << "negative coordinate";
}

class SvgWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bm_svg_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SvgWriteTest, WritesTheRenderedDocument) {
  const std::string path = (dir_ / "plot.svg").string();
  write_svg(path, psnr_plot());
  std::ifstream in(path, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, render_svg(psnr_plot()));
}

TEST_F(SvgWriteTest, BadSpecWritesNothing) {
  PlotSpec spec;
  spec.log_y = true;
  spec.series = {{"s", {{1, 0}}}};
  EXPECT_THROW(write_svg((dir_ / "plot.svg").string(), spec), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(SvgWriteTest, UnwritableDirectoryThrows) {
  EXPECT_THROW(write_svg((dir_ / "missing" / "plot.svg").string(), psnr_plot()),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace bm::cli
