// The latency profile on hand-computed fragments: latency = sink - l2.
#include "bm/tlm/latency_profile.hpp"

#include <gtest/gtest.h>

namespace bm::tlm {
namespace {

StageStamps stamps(Cycle l2, Cycle sink) {
  StageStamps s;
  s.offer = l2 > 3 ? l2 - 3 : 0;  // the wait before L2 does not count
  s.l2 = l2;
  s.sink = sink;
  return s;
}

TEST(LatencyProfile, MeanPercentilesAndHistogramOfFiveFragments) {
  LatencyProfiler p(3, 2, true);
  p.add(stamps(0, 10), 1, 0);
  p.add(stamps(5, 15), 0, 0);
  p.add(stamps(7, 19), 2, 1);
  p.add(stamps(30, 50), 1, 0);    // the pixel's second fragment: the larger counts
  p.add(stamps(40, 140), 0, 1);
  const LatencyProfile r = p.finish(4);
  EXPECT_EQ(r.fragments, 5);
  EXPECT_DOUBLE_EQ(r.mean, (10 + 10 + 12 + 20 + 100) / 5.0);
  EXPECT_EQ(r.min, 10);
  EXPECT_EQ(r.p50, 12);   // 3 of 5 at or below
  EXPECT_EQ(r.p99, 100);  // 5 of 5
  EXPECT_EQ(r.max, 100);
  // 91 latencies from 10 to 100 in bins of 23.
  ASSERT_EQ(r.histogram.size(), 4u);
  EXPECT_EQ(r.histogram[0].from, 10);
  EXPECT_EQ(r.histogram[0].to, 32);
  EXPECT_EQ(r.histogram[0].fragments, 4);
  EXPECT_EQ(r.histogram[1].fragments, 0);
  EXPECT_EQ(r.histogram[2].fragments, 0);
  EXPECT_EQ(r.histogram[3].from, 79);
  EXPECT_EQ(r.histogram[3].to, 100);
  EXPECT_EQ(r.histogram[3].fragments, 1);
  ASSERT_TRUE(r.pixel_max.has_value());
  EXPECT_EQ(r.pixel_max->data, (std::vector<std::int32_t>{10, 20, -1, 100, -1, 12}));
}

TEST(LatencyProfile, OneLatencyIsOneBinAndNoGridUnlessAsked) {
  LatencyProfiler p(4, 4, false);
  for (int k = 0; k < 7; ++k) p.add(stamps(k, k + 55), k % 4, 0);
  const LatencyProfile r = p.finish();
  EXPECT_EQ(r.p50, 55);
  EXPECT_EQ(r.p99, 55);
  ASSERT_EQ(r.histogram.size(), 1u);
  EXPECT_EQ(r.histogram[0].fragments, 7);
  EXPECT_FALSE(r.pixel_max.has_value());
}

TEST(LatencyProfile, AnEmptyFrameHasNoHistogram) {
  LatencyProfiler p(2, 2, true);
  const LatencyProfile r = p.finish();
  EXPECT_EQ(r.fragments, 0);
  EXPECT_TRUE(r.histogram.empty());
}

}  // namespace
}  // namespace bm::tlm
