#pragma once
// A fixed-latency stage (TIMING.md section 3) as a module: accept by the
// recurrence, compute with the datapath, stamp the accept cycle, and record
// the pop when the next stage has accepted. A1 and A3 are such stages.
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

class FixedStageModule : public StageModule {
 public:
  const StageTimer& timer() const { return timer_; }

 protected:
  // accepted: the stamp this stage sets; popped_by: the next stage's stamp.
  FixedStageModule(sc_core::sc_module_name name, PipeContext& context, model::StageTiming timing,
                   Cycle StageStamps::*accepted, Cycle StageStamps::*popped_by);
  // Loosely timed, the next stage's accept from the cycle it could take an
  // item (StageTimer::bound_pops_by).
  void bound_pops_by(std::function<Cycle(Cycle)> next_accept) {
    timer_.bound_pops_by(std::move(next_accept));
  }
  // The stage's datapath work on one fragment, and on a batch (by default
  // compute on each; a stage whose datapath takes several fragments side by
  // side does them together). The datapath does not depend on the cycles,
  // so a batch is timed first and computed after.
  virtual void compute(FragmentToken& token) = 0;
  virtual void compute_batch(FragmentToken* tokens, std::size_t count);

 private:
  void process_batch(FragmentToken* tokens, std::size_t count) final;
  void process(FragmentToken& token) final;
  void returned_batch(const FragmentToken* tokens, std::size_t count) final;
  void returned(const FragmentToken& token) final;

  StageTimer timer_;
  Cycle StageStamps::*accepted_;
  Cycle StageStamps::*popped_by_;
};

}  // namespace bm::tlm
