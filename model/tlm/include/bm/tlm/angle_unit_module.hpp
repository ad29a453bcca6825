#pragma once
// A1 of one pipe: l' and h' to angles (two CORDICs each), a batch's
// fragments side by side (model::a1_fragments).
#include "bm/tlm/fixed_stage_module.hpp"

namespace bm::tlm {

class AngleUnitModule : public FixedStageModule {
 public:
  AngleUnitModule(sc_core::sc_module_name name, PipeContext& context);

 private:
  void compute(FragmentToken& token) override;
  void compute_batch(FragmentToken* tokens, std::size_t count) override;
};

}  // namespace bm::tlm
