// StageTimer alone: the recurrence of TIMING.md section 3,
//   a[k] = max(in[k], a[k-1] + II, p[k-D] + 1),
// with item k in the output FIFO on the cycles a[k] + L <= c <= p[k] (its pop
// cycle included), and the peak occupancy the most items there on one cycle.
#include "bm/tlm/stage_timer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace bm::tlm {
namespace {

// Offers items available at in[k] with pops p[k] = pop(k, done[k]), as a stage
// driver does: accept, report the FIFO arrival, then the pop, item by item.
template <typename Pop>
std::vector<Cycle> run(StageTimer& timer, const std::vector<Cycle>& in, Pop pop) {
  std::vector<Cycle> accepts;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Cycle a = timer.accept(in[k]);
    timer.arrived(timer.done(a));
    timer.popped(pop(k, timer.done(a)));
    accepts.push_back(a);
  }
  return accepts;
}

std::vector<Cycle> iota_cycles(std::size_t n, Cycle first = 0) {
  std::vector<Cycle> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = first + static_cast<Cycle>(k);
  return v;
}

TEST(StageTimer, LoneItem) {
  // L = 4, II = 2, D = 3. A lone item available at 5 is accepted at once
  // (no earlier item, no credit term): a = 5, in the FIFO at 5 + 4 = 9.
  StageTimer t({4, 2, 3}, true);
  const Cycle a = t.accept(5);
  EXPECT_EQ(a, 5);
  EXPECT_EQ(t.done(a), 9);
  t.arrived(t.done(a));
  t.popped(12);
  EXPECT_EQ(t.stats().items, 1);
  EXPECT_EQ(t.stats().ii_stall, 0);
  EXPECT_EQ(t.stats().credit_stall, 0);
  // The one item is in the FIFO from 9 until 12: occupancy 1.
  EXPECT_EQ(t.stats().peak_occupancy, 1);
  EXPECT_EQ(t.timing().latency, 4);
}

TEST(StageTimer, BackToBackAtIiOne) {
  // L = 3, II = 1, D = 4 = L + 1. Items arrive one per cycle, in[k] = k, and
  // the next stage pops each as soon as it is done, p[k] = a[k] + 3.
  // a[k] = max(k, a[k-1] + 1, p[k-4] + 1) = max(k, k, (k - 4) + 3 + 1) = k:
  // D = L + 1 is exactly enough for one item per cycle, no stall.
  StageTimer t({3, 1, 4}, true);
  const auto a = run(t, iota_cycles(20), [](std::size_t, Cycle done) { return done; });
  EXPECT_EQ(a, iota_cycles(20));
  EXPECT_EQ(t.stats().items, 20);
  EXPECT_EQ(t.stats().ii_stall, 0);
  EXPECT_EQ(t.stats().credit_stall, 0);
  // Each item is in the FIFO on one cycle only, k + 3, the cycle it arrives
  // and is popped; item k - 1 was there on k + 2: one item at a time.
  EXPECT_EQ(t.stats().peak_occupancy, 1);
}

TEST(StageTimer, AllAvailableAtOnceAtIiOne) {
  // Ten items all available at cycle 0, II = 1: a[k] = k, and item k was held
  // k cycles by the initiation interval: 0 + 1 + ... + 9 = 45.
  StageTimer t({2, 1, 3}, true);
  const auto a = run(t, std::vector<Cycle>(10, 0), [](std::size_t, Cycle done) { return done; });
  EXPECT_EQ(a, iota_cycles(10));
  EXPECT_EQ(t.stats().ii_stall, 45);
  EXPECT_EQ(t.stats().credit_stall, 0);
}

TEST(StageTimer, BackToBackAtIiThree) {
  // L = 2, II = 3, D = 3. Items arrive one per cycle, in[k] = k, popped when
  // done. a[k] = max(k, a[k-1] + 3, p[k-3] + 1) = 3k (the credit term is
  // 3(k-3) + 2 + 1 = 3k - 6). Item k waits 3k - k = 2k cycles for the
  // interval: 2 (0 + 1 + ... + 9) = 90 over ten items.
  StageTimer t({2, 3, 3}, true);
  const auto a = run(t, iota_cycles(10), [](std::size_t, Cycle done) { return done; });
  std::vector<Cycle> expected;
  for (Cycle k = 0; k < 10; ++k) expected.push_back(3 * k);
  EXPECT_EQ(a, expected);
  EXPECT_EQ(t.stats().ii_stall, 90);
  EXPECT_EQ(t.stats().credit_stall, 0);
  EXPECT_EQ(t.stats().peak_occupancy, 1);
}

TEST(StageTimer, CreditStallWhenPopsAreLate) {
  // L = 2, II = 1, D = 2, in[k] = k; the next stage pops one item every three
  // cycles from cycle 10: p[k] = 10 + 3k (never before done[k] = a[k] + 2).
  //   a[0] = 0, a[1] = 1                      (two credits)
  //   a[2] = max(2, 2, p[0] + 1 = 11) = 11    ii 0, credit 11 - 2 = 9
  //   a[3] = max(3, 12, p[1] + 1 = 14) = 14   ii 12 - 3 = 9, credit 2
  //   a[4] = max(4, 15, p[2] + 1 = 17) = 17   ii 15 - 4 = 11, credit 2
  //   a[5] = max(5, 18, p[3] + 1 = 20) = 20   ii 18 - 5 = 13, credit 2
  // ii stall 9 + 11 + 13 = 33, credit stall 9 + 2 + 2 + 2 = 15; together
  // they are the sum of a[k] - in[k] = 0 + 0 + 9 + 11 + 13 + 15 = 48.
  StageTimer t({2, 1, 2}, true);
  const auto a =
      run(t, iota_cycles(6), [](std::size_t k, Cycle) { return 10 + 3 * static_cast<Cycle>(k); });
  EXPECT_EQ(a, (std::vector<Cycle>{0, 1, 11, 14, 17, 20}));
  EXPECT_EQ(t.stats().ii_stall, 33);
  EXPECT_EQ(t.stats().credit_stall, 15);
  // Done at 2, 3, 13, 16, 19, 22; popped at 10, 13, 16, 19, 22, 25. On cycle
  // 3 items 0 (2..10) and 1 (3..13) are there: the FIFO is full, two items.
  // Later each arrival coincides with the previous item's pop, which still
  // counts on its pop cycle: two again (item 1 and 2 on 13, ...), never more.
  EXPECT_EQ(t.stats().peak_occupancy, 2);
}

TEST(StageTimer, PeakOccupancyReachesDepth) {
  // L = 1, II = 1, D = 4, in[k] = k, pops p[k] = 20 + k. Items 0..3 are
  // accepted at 0..3 and arrive at 1..4; item 4 waits for p[0] + 1 = 21.
  // When item 3 arrives (4), items 0..2 are still there (popped 20, 21, 22):
  // four items, the whole FIFO. Items 4..7 are accepted at 21..24 (credits of
  // items 0..3, popped at 20..23) and arrive at 22..25, when each finds the
  // two before it (on 22: item 2, popped that cycle, and item 3, popped on
  // 23): three. The peak is four.
  StageTimer t({1, 1, 4}, true);
  const auto a =
      run(t, iota_cycles(8), [](std::size_t k, Cycle) { return 20 + static_cast<Cycle>(k); });
  EXPECT_EQ(a, (std::vector<Cycle>{0, 1, 2, 3, 21, 22, 23, 24}));
  EXPECT_EQ(t.stats().peak_occupancy, 4);
  // Item 4: in 4, by II 4, by credit 21: 17 credit cycles; items 5..7 are
  // held by the interval to 22..24 (from 5..7: 17 each) and not beyond.
  EXPECT_EQ(t.stats().credit_stall, 17);
  EXPECT_EQ(t.stats().ii_stall, 3 * 17);
}

TEST(StageTimer, ItemsPoppedOnArrivalOccupyOneEntry) {
  // L = 1, II = 1, D = 2, in[k] = k, the next stage accepting each item on
  // the cycle it arrives: p[k] = a[k] + 1. a[k] = max(k, a[k-1] + 1, p[k-2] +
  // 1 = a[k-2] + 2) = k, so item k is in the FIFO on cycle k + 1 alone (from
  // a + L = k + 1 to p = k + 1): occupancy 1 on every cycle from 1 on.
  StageTimer t({1, 1, 2}, true);
  const auto a = run(t, iota_cycles(10), [](std::size_t, Cycle done) { return done; });
  EXPECT_EQ(a, iota_cycles(10));
  EXPECT_EQ(t.stats().credit_stall, 0);
  EXPECT_EQ(t.stats().peak_occupancy, 1);
}

TEST(StageTimer, ItemPoppedOnAnArrivalCycleStillCounts) {
  // L = 1, II = 1, D = 2, in[k] = k, the next stage accepting one item every
  // other cycle: p[k] = 1 + 2k (never before done[k] = a[k] + 1).
  //   a[0] = 0                                 done 1, popped 1
  //   a[1] = max(1, 1) = 1                     done 2, popped 3
  //   a[2] = max(2, 2, p[0] + 1 = 2) = 2       done 3, popped 5
  //   a[3] = max(3, 3, p[1] + 1 = 4) = 4       done 5, popped 7   credit 1
  //   a[4] = max(4, 5, p[2] + 1 = 6) = 6       done 7, popped 9   ii 1, credit 1
  //   a[5] = max(5, 7, p[3] + 1 = 8) = 8       done 9, popped 11  ii 2, credit 1
  // Item k is in the FIFO on done[k] <= c <= p[k]: item 1 on 2..3, item 2 on
  // 3..5, item 3 on 5..7, item 4 on 7..9, item 5 on 9..11. On cycle 3 items 1
  // and 2 are both there (item 1 leaves at the edge that ends cycle 3), on 5
  // items 2 and 3, and so on: peak 2. Not counting an item on its pop cycle
  // would give 1.
  StageTimer t({1, 1, 2}, true);
  const auto a =
      run(t, iota_cycles(6), [](std::size_t k, Cycle) { return 1 + 2 * static_cast<Cycle>(k); });
  EXPECT_EQ(a, (std::vector<Cycle>{0, 1, 2, 4, 6, 8}));
  EXPECT_EQ(t.stats().ii_stall, 3);
  EXPECT_EQ(t.stats().credit_stall, 3);
  EXPECT_EQ(t.stats().peak_occupancy, 2);
}

TEST(StageTimer, ArrivalOnTheLastItemsPopCycle) {
  // L = 1, D = 2: item 0 accepted at 0 (done 1) is popped late, on 5; item 1,
  // available at 4, is accepted at once (k < D, no credit term), arrives on 5
  // and is popped on 5. Cycle 5 holds both: peak 2.
  StageTimer t({1, 1, 2}, true);
  EXPECT_EQ(t.accept(0), 0);
  t.arrived(1);
  t.popped(5);
  EXPECT_EQ(t.accept(4), 4);
  t.arrived(5);
  t.popped(5);
  EXPECT_EQ(t.stats().peak_occupancy, 2);
}

TEST(StageTimer, LooseIgnoresPops) {
  // The late pops of CreditStallWhenPopsAreLate, without credits: only the
  // input and the interval count, a[k] = k.
  StageTimer t({2, 1, 2}, false);
  const auto a =
      run(t, iota_cycles(6), [](std::size_t k, Cycle) { return 10 + 3 * static_cast<Cycle>(k); });
  EXPECT_EQ(a, iota_cycles(6));
  EXPECT_EQ(t.stats().credit_stall, 0);
  EXPECT_EQ(t.stats().ii_stall, 0);
}

TEST(StageTimer, LooseAcceptsBeforeAnyPop) {
  // Loosely timed, a batch is accepted before any of it is popped (the pops
  // come back with the transaction): no pop is needed, and the interval
  // still holds, a[k] = 2k at II = 2 for items all available at 0.
  StageTimer t({3, 2, 1}, false);
  for (Cycle k = 0; k < 5; ++k) EXPECT_EQ(t.accept(0), 2 * k);
  for (Cycle k = 0; k < 5; ++k) t.popped(100 + k);
  EXPECT_EQ(t.accept(0), 10);
}

TEST(StageTimer, LoosePeakCountsOnceThePopsComeBack) {
  // Loosely timed, a batch of five is accepted and arrives before any pop is
  // known: L = 1, in[k] = k, so a[k] = k and item k arrives on k + 1; the
  // pops come back afterwards, p[k] = 3 + 2k. Item k is in the FIFO on k + 1
  // <= c <= 3 + 2k: on cycle 5 items 1 (2..5), 2 (3..7), 3 (4..9) and 4
  // (5..11), item 0 having left after 3: four, the peak (cycle 4 has items
  // 1..3, later cycles lose one item every two cycles).
  StageTimer t({1, 1, 2}, false);
  for (Cycle k = 0; k < 5; ++k) {
    const Cycle a = t.accept(k);
    ASSERT_EQ(a, k);
    t.arrived(t.done(a));
  }
  for (Cycle k = 0; k < 5; ++k) t.popped(3 + 2 * k);
  EXPECT_EQ(t.stats().peak_occupancy, 4);
}

TEST(StageTimer, ExactRefusesAnAcceptBeforeThePreviousPop) {
  // With credits, item k's credit term needs p[k - D]; the caller must
  // report every pop before the next accept.
  StageTimer t({3, 1, 4}, true);
  t.accept(0);
  EXPECT_THROW(t.accept(1), std::logic_error);
}

TEST(StageTimer, ExactBatchesAcceptUpToTheirSizeBeforeThePops) {
  // L = 1, II = 1, D = 2, batches of 2, items in[k] = k. Items 0 and 1 are
  // accepted on 0 and 1 before either pop is known; their pops (5 and 6) come
  // back later (ExactBatchesGiveTheStampsOfOneItemAtATime); a third item
  // before them is refused.
  StageTimer batched({1, 1, 2}, true, 2);
  EXPECT_EQ(batched.accept(0), 0);
  batched.arrived(1);
  EXPECT_EQ(batched.accept(1), 1);
  batched.arrived(2);
  EXPECT_THROW(batched.accept(2), std::logic_error);
}

TEST(StageTimer, ExactBatchesGiveTheStampsOfOneItemAtATime) {
  // The same items with pops 5, 6, 9, 10, in batches of 2 and one at a time:
  // a[2] = max(2, 2, p[0] + 1 = 6) = 6 and a[3] = max(3, 7, p[1] + 1 = 7) = 7
  // both ways. Cycle 2 holds items 0 and 1: peak 2.
  StageTimer batched({1, 1, 2}, true, 2);
  StageTimer single({1, 1, 2}, true);
  const Cycle pops[] = {5, 6, 9, 10};
  Cycle a[4];
  for (int k = 0; k < 4; ++k) {
    a[k] = single.accept(k);
    single.arrived(single.done(a[k]));
    single.popped(pops[k]);
  }
  EXPECT_EQ(a[2], 6);
  EXPECT_EQ(a[3], 7);
  for (int first = 0; first < 4; first += 2) {
    for (int k = first; k < first + 2; ++k) {
      EXPECT_EQ(batched.accept(k), a[k]) << k;
      batched.arrived(batched.done(a[k]));
    }
    for (int k = first; k < first + 2; ++k) batched.popped(pops[k]);
  }
  EXPECT_EQ(batched.stats().credit_stall, single.stats().credit_stall);
  EXPECT_EQ(batched.stats().ii_stall, single.stats().ii_stall);
  EXPECT_EQ(batched.stats().peak_occupancy, 2);
  EXPECT_EQ(single.stats().peak_occupancy, 2);
}

TEST(StageTimer, AnExactBatchDeeperThanTheFifoIsRefused) {
  EXPECT_THROW(StageTimer({3, 1, 4}, true, 5), std::invalid_argument);
  EXPECT_THROW(StageTimer({3, 1, 4}, true, 0), std::invalid_argument);
  EXPECT_NO_THROW(StageTimer({3, 1, 4}, false, 256));  // loosely timed: no credits
}

}  // namespace
}  // namespace bm::tlm
