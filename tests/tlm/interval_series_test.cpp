// The interval series (TIMING.md section 12) is a partition of the run: its
// fragments, its waits and its memory busy cycles add up to the frame's.
#include "bm/tlm/interval_series.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "bm/golden/procedural.hpp"
#include "bm/golden/render.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/tlm/busy_timeline.hpp"
#include "bricks_workload.hpp"

namespace bm::tlm {
namespace {

// Every fragment's code and stamps kept, for the checks that read them.
const bm::tlm::SimulationOptions kRecorded = [] {
  bm::tlm::SimulationOptions o;
  o.records = true;
  return o;
}();

TEST(BusyTimeline, SpreadsARequestOverTheBinsItCovers) {
  BusyTimeline t;
  t.add(10, 10);  // cycles 10..19: 6 in bin 0, 4 in bin 1
  t.add(40, 0);
  t.add(47, 3);  // 47 in bin 2, 48..49 in bin 3
  EXPECT_EQ(t.busy(0, 16), 6);
  EXPECT_EQ(t.busy(16, 32), 4);
  EXPECT_EQ(t.busy(32, 48), 1);
  EXPECT_EQ(t.busy(48, 64), 2);
  EXPECT_EQ(t.end(), 50);
  EXPECT_EQ(t.total(), 13);
  EXPECT_EQ(t.busy(0, 64), 13);
  EXPECT_EQ(t.busy(16, 48), 5);
  EXPECT_EQ(t.busy(64, 128), 0);
  EXPECT_THROW(t.busy(3, 16), std::invalid_argument);
  EXPECT_THROW(t.add(-1, 2), std::invalid_argument);
}

TEST(BusyTimeline, ARequestAcrossABlockOfBinsAndAFarOneAddUp) {
  // Bins are kept in blocks of 2^16 (2^20 cycles): a request over the first
  // block's end, and one 10^9 cycles on, far past every block before it.
  BusyTimeline t;
  const Cycle block = Cycle{1} << 20;
  t.add(block - 20, 40);  // 4 in the block's last bin but one, 16 in its last, 20 beyond
  t.add(1'000'000'000, 5);
  t.add(1'000'000'000, 5);  // a second memory on the same cycles
  EXPECT_EQ(t.busy(block - 32, block - 16), 4);
  EXPECT_EQ(t.busy(block - 16, block), 16);
  EXPECT_EQ(t.busy(block, block + 32), 20);
  EXPECT_EQ(t.busy(1'000'000'000, 1'000'000'016), 10);
  EXPECT_EQ(t.busy(0, 1'000'000'016), 50);
  EXPECT_EQ(t.busy(block + 32, 999'999'984), 0);
  EXPECT_EQ(t.total(), 50);
  EXPECT_EQ(t.end(), 1'000'000'005);
}

TEST(IntervalSeries, AddsUpToTheFrame) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  p.microarchitecture.cache_bytes = 1024;
  p.microarchitecture.memory_latency = 40;
  p.microarchitecture.sink_ready_probability = 0.8;
  const auto w = testing::bricks_workload(p, golden::SceneKind::kSphere, 64);
  const SimulationResult r = simulate(w->host, p, kRecorded);
  const IntervalSeries series = interval_series(r, p, 64);
  ASSERT_EQ(series.interval, 64);
  ASSERT_EQ(static_cast<Cycle>(series.rows.size()), (r.cycles + 63) / 64);
  EXPECT_EQ(series.rows.back().end, r.cycles);
  std::int64_t done = 0;
  double fetch = 0.0, sink = 0.0, busy = 0.0;
  for (const IntervalRow& row : series.rows) {
    done += row.fragments_done;
    const double cycles = static_cast<double>(row.end - row.start);
    fetch += row.fetch * cycles;
    sink += row.sink * cycles;
    busy += row.memory_busy * cycles * r.memory_channels;
  }
  EXPECT_EQ(done, r.fragments);
  Cycle want_fetch = 0, want_sink = 0;
  for (const StageStamps& t : r.records.stamps) {
    want_fetch += t.a2_response - t.a2;
    want_sink += t.sink - (t.a3 + p.microarchitecture.a3.latency);
  }
  EXPECT_NEAR(fetch, static_cast<double>(want_fetch), 1e-6 * static_cast<double>(want_fetch));
  EXPECT_NEAR(sink, static_cast<double>(want_sink), 1e-6 * static_cast<double>(want_sink) + 1e-9);
  EXPECT_GT(want_sink, 0);
  // Every memory request is a 32-byte line at 4 bytes a cycle: 8 bus cycles.
  EXPECT_EQ(r.memory_channels, 2);
  EXPECT_NEAR(busy, 8.0 * static_cast<double>(r.memory_requests), 1e-6 * busy);

  // The automatic interval: a multiple of the grain, about 200 intervals.
  const IntervalSeries automatic = interval_series(r, p, 0);
  EXPECT_EQ(automatic.interval % kBusyGrain, 0);
  EXPECT_LE(automatic.rows.size(), 201u);
  EXPECT_THROW(interval_series(r, p, 50), std::invalid_argument);

  const std::string csv = interval_csv(series);
  std::istringstream lines(csv);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header.rfind("start_cycle,end_cycle,fragments_done,", 0), 0u);
  EXPECT_EQ(first.rfind("0,64,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
            series.rows.size() + 1);
}

}  // namespace
}  // namespace bm::tlm
