// Memory-system configurations that cannot work are one-line errors naming
// the key (TIMING.md section 11.6), before any request is timed.
#include "bm/tlm/memory_system_config.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "bm/tlm/memory_system.hpp"

namespace bm::tlm {
namespace {

MemorySystemConfig with_l2() {
  MemorySystemConfig c;
  c.l2.bytes = 65536;
  return c;
}

struct Bad {
  std::string key;  // the message starts with it
  std::function<void(MemorySystemConfig&)> change;
};

TEST(MemorySystemConfig, DefaultsAndThePrivatePortAreValid) {
  EXPECT_NO_THROW(validate(MemorySystemConfig{}));
  EXPECT_NO_THROW(validate(with_l2()));
  model::MicroArchParams m;
  EXPECT_NO_THROW(validate(private_port_config(m)));
  m.cache_bytes = 4096;
  m.pipes = 4;
  EXPECT_NO_THROW(validate(private_port_config(m)));
}

TEST(MemorySystemConfig, ImpossibleConfigurationsNameTheirKey) {
  const std::vector<Bad> bad = {
      {"memory_system.pipes", [](auto& c) { c.pipes = 0; }},
      {"memory_system.l1_ways", [](auto& c) { c.l1.ways = 0; }},
      {"memory_system.l1_ways", [](auto& c) { c.l1.ways = kMaxCacheWays + 1; }},
      {"memory_system.l1_line_bytes", [](auto& c) { c.l1.line_bytes = 8192; }},
      {"memory_system.l1_line_bytes",
       [](auto& c) {
         c.l1.bytes = 64;
         c.l1.line_bytes = 128;
         c.l1.ways = 1;
       }},
      {"memory_system.l1_line_bytes", [](auto& c) { c.l1.line_bytes = 48; }},
      {"memory_system.l1_bytes", [](auto& c) { c.l1.bytes = 3 * 64; }},  // 3 sets
      {"memory_system.l1_bytes", [](auto& c) { c.l1.bytes = 100; }},
      {"memory_system.l1_bytes", [](auto& c) { c.l1.bytes = -1; }},
      {"memory_system.l1_hit_latency", [](auto& c) { c.l1.hit_latency = 0; }},
      {"memory_system.l1_mshrs", [](auto& c) { c.l1.mshrs = 0; }},
      {"memory_system.l1_mshrs", [](auto& c) { c.l1.mshrs = kMaxMshrs + 1; }},
      {"memory_system.l2_ways",
       [](auto& c) {
         c.l2.bytes = 65536;
         c.l2.ways = 0;
       }},
      {"memory_system.l2_mshrs",
       [](auto& c) {
         c.l2.bytes = 65536;
         c.l2.mshrs = 65;
       }},
      {"memory_system.l2_line_bytes",
       [](auto& c) {
         c.l2.bytes = 65536;
         c.l2.line_bytes = 16;  // below the L1's 32
       }},
      {"memory_system.bytes_per_cycle", [](auto& c) { c.bytes_per_cycle = 0; }},
      {"memory_system.queue_depth", [](auto& c) { c.queue_depth = 0; }},
      {"memory_system.queue_depth", [](auto& c) { c.queue_depth = kMaxQueueDepth + 1; }},
      {"memory_system.dram_banks", [](auto& c) { c.dram.banks = 0; }},
      {"memory_system.dram_banks", [](auto& c) { c.dram.banks = 3; }},
      {"memory_system.dram_row_bytes", [](auto& c) { c.dram.row_bytes = 1000; }},
      {"memory_system.dram_row_bytes", [](auto& c) { c.dram.row_bytes = 16; }},  // < a line
      {"memory_system.dram_row_hit_latency", [](auto& c) { c.dram.row_hit_latency = 0; }},
      {"memory_system.dram_row_miss_latency", [](auto& c) { c.dram.row_miss_latency = 5; }},
      {"memory_system.response_interval", [](auto& c) { c.response_interval = -1; }},
  };
  for (const Bad& b : bad) {
    MemorySystemConfig c;
    b.change(c);
    try {
      validate(c);
      ADD_FAILURE() << b.key << ": accepted";
    } catch (const model::ParamError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(b.key + ": ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    // The model refuses it too, before timing anything.
    EXPECT_THROW(MemorySystem{c}, model::ParamError) << b.key;
  }
}

TEST(MemorySystemConfig, AnAbsentCacheIgnoresItsOtherKeys) {
  MemorySystemConfig c;
  c.l1.bytes = 0;
  c.l1.ways = 0;
  c.l1.mshrs = 0;
  EXPECT_NO_THROW(validate(c));
}

TEST(MemorySystemConfig, MessagesSayWhy) {
  MemorySystemConfig c;
  c.l1.mshrs = 100;
  try {
    validate(c);
    FAIL();
  } catch (const model::ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "memory_system.l1_mshrs: 100 outstanding misses are above the limit of 64");
  }
  c = MemorySystemConfig{};
  c.l1 = {64, 128, 1, Replacement::kLru, 2, 4};
  try {
    validate(c);
    FAIL();
  } catch (const model::ParamError& e) {
    EXPECT_STREQ(e.what(),
                 "memory_system.l1_line_bytes: a line of 128 bytes is larger than the 64-byte "
                 "cache");
  }
}

}  // namespace
}  // namespace bm::tlm
