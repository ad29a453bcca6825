#include "bm/tb/reference.hpp"

#include "bm/model/pipeline.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tb {

std::vector<FragmentResult> datapath_results(const model::HostStream& host,
                                             const model::Params& p) {
  std::vector<FragmentResult> out;
  out.reserve(host.fragments.size());
  model::DatapathCounters c;
  model::TriangleState tri;
  int current = -1;
  for (const model::HostFragment& f : host.fragments) {
    if (f.triangle != current) {
      tri = model::setup_triangle(model::triangle_words(host, f.triangle), p, host.tables, c);
      current = f.triangle;
    }
    const model::DatapathCounters before = c;
    const model::LightAngles light = model::light_fragment(tri, f.word, p, host.tables, c);
    FragmentResult r;
    r.code = model::shade_fragment(light, host.texture->at(f.word.texel_i, f.word.texel_j),
                                   host.coefficients, p, host.tables, c);
    r.flags = (c.output_clipped > before.output_clipped ? kClipped : 0) |
              (c.a3_saturated > before.a3_saturated ? kA3Saturated : 0) |
              (c.renorm_saturated > before.renorm_saturated ? kRenormSaturated : 0) |
              (c.l2_saturated > before.l2_saturated ? kL2Saturated : 0);
    r.x = f.x;
    r.y = f.y;
    out.push_back(r);
  }
  return out;
}

std::vector<tlm::Cycle> tlm_sink_cycles(const model::HostStream& host, const model::Params& p) {
  const tlm::SimulationResult r = tlm::simulate(host, p, {});
  std::vector<tlm::Cycle> cycles;
  cycles.reserve(r.records.stamps.size());
  for (const tlm::StageStamps& s : r.records.stamps) cycles.push_back(s.sink);
  return cycles;
}

}  // namespace bm::tb
