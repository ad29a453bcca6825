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

Cycle StageTimer::accept(Cycle in) {
  const std::int64_t k = stats_.items;
  if (credits_ && popped_ != k)
    throw std::logic_error("StageTimer: item accepted before the previous was popped");
  Cycle a = in;
  if (any_) {
    const Cycle by_ii = std::max(last_accept_ + timing_.ii, not_before_);
    if (by_ii > a) {
      stats_.ii_stall += by_ii - a;
      a = by_ii;
    }
  }
  if (credits_ && k >= timing_.fifo_depth) {
    const Cycle by_credit = pops_[accept_slot_] + 1;
    if (by_credit > a) {
      stats_.credit_stall += by_credit - a;
      a = by_credit;
    }
  }
  if (!credits_ && next_accept_ && k >= timing_.fifo_depth) {
    // Loosely timed: the pops are not known yet, so the credit is taken
    // from the next stage's accept as bound_pops_by computes it.
    const Cycle by_estimate = estimated_pops_[accept_slot_] + 1;
    if (by_estimate > a) {
      stats_.credit_stall += by_estimate - a;
      a = by_estimate;
    }
  }
  last_accept_ = a;
  any_ = true;
  accept_slot_ = next_slot(accept_slot_);
  ++stats_.items;
  return a;
}

void StageTimer::arrived(Cycle done) {
  if (!credits_ && next_accept_) {
    // The next stage takes at most one item a cycle, and none before it
    // arrives: p[k] = its accept from max(done[k], p[k-1] + 1).
    const Cycle estimate = next_accept_(std::max(done, last_estimated_pop_ + 1));
    estimated_pops_[arrival_slot_] = estimate;
    arrival_slot_ = next_slot(arrival_slot_);
    last_estimated_pop_ = estimate;
  }
  pending_arrivals_.push_back(done);
  count_arrivals();
}

void StageTimer::popped(Cycle p) {
  pops_[pop_slot_] = p;
  pop_slot_ = next_slot(pop_slot_);
  ++popped_;
  later_pops_.push_back(p);
  count_arrivals();
}

void StageTimer::count_arrivals() {
  // Occupancy (TIMING.md section 3) counts item k on the cycles done[k] <=
  // c <= p[k], so it peaks on a cycle an item arrives: that item and every
  // earlier one not popped before it. An item popped on this very cycle is
  // still in the FIFO; only pops strictly before `done` have left. Item n's
  // count needs the pops of items 0..n-1: in the exact mode they are known
  // when it arrives, loosely timed they come back with the batch.
  while (!pending_arrivals_.empty() && popped_ >= counted_) {
    const Cycle done = pending_arrivals_.front();
    while (gone_ < counted_ && later_pops_.front() < done) {
      later_pops_.pop_front();
      ++gone_;
    }
    stats_.peak_occupancy = std::max(stats_.peak_occupancy, static_cast<int>(counted_ - gone_) + 1);
    pending_arrivals_.pop_front();
    ++counted_;
  }
}

}  // namespace bm::tlm
