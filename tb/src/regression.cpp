#include "bm/tb/regression.hpp"

#include <chrono>
#include <stdexcept>

#include "bm/model/params_json.hpp"
#include "bm/model/rtl_build.hpp"
#include "bm_rtl_pipelines.hpp"

namespace bm::tb {

namespace {

// Runs one seed; `observed` collects every output in order, for the
// comparison between seeds.
template <class Model>
SeedResult run_seed(const model::HostStream& host, const model::Params& p,
                    const std::vector<FragmentResult>& values,
                    const std::vector<tlm::StageStamps>& stamps, const HarnessOptions& h,
                    std::vector<FragmentResult>* observed) {
  const auto start = std::chrono::steady_clock::now();
  Scoreboard board(values, sink_cycles(stamps), host, p);
  board.set_stage_stamps(stamps);
  SeedResult r;
  r.x_seed = h.x_seed;
  {
    PipelineHarness<Model> harness(host, p, board, h, observed);
    harness.run();
    r.harness = harness.finish();
  }
  r.board = board.finish();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

using SeedRunner = SeedResult (*)(const model::HostStream&, const model::Params&,
                                  const std::vector<FragmentResult>&,
                                  const std::vector<tlm::StageStamps>&, const HarnessOptions&,
                                  std::vector<FragmentResult>*);

SeedRunner runner_of(const std::string& name) {
#define BM_RTL_RUNNER(build, params_text, shininess, tables) \
  if (name == #build) return &run_seed<Vbm_top_##build>;
  BM_RTL_PIPELINES(BM_RTL_RUNNER)
#undef BM_RTL_RUNNER
  throw std::invalid_argument("no RTL build named '" + name + "'");
}

}  // namespace

const std::vector<RtlBuild>& rtl_builds() {
  static const std::vector<RtlBuild> builds = [] {
    std::vector<RtlBuild> v;
#define BM_RTL_BUILD(build, params_text, shininess, tables)                                    \
  v.push_back({#build, model::params_from_json(nlohmann::json::parse(params_text)), shininess, \
               tables, std::string(#build).find("_coverage") != std::string::npos});
    BM_RTL_PIPELINES(BM_RTL_BUILD)
#undef BM_RTL_BUILD
    return v;
  }();
  return builds;
}

const RtlBuild* find_rtl_build(const model::Params& p, std::string& why, bool coverage) {
  for (const RtlBuild& b : rtl_builds()) {
    if (b.coverage == coverage && model::same_hardware(b.params, p)) return &b;
  }
  if (coverage) {
    why =
        "no coverage build has this parameter set's hardware (configure with "
        "-DBM_RTL_COVERAGE=ON; scripts/coverage does)";
    return nullptr;
  }
  why =
      "no RTL build has this parameter set's hardware (widths, table sizes, latencies, depths, "
      "pipes, renormalization, domain); the builds are:";
  for (const RtlBuild& b : rtl_builds()) {
    if (!b.coverage) why += " " + b.name;
  }
  // Hardware no build could have: say so, or a user adds a build in vain.
  const std::string unbuildable = model::rtl_pipe_latency_error(p);
  if (!unbuildable.empty()) why += "; and none can be built: " + unbuildable;
  return nullptr;
}

bool RegressionResult::clean() const {
  if (!seeds_agree || seeds.empty()) return false;
  for (const SeedResult& s : seeds) {
    if (!s.board.clean() || !s.harness.errors.empty()) return false;
  }
  return true;
}

RegressionResult run_regression(const RtlBuild& build, const model::HostStream& host,
                                const model::Params& p, const RegressionOptions& o) {
  if (!model::same_hardware(build.params, p)) {
    throw std::invalid_argument("the parameter set is not the hardware of RTL build " + build.name);
  }
  const SeedRunner run = runner_of(build.name);
  const std::vector<FragmentResult> values = datapath_results(host, p);
  const std::vector<tlm::StageStamps> stamps = tlm_stage_stamps(host, p);
  RegressionResult r;
  r.fragments = static_cast<std::int64_t>(host.fragments.size());
  std::vector<FragmentResult> first_seen;
  for (std::size_t i = 0; i < o.x_seeds.size(); ++i) {
    HarnessOptions h;
    h.x_seed = o.x_seeds[i];
    h.reset_at = o.reset_at;
    if (!o.coverage_prefix.empty()) {
      h.coverage_path = o.coverage_prefix + "seed" + std::to_string(h.x_seed) + ".dat";
    }
    std::vector<FragmentResult> seen;
    r.seeds.push_back(run(host, p, values, stamps, h, &seen));
    if (i == 0) {
      first_seen = std::move(seen);
    } else if (seen != first_seen) {
      r.seeds_agree = false;
    }
  }
  if (!r.clean() && !o.wave_path.empty()) {
    // The same run again, with a waveform around the first mismatch.
    const SeedResult& bad = r.seeds.front();
    Cycle at = bad.harness.cycles;
    if (!bad.board.first.empty()) {
      const Mismatch& m = bad.board.first.front();
      at = m.fragment >= 0 ? std::min(m.expected.sink, m.actual.sink) : m.actual.sink;
    }
    if (!bad.board.first_stage.empty()) {
      // A stage's accept goes wrong before any sink cycle does.
      const StageMismatch& m = bad.board.first_stage.front();
      const Cycle stage_at = m.expected < 0   ? m.actual
                             : m.actual < 0   ? m.expected
                                              : std::min(m.expected, m.actual);
      at = std::min(at, stage_at);
    }
    HarnessOptions h;
    h.x_seed = bad.x_seed;
    h.reset_at = o.reset_at;
    h.trace.path = o.wave_path;
    h.trace.first = static_cast<std::uint64_t>(std::max<Cycle>(0, at - o.wave_margin));
    h.trace.last = static_cast<std::uint64_t>(at + o.wave_margin);
    run(host, p, values, stamps, h, nullptr);
    r.waveform = o.wave_path;
  }
  return r;
}

}  // namespace bm::tb
