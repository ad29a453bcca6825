#pragma once
// `precision --propose`: the narrowest datapath widths that still meet the
// precision targets on the study's scenes, found by coordinate descent from a
// base parameter set. Each pass takes the width keys in turn and lowers one
// to the smallest value v such that every value from v up to its current
// one meets the targets with the other keys fixed (so a lucky narrow value
// past a failing one is not taken); passes repeat until none changes. The
// result is a parameter set that has been rendered and meets the targets, or
// the base itself when the base misses them (then nothing is proposed).
#include <functional>
#include <string>
#include <vector>

#include "bm/model/precision.hpp"

namespace bm::model {

// The keys the search narrows, in the order it takes them.
const std::vector<std::string>& proposal_width_keys();

struct WidthChange {
  std::string key;
  int from = 0;
  int to = 0;
};

struct WidthProposal {
  bool base_meets_targets = false;
  Params params;                     // the proposal (the base when nothing is proposed)
  PointResult result;                // its evaluation
  PointResult base_result;           // the base's
  std::vector<WidthChange> changes;  // key by key, the final value against the base's
  int evaluations = 0;               // points rendered
  int passes = 0;
};

// Runs n jobs (job(k) for k in [0, n)), possibly in parallel.
using RunJobs = std::function<void(std::size_t n, const std::function<void(std::size_t)>& job)>;

WidthProposal propose_widths(const Params& base, const std::vector<StudyScene>& scenes,
                             const Targets& targets, const Pooling& pooling, const RunJobs& run);

// The integer value of a width key in p, and p with it set (params_json's
// names; throws ParamError for a key that is not an integer width).
int width_value(const Params& p, const std::string& key);
Params with_width(const Params& p, const std::string& key, int value);

}  // namespace bm::model
