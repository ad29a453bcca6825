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
  ScoreboardReport r = report_;
  for (std::size_t p = 0; p < pipes_.size(); ++p) {
    r.lost += static_cast<std::int64_t>(pipes_[p].fragments.size() - next_[p]);
  }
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

}  // namespace bm::tb
