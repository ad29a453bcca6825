#include "bm/tlm/shade_unit_module.hpp"

namespace bm::tlm {

ShadeUnitModule::ShadeUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : FixedStageModule(name, context, context.params->microarchitecture.a3, &StageStamps::a3,
                       &StageStamps::sink) {}

void ShadeUnitModule::compute(FragmentToken& t) {
  t.code = model::shade_fragment(t.angles, t.texel, context_.host->coefficients, *context_.params,
                                 context_.host->tables, context_.counters);
}

}  // namespace bm::tlm
