#include "bm/tlm/delay_histogram.hpp"

#include <algorithm>
#include <stdexcept>

namespace bm::tlm {

int DelayHistogram::bin_of(Cycle delay) {
  int bin = 0;
  for (Cycle d = delay; d > 0; d >>= 1) ++bin;
  return bin;
}

Cycle DelayHistogram::bin_low(int bin) { return bin == 0 ? 0 : Cycle{1} << (bin - 1); }

Cycle DelayHistogram::bin_high(int bin) { return bin == 0 ? 0 : (Cycle{1} << bin) - 1; }

void DelayHistogram::add(Cycle delay) {
  if (delay < 0) throw std::invalid_argument("DelayHistogram: a negative delay");
  const auto bin = static_cast<std::size_t>(bin_of(delay));
  if (bins_.size() <= bin) bins_.resize(bin + 1, 0);
  ++bins_[bin];
  ++count_;
  total_ += delay;
  max_ = std::max(max_, delay);
}

double DelayHistogram::mean() const {
  return count_ == 0 ? 0.0 : static_cast<double>(total_) / static_cast<double>(count_);
}

DelayHistogram& DelayHistogram::operator+=(const DelayHistogram& other) {
  if (bins_.size() < other.bins_.size()) bins_.resize(other.bins_.size(), 0);
  for (std::size_t i = 0; i < other.bins_.size(); ++i) bins_[i] += other.bins_[i];
  count_ += other.count_;
  total_ += other.total_;
  max_ = std::max(max_, other.max_);
  return *this;
}

}  // namespace bm::tlm
