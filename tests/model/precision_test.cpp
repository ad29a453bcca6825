#include "bm/model/precision.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "bm/model/params_json.hpp"
#include "bm/model/width_proposal.hpp"

namespace bm::model {
namespace {

CodeError part(std::int64_t pixels, double mean_abs, double within, double bias, int hmin,
               std::vector<std::int64_t> histogram, double psnr) {
  CodeError e;
  e.pixels = pixels;
  e.max_abs = mean_abs + 1;
  e.mean_abs = mean_abs;
  e.within_one_percent = within;
  e.exact_percent = within / 2;
  e.mean_signed = bias;
  e.histogram_min = hmin;
  e.histogram = std::move(histogram);
  e.psnr_db = psnr;
  return e;
}

// Two scenes: 100 pixels with mean 1 LSB and 300 with mean 3. By pixels the
// pool is (100 + 900) / 400 = 2.5; with weights 1, 1 it is (1 + 3) / 2 = 2;
// with 3, 1 it is (3 + 3) / 4 = 1.5. The histograms add up whatever the
// weights, aligned on their error.
TEST(Combine, ByPixelsOrByWeights) {
  const std::vector<CodeError> parts = {part(100, 1.0, 50.0, -0.5, -1, {10, 80, 10}, 40.0),
                                        part(300, 3.0, 90.0, 0.5, 0, {200, 50, 50}, 30.0)};
  const CodeError by_pixels = combine(parts, 8);
  EXPECT_EQ(by_pixels.pixels, 400);
  EXPECT_DOUBLE_EQ(by_pixels.mean_abs, 2.5);
  EXPECT_DOUBLE_EQ(by_pixels.within_one_percent, (50.0 * 100 + 90.0 * 300) / 400);
  EXPECT_DOUBLE_EQ(by_pixels.mean_signed, (-0.5 * 100 + 0.5 * 300) / 400);
  EXPECT_DOUBLE_EQ(by_pixels.max_abs, 4.0);
  const CodeError even = combine(parts, 8, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(even.mean_abs, 2.0);
  EXPECT_DOUBLE_EQ(even.within_one_percent, 70.0);
  EXPECT_DOUBLE_EQ(even.mean_signed, 0.0);
  // PSNR from the weighted mean squared error: 255^2 / 10^4 and / 10^3.
  const double mse = (65025.0 / 1e4 + 65025.0 / 1e3) / 2;
  EXPECT_NEAR(even.psnr_db, 10 * std::log10(65025.0 / mse), 1e-9);
  EXPECT_DOUBLE_EQ(combine(parts, 8, {3.0, 1.0}).mean_abs, 1.5);
  EXPECT_EQ(even.histogram_min, -1);
  EXPECT_EQ(even.histogram, (std::vector<std::int64_t>{10, 280, 60, 50}));
  EXPECT_EQ(even.histogram, by_pixels.histogram);
  // A zero weight leaves a scene out of the means but not of the counts.
  EXPECT_DOUBLE_EQ(combine(parts, 8, {0.0, 1.0}).mean_abs, 3.0);
  EXPECT_THROW(combine(parts, 8, {1.0}), ParamError);
}

TEST(WidthProposal, KeysReadAndWrite) {
  const Params p;
  int narrowed = 0;
  for (const std::string& key : proposal_width_keys()) {
    SCOPED_TRACE(key);
    const int v = width_value(p, key);
    try {
      EXPECT_EQ(width_value(with_width(p, key, v - 1), key), v - 1);
      ++narrowed;
    } catch (const ParamError& e) {
      // Only another key's limit may refuse it (cos_addr_bits <= angle_bits - 2).
      EXPECT_EQ(std::string(e.what()).find("not an integer width"), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(narrowed, 14);
  EXPECT_EQ(width_value(p, "angular_unit.angle_bits"), 12);
  EXPECT_THROW(width_value(p, "angular_unit.sampler"), ParamError);
  EXPECT_THROW(width_value(p, "angular_unit.nothing"), ParamError);
}

void serial(std::size_t n, const std::function<void(std::size_t)>& job) {
  for (std::size_t k = 0; k < n; ++k) job(k);
}

// The search stops where no key can go one narrower: from the proposal,
// every key's next narrower value is refused or misses the targets, and the
// proposal itself, rendered again, meets them.
TEST(WidthProposal, NoKeyCanGoOneNarrower) {
  // flat/bricks: its map is the image size, so each point renders quickly.
  std::vector<SceneSetup> setups = {standard_scene_setups(24, 24)[0]};
  const std::vector<StudyScene> scenes = study_scenes(setups);
  Targets t;
  t.within_one_percent = 95.0;
  t.psnr_db = 40.0;
  const WidthProposal w = propose_widths(Params{}, scenes, t, {}, serial);
  ASSERT_TRUE(w.base_meets_targets);
  EXPECT_TRUE(w.result.meets_targets);
  EXPECT_FALSE(w.changes.empty());
  EXPECT_LT(w.result.table_bytes, w.base_result.table_bytes);
  EXPECT_TRUE(evaluate_point(w.params, scenes, t).meets_targets);
  for (const WidthChange& c : w.changes) EXPECT_LT(c.to, c.from) << c.key;
  for (const std::string& key : proposal_width_keys()) {
    SCOPED_TRACE(key);
    Params narrower;
    try {
      narrower = with_width(w.params, key, width_value(w.params, key) - 1);
      validate(narrower);
    } catch (const ParamError&) {
      continue;  // at its limit
    }
    EXPECT_FALSE(evaluate_point(narrower, scenes, t).meets_targets);
  }
}

TEST(WidthProposal, ABaseThatMissesIsNotNarrowed) {
  std::vector<SceneSetup> setups = {standard_scene_setups(16, 16)[0]};
  const std::vector<StudyScene> scenes = study_scenes(setups);
  Targets t;
  t.table_bytes = 10.0;  // no parameter set has tables this small
  const WidthProposal w = propose_widths(Params{}, scenes, t, {}, serial);
  EXPECT_FALSE(w.base_meets_targets);
  EXPECT_TRUE(w.changes.empty());
  EXPECT_EQ(w.evaluations, 1);
  EXPECT_EQ(to_json(w.params), to_json(Params{}));
}

}  // namespace
}  // namespace bm::model
