#include "bm/tlm/angle_unit_module.hpp"

#include <algorithm>
#include <array>

#include "bm/model/cordic.hpp"

namespace bm::tlm {

AngleUnitModule::AngleUnitModule(sc_core::sc_module_name name, PipeContext& context)
    : FixedStageModule(name, context, context.params->microarchitecture.a1, &StageStamps::a1,
                       &StageStamps::a2) {}

void AngleUnitModule::compute(FragmentToken& t) {
  t.angles = model::a1_fragment(t.vectors, *context_.params, context_.host->tables);
}

void AngleUnitModule::compute_batch(FragmentToken* tokens, std::size_t count) {
  constexpr std::size_t kGroup = model::kVectorGroup / 2;
  for (std::size_t first = 0; first < count; first += kGroup) {
    const std::size_t n = std::min(kGroup, count - first);
    std::array<const model::LightVectors*, kGroup> vectors;
    std::array<model::LightAngles*, kGroup> angles;
    for (std::size_t k = 0; k < n; ++k) {
      vectors[k] = &tokens[first + k].vectors;
      angles[k] = &tokens[first + k].angles;
    }
    model::a1_fragments(vectors.data(), n, *context_.params, context_.host->tables, angles.data());
  }
}

}  // namespace bm::tlm
