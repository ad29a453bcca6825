#include "bm/tb/scoreboard.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace bm::tb {

Scoreboard::Scoreboard(std::vector<FragmentResult> values, std::vector<tlm::Cycle> cycles,
                       const model::HostStream& host, const model::Params& p, std::size_t keep)
    : values_(std::move(values)), cycles_(std::move(cycles)), keep_(keep) {
  for (int i = 0; i < p.microarchitecture.pipes; ++i) pipes_.push_back(pipe_stimulus(host, p, i));
  next_.assign(pipes_.size(), 0);
  if (values_.size() != cycles_.size()) {
    throw std::invalid_argument("scoreboard: values and cycles of different frames");
  }
  for (std::size_t i = 0; i < values_.size(); ++i) values_[i].sink = cycles_[i];
}

void Scoreboard::observe(int pipe, const FragmentResult& actual) {
  const auto p = static_cast<std::size_t>(pipe);
  const PipeStimulus& s = pipes_.at(p);
  if (next_[p] >= s.fragments.size()) {
    ++report_.extra;
    if (report_.first.size() < keep_) {
      report_.first.push_back({-1, pipe, true, true, FragmentResult{}, actual});
    }
    return;
  }
  const std::int64_t k = s.fragments[next_[p]++];
  const FragmentResult& expected = values_[static_cast<std::size_t>(k)];
  ++report_.compared;
  const bool value = expected.code != actual.code || expected.flags != actual.flags ||
                     expected.x != actual.x || expected.y != actual.y;
  const bool cycle = expected.sink != actual.sink;
  report_.value_mismatches += value ? 1 : 0;
  report_.cycle_mismatches += cycle ? 1 : 0;
  if ((value || cycle) && report_.first.size() < keep_) {
    report_.first.push_back({k, pipe, value, cycle, expected, actual});
  }
}

const char* stage_name(Stage s) {
  static const char* names[kComparedStages] = {"l1", "l2", "a1", "a2", "a3"};
  return names[static_cast<int>(s)];
}

void Scoreboard::set_stage_stamps(const std::vector<tlm::StageStamps>& stamps) {
  if (stamps.size() != values_.size()) {
    throw std::invalid_argument("scoreboard: stage stamps of another frame");
  }
  report_.stages_compared = true;
  stages_.assign(pipes_.size(), {});
  for (std::size_t p = 0; p < pipes_.size(); ++p) {
    for (const std::int64_t k : pipes_[p].fragments) {
      const tlm::StageStamps& t = stamps[static_cast<std::size_t>(k)];
      const tlm::Cycle at[kComparedStages] = {t.l1, t.l2, t.a1, t.a2, t.a3};
      for (int s = 0; s < kComparedStages; ++s) {
        if (s == 0 && t.l1 < 0) continue;  // not the first of its triangle in this pipe
        stages_[p][static_cast<std::size_t>(s)].cycles.push_back(at[s]);
        stages_[p][static_cast<std::size_t>(s)].fragments.push_back(k);
      }
    }
  }
}

void Scoreboard::stage_mismatch(const StageMismatch& m) {
  ++report_.stage_mismatches[static_cast<std::size_t>(m.stage)];
  for (const StageMismatch& f : report_.first_stage) {
    if (f.stage == m.stage) return;  // the earliest of each stage is kept
  }
  report_.first_stage.push_back(m);
}

void Scoreboard::observe_accept(int pipe, Stage stage, tlm::Cycle cycle) {
  if (stages_.empty()) return;
  Expected& e = stages_.at(static_cast<std::size_t>(pipe))[static_cast<std::size_t>(stage)];
  ++report_.stage_accepts_compared;
  const std::size_t n = e.next++;
  if (n >= e.cycles.size()) {
    stage_mismatch({stage, pipe, static_cast<std::int64_t>(n), -1, -1, cycle});
  } else if (e.cycles[n] != cycle) {
    stage_mismatch({stage, pipe, static_cast<std::int64_t>(n), e.fragments[n], e.cycles[n], cycle});
  }
}

bool Scoreboard::pipe_done(int pipe) const {
  const auto p = static_cast<std::size_t>(pipe);
  return next_[p] >= pipes_[p].fragments.size();
}

bool Scoreboard::done() const {
  for (std::size_t p = 0; p < pipes_.size(); ++p) {
    if (!pipe_done(static_cast<int>(p))) return false;
  }
  return true;
}

ScoreboardReport Scoreboard::finish() {
  // Accepts the model has and the RTL never made.
  for (std::size_t p = 0; p < stages_.size(); ++p) {
    for (int s = 0; s < kComparedStages; ++s) {
      Expected& e = stages_[p][static_cast<std::size_t>(s)];
      if (e.next < e.cycles.size()) {
        stage_mismatch({static_cast<Stage>(s), static_cast<int>(p),
                        static_cast<std::int64_t>(e.next), e.fragments[e.next], e.cycles[e.next],
                        -1});
        report_.stage_mismatches[static_cast<std::size_t>(s)] +=
            static_cast<std::int64_t>(e.cycles.size() - e.next) - 1;
        e.next = e.cycles.size();
      }
    }
  }
  ScoreboardReport r = report_;
  for (std::size_t p = 0; p < pipes_.size(); ++p) {
    r.lost += static_cast<std::int64_t>(pipes_[p].fragments.size() - next_[p]);
  }
  std::stable_sort(r.first_stage.begin(), r.first_stage.end(),
                   [](const StageMismatch& a, const StageMismatch& b) {
                     const auto at = [](const StageMismatch& m) {
                       return m.expected < 0 ? m.actual
                              : m.actual < 0 ? m.expected
                                             : std::min(m.expected, m.actual);
                     };
                     return at(a) < at(b);
                   });
  return r;
}

std::string describe(const Mismatch& m) {
  std::ostringstream o;
  if (m.fragment < 0) {
    o << "pipe " << m.pipe << ": an extra fragment (pixel " << m.actual.x << "," << m.actual.y
      << ", code " << m.actual.code << ") at cycle " << m.actual.sink;
    return o.str();
  }
  o << "fragment " << m.fragment << " (pipe " << m.pipe << ", pixel " << m.expected.x << ","
    << m.expected.y << "): model code " << m.expected.code << " flags " << m.expected.flags
    << " at cycle " << m.expected.sink << "; RTL code " << m.actual.code << " flags "
    << m.actual.flags << " pixel " << m.actual.x << "," << m.actual.y << " at cycle "
    << m.actual.sink << (m.value ? " [value]" : "") << (m.cycle ? " [cycle]" : "");
  return o.str();
}

std::string describe(const StageMismatch& m) {
  std::ostringstream o;
  o << "stage " << stage_name(m.stage) << ", pipe " << m.pipe << ", accept " << m.item;
  if (m.fragment >= 0) o << " (fragment " << m.fragment << ")";
  o << ": TLM ";
  if (m.expected >= 0) {
    o << "cycle " << m.expected;
  } else {
    o << "none";
  }
  o << ", RTL ";
  if (m.actual >= 0) {
    o << "cycle " << m.actual;
  } else {
    o << "none";
  }
  return o.str();
}

}  // namespace bm::tb
