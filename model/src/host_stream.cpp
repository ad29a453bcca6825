#include "bm/model/host_stream.hpp"

#include <algorithm>

#include "bm/golden/fragment_stream.hpp"

namespace bm::model {

std::array<VertexWord, 3> triangle_words(const HostStream& h, int triangle) {
  const auto& v = h.triangles[static_cast<std::size_t>(triangle)].vertices;
  return {h.vertices[static_cast<std::size_t>(v[0])], h.vertices[static_cast<std::size_t>(v[1])],
          h.vertices[static_cast<std::size_t>(v[2])]};
}

PipeState initial_state(const HostStream& h) { return {h.coefficients, h.tables.spec}; }

void add_state_change(HostStream& h, std::size_t first_fragment, const PipeState& state,
                      const Params& p) {
  if (!h.changes.empty() && first_fragment < h.changes.back().first_fragment) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": before the previous change, at fragment " +
                     std::to_string(h.changes.back().first_fragment));
  }
  if (first_fragment > h.fragments.size()) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": the stream has " + std::to_string(h.fragments.size()) + " fragments");
  }
  if (first_fragment > 0 && first_fragment < h.fragments.size() &&
      h.fragments[first_fragment].triangle == h.fragments[first_fragment - 1].triangle) {
    throw ParamError("state change at fragment " + std::to_string(first_fragment) +
                     ": in the middle of triangle " +
                     std::to_string(h.fragments[first_fragment].triangle));
  }
  HostStateChange c;
  c.first_fragment = first_fragment;
  c.writes = state_writes(state, p);
  const PipeState after = applied(initial_state(h), c.writes, p);
  c.coefficients = after.coefficients;
  c.tables = h.tables;
  c.tables.spec = after.spec;
  h.changes.push_back(std::move(c));
}

HostStream build_host_stream(const golden::Scene& scene, const AngularTexture& texture,
                             golden::Edge edge, const golden::RenderSettings& s, const Params& p,
                             const VectorMipChain* mips) {
  validate(p);
  golden::validate(s.material);
  const bool filtered = p.angular_unit.sampler != golden::SamplerMode::kNearest;
  if (filtered && (mips == nullptr || mips->levels.empty())) {
    throw ParamError("angular_unit.sampler: " + golden::to_string(p.angular_unit.sampler) +
                     " needs the texture's mip chain");
  }
  const FilterFormat format = filter_format(p);
  HostStream h;
  h.width = s.width;
  h.height = s.height;
  h.edge = edge;
  h.texture = &texture;
  h.mips = filtered ? mips : nullptr;
  const golden::Material& first = golden::material_of(scene, 0, s.material);
  h.coefficients = quantize_material(first, p);
  h.tables = make_tables(p, first.shininess);
  const std::vector<golden::VertexInput> inputs =
      golden::vertex_inputs(scene, s.light, s.width, s.height);
  const auto& mesh = scene.mesh;
  h.vertices.resize(inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) h.vertices[k] = quantize_vertex(inputs[k], p);
  h.triangles.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    h.triangles[t].vertices = mesh.triangles[t];
  }
  // At most about one visible fragment per pixel for closed meshes.
  h.fragments.reserve(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height));
  std::vector<int> back(inputs.size(), -1);  // a vertex's other-side copy
  int remapped = -1;                         // the last triangle given them
  golden::for_each_shaded_fragment(
      scene, inputs, s.width, s.height, s.depth, h.raster,
      [&](int t, const golden::Fragment& f, bool writes) {
        const auto& idx = mesh.triangles[static_cast<std::size_t>(t)];
        if (!f.front && remapped != t) {
          for (int k = 0; k < 3; ++k) {
            const std::size_t v = static_cast<std::size_t>(idx[static_cast<std::size_t>(k)]);
            if (back[v] < 0) {
              golden::VertexInput other = inputs[v];
              other.frame = golden::back_side(other.frame);
              back[v] = static_cast<int>(h.vertices.size());
              h.vertices.push_back(quantize_vertex(other, p));
            }
            h.triangles[static_cast<std::size_t>(t)].vertices[static_cast<std::size_t>(k)] =
                back[v];
          }
          remapped = t;
        }
        const golden::Vec2 uv = f.weights[0] * mesh.vertices[idx[0]].uv +
                                f.weights[1] * mesh.vertices[idx[1]].uv +
                                f.weights[2] * mesh.vertices[idx[2]].uv;
        int i = 0, j = 0;
        golden::texel_of(uv, texture.width, texture.height, edge, i, j);
        FragmentWord word = quantize_fragment(f.weights, i, j, p);
        if (filtered) {
          const VectorTexture& base = mips->levels.front();
          const double lambda = golden::level_of_detail(
              golden::uv_derivatives(f, {mesh.vertices[idx[0]].uv, mesh.vertices[idx[1]].uv,
                                         mesh.vertices[idx[2]].uv}),
              base.width, base.height);
          word.filter = quantize_filter_coords(uv, lambda, edge,
                                               static_cast<int>(mips->levels.size()), format);
        }
        h.fragments.push_back({t, word, f.x, f.y, writes});
      },
      filtered);
  // Each later part's state ahead of its first visible fragment (fragments
  // come in triangle order).
  for (std::size_t i = 1; i < scene.parts.size(); ++i) {
    const golden::ScenePart& part = scene.parts[i];
    golden::validate(part.material);
    const auto at =
        std::lower_bound(h.fragments.begin(), h.fragments.end(), part.first_triangle,
                         [](const HostFragment& f, int triangle) { return f.triangle < triangle; });
    const PipeState state{quantize_material(part.material, p),
                          make_tables(p, part.material.shininess).spec};
    add_state_change(h, static_cast<std::size_t>(at - h.fragments.begin()), state, p);
  }
  return h;
}

}  // namespace bm::model
