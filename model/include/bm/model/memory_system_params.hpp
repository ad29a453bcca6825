#pragma once
// The parameter file's "memory_system" section (TIMING.md section 11): which
// texture memory the pipes read through, and, for the shared one, its caches,
// arbiter, queue, DRAM timing and the texture layout. The section is part of
// the environment: it may change from run to run of one hardware build.
#include <cstdint>
#include <optional>
#include <string>

namespace bm::model {

enum class MemorySystemKind {
  kPrivate,  // each pipe its own port (TIMING.md section 4): the microarchitecture
             // section's memory_latency, memory_bytes_per_cycle and cache_* keys
  kShared,   // per-pipe L1s, one arbiter, an optional L2 and one memory (section 11)
};

enum class Replacement {
  kLru,     // least recently used (hits, merges and fills count as uses)
  kRandom,  // a way drawn from the cache's own seeded generator
};

// Where a mip level's texels sit in texture memory (TIMING.md section 11.1).
enum class LayoutKind {
  kLinear,   // row-major texels: (j * width + i) * texel bytes
  kBlocked,  // B x B blocks of row-major texels, blocks in row-major order
  kMorton,   // Z order: the bits of x and y interleaved, x in the even bits
};

// One cache level. At L1 there is one such cache per pipe; at L2 one for all
// pipes (or one per pipe with private paths). A cache of 0 bytes is absent.
struct CacheParams {
  int bytes = 0;
  int line_bytes = 32;
  int ways = 2;
  Replacement replacement = Replacement::kLru;
  int hit_latency = 2;  // cycles from lookup to data for a line that is there
  // Miss status holding registers: distinct lines in flight from the level
  // below. A miss to a line already in flight merges and takes none.
  int mshrs = 4;
};

// The memory behind the queue: open-page DRAM timing. The byte address of a
// request maps to row index = address / row_bytes, bank = row index mod banks,
// row = row index / banks (consecutive rows in consecutive banks).
struct DramParams {
  int banks = 4;
  int row_bytes = 2048;
  int row_hit_latency = 20;   // the row is open in its bank: column access only
  int row_miss_latency = 40;  // another row (or none) is open: precharge, activate
};

// The levels below the pipes. The defaults are a small, plausible texture
// path: a 4 KiB L1 per pipe, no L2, 4 bytes a cycle.
struct MemoryHierarchyParams {
  CacheParams l1{4096, 32, 2, Replacement::kLru, 2, 4};  // per pipe
  CacheParams l2{0, 64, 8, Replacement::kLru, 10, 16};   // shared; absent by default
  int bytes_per_cycle = 4;                               // the memory's total bandwidth
  int queue_depth = 8;                                   // memory requests waiting for the memory
  DramParams dram;
};

struct MemorySystemParams : MemoryHierarchyParams {
  MemorySystemKind kind = MemorySystemKind::kPrivate;
  LayoutKind layout = LayoutKind::kLinear;
  int layout_block = 4;  // B of the blocked layout: a power of two in [1, 256]
};

// Limits the hardware is sized for.
inline constexpr int kMaxMshrs = 64;  // per cache: a fully associative CAM of line addresses
inline constexpr int kMaxCacheWays = 64;
inline constexpr int kMaxQueueDepth = 1024;
inline constexpr int kMaxDramBanks = 64;
inline constexpr int kMaxLayoutBlock = 256;

// Throws ParamError ("memory_system.<key>: <why>") naming the first key of
// the hierarchy that cannot work: zero ways, a line larger than its cache, a
// size that is not a power-of-two number of sets, more outstanding misses
// than kMaxMshrs, bandwidth 0, a row narrower than a line, ...
void validate(const MemoryHierarchyParams& h);
// The layout's block (memory_system.layout_block).
void validate_layout_block(int block);

std::string to_string(MemorySystemKind k);
std::string to_string(Replacement r);
std::string to_string(LayoutKind k);
std::optional<MemorySystemKind> parse_memory_system_kind(const std::string& name);
std::optional<Replacement> parse_replacement(const std::string& name);
std::optional<LayoutKind> parse_layout_kind(const std::string& name);

}  // namespace bm::model
