#pragma once
// The configuration of the shared texture memory system (TIMING.md section
// 11): per-pipe L1 texel caches, an optional shared L2, a round-robin arbiter
// and one DRAM-like memory behind a request queue. Plain C++ with no SystemC,
// so that the RTL harness can serve the RTL's memory port with the same model
// the TLM uses. The defaults are a small, plausible texture path; a cache of 0
// bytes is absent.
#include <cstdint>
#include <string>

#include "bm/model/params.hpp"

namespace bm::tlm {

enum class Replacement {
  kLru,     // least recently used (hits, merges and fills count as uses)
  kRandom,  // a way drawn from the cache's own seeded generator
};

// One cache level. At L1 there is one such cache per pipe; at L2 one for all
// pipes (or one per pipe with MemorySystemConfig::private_paths).
struct CacheConfig {
  int bytes = 0;  // 0: no cache at this level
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
struct DramConfig {
  int banks = 4;
  int row_bytes = 2048;
  int row_hit_latency = 20;   // the row is open in its bank: column access only
  int row_miss_latency = 40;  // another row (or none) is open: precharge, activate
};

struct MemorySystemConfig {
  int pipes = 1;
  CacheConfig l1{4096, 32, 2, Replacement::kLru, 2, 4};  // per pipe
  CacheConfig l2{0, 64, 8, Replacement::kLru, 10, 16};   // shared; absent by default
  int bytes_per_cycle = 4;                               // the memory's total bandwidth
  int queue_depth = 8;                                   // memory requests waiting for the memory
  DramConfig dram;
  // Cycles between two responses of one pipe (1: one texel a cycle, as A2
  // takes them; 0: any number on one cycle).
  int response_interval = 1;
  // Each pipe gets its own arbiter, L2, queue and memory: with the L2 absent
  // this is today's private per-pipe port (TIMING.md section 4).
  bool private_paths = false;
  std::uint64_t seed = 1;  // for the random replacement of every cache
};

// Limits the hardware is sized for.
inline constexpr int kMaxMemoryPipes = 64;
inline constexpr int kMaxMshrs = 64;  // per cache: a fully associative CAM of line addresses
inline constexpr int kMaxCacheWays = 64;
inline constexpr int kMaxQueueDepth = 1024;
inline constexpr int kMaxDramBanks = 64;

// Throws model::ParamError ("memory_system.<key>: <why>") naming the first key
// that cannot work.
void validate(const MemorySystemConfig& c);

// Today's private per-pipe port (TIMING.md sections 4 and 11.8): one path per
// pipe, no L2, a memory of one latency (row hit = row miss = M), and the queue
// and MSHR files at their limits. Its responses (the cycles A2 takes the
// texels) are TexelMemoryTiming's with section 4's in-order term, and so are
// its data cycles but for a hit on a line still in flight, whose data this
// model times at the fill. Exact while no pipe has more than kMaxMshrs misses
// in flight and no path more than kMaxQueueDepth requests queued (A2's FIFO
// bounds both by a2_fifo_depth a pipe), with linear texel addresses.
MemorySystemConfig private_port_config(const model::MicroArchParams& m);

std::string to_string(Replacement r);

}  // namespace bm::tlm
