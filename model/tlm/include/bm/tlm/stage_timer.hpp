#pragma once
// The timing recurrence of one fixed-latency stage with an output FIFO and
// credit flow control (TIMING.md section 3):
//   a[k] = max(in[k], a[k-1] + II, p[k-D] + 1)
// Loosely timed the pops come back only with the batch: the FIFO term is
// dropped, unless the next stage's accept can be computed here from the
// arrivals alone (bound_pops_by: A3's pops from the sink's ready pattern,
// A2's from A3's recurrence), and then it is kept exactly.
// Items arrive in order; after item k is accepted the caller reports its FIFO
// arrival and then its pop cycle p[k] (the next stage's accept). With credits
// the caller names how many items it accepts before it reports their pops,
// `batch` (at most D, as the credit term of item k needs p[k-D]): then the
// pops of every item before k-batch+1 must be in before item k is offered
// (with 1, the previous one's). Without credits (loosely timed) a batch of
// any size may be accepted before any of its pops is reported.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "bm/model/params.hpp"

namespace bm::tlm {

using Cycle = std::int64_t;

struct StageStats {
  std::int64_t items = 0;
  Cycle ii_stall = 0;      // cycles the initiation interval held items
  Cycle credit_stall = 0;  // cycles a full FIFO held items beyond that
  int peak_occupancy = 0;  // most items in the FIFO on one cycle, pop cycle included
};

// A first-in first-out queue of cycles on a power-of-two ring that grows when
// full: the timer pushes and pops an entry or two per item, and std::deque
// spends more on its chunk bookkeeping (and an allocation every few dozen
// items) than the recurrence itself costs.
class CycleQueue {
 public:
  bool empty() const { return size_ == 0; }
  Cycle front() const { return ring_[head_]; }
  void pop_front() {
    head_ = (head_ + 1) & (ring_.size() - 1);
    --size_;
  }
  void push_back(Cycle c) {
    if (size_ == ring_.size()) grow();
    ring_[(head_ + size_) & (ring_.size() - 1)] = c;
    ++size_;
  }

 private:
  void grow();

  std::vector<Cycle> ring_ = std::vector<Cycle>(16);
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

class StageTimer {
 public:
  // latency is the cycles from accept to the output FIFO; credits = false
  // (the loosely-timed mode) drops the FIFO term but for bound_pops_by.
  // batch: items accepted before their pops come back, with credits
  // (std::invalid_argument beyond the FIFO depth).
  StageTimer(model::StageTiming timing, bool credits, std::int64_t batch = 1);

  // a[k] for an item available at `in`; the caller then reports when the
  // item reaches the FIFO (arrived) and, later, when it leaves (popped).
  // Inline, as arrived and popped: every stage calls them per fragment.
  Cycle accept(Cycle in) {
    const std::int64_t k = stats_.items;
    if (credits_ && popped_ <= k - batch_) throw_unpopped();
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
  // The next item is accepted no earlier than c (counted as II stall): the
  // filtering A2 issues its n requests on n cycles, so it takes the next
  // fragment n cycles after this one.
  void next_not_before(Cycle c) { not_before_ = std::max(not_before_, c); }
  void arrived(Cycle done) {
    if (!credits_ && next_accept_) estimate_pop(done);
    // When every earlier pop is known (the exact mode, one item at a time)
    // the arrival is counted at once; in a batch it waits for the batch to
    // return.
    if (pending_arrivals_.empty() && popped_ >= counted_) {
      count_arrival(done);
    } else {
      pending_arrivals_.push_back(done);
      count_arrivals();
    }
  }
  // Loosely timed: the next stage's accept of an item it could take from
  // `earliest` on, where that is a function of this stage's arrivals alone;
  // the FIFO term then uses it.
  void bound_pops_by(std::function<Cycle(Cycle)> next_accept) {
    next_accept_ = std::move(next_accept);
  }
  void popped(Cycle p) {
    pops_[pop_slot_] = p;
    pop_slot_ = next_slot(pop_slot_);
    ++popped_;
    later_pops_.push_back(p);
    if (!pending_arrivals_.empty()) count_arrivals();
  }

  Cycle done(Cycle accepted) const { return accepted + timing_.latency; }
  const StageStats& stats() const { return stats_; }
  const model::StageTiming& timing() const { return timing_; }

 private:
  // Occupancy (TIMING.md section 3) counts item k on the cycles done[k] <=
  // c <= p[k], so it peaks on a cycle an item arrives: that item and every
  // earlier one not popped before it. An item popped on this very cycle is
  // still in the FIFO; only pops strictly before `done` have left. Item n's
  // count needs the pops of items 0..n-1: one item at a time they are known
  // when it arrives, in a batch they come back with it.
  void count_arrival(Cycle done) {
    while (gone_ < counted_ && later_pops_.front() < done) {
      later_pops_.pop_front();
      ++gone_;
    }
    stats_.peak_occupancy = std::max(stats_.peak_occupancy, static_cast<int>(counted_ - gone_) + 1);
    ++counted_;
  }
  // Counts the pending arrivals whose earlier items' pops are all known
  // (inline: in a batch, every pop calls it).
  void count_arrivals() {
    while (!pending_arrivals_.empty() && popped_ >= counted_) {
      count_arrival(pending_arrivals_.front());
      pending_arrivals_.pop_front();
    }
  }
  // Loosely timed with bound_pops_by: the pop of the item arriving at `done`.
  void estimate_pop(Cycle done);
  [[noreturn]] static void throw_unpopped();
  // The rings' next index: item numbers modulo the FIFO depth, counted up
  // instead of divided (a division per item costs more than the rest).
  std::size_t next_slot(std::size_t slot) const {
    return slot + 1 == static_cast<std::size_t>(timing_.fifo_depth) ? 0 : slot + 1;
  }

  model::StageTiming timing_;
  bool credits_;
  std::int64_t batch_;
  Cycle last_accept_ = 0;
  Cycle not_before_ = 0;
  bool any_ = false;
  // Pop cycles of the last fifo_depth items, a ring indexed by item number.
  std::vector<Cycle> pops_;
  std::int64_t popped_ = 0;
  std::size_t pop_slot_ = 0;     // popped_ modulo the depth
  std::size_t accept_slot_ = 0;  // stats_.items modulo the depth
  // For the peak occupancy: the pops of items gone_ .. popped_ - 1, where
  // items before gone_ had left by the last counted arrival (pops are in
  // order), and the done cycles of arrivals counted_, counted_ + 1, ... not
  // yet counted because an earlier item's pop is still unknown.
  CycleQueue later_pops_;
  std::int64_t gone_ = 0;
  CycleQueue pending_arrivals_;
  // Loosely timed with bound_pops_by: each pop, from the arrivals, in a ring
  // like pops_, for the FIFO term.
  std::vector<Cycle> estimated_pops_;
  Cycle last_estimated_pop_ = -1;
  std::function<Cycle(Cycle)> next_accept_;
  std::size_t arrival_slot_ = 0;  // arrivals counted by next_accept_, modulo the depth
  std::int64_t counted_ = 0;
  StageStats stats_;
};

}  // namespace bm::tlm
