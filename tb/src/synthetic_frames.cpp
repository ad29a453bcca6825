#include "bm/tb/synthetic_frames.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "bm/model/texel_filter.hpp"

namespace bm::tb {

namespace {

std::int64_t max_signed(int bits) { return (std::int64_t{1} << (bits - 1)) - 1; }
std::int64_t min_signed(int bits) { return -(std::int64_t{1} << (bits - 1)); }
// s2.(bits - 2): 1.0
std::int64_t one(int bits) { return std::int64_t{1} << (bits - 2); }

void finish_frame(SyntheticFrame& f, const model::Params& p, double shininess, int width,
                  int height) {
  f.host.width = width;
  f.host.height = height;
  f.host.texture = &f.texture;
  f.host.tables = model::make_tables(p, shininess);
  if (p.angular_unit.sampler != golden::SamplerMode::kNearest) f.host.mips = &f.mips;
}

bool filtering(const model::Params& p) {
  return p.angular_unit.sampler != golden::SamplerMode::kNearest;
}

// OpenGL's level sizes down to 1 x 1, each texel from `texel`.
template <class Texel>
model::VectorMipChain vector_chain(int width, int height, Texel texel) {
  model::VectorMipChain chain;
  for (int level = 0;; ++level) {
    model::VectorTexture t(width, height);
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i) t.at(i, j) = texel(level, i, j);
    }
    chain.levels.push_back(std::move(t));
    if (width == 1 && height == 1) break;
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
  }
  return chain;
}

}  // namespace

std::unique_ptr<SyntheticFrame> corner_frame(const model::Params& p, double shininess) {
  auto f = std::make_unique<SyntheticFrame>();
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  const int w = p.host.bary_frac_bits;
  const int tb = p.host.texel_theta_bits;
  const int pb = p.host.texel_phi_bits;
  const std::int64_t f1 = one(fb);
  const std::int64_t v1 = one(vb);
  using V = model::FxVec3;
  const model::FxFrame identity{V{f1, 0, 0}, V{0, f1, 0}, V{0, 0, f1}};
  const model::FxFrame rotated{V{0, f1, 0}, V{0, 0, -f1}, V{-f1, 0, 0}};
  const std::int64_t fmax = max_signed(fb);
  const std::int64_t fmin = min_signed(fb);
  const model::FxFrame saturating{V{fmax, fmax, fmax}, V{fmin, fmin, fmin}, V{fmax, fmin, fmax}};
  // Rows of 1/2: L1's dot product of the smallest vectors (one LSB) is a tie
  // at half an LSB, which the vertex rounding decides (convergent: 0, half
  // up or ties to odd: 1 LSB), and a zero l' or h' against a one-LSB one
  // reaches the output code (theta 0 against pi/2 or pi).
  const model::FxFrame halved{V{f1 / 2, 0, 0}, V{0, f1 / 2, 0}, V{0, 0, f1 / 2}};
  const std::vector<model::FxFrame> frames = {identity, rotated, saturating, halved};
  const std::int64_t vmax = max_signed(vb);
  const std::int64_t vmin = min_signed(vb);
  const std::vector<V> vectors = {
      V{0, 0, 0},                         // zero
      V{vmax, vmax, vmax},                // full scale
      V{vmin, vmin, vmin},                // most negative
      V{v1, 0, 0},                        // grazing (in the tangent plane)
      V{0, 0, -v1},                       // behind the surface
      V{0, 0, v1},                        // the pole theta = 0
      V{-v1, 1, 0},                       // across the phi wrap
      V{-v1, -1, 0},       V{-v1, 0, 0},  // phi = pi exactly
      V{1, 0, 0},                         // the smallest nonzero
      // Zero (x, y) with the smallest z either side: phi must be 0, and in
      // the angle domain it is interpolated with the other vertices' phi, so
      // a wrong phi here reaches the output code at interior fragments.
      V{0, 0, 1},          V{0, 0, -1},
      // Just below +pi, where phi's rounding must wrap to -pi, not saturate.
      V{-v1, 2, 0},
  };
  // A 4 x 3 texture of the extreme texels; the third row's normals lie near
  // the tangent plane at phi_n = +-pi/2, where cos(phi_n - phi) is steepest
  // for a light at phi = +-pi, so a one-LSB error of phi at the wrap moves
  // the output code.
  const std::int64_t theta_full = (std::int64_t{1} << tb) - 1;
  const std::int64_t phi_min = min_signed(pb);
  const std::int64_t phi_max = max_signed(pb);
  const std::int64_t phi_quarter = std::int64_t{1} << (pb - 2);
  f->texture = model::AngularTexture(4, 3, model::texel_word_format(p));
  const model::Texel texels[12] = {{0, 0},
                                   {theta_full, 0},
                                   {0, phi_min},
                                   {theta_full, phi_max},
                                   {theta_full, phi_min},
                                   {1, -1},
                                   {theta_full / 2, phi_max},
                                   {theta_full, 1},
                                   {theta_full, phi_quarter},
                                   {theta_full, -phi_quarter},
                                   {theta_full - theta_full / 8, phi_quarter},
                                   {theta_full - theta_full / 8, -phi_quarter}};
  for (int k = 0; k < 12; ++k) f->texture.set(k % 4, k / 4, texels[k]);
  const int vmax_texel = (1 << (p.host.texel_vector_bits - 1)) - 1;
  const int U = p.host.uv_frac_bits;
  const int L = p.host.lod_frac_bits;
  const std::int64_t uv_one = std::int64_t{1} << U;
  if (filtering(p)) {
    f->host.edge = golden::Edge::kClamp;
    const int m = vmax_texel;
    const model::VectorTexel vector_texels[8] = {{m, m, m}, {-m, -m, -m}, {0, 0, m}, {0, 0, -m},
                                                 {m, 0, 0}, {-m, 0, 0},   {0, 0, 0}, {1, -1, 1}};
    f->mips = vector_chain(
        4, 2, [&](int level, int i, int j) { return vector_texels[(i + 4 * j + 3 * level) % 8]; });
  }
  // u, v at 0, at a texel's centre and edge on level 0, just below and at 1
  // (clamped); lambda at 0, a tie between levels, the last level.
  const std::int64_t uvs[6] = {0, uv_one / 8, uv_one / 4, uv_one / 2, uv_one - 1, uv_one};
  const std::int64_t last_lod = std::int64_t{2} << L;
  const std::int64_t lods[5] = {0, L > 0 ? std::int64_t{1} << (L - 1) : 0,
                                (std::int64_t{1} << L) + (L > 0 ? std::int64_t{1} << (L - 1) : 0),
                                (std::int64_t{1} << L) + 1, last_lod};
  const std::int64_t w1 = std::int64_t{1} << w;
  const std::int64_t weights[6][2] = {{0, 0},   {w1, 0},          {0, w1},
                                      {w1, w1}, {w1 / 3, w1 / 3}, {w1 / 2, w1 / 2}};
  model::HostStream& h = f->host;
  int pixel = 0;
  for (const model::FxFrame& frame : frames) {
    for (std::size_t li = 0; li < vectors.size(); ++li) {
      for (std::size_t hi = 0; hi < vectors.size(); hi += 3) {
        // Vertex 0 has the corner vectors, the others a rotation of them.
        const int base = static_cast<int>(h.vertices.size());
        for (int k = 0; k < 3; ++k) {
          model::VertexWord v;
          v.frame = frame;
          v.l = vectors[(li + static_cast<std::size_t>(k)) % vectors.size()];
          v.h = vectors[(hi + static_cast<std::size_t>(2 * k)) % vectors.size()];
          h.vertices.push_back(v);
        }
        const int t = static_cast<int>(h.triangles.size());
        h.triangles.push_back({{base, base + 1, base + 2}});
        for (int c = 0; c < 6; ++c) {
          model::HostFragment frag;
          frag.triangle = t;
          frag.word.w1 = weights[c][0];
          frag.word.w2 = weights[c][1];
          frag.word.texel_i = (pixel + c) % 4;
          frag.word.texel_j = ((pixel + c) / 4) % 3;
          if (filtering(p)) {
            frag.word.filter.u = uvs[(pixel + c) % 6];
            frag.word.filter.v = uvs[(pixel / 6 + 2 * c) % 6];
            frag.word.filter.lod = lods[(pixel + 3 * c) % 5];
          }
          frag.x = pixel % 256;
          frag.y = pixel / 256;
          ++pixel;
          h.fragments.push_back(frag);
        }
      }
    }
  }
  // Full ambient and specular: the sum clips at full scale.
  h.coefficients = {std::int64_t{1} << p.host.coef_frac_bits,
                    std::int64_t{1} << p.host.coef_frac_bits};
  finish_frame(*f, p, shininess, 256, pixel / 256 + 1);
  return f;
}

std::unique_ptr<SyntheticFrame> random_frame(const model::Params& p, double shininess,
                                             std::uint64_t seed, int triangles) {
  auto f = std::make_unique<SyntheticFrame>();
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  };
  const int fb = p.host.frame_bits;
  const int vb = p.host.vector_bits;
  auto frame_value = [&] { return uniform(min_signed(fb), max_signed(fb)); };
  auto vector_value = [&] { return uniform(min_signed(vb), max_signed(vb)); };
  constexpr int kTexWidth = 61;
  constexpr int kTexHeight = 47;
  f->texture = model::AngularTexture(kTexWidth, kTexHeight, model::texel_word_format(p));
  for (int j = 0; j < kTexHeight; ++j) {
    for (int i = 0; i < kTexWidth; ++i) {
      model::Texel t;
      t.theta = uniform(0, (std::int64_t{1} << p.host.texel_theta_bits) - 1);
      t.phi = uniform(min_signed(p.host.texel_phi_bits), max_signed(p.host.texel_phi_bits));
      f->texture.set(i, j, t);
    }
  }
  const std::int64_t vmax_texel = max_signed(p.host.texel_vector_bits);
  const std::int64_t uv_one = std::int64_t{1} << p.host.uv_frac_bits;
  std::int64_t last_lod = 0;
  if (filtering(p)) {
    f->host.edge = golden::Edge::kWrap;
    f->mips = vector_chain(kTexWidth, kTexHeight, [&](int, int, int) {
      const auto c = [&] { return static_cast<std::int32_t>(uniform(-vmax_texel, vmax_texel)); };
      return model::VectorTexel{c(), c(), c()};
    });
    last_lod = static_cast<std::int64_t>(f->mips.levels.size() - 1) << p.host.lod_frac_bits;
  }
  model::HostStream& h = f->host;
  const std::int64_t w1 = std::int64_t{1} << p.host.bary_frac_bits;
  int pixel = 0;
  for (int t = 0; t < triangles; ++t) {
    const int base = static_cast<int>(h.vertices.size());
    for (int k = 0; k < 3; ++k) {
      model::VertexWord v;
      v.frame = {{frame_value(), frame_value(), frame_value()},
                 {frame_value(), frame_value(), frame_value()},
                 {frame_value(), frame_value(), frame_value()}};
      v.l = {vector_value(), vector_value(), vector_value()};
      v.h = {vector_value(), vector_value(), vector_value()};
      h.vertices.push_back(v);
    }
    h.triangles.push_back({{base, base + 1, base + 2}});
    const int n = static_cast<int>(uniform(1, 16));
    for (int k = 0; k < n; ++k) {
      model::HostFragment frag;
      frag.triangle = t;
      frag.word.w1 = uniform(0, w1);
      frag.word.w2 = uniform(0, w1);
      frag.word.texel_i = static_cast<int>(uniform(0, kTexWidth - 1));
      frag.word.texel_j = static_cast<int>(uniform(0, kTexHeight - 1));
      if (filtering(p)) {
        frag.word.filter = {uniform(0, uv_one - 1), uniform(0, uv_one - 1), uniform(0, last_lod)};
      }
      frag.x = pixel % 1024;
      frag.y = pixel / 1024;
      ++pixel;
      h.fragments.push_back(frag);
    }
  }
  const std::int64_t q = std::int64_t{1} << p.host.coef_frac_bits;
  h.coefficients = {uniform(0, q), uniform(0, q)};
  finish_frame(*f, p, shininess, 1024, pixel / 1024 + 1);
  // State changes at random triangle boundaries (about one in 40), each a
  // random material and a power table for a shininess log-uniform in
  // [1, 1024]; now and then two in a row (an empty draw).
  std::uniform_real_distribution<double> log_shininess(0.0, std::log(1024.0));
  for (std::size_t k = 1; k < h.fragments.size(); ++k) {
    if (h.fragments[k].triangle == h.fragments[k - 1].triangle || uniform(0, 39) != 0) continue;
    const int count = uniform(0, 7) == 0 ? 2 : 1;
    for (int i = 0; i < count; ++i) {
      const double s = std::min(1024.0, std::exp(log_shininess(rng)));
      model::add_state_change(h, k, {{uniform(0, q), uniform(0, q)}, model::make_tables(p, s).spec},
                              p);
    }
  }
  return f;
}

}  // namespace bm::tb
