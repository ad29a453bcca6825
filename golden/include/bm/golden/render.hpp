#pragma once
// The golden renderer: rasterize a scene and shade every visible fragment with
// one of the three methods.
//
// - blinn: the reference. At each fragment the surface is evaluated exactly at
//   the interpolated (u, v); n' from Blinn's eq. 1 with the displacement
//   s * h * l_texel (l_texel the nominal texel size, sqrt(area / (UV area *
//   texels)): the surface one copy of the texture covers, per texel), the
//   light and eye vectors exact at the surface point, all in world space.
// - peercy: per vertex, l and h rotated into the vertex's tangent frame (rows
//   of M); across the triangle, perspective-correct interpolation; per pixel,
//   n' = normalize(-F_u, -F_v, 1) dotted with l' and h'. The light-vector
//   treatment picks the exact per-pixel frame, the interpolated vectors, or
//   the interpolated vectors renormalized.
// - angular: as peercy, but n', l' and h' are held as angles and the cosines
//   come from the angular formula; no vector is normalized.
//
// Texture filtering (sampler.hpp): with a sampler other than nearest, peercy
// and angular read n' from the normal map's mip chain (mip.hpp) at the level
// of detail of the fragment's 2x2 quad, blended in the vector or the angle
// domain (peercy takes the blend as a vector, angular as angles). blinn is
// the reference: with a sampler other than nearest its gradients are
// interpolated bilinearly in the full-size map (the bump surface made
// continuous, without mip levels), and its filter for minification is
// supersampling, each pixel the mean of k x k samples (the image rendered k
// times larger in each direction), which is what a filtered texture
// approximates.
#include <cstdint>
#include <optional>
#include <string>

#include "bm/golden/angular.hpp"
#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/gradient.hpp"
#include "bm/golden/light.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/golden/raster.hpp"
#include "bm/golden/sampler.hpp"
#include "bm/golden/scene.hpp"

namespace bm::golden {

enum class Method { kBlinn, kPeercy, kAngular };
enum class LightVector { kExact, kInterpolated, kRenormalized };

// A bump map in every form the methods consume, derived once.
// Only the gradients are stored: the normal of eq. 2 is a square root and a
// division away, taken per fragment (and per texel by the datapath's
// quantization), because a texture may be far larger than the frame: a
// 4096x4096 map's normals would be 400 MB of doubles.
struct BumpTexture {
  GradientMap gradients;    // per texel, as in gradient.hpp
  Edge edge = Edge::kWrap;  // texture addressing outside [0, 1)

  // Eq. 2 of texel (i, j): tangent_space_normal of its gradient.
  Vec3 normal(int i, int j) const;
};
BumpTexture make_bump_texture(GradientMap gradients, Edge edge);

struct RenderSettings {
  Method method = Method::kBlinn;
  LightVector light_vector = LightVector::kRenormalized;
  Light light;
  Material material;
  DepthTest depth = DepthTest::kEarly;
  SamplerMode sampler = SamplerMode::kNearest;  // peercy and angular
  BlendDomain blend = BlendDomain::kVector;     // of a filtered sample
  // k: each pixel the mean of the k x k samples covering it (1: one sample
  // at the centre). The coverage is any sample covered; the mean is over the
  // covered samples. RenderResult's counts are samples.
  int supersample = 1;
  int width = 512;
  int height = 512;
};

// The largest supersampling factor, per direction.
constexpr int kMaxSupersample = 16;

struct RenderResult {
  Image image;                 // intensities, unclamped; 0 where nothing is drawn
  Grid<std::uint8_t> covered;  // 1 where a fragment was drawn
  RasterStats raster;          // with the depth test's counts and overdraw
  long long shaded = 0;        // fragments shaded (raster.shaded)
  // Smallest |l'| after interpolation and before any renormalization, over
  // the shaded fragments (Kilgard's shortening); 1 for the exact treatment.
  double min_light_length = 1.0;
};

RenderResult render(const Scene& scene, const BumpTexture& bump, const RenderSettings& settings);

// The texel a texture coordinate falls in: i = floor(u W), j = floor((1 - v) H),
// resolved by the edge mode.
void texel_of(Vec2 uv, int width, int height, Edge edge, int& i, int& j);
// A texel index k (an integer, possibly outside [0, n)) resolved by the edge
// mode: wrapped modulo n, or clamped to [0, n - 1]; what texel_of and every
// filter tap use.
int resolve_texel_index(double k, int n, Edge edge);

std::string to_string(Method m);
std::string to_string(LightVector lv);
std::optional<Method> parse_method(const std::string& name);
std::optional<LightVector> parse_light_vector(const std::string& name);

}  // namespace bm::golden
