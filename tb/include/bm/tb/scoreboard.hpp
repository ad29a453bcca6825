#pragma once
// The regression's scoreboard: every fragment out of the RTL, pipe by pipe
// and in order, against the datapath's value and the TLM model's sink cycle.
// A fragment lost, duplicated or out of order is a value mismatch of the
// fragments it displaces, and an output beyond a pipe's last fragment is
// counted as extra.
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

struct ScoreboardReport {
  std::int64_t compared = 0;
  std::int64_t value_mismatches = 0;
  std::int64_t cycle_mismatches = 0;
  std::int64_t lost = 0;        // expected, never came out
  std::int64_t extra = 0;       // came out beyond a pipe's fragments
  std::vector<Mismatch> first;  // the first few, in order of sink cycle
  bool clean() const {
    return value_mismatches == 0 && cycle_mismatches == 0 && lost == 0 && extra == 0;
  }
};

class Scoreboard {
 public:
  // Expects the fragments of `host` in the pipes `p` deals them to (the
  // harness feeds the pipes from pipes()); keeps the first `keep` mismatches.
  Scoreboard(std::vector<FragmentResult> values, std::vector<tlm::Cycle> cycles,
             const model::HostStream& host, const model::Params& p, std::size_t keep = 8);
  // A fragment out of pipe `pipe` (its sink field set).
  void observe(int pipe, const FragmentResult& actual);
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
};

// "fragment 12 (pipe 0, pixel 3,4): code 17 flags 0 at cycle 80; RTL: code
// 18 flags 0 at cycle 81"
std::string describe(const Mismatch& m);

}  // namespace bm::tb
