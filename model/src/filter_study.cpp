#include "bm/model/filter_study.hpp"

#include "bm/golden/parallel_for.hpp"

namespace bm::model {

std::vector<FilterVariant> filter_variants() {
  using golden::BlendDomain;
  using golden::SamplerMode;
  return {{SamplerMode::kNearest, BlendDomain::kVector},
          {SamplerMode::kBilinear, BlendDomain::kVector},
          {SamplerMode::kBilinear, BlendDomain::kAngle},
          {SamplerMode::kTrilinear, BlendDomain::kVector},
          {SamplerMode::kTrilinear, BlendDomain::kAngle}};
}

std::string to_string(const FilterVariant& v) {
  if (v.sampler == golden::SamplerMode::kNearest) return "nearest";
  return golden::to_string(v.sampler) + "/" + golden::to_string(v.blend);
}

std::vector<FilterError> filter_errors(const std::vector<StudyScene>& scenes, int output_bits,
                                       int supersample) {
  const std::vector<FilterVariant> variants = filter_variants();
  const std::size_t n = scenes.size();
  // The references first (one per scene), then every variant on every scene.
  std::vector<golden::RenderResult> reference(n);
  golden::parallel_for(n, 0, [&](std::size_t k) {
    golden::RenderSettings s = scenes[k].settings;
    s.method = golden::Method::kBlinn;
    s.sampler = golden::SamplerMode::kBilinear;  // the continuous surface
    s.supersample = supersample;
    reference[k] = golden::render(scenes[k].scene, scenes[k].bump, s);
  });
  std::vector<FilterError> out(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    out[v].variant = variants[v];
    out[v].scenes.resize(n);
  }
  golden::parallel_for(variants.size() * n, 0, [&](std::size_t job) {
    const std::size_t v = job / n, k = job % n;
    golden::RenderSettings s = scenes[k].settings;
    s.method = golden::Method::kAngular;
    s.sampler = variants[v].sampler;
    s.blend = variants[v].blend;
    const golden::RenderResult r = golden::render(scenes[k].scene, scenes[k].bump, s);
    golden::Grid<std::uint8_t> both(r.covered.width, r.covered.height, 0);
    for (std::size_t p = 0; p < both.data.size(); ++p) {
      both.data[p] = r.covered.data[p] && reference[k].covered.data[p] ? 1 : 0;
    }
    out[v].scenes[k] = compare_codes(reference_codes(r.image, output_bits),
                                     reference_codes(reference[k].image, output_bits), both,
                                     output_bits);
  });
  for (FilterError& e : out) e.pooled = combine(e.scenes, output_bits);
  return out;
}

}  // namespace bm::model
