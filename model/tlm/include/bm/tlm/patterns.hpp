#pragma once
// The seeded stimulus patterns shared by the TLM model and the RTL harness:
// source bubbles and sink readiness (TIMING.md section 7). Stateless, so any
// cycle's value can be computed on its own, in any order.
#include <cstdint>

namespace bm::tlm {

std::uint64_t pattern_hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

// True with probability `probability` for this (seed, stream, index).
bool pattern_event(std::uint64_t seed, std::uint64_t stream, std::uint64_t index,
                   double probability);

inline std::uint64_t source_stream(int pipe) { return 2 * static_cast<std::uint64_t>(pipe); }
inline std::uint64_t sink_stream(int pipe) { return 2 * static_cast<std::uint64_t>(pipe) + 1; }

}  // namespace bm::tlm
