#include "bm/golden/perturb.hpp"

#include <gtest/gtest.h>

#include "bm/golden/surface.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

void expect_vec_near(Vec3 a, Vec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Perturb, TangentSpaceNormalIsEquationTwo) {
  const Vec3 n = tangent_space_normal({0.3, -0.4});
  const double len = std::sqrt(0.09 + 0.16 + 1.0);
  expect_vec_near(n, {-0.3 / len, 0.4 / len, 1.0 / len}, tol::kIdentity);
  expect_vec_near(tangent_space_normal({0, 0}), {0, 0, 1}, 0.0);
}

TEST(Perturb, BlinnReducesToTangentSpaceWithOrthonormalPartials) {
  // P_u = x, P_v = y: n = z, n x P_v = -x, n x P_u = y.
  const Vec3 n = blinn_normal({1, 0, 0}, {0, 1, 0}, 0.3, -0.4);
  expect_vec_near(n, {-0.3, 0.4, 1.0}, tol::kIdentity);
}

TEST(Perturb, BlinnOnAScaledPlaneMatchesTangentSpaceAfterNormalization) {
  // A 512 x 256 texel map on a plane of 512 x 256 world units: one texel is
  // one unit, and eq. 1 with the parameter gradient equals eq. 2.
  const Surface plane = plane_surface(512, 256);
  const SurfacePoint sp = evaluate(plane, 0.3, 0.6);
  const Gradient per_texel{0.25, -0.7};
  const Gradient g = parameter_gradient(per_texel, 512, 256, 1.0);
  EXPECT_DOUBLE_EQ(g.fu, 0.25 * 512);
  EXPECT_DOUBLE_EQ(g.fv, -0.7 * 256);
  expect_vec_near(normalize(blinn_normal(sp.pu, sp.pv, g.fu, g.fv)),
                  tangent_space_normal(per_texel), tol::kIdentity);
}

TEST(Perturb, BlinnNormalIsPerpendicularToTheDisplacedSurfaceToFirstOrder) {
  // Displace a sphere by D(u, v) = eps * sin(2 pi u) cos(pi v) along its unit
  // normal. To first order in eps the displaced surface's normal is Blinn's;
  // compare with finite differences of the displaced surface.
  const Surface s = sphere_surface(1.0);
  const double eps = 1e-4, pi = 3.14159265358979323846;
  auto D = [&](double u, double v) { return eps * std::sin(2 * pi * u) * std::cos(pi * v); };
  auto displaced = [&](double u, double v) {
    const SurfacePoint p = evaluate(s, u, v);
    return p.p + D(u, v) * normalize(p.n);
  };
  const double u = 0.3, v = 0.4, h = 1e-6;
  const Vec3 du = (displaced(u + h, v) - displaced(u - h, v)) / (2 * h);
  const Vec3 dv = (displaced(u, v + h) - displaced(u, v - h)) / (2 * h);
  const Vec3 exact = normalize(cross(du, dv));
  const double fu = (D(u + h, v) - D(u - h, v)) / (2 * h);
  const double fv = (D(u, v + h) - D(u, v - h)) / (2 * h);
  const SurfacePoint sp = evaluate(s, u, v);
  const Vec3 blinn = normalize(blinn_normal(sp.pu, sp.pv, fu, fv));
  const Vec3 unperturbed = normalize(sp.n);
  // The perturbation itself is O(eps). Blinn drops D * dn/du, which on a
  // sphere is parallel to n and leaves the direction alone: error O(eps^2).
  EXPECT_GT(length(exact - unperturbed), 5e-5);
  expect_vec_near(blinn, exact, 1e-6);
}

}  // namespace
}  // namespace bm::golden
