#pragma once
// The RTL regression of one frame: the Verilated pipeline (one of the builds
// compiled into this program, each for one parameter set) against the
// datapath's values and the TLM model's cycles, for several X seeds, with a
// waveform around the first mismatch.
#include <cstdint>
#include <string>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tb/pipeline_harness.hpp"
#include "bm/tb/scoreboard.hpp"

namespace bm::tb {

// A Verilated bm_top and the parameter set it was built for. The widths,
// latencies, depths, pipes and renormalization are fixed in the hardware;
// the memory model, the source and sink patterns and the seed are the
// harness's, so they may differ per run.
struct RtlBuild {
  std::string name;
  model::Params params;
  double shininess =
      32.0;  // the power table's content at power-on (the harness writes each frame's)
  std::string table_dir;
  bool coverage = false;  // verilated with line and toggle coverage
};

const std::vector<RtlBuild>& rtl_builds();

// The build whose hardware is `p`'s (its coverage build when `coverage`);
// nullptr, and the reason in `why`, when there is none.
const RtlBuild* find_rtl_build(const model::Params& p, std::string& why, bool coverage = false);

struct RegressionOptions {
  std::vector<std::uint32_t> x_seeds{1};
  Cycle reset_at = -1;      // reset mid-stream on this cycle, then the whole frame
  std::string wave_path;    // on a mismatch, an FST of the cycles around it
  Cycle wave_margin = 100;  // cycles either side of the first mismatch
  // A coverage build writes each seed's points to <prefix>seed<N>.dat.
  std::string coverage_prefix;
};

struct SeedResult {
  std::uint32_t x_seed = 0;
  ScoreboardReport board;
  HarnessResult harness;
  double wall_seconds = 0.0;
};

struct RegressionResult {
  std::vector<SeedResult> seeds;
  bool seeds_agree = true;  // every seed gave the same fragments at the same cycles
  std::string waveform;     // written, on a mismatch
  std::int64_t fragments = 0;
  bool clean() const;
};

RegressionResult run_regression(const RtlBuild& build, const model::HostStream& host,
                                const model::Params& p, const RegressionOptions& o);

}  // namespace bm::tb
