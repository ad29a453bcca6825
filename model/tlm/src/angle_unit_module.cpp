#include "bm/tlm/angle_unit_module.hpp"

namespace bm::tlm {

AngleUnitModule::AngleUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : FixedStageModule(name, context, context.params->microarchitecture.a1, &StageStamps::a1,
                       &StageStamps::a2) {}

void AngleUnitModule::compute(FragmentToken& t) {
  t.angles = model::a1_fragment(t.vectors, *context_.params, context_.host->tables);
}

}  // namespace bm::tlm
