#include "bm/model/fixed_render.hpp"

#include <cmath>
#include <vector>

#include "bm/golden/fragment_stream.hpp"

namespace bm::model {

FixedRenderResult render_fixed(const golden::Scene& scene, const golden::BumpTexture& bump,
                               const golden::RenderSettings& s, const Params& p) {
  validate(p);
  return render_fixed(scene, quantize_texture(bump.normals, p), bump.edge, s, p);
}

FixedRenderResult render_fixed(const golden::Scene& scene, const AngularTexture& texture,
                               golden::Edge edge, const golden::RenderSettings& s,
                               const Params& p) {
  validate(p);
  golden::validate(s.material);
  const Tables tables = make_tables(p, s.material.shininess);
  const std::vector<golden::VertexInput> inputs =
      golden::vertex_inputs(scene, s.light, s.width, s.height);
  std::vector<VertexWord> words(inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) words[k] = quantize_vertex(inputs[k], p);
  const ShadeCoefficients coefficients = quantize_material(s.material, p);

  FixedRenderResult r;
  r.codes = golden::Grid<std::uint16_t>(s.width, s.height, 0);
  r.covered = golden::Grid<std::uint8_t>(s.width, s.height, 0);
  const double length_scale = std::ldexp(1.0, -(p.light_unit.interp_bits - 2));
  const auto& mesh = scene.mesh;
  int current = -1;
  TriangleState tri;
  golden::for_each_visible_fragment(
      scene, inputs, s.width, s.height, r.raster, [&](int t, const golden::Fragment& f) {
        if (t != current) {
          const auto& idx = mesh.triangles[static_cast<std::size_t>(t)];
          tri =
              setup_triangle({words[idx[0]], words[idx[1]], words[idx[2]]}, p, tables, r.counters);
          current = t;
        }
        const auto& idx = mesh.triangles[static_cast<std::size_t>(t)];
        const golden::Vec2 uv = f.weights[0] * mesh.vertices[idx[0]].uv +
                                f.weights[1] * mesh.vertices[idx[1]].uv +
                                f.weights[2] * mesh.vertices[idx[2]].uv;
        int i = 0, j = 0;
        golden::texel_of(uv, texture.width, texture.height, edge, i, j);
        const FragmentWord word = quantize_fragment(f.weights, i, j, p);
        const LightAngles light = light_fragment(tri, word, p, tables, r.counters);
        r.codes.at(f.x, f.y) = static_cast<std::uint16_t>(
            shade_fragment(light, texture.at(i, j), coefficients, p, tables, r.counters));
        r.covered.at(f.x, f.y) = 1;
        if (p.light_unit.domain == Domain::kVector) {
          const FxVec3 l = light.l_vector;
          const double len = length_scale * std::sqrt(static_cast<double>(l.x) * l.x +
                                                      static_cast<double>(l.y) * l.y +
                                                      static_cast<double>(l.z) * l.z);
          r.min_light_length = std::fmin(r.min_light_length, len);
        }
      });
  return r;
}

}  // namespace bm::model
