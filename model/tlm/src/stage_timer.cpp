#include "bm/tlm/stage_timer.hpp"

#include <algorithm>
#include <stdexcept>

namespace bm::tlm {

void CycleQueue::grow() {
  std::vector<Cycle> bigger(2 * ring_.size());
  for (std::size_t k = 0; k < size_; ++k) bigger[k] = ring_[(head_ + k) & (ring_.size() - 1)];
  ring_.swap(bigger);
  head_ = 0;
}

StageTimer::StageTimer(model::StageTiming timing, bool credits)
    : timing_(timing),
      credits_(credits),
      pops_(static_cast<std::size_t>(timing.fifo_depth)),
      estimated_pops_(credits ? 0 : static_cast<std::size_t>(timing.fifo_depth)) {}

void StageTimer::throw_unpopped() {
  throw std::logic_error("StageTimer: item accepted before the previous was popped");
}

void StageTimer::estimate_pop(Cycle done) {
  // The next stage takes at most one item a cycle, and none before it
  // arrives: p[k] = its accept from max(done[k], p[k-1] + 1).
  const Cycle estimate = next_accept_(std::max(done, last_estimated_pop_ + 1));
  estimated_pops_[arrival_slot_] = estimate;
  arrival_slot_ = next_slot(arrival_slot_);
  last_estimated_pop_ = estimate;
}

void StageTimer::count_arrivals() {
  while (!pending_arrivals_.empty() && popped_ >= counted_) {
    count_arrival(pending_arrivals_.front());
    pending_arrivals_.pop_front();
  }
}

}  // namespace bm::tlm
