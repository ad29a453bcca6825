// bm_delay_stage (the shell bm_credit_stage around a delay line) against the timing recurrence of TIMING.md section 3, cycle
// for cycle, for every verilated shape (L, II, D) of CMakeLists.txt:
//   a[k] = max(in[k], a[k-1] + II, p[k-D] + 1)   from the TLM's StageTimer,
//          fed the recorded in[k] and p[k];
//   p[k] = min { c >= max(a[k] + L, p[k-1] + 1) : ready(c) }, so p >= a + L,
//          and p = a + L exactly when the downstream is ready (the sink rule
//          of section 5 applied to this stage's output);
//   valid_o on cycle c exactly when the oldest unpopped item h has
//          a[h] + L <= c;
//   data in order, none lost or duplicated.
// Every run is repeated with three seeds for the random initial values of the
// registers without reset; the records must be identical.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/tlm/patterns.hpp"
#include "bm/tlm/stage_timer.hpp"
#include "bm_rtl_timing_models.hpp"
#include "stage_harness.hpp"

namespace bm::rtl_timing {
namespace {

struct Shape {
  int latency;
  int ii;
  int depth;
};

std::string shape_name(const Shape& s) {
  return "L" + std::to_string(s.latency) + "_Ii" + std::to_string(s.ii) + "_D" +
         std::to_string(s.depth);
}
// For gtest's messages ("where GetParam() = ...").
void PrintTo(const Shape& s, std::ostream* os) { *os << shape_name(s); }

#define BM_STAGE_SHAPE(L, I, D) Shape{L, I, D},
const std::vector<Shape> kShapes = {BM_CREDIT_STAGE_SHAPES(BM_STAGE_SHAPE)};
#undef BM_STAGE_SHAPE

std::unique_ptr<StreamPorts> make_stage(const Shape& s, std::uint32_t x_seed) {
#define BM_STAGE_MAKE(L, I, D)                                                             \
  if (s.latency == (L) && s.ii == (I) && s.depth == (D)) {                                 \
    return std::make_unique<VerilatedStream<Vbm_delay_stage_L##L##_I##I##_D##D>>(x_seed); \
  }
  BM_CREDIT_STAGE_SHAPES(BM_STAGE_MAKE)
#undef BM_STAGE_MAKE
  throw std::invalid_argument("no verilated bm_delay_stage for " + shape_name(s));
}

constexpr std::uint32_t kXSeeds[] = {1, 2, 3};

enum class Arrivals { kBurst, kDense, kSparse };

// in[k] from `first` on: all at once, mostly back to back, or spread out.
std::vector<Cycle> arrivals(const Shape& sh, std::size_t n, Cycle first, Arrivals how,
                            std::uint64_t s) {
  std::mt19937_64 rng(s);
  std::bernoulli_distribution back_to_back(0.6);
  std::uniform_int_distribution<Cycle> dense_gap(1, 2 * sh.ii);
  std::uniform_int_distribution<Cycle> sparse_gap(0, sh.latency + 2 * sh.ii + 3);
  std::vector<Cycle> in;
  Cycle t = first;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      if (how == Arrivals::kDense) t += back_to_back(rng) ? 0 : dense_gap(rng);
      if (how == Arrivals::kSparse) t += sparse_gap(rng);
    }
    in.push_back(t);
  }
  return in;
}

// The downstream's ready, from the seeded pattern the TLM sink uses.
std::function<bool(Cycle)> ready_pattern(std::uint64_t s, double probability) {
  return [s, probability](Cycle c) {
    return tlm::pattern_event(s, tlm::sink_stream(0), static_cast<std::uint64_t>(c), probability);
  };
}

// Checks a record against the recurrences; a partial record (a reset cut the
// stream) is checked as far as its pops determine the reference.
void check_timing(const Shape& sh, const Stimulus& s, const StreamRecord& r, bool complete,
                  Mismatches& bad) {
  const std::size_t n = s.available.size();
  const Cycle latency = sh.latency;
  if (complete && (r.accept.size() != n || r.pop.size() != n)) {
    bad.add(std::to_string(r.accept.size()) + " accepts and " + std::to_string(r.pop.size()) +
            " pops of " + std::to_string(n) + " items");
  }
  if (r.pop.size() > r.accept.size()) bad.add("more pops than accepts");
  for (std::size_t k = 0; k < r.data.size(); ++k) {
    if (r.data[k] != s.tag(k)) {
      bad.add("pop " + std::to_string(k) + " carries " + std::to_string(r.data[k]) +
              ": lost, duplicated or reordered");
    }
  }
  // a[k]: StageTimer needs p[k-1] reported before it computes a[k].
  tlm::StageTimer timer({sh.latency, sh.ii, sh.depth}, true);
  for (std::size_t k = 0; k < r.accept.size() && k <= r.pop.size(); ++k) {
    const Cycle want = timer.accept(s.available[k]);
    if (r.accept[k] != want) {
      bad.add("a[" + std::to_string(k) + "] = " + std::to_string(r.accept[k]) +
              ", the recurrence gives " + std::to_string(want) +
              " (in = " + std::to_string(s.available[k]) + ")");
    }
    timer.arrived(timer.done(want));
    if (k == r.pop.size()) break;
    timer.popped(r.pop[k]);
  }
  // p[k]: the first ready cycle once the item is at the head.
  for (std::size_t k = 0; k < r.pop.size() && k < r.accept.size(); ++k) {
    if (r.pop[k] < r.accept[k] + latency) {
      bad.add("p[" + std::to_string(k) + "] = " + std::to_string(r.pop[k]) +
              " < a + L = " + std::to_string(r.accept[k] + latency));
    }
    Cycle want = std::max(r.accept[k] + latency, k > 0 ? r.pop[k - 1] + 1 : Cycle{0});
    while (want < r.cycles && !s.ready(want)) ++want;
    if (r.pop[k] != want) {
      bad.add("p[" + std::to_string(k) + "] = " + std::to_string(r.pop[k]) +
              ", the sink rule gives " + std::to_string(want));
    }
  }
  // valid_o on every cycle.
  std::size_t head = 0;  // items popped before cycle c
  for (std::size_t c = 0; c < r.valid.size(); ++c) {
    while (head < r.pop.size() && r.pop[head] < static_cast<Cycle>(c)) ++head;
    const bool want = head < r.accept.size() && r.accept[head] + latency <= static_cast<Cycle>(c);
    if (r.valid[c] != want) {
      bad.add("valid_o = " + std::to_string(r.valid[c]) + " on cycle " + std::to_string(c) +
              ", expected " + std::to_string(want));
    }
  }
}

class CreditStage : public ::testing::TestWithParam<Shape> {
 protected:
  const Shape& shape() const { return GetParam(); }
  int drain_cycles() const { return 2 * shape().latency + shape().depth + 4; }

  // Runs `s` once per X seed, checks each record and their identity; returns
  // the first.
  StreamRecord run_checked(const Stimulus& s) {
    std::vector<StreamRecord> records;
    for (std::uint32_t x : kXSeeds) {
      StreamHarness h(make_stage(shape(), x));
      records.push_back(h.run(s));
      const StreamRecord& r = records.back();
      EXPECT_TRUE(r.errors.empty()) << "x seed " << x << ":\n" << join(r.errors);
      Mismatches bad;
      check_timing(shape(), s, r, true, bad);
      EXPECT_EQ(bad.count(), 0) << "x seed " << x << ":\n" << bad.text();
      const auto tail = h.finish(drain_cycles());
      EXPECT_TRUE(tail.empty()) << join(tail);
    }
    for (std::size_t i = 1; i < records.size(); ++i) {
      EXPECT_TRUE(records[i] == records[0]) << "x seed " << kXSeeds[i] << " changed the result";
    }
    return records[0];
  }
};

TEST_P(CreditStage, SaturatedInputAlwaysReadySink) {
  // Every item available at cycle 5, the sink always ready: a hand-derived
  // closed form. Groups of D items enter II apart; a group's first item
  // waits for the credit of the item D before it (popped L after its accept)
  // unless D II >= L + 1 already spaces them:
  //   a[k] = 5 + floor(k / D) max(D II, L + 1) + (k mod D) II,  p[k] = a[k] + L.
  // At II = 1 and D >= L + 1 that is back to back: a[k] = a[0] + k and the
  // N items leave at a[0] + L + k.
  const Shape& sh = shape();
  const std::size_t n = 300;
  Stimulus s;
  s.available.assign(n, 5);
  s.ready = [](Cycle) { return true; };
  const StreamRecord r = run_checked(s);
  ASSERT_EQ(r.accept.size(), n);
  ASSERT_EQ(r.pop.size(), n);
  const Cycle group = std::max<Cycle>(Cycle{sh.depth} * sh.ii, sh.latency + 1);
  Mismatches bad;
  for (std::size_t k = 0; k < n; ++k) {
    const Cycle kk = static_cast<Cycle>(k);
    const Cycle a = 5 + (kk / sh.depth) * group + (kk % sh.depth) * sh.ii;
    if (r.accept[k] != a || r.pop[k] != a + sh.latency) {
      bad.add("item " + std::to_string(k) + ": a = " + std::to_string(r.accept[k]) +
              ", p = " + std::to_string(r.pop[k]) + "; expected " + std::to_string(a) + ", " +
              std::to_string(a + sh.latency));
    }
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
  if (sh.ii == 1 && sh.depth >= sh.latency + 1) {
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(r.pop[k], r.accept[0] + sh.latency + static_cast<Cycle>(k)) << "item " << k;
    }
  }
}

TEST_P(CreditStage, RandomArrivalsAndBackpressure) {
  const Shape& sh = shape();
  std::uint64_t salt = 0;
  for (Arrivals how : {Arrivals::kBurst, Arrivals::kDense, Arrivals::kSparse}) {
    for (double ready : {1.0, 0.7, 0.3}) {
      ++salt;
      SCOPED_TRACE("arrivals " + std::to_string(static_cast<int>(how)) + ", ready " +
                   std::to_string(ready));
      Stimulus s;
      s.available = arrivals(sh, 1500, 3, how, seed(100 + salt));
      s.ready = ready_pattern(seed(200 + salt), ready);
      s.tag_base = 0x1000u * static_cast<std::uint32_t>(salt);
      run_checked(s);
    }
  }
}

TEST_P(CreditStage, BlockedSinkHoldsExactlyDepthItems) {
  // The sink refuses until cycle T: the stage takes exactly D items (the
  // credits), II apart, stops without losing any, and takes the next one on
  // T + 1, the cycle after item 0 leaves. Then the parked items leave one
  // per cycle.
  const Shape& sh = shape();
  const Cycle t = Cycle{sh.depth} * sh.ii + sh.latency + 20;
  const std::size_t n = static_cast<std::size_t>(3 * sh.depth + 10);
  Stimulus s;
  s.available.assign(n, 0);
  s.ready = [t](Cycle c) { return c >= t; };
  const StreamRecord r = run_checked(s);
  ASSERT_EQ(r.accept.size(), n);
  const auto before =
      std::count_if(r.accept.begin(), r.accept.end(), [t](Cycle a) { return a < t; });
  EXPECT_EQ(before, sh.depth);
  const std::size_t d = static_cast<std::size_t>(sh.depth);
  EXPECT_EQ(r.accept[d - 1], Cycle{sh.depth - 1} * sh.ii);
  EXPECT_EQ(r.accept[d], t + 1);
  for (std::size_t k = 0; k < d; ++k) EXPECT_EQ(r.pop[k], t + static_cast<Cycle>(k));
}

TEST_P(CreditStage, ResetInTheMiddleOfAStream) {
  // The reset cuts a stream twice over: once with the FIFO full (the sink
  // refused for a while before the cut), once just after an accept, with
  // items on their way down the delay line (the sink always ready). A fresh
  // stream afterwards must see a clean stage: no old item comes out, every
  // credit is back, and its timing is the recurrence's from its own first
  // cycle.
  const Shape& sh = shape();
  const Cycle span = sh.latency + Cycle{sh.depth} * sh.ii + 5;
  const Cycle cut = 3 * span + 20;
  const std::uint64_t refusing = seed(302);
  Stimulus full_fifo;
  full_fifo.available =
      arrivals(sh, 4 * static_cast<std::size_t>(sh.depth) + 200, 0, Arrivals::kDense, seed(301));
  full_fifo.ready = [refusing, cut, span](Cycle c) {
    return c < cut - span &&
           tlm::pattern_event(refusing, tlm::sink_stream(0), static_cast<std::uint64_t>(c), 0.5);
  };
  full_fifo.tag_base = 0x10000u;
  Stimulus in_line;
  in_line.available =
      arrivals(sh, static_cast<std::size_t>(cut) + 50, 0, Arrivals::kDense, seed(305));
  in_line.ready = [](Cycle) { return true; };
  in_line.tag_base = 0x30000u;
  const StreamHarness::StopRule at_cut = [cut](const StreamRecord&, Cycle c) { return c >= cut; };
  const StreamHarness::StopRule after_accept = [cut](const StreamRecord& r, Cycle c) {
    return c >= cut && !r.accept.empty() && r.accept.back() == c - 1;
  };
  Stimulus fresh;
  fresh.available = arrivals(sh, 300, 0, Arrivals::kDense, seed(303));
  fresh.ready = ready_pattern(seed(304), 0.7);
  fresh.tag_base = 0x20000u;

  struct Cut {
    const char* name;
    const Stimulus* first;
    const StreamHarness::StopRule* stop;
  };
  for (const Cut& how : {Cut{"full FIFO", &full_fifo, &at_cut},
                         Cut{"items in the delay line", &in_line, &after_accept}}) {
    SCOPED_TRACE(how.name);
    std::vector<StreamRecord> cut_records, fresh_records;
    for (std::uint32_t x : kXSeeds) {
      StreamHarness h(make_stage(sh, x));
      StreamRecord a = h.run(*how.first, *how.stop);
      EXPECT_TRUE(a.errors.empty()) << join(a.errors);
      EXPECT_GT(a.accept.size(), a.pop.size()) << "nothing in flight at the reset";
      if (how.first == &full_fifo) {
        EXPECT_EQ(a.accept.size() - a.pop.size(), static_cast<std::size_t>(sh.depth));
      }
      Mismatches bad_cut;
      check_timing(sh, *how.first, a, false, bad_cut);
      EXPECT_EQ(bad_cut.count(), 0) << "before the reset:\n" << bad_cut.text();
      h.reset();
      StreamRecord b = h.run(fresh);
      EXPECT_TRUE(b.errors.empty()) << join(b.errors);
      Mismatches bad;
      check_timing(sh, fresh, b, true, bad);
      EXPECT_EQ(bad.count(), 0) << "after the reset:\n" << bad.text();
      const auto tail = h.finish(drain_cycles());
      EXPECT_TRUE(tail.empty()) << join(tail);
      cut_records.push_back(std::move(a));
      fresh_records.push_back(std::move(b));
    }
    for (std::size_t i = 1; i < cut_records.size(); ++i) {
      EXPECT_TRUE(cut_records[i] == cut_records[0]) << "x seed " << kXSeeds[i];
      EXPECT_TRUE(fresh_records[i] == fresh_records[0]) << "x seed " << kXSeeds[i];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, CreditStage, ::testing::ValuesIn(kShapes),
                         [](const ::testing::TestParamInfo<Shape>& i) {
                           return shape_name(i.param);
                         });

}  // namespace
}  // namespace bm::rtl_timing
