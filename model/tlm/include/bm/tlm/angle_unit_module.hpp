#pragma once
// A1 of one pipe: l' and h' to angles (two CORDICs each).
#include "bm/tlm/fixed_stage_module.hpp"

namespace bm::tlm {

class AngleUnitModule : public FixedStageModule {
 public:
  AngleUnitModule(sc_core::sc_module_name name, PipeContext& context);

 private:
  void compute(FragmentToken& token) override;
};

}  // namespace bm::tlm
