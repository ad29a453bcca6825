#include "bm/golden/sampler_mode.hpp"

#include "bm/golden/enum_names.hpp"

namespace bm::golden {

namespace {
constexpr NameTable<SamplerMode, 3> kSamplerNames{{{SamplerMode::kNearest, "nearest"},
                                                   {SamplerMode::kBilinear, "bilinear"},
                                                   {SamplerMode::kTrilinear, "trilinear"}}};
constexpr NameTable<BlendDomain, 2> kBlendNames{
    {{BlendDomain::kVector, "vector"}, {BlendDomain::kAngle, "angle"}}};
}  // namespace

std::string to_string(SamplerMode m) { return name_of(kSamplerNames, m); }
std::optional<SamplerMode> parse_sampler_mode(const std::string& name) {
  return value_of(kSamplerNames, name);
}

std::string to_string(BlendDomain d) { return name_of(kBlendNames, d); }
std::optional<BlendDomain> parse_blend_domain(const std::string& name) {
  return value_of(kBlendNames, name);
}

}  // namespace bm::golden
