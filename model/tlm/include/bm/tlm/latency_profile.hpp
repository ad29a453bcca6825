#pragma once
// How long a fragment spends in its pipe: its latency from L2's accept (the
// fragment entering the pipe) to the sink's (the stamps' l2 and sink,
// TIMING.md section 2), over the frame as mean, percentiles and a histogram,
// and, when asked, per pixel (the largest latency of the fragments drawn
// there) for the heat map of slow screen regions. The wait before L2, in the
// rasterizer's queue, is left out: whenever the pipe is slower than the
// source it grows along the frame, whatever the pixel. Fed a
// fragment at a time as the fragments leave their pipes
// (SimulationOptions::on_fragment), in any order; holds the distinct
// latencies seen (a few thousand) and the pixel grid only when asked.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "bm/golden/grid.hpp"
#include "bm/tlm/token.hpp"

namespace bm::tlm {

struct LatencyBin {
  Cycle from = 0;  // latencies from .. to, both included
  Cycle to = 0;
  std::int64_t fragments = 0;
};

struct LatencyProfile {
  std::int64_t fragments = 0;
  double mean = 0.0;
  Cycle min = 0;
  Cycle p50 = 0;  // the smallest latency at least half the fragments do not exceed
  Cycle p99 = 0;
  Cycle max = 0;
  std::vector<LatencyBin> histogram;  // equal widths from min to max, every fragment in one
  // Per pixel, the largest latency of its fragments; -1 where none was drawn.
  std::optional<golden::Grid<std::int32_t>> pixel_max;
};

class LatencyProfiler {
 public:
  // per_pixel: keep the pixel grid of a width x height frame (4 bytes a pixel).
  LatencyProfiler(int width, int height, bool per_pixel);
  void add(const StageStamps& s, int x, int y);
  // bins: the histogram's bins, at most (fewer when the range is narrower).
  // The pixel grid moves into the profile.
  LatencyProfile finish(int bins = 32);

 private:
  std::map<Cycle, std::int64_t> counts_;
  std::int64_t fragments_ = 0;
  double sum_ = 0.0;
  std::optional<golden::Grid<std::int32_t>> pixel_max_;
};

}  // namespace bm::tlm
