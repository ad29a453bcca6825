#include "bm/golden/gradient.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

HeightMap from_rows(std::initializer_list<std::initializer_list<double>> rows) {
  HeightMap h(static_cast<int>(rows.begin()->size()), static_cast<int>(rows.size()));
  int j = 0;
  for (const auto& row : rows) {
    int i = 0;
    for (double x : row) h.at(i++, j) = x;
    ++j;
  }
  return h;
}

constexpr Filter kAllFilters[] = {Filter::kForward, Filter::kCentral, Filter::kPrewitt,
                                  Filter::kSobel};

TEST(Gradient, EveryFilterReturnsTheSameGradientOnALinearRamp) {
  // h = a*i - c*j rises by a per step right and by c per step up the image.
  const double a = 0.01, c = 0.02, s = 3.0;
  HeightMap h(9, 7);
  for (int j = 0; j < h.height; ++j) {
    for (int i = 0; i < h.width; ++i) h.at(i, j) = 0.3 + a * i - c * j;
  }
  for (Filter f : kAllFilters) {
    for (int j = 1; j < h.height - 1; ++j) {
      for (int i = 1; i < h.width - 1; ++i) {
        const Gradient g = gradient_at(h, i, j, f, Edge::kClamp, s);
        EXPECT_NEAR(g.fu, s * a, tol::kIdentity) << to_string(f);
        EXPECT_NEAR(g.fv, s * c, tol::kIdentity) << to_string(f);
      }
    }
  }
}

// Hand-computed on the 3x3 patch below, centre texel (1, 1):
//   row 0: 0.1 0.2 0.4
//   row 1: 0.0 0.5 0.9
//   row 2: 0.3 0.3 0.6
TEST(Gradient, HandComputedCentreTexel) {
  const HeightMap h = from_rows({{0.1, 0.2, 0.4}, {0.0, 0.5, 0.9}, {0.3, 0.3, 0.6}});
  const double s = 2.0;
  // forward: (h(2,1) - h(1,1), h(1,0) - h(1,1)) = (0.4, -0.3)
  Gradient g = gradient_at(h, 1, 1, Filter::kForward, Edge::kClamp, s);
  EXPECT_NEAR(g.fu, 0.8, tol::kIdentity);
  EXPECT_NEAR(g.fv, -0.6, tol::kIdentity);
  // central: ((0.9 - 0.0)/2, (0.2 - 0.3)/2) = (0.45, -0.05)
  g = gradient_at(h, 1, 1, Filter::kCentral, Edge::kClamp, s);
  EXPECT_NEAR(g.fu, 0.9, tol::kIdentity);
  EXPECT_NEAR(g.fv, -0.1, tol::kIdentity);
  // Prewitt: du = (0.4-0.1) + (0.9-0.0) + (0.6-0.3) = 1.5, /6 = 0.25
  //          dv = (0.1-0.3) + (0.2-0.3) + (0.4-0.6) = -0.5, /6
  g = gradient_at(h, 1, 1, Filter::kPrewitt, Edge::kClamp, s);
  EXPECT_NEAR(g.fu, 2.0 * 1.5 / 6.0, tol::kIdentity);
  EXPECT_NEAR(g.fv, 2.0 * -0.5 / 6.0, tol::kIdentity);
  // Sobel: du = 0.3 + 2*0.9 + 0.3 = 2.4, /8; dv = -0.2 + 2*(-0.1) - 0.2 = -0.6, /8
  g = gradient_at(h, 1, 1, Filter::kSobel, Edge::kClamp, s);
  EXPECT_NEAR(g.fu, 2.0 * 2.4 / 8.0, tol::kIdentity);
  EXPECT_NEAR(g.fv, 2.0 * -0.6 / 8.0, tol::kIdentity);
}

TEST(Gradient, EdgeModesAtTheBorder) {
  const HeightMap h = from_rows({{0.1, 0.2, 0.4}, {0.0, 0.5, 0.9}, {0.3, 0.3, 0.6}});
  // Texel (0, 1), central. Clamp: left neighbour is itself: (0.5 - 0.0)/2.
  Gradient g = gradient_at(h, 0, 1, Filter::kCentral, Edge::kClamp, 1.0);
  EXPECT_NEAR(g.fu, 0.25, tol::kIdentity);
  EXPECT_NEAR(g.fv, (0.1 - 0.3) / 2, tol::kIdentity);
  // Wrap: left neighbour is (2, 1): (0.5 - 0.9)/2.
  g = gradient_at(h, 0, 1, Filter::kCentral, Edge::kWrap, 1.0);
  EXPECT_NEAR(g.fu, -0.2, tol::kIdentity);
  // Texel (1, 0): the row above wraps to row 2 (0.3), clamps to row 0 (0.2).
  EXPECT_NEAR(gradient_at(h, 1, 0, Filter::kCentral, Edge::kWrap, 1.0).fv, (0.3 - 0.5) / 2,
              tol::kIdentity);
  EXPECT_NEAR(gradient_at(h, 1, 0, Filter::kCentral, Edge::kClamp, 1.0).fv, (0.2 - 0.5) / 2,
              tol::kIdentity);
  EXPECT_DOUBLE_EQ(sample_height(h, -1, -1, Edge::kWrap), 0.6);
  EXPECT_DOUBLE_EQ(sample_height(h, 5, -4, Edge::kClamp), 0.4);
}

TEST(Gradient, MapMatchesPointwiseAndScalesLinearly) {
  const HeightMap h = from_rows({{0.1, 0.2, 0.4}, {0.0, 0.5, 0.9}, {0.3, 0.3, 0.6}});
  const GradientMap g = gradients(h, Filter::kSobel, Edge::kWrap, 4.0);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Gradient one = gradient_at(h, i, j, Filter::kSobel, Edge::kWrap, 1.0);
      EXPECT_NEAR(g.at(i, j).fu, 4.0 * one.fu, tol::kIdentity);
      EXPECT_NEAR(g.at(i, j).fv, 4.0 * one.fv, tol::kIdentity);
    }
  }
}

TEST(Gradient, BadInputIsRejected) {
  EXPECT_THROW(gradients(HeightMap{}, Filter::kCentral, Edge::kClamp, 1.0), InputError);
  HeightMap h(2, 2, 0.5);
  EXPECT_THROW(gradients(h, Filter::kCentral, Edge::kClamp, std::nan("")), InputError);
  h.at(1, 0) = std::numeric_limits<double>::infinity();
  try {
    gradients(h, Filter::kCentral, Edge::kClamp, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(1, 0)"), std::string::npos) << e.what();
  }
}

TEST(Gradient, NamesRoundTrip) {
  for (Filter f : kAllFilters) EXPECT_EQ(parse_filter(to_string(f)), f);
  EXPECT_EQ(parse_edge("wrap"), Edge::kWrap);
  EXPECT_EQ(parse_edge("clamp"), Edge::kClamp);
  EXPECT_FALSE(parse_filter("laplace").has_value());
  EXPECT_FALSE(parse_edge("mirror").has_value());
}

}  // namespace
}  // namespace bm::golden
