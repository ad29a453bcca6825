#pragma once
// What a run's texture memory did, as an architect reads it: bytes and
// requests per fragment, the hit rate of every cache level, the queueing
// delays (mean and histogram), the memory's utilisation, and a verdict on
// what bounds the frame.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "bm/model/params.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::cli {

// The frame's tightest throughput bound (each a share of the frame's cycles):
//   memory-bound   the memory's data bus (bytes / bytes_per_cycle, per memory)
//   fetch-bound    A2's texel port, one request a cycle per pipe (filters
//                  send 4 or 8 per fragment)
//   compute-bound  the busiest stage (items x II), or the source's rate
// and latency-bound when none is busy on 75% of the cycles: the frame waits
// (for memory latency, set-ups or the sink) more than it works.
struct BoundVerdict {
  std::string verdict;  // memory-bound, fetch-bound, compute-bound, latency-bound
  double memory_share = 0.0;
  double fetch_share = 0.0;
  double compute_share = 0.0;
  std::string busiest_stage;
  std::string explanation;  // one line naming the share that decides
};
inline constexpr double kBoundShare = 0.75;

BoundVerdict bound_verdict(const tlm::SimulationResult& s, const model::Params& p);

// Of all memory ports, the share of cycles that moved data.
double memory_busy_share(const tlm::SimulationResult& s, const model::Params& p);
// Texel requests A2 sent, all pipes.
std::int64_t texel_requests(const tlm::SimulationResult& s, const model::Params& p);

// The "memory_system" object of the JSON report (null for the private port).
nlohmann::ordered_json memory_system_json(const tlm::SimulationResult& s);
nlohmann::ordered_json verdict_json(const BoundVerdict& v);
// The summary's lines for the shared memory system, and the verdict's.
void print_memory_system(std::ostream& out, const tlm::SimulationResult& s);
void print_verdict(std::ostream& out, const BoundVerdict& v);

}  // namespace bm::cli
