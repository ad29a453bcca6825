#pragma once
// What the RTL harness feeds one pipe, from the shared host stream and the
// shared source pattern (TIMING.md sections 1, 2 and 7): the pipe's fragments
// in order with their offer cycles, and its triangles, each sent when the
// pipe receives the triangle's first fragment. The TLM model's source makes
// the same choices (bm::tlm::offer_cycles, a new set-up whenever a
// fragment's triangle differs from the previous fragment's in the pipe), and
// the pipe executes the state changes between its fragments.
#include <cstdint>
#include <vector>

#include "bm/model/host_stream.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tb {

using Cycle = tlm::Cycle;

struct PipeTriangle {
  int triangle = 0;       // index into HostStream::triangles
  std::size_t first = 0;  // position of its first fragment in PipeStimulus::fragments
};

struct PipeStimulus {
  int pipe = 0;
  std::vector<std::int64_t> fragments;  // frame indices, in the pipe's order
  std::vector<Cycle> offers;            // o[k]
  std::vector<bool> last;               // the last fragment of its triangle's run
  // Its draw: the host stream's state changes at or before it (TIMING.md
  // section 10); the pipe executes changes draw[k - 1] .. draw[k] - 1 (from
  // 0 for k = 0) before fragment k.
  std::vector<std::size_t> draw;
  std::vector<PipeTriangle> triangles;
};

PipeStimulus pipe_stimulus(const model::HostStream& host, const model::Params& p, int pipe);

}  // namespace bm::tb
