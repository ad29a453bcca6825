#include "bm/golden/gradient_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "bm/golden/error.hpp"
#include "bm/golden/procedural.hpp"

namespace bm::golden {
namespace {

constexpr Filter kAllFilters[] = {Filter::kForward, Filter::kCentral, Filter::kPrewitt,
                                  Filter::kSobel};
constexpr Edge kAllEdges[] = {Edge::kClamp, Edge::kWrap};

// Heights with no symmetry a wrong neighbour could hide behind.
HeightMap irregular(int width, int height) {
  HeightMap h(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i)
      h.at(i, j) = std::fmod(0.37 * i * i + 0.61 * j + 0.13 * i * j, 1.0);
  }
  return h;
}

std::vector<Gradient> band(const GradientSource& s, int first, int end) {
  std::vector<Gradient> out(static_cast<std::size_t>(end - first) *
                            static_cast<std::size_t>(s.width()));
  s.rows(first, end, out.data());
  return out;
}

TEST(HeightGradientSource, EveryBandEqualsTheWholeMapsGradientsValueForValue) {
  const HeightMap h = irregular(7, 6);
  for (Filter f : kAllFilters) {
    for (Edge e : kAllEdges) {
      const GradientMap whole = gradients(h, f, e, 2.5);
      const HeightGradientSource source(std::make_shared<HeightMapRows>(h), f, e, 2.5);
      for (int first = 0; first < h.height; ++first) {
        for (int end = first + 1; end <= h.height; ++end) {
          const std::vector<Gradient> b = band(source, first, end);
          for (int j = first; j < end; ++j) {
            for (int i = 0; i < h.width; ++i) {
              const Gradient& got = b[static_cast<std::size_t>((j - first) * h.width + i)];
              // Exactly: the same sums in the same order.
              EXPECT_EQ(got.fu, whole.at(i, j).fu) << to_string(f) << to_string(e) << i << j;
              EXPECT_EQ(got.fv, whole.at(i, j).fv) << to_string(f) << to_string(e) << i << j;
            }
          }
        }
      }
    }
  }
}

TEST(HeightGradientSource, OneRowAndOneColumnMapsHaveNoSlope) {
  for (Edge e : kAllEdges) {
    const HeightGradientSource row(std::make_shared<HeightMapRows>(irregular(5, 1)), Filter::kSobel,
                                   e, 1.0);
    for (const Gradient& g : band(row, 0, 1)) EXPECT_EQ(g.fv, 0.0);
    const HeightGradientSource column(std::make_shared<HeightMapRows>(irregular(1, 5)),
                                      Filter::kSobel, e, 1.0);
    for (const Gradient& g : band(column, 0, 5)) EXPECT_EQ(g.fu, 0.0);
  }
}

TEST(HeightGradientSource, CentralDifferenceByHand) {
  // Row 1 of a 3x3 map, clamped: F_u at i = 1 is s (h(2,1) - h(0,1)) / 2 and
  // F_v is s (h(1,0) - h(1,2)) / 2.
  HeightMap h(3, 3);
  const double v[3][3] = {{0.0, 0.2, 0.0}, {0.1, 0.5, 0.9}, {0.0, 0.6, 0.0}};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) h.at(i, j) = v[j][i];
  }
  const HeightGradientSource s(std::make_shared<HeightMapRows>(h), Filter::kCentral, Edge::kClamp,
                               4.0);
  const std::vector<Gradient> b = band(s, 1, 2);
  EXPECT_DOUBLE_EQ(b[1].fu, 4.0 * (0.9 - 0.1) / 2);
  EXPECT_DOUBLE_EQ(b[1].fv, 4.0 * (0.2 - 0.6) / 2);
  // At i = 0 the clamp repeats column 0: (h(1,1) - h(0,1)) / 2.
  EXPECT_DOUBLE_EQ(b[0].fu, 4.0 * (0.5 - 0.1) / 2);
}

TEST(HeightGradientSource, ANonFiniteHeightIsNamedWhenItsRowIsMade) {
  HeightMap h = irregular(4, 4);
  h.at(2, 3) = std::numeric_limits<double>::quiet_NaN();
  const HeightGradientSource s(std::make_shared<HeightMapRows>(h), Filter::kCentral, Edge::kWrap,
                               1.0);
  // Rows 0 to 2 read row 3 only as a neighbour (row 0's, wrapped, and row
  // 2's): it is reported where it is a row of its own.
  EXPECT_NO_THROW(band(s, 0, 3));
  try {
    band(s, 3, 4);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "height at texel (2, 3) is not finite");
  }
  EXPECT_THROW(gradient_map(s), InputError);
}

TEST(HeightGradientSource, RefusesAnEmptyMapAndANonFiniteScale) {
  EXPECT_THROW(HeightGradientSource(std::make_shared<HeightMapRows>(HeightMap()), Filter::kCentral,
                                    Edge::kWrap, 1.0),
               InputError);
  EXPECT_THROW(
      HeightGradientSource(std::make_shared<HeightMapRows>(irregular(2, 2)), Filter::kCentral,
                           Edge::kWrap, std::numeric_limits<double>::infinity()),
      InputError);
}

TEST(GradientMap, OfABuiltInMapsRowsEqualsTheGradientsOfItsWholeHeights) {
  // 100 rows: several of gradient_map's row blocks, each with its own
  // neighbour rows.
  for (const char* name : {"bricks", "ripples", "noise"}) {
    const HeightGradientSource s(builtin_height_rows(name, 64, 100), Filter::kSobel, Edge::kWrap,
                                 4.0);
    const GradientMap streamed = gradient_map(s);
    const GradientMap whole =
        gradients(*builtin_height_map(name, 64, 100), Filter::kSobel, Edge::kWrap, 4.0);
    ASSERT_EQ(streamed.data.size(), whole.data.size());
    for (std::size_t k = 0; k < whole.data.size(); ++k) {
      ASSERT_EQ(streamed.data[k].fu, whole.data[k].fu) << name << " texel " << k;
      ASSERT_EQ(streamed.data[k].fv, whole.data[k].fv) << name << " texel " << k;
    }
  }
}

TEST(GradientMapSource, HandsOutItsRows) {
  GradientMap g(2, 3);
  for (int k = 0; k < 6; ++k) g.data[static_cast<std::size_t>(k)] = {k * 1.0, -k * 1.0};
  const GradientMapSource s(g);
  const std::vector<Gradient> b = band(s, 1, 3);
  ASSERT_EQ(b.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(b[static_cast<std::size_t>(k)].fu, k + 2.0);
    EXPECT_EQ(b[static_cast<std::size_t>(k)].fv, -(k + 2.0));
  }
}

}  // namespace
}  // namespace bm::golden
