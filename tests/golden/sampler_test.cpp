#include "bm/golden/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bm/golden/error.hpp"
#include "bm/golden/render.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_vec_near(Vec3 a, Vec3 b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

double angle_between(Vec3 a, Vec3 b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

// A map of unit normals with angles theta0 + [0, spread) and phi0 + [0, spread).
NormalMap random_map(int w, int h, double theta0, double phi0, double spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.0, spread);
  NormalMap m(w, h);
  for (Vec3& n : m.data) n = from_angles({theta0 + d(rng), phi0 + d(rng)});
  return m;
}

Vec2 texel_centre(int i, int j, int w, int h) { return {(i + 0.5) / w, 1.0 - (j + 0.5) / h}; }

TEST(Sampler, ModeNames) {
  for (SamplerMode m : {SamplerMode::kNearest, SamplerMode::kBilinear, SamplerMode::kTrilinear}) {
    EXPECT_EQ(parse_sampler_mode(to_string(m)), m);
  }
  EXPECT_EQ(to_string(SamplerMode::kTrilinear), "trilinear");
  EXPECT_EQ(parse_sampler_mode("bilinear"), SamplerMode::kBilinear);
  EXPECT_FALSE(parse_sampler_mode("linear").has_value());
}

TEST(Sampler, NearestLevelRoundsHalvesDown) {
  EXPECT_EQ(nearest_mip_level(-3.0, 5), 0);
  EXPECT_EQ(nearest_mip_level(0.5, 5), 0);
  EXPECT_EQ(nearest_mip_level(0.51, 5), 1);
  EXPECT_EQ(nearest_mip_level(1.5, 5), 1);
  EXPECT_EQ(nearest_mip_level(1.51, 5), 2);
  EXPECT_EQ(nearest_mip_level(100.0, 5), 4);
  EXPECT_EQ(nearest_mip_level(kInf, 5), 4);
}

TEST(Sampler, NearestAtLevelZeroIsTheTexelOfLookup) {
  const MipChain chain = build_mip_chain(random_map(13, 7, 0.2, -1.0, 1.5, 3));
  const NormalMap& map = chain.level(0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uv(-2.5, 3.5);
  for (Edge edge : {Edge::kWrap, Edge::kClamp}) {
    for (double lambda : {-kInf, -3.0, 0.0, 0.5}) {
      for (int k = 0; k < 500; ++k) {
        const Vec2 p{uv(rng), uv(rng)};
        int i = 0, j = 0;
        texel_of(p, map.width, map.height, edge, i, j);
        const TexelFootprint f = texel_footprint(chain, p, lambda, edge, SamplerMode::kNearest);
        ASSERT_EQ(f.count, 1);
        EXPECT_EQ(f.taps[0].level, 0);
        EXPECT_EQ(f.taps[0].i, i);
        EXPECT_EQ(f.taps[0].j, j);
        // Bit for bit what the renderers look up today.
        const Vec3 n = sample_vector_domain(chain, p, lambda, edge, SamplerMode::kNearest);
        EXPECT_EQ(n.x, map.at(i, j).x);
        EXPECT_EQ(n.y, map.at(i, j).y);
        EXPECT_EQ(n.z, map.at(i, j).z);
        const Angles a = sample_angle_domain(chain, p, lambda, edge, SamplerMode::kNearest);
        EXPECT_EQ(a.theta, to_angles(map.at(i, j)).theta);
        EXPECT_EQ(a.phi, to_angles(map.at(i, j)).phi);
      }
    }
  }
}

TEST(Sampler, NearestInALowerLevelUsesThatLevelsTexelOf) {
  const MipChain chain = build_mip_chain(random_map(16, 8, 0.2, -1.0, 1.5, 5));
  const TexelFootprint f =
      texel_footprint(chain, {0.3, 0.6}, 2.2, Edge::kWrap, SamplerMode::kNearest);
  ASSERT_EQ(f.count, 1);
  EXPECT_EQ(f.taps[0].level, 2);  // 4x2: floor(0.3 * 4) = 1, floor(0.4 * 2) = 0
  EXPECT_EQ(f.taps[0].i, 1);
  EXPECT_EQ(f.taps[0].j, 0);
}

TEST(Sampler, BilinearAtTexelCentresReturnsTheTexel) {
  const MipChain chain = build_mip_chain(random_map(8, 4, 0.1, 0.5, 2.0, 7));
  const NormalMap& map = chain.level(0);
  for (Edge edge : {Edge::kWrap, Edge::kClamp}) {
    for (int j = 0; j < map.height; ++j) {
      for (int i = 0; i < map.width; ++i) {
        const Vec2 p = texel_centre(i, j, map.width, map.height);
        for (SamplerMode m : {SamplerMode::kBilinear, SamplerMode::kTrilinear}) {
          expect_vec_near(sample_vector_domain(chain, p, 0.0, edge, m), map.at(i, j),
                          tol::kIdentity);
          const Vec3 a = from_angles(sample_angle_domain(chain, p, 0.0, edge, m));
          expect_vec_near(a, map.at(i, j), tol::kIdentity);
        }
      }
    }
  }
}

TEST(Sampler, BilinearHalfwayIsTheNormalizedAverage) {
  const MipChain chain = build_mip_chain(random_map(8, 4, 0.1, 0.5, 2.0, 9));
  const NormalMap& map = chain.level(0);
  const int w = map.width, h = map.height;
  // Between columns 2 and 3 of row 1, and between rows 1 and 2 of column 5.
  const Vec2 across{3.0 / w, 1.0 - 1.5 / h}, down{5.5 / w, 1.0 - 2.0 / h};
  expect_vec_near(sample_vector_domain(chain, across, 0.0, Edge::kWrap, SamplerMode::kBilinear),
                  normalize(map.at(2, 1) + map.at(3, 1)), tol::kIdentity);
  expect_vec_near(sample_vector_domain(chain, down, 0.0, Edge::kWrap, SamplerMode::kBilinear),
                  normalize(map.at(5, 1) + map.at(5, 2)), tol::kIdentity);
  // Across the left edge at u = 0: wrap blends the last column with the
  // first, clamp reads the first twice.
  const Vec2 edge{0.0, 1.0 - 0.5 / h};
  expect_vec_near(sample_vector_domain(chain, edge, 0.0, Edge::kWrap, SamplerMode::kBilinear),
                  normalize(map.at(w - 1, 0) + map.at(0, 0)), tol::kIdentity);
  expect_vec_near(sample_vector_domain(chain, edge, 0.0, Edge::kClamp, SamplerMode::kBilinear),
                  map.at(0, 0), tol::kIdentity);
  // A quarter of the way: weights 3/4 and 1/4.
  const Vec2 quarter{2.75 / w, 1.0 - 1.5 / h};
  const TexelFootprint f =
      texel_footprint(chain, quarter, 0.0, Edge::kWrap, SamplerMode::kBilinear);
  ASSERT_EQ(f.count, 4);
  EXPECT_EQ(f.taps[0].i, 2);
  EXPECT_EQ(f.taps[1].i, 3);
  EXPECT_EQ(f.taps[0].j, 1);
  EXPECT_EQ(f.taps[2].j, 2);
  EXPECT_NEAR(f.taps[0].weight, 0.75, tol::kIdentity);
  EXPECT_NEAR(f.taps[1].weight, 0.25, tol::kIdentity);
  EXPECT_NEAR(f.taps[2].weight, 0.0, tol::kIdentity);
  EXPECT_NEAR(f.taps[3].weight, 0.0, tol::kIdentity);
}

TEST(Sampler, TrilinearBlendsTwoLevelsByTheFractionOfLambda) {
  // A 4x4 map of four constant 2x2 blocks: level 1 holds the blocks' normals
  // exactly and level 2 their normalized mean. At the centre of level 1's
  // texel (0, 0) bilinear reads only that texel; level 2 has one texel.
  const Vec3 a = normalize(Vec3{0.5, 0.0, 1.0}), b = normalize(Vec3{0.0, 0.5, 1.0});
  const Vec3 c = normalize(Vec3{-0.5, 0.0, 1.0}), d = normalize(Vec3{0.0, 0.0, 1.0});
  NormalMap map(4, 4);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) map.at(i, j) = j < 2 ? (i < 2 ? a : b) : (i < 2 ? c : d);
  }
  const MipChain chain = build_mip_chain(map);
  ASSERT_EQ(chain.count(), 3);
  const Vec3 mean = normalize(a + b + c + d);
  expect_vec_near(chain.level(2).at(0, 0), mean, tol::kIdentity);
  const Vec2 p{0.25, 0.75};
  const TexelFootprint f = texel_footprint(chain, p, 1.25, Edge::kClamp, SamplerMode::kTrilinear);
  ASSERT_EQ(f.count, 8);
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(f.taps[k].level, k < 4 ? 1 : 2);
    sum += f.taps[k].weight;
  }
  EXPECT_NEAR(sum, 1.0, tol::kIdentity);
  EXPECT_NEAR(f.taps[0].weight, 0.75, tol::kIdentity);
  expect_vec_near(sample_vector_domain(chain, p, 1.25, Edge::kClamp, SamplerMode::kTrilinear),
                  normalize(0.75 * a + 0.25 * mean), tol::kIdentity);
  // Bilinear picks the nearest level instead: 1.25 -> 1.
  expect_vec_near(sample_vector_domain(chain, p, 1.25, Edge::kClamp, SamplerMode::kBilinear), a,
                  tol::kIdentity);
  // Lambda clamps to [0, levels - 1]: one level, four texels, at either end.
  EXPECT_EQ(texel_footprint(chain, p, 9.0, Edge::kClamp, SamplerMode::kTrilinear).count, 4);
  EXPECT_EQ(texel_footprint(chain, p, 9.0, Edge::kClamp, SamplerMode::kTrilinear).taps[0].level, 2);
  expect_vec_near(sample_vector_domain(chain, p, 9.0, Edge::kClamp, SamplerMode::kTrilinear), mean,
                  tol::kIdentity);
  const TexelFootprint magnified =
      texel_footprint(chain, p, -kInf, Edge::kClamp, SamplerMode::kTrilinear);
  EXPECT_EQ(magnified.count, 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(magnified.taps[k].level, 0);
}

TEST(Sampler, BadSamplesAreInputErrors) {
  const MipChain chain = build_mip_chain(NormalMap(2, 2, Vec3{0, 0, 1}));
  EXPECT_THROW(texel_footprint(MipChain{}, {0.5, 0.5}, 0.0, Edge::kWrap, SamplerMode::kNearest),
               InputError);
  EXPECT_THROW(
      texel_footprint(chain, {std::nan(""), 0.5}, 0.0, Edge::kWrap, SamplerMode::kBilinear),
      InputError);
  EXPECT_THROW(
      texel_footprint(chain, {0.5, 0.5}, std::nan(""), Edge::kWrap, SamplerMode::kTrilinear),
      InputError);
  const WeightedAngles none[] = {{{0.3, 0.1}, 0.0}};
  EXPECT_THROW(blend_angles(none, 1), InputError);
}

// --- Angle-domain rules ------------------------------------------------------

TEST(AngleBlend, PhiBlendsAcrossTheSeamAtPlusMinusPi) {
  const WeightedAngles two[] = {{{1.0, kPi - 0.1}, 0.5}, {{1.0, -kPi + 0.1}, 0.5}};
  const Angles a = blend_angles(two, 2);
  EXPECT_NEAR(a.theta, 1.0, tol::kIdentity);
  EXPECT_NEAR(std::abs(a.phi), kPi, tol::kIdentity);  // +-pi, not 0
  // Three texels: offsets 0, 0.2 and 0.4 from the heaviest, weighted 1/2,
  // 1/4, 1/4, give pi - 0.1 + 0.15, back in range as -pi + 0.05.
  const WeightedAngles three[] = {
      {{1.0, -kPi + 0.1}, 0.25}, {{1.0, kPi - 0.1}, 0.5}, {{1.0, -kPi + 0.3}, 0.25}};
  EXPECT_NEAR(blend_angles(three, 3).phi, -kPi + 0.05, tol::kIdentity);
}

TEST(AngleBlend, SeamThroughTheSampler) {
  // A 2x1 map whose texels lie either side of the cut, sampled halfway.
  NormalMap map(2, 1);
  map.at(0, 0) = from_angles({1.0, kPi - 0.1});
  map.at(1, 0) = from_angles({1.0, -kPi + 0.1});
  const MipChain chain = build_mip_chain(map);
  const Angles a =
      sample_angle_domain(chain, {0.5, 0.5}, 0.0, Edge::kClamp, SamplerMode::kBilinear);
  EXPECT_NEAR(a.theta, 1.0, tol::kIdentity);
  EXPECT_NEAR(std::abs(a.phi), kPi, tol::kIdentity);
  // The vector domain agrees here: the two are mirror images about phi = pi.
  const Vec3 v = sample_vector_domain(chain, {0.5, 0.5}, 0.0, Edge::kClamp, SamplerMode::kBilinear);
  EXPECT_LT(angle_between(v, from_angles(a)), 0.01);
}

TEST(AngleBlend, APoleTexelDoesNotVoteOnPhi) {
  for (double pole_phi : {-2.9, 0.0, 2.7}) {
    const WeightedAngles two[] = {{{0.0, pole_phi}, 0.5}, {{0.4, 1.0}, 0.5}};
    const Angles a = blend_angles(two, 2);
    EXPECT_EQ(a.phi, 1.0);
    EXPECT_NEAR(a.theta, 0.2, tol::kIdentity);
    // Even when the pole texel weighs most: the reference is a voter.
    const WeightedAngles heavy[] = {{{0.0, pole_phi}, 0.9}, {{0.4, 1.0}, 0.1}};
    EXPECT_EQ(blend_angles(heavy, 2).phi, 1.0);
    EXPECT_NEAR(blend_angles(heavy, 2).theta, 0.04, tol::kIdentity);
  }
  // Within epsilon of the pole counts as the pole, and so does theta = pi.
  const WeightedAngles near_pole[] = {{{1e-10, -2.0}, 0.5}, {{0.4, 1.0}, 0.25}, {{kPi, 3.0}, 0.25}};
  EXPECT_EQ(blend_angles(near_pole, 3).phi, 1.0);
  // Two voters keep their weights relative to each other (1 : 3).
  const WeightedAngles mixed[] = {{{0.0, 3.0}, 0.5}, {{0.4, 1.0}, 0.125}, {{0.4, 2.0}, 0.375}};
  EXPECT_NEAR(blend_angles(mixed, 3).phi, 1.75, tol::kIdentity);
  // All at the pole: phi = 0.
  const WeightedAngles poles[] = {{{0.0, 2.0}, 0.5}, {{1e-12, -1.0}, 0.5}};
  EXPECT_EQ(blend_angles(poles, 2).phi, 0.0);
  EXPECT_EQ(blend_angles(poles, 2).theta, 0.5e-12);
}

TEST(AngleBlend, PoleThroughTheSampler) {
  // The flat texel's to_angles phi is 0; it must not drag phi towards 0.
  NormalMap map(2, 1);
  map.at(0, 0) = {0.0, 0.0, 1.0};
  map.at(1, 0) = from_angles({0.4, 1.0});
  const MipChain chain = build_mip_chain(map);
  const Angles a =
      sample_angle_domain(chain, {0.5, 0.5}, 0.0, Edge::kClamp, SamplerMode::kBilinear);
  EXPECT_NEAR(a.phi, 1.0, tol::kIdentity);
  EXPECT_NEAR(a.theta, 0.2, tol::kIdentity);
}

// --- Vector domain against angle domain ---------------------------------------

// The largest angle between the two blends over a grid of samples of every
// mode, lambda 0 to 2.
double largest_difference(const MipChain& chain) {
  double largest = 0.0;
  for (SamplerMode m : {SamplerMode::kBilinear, SamplerMode::kTrilinear}) {
    for (double lambda : {0.0, 0.7, 1.3, 2.0}) {
      for (int y = 0; y < 37; ++y) {
        for (int x = 0; x < 37; ++x) {
          const Vec2 p{(x + 0.31) / 37.0, (y + 0.17) / 37.0};
          const Vec3 v = sample_vector_domain(chain, p, lambda, Edge::kWrap, m);
          const Vec3 a = from_angles(sample_angle_domain(chain, p, lambda, Edge::kWrap, m));
          largest = std::max(largest, angle_between(v, a));
        }
      }
    }
  }
  return largest;
}

TEST(VectorAgainstAngle, AgreeToSecondOrderForNearbyNormals) {
  // Normals within 0.05 rad in theta and phi of (0.6, 0.8): the two blends
  // differ by at most about spread^2 / 8 (3.2e-4 rad measured here).
  const double spread = 0.05;
  const double d = largest_difference(build_mip_chain(random_map(16, 16, 0.6, 0.8, spread, 21)));
  EXPECT_LT(d, 0.15 * spread * spread);
  // Halving the spread divides the difference by about four.
  const double half =
      largest_difference(build_mip_chain(random_map(16, 16, 0.6, 0.8, spread / 2, 21)));
  EXPECT_LT(half, d / 3.0);
  EXPECT_GT(half, d / 5.0);
}

TEST(VectorAgainstAngle, NearThePoleTheyDifferToFirstOrder) {
  // theta in [0, spread) with any phi: close normals, scattered azimuths.
  // The difference stays below the largest theta (0.9 of it measured here)
  // but is no longer quadratic: halving the spread only halves it.
  auto pole_map = [](double spread) {
    NormalMap map = random_map(16, 16, 0.0, 0.0, spread, 23);
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> phi(-kPi, kPi);
    for (Vec3& n : map.data) n = from_angles({to_angles(n).theta, phi(rng)});
    return map;
  };
  const double d = largest_difference(build_mip_chain(pole_map(0.05)));
  EXPECT_LT(d, 0.05);
  EXPECT_GT(d, 0.5 * 0.05);
  const double half = largest_difference(build_mip_chain(pole_map(0.025)));
  EXPECT_GT(half, d / 2.5);
  EXPECT_LT(half, d / 1.5);
}

TEST(VectorAgainstAngle, FarApartNormalsDifferMeasurably) {
  // Opposite azimuths at theta = 0.8: as vectors the mean is the pole, as
  // angles it keeps theta = 0.8. phi = pi / 2 apart at theta = 1.
  NormalMap opposite(2, 1);
  opposite.at(0, 0) = from_angles({0.8, 0.0});
  opposite.at(1, 0) = from_angles({0.8, kPi});
  NormalMap quarter(2, 1);
  quarter.at(0, 0) = from_angles({1.0, 0.0});
  quarter.at(1, 0) = from_angles({1.0, kPi / 2});
  const Vec2 halfway{0.5, 0.5};
  auto difference = [&](const NormalMap& m) {
    const MipChain chain = build_mip_chain(m);
    const Vec3 v = sample_vector_domain(chain, halfway, 0.0, Edge::kClamp, SamplerMode::kBilinear);
    const Angles a = sample_angle_domain(chain, halfway, 0.0, Edge::kClamp, SamplerMode::kBilinear);
    return angle_between(v, from_angles(a));
  };
  EXPECT_NEAR(difference(opposite), 0.8, tol::kIdentity);
  // Vector: normalize(sin 1 (1/2, 1/2, 0) + (0, 0, cos 1)); angle: (1, pi/4).
  const double s = std::sin(1.0), c = std::cos(1.0);
  const Vec3 expected_vector = normalize(Vec3{s / 2, s / 2, c});
  EXPECT_NEAR(difference(quarter), angle_between(expected_vector, from_angles({1.0, kPi / 4})),
              tol::kIdentity);
  EXPECT_GT(difference(quarter), 0.1);  // 0.166 rad, 9.5 degrees
}

}  // namespace
}  // namespace bm::golden
