#include "bm/model/filter_study.hpp"

#include <gtest/gtest.h>

namespace bm::model {
namespace {

StudyScene study_scene(golden::SceneKind kind, const std::string& map, int w, int h) {
  StudyScene s;
  static_cast<SceneSetup&>(s) = make_scene_setup(kind, map, w, h);
  return s;
}

TEST(FilterStudy, VariantsAndNames) {
  std::vector<std::string> names;
  for (const FilterVariant& v : filter_variants()) names.push_back(to_string(v));
  EXPECT_EQ(names, (std::vector<std::string>{"nearest", "bilinear/vector", "bilinear/angle",
                                             "trilinear/vector", "trilinear/angle"}));
}

// The study's figure for one variant is the comparison a user would make by
// hand: the filtered float angular render against blinn with bilinear
// gradients, supersampled, over the pixels both cover.
TEST(FilterStudy, EachFigureIsTheDirectComparison) {
  const std::vector<StudyScene> scenes{study_scene(golden::SceneKind::kSphere, "bricks", 40, 32)};
  const std::vector<FilterError> errors = filter_errors(scenes, 8, 2);
  ASSERT_EQ(errors.size(), filter_variants().size());
  golden::RenderSettings ref = scenes[0].settings;
  ref.method = golden::Method::kBlinn;
  ref.sampler = golden::SamplerMode::kBilinear;
  ref.supersample = 2;
  const golden::RenderResult blinn = golden::render(scenes[0].scene, scenes[0].bump, ref);
  for (const FilterError& e : errors) {
    golden::RenderSettings s = scenes[0].settings;
    s.method = golden::Method::kAngular;
    s.sampler = e.variant.sampler;
    s.blend = e.variant.blend;
    const golden::RenderResult r = golden::render(scenes[0].scene, scenes[0].bump, s);
    golden::Grid<std::uint8_t> both(40, 32, 0);
    for (std::size_t k = 0; k < both.data.size(); ++k) {
      both.data[k] = r.covered.data[k] && blinn.covered.data[k];
    }
    const CodeError want =
        compare_codes(reference_codes(r.image, 8), reference_codes(blinn.image, 8), both, 8);
    ASSERT_EQ(e.scenes.size(), 1u);
    EXPECT_EQ(e.scenes[0].pixels, want.pixels) << to_string(e.variant);
    EXPECT_DOUBLE_EQ(e.scenes[0].mean_abs, want.mean_abs) << to_string(e.variant);
    EXPECT_DOUBLE_EQ(e.pooled.mean_abs, want.mean_abs) << to_string(e.variant);
    EXPECT_GT(want.pixels, 300);  // the sphere covers about a third of the frame
  }
  // The blends differ on bricks: the comparison tells them apart.
  EXPECT_NE(errors[3].pooled.mean_abs, errors[4].pooled.mean_abs);
}

}  // namespace
}  // namespace bm::model
