#include "bm/model/host_stream_builder.hpp"

namespace bm::model {

HostStateChange state_change(const HostStream& header, std::size_t first_fragment,
                             const PipeState& state, const Params& p) {
  HostStateChange c;
  c.first_fragment = first_fragment;
  c.writes = state_writes(state, p);
  const PipeState after = applied(initial_state(header), c.writes, p);
  c.coefficients = after.coefficients;
  c.tables = header.tables;
  c.tables.spec = after.spec;
  return c;
}

HostStreamBuilder::HostStreamBuilder(const golden::Scene& scene, const AngularTexture& texture,
                                     golden::Edge edge, const golden::RenderSettings& s,
                                     const Params& p, const VectorMipChain* mips)
    : scene_(scene), settings_(s), params_(p) {
  validate(p);
  golden::validate(s.material);
  const bool filtered = p.angular_unit.sampler != golden::SamplerMode::kNearest;
  if (filtered && (mips == nullptr || mips->levels.empty())) {
    throw ParamError("angular_unit.sampler: " + golden::to_string(p.angular_unit.sampler) +
                     " needs the texture's mip chain");
  }
  HostStream& h = header_;
  h.width = s.width;
  h.height = s.height;
  h.edge = edge;
  h.texture = &texture;
  h.mips = filtered ? mips : nullptr;
  const golden::Material& first = golden::material_of(scene, 0, s.material);
  h.coefficients = quantize_material(first, p);
  h.tables = make_tables(p, first.shininess);
  inputs_ = golden::vertex_inputs(scene, s.light, s.width, s.height);
  h.vertices.resize(inputs_.size());
  for (std::size_t k = 0; k < inputs_.size(); ++k) h.vertices[k] = quantize_vertex(inputs_[k], p);
  h.triangles.resize(scene.mesh.triangles.size());
  for (std::size_t t = 0; t < scene.mesh.triangles.size(); ++t) {
    h.triangles[t].vertices = scene.mesh.triangles[t];
  }
  for (std::size_t i = 1; i < scene.parts.size(); ++i) {
    const golden::ScenePart& part = scene.parts[i];
    golden::validate(part.material);
    part_states_.push_back(
        {quantize_material(part.material, p), make_tables(p, part.material.shininess).spec});
  }
}

void HostStreamBuilder::run(HostStreamOutput& out) const {
  const HostStream& h = header_;
  const Params& p = params_;
  const auto& mesh = scene_.mesh;
  const AngularTexture& texture = *h.texture;
  const VectorMipChain* mips = h.mips;
  const FilterFormat format = filter_format(p);
  std::vector<int> back(inputs_.size(), -1);  // a vertex's other-side copy
  int vertices = static_cast<int>(h.vertices.size());
  int remapped = -1;  // the last triangle given them
  std::size_t fragments = 0;
  std::size_t next_part = 1;  // each later part's state ahead of its first fragment
  const auto changes_before = [&](int triangle) {
    while (next_part < scene_.parts.size() &&
           (triangle < 0 || scene_.parts[next_part].first_triangle <= triangle)) {
      out.change(state_change(h, fragments, part_states_[next_part - 1], p));
      ++next_part;
    }
  };
  golden::RasterStats stats;
  golden::for_each_shaded_fragment(
      scene_, inputs_, settings_.width, settings_.height, settings_.depth, stats,
      [&](int t, const golden::Fragment& f, bool writes) {
        changes_before(t);
        const auto& idx = mesh.triangles[static_cast<std::size_t>(t)];
        if (!f.front && remapped != t) {
          HostTriangle other{idx};
          for (int k = 0; k < 3; ++k) {
            const std::size_t v = static_cast<std::size_t>(idx[static_cast<std::size_t>(k)]);
            if (back[v] < 0) {
              golden::VertexInput side = inputs_[v];
              side.frame = golden::back_side(side.frame);
              back[v] = vertices++;
              out.vertex(quantize_vertex(side, p));
            }
            other.vertices[static_cast<std::size_t>(k)] = back[v];
          }
          out.triangle(t, other);
          remapped = t;
        }
        const golden::Vec2 uv = f.weights[0] * mesh.vertices[idx[0]].uv +
                                f.weights[1] * mesh.vertices[idx[1]].uv +
                                f.weights[2] * mesh.vertices[idx[2]].uv;
        int i = 0, j = 0;
        golden::texel_of(uv, texture.width, texture.height, h.edge, i, j);
        FragmentWord word = quantize_fragment(f.weights, i, j, p);
        if (mips != nullptr) {
          const VectorTexture& base = mips->levels.front();
          const double lambda = golden::level_of_detail(
              golden::uv_derivatives(f, {mesh.vertices[idx[0]].uv, mesh.vertices[idx[1]].uv,
                                         mesh.vertices[idx[2]].uv}),
              base.width, base.height);
          word.filter = quantize_filter_coords(uv, lambda, h.edge,
                                               static_cast<int>(mips->levels.size()), format);
        }
        out.fragment({t, word, f.x, f.y, writes});
        ++fragments;
      },
      mips != nullptr,
      out.wants_count() ? std::function<void(std::int64_t)>([&](std::int64_t n) { out.counted(n); })
                        : std::function<void(std::int64_t)>());
  changes_before(-1);  // parts with no visible fragment: at the end
  out.finished(stats);
}

}  // namespace bm::model
