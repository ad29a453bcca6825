#pragma once
// A1 of one pipe: l' and h' to angles (two CORDICs each).
#include "bm/tlm/stage_module.hpp"

namespace bm::tlm {

class AngleUnitModule : public StageModule {
 public:
  AngleUnitModule(sc_core::sc_module_name name, PipeContext& context);
  const StageTimer& timer() const { return timer_; }

 private:
  void process(FragmentToken& token) override;
  void returned(const FragmentToken& token) override;
  StageTimer timer_;
};

}  // namespace bm::tlm
