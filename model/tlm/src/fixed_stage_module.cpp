#include "bm/tlm/fixed_stage_module.hpp"

namespace bm::tlm {

FixedStageModule::FixedStageModule(sc_core::sc_module_name name, PipeContext& context,
                                   model::StageTiming timing, Cycle StageStamps::*accepted,
                                   Cycle StageStamps::*popped_by)
    : StageModule(name, context),
      timer_(timing, context.credits),
      accepted_(accepted),
      popped_by_(popped_by) {}

void FixedStageModule::process(FragmentToken& t) {
  const Cycle a = timer_.accept(t.ready);
  timer_.arrived(timer_.done(a));
  t.stamps.*accepted_ = a;
  compute(t);
  t.ready = timer_.done(a);
}

void FixedStageModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.*popped_by_); }

}  // namespace bm::tlm
