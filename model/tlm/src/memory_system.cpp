#include "bm/tlm/memory_system.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "bm/tlm/cache_level.hpp"

namespace bm::tlm {

namespace {

// Random-replacement streams of the seeded hash (TIMING.md section 7 uses
// streams below 128 for the source and sink patterns).
std::uint64_t l1_stream(int pipe) { return 128 + static_cast<std::uint64_t>(pipe); }
std::uint64_t l2_stream(int path) { return 192 + static_cast<std::uint64_t>(path); }

constexpr Cycle kNever = std::numeric_limits<Cycle>::min() / 4;

}  // namespace

double CacheStats::hit_rate() const {
  return requests == 0 ? 0.0 : static_cast<double>(hits + merges) / static_cast<double>(requests);
}

CacheStats& CacheStats::operator+=(const CacheStats& other) {
  requests += other.requests;
  hits += other.hits;
  merges += other.merges;
  misses += other.misses;
  bytes_requested += other.bytes_requested;
  bytes_fetched += other.bytes_fetched;
  mshr_stall += other.mshr_stall;
  return *this;
}

CacheStats MemorySystemStats::l1_total() const {
  CacheStats total;
  for (const CacheStats& s : l1) total += s;
  return total;
}

// What lies behind the L1s: the arbiter's grant, the L2 and the memory.
struct MemorySystem::Path {
  Path(const MemorySystemConfig& c, int index) : dram(c) {
    if (c.l2.bytes > 0) l2.emplace(c.l2, c.seed, l2_stream(index));
  }

  struct Answer {
    Cycle accepted;
    Cycle data;
    ServedBy served_by;
  };

  // A request that may be accepted from `earliest` on: granted on a later
  // cycle than the previous grant, then an L2 MSHR and a queue entry if it
  // needs them; all these bounds are fixed by earlier requests, so the
  // accept cycle is their maximum.
  Answer serve(Cycle earliest, std::uint64_t address, int bytes, CacheStats& l2_stats,
               Cycle& queue_stall) {
    Cycle grant = std::max(earliest, last_grant + 1);
    Answer a{};
    if (l2) {
      ++l2_stats.requests;
      l2_stats.bytes_requested += bytes;
      const std::optional<Cycle> fill = l2->find(address);
      if (fill) {
        a = {grant, std::max(grant, *fill) + l2->config().hit_latency,
             *fill > grant ? ServedBy::kL2Merge : ServedBy::kL2Hit};
        ++(*fill > grant ? l2_stats.merges : l2_stats.hits);
      } else {
        const Cycle with_mshr = l2->mshr_free(grant);
        l2_stats.mshr_stall += with_mshr - grant;
        const Cycle enqueue = dram.queue_free(with_mshr);
        queue_stall += enqueue - with_mshr;
        const int line = l2->config().line_bytes;
        const DramChannel::Access m = dram.serve(enqueue, l2->line_address(address), line);
        l2->allocate(address, m.data);
        ++l2_stats.misses;
        l2_stats.bytes_fetched += line;
        a = {enqueue, m.data + l2->config().hit_latency, ServedBy::kMemory};
      }
    } else {
      const Cycle enqueue = dram.queue_free(grant);
      queue_stall += enqueue - grant;
      const DramChannel::Access m = dram.serve(enqueue, address, bytes);
      a = {enqueue, m.data, ServedBy::kMemory};
    }
    last_grant = a.accepted;
    return a;
  }

  std::optional<CacheLevel> l2;
  DramChannel dram;
  Cycle last_grant = kNever;
};

struct MemorySystem::PipeState {
  std::optional<CacheLevel> l1;
  Cycle last_accept = kNever;
  Cycle last_ready = kNever;
};

MemorySystem::MemorySystem(const MemorySystemConfig& config)
    : config_(config), last_cycle_(kNever) {
  validate(config_);
  const int paths = config_.private_paths ? config_.pipes : 1;
  for (int i = 0; i < paths; ++i) paths_.push_back(std::make_unique<Path>(config_, i));
  for (int p = 0; p < config_.pipes; ++p) {
    auto state = std::make_unique<PipeState>();
    if (config_.l1.bytes > 0) state->l1.emplace(config_.l1, config_.seed, l1_stream(p));
    pipes_.push_back(std::move(state));
  }
  stats_.l1.resize(static_cast<std::size_t>(config_.pipes));
}

MemorySystem::~MemorySystem() = default;
MemorySystem::MemorySystem(MemorySystem&&) noexcept = default;
MemorySystem& MemorySystem::operator=(MemorySystem&&) noexcept = default;

MemoryResponse MemorySystem::serve(Cycle cycle, const MemoryRequest& r, bool* granted) {
  PipeState& pipe = *pipes_[static_cast<std::size_t>(r.pipe)];
  Path& path = *paths_[config_.private_paths ? static_cast<std::size_t>(r.pipe) : 0];
  CacheStats& l1_stats = stats_.l1[static_cast<std::size_t>(r.pipe)];
  // A pipe's requests are accepted in order.
  const Cycle earliest = std::max(cycle, pipe.last_accept);
  MemoryResponse out;
  *granted = false;
  if (pipe.l1) {
    CacheLevel& l1 = *pipe.l1;
    const int hit_latency = l1.config().hit_latency;
    ++l1_stats.requests;
    l1_stats.bytes_requested += r.bytes;
    const std::optional<Cycle> fill = l1.find(r.address);
    if (fill) {
      const bool merge = *fill > earliest;
      out.accepted = earliest;
      out.data = std::max(earliest, *fill) + hit_latency;
      out.served_by = merge ? ServedBy::kL1Merge : ServedBy::kL1Hit;
      ++(merge ? l1_stats.merges : l1_stats.hits);
    } else {
      const Cycle with_mshr = l1.mshr_free(earliest);
      l1_stats.mshr_stall += with_mshr - earliest;
      const int line = l1.config().line_bytes;
      const Path::Answer below =
          path.serve(with_mshr, l1.line_address(r.address), line, stats_.l2, stats_.queue_stall);
      // The fill is the cycle the line arrives; the texel leaves hit_latency later.
      l1.allocate(r.address, below.data);
      ++l1_stats.misses;
      l1_stats.bytes_fetched += line;
      out.accepted = below.accepted;
      out.data = below.data + hit_latency;
      out.served_by = below.served_by;
      *granted = true;
    }
  } else {
    const Path::Answer below =
        path.serve(earliest, r.address, r.bytes, stats_.l2, stats_.queue_stall);
    out.accepted = below.accepted;
    out.data = below.data;
    out.served_by = below.served_by;
    *granted = true;
  }
  out.ready = std::max(out.data, pipe.last_ready + config_.response_interval);
  pipe.last_accept = out.accepted;
  pipe.last_ready = out.ready;
  ++stats_.requests;
  stats_.bytes_requested += r.bytes;
  stats_.accept_delay.add(out.accepted - cycle);
  stats_.response_delay.add(out.ready - cycle);
  return out;
}

std::vector<MemoryResponse> MemorySystem::arbitrate(Cycle cycle,
                                                    const std::vector<MemoryRequest>& requests) {
  if (cycle < last_cycle_) {
    throw std::invalid_argument("MemorySystem: cycle " + std::to_string(cycle) +
                                " is before the previous one, " + std::to_string(last_cycle_));
  }
  const int line = config_.l1.bytes > 0 ? config_.l1.line_bytes : 0;
  for (const MemoryRequest& r : requests) {
    if (r.pipe < 0 || r.pipe >= config_.pipes) {
      throw std::invalid_argument("MemorySystem: pipe " + std::to_string(r.pipe) +
                                  " of a system of " + std::to_string(config_.pipes));
    }
    if (r.bytes < 1 || r.bytes > 8 || (r.bytes & (r.bytes - 1)) != 0) {
      throw std::invalid_argument("MemorySystem: a texel word of " + std::to_string(r.bytes) +
                                  " bytes (1, 2, 4 or 8)");
    }
    // Texel words sit at multiples of their size, so none straddles a line.
    if (r.address % static_cast<std::uint64_t>(r.bytes) != 0 || (line > 0 && r.bytes > line)) {
      throw std::invalid_argument("MemorySystem: a " + std::to_string(r.bytes) +
                                  "-byte word at address " + std::to_string(r.address) +
                                  " is not aligned within one line");
    }
  }
  last_cycle_ = cycle;
  std::vector<MemoryResponse> out(requests.size());
  // Pipes in round-robin order from the pointer; each pipe's requests
  // together, in the order given.
  std::vector<std::size_t> order(requests.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto rank = [this, &requests](std::size_t i) {
    return (requests[i].pipe - pointer_ + config_.pipes) % config_.pipes;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&rank](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  int last_granted = -1;
  for (std::size_t i : order) {
    bool granted = false;
    out[i] = serve(cycle, requests[i], &granted);
    if (granted) last_granted = requests[i].pipe;
  }
  // The pointer moves past the last pipe granted on this cycle.
  if (last_granted >= 0) pointer_ = (last_granted + 1) % config_.pipes;
  return out;
}

MemoryResponse MemorySystem::request(Cycle cycle, const MemoryRequest& r) {
  return arbitrate(cycle, {r})[0];
}

void MemorySystem::record_busy(BusyTimeline* timeline) {
  for (const auto& path : paths_) path->dram.record_busy(timeline);
}

const MemorySystemStats& MemorySystem::stats() const {
  stats_.memory = MemoryStats{};
  for (const auto& path : paths_) stats_.memory += path->dram.stats();
  return stats_;
}

const char* to_string(ServedBy s) {
  switch (s) {
    case ServedBy::kL1Hit:
      return "l1_hit";
    case ServedBy::kL1Merge:
      return "l1_merge";
    case ServedBy::kL2Hit:
      return "l2_hit";
    case ServedBy::kL2Merge:
      return "l2_merge";
    case ServedBy::kMemory:
      return "memory";
  }
  return "memory";
}

}  // namespace bm::tlm
