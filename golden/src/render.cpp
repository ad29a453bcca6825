#include "bm/golden/render.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/fragment_stream.hpp"
#include "bm/golden/frame.hpp"
#include "bm/golden/mip.hpp"
#include "bm/golden/perturb.hpp"
#include "bm/golden/surface.hpp"
#include "bm/golden/tolerance.hpp"

namespace bm::golden {

namespace {

// The light unit's per-vertex result: l and h rotated into the vertex's
// frame (rows of M).
struct VertexSetup {
  Vec3 l_tangent;
  Vec3 h_tangent;
};

// A triangle of a mesh without a surface, as the piecewise-linear surface it
// is: P_u and P_v are the UV gradient of its positions. mirrored when
// P_u x P_v points to its back (the mapping is mirrored there); valid unless
// it has zero area in positions or texture coordinates.
struct TrianglePatch {
  Vec3 pu;
  Vec3 pv;
  bool mirrored = false;
  bool valid = false;
};

std::vector<TrianglePatch> triangle_patches(const Mesh& mesh) {
  std::vector<TrianglePatch> out(mesh.triangles.size());
  for (std::size_t t = 0; t < out.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::array<Vec3, 3> p{mesh.vertices[tri[0]].p, mesh.vertices[tri[1]].p,
                                mesh.vertices[tri[2]].p};
    const std::array<Vec2, 3> uv{mesh.vertices[tri[0]].uv, mesh.vertices[tri[1]].uv,
                                 mesh.vertices[tri[2]].uv};
    try {
      const TriangleTangents tt = triangle_tangents(p, uv);
      const Vec3 front = cross(p[1] - p[0], p[2] - p[0]);
      out[t] = {tt.tangent, tt.bitangent, dot(cross(tt.tangent, tt.bitangent), front) < 0.0, true};
    } catch (const InputError&) {
      out[t].valid = false;  // shaded with its interpolated normal, unperturbed
    }
  }
  return out;
}

class FragmentShader {
 public:
  FragmentShader(const Scene& scene, const BumpTexture& bump, const RenderSettings& s)
      : scene_(scene), bump_(bump), s_(s) {
    // The nominal texel size: the surface area one copy of the texture
    // covers, per texel. A parametric surface's UVs cover the unit square
    // once; a mesh's may repeat the texture (or cover part of it).
    const double texels = static_cast<double>(bump.gradients.width) * bump.gradients.height;
    const double area =
        scene.mesh.surface ? surface_area(*scene.mesh.surface) : mesh_area(scene.mesh);
    const double uv_area = scene.mesh.surface ? 1.0 : mesh_uv_area(scene.mesh);
    texel_size_ = std::sqrt(area / ((uv_area > 0.0 ? uv_area : 1.0) * texels));
    if (!scene.mesh.surface) patches_ = triangle_patches(scene.mesh);
    if (s.sampler != SamplerMode::kNearest && s.method != Method::kBlinn) {
      mips_ = build_mip_chain(normal_map_from_gradients(bump.gradients));
    }
  }

  // Returns the intensity and the length of the interpolated light vector.
  double shade_fragment(int triangle, const std::array<const MeshVertex*, 3>& v,
                        const std::array<const VertexSetup*, 3>& setup, const Fragment& f,
                        const Material& material, double& light_length) const {
    const auto& w = f.weights;
    const Vec2 uv = w[0] * v[0]->uv + w[1] * v[1]->uv + w[2] * v[2]->uv;
    int i = 0, j = 0;
    texel_of(uv, bump_.gradients.width, bump_.gradients.height, bump_.edge, i, j);
    light_length = 1.0;
    if (s_.method == Method::kBlinn) {
      Gradient g = bump_.gradients.at(i, j);
      if (s_.sampler != SamplerMode::kNearest) {
        const TexelFootprint taps =
            bilinear_footprint(bump_.gradients.width, bump_.gradients.height, uv, bump_.edge);
        g = {0.0, 0.0};
        for (int k = 0; k < taps.count; ++k) {
          const TexelTap& tap = taps.taps[static_cast<std::size_t>(k)];
          const Gradient& t = bump_.gradients.at(tap.i, tap.j);
          g = {g.fu + tap.weight * t.fu, g.fv + tap.weight * t.fv};
        }
      }
      return shade_blinn(triangle, v, w, uv, g, material, f.front);
    }

    Vec3 l, h;
    tangent_light(triangle, v, setup, w, uv, l, h, light_length);
    if (!f.front) {  // the other side: back_side's frame
      l = -l;
      h = -h;
    }
    if (s_.sampler != SamplerMode::kNearest) {
      const double lambda = level_of_detail(uv_derivatives(f, {v[0]->uv, v[1]->uv, v[2]->uv}),
                                            bump_.gradients.width, bump_.gradients.height);
      const bool vectors = s_.blend == BlendDomain::kVector;
      if (s_.method == Method::kPeercy) {
        const Vec3 n =
            vectors ? sample_vector_domain(mips_, uv, lambda, bump_.edge, s_.sampler)
                    : from_angles(sample_angle_domain(mips_, uv, lambda, bump_.edge, s_.sampler));
        return shade(dot(n, l), dot(n, h), material);
      }
      const Angles n =
          vectors ? to_angles(sample_vector_domain(mips_, uv, lambda, bump_.edge, s_.sampler))
                  : sample_angle_domain(mips_, uv, lambda, bump_.edge, s_.sampler);
      return shade(angular_cosine(n, to_angles(l)), angular_cosine(n, to_angles(h)), material);
    }
    if (s_.method == Method::kPeercy) {
      const Vec3 n = bump_.normal(i, j);
      return shade(dot(n, l), dot(n, h), material);
    }
    const Angles n = to_angles(bump_.normal(i, j));
    return shade(angular_cosine(n, to_angles(l)), angular_cosine(n, to_angles(h)), material);
  }

 private:
  Vec3 interpolated_normal(const std::array<const MeshVertex*, 3>& v,
                           const std::array<double, 3>& w) const {
    return normalize(w[0] * v[0]->n + w[1] * v[1]->n + w[2] * v[2]->n);
  }

  // The surface point at a fragment: the parametric surface evaluated at the
  // interpolated (u, v), or the triangle's own patch at the interpolated
  // position. For a mirrored patch n = P_v x P_u, the front, so that eq. 1
  // is taken with u and v exchanged (blinn_normal(P_v, P_u, F_v, F_u)).
  // n is zero where the surface point has no frame (a pole, a triangle with
  // no UV area).
  SurfacePoint surface_point(int triangle, const std::array<const MeshVertex*, 3>& v,
                             const std::array<double, 3>& w, Vec2 uv, bool& mirrored) const {
    mirrored = false;
    if (scene_.mesh.surface) return evaluate(*scene_.mesh.surface, uv.x, uv.y);
    const TrianglePatch& patch = patches_[static_cast<std::size_t>(triangle)];
    SurfacePoint sp;
    sp.p = w[0] * v[0]->p + w[1] * v[1]->p + w[2] * v[2]->p;
    if (!patch.valid) return sp;
    sp.pu = patch.pu;
    sp.pv = patch.pv;
    mirrored = patch.mirrored;
    sp.n = mirrored ? cross(sp.pv, sp.pu) : cross(sp.pu, sp.pv);
    return sp;
  }

  double shade_blinn(int triangle, const std::array<const MeshVertex*, 3>& v,
                     const std::array<double, 3>& w, Vec2 uv, Gradient per_texel,
                     const Material& material, bool front) const {
    bool mirrored = false;
    const SurfacePoint sp = surface_point(triangle, v, w, uv, mirrored);
    const Gradient g =
        parameter_gradient(per_texel, bump_.gradients.width, bump_.gradients.height, texel_size_);
    Vec3 n;
    // At a sphere pole P_u vanishes and eq. 1 is undefined; the pole is a
    // single point, where the geometric normal stands in.
    if (length(sp.n) < tol::kZeroLength) {
      n = interpolated_normal(v, w);
    } else if (mirrored) {
      n = normalize(blinn_normal(sp.pv, sp.pu, g.fv, g.fu));
    } else {
      n = normalize(blinn_normal(sp.pu, sp.pv, g.fu, g.fv));
    }
    if (!front) n = -n;  // a back face shows the surface's other side
    const Vec3 l = light_direction(s_.light, sp.p);
    const Vec3 h = half_vector(l, direction_to_eye(scene_.camera, sp.p));
    return shade(dot(n, l), dot(n, h), material);
  }

  void tangent_light(int triangle, const std::array<const MeshVertex*, 3>& v,
                     const std::array<const VertexSetup*, 3>& setup, const std::array<double, 3>& w,
                     Vec2 uv, Vec3& l, Vec3& h, double& light_length) const {
    if (s_.light_vector == LightVector::kExact) {
      bool mirrored = false;
      const SurfacePoint sp = surface_point(triangle, v, w, uv, mirrored);
      if (length(sp.n) >= tol::kZeroLength && length(sp.pu) >= tol::kZeroLength) {
        // t along P_u, b along P_v, n the front.
        Frame frame = surface_frame(sp.pu, sp.pv);
        if (mirrored) frame.n = -frame.n;
        const Vec3 lw = light_direction(s_.light, sp.p);
        l = to_frame(frame, lw);
        h = to_frame(frame, half_vector(lw, direction_to_eye(scene_.camera, sp.p)));
        return;
      }
      // At a pole the exact frame is undefined: fall through to the
      // renormalized interpolation, the nearest well-defined treatment.
    }
    l = w[0] * setup[0]->l_tangent + w[1] * setup[1]->l_tangent + w[2] * setup[2]->l_tangent;
    h = w[0] * setup[0]->h_tangent + w[1] * setup[1]->h_tangent + w[2] * setup[2]->h_tangent;
    light_length = length(l);
    if (s_.light_vector != LightVector::kInterpolated) {
      if (light_length > tol::kZeroLength) l = l / light_length;
      const double hl = length(h);
      if (hl > tol::kZeroLength) h = h / hl;
    }
  }

  const Scene& scene_;
  const BumpTexture& bump_;
  const RenderSettings& s_;
  double texel_size_ = 1.0;
  std::vector<TrianglePatch> patches_;  // meshes without a surface
  MipChain mips_;                       // filtered peercy and angular only
};

std::vector<VertexSetup> rotate_into_frames(const std::vector<VertexInput>& in) {
  std::vector<VertexSetup> out(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    out[k] = {to_frame(in[k].frame, in[k].l), to_frame(in[k].frame, in[k].h)};
  }
  return out;
}

}  // namespace

BumpTexture make_bump_texture(GradientMap gradients, Edge edge) {
  if (gradients.empty()) throw InputError("bump map is empty");
  BumpTexture t;
  t.gradients = std::move(gradients);
  t.edge = edge;
  return t;
}

Vec3 BumpTexture::normal(int i, int j) const { return tangent_space_normal(gradients.at(i, j)); }

int resolve_texel_index(double k, int n, Edge edge) {
  if (edge == Edge::kWrap) {
    const double m = std::fmod(k, static_cast<double>(n));
    return static_cast<int>(m < 0 ? m + n : m);
  }
  return static_cast<int>(k < 0 ? 0 : (k >= n ? n - 1 : k));
}

void texel_of(Vec2 uv, int width, int height, Edge edge, int& i, int& j) {
  i = resolve_texel_index(std::floor(uv.x * width), width, edge);
  j = resolve_texel_index(std::floor((1.0 - uv.y) * height), height, edge);
}

namespace {

// Each pixel the mean of the covered samples of its k x k block.
RenderResult downsample(RenderResult big, int k, int width, int height) {
  RenderResult r;
  r.image = Image(width, height, 0.0);
  r.covered = Grid<std::uint8_t>(width, height, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      int n = 0;
      for (int sy = 0; sy < k; ++sy) {
        for (int sx = 0; sx < k; ++sx) {
          if (!big.covered.at(x * k + sx, y * k + sy)) continue;
          sum += big.image.at(x * k + sx, y * k + sy);
          ++n;
        }
      }
      if (n > 0) {
        r.image.at(x, y) = sum / n;
        r.covered.at(x, y) = 1;
      }
    }
  }
  r.raster = big.raster;
  r.shaded = big.shaded;
  r.min_light_length = big.min_light_length;
  return r;
}

}  // namespace

RenderResult render(const Scene& scene, const BumpTexture& bump, const RenderSettings& s) {
  if (s.width < 1 || s.height < 1) throw InputError("image size must be at least 1x1");
  if (s.supersample < 1 || s.supersample > kMaxSupersample) {
    throw InputError("supersampling must be 1 to " + std::to_string(kMaxSupersample) + ", got " +
                     std::to_string(s.supersample));
  }
  if (s.supersample > 1) {
    RenderSettings big = s;
    big.supersample = 1;
    big.width = s.width * s.supersample;
    big.height = s.height * s.supersample;
    return downsample(render(scene, bump, big), s.supersample, s.width, s.height);
  }
  validate(s.material);
  for (const ScenePart& part : scene.parts) validate(part.material);
  const std::vector<VertexInput> inputs = vertex_inputs(scene, s.light, s.width, s.height);
  const std::vector<VertexSetup> setup = rotate_into_frames(inputs);
  const FragmentShader shader(scene, bump, s);

  RenderResult r;
  r.image = Image(s.width, s.height, 0.0);
  r.covered = Grid<std::uint8_t>(s.width, s.height, 0);
  const auto& triangles = scene.mesh.triangles;
  for_each_shaded_fragment(
      scene, inputs, s.width, s.height, s.depth, r.raster,
      [&](int t, const Fragment& f, bool writes) {
        const auto& tri = triangles[static_cast<std::size_t>(t)];
        const std::array<const MeshVertex*, 3> v{&scene.mesh.vertices[tri[0]],
                                                 &scene.mesh.vertices[tri[1]],
                                                 &scene.mesh.vertices[tri[2]]};
        const std::array<const VertexSetup*, 3> vs{&setup[tri[0]], &setup[tri[1]], &setup[tri[2]]};
        double light_length = 1.0;
        const double intensity =
            shader.shade_fragment(t, v, vs, f, material_of(scene, t, s.material), light_length);
        if (writes) {
          r.image.at(f.x, f.y) = intensity;
          r.covered.at(f.x, f.y) = 1;
        }
        r.min_light_length = std::fmin(r.min_light_length, light_length);
        ++r.shaded;
      },
      s.sampler != SamplerMode::kNearest && s.method != Method::kBlinn);
  return r;
}

namespace {
constexpr NameTable<Method, 3> kMethodNames{
    {{Method::kBlinn, "blinn"}, {Method::kPeercy, "peercy"}, {Method::kAngular, "angular"}}};
constexpr NameTable<LightVector, 3> kLightVectorNames{
    {{LightVector::kExact, "exact"},
     {LightVector::kInterpolated, "interpolated"},
     {LightVector::kRenormalized, "renormalized"}}};
}  // namespace

std::string to_string(Method m) { return name_of(kMethodNames, m); }
std::string to_string(LightVector lv) { return name_of(kLightVectorNames, lv); }
std::optional<Method> parse_method(const std::string& name) { return value_of(kMethodNames, name); }
std::optional<LightVector> parse_light_vector(const std::string& name) {
  return value_of(kLightVectorNames, name);
}

}  // namespace bm::golden
