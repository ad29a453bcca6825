#pragma once
// The precision study's evaluation of one parameter set: render the standard
// scenes through the datapath and measure, apart, the quantization error
// (fixed against the float angular method with the same set-up) and the total
// error (fixed against Blinn's exact-frame reference). The algorithmic error
// (float angular against Blinn) does not depend on the parameters and is
// computed once per scene.
#include <string>
#include <vector>

#include "bm/golden/render.hpp"
#include "bm/model/fixed_render.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

// A standard scene as the datapath sees it: geometry, bump map and set-up.
struct SceneSetup {
  std::string name;  // e.g. "sphere/bricks"
  golden::Scene scene;
  golden::BumpTexture bump;
  golden::RenderSettings settings;
};

// The same with the float renders the precision study measures against.
struct StudyScene : SceneSetup {
  golden::RenderResult angular;  // float, same method and set-up as the datapath
  golden::RenderResult blinn;    // float, exact-frame reference
};

// One scene with a built-in height map (the name `map` of
// golden::builtin_height_map) at width x height, as below.
SceneSetup make_scene_setup(golden::SceneKind kind, const std::string& map, int width, int height);

// flat/bricks, plane/ripples, sphere/bricks and torus/noise at width x height,
// 256 x 256 maps (flat: the image size), central filter, bump scale 4, wrap,
// the scene's default light, ambient 0.05, specular 0.3, shininess 32.
std::vector<SceneSetup> standard_scene_setups(int width, int height);
// The same scenes rendered in float (angular and Blinn).
std::vector<StudyScene> standard_scenes(int width, int height);
// Any scene setups rendered in float (angular and Blinn), as above.
std::vector<StudyScene> study_scenes(std::vector<SceneSetup> setups);

struct Targets {
  double within_one_percent = 99.0;
  double psnr_db = 45.0;
  double table_bytes = 16.75 * 1024.0;  // Sung Kim, Lee and Park (2001)
};

struct SceneResult {
  CodeError quantization;  // fixed - float angular
  CodeError total;
  double min_light_length = 1.0;
  DatapathCounters counters;
  CodeImage codes;  // the datapath's image, when evaluate_point is asked to keep it
};

struct PointResult {
  std::vector<SceneResult> scenes;  // in the order of the study scenes
  CodeError quantization;           // over all scenes' pixels
  CodeError total;
  AngleError normal;              // texel quantization, over all scenes' textures
  double min_light_length = 1.0;  // smallest |l'| after L2, over all scenes
  double table_bytes = 0.0;
  bool meets_targets = false;
};

// How the scenes' errors pool into the point's: empty weights weigh every
// pixel alike (a large scene counts more); otherwise scene k counts
// weights[k] / sum(weights) of every mean and percentage, whatever its
// pixels. keep_codes keeps each scene's image (SceneResult::codes).
struct Pooling {
  std::vector<double> weights;
  bool keep_codes = false;
};

PointResult evaluate_point(const Params& p, const std::vector<StudyScene>& scenes,
                           const Targets& targets = {}, const Pooling& pooling = {});

// Float angular against Blinn, at the given output bits.
CodeError algorithmic_error(const StudyScene& s, int output_bits);

// Pixel-weighted combination (or weighted per part, see Pooling); PSNR from
// the pooled mean squared error; the histograms add up.
CodeError combine(const std::vector<CodeError>& parts, int output_bits,
                  const std::vector<double>& weights = {});

}  // namespace bm::model
