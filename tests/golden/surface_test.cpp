#include "bm/golden/surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Central difference of P, for checking the analytic partials.
Vec3 numeric_du(const Surface& s, double u, double v) {
  const double h = 1e-6;
  return (evaluate(s, u + h, v).p - evaluate(s, u - h, v).p) / (2 * h);
}
Vec3 numeric_dv(const Surface& s, double u, double v) {
  const double h = 1e-6;
  return (evaluate(s, u, v + h).p - evaluate(s, u, v - h).p) / (2 * h);
}

void expect_near(Vec3 a, Vec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Surface, PlaneIsTheUnitSquareScaled) {
  const Surface s = plane_surface(4.0, 2.0);
  const SurfacePoint p = evaluate(s, 0.75, 0.25);
  expect_near(p.p, {1.0, -0.5, 0.0}, tol::kIdentity);
  expect_near(p.pu, {4.0, 0.0, 0.0}, tol::kIdentity);
  expect_near(p.pv, {0.0, 2.0, 0.0}, tol::kIdentity);
  expect_near(p.n, {0.0, 0.0, 8.0}, tol::kIdentity);
}

TEST(Surface, AnalyticPartialsMatchFiniteDifferences) {
  for (const Surface& s : {sphere_surface(1.5), torus_surface(2.0, 0.5), plane_surface(3, 1)}) {
    for (double u : {0.1, 0.37, 0.8}) {
      for (double v : {0.2, 0.5, 0.77}) {
        const SurfacePoint p = evaluate(s, u, v);
        expect_near(p.pu, numeric_du(s, u, v), 1e-6);
        expect_near(p.pv, numeric_dv(s, u, v), 1e-6);
      }
    }
  }
}

TEST(Surface, NormalPointsOutwards) {
  const Surface sphere = sphere_surface(2.0);
  const SurfacePoint p = evaluate(sphere, 0.3, 0.6);
  EXPECT_GT(dot(p.n, p.p), 0.0);
  // On a sphere the outward normal is parallel to the position.
  expect_near(normalize(p.n), normalize(p.p), 1e-12);

  const Surface torus = torus_surface(2.0, 0.5);
  const SurfacePoint q = evaluate(torus, 0.0, 0.0);  // outer equator on +x
  expect_near(q.p, {2.5, 0.0, 0.0}, tol::kIdentity);
  expect_near(normalize(q.n), {1.0, 0.0, 0.0}, tol::kIdentity);
  const SurfacePoint inner = evaluate(torus, 0.0, 0.5);  // inner equator faces the axis
  expect_near(normalize(inner.n), {-1.0, 0.0, 0.0}, 1e-12);
}

TEST(Surface, AreasAreClosedForm) {
  EXPECT_DOUBLE_EQ(surface_area(plane_surface(4, 2)), 8.0);
  EXPECT_DOUBLE_EQ(surface_area(sphere_surface(2)), 16.0 * kPi);
  EXPECT_DOUBLE_EQ(surface_area(torus_surface(2, 0.5)), 4.0 * kPi * kPi);
}

TEST(Surface, RejectsDegenerateShapes) {
  EXPECT_THROW(plane_surface(0.0, 1.0), InputError);
  EXPECT_THROW(sphere_surface(-1.0), InputError);
  EXPECT_THROW(sphere_surface(std::nan("")), InputError);
  EXPECT_THROW(torus_surface(1.0, 1.0), InputError);  // self-intersecting
}

}  // namespace
}  // namespace bm::golden
