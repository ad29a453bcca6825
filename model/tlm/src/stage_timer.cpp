#include "bm/tlm/stage_timer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bm::tlm {

void CycleQueue::grow() {
  std::vector<Cycle> bigger(2 * ring_.size());
  for (std::size_t k = 0; k < size_; ++k) bigger[k] = ring_[(head_ + k) & (ring_.size() - 1)];
  ring_.swap(bigger);
  head_ = 0;
}

StageTimer::StageTimer(model::StageTiming timing, bool credits, std::int64_t batch)
    : timing_(timing),
      credits_(credits),
      batch_(batch),
      pops_(static_cast<std::size_t>(timing.fifo_depth)),
      estimated_pops_(credits ? 0 : static_cast<std::size_t>(timing.fifo_depth)) {
  if (credits && (batch < 1 || batch > timing.fifo_depth)) {
    throw std::invalid_argument("StageTimer: a batch of " + std::to_string(batch) +
                                " items with a FIFO of " + std::to_string(timing.fifo_depth));
  }
}

void StageTimer::throw_unpopped() {
  throw std::logic_error("StageTimer: item accepted before the pops its batch needs");
}

void StageTimer::estimate_pop(Cycle done) {
  // The next stage takes at most one item a cycle, and none before it
  // arrives: p[k] = its accept from max(done[k], p[k-1] + 1).
  const Cycle estimate = next_accept_(std::max(done, last_estimated_pop_ + 1));
  estimated_pops_[arrival_slot_] = estimate;
  arrival_slot_ = next_slot(arrival_slot_);
  last_estimated_pop_ = estimate;
}

}  // namespace bm::tlm
