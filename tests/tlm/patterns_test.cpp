// The seeded patterns of TIMING.md section 7: hash(seed, stream, index) is
// splitmix64 of seed 2^40 + stream 2^32 + index, and an event of probability
// q happens when the hash is below q 2^64.
#include "bm/tlm/patterns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace bm::tlm {
namespace {

constexpr std::uint64_t kIndices = 100000;

// splitmix64's output for state x: one step of the generator from x, written
// from its definition (add the golden gamma, then the two xor-shift-multiply
// rounds and a final xor-shift).
std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t count_events(std::uint64_t seed, std::uint64_t stream, double q) {
  std::uint64_t n = 0;
  for (std::uint64_t i = 0; i < kIndices; ++i) n += pattern_event(seed, stream, i, q) ? 1 : 0;
  return n;
}

TEST(Patterns, HashIsSplitmix64OfTheCombinedKey) {
  // The first output of splitmix64 seeded with 0, a published constant.
  EXPECT_EQ(pattern_hash(0, 0, 0), 0xe220a8397b1dcdafull);
  for (std::uint64_t seed : {0ull, 1ull, 7ull, 255ull}) {
    for (std::uint64_t stream : {0ull, 1ull, 2ull, 5ull}) {
      for (std::uint64_t index : {0ull, 1ull, 1000ull, 123456789ull}) {
        EXPECT_EQ(pattern_hash(seed, stream, index),
                  splitmix64((seed << 40) + (stream << 32) + index));
      }
    }
  }
}

TEST(Patterns, EventIsHashBelowThreshold) {
  // q = 1/2: threshold 2^63, so the event is the hash's top bit clear;
  // q = 1/4: the top two bits clear.
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::uint64_t h = pattern_hash(3, 1, i);
    EXPECT_EQ(pattern_event(3, 1, i, 0.5), (h >> 63) == 0) << i;
    EXPECT_EQ(pattern_event(3, 1, i, 0.25), (h >> 62) == 0) << i;
  }
}

TEST(Patterns, ProbabilityOneAlwaysAndZeroNever) {
  for (std::uint64_t seed : {0ull, 1ull, 42ull}) {
    for (std::uint64_t stream : {0ull, 1ull, 3ull}) {
      EXPECT_EQ(count_events(seed, stream, 1.0), kIndices);
      EXPECT_EQ(count_events(seed, stream, 0.0), 0u);
    }
  }
}

TEST(Patterns, MidProbabilityWithinStatisticalBounds) {
  // Over n = 100000 indices an event of probability q happens n q times on
  // average with standard deviation sqrt(n q (1 - q)); a hash that is a good
  // mix stays within 5 deviations (q = 0.3: 30000 +- 5 x 144.9 = +- 725).
  const double n = static_cast<double>(kIndices);
  for (double q : {0.1, 0.3, 0.5, 0.9}) {
    const double sigma = std::sqrt(n * q * (1.0 - q));
    for (std::uint64_t stream : {0ull, 1ull, 2ull, 3ull}) {
      const double count = static_cast<double>(count_events(1, stream, q));
      EXPECT_NEAR(count, n * q, 5.0 * sigma) << "q " << q << " stream " << stream;
    }
  }
}

TEST(Patterns, Deterministic) {
  for (std::uint64_t i = 0; i < 1000; ++i) {
    EXPECT_EQ(pattern_hash(9, 4, i), pattern_hash(9, 4, i));
    EXPECT_EQ(pattern_event(9, 4, i, 0.37), pattern_event(9, 4, i, 0.37));
  }
  EXPECT_EQ(count_events(9, 4, 0.37), count_events(9, 4, 0.37));
}

TEST(Patterns, DifferentStreamsAndSeedsDiffer) {
  // Two independent patterns of probability 1/2 agree on about half the
  // indices (5 deviations: 50000 +- 791); identical ones would agree on all.
  const auto agreements = [](std::uint64_t seed_a, std::uint64_t stream_a, std::uint64_t seed_b,
                             std::uint64_t stream_b) {
    std::uint64_t n = 0;
    for (std::uint64_t i = 0; i < kIndices; ++i) {
      n += pattern_event(seed_a, stream_a, i, 0.5) == pattern_event(seed_b, stream_b, i, 0.5);
    }
    return static_cast<double>(n);
  };
  const double half = static_cast<double>(kIndices) / 2;
  const double bound = 5.0 * std::sqrt(static_cast<double>(kIndices) * 0.25);
  // The source and sink streams of pipe 0, pipe 1's source, another seed.
  EXPECT_NEAR(agreements(1, source_stream(0), 1, sink_stream(0)), half, bound);
  EXPECT_NEAR(agreements(1, source_stream(0), 1, source_stream(1)), half, bound);
  EXPECT_NEAR(agreements(1, sink_stream(0), 1, sink_stream(1)), half, bound);
  EXPECT_NEAR(agreements(1, sink_stream(0), 2, sink_stream(0)), half, bound);
}

TEST(Patterns, StreamNumbering) {
  // Source bubbles of pipe i on stream 2i, the sink of pipe i on 2i + 1.
  EXPECT_EQ(source_stream(0), 0u);
  EXPECT_EQ(sink_stream(0), 1u);
  EXPECT_EQ(source_stream(3), 6u);
  EXPECT_EQ(sink_stream(3), 7u);
}

}  // namespace
}  // namespace bm::tlm
