#include "bm/model/memory_system_params.hpp"

#include <algorithm>

#include "bm/model/params.hpp"

namespace bm::model {

namespace {

bool is_power_of_two(std::int64_t v) { return v > 0 && (v & (v - 1)) == 0; }

void require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw ParamError("memory_system." + key + ": " + why);
}

void require_range(int value, int lo, int hi, const std::string& key) {
  require(value >= lo && value <= hi, key,
          std::to_string(value) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
              "]");
}

// The tags are indexed by address bits, so lines and sets are powers of two;
// ways need not be (each way is its own tag compare).
void validate_cache(const CacheParams& c, const std::string& level) {
  require_range(c.bytes, 0, 1 << 26, level + "_bytes");
  if (c.bytes == 0) return;
  require(c.ways >= 1, level + "_ways", std::to_string(c.ways) + " ways; a cache needs at least 1");
  require(c.ways <= kMaxCacheWays, level + "_ways",
          std::to_string(c.ways) + " is above the limit of " + std::to_string(kMaxCacheWays));
  require(is_power_of_two(c.line_bytes) && c.line_bytes <= 4096, level + "_line_bytes",
          std::to_string(c.line_bytes) + " is not a power of two in [1, 4096]");
  require(c.line_bytes <= c.bytes, level + "_line_bytes",
          "a line of " + std::to_string(c.line_bytes) + " bytes is larger than the " +
              std::to_string(c.bytes) + "-byte cache");
  const std::int64_t set_bytes = static_cast<std::int64_t>(c.line_bytes) * c.ways;
  require(c.bytes % set_bytes == 0 && is_power_of_two(c.bytes / set_bytes), level + "_bytes",
          std::to_string(c.bytes) + " is not line_bytes x ways x a power-of-two number of sets (" +
              std::to_string(set_bytes) + "-byte sets)");
  require_range(c.hit_latency, 1, 1000, level + "_hit_latency");
  require(c.mshrs >= 1, level + "_mshrs",
          std::to_string(c.mshrs) + "; a non-blocking cache needs at least 1");
  require(c.mshrs <= kMaxMshrs, level + "_mshrs",
          std::to_string(c.mshrs) + " outstanding misses are above the limit of " +
              std::to_string(kMaxMshrs));
}

}  // namespace

void validate(const MemoryHierarchyParams& c) {
  validate_cache(c.l1, "l1");
  validate_cache(c.l2, "l2");
  if (c.l1.bytes > 0 && c.l2.bytes > 0) {
    // An L1 fill is one piece of one L2 line.
    require(c.l2.line_bytes >= c.l1.line_bytes, "l2_line_bytes",
            std::to_string(c.l2.line_bytes) + " is smaller than l1_line_bytes (" +
                std::to_string(c.l1.line_bytes) + ")");
  }
  require(c.bytes_per_cycle >= 1, "bytes_per_cycle",
          std::to_string(c.bytes_per_cycle) + "; the memory must move at least 1 byte a cycle");
  require_range(c.bytes_per_cycle, 1, 4096, "bytes_per_cycle");
  require(c.queue_depth >= 1, "queue_depth",
          std::to_string(c.queue_depth) + "; the request queue needs at least 1 entry");
  require_range(c.queue_depth, 1, kMaxQueueDepth, "queue_depth");
  require(c.dram.banks >= 1, "dram_banks",
          std::to_string(c.dram.banks) + " banks; the memory needs at least 1");
  require(is_power_of_two(c.dram.banks) && c.dram.banks <= kMaxDramBanks, "dram_banks",
          std::to_string(c.dram.banks) + " is not a power of two in [1, " +
              std::to_string(kMaxDramBanks) + "]");
  // The widest memory request must not straddle two rows.
  const int widest =
      std::max({c.l1.bytes > 0 ? c.l1.line_bytes : 8, c.l2.bytes > 0 ? c.l2.line_bytes : 8, 8});
  require(is_power_of_two(c.dram.row_bytes) && c.dram.row_bytes >= widest &&
              c.dram.row_bytes <= (1 << 20),
          "dram_row_bytes",
          std::to_string(c.dram.row_bytes) + " is not a power of two in [" +
              std::to_string(widest) + ", 1048576] (at least the widest memory request)");
  require_range(c.dram.row_hit_latency, 1, 100000, "dram_row_hit_latency");
  require(c.dram.row_miss_latency >= c.dram.row_hit_latency && c.dram.row_miss_latency <= 100000,
          "dram_row_miss_latency",
          std::to_string(c.dram.row_miss_latency) + " is outside [row_hit_latency (" +
              std::to_string(c.dram.row_hit_latency) + "), 100000]");
}

void validate_layout_block(int block) {
  require(is_power_of_two(block) && block <= kMaxLayoutBlock, "layout_block",
          std::to_string(block) + " is not a power of two in [1, " +
              std::to_string(kMaxLayoutBlock) + "]");
}

std::string to_string(MemorySystemKind k) {
  return k == MemorySystemKind::kPrivate ? "private" : "shared";
}

std::string to_string(Replacement r) { return r == Replacement::kLru ? "lru" : "random"; }

std::string to_string(LayoutKind k) {
  switch (k) {
    case LayoutKind::kLinear:
      return "linear";
    case LayoutKind::kBlocked:
      return "blocked";
    case LayoutKind::kMorton:
      return "morton";
  }
  return "linear";
}

std::optional<MemorySystemKind> parse_memory_system_kind(const std::string& name) {
  if (name == "private") return MemorySystemKind::kPrivate;
  if (name == "shared") return MemorySystemKind::kShared;
  return std::nullopt;
}

std::optional<Replacement> parse_replacement(const std::string& name) {
  if (name == "lru") return Replacement::kLru;
  if (name == "random") return Replacement::kRandom;
  return std::nullopt;
}

std::optional<LayoutKind> parse_layout_kind(const std::string& name) {
  if (name == "linear") return LayoutKind::kLinear;
  if (name == "blocked") return LayoutKind::kBlocked;
  if (name == "morton") return LayoutKind::kMorton;
  return std::nullopt;
}

}  // namespace bm::model
