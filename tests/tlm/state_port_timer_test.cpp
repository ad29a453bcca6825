// The configuration port's timing (TIMING.md section 10), by hand: with one
// buffer a change waits for every earlier fragment's table read, with two
// only for the draw before last.
#include "bm/tlm/state_port_timer.hpp"

#include <gtest/gtest.h>

namespace bm::tlm {
namespace {

TEST(StatePortTimer, OneBufferDrainsThePipe) {
  StatePortTimer t(1);
  t.fragment(0, 10, 50);  // reads the table on 52
  // free = 11, ready = 53: writes on 53..57, COMMIT on 57.
  EXPECT_EQ(t.change(0, 5), 57);
  EXPECT_EQ(t.stats().wait_cycles, 42);
  t.fragment(1, 60, 90);          // read on 92
  EXPECT_EQ(t.change(1, 5), 97);  // free 61, ready 93
  EXPECT_EQ(t.stats().changes, 2);
  EXPECT_EQ(t.stats().writes, 10);
  EXPECT_EQ(t.stats().wait_cycles, 42 + 32);
}

TEST(StatePortTimer, TwoBuffersWaitForTheDrawBeforeLast) {
  StatePortTimer t(2);
  t.fragment(0, 10, 50);
  // Change 0 writes copy 1, which nothing used: it starts on free = 11.
  EXPECT_EQ(t.change(0, 5), 15);
  EXPECT_EQ(t.stats().wait_cycles, 0);
  t.fragment(1, 20, 60);
  // Change 1 writes copy 0, last read by draw 0 on 52: free = 21, ready = 53.
  EXPECT_EQ(t.change(1, 5), 57);
  EXPECT_EQ(t.stats().wait_cycles, 32);
  // Change 2 writes copy 1 again, which draw 1 read on 62: free = 58, ready
  // = 63, COMMIT on 63 + 3 - 1.
  EXPECT_EQ(t.change(2, 3), 65);
}

TEST(StatePortTimer, AnEmptyPipeStartsOnCycleZero) {
  StatePortTimer t(1);
  EXPECT_EQ(t.change(0, 260), 259);
  EXPECT_EQ(t.change(1, 260), 519);
}

}  // namespace
}  // namespace bm::tlm
