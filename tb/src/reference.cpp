#include "bm/tb/reference.hpp"

#include "bm/model/shade_stream.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::tb {

std::vector<FragmentResult> datapath_results(const model::HostStream& host,
                                             const model::Params& p) {
  std::vector<FragmentResult> out;
  out.reserve(host.fragments.size());
  model::DatapathCounters c;
  // The flags are this fragment's events: the counters' growth since the
  // previous one (a set-up touches only L1's, which the pipe does not carry).
  model::DatapathCounters before = c;
  model::shade_stream(
      host, p, c, [&](const model::HostFragment& f, const model::LightAngles&, std::int64_t code) {
        FragmentResult r;
        r.code = code;
        r.flags = (c.output_clipped > before.output_clipped ? kClipped : 0) |
                  (c.a3_saturated > before.a3_saturated ? kA3Saturated : 0) |
                  (c.renorm_saturated > before.renorm_saturated ? kRenormSaturated : 0) |
                  (c.l2_saturated > before.l2_saturated ? kL2Saturated : 0);
        r.x = f.x;
        r.y = f.y;
        out.push_back(r);
        before = c;
      });
  return out;
}

std::vector<tlm::StageStamps> tlm_stage_stamps(const model::HostStream& host,
                                               const model::Params& p) {
  tlm::SimulationOptions options;
  options.records = true;
  return tlm::simulate(host, p, options).records.stamps;
}

std::vector<tlm::Cycle> sink_cycles(const std::vector<tlm::StageStamps>& stamps) {
  std::vector<tlm::Cycle> cycles;
  cycles.reserve(stamps.size());
  for (const tlm::StageStamps& s : stamps) cycles.push_back(s.sink);
  return cycles;
}

std::vector<tlm::Cycle> tlm_sink_cycles(const model::HostStream& host, const model::Params& p) {
  return sink_cycles(tlm_stage_stamps(host, p));
}

}  // namespace bm::tb
