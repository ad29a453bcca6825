#pragma once
// A3 of one pipe: the output code from the texel's and the light's angles.
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

class ShadeUnitModule : public StageModule {
 public:
  ShadeUnitModule(sc_core::sc_module_name name, PipeContext& context);
  const StageTimer& timer() const { return timer_; }

 private:
  void process(FragmentToken& token) override;
  void returned(const FragmentToken& token) override;
  StageTimer timer_;
};

}  // namespace bm::tlm
