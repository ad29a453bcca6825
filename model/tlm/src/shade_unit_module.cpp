#include "bm/tlm/shade_unit_module.hpp"

#include "bm/tlm/sink_module.hpp"

namespace bm::tlm {

ShadeUnitModule::ShadeUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : FixedStageModule(name, context, context.params->microarchitecture.a3, &StageStamps::a3,
                       &StageStamps::sink) {
  // The sink's accept is a function of its ready pattern alone.
  const model::MicroArchParams& m = context.params->microarchitecture;
  const int pipe = context.pipe;
  bound_pops_by([&m, pipe](Cycle earliest) { return sink_ready_cycle(m, pipe, earliest); });
}

void ShadeUnitModule::compute(FragmentToken& t) {
  // The state of the fragment's draw (the power table and material it reads
  // in A3, TIMING.md section 10).
  const model::ShadeCoefficients& k = model::draw_coefficients(*context_.host, t.draw);
  const model::Tables& tables = model::draw_tables(*context_.host, t.draw);
  t.code = t.filtered ? model::shade_fragment(t.angles, t.texel_angles, k, *context_.params, tables,
                                              context_.counters)
                      : model::shade_fragment(t.angles, t.texel, k, *context_.params, tables,
                                              context_.counters);
}

}  // namespace bm::tlm
