#include "bm/model/host_stream.hpp"

#include "bm/golden/fragment_stream.hpp"

namespace bm::model {

std::array<VertexWord, 3> triangle_words(const HostStream& h, int triangle) {
  const auto& v = h.triangles[static_cast<std::size_t>(triangle)].vertices;
  return {h.vertices[static_cast<std::size_t>(v[0])], h.vertices[static_cast<std::size_t>(v[1])],
          h.vertices[static_cast<std::size_t>(v[2])]};
}

HostStream build_host_stream(const golden::Scene& scene, const AngularTexture& texture,
                             golden::Edge edge, const golden::RenderSettings& s, const Params& p) {
  validate(p);
  golden::validate(s.material);
  HostStream h;
  h.width = s.width;
  h.height = s.height;
  h.edge = edge;
  h.texture = &texture;
  h.coefficients = quantize_material(s.material, p);
  h.tables = make_tables(p, s.material.shininess);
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
  golden::for_each_visible_fragment(
      scene, inputs, s.width, s.height, h.raster, [&](int t, const golden::Fragment& f) {
        const auto& idx = mesh.triangles[static_cast<std::size_t>(t)];
        const golden::Vec2 uv = f.weights[0] * mesh.vertices[idx[0]].uv +
                                f.weights[1] * mesh.vertices[idx[1]].uv +
                                f.weights[2] * mesh.vertices[idx[2]].uv;
        int i = 0, j = 0;
        golden::texel_of(uv, texture.width, texture.height, edge, i, j);
        h.fragments.push_back({t, quantize_fragment(f.weights, i, j, p), f.x, f.y});
      });
  return h;
}

}  // namespace bm::model
