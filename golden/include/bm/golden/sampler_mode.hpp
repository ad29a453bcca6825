#pragma once
// The texture filter modes and blend domains by name (sampler.hpp has what
// they do). A header of their own because the parameter set names the
// hardware's sampler, and its readers need nothing else of the sampler.
#include <optional>
#include <string>

namespace bm::golden {

enum class SamplerMode { kNearest, kBilinear, kTrilinear };
// Which of the two blends a filtered sample uses (sampler.hpp).
enum class BlendDomain { kVector, kAngle };

std::string to_string(SamplerMode m);  // nearest, bilinear, trilinear
std::optional<SamplerMode> parse_sampler_mode(const std::string& name);
std::string to_string(BlendDomain d);  // vector, angle
std::optional<BlendDomain> parse_blend_domain(const std::string& name);

}  // namespace bm::golden
