#pragma once
// Which way should the texture unit blend? The precision study's comparison
// of texture filters: the float angular method with each sampler (nearest,
// bilinear, trilinear) and each blend domain (texel vectors blended and
// renormalized, or the texels' angles blended directly) against Blinn's
// method on the continuous bump surface (gradients interpolated bilinearly)
// supersampled k x k, the filtered reference. Measured in output
// codes, so the hardware's blend is chosen by its error, not assumed.
#include <string>
#include <vector>

#include "bm/golden/sampler.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/precision.hpp"

namespace bm::model {

// Samples per pixel, per direction, of the filtered reference.
constexpr int kFilterReferenceSupersample = 4;

struct FilterVariant {
  golden::SamplerMode sampler = golden::SamplerMode::kNearest;
  golden::BlendDomain blend = golden::BlendDomain::kVector;  // unused by nearest
};

// nearest, then bilinear and trilinear, each blended as vectors and as angles.
std::vector<FilterVariant> filter_variants();
std::string to_string(const FilterVariant& v);  // "nearest", "bilinear/vector", ...

struct FilterError {
  FilterVariant variant;
  std::vector<CodeError> scenes;  // in the order of the study scenes
  CodeError pooled;               // over all scenes' pixels
};

// Every variant on every scene (its settings: angular, its light vector),
// against Blinn supersampled `supersample` x `supersample`, compared over the
// pixels both cover, at `output_bits`. The renders run on every core.
std::vector<FilterError> filter_errors(const std::vector<StudyScene>& scenes, int output_bits,
                                       int supersample = kFilterReferenceSupersample);

}  // namespace bm::model
