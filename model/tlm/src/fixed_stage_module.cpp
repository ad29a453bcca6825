#include "bm/tlm/fixed_stage_module.hpp"

namespace bm::tlm {

FixedStageModule::FixedStageModule(sc_core::sc_module_name name, PipeContext& context,
                                   model::StageTiming timing, Cycle StageStamps::*accepted,
                                   Cycle StageStamps::*popped_by)
    : StageModule(name, context),
      timer_(timing, context.credits, context.batch),
      accepted_(accepted),
      popped_by_(popped_by) {}

void FixedStageModule::process_batch(FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    FragmentToken& t = tokens[k];
    const Cycle a = timer_.accept(t.ready);
    timer_.arrived(timer_.done(a));
    t.stamps.*accepted_ = a;
    t.ready = timer_.done(a);
  }
  compute_batch(tokens, count);
}

void FixedStageModule::process(FragmentToken& t) { process_batch(&t, 1); }

void FixedStageModule::compute_batch(FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) compute(tokens[k]);
}

void FixedStageModule::returned_batch(const FragmentToken* tokens, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) timer_.popped(tokens[k].stamps.*popped_by_);
}

void FixedStageModule::returned(const FragmentToken& t) { timer_.popped(t.stamps.*popped_by_); }

}  // namespace bm::tlm
