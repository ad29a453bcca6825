#include "bm/golden/normal_map.hpp"

#include <gtest/gtest.h>

#include "bm/golden/error.hpp"
#include "bm/golden/perturb.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

TEST(NormalMap, OpenGlConventionCodes) {
  EXPECT_EQ(encode_rgb8({0, 0, 1}), (Rgb8{128, 128, 255}));
  EXPECT_EQ(encode_rgb8({-1, 1, 0}), (Rgb8{0, 255, 128}));
  const Vec3 n = decode_rgb8({0, 255, 128});
  EXPECT_DOUBLE_EQ(n.x, -1.0);
  EXPECT_DOUBLE_EQ(n.y, 1.0);
  EXPECT_NEAR(n.z, 1.0 / 255.0, tol::kIdentity);
}

TEST(NormalMap, GreenIsUpTheImage) {
  // Heights rising up the image (towards row 0) tilt the normal down the
  // image: n_y < 0, green below mid-grey. Heights rising to the right tilt it
  // left: red below mid-grey.
  HeightMap up(3, 3), right(3, 3);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      up.at(i, j) = 1.0 - 0.3 * j;
      right.at(i, j) = 0.3 * i;
    }
  }
  const NormalMap nu = normal_map_from_gradients(gradients(up, Filter::kCentral, Edge::kClamp, 1));
  const NormalMap nr =
      normal_map_from_gradients(gradients(right, Filter::kCentral, Edge::kClamp, 1));
  EXPECT_LT(encode_rgb8(nu.at(1, 1))[1], 128);
  EXPECT_EQ(encode_rgb8(nu.at(1, 1))[0], 128);
  EXPECT_LT(encode_rgb8(nr.at(1, 1))[0], 128);
  EXPECT_EQ(encode_rgb8(nr.at(1, 1))[1], 128);
}

TEST(NormalMap, QuantizationErrorIsAtMostHalfACode) {
  for (double fu = -2.0; fu <= 2.0; fu += 0.37) {
    for (double fv = -2.0; fv <= 2.0; fv += 0.41) {
      const Vec3 n = tangent_space_normal({fu, fv});
      const Vec3 d = decode_rgb8(encode_rgb8(n));
      EXPECT_LE(std::fabs(d.x - n.x), 1.0 / 255.0 + tol::kIdentity);
      EXPECT_LE(std::fabs(d.y - n.y), 1.0 / 255.0 + tol::kIdentity);
      EXPECT_LE(std::fabs(d.z - n.z), 1.0 / 255.0 + tol::kIdentity);
    }
  }
}

TEST(NormalMap, GradientFromNormalInvertsEquationTwo) {
  const Gradient g = gradient_from_normal(tangent_space_normal({0.7, -1.3}));
  EXPECT_NEAR(g.fu, 0.7, tol::kIdentity);
  EXPECT_NEAR(g.fv, -1.3, tol::kIdentity);
  EXPECT_THROW(gradient_from_normal({1, 0, 0}), InputError);
  EXPECT_THROW(gradient_from_normal({0, 0, -1}), InputError);
}

TEST(NormalMap, Rgb8MapToGradientsNamesABadTexel) {
  Grid<Rgb8> texels(2, 2, Rgb8{128, 128, 255});
  const GradientMap g = gradients_from_rgb8(texels);
  EXPECT_NEAR(g.at(0, 0).fu, -(1.0 / 255.0) / 1.0, tol::kIdentity);
  texels.at(1, 1) = Rgb8{128, 128, 127};
  try {
    gradients_from_rgb8(texels);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(1, 1)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(gradients_from_rgb8(Grid<Rgb8>{}), InputError);
}

}  // namespace
}  // namespace bm::golden
