#include "bm/golden/angular.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Angular, AxesAndPoles) {
  Angles a = to_angles({0, 0, 1});
  EXPECT_DOUBLE_EQ(a.theta, 0.0);
  a = to_angles({0, 0, -1});
  EXPECT_DOUBLE_EQ(a.theta, kPi);
  a = to_angles({1, 0, 0});
  EXPECT_DOUBLE_EQ(a.theta, kPi / 2);
  EXPECT_DOUBLE_EQ(a.phi, 0.0);
  a = to_angles({0, -2, 0});
  EXPECT_DOUBLE_EQ(a.phi, -kPi / 2);
  a = to_angles({-1, 0, 0});
  EXPECT_DOUBLE_EQ(a.phi, kPi);
  a = to_angles({0, 0, 0});
  EXPECT_DOUBLE_EQ(a.theta, 0.0);
  EXPECT_DOUBLE_EQ(a.phi, 0.0);
}

TEST(Angular, LengthDoesNotEnterTheAngles) {
  const Vec3 v{0.3, -0.5, 0.8};
  const Angles a = to_angles(v), b = to_angles(0.25 * v);
  EXPECT_NEAR(a.theta, b.theta, tol::kIdentity);
  EXPECT_NEAR(a.phi, b.phi, tol::kIdentity);
  const Vec3 back = from_angles(a);
  const Vec3 unit = normalize(v);
  EXPECT_NEAR(back.x, unit.x, tol::kIdentity);
  EXPECT_NEAR(back.y, unit.y, tol::kIdentity);
  EXPECT_NEAR(back.z, unit.z, tol::kIdentity);
}

TEST(Angular, CosineEqualsTheDotProductOfUnitVectors) {
  for (double x = -1.0; x <= 1.0; x += 0.4) {
    for (double y = -1.0; y <= 1.0; y += 0.45) {
      const Vec3 p = normalize(Vec3{x, y, 0.7});
      const Vec3 q = normalize(Vec3{-y, 0.3 * x, x - 0.2});
      EXPECT_NEAR(angular_cosine(to_angles(p), to_angles(q)), dot(p, q), tol::kIdentity);
    }
  }
}

TEST(Angular, PhiWrapsAtPlusMinusPi) {
  // Azimuths just either side of the cut at +-pi are neighbours.
  const Angles a{1.0, kPi - 0.01}, b{1.0, -kPi + 0.01};
  const double s = std::sin(1.0), c = std::cos(1.0);
  EXPECT_NEAR(angular_cosine(a, b), c * c + s * s * std::cos(0.02), tol::kIdentity);
  EXPECT_GT(angular_cosine(a, b), 0.999);
}

TEST(Angular, AtThePoleAzimuthIsIrrelevant) {
  const Angles pole_a{0.0, 0.3}, pole_b{0.0, -2.9}, other{0.7, 1.1};
  EXPECT_NEAR(angular_cosine(pole_a, other), angular_cosine(pole_b, other), tol::kIdentity);
  EXPECT_NEAR(angular_cosine({kPi, 1.0}, {0.0, 0.0}), -1.0, tol::kIdentity);
}

}  // namespace
}  // namespace bm::golden
