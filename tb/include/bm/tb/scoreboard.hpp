#pragma once
// The regression's scoreboard: every fragment out of the RTL, pipe by pipe
// and in order, against the datapath's value and the TLM model's sink cycle;
// and, given the TLM's stage stamps, every accept of every stage (L1's of a
// triangle, L2's to A3's of a fragment) against the stamp, so that a timing
// error shows at the stage that makes it, with or without backpressure.
// A fragment lost, duplicated or out of order is a value mismatch of the
// fragments it displaces, and an output beyond a pipe's last fragment is
// counted as extra.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bm/tb/pipe_stimulus.hpp"
#include "bm/tb/reference.hpp"

namespace bm::tb {

struct Mismatch {
  std::int64_t fragment = 0;  // frame index
  int pipe = 0;
  bool value = false;  // code, pixel or flags differ
  bool cycle = false;  // sink cycle differs
  FragmentResult expected;
  FragmentResult actual;
};

// The stages whose accepts are compared (bm_pipe accept_o bits 0 to 4; the
// sink's is the fragment's own cycle above).
enum class Stage { kL1, kL2, kA1, kA2, kA3 };
inline constexpr int kComparedStages = 5;
const char* stage_name(Stage s);

struct StageMismatch {
  Stage stage = Stage::kL1;
  int pipe = 0;
  std::int64_t item = 0;      // the pipe's n-th accept of the stage
  std::int64_t fragment = 0;  // its fragment (frame index; L1: the triangle's first), or -1
  tlm::Cycle expected = -1;   // the TLM's stamp; -1: the model has no such accept
  tlm::Cycle actual = -1;     // the RTL's accept cycle; -1: it never came
};

struct ScoreboardReport {
  std::int64_t compared = 0;
  std::int64_t value_mismatches = 0;
  std::int64_t cycle_mismatches = 0;
  std::int64_t lost = 0;        // expected, never came out
  std::int64_t extra = 0;       // came out beyond a pipe's fragments
  std::vector<Mismatch> first;  // the first few, in order of sink cycle
  // Stage accepts against the stamps (with set_stage_stamps): mismatching
  // accepts per stage, and the earliest mismatch of each stage that has one,
  // earliest first.
  bool stages_compared = false;
  std::array<std::int64_t, kComparedStages> stage_mismatches{};
  std::vector<StageMismatch> first_stage;
  std::int64_t stage_accepts_compared = 0;
  bool clean() const {
    std::int64_t stage = 0;
    for (std::int64_t n : stage_mismatches) stage += n;
    return value_mismatches == 0 && cycle_mismatches == 0 && lost == 0 && extra == 0 &&
           stage == 0;
  }
};

class Scoreboard {
 public:
  // Expects the fragments of `host` in the pipes `p` deals them to (the
  // harness feeds the pipes from pipes()); keeps the first `keep` mismatches.
  Scoreboard(std::vector<FragmentResult> values, std::vector<tlm::Cycle> cycles,
             const model::HostStream& host, const model::Params& p, std::size_t keep = 8);
  // Compare every stage's accepts too: `stamps` per fragment, frame order.
  void set_stage_stamps(const std::vector<tlm::StageStamps>& stamps);
  // A fragment out of pipe `pipe` (its sink field set).
  void observe(int pipe, const FragmentResult& actual);
  // Stage `stage` of pipe `pipe` accepted an item on cycle `cycle`.
  void observe_accept(int pipe, Stage stage, tlm::Cycle cycle);
  // Counts what never came out.
  ScoreboardReport finish();
  // Pipe p has delivered all its fragments.
  bool pipe_done(int pipe) const;
  bool done() const;
  std::int64_t delivered() const { return report_.compared; }
  const std::vector<PipeStimulus>& pipes() const { return pipes_; }

 private:
  std::vector<FragmentResult> values_;
  std::vector<tlm::Cycle> cycles_;
  std::vector<PipeStimulus> pipes_;
  std::vector<std::size_t> next_;
  std::size_t keep_;
  ScoreboardReport report_;
  // Per pipe and stage: the expected accept cycles with their fragments, and
  // how many accepts came.
  struct Expected {
    std::vector<tlm::Cycle> cycles;
    std::vector<std::int64_t> fragments;
    std::size_t next = 0;
  };
  std::vector<std::array<Expected, kComparedStages>> stages_;
  void stage_mismatch(const StageMismatch& m);
};

// "fragment 12 (pipe 0, pixel 3,4): code 17 flags 0 at cycle 80; RTL: code
// 18 flags 0 at cycle 81"
std::string describe(const Mismatch& m);
// "stage a1, pipe 0, accept 12 (fragment 24): TLM cycle 80, RTL cycle 81"
std::string describe(const StageMismatch& m);

}  // namespace bm::tb
