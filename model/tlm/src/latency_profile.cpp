#include "bm/tlm/latency_profile.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace bm::tlm {

LatencyProfiler::LatencyProfiler(int width, int height, bool per_pixel) {
  if (per_pixel) pixel_max_.emplace(width, height, -1);
}

void LatencyProfiler::add(const StageStamps& s, int x, int y) {
  const Cycle latency = s.sink - s.l2;
  ++counts_[latency];
  ++fragments_;
  sum_ += static_cast<double>(latency);
  if (pixel_max_ && x >= 0 && y >= 0 && x < pixel_max_->width && y < pixel_max_->height) {
    std::int32_t& at = pixel_max_->at(x, y);
    const auto clipped = static_cast<std::int32_t>(
        std::min<Cycle>(latency, std::numeric_limits<std::int32_t>::max()));
    at = std::max(at, clipped);
  }
}

LatencyProfile LatencyProfiler::finish(int bins) {
  LatencyProfile p;
  p.pixel_max = std::move(pixel_max_);
  pixel_max_.reset();
  p.fragments = fragments_;
  if (fragments_ == 0) return p;
  p.mean = sum_ / static_cast<double>(fragments_);
  p.min = counts_.begin()->first;
  p.max = counts_.rbegin()->first;
  // The percentiles: the smallest latency with at least q of the fragments
  // at or below it.
  const auto percentile = [&](double q) {
    const auto need = static_cast<std::int64_t>(q * static_cast<double>(fragments_) + 0.999999);
    std::int64_t seen = 0;
    for (const auto& [latency, n] : counts_) {
      seen += n;
      if (seen >= std::max<std::int64_t>(need, 1)) return latency;
    }
    return p.max;
  };
  p.p50 = percentile(0.5);
  p.p99 = percentile(0.99);
  const Cycle span = p.max - p.min + 1;
  const Cycle width = (span + bins - 1) / std::max(bins, 1);
  for (Cycle from = p.min; from <= p.max; from += width) {
    p.histogram.push_back({from, std::min(from + width - 1, p.max), 0});
  }
  for (const auto& [latency, n] : counts_) {
    p.histogram[static_cast<std::size_t>((latency - p.min) / width)].fragments += n;
  }
  return p;
}

}  // namespace bm::tlm
