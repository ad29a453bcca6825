#pragma once
// A3 of one pipe: the output code from the texel's and the light's angles.
#include "bm/tlm/fixed_stage_module.hpp"

namespace bm::tlm {

class ShadeUnitModule : public FixedStageModule {
 public:
  ShadeUnitModule(sc_core::sc_module_name name, PipeContext& context);

 private:
  void compute(FragmentToken& token) override;
};

}  // namespace bm::tlm
