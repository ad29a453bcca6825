#include "bm/cli/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "bm/cli/memory_report.hpp"
#include "bm/cli/option_values.hpp"
#include "bm/cli/render_command.hpp"
#include "bm/cli/text_hash.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/texel_filter.hpp"
#include "bm/tlm/patterns.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;

std::string scene_label(const std::string& scene, const std::string& rest) {
  return "scene=" + scene + (rest.empty() ? "" : " " + rest);
}

}  // namespace

std::vector<std::vector<std::size_t>> latin_hypercube(const std::vector<SweepAxis>& axes,
                                                      std::size_t n, std::uint64_t seed) {
  std::vector<std::vector<std::size_t>> picks(n, std::vector<std::size_t>(axes.size()));
  for (std::size_t a = 0; a < axes.size(); ++a) {
    // The strata 0..n-1 in an order drawn from the seed (Fisher-Yates with
    // the project's seeded hash, stream 1024 + axis).
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (std::size_t i = n; i > 1; --i) {
      const std::uint64_t h = tlm::pattern_hash(seed, 1024 + a, i);
      std::swap(order[i - 1], order[static_cast<std::size_t>(h % i)]);
    }
    const std::size_t values = axes[a].values.size();
    for (std::size_t i = 0; i < n; ++i) picks[i][a] = order[i] * values / n;
  }
  return picks;
}

std::vector<StudyPoint> study_points(const StudySpec& spec) {
  std::vector<json> grid;
  if (spec.samples) {
    if (*spec.samples == 0) throw UsageError("--samples: 0 points");
    for (const auto& pick : latin_hypercube(spec.axes, *spec.samples, spec.seed)) {
      std::vector<SweepAxis> one;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        one.push_back({spec.axes[a].key, {spec.axes[a].values[pick[a]]}});
      }
      grid.push_back(expand_points(spec.base, one).at(0));
    }
  } else {
    grid = expand_points(spec.base, spec.axes);
  }
  std::vector<StudyPoint> points;
  for (const std::string& scene : spec.scenes) {
    for (const json& params : grid) {
      StudyPoint p;
      p.index = points.size();
      p.scene = scene;
      p.params = params;
      p.label = scene_label(scene, spec.axes.empty() ? "" : point_label(spec.axes, params));
      try {
        (void)model::params_from_json(params);
      } catch (const model::ParamError& e) {
        throw UsageError("point " + std::to_string(p.index) + " (" + p.label + "): " + e.what());
      }
      points.push_back(std::move(p));
    }
  }
  if (points.size() > kMaxSweepPoints) {
    throw UsageError("the study has " + std::to_string(points.size()) + " points, more than " +
                     std::to_string(kMaxSweepPoints));
  }
  return points;
}

json to_json(const StudySpec& spec) {
  json axes = json::array();
  for (const SweepAxis& a : spec.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  json j = {{"base", spec.base},
            {"axes", axes},
            {"scenes", spec.scenes},
            {"size", spec.size},
            {"seed", spec.seed}};
  j["samples"] = spec.samples ? json(*spec.samples) : json(nullptr);
  return j;
}

StudySpec study_spec_from_json(const json& j) {
  StudySpec s;
  s.base = j.at("base");
  for (const json& a : j.at("axes")) {
    s.axes.push_back({a.at("key").get<std::string>(), a.at("values").get<std::vector<json>>()});
  }
  s.scenes = j.at("scenes").get<std::vector<std::string>>();
  s.size = j.at("size").get<std::string>();
  s.seed = j.at("seed").get<std::uint64_t>();
  if (!j.at("samples").is_null()) s.samples = j.at("samples").get<std::size_t>();
  return s;
}

std::string study_id(const StudySpec& spec) {
  // Over the canonical text: stable across runs and machines.
  return text_hash(to_json(spec).dump());
}

const std::vector<std::string>& figure_names() {
  static const std::vector<std::string> names = {"cycles",
                                                 "fragments",
                                                 "fragments_per_cycle",
                                                 "pixels_per_second",
                                                 "gpixels_per_second",
                                                 "texel_requests_per_fragment",
                                                 "memory_bytes_per_fragment",
                                                 "l1_hit_rate_percent",
                                                 "memory_busy_percent",
                                                 "stall_ii",
                                                 "stall_credit",
                                                 "stall_memory",
                                                 "stall_backpressure",
                                                 "verdict",
                                                 "table_bytes",
                                                 "area_cells",
                                                 "area_ffs",
                                                 "area_levels",
                                                 "sram_bytes",
                                                 "area_total_cells",
                                                 "error_mean_lsb",
                                                 "error_max_lsb",
                                                 "psnr_db",
                                                 "exact",
                                                 "wall_seconds"};
  return names;
}

json to_json(const PointResult& r) {
  return {{"index", r.index},
          {"ok", r.ok},
          {"error", r.error},
          {"figures", r.figures},
          {"seconds", r.seconds}};
}

PointResult point_result_from_json(const json& j) {
  PointResult r;
  r.index = j.at("index").get<std::size_t>();
  r.ok = j.at("ok").get<bool>();
  r.error = j.at("error").get<std::string>();
  r.figures = j.at("figures");
  r.seconds = j.at("seconds").get<double>();
  return r;
}

namespace {

json figures_of(const tlm::SimulationResult& s, const model::Params& p, const model::CodeError& e) {
  const double fragments = static_cast<double>(std::max<std::int64_t>(s.fragments, 1));
  json f;
  f["cycles"] = s.cycles;
  f["fragments"] = s.fragments;
  f["fragments_per_cycle"] = s.fragments_per_cycle;
  f["pixels_per_second"] = s.pixels_per_second;
  f["gpixels_per_second"] = s.pixels_per_second / 1e9;
  f["texel_requests_per_fragment"] = static_cast<double>(texel_requests(s, p)) / fragments;
  f["memory_bytes_per_fragment"] = static_cast<double>(s.memory_bytes) / fragments;
  const double lookups = static_cast<double>(s.cache_hits + s.cache_misses);
  f["l1_hit_rate_percent"] =
      lookups > 0 ? 100.0 * static_cast<double>(s.cache_hits) / lookups : 0.0;
  f["memory_busy_percent"] = 100.0 * memory_busy_share(s, p);
  tlm::Cycle ii = 0, credit = 0, memory = 0, backpressure = 0;
  for (const tlm::StageReport& st : s.stages) {
    ii += st.ii_stall;
    credit += st.credit_stall;
    memory += st.memory_stall;
    backpressure += st.backpressure_stall;
  }
  f["stall_ii"] = ii;
  f["stall_credit"] = credit;
  f["stall_memory"] = memory;
  f["stall_backpressure"] = backpressure;
  f["verdict"] = bound_verdict(s, p).verdict;
  f["table_bytes"] = model::total_table_bytes(p);
  f["error_mean_lsb"] = e.mean_abs;
  f["error_max_lsb"] = e.max_abs;
  // An exact image has an infinite PSNR: null, and exact = 1.
  f["exact"] = std::isfinite(e.psnr_db) ? 0 : 1;
  f["psnr_db"] = std::isfinite(e.psnr_db) ? json(e.psnr_db) : json(nullptr);
  f["wall_seconds"] = s.wall_seconds;
  return f;
}

}  // namespace

void run_study_points(const std::vector<StudyPoint>& points, const std::string& size,
                      std::size_t task, std::size_t tasks,
                      const std::function<void(const PointResult&)>& done) {
  std::map<std::string, std::unique_ptr<RenderJob>> jobs;  // imported once per scene
  for (const StudyPoint& point : points) {
    if (point.index % tasks != task) continue;
    const auto start = std::chrono::steady_clock::now();
    PointResult result;
    result.index = point.index;
    try {
      auto& job = jobs[point.scene];
      if (!job) {
        RenderOptions o;
        o.scene = point.scene;
        o.size = size;
        o.ambient = "0.05";  // as simulate shades
        o.specular = "0.3";
        job = std::make_unique<RenderJob>(prepare_render(o));
      }
      const model::Params p = model::params_from_json(point.params);
      const model::AngularTexture texture = model::quantize_texture(job->texture.gradients, p);
      std::optional<model::VectorMipChain> mips;
      if (p.angular_unit.sampler != golden::SamplerMode::kNearest) {
        mips = model::texel_mip_chain(job->texture, p);
      }
      const model::HostStream host = model::build_host_stream(
          job->scene, texture, job->texture.edge, job->settings, p, mips ? &*mips : nullptr);
      const tlm::SimulationResult s = tlm::simulate(host, p, {});
      golden::RenderSettings g = job->settings;
      g.method = golden::Method::kAngular;
      g.light_vector = golden::LightVector::kInterpolated;
      g.sampler = p.angular_unit.sampler;
      g.blend = golden::BlendDomain::kVector;
      const golden::RenderResult reference = golden::render(job->scene, job->texture, g);
      const int bits = p.angular_unit.output_bits;
      const model::CodeError e = model::compare_codes(
          s.codes, model::reference_codes(reference.image, bits), reference.covered, bits);
      result.figures = figures_of(s, p, e);
      result.ok = true;
    } catch (const std::exception& e) {
      result.ok = false;
      result.error = e.what();
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    done(result);
  }
}

}  // namespace bm::cli
