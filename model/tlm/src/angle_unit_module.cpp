#include "bm/tlm/angle_unit_module.hpp"

namespace bm::tlm {

AngleUnitModule::AngleUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : StageModule(name, context), timer_(context.params->microarchitecture.a1, context.credits) {}

void AngleUnitModule::process(FragmentToken& t) {
  const Cycle a = timer_.accept(t.ready);
  timer_.arrived(timer_.done(a));
  t.stamps.a1 = a;
  t.angles = model::a1_fragment(t.vectors, *context_.params, context_.host->tables);
  t.ready = timer_.done(a);
}

void AngleUnitModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.a2); }

}  // namespace bm::tlm
