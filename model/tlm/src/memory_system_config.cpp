#include "bm/tlm/memory_system_config.hpp"

#include <algorithm>

namespace bm::tlm {

namespace {

bool is_power_of_two(std::int64_t v) { return v > 0 && (v & (v - 1)) == 0; }

void require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw model::ParamError("memory_system." + key + ": " + why);
}

void require_range(int value, int lo, int hi, const std::string& key) {
  require(value >= lo && value <= hi, key,
          std::to_string(value) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
              "]");
}

// The tags are indexed by address bits, so lines and sets are powers of two;
// ways need not be (each way is its own tag compare).
void validate_cache(const CacheConfig& c, const std::string& level) {
  require_range(c.bytes, 0, 1 << 26, level + ".bytes");
  if (c.bytes == 0) return;
  require(c.ways >= 1, level + ".ways", std::to_string(c.ways) + " ways; a cache needs at least 1");
  require(c.ways <= kMaxCacheWays, level + ".ways",
          std::to_string(c.ways) + " is above the limit of " + std::to_string(kMaxCacheWays));
  require(is_power_of_two(c.line_bytes) && c.line_bytes <= 4096, level + ".line_bytes",
          std::to_string(c.line_bytes) + " is not a power of two in [1, 4096]");
  require(c.line_bytes <= c.bytes, level + ".line_bytes",
          "a line of " + std::to_string(c.line_bytes) + " bytes is larger than the " +
              std::to_string(c.bytes) + "-byte cache");
  const std::int64_t set_bytes = static_cast<std::int64_t>(c.line_bytes) * c.ways;
  require(c.bytes % set_bytes == 0 && is_power_of_two(c.bytes / set_bytes), level + ".bytes",
          std::to_string(c.bytes) + " is not line_bytes x ways x a power-of-two number of sets (" +
              std::to_string(set_bytes) + "-byte sets)");
  require_range(c.hit_latency, 1, 1000, level + ".hit_latency");
  require(c.mshrs >= 1, level + ".mshrs",
          std::to_string(c.mshrs) + "; a non-blocking cache needs at least 1");
  require(c.mshrs <= kMaxMshrs, level + ".mshrs",
          std::to_string(c.mshrs) + " outstanding misses are above the limit of " +
              std::to_string(kMaxMshrs));
}

}  // namespace

void validate(const MemorySystemConfig& c) {
  require_range(c.pipes, 1, kMaxMemoryPipes, "pipes");
  validate_cache(c.l1, "l1");
  validate_cache(c.l2, "l2");
  if (c.l1.bytes > 0 && c.l2.bytes > 0) {
    // An L1 fill is one piece of one L2 line.
    require(c.l2.line_bytes >= c.l1.line_bytes, "l2.line_bytes",
            std::to_string(c.l2.line_bytes) + " is smaller than l1.line_bytes (" +
                std::to_string(c.l1.line_bytes) + ")");
  }
  require(c.bytes_per_cycle >= 1, "bytes_per_cycle",
          std::to_string(c.bytes_per_cycle) + "; the memory must move at least 1 byte a cycle");
  require_range(c.bytes_per_cycle, 1, 4096, "bytes_per_cycle");
  require(c.queue_depth >= 1, "queue_depth",
          std::to_string(c.queue_depth) + "; the request queue needs at least 1 entry");
  require_range(c.queue_depth, 1, kMaxQueueDepth, "queue_depth");
  require(c.dram.banks >= 1, "dram.banks",
          std::to_string(c.dram.banks) + " banks; the memory needs at least 1");
  require(is_power_of_two(c.dram.banks) && c.dram.banks <= kMaxDramBanks, "dram.banks",
          std::to_string(c.dram.banks) + " is not a power of two in [1, " +
              std::to_string(kMaxDramBanks) + "]");
  // The widest memory request must not straddle two rows.
  const int widest =
      std::max({c.l1.bytes > 0 ? c.l1.line_bytes : 8, c.l2.bytes > 0 ? c.l2.line_bytes : 8, 8});
  require(is_power_of_two(c.dram.row_bytes) && c.dram.row_bytes >= widest &&
              c.dram.row_bytes <= (1 << 20),
          "dram.row_bytes",
          std::to_string(c.dram.row_bytes) + " is not a power of two in [" +
              std::to_string(widest) + ", 1048576] (at least the widest memory request)");
  require_range(c.dram.row_hit_latency, 1, 100000, "dram.row_hit_latency");
  require(c.dram.row_miss_latency >= c.dram.row_hit_latency && c.dram.row_miss_latency <= 100000,
          "dram.row_miss_latency",
          std::to_string(c.dram.row_miss_latency) + " is outside [row_hit_latency (" +
              std::to_string(c.dram.row_hit_latency) + "), 100000]");
  require_range(c.response_interval, 0, 1000, "response_interval");
}

MemorySystemConfig private_port_config(const model::MicroArchParams& m) {
  MemorySystemConfig c;
  c.pipes = m.pipes;
  c.private_paths = true;
  c.l1.bytes = m.cache_bytes;
  c.l1.line_bytes = m.cache_line_bytes;
  c.l1.ways = m.cache_ways;
  c.l1.replacement = Replacement::kLru;
  c.l1.hit_latency = m.cache_hit_latency;
  c.l1.mshrs = kMaxMshrs;
  c.l2.bytes = 0;
  c.bytes_per_cycle = m.memory_bytes_per_cycle;
  c.queue_depth = kMaxQueueDepth;
  // One latency: the bank and row never change a cycle. One bank, and a row
  // as wide as allowed, so that the row bookkeeping stays trivial.
  c.dram.banks = 1;
  c.dram.row_bytes = 1 << 20;
  c.dram.row_hit_latency = m.memory_latency;
  c.dram.row_miss_latency = m.memory_latency;
  c.response_interval = 1;
  c.seed = static_cast<std::uint64_t>(m.seed);
  return c;
}

std::string to_string(Replacement r) { return r == Replacement::kLru ? "lru" : "random"; }

}  // namespace bm::tlm
