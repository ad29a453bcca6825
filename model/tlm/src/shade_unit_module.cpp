#include "bm/tlm/shade_unit_module.hpp"

namespace bm::tlm {

ShadeUnitModule::ShadeUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : StageModule(name, context), timer_(context.params->microarchitecture.a3, context.credits) {}

void ShadeUnitModule::process(FragmentToken& t) {
  const Cycle a = timer_.accept(t.ready);
  timer_.arrived(timer_.done(a));
  t.stamps.a3 = a;
  t.code = model::shade_fragment(t.angles, t.texel, context_.host->coefficients, *context_.params,
                                 context_.host->tables, context_.counters);
  t.ready = timer_.done(a);
}

void ShadeUnitModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.sink); }

}  // namespace bm::tlm
