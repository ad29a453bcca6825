#include "bm/model/precision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "bm/golden/procedural.hpp"

namespace bm::model {

SceneSetup make_scene_setup(golden::SceneKind kind, const std::string& map, int width, int height) {
  SceneSetup s;
  s.name = golden::to_string(kind) + "/" + map;
  const bool flat = kind == golden::SceneKind::kFlat;
  const golden::HeightMap h =
      *golden::builtin_height_map(map, flat ? width : 256, flat ? height : 256);
  s.scene = golden::make_scene(kind, width, height);
  s.bump = golden::make_bump_texture(
      golden::gradients(h, golden::Filter::kCentral, golden::Edge::kWrap, 4.0),
      golden::Edge::kWrap);
  s.settings.width = width;
  s.settings.height = height;
  s.settings.light = golden::directional_light(s.scene.default_light);
  s.settings.material = {0.05, 0.3, 32.0};
  s.settings.method = golden::Method::kAngular;
  s.settings.light_vector = golden::LightVector::kInterpolated;
  return s;
}

namespace {

double mean_squared(const CodeError& e, int output_bits) {
  if (std::isinf(e.psnr_db)) return 0.0;
  const double peak = std::ldexp(1.0, output_bits) - 1.0;
  return peak * peak / std::pow(10.0, e.psnr_db / 10.0);
}

}  // namespace

std::vector<SceneSetup> standard_scene_setups(int width, int height) {
  return {make_scene_setup(golden::SceneKind::kFlat, "bricks", width, height),
          make_scene_setup(golden::SceneKind::kPlane, "ripples", width, height),
          make_scene_setup(golden::SceneKind::kSphere, "bricks", width, height),
          make_scene_setup(golden::SceneKind::kTorus, "noise", width, height)};
}

std::vector<StudyScene> standard_scenes(int width, int height) {
  return study_scenes(standard_scene_setups(width, height));
}

std::vector<StudyScene> study_scenes(std::vector<SceneSetup> setups) {
  std::vector<StudyScene> out;
  for (SceneSetup& setup : setups) {
    StudyScene s;
    static_cast<SceneSetup&>(s) = std::move(setup);
    s.angular = golden::render(s.scene, s.bump, s.settings);
    golden::RenderSettings blinn = s.settings;
    blinn.method = golden::Method::kBlinn;
    s.blinn = golden::render(s.scene, s.bump, blinn);
    out.push_back(std::move(s));
  }
  return out;
}

CodeError combine(const std::vector<CodeError>& parts, int output_bits,
                  const std::vector<double>& weights) {
  if (!weights.empty() && weights.size() != parts.size()) {
    throw ParamError("weights: " + std::to_string(weights.size()) + " for " +
                     std::to_string(parts.size()) + " scenes");
  }
  CodeError c;
  double sum_sq = 0.0, sum = 0.0, sum_signed = 0.0, exact = 0.0, within = 0.0, all = 0.0;
  int lo = 0, hi = -1;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const CodeError& e = parts[k];
    c.pixels += e.pixels;
    if (e.pixels == 0) continue;
    const double w = weights.empty() ? static_cast<double>(e.pixels) : weights[k];
    all += w;
    c.max_abs = std::max(c.max_abs, e.max_abs);
    sum += e.mean_abs * w;
    sum_signed += e.mean_signed * w;
    exact += e.exact_percent * w;
    within += e.within_one_percent * w;
    sum_sq += mean_squared(e, output_bits) * w;
    if (e.histogram.empty()) continue;
    const int top = e.histogram_min + static_cast<int>(e.histogram.size()) - 1;
    if (hi < lo) {
      lo = e.histogram_min;
      hi = top;
    } else {
      lo = std::min(lo, e.histogram_min);
      hi = std::max(hi, top);
    }
  }
  if (c.pixels == 0 || all == 0.0) return c;
  c.histogram_min = lo;
  c.histogram.assign(static_cast<std::size_t>(hi - lo + 1), 0);
  for (const CodeError& e : parts) {
    for (std::size_t i = 0; i < e.histogram.size(); ++i) {
      c.histogram[static_cast<std::size_t>(e.histogram_min - lo) + i] += e.histogram[i];
    }
  }
  c.mean_abs = sum / all;
  c.mean_signed = sum_signed / all;
  c.exact_percent = exact / all;
  c.within_one_percent = within / all;
  const double peak = std::ldexp(1.0, output_bits) - 1.0;
  c.psnr_db = sum_sq == 0.0 ? std::numeric_limits<double>::infinity()
                            : 10.0 * std::log10(peak * peak / (sum_sq / all));
  return c;
}

CodeError algorithmic_error(const StudyScene& s, int output_bits) {
  return compare_codes(reference_codes(s.angular.image, output_bits),
                       reference_codes(s.blinn.image, output_bits), s.blinn.covered, output_bits);
}

PointResult evaluate_point(const Params& p, const std::vector<StudyScene>& scenes,
                           const Targets& targets, const Pooling& pooling) {
  validate(p);
  const int bits = p.angular_unit.output_bits;
  PointResult r;
  std::vector<CodeError> quantization, total;
  std::vector<double> normal_max, normal_p99;
  for (const StudyScene& s : scenes) {
    const FixedRenderResult f = render_fixed(s.scene, s.bump, s.settings, p);
    SceneResult sr;
    sr.quantization =
        compare_codes(f.codes, reference_codes(s.angular.image, bits), s.angular.covered, bits);
    sr.total = compare_codes(f.codes, reference_codes(s.blinn.image, bits), s.blinn.covered, bits);
    sr.min_light_length = f.min_light_length;
    sr.counters = f.counters;
    if (pooling.keep_codes) sr.codes = f.codes;
    quantization.push_back(sr.quantization);
    total.push_back(sr.total);
    r.min_light_length = std::min(r.min_light_length, f.min_light_length);
    const AngleError n = texel_normal_error(golden::normal_map_from_gradients(s.bump.gradients), p);
    r.normal.max_degrees = std::max(r.normal.max_degrees, n.max_degrees);
    r.normal.p99_degrees = std::max(r.normal.p99_degrees, n.p99_degrees);
    r.scenes.push_back(sr);
  }
  r.quantization = combine(quantization, bits, pooling.weights);
  r.total = combine(total, bits, pooling.weights);
  r.table_bytes = total_table_bytes(p);
  r.meets_targets = r.quantization.within_one_percent >= targets.within_one_percent &&
                    r.quantization.psnr_db >= targets.psnr_db &&
                    r.table_bytes <= targets.table_bytes;
  return r;
}

}  // namespace bm::model
