// bm_fifo against a queue, cycle for cycle, for every verilated (Width,
// Depth) of CMakeLists.txt, including depths that are not powers of two.
// On every cycle, from the state at its start:
//   ready_o = size < Depth, valid_o = size > 0, data_o = the oldest entry,
//   count_o = size;
// a push on cycle c is visible from cycle c + 1 (no fall-through), and a
// push into a full FIFO waits even while a pop happens. The harness also
// checks that ready_o ignores valid_i and valid_o/data_o ignore ready_i.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/tlm/patterns.hpp"
#include "bm_rtl_timing_models.hpp"
#include "stage_harness.hpp"

namespace bm::rtl_timing {
namespace {

struct FifoShape {
  int width;
  int depth;
};

std::string shape_name(const FifoShape& s) {
  return "W" + std::to_string(s.width) + "_D" + std::to_string(s.depth);
}
void PrintTo(const FifoShape& s, std::ostream* os) { *os << shape_name(s); }

#define BM_FIFO_SHAPE(W, D) FifoShape{W, D},
const std::vector<FifoShape> kFifoShapes = {BM_FIFO_SHAPES(BM_FIFO_SHAPE)};
#undef BM_FIFO_SHAPE

std::unique_ptr<StreamPorts> make_fifo(const FifoShape& s, std::uint32_t x_seed) {
#define BM_FIFO_MAKE(W, D)                                                  \
  if (s.width == (W) && s.depth == (D)) {                                   \
    return std::make_unique<VerilatedStream<Vbm_fifo_W##W##_D##D>>(x_seed); \
  }
  BM_FIFO_SHAPES(BM_FIFO_MAKE)
#undef BM_FIFO_MAKE
  throw std::invalid_argument("no verilated bm_fifo for " + shape_name(s));
}

constexpr std::uint32_t kXSeeds[] = {1, 2, 3};

std::uint32_t width_mask(int width) {
  return width >= 32 ? 0xffffffffu : (std::uint32_t{1} << width) - 1;
}

// Replays a record through a queue model: the pushes and pops happened on
// the recorded cycles; were they the only ones allowed, with the right
// occupancy and data?
void check_fifo(const FifoShape& sh, const Stimulus& s, const StreamRecord& r, Mismatches& bad) {
  const std::size_t n = s.available.size();
  if (r.accept.size() != n || r.pop.size() != n) bad.add("items lost or made up");
  std::deque<std::size_t> queue;
  std::size_t next_push = 0, next_pop = 0;
  bool offering = false;
  for (Cycle c = 0; c < r.cycles; ++c) {
    const std::size_t size = queue.size();
    const bool ready_o = size < static_cast<std::size_t>(sh.depth);
    if (r.count[static_cast<std::size_t>(c)] != static_cast<int>(size)) {
      bad.add("cycle " + std::to_string(c) + ": count_o " +
              std::to_string(r.count[static_cast<std::size_t>(c)]) + ", expected " +
              std::to_string(size));
    }
    if (r.valid[static_cast<std::size_t>(c)] != (size > 0)) {
      bad.add("cycle " + std::to_string(c) + ": valid_o wrong");
    }
    if (!offering && next_push < n && s.available[next_push] <= c) offering = true;
    const bool push = offering && ready_o;
    const bool pushed = next_push < r.accept.size() && r.accept[next_push] == c;
    if (push != pushed) bad.add("cycle " + std::to_string(c) + ": push mismatch");
    const bool pop = size > 0 && s.ready(c);
    const bool popped = next_pop < r.pop.size() && r.pop[next_pop] == c;
    if (pop != popped) bad.add("cycle " + std::to_string(c) + ": pop mismatch");
    if (pop) {
      if (r.data[next_pop] != s.tag(queue.front())) {
        bad.add("cycle " + std::to_string(c) + ": data_o " + std::to_string(r.data[next_pop]) +
                ", expected " + std::to_string(s.tag(queue.front())));
      }
      queue.pop_front();
      ++next_pop;
    }
    if (push) {
      queue.push_back(next_push);
      ++next_push;
      offering = false;
    }
  }
}

class Fifo : public ::testing::TestWithParam<FifoShape> {};

TEST_P(Fifo, MatchesAQueueCycleForCycle) {
  const FifoShape& sh = GetParam();
  std::uint64_t salt = 0;
  for (double offer : {1.0, 0.6, 0.2}) {
    for (double ready : {1.0, 0.6, 0.2}) {
      ++salt;
      SCOPED_TRACE("offer " + std::to_string(offer) + ", ready " + std::to_string(ready));
      Stimulus s;
      std::mt19937_64 rng(seed(500 + salt));
      std::geometric_distribution<int> gap(offer);
      Cycle t = 0;
      for (int k = 0; k < 400; ++k) {
        s.available.push_back(t);
        t += gap(rng);
      }
      s.ready = [q = seed(600 + salt), ready](Cycle c) {
        return tlm::pattern_event(q, tlm::sink_stream(0), static_cast<std::uint64_t>(c), ready);
      };
      s.tag_base = 0x9e3779b9u * static_cast<std::uint32_t>(salt);
      s.data_mask = width_mask(sh.width);
      std::vector<StreamRecord> records;
      for (std::uint32_t x : kXSeeds) {
        StreamHarness h(make_fifo(sh, x));
        records.push_back(h.run(s));
        EXPECT_TRUE(records.back().errors.empty()) << join(records.back().errors);
        Mismatches bad;
        check_fifo(sh, s, records.back(), bad);
        EXPECT_EQ(bad.count(), 0) << "x seed " << x << ":\n" << bad.text();
        const auto tail = h.finish(sh.depth + 2);
        EXPECT_TRUE(tail.empty()) << join(tail);
      }
      for (std::size_t i = 1; i < records.size(); ++i) {
        EXPECT_TRUE(records[i] == records[0]) << "x seed " << kXSeeds[i];
      }
    }
  }
}

TEST_P(Fifo, FillsToDepthAndEmptiesAfterReset) {
  // With the sink refusing, exactly Depth items go in, one per cycle; a
  // reset then empties the FIFO, and a fresh stream passes straight through.
  const FifoShape& sh = GetParam();
  StreamHarness h(make_fifo(sh, 7));
  Stimulus full;
  full.available.assign(static_cast<std::size_t>(sh.depth) + 5, 0);
  full.ready = [](Cycle) { return false; };
  full.data_mask = width_mask(sh.width);
  const Cycle cycles = sh.depth + 10;
  const StreamRecord r = h.run_for(full, cycles);
  ASSERT_EQ(r.accept.size(), static_cast<std::size_t>(sh.depth));
  for (std::size_t k = 0; k < r.accept.size(); ++k) EXPECT_EQ(r.accept[k], static_cast<Cycle>(k));
  EXPECT_EQ(r.count.back(), sh.depth);
  h.reset();
  Stimulus fresh;
  fresh.available = {0, 0, 1, 5, 5, 5};
  fresh.ready = [](Cycle) { return true; };
  fresh.tag_base = 0x55u;
  fresh.data_mask = width_mask(sh.width);
  const StreamRecord f = h.run(fresh);
  EXPECT_TRUE(f.errors.empty()) << join(f.errors);
  Mismatches bad;
  check_fifo(sh, fresh, f, bad);
  EXPECT_EQ(bad.count(), 0) << bad.text();
  EXPECT_EQ(f.count.front(), 0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, Fifo, ::testing::ValuesIn(kFifoShapes),
                         [](const ::testing::TestParamInfo<FifoShape>& i) {
                           return shape_name(i.param);
                         });

}  // namespace
}  // namespace bm::rtl_timing
