// The qualitative results of Hakura and Gupta (1997) on the memory system:
// on a plane rotated 30 degrees and sampled at one texel per pixel, a blocked
// or Morton layout hits the L1 more often than a row-major one, and the hit
// rate rises with the cache size until the working set (about one scan line
// of texels' lines) fits, where only the first touch of each line misses.
// The figures are printed for the report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <vector>

#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/texture_layout.hpp"

namespace bm::tlm {
namespace {

constexpr int kScreen = 256;    // pixels a side, scanned row by row
constexpr int kTexture = 512;   // texels a side
constexpr int kTexelBytes = 4;  // the default 20-bit texel word

struct Texel {
  std::uint32_t x;
  std::uint32_t y;
};

// The texel each pixel samples on a plane rotated by 30 degrees: one texel
// per pixel, so consecutive pixels step (cos, sin) and consecutive rows
// (-sin, cos) in the texture.
std::vector<Texel> rotated_plane() {
  const double angle = 30.0 * 3.14159265358979323846 / 180.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  std::vector<Texel> out;
  for (int py = 0; py < kScreen; ++py) {
    for (int px = 0; px < kScreen; ++px) {
      const double u = 160.0 + px * c - py * s;
      const double v = 8.0 + px * s + py * c;
      out.push_back({static_cast<std::uint32_t>(std::floor(u)) % kTexture,
                     static_cast<std::uint32_t>(std::floor(v)) % kTexture});
    }
  }
  return out;
}

MemorySystemConfig l1_only(int l1_bytes) {
  MemorySystemConfig c;
  c.l1 = {l1_bytes, 32, 4, Replacement::kLru, 2, 16};
  c.l2.bytes = 0;
  c.bytes_per_cycle = 32;
  return c;
}

// One request a cycle through the configuration: the L1 statistics.
CacheStats run(const MemorySystemConfig& c, const TextureLayout& layout,
               const std::vector<Texel>& texels) {
  MemorySystem m(c);
  Cycle cycle = 0;
  for (const Texel& t : texels) {
    m.request(cycle++, {0, layout.address(t.x, t.y, 0, kTexelBytes, kTexture), kTexelBytes});
  }
  return m.stats().l1_total();
}

double compulsory_hit_rate(const TextureLayout& layout, const std::vector<Texel>& texels) {
  std::set<std::uint64_t> lines;
  for (const Texel& t : texels) {
    lines.insert(layout.address(t.x, t.y, 0, kTexelBytes, kTexture) / 32);
  }
  return 1.0 - static_cast<double>(lines.size()) / static_cast<double>(texels.size());
}

const std::vector<TextureLayout>& layouts() {
  static const std::vector<TextureLayout> all = {
      {LayoutKind::kLinear, 4}, {LayoutKind::kBlocked, 4}, {LayoutKind::kMorton, 4}};
  return all;
}

TEST(MemorySystemLocality, TiledLayoutsBeatLinearOnARotatedPlane) {
  const std::vector<Texel> texels = rotated_plane();
  std::printf("L1 hit rate, 30-degree plane, %d x %d pixels, 32-byte lines, 4 ways, LRU\n", kScreen,
              kScreen);
  std::printf("%8s", "bytes");
  for (const TextureLayout& l : layouts()) std::printf(" %9s", to_string(l.kind).c_str());
  std::printf("\n");
  for (int bytes = 512; bytes <= 65536; bytes *= 2) {
    std::printf("%8d", bytes);
    for (const TextureLayout& l : layouts()) {
      std::printf(" %9.4f", run(l1_only(bytes), l, texels).hit_rate());
    }
    std::printf("\n");
  }
  std::printf("%8s", "bound");
  for (const TextureLayout& l : layouts()) std::printf(" %9.4f", compulsory_hit_rate(l, texels));
  std::printf("\n");

  // Every layout reaches the same bound (each texel is used once, so each
  // line misses once); the tiled ones get there with a smaller cache, because
  // a scan line's lines are shared with the next scan line sooner. Below the
  // size where linear fits too (16 KB here) both tiled layouts win clearly.
  for (int bytes = 512; bytes <= 8192; bytes *= 2) {
    SCOPED_TRACE(bytes);
    const double linear = run(l1_only(bytes), layouts()[0], texels).hit_rate();
    const double blocked = run(l1_only(bytes), layouts()[1], texels).hit_rate();
    const double morton = run(l1_only(bytes), layouts()[2], texels).hit_rate();
    EXPECT_GT(blocked, linear + 0.04);
    EXPECT_GT(morton, linear + 0.04);
  }
}

TEST(MemorySystemLocality, HitRateRisesWithSizeUntilTheWorkingSetFits) {
  const std::vector<Texel> texels = rotated_plane();
  for (const TextureLayout& layout : layouts()) {
    SCOPED_TRACE(to_string(layout.kind));
    const double bound = compulsory_hit_rate(layout, texels);
    double previous = 0.0;
    std::vector<double> rates;
    for (int bytes = 256; bytes <= 65536; bytes *= 2) {
      const double rate = run(l1_only(bytes), layout, texels).hit_rate();
      EXPECT_GE(rate, previous - 1e-9) << bytes;
      EXPECT_LE(rate, bound + 1e-9) << bytes;
      rates.push_back(rate);
      previous = rate;
    }
    // Small caches lose reuse between scan lines; once the working set fits,
    // only first touches miss and a larger cache gains nothing.
    EXPECT_LT(rates.front(), bound - 0.05);
    EXPECT_NEAR(rates.back(), bound, 1e-9);
    EXPECT_NEAR(rates[rates.size() - 2], bound, 1e-9);
  }
}

TEST(MemorySystemLocality, TwoPipesShareTheirLinesThroughTheL2) {
  // Pixels alternate between two pipes (fragment k to pipe k mod 2, as the
  // simulator deals them): each L1 sees every other texel of a scan line, so
  // the two fetch the same lines; a shared L2 serves the second of them.
  const std::vector<Texel> texels = rotated_plane();
  const TextureLayout morton{LayoutKind::kMorton, 4};
  MemorySystemConfig c = l1_only(4096);
  c.pipes = 2;
  c.l2 = {65536, 64, 8, Replacement::kLru, 10, 16};
  MemorySystem m(c);
  Cycle cycle = 0;
  for (std::size_t k = 0; k + 1 < texels.size(); k += 2) {
    std::vector<MemoryRequest> both;
    for (std::size_t i = 0; i < 2; ++i) {
      const Texel& t = texels[k + i];
      both.push_back(
          {static_cast<int>(i), morton.address(t.x, t.y, 0, kTexelBytes, kTexture), kTexelBytes});
    }
    m.arbitrate(cycle++, both);
  }
  const MemorySystemStats& s = m.stats();
  std::printf(
      "2 pipes, Morton, 4 KB L1 each, 64 KB L2: L1 %.4f, L2 %.4f, memory %lld bytes "
      "for %lld texel bytes, row-buffer hit rate %.4f, mean queueing %.2f cycles, "
      "memory utilization %.4f\n",
      s.l1_total().hit_rate(), s.l2.hit_rate(), static_cast<long long>(s.memory.bytes),
      static_cast<long long>(s.bytes_requested), s.memory.row_hit_rate(),
      s.memory.queue_delay.mean(), s.memory.utilization(cycle));
  EXPECT_GT(s.l2.hit_rate(), 0.5);
  EXPECT_LT(s.memory.bytes, s.l1_total().bytes_fetched);
}

}  // namespace
}  // namespace bm::tlm
