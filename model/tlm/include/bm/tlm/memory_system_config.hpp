#pragma once
// The configuration of the shared texture memory system (TIMING.md section
// 11): per-pipe L1 texel caches, an optional shared L2, a round-robin arbiter
// and one DRAM-like memory behind a request queue. Plain C++ with no SystemC,
// so that the RTL harness can serve the RTL's memory port with the same model
// the TLM uses. The defaults are a small, plausible texture path; a cache of 0
// bytes is absent.
#include <cstdint>
#include <string>

#include "bm/model/memory_system_params.hpp"
#include "bm/model/params.hpp"

namespace bm::tlm {

// The cache, DRAM and hierarchy parameters are the parameter file's
// (bm/model/memory_system_params.hpp); a configuration adds the pipes and
// whether they share one path.
using model::CacheParams;
using model::DramParams;
using model::Replacement;
using CacheConfig = model::CacheParams;
using DramConfig = model::DramParams;

struct MemorySystemConfig : model::MemoryHierarchyParams {
  int pipes = 1;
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
using model::kMaxCacheWays;
using model::kMaxDramBanks;
using model::kMaxMshrs;
using model::kMaxQueueDepth;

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

// The texture memory the parameters choose (memory_system.kind): private,
// private_port_config; shared, the memory_system section's hierarchy for
// microarchitecture.pipes pipes, A2 taking one response a cycle, the
// random replacement seeded by microarchitecture.seed.
MemorySystemConfig memory_system_config(const model::Params& p);

using model::to_string;

}  // namespace bm::tlm
