#include "bm/golden/render.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/procedural.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr Method kMethods[] = {Method::kBlinn, Method::kPeercy, Method::kAngular};
constexpr LightVector kTreatments[] = {LightVector::kExact, LightVector::kInterpolated,
                                       LightVector::kRenormalized};

RenderSettings flat_settings(int w, int h, Method m) {
  RenderSettings s;
  s.method = m;
  s.width = w;
  s.height = h;
  s.light = directional_light({-1, 1, 1});
  return s;
}

RenderResult render_flat(const HeightMap& h, double scale, const RenderSettings& s) {
  const Scene scene = make_scene(SceneKind::kFlat, h.width, h.height);
  const BumpTexture bump =
      make_bump_texture(gradients(h, Filter::kCentral, Edge::kWrap, scale), Edge::kWrap);
  return render(scene, bump, s);
}

// h = 0.5 + 0.25 sin(2 pi i / 16) + 0.25 sin(2 pi j / 8), central differences
// with wrap (the map holds whole periods). Closed form of the central
// difference of sin(2 pi k / P): cos(2 pi k / P) sin(2 pi / P), and v runs
// up the image, against j:
//   F_u =  s * 0.25 * cos(2 pi i / 16) * sin(2 pi / 16)
//   F_v = -s * 0.25 * cos(2 pi j / 8)  * sin(2 pi / 8)
// n' = (-F_u, -F_v, 1)/N, l = (-1, 1, 1)/sqrt(3), I = max(0, (F_u - F_v + 1)/(sqrt(3) N)).
TEST(Render, SinusoidalPlaneMatchesItsClosedForm) {
  const int w = 64, h = 32;
  const double s = 3.0;
  HeightMap hm(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      hm.at(i, j) = 0.5 + 0.25 * std::sin(2 * kPi * i / 16) + 0.25 * std::sin(2 * kPi * j / 8);
    }
  }
  for (Method m : kMethods) {
    const RenderResult r = render_flat(hm, s, flat_settings(w, h, m));
    ASSERT_EQ(r.shaded, w * h) << "flat must shade every pixel exactly once";
    double max_err = 0.0;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const double fu = s * 0.25 * std::cos(2 * kPi * i / 16) * std::sin(2 * kPi / 16);
        const double fv = -s * 0.25 * std::cos(2 * kPi * j / 8) * std::sin(2 * kPi / 8);
        const double expected =
            std::fmax(0.0, (fu - fv + 1.0) / (std::sqrt(3.0) * std::sqrt(1 + fu * fu + fv * fv)));
        max_err = std::fmax(max_err, std::fabs(r.image.at(i, j) - expected));
      }
    }
    EXPECT_LT(max_err, tol::kMethodAgreement) << to_string(m);
  }
}

TEST(Render, ConstantHeightGivesLambertOnFlat) {
  const HeightMap hm(40, 30, 0.7);
  for (Method m : kMethods) {
    const RenderResult r = render_flat(hm, 5.0, flat_settings(40, 30, m));
    for (double x : r.image.data) EXPECT_NEAR(x, 1.0 / std::sqrt(3.0), tol::kMethodAgreement);
  }
}

// Lambert on the sphere: with a constant map every method reduces to
// max(0, n.l) with n the sphere's normal where the pixel's ray meets it. The
// reference here is an independent ray-sphere intersection; the tolerance
// covers the tessellation (96 x 48 segments) only.
TEST(Render, ConstantHeightGivesLambertOnTheSphere) {
  const int w = 96, h = 96;
  const Scene scene = make_scene(SceneKind::kSphere, w, h);
  const BumpTexture bump = make_bump_texture(
      gradients(HeightMap(64, 32, 0.2), Filter::kSobel, Edge::kWrap, 4.0), Edge::kWrap);
  const Vec3 l = normalize(Vec3{-1, -1, 1});
  const ViewBasis vb = view_basis(scene.camera);
  const double half = std::tan(0.5 * scene.camera.fov_y_degrees * kPi / 180.0);
  const double radius = 1.5;
  for (Method m : kMethods) {
    for (LightVector lv : kTreatments) {
      RenderSettings s;
      s.method = m;
      s.light_vector = lv;
      s.width = w;
      s.height = h;
      s.light = directional_light(l);
      const RenderResult r = render(scene, bump, s);
      int compared = 0;
      for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
          const double x = (2.0 * (i + 0.5) / w - 1.0) * half;
          const double y = (1.0 - 2.0 * (j + 0.5) / h) * half;
          const Vec3 d = normalize(vb.forward + x * vb.right + y * vb.up);
          const Vec3 o = scene.camera.eye;
          const double b = dot(o, d), c = dot(o, o) - radius * radius;
          const double disc = b * b - c;
          // Skip the rim, where the tessellated silhouette and the sphere differ.
          if (disc < 0.05) {
            if (disc < -0.05) {
              EXPECT_EQ(r.covered.at(i, j), 0) << i << "," << j;
            }
            continue;
          }
          const Vec3 hit = o + (-b - std::sqrt(disc)) * d;
          const double expected = std::fmax(0.0, dot(hit / radius, l));
          ASSERT_EQ(r.covered.at(i, j), 1) << i << "," << j;
          EXPECT_NEAR(r.image.at(i, j), expected, 5e-3)
              << to_string(m) << "/" << to_string(lv) << " at " << i << "," << j;
          ++compared;
        }
      }
      EXPECT_GT(compared, w * h / 4);
    }
  }
}

TEST(Render, MethodsAgreeOnFlatForEveryTreatment) {
  const HeightMap hm = bricks(64, 48);
  for (LightVector lv : kTreatments) {
    RenderSettings s = flat_settings(64, 48, Method::kBlinn);
    s.light_vector = lv;
    s.material = {0.1, 0.4, 20.0};
    const RenderResult ref = render_flat(hm, 4.0, s);
    for (Method m : {Method::kPeercy, Method::kAngular}) {
      s.method = m;
      const RenderResult r = render_flat(hm, 4.0, s);
      for (std::size_t k = 0; k < r.image.data.size(); ++k) {
        ASSERT_NEAR(r.image.data[k], ref.image.data[k], tol::kMethodAgreement)
            << to_string(m) << "/" << to_string(lv) << " pixel " << k;
      }
    }
  }
  // A point light varies across the quad, so only the exact treatment
  // matches Blinn there; interpolation of l' is Peercy's approximation.
  RenderSettings s = flat_settings(64, 48, Method::kBlinn);
  s.light = point_light({10, -5, 30});
  s.light_vector = LightVector::kExact;
  const RenderResult ref = render_flat(hm, 4.0, s);
  for (Method m : {Method::kPeercy, Method::kAngular}) {
    s.method = m;
    const RenderResult r = render_flat(hm, 4.0, s);
    for (std::size_t k = 0; k < r.image.data.size(); ++k) {
      ASSERT_NEAR(r.image.data[k], ref.image.data[k], tol::kMethodAgreement) << to_string(m);
    }
  }
}

TEST(Render, InterpolationShortensTheLightVector) {
  // A point light close to the sphere: l' swings a lot across a triangle.
  const Scene scene = make_scene(SceneKind::kSphere, 64, 64);
  const BumpTexture bump = make_bump_texture(
      gradients(ripples(64, 64), Filter::kCentral, Edge::kWrap, 2.0), Edge::kWrap);
  RenderSettings s;
  s.method = Method::kPeercy;
  s.width = s.height = 64;
  s.light = point_light({0, -1.7, 0.2});
  s.light_vector = LightVector::kInterpolated;
  const RenderResult interpolated = render(scene, bump, s);
  EXPECT_LT(interpolated.min_light_length, 0.999);
  EXPECT_GT(interpolated.min_light_length, 0.5);
  s.light_vector = LightVector::kRenormalized;
  const RenderResult renormalized = render(scene, bump, s);
  EXPECT_DOUBLE_EQ(renormalized.min_light_length, interpolated.min_light_length);
  // Shortened vectors darken the diffuse term; renormalizing restores it.
  double sum_interpolated = 0.0, sum_renormalized = 0.0;
  for (std::size_t k = 0; k < renormalized.image.data.size(); ++k) {
    sum_interpolated += interpolated.image.data[k];
    sum_renormalized += renormalized.image.data[k];
  }
  EXPECT_LT(sum_interpolated, sum_renormalized);
  s.light_vector = LightVector::kExact;
  EXPECT_DOUBLE_EQ(render(scene, bump, s).min_light_length, 1.0);
}

TEST(Render, TexelAddressing) {
  int i = 0, j = 0;
  texel_of({0.0, 1.0}, 8, 4, Edge::kClamp, i, j);  // top-left corner
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 0);
  texel_of({1.0, 0.0}, 8, 4, Edge::kClamp, i, j);  // bottom-right, clamped
  EXPECT_EQ(i, 7);
  EXPECT_EQ(j, 3);
  texel_of({1.0, 0.0}, 8, 4, Edge::kWrap, i, j);  // wraps to the first texel
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 0);
  texel_of({-0.01, 0.6}, 8, 4, Edge::kWrap, i, j);
  EXPECT_EQ(i, 7);
  EXPECT_EQ(j, 1);
}

TEST(Render, BadSettingsAreRejected) {
  const HeightMap hm(8, 8, 0.5);
  RenderSettings s = flat_settings(8, 8, Method::kBlinn);
  s.material.ambient = -1.0;
  EXPECT_THROW(render_flat(hm, 1.0, s), InputError);
  s = flat_settings(0, 8, Method::kBlinn);
  EXPECT_THROW(render_flat(hm, 1.0, s), InputError);
}

TEST(Render, NamesRoundTrip) {
  for (Method m : kMethods) EXPECT_EQ(parse_method(to_string(m)), m);
  for (LightVector lv : kTreatments) EXPECT_EQ(parse_light_vector(to_string(lv)), lv);
  EXPECT_FALSE(parse_method("phong").has_value());
}

}  // namespace
}  // namespace bm::golden
