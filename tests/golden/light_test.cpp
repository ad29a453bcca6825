#include "bm/golden/light.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

TEST(Light, DirectionalLightIsNormalized) {
  const Light l = directional_light({0, 3, 4});
  EXPECT_DOUBLE_EQ(l.v.y, 0.6);
  EXPECT_DOUBLE_EQ(l.v.z, 0.8);
  const Vec3 d = light_direction(l, {100, -5, 2});
  EXPECT_DOUBLE_EQ(d.y, 0.6);
}

TEST(Light, PointLightPointsFromTheSurfaceToTheLight) {
  const Light l = point_light({1, 2, 3});
  const Vec3 d = light_direction(l, {1, 2, 1});
  EXPECT_DOUBLE_EQ(d.z, 1.0);
  EXPECT_THROW(light_direction(l, {1, 2, 3}), InputError);
}

TEST(Light, BadLightsAreRejected) {
  try {
    directional_light({0, 0, 0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero length"), std::string::npos);
  }
  EXPECT_THROW(directional_light({std::nan(""), 0, 1}), InputError);
  EXPECT_THROW(point_light({0, std::numeric_limits<double>::infinity(), 0}), InputError);
}

// A direction only has to be non-zero: huge and tiny components (whose
// squares leave the doubles) still give it, instead of (0, 0, 0) or "zero".
TEST(Light, HugeAndTinyDirectionsAreNormalized) {
  for (double s : {1e155, 1e200, 1e-200}) {
    const Light l = directional_light({s, 0.0, s});
    EXPECT_NEAR(l.v.x, 1.0 / std::sqrt(2.0), 1e-15) << s;
    EXPECT_NEAR(l.v.z, 1.0 / std::sqrt(2.0), 1e-15) << s;
  }
  const Vec3 d = light_direction(point_light({1e200, 1e200, 1e200}), {0.0, 0.0, 0.0});
  EXPECT_NEAR(d.x, 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(Light, HalfVector) {
  const Vec3 h = half_vector({1, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(h.x, std::sqrt(0.5), tol::kIdentity);
  EXPECT_NEAR(h.y, std::sqrt(0.5), tol::kIdentity);
  const Vec3 opposite = half_vector({0, 0, -1}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(opposite.z, 1.0);
}

TEST(Light, ShadingEquation) {
  Material m;
  EXPECT_DOUBLE_EQ(shade(0.6, 0.9, m), 0.6);   // diffuse only
  EXPECT_DOUBLE_EQ(shade(-0.6, 0.9, m), 0.0);  // facing away: clamped at zero
  m.ambient = 0.1;
  m.specular = 0.5;
  m.shininess = 2.0;
  EXPECT_DOUBLE_EQ(shade(0.6, 0.9, m), 0.1 + 0.6 + 0.5 * 0.81);
  EXPECT_DOUBLE_EQ(shade(0.6, -0.9, m), 0.1 + 0.6);
}

TEST(Light, MaterialRanges) {
  EXPECT_NO_THROW(validate(Material{}));
  EXPECT_THROW(validate(Material{-0.1, 0, 8}), InputError);
  EXPECT_THROW(validate(Material{0, 1.5, 8}), InputError);
  EXPECT_THROW(validate(Material{0, 0, 0.5}), InputError);
  EXPECT_THROW(validate(Material{0, 0, std::nan("")}), InputError);
  try {
    validate(Material{0, 0, 2000});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shininess"), std::string::npos);
  }
}

}  // namespace
}  // namespace bm::golden
