#include "bm/tb/pipe_stimulus.hpp"

#include "bm/tlm/source_module.hpp"

namespace bm::tb {

PipeStimulus pipe_stimulus(const model::HostStream& host, const model::Params& p, int pipe) {
  PipeStimulus s;
  s.pipe = pipe;
  const auto pipes = static_cast<std::size_t>(p.microarchitecture.pipes);
  for (std::size_t k = static_cast<std::size_t>(pipe); k < host.fragments.size(); k += pipes) {
    s.fragments.push_back(static_cast<std::int64_t>(k));
  }
  s.offers = tlm::offer_cycles(p.microarchitecture, pipe, s.fragments.size());
  s.last.assign(s.fragments.size(), false);
  s.draw.assign(s.fragments.size(), 0);
  std::size_t changes = 0;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    while (changes < host.changes.size() &&
           host.changes[changes].first_fragment <= static_cast<std::size_t>(s.fragments[i])) {
      ++changes;
    }
    s.draw[i] = changes;
  }
  int previous = -1;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const int t = host.fragments[static_cast<std::size_t>(s.fragments[i])].triangle;
    if (t != previous) {
      if (i > 0) s.last[i - 1] = true;
      s.triangles.push_back({t, i});
      previous = t;
    }
  }
  if (!s.last.empty()) s.last.back() = true;
  return s;
}

}  // namespace bm::tb
