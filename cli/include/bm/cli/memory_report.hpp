#pragma once
// What a run's texture memory did, as an architect reads it: bytes and
// requests per fragment, the hit rate of every cache level, the queueing
// delays (mean and histogram), the memory's utilisation, and a verdict on
// what bounds the frame.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "bm/model/params.hpp"
#include "bm/tlm/cycle_accounting.hpp"
#include "bm/tlm/simulator.hpp"

namespace bm::cli {

// The frame's tightest throughput bound (each a share of the frame's cycles):
//   memory-bound   the memory's data bus (bytes / bytes_per_cycle, per memory)
//   fetch-bound    A2's texel port, one request a cycle per pipe (filters
//                  send 4 or 8 per fragment)
//   compute-bound  the busiest stage (items x II), or the source's rate
// and, when none is busy on 75% of the cycles, the frame waits more than it
// works, for what the cycle accounting's bottleneck names when it is given:
//   sink-bound      the sink's ready pattern held the fragments
//   interval-bound  a stage's initiation interval
//   set-up-bound    L2 waiting for L1's triangle set-ups
//   latency-bound   A3 waiting for texels (or, without the bottleneck, any wait)
//   source-bound    no stage loses cycles: the rasterizer's rate
struct BoundVerdict {
  std::string verdict;  // memory-bound, fetch-bound, compute-bound, or one of the waits
  double memory_share = 0.0;
  double fetch_share = 0.0;
  double compute_share = 0.0;
  std::string busiest_stage;
  std::string explanation;  // one line naming the share that decides
};
inline constexpr double kBoundShare = 0.75;

BoundVerdict bound_verdict(const tlm::SimulationResult& s, const model::Params& p,
                          const tlm::Bottleneck* limit = nullptr);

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
