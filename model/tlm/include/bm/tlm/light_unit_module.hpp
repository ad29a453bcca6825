#pragma once
// L1 and L2 of one pipe. L1 sets up each triangle (rotates l and h into the
// three vertex frames) once, when the triangle's first fragment arrives; L2
// interpolates (and renormalizes) per fragment, not before the set-up has
// left L1.
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

class LightUnitModule : public StageModule {
 public:
  LightUnitModule(sc_core::sc_module_name name, PipeContext& context);

  const StageTimer& l1() const { return l1_; }
  const StageTimer& l2() const { return l2_; }
  Cycle setup_stall() const { return setup_stall_; }

 private:
  void process_batch(FragmentToken* tokens, std::size_t count) override;
  void process(FragmentToken& token) override;
  void returned_batch(const FragmentToken* tokens, std::size_t count) override;
  void returned(const FragmentToken& token) override;

  StageTimer l1_;
  StageTimer l2_;
  model::TriangleState setup_;
  Cycle setup_done_ = 0;
  Cycle last_l2_accept_ = 0;  // of the current triangle's latest fragment
  bool any_triangle_ = false;
  Cycle setup_stall_ = 0;
};

}  // namespace bm::tlm
