#pragma once
// The architects' throughput simulator: builds the TLM model of `pipes`
// pipes for one frame, runs it, and reports cycles, throughput, stalls by
// cause, FIFO occupancy, memory traffic and the image. Each run has its own
// SystemC simulation context, so a process may run many (design-space
// sweeps), one after another.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bm/golden/render.hpp"
#include "bm/model/fragment_feed.hpp"
#include "bm/model/host_stream.hpp"
#include "bm/model/metrics.hpp"
#include "bm/model/params.hpp"
#include "bm/tlm/busy_timeline.hpp"
#include "bm/tlm/memory_system.hpp"
#include "bm/tlm/sink_module.hpp"
#include "bm/tlm/state_port_timer.hpp"

namespace bm::tlm {

enum class TimingMode { kExact, kLoose };

struct SimulationOptions {
  TimingMode mode = TimingMode::kExact;
  std::size_t loose_batch = 256;  // fragments per transaction, loosely-timed
  // Fragments per transaction in the exact mode: 0 for as many as the FIFO
  // depths allow (exact_batch_limit), else at most this many (1: one
  // fragment at a time through every stage). Every size gives the same
  // stamps, codes and figures; larger batches cost fewer transactions.
  std::size_t exact_batch = 0;
  // How far the source runs ahead of SystemC time before it synchronizes, in
  // both modes. In the exact mode every stamp follows from the recurrences
  // over earlier fragments, not from SystemC time, so the
  // quantum changes no cycle; it only saves process activations.
  std::int64_t quantum_cycles = 10000;
  // Called with (fragments done, fragments in all) from time to time.
  std::function<void(std::int64_t, std::int64_t)> progress;
  // Keep every fragment's code and stamps (SimulationResult::records), as
  // the RTL regression and the timing tests read them. Without, the run's
  // memory does not grow with the fragments: the window of fragments in
  // flight, the frame and the memories' busy timeline.
  bool records = false;
  // Called at the sink with each fragment's pipe, stamps and host fragment
  // (its pixel), in each pipe's order (the pipes' calls interleave): where
  // the cycle accounting, the interval series, the latency profile and the
  // trace read a run without records.
  std::function<void(int, const StageStamps&, const model::HostFragment&)> on_fragment;
};

struct StageReport {
  std::string name;  // l1, l2, a1, a2, a3, sink
  std::int64_t items = 0;
  double utilization = 0.0;  // items x II / cycles, averaged over pipes
  Cycle ii_stall = 0;
  Cycle credit_stall = 0;        // a full FIFO downstream
  Cycle setup_stall = 0;         // l2: waiting for the triangle set-up
  Cycle memory_stall = 0;        // a2: texels later than the unloaded latency
  Cycle backpressure_stall = 0;  // sink: the ready pattern
  int peak_occupancy = 0;        // output FIFO (TIMING.md section 3)
  int fifo_depth = 0;
};

struct SimulationResult {
  TimingMode mode = TimingMode::kExact;
  std::int64_t fragments = 0;
  std::int64_t triangles = 0;  // triangle set-ups, summed over pipes
  Cycle cycles = 0;            // 1 + the last sink accept
  double fragments_per_cycle = 0.0;
  double pixels_per_second = 0.0;
  std::vector<StageReport> stages;
  std::int64_t memory_bytes = 0;
  std::int64_t memory_requests = 0;
  std::int64_t cache_hits = 0;
  std::int64_t cache_misses = 0;
  // With memory_system.kind = shared (TIMING.md section 11): the system's own
  // figures (per-pipe L1s, the L2, the memory, the queueing delays); then
  // memory_bytes and memory_requests are the memory's, and cache_hits and
  // cache_misses the L1s' (hits and merges, and misses).
  std::optional<MemorySystemStats> memory_system;
  // The memories' bus cycles over the frame (summed over memory_channels:
  // one per pipe with the private ports, else the shared system's).
  BusyTimeline memory_busy;
  int memory_channels = 0;
  model::DatapathCounters counters;
  // State changes (TIMING.md section 10), summed over pipes: the changes each
  // pipe executed, their writes, the cycles the configuration port waited
  // for the drain (or for the other buffer), and the cycles the first
  // fragment of each draw was held past its offer until the draw's COMMIT.
  StatePortStats state_port;
  std::int64_t state_held_cycles = 0;
  model::CodeImage codes;  // the frame, last fragment per pixel in drawing order
  golden::Grid<std::uint8_t> covered;
  FragmentRecords records;  // per fragment, frame order (SimulationOptions::records)
  std::size_t peak_window_fragments = 0;  // the most fragments held at once
  double wall_seconds = 0.0;
};

// The largest exact-mode batch: a stage takes a whole batch before any of it
// is popped, and the credit term of its item k needs the pop of item k - D
// (TIMING.md section 3), so a batch holds at most the smallest FIFO depth of
// the stages whose pops come from the next stage (L2, A1, A2 and A3; L1's
// pops are L2's accepts, made in the same module before L1's next accept).
std::size_t exact_batch_limit(const model::MicroArchParams& m);

// Throws ParamError naming the key when the stream does not carry what the
// parameter set's A2 reads: a filtering sampler needs the mip chain.
void require_simulated(const model::Params& p, const model::HostStream& host);

// Simulates a frame whose fragments come from `feed`, in chunks
// (fragment_feed.hpp); the result is the one the complete stream gives.
SimulationResult simulate(model::FragmentFeed& feed, const model::Params& p,
                          const SimulationOptions& options);
SimulationResult simulate(const model::HostStream& host, const model::Params& p,
                          const SimulationOptions& options);

std::string to_string(TimingMode m);

}  // namespace bm::tlm
