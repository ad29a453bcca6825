#pragma once
// The timing of one pipe's configuration port (TIMING.md section 10), in plain
// C++ so that the TLM source and the RTL harness evaluate the same rule.
//
// A state change i (ahead of draw i + 1) is W writes, one per cycle, the last
// one COMMIT. Its first write is taken on
//   w0[i] = max(free, ready[i])
// where `free` is the cycle after the pipe's last fragment entered L2 (or
// after the previous change's COMMIT), and ready[i] is the cycle after the
// last power-table read (a[A3] + kStateReadOffset) of every earlier fragment
// in this pipe that uses the buffer change i writes: with one buffer, every
// earlier fragment (the pipe drains); with two, those of draws i - 1, i - 3,
// ... (buffer (i + 1) mod 2; draw d uses buffer d mod 2). COMMIT is taken on
// w0[i] + W - 1, and the draw's fragments (and triangles) are offered no
// earlier than the cycle after it.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bm/model/pipe_state.hpp"
#include "bm/tlm/stage_timer.hpp"

namespace bm::tlm {

using model::kStateReadOffset;

struct StatePortStats {
  std::int64_t changes = 0;
  std::int64_t writes = 0;
  std::int64_t wait_cycles = 0;  // sum of w0[i] - free: the port waiting for the drain
};

class StatePortTimer {
 public:
  explicit StatePortTimer(int buffers) : buffers_(buffers) {}

  // Fragment of `draw` entered L2 on l2_accept and A3 on a3_accept.
  void fragment(std::size_t draw, Cycle l2_accept, Cycle a3_accept) {
    Cycle& r = last_read_[buffer_of(draw)];
    r = std::max(r, a3_accept + kStateReadOffset);
    free_ = std::max(free_, l2_accept + 1);
  }

  // Change `change` (0-based: the writes ahead of draw change + 1) of
  // `writes` beats; returns its COMMIT cycle.
  Cycle change(std::size_t change, std::int64_t writes) {
    const Cycle ready = last_read_[buffer_of(change + 1)] + 1;
    const Cycle first = std::max(free_, ready);
    const Cycle commit = first + writes - 1;
    stats_.changes += 1;
    stats_.writes += writes;
    stats_.wait_cycles += first - free_;
    free_ = commit + 1;
    return commit;
  }

  const StatePortStats& stats() const { return stats_; }

 private:
  std::size_t buffer_of(std::size_t draw) const { return buffers_ == 1 ? 0 : draw % 2; }

  int buffers_;
  Cycle last_read_[2] = {-1, -1};
  Cycle free_ = 0;
  StatePortStats stats_;
};

}  // namespace bm::tlm
