#include "bm/cli/memory_report.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "bm/cli/number_text.hpp"

namespace bm::cli {

namespace {

using nlohmann::ordered_json;
using tlm::CacheStats;
using tlm::DelayHistogram;

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

std::string percent(double share) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * share << "%";
  return s.str();
}

ordered_json cache_json(const CacheStats& c) {
  return {{"requests", c.requests},
          {"hits", c.hits},
          {"merges", c.merges},
          {"misses", c.misses},
          {"hit_rate_percent", 100.0 * c.hit_rate()},
          {"bytes_requested", c.bytes_requested},
          {"bytes_fetched", c.bytes_fetched},
          {"mshr_stall_cycles", c.mshr_stall}};
}

ordered_json histogram_json(const DelayHistogram& h) {
  ordered_json bins = ordered_json::array();
  for (std::size_t i = 0; i < h.bins().size(); ++i) {
    const int b = static_cast<int>(i);
    bins.push_back({{"low", DelayHistogram::bin_low(b)},
                    {"high", DelayHistogram::bin_high(b)},
                    {"count", h.bins()[i]}});
  }
  return {{"count", h.count()}, {"mean", h.mean()}, {"max", h.max()}, {"bins", bins}};
}

// "0:812 1:40 2-3:17 ..." : the histogram's bins on one line.
std::string histogram_text(const DelayHistogram& h) {
  std::ostringstream s;
  for (std::size_t i = 0; i < h.bins().size(); ++i) {
    if (h.bins()[i] == 0) continue;
    const int b = static_cast<int>(i);
    const tlm::Cycle lo = DelayHistogram::bin_low(b);
    const tlm::Cycle hi = DelayHistogram::bin_high(b);
    s << (s.tellp() > 0 ? " " : "") << lo;
    if (hi != lo) s << "-" << hi;
    s << ":" << h.bins()[i];
  }
  return s.str();
}

}  // namespace

double memory_busy_share(const tlm::SimulationResult& s, const model::Params& /*p*/) {
  // Over the cycles the memories worked: a transfer longer than the memory
  // latency (a 4096-byte line at 1 byte a cycle) holds the bus past the data
  // and so, at the end, past the frame's last cycle.
  const tlm::Cycle span = std::max(s.cycles, s.memory_busy.end());
  if (span == 0 || s.memory_channels == 0) return 0.0;
  return static_cast<double>(s.memory_busy.total()) /
         (static_cast<double>(span) * s.memory_channels);
}

std::int64_t texel_requests(const tlm::SimulationResult& s, const model::Params& p) {
  if (s.memory_system) return s.memory_system->requests;
  return p.microarchitecture.cache_bytes > 0 ? s.cache_hits + s.cache_misses : s.memory_requests;
}

BoundVerdict bound_verdict(const tlm::SimulationResult& s, const model::Params& p,
                          const tlm::Bottleneck* limit) {
  BoundVerdict v;
  const double cycles = static_cast<double>(s.cycles);
  const int pipes = p.microarchitecture.pipes;
  v.memory_share = memory_busy_share(s, p);
  v.fetch_share = ratio(static_cast<double>(texel_requests(s, p)), cycles * pipes);
  for (const tlm::StageReport& st : s.stages) {
    if (st.utilization > v.compute_share) {
      v.compute_share = st.utilization;
      v.busiest_stage = st.name;
    }
  }
  const double source =
      ratio(static_cast<double>(s.fragments) * p.microarchitecture.source_interval, cycles * pipes);
  if (source > v.compute_share) {
    v.compute_share = source;
    v.busiest_stage = "source";
  }
  const double top = std::max({v.memory_share, v.fetch_share, v.compute_share});
  if (top < kBoundShare) {
    v.verdict = "latency-bound";
    std::string waits_for = "the frame waits more than it works";
    if (limit != nullptr) {
      const std::string held = " on " + percent(limit->share) + " of the cycles";
      switch (limit->use) {
        case tlm::CycleUse::kBlocked:
          v.verdict = "sink-bound";
          waits_for = "the sink's ready pattern held the fragments" + held;
          break;
        case tlm::CycleUse::kIi:
          v.verdict = "interval-bound";
          waits_for = limit->stage + "'s initiation interval held its items" + held;
          break;
        case tlm::CycleUse::kSetup:
          v.verdict = "set-up-bound";
          waits_for = "L2 waited for L1's triangle set-ups" + held;
          break;
        case tlm::CycleUse::kMemory:
          waits_for = "A3 waited for texels" + held + "; memory latency the A2 FIFO does not hide";
          break;
        default:
          v.verdict = "source-bound";
          waits_for = "no stage loses cycles; the rasterizer's rate sets the frame's";
      }
    }
    v.explanation = "no unit is busy on " + percent(kBoundShare) + " of the cycles (memory bus " +
                    percent(v.memory_share) + ", texel port " + percent(v.fetch_share) +
                    ", busiest stage " + v.busiest_stage + " " + percent(v.compute_share) +
                    "): " + waits_for;
  } else if (top == v.memory_share) {
    v.verdict = "memory-bound";
    v.explanation = "the memory's data bus is busy on " + percent(v.memory_share) +
                    " of the cycles; more bandwidth, a larger cache or a tiled layout would help";
  } else if (top == v.fetch_share) {
    v.verdict = "fetch-bound";
    v.explanation = "A2's texel port sends a request on " + percent(v.fetch_share) +
                    " of the cycles (one a cycle per pipe); a wider fetch or more pipes would help";
  } else {
    v.verdict = "compute-bound";
    v.explanation = "the busiest stage, " + v.busiest_stage + ", works on " +
                    percent(v.compute_share) + " of the cycles; the memory would not help";
  }
  return v;
}

ordered_json memory_system_json(const tlm::SimulationResult& s) {
  if (!s.memory_system) return nullptr;
  const tlm::MemorySystemStats& m = *s.memory_system;
  const double fragments = static_cast<double>(s.fragments);
  ordered_json j;
  j["requests"] = m.requests;
  j["requests_per_fragment"] = ratio(static_cast<double>(m.requests), fragments);
  j["bytes_requested"] = m.bytes_requested;
  j["memory_bytes_per_fragment"] = ratio(static_cast<double>(m.memory.bytes), fragments);
  ordered_json l1 = ordered_json::array();
  for (const CacheStats& c : m.l1) l1.push_back(cache_json(c));
  j["l1_total"] = cache_json(m.l1_total());
  j["l1_per_pipe"] = l1;
  j["l2"] = m.l2.requests > 0 ? cache_json(m.l2) : ordered_json(nullptr);
  j["memory"] = {{"requests", m.memory.requests},
                 {"bytes", m.memory.bytes},
                 {"busy_cycles", m.memory.busy_cycles},
                 {"utilization_percent", 100.0 * memory_busy_share(s, {})},
                 {"row_hit_rate_percent", 100.0 * m.memory.row_hit_rate()},
                 {"row_conflicts", m.memory.row_conflicts},
                 {"queue_delay", histogram_json(m.memory.queue_delay)}};
  j["queue_full_stall_cycles"] = m.queue_stall;
  j["accept_delay"] = histogram_json(m.accept_delay);
  j["response_delay"] = histogram_json(m.response_delay);
  return j;
}

ordered_json verdict_json(const BoundVerdict& v) {
  return {{"verdict", v.verdict},
          {"memory_bus_percent", 100.0 * v.memory_share},
          {"texel_port_percent", 100.0 * v.fetch_share},
          {"busiest_stage", v.busiest_stage},
          {"busiest_stage_percent", 100.0 * v.compute_share},
          {"explanation", v.explanation}};
}

void print_memory_system(std::ostream& out, const tlm::SimulationResult& s) {
  if (!s.memory_system) return;
  const tlm::MemorySystemStats& m = *s.memory_system;
  const double fragments = static_cast<double>(s.fragments);
  const CacheStats l1 = m.l1_total();
  out << "  memory system (shared): " << fixed(ratio(static_cast<double>(m.requests), fragments), 2)
      << " texel requests and " << fixed(ratio(static_cast<double>(m.memory.bytes), fragments), 2)
      << " memory bytes per fragment\n";
  if (l1.requests > 0) {
    out << "    L1 (per pipe): hit rate " << fixed(100.0 * l1.hit_rate(), 2) << "% (" << l1.hits
        << " hits, " << l1.merges << " merges, " << l1.misses << " misses)\n";
  }
  if (m.l2.requests > 0) {
    out << "    L2 (shared): hit rate " << fixed(100.0 * m.l2.hit_rate(), 2) << "% (" << m.l2.hits
        << " hits, " << m.l2.merges << " merges, " << m.l2.misses << " misses)\n";
  }
  out << "    memory: " << m.memory.requests << " requests, " << m.memory.bytes
      << " bytes, bus busy " << fixed(100.0 * memory_busy_share(s, {}), 1) << "%, row hits "
      << fixed(100.0 * m.memory.row_hit_rate(), 1) << "%\n";
  out << "    queueing: accept delay mean " << fixed(m.accept_delay.mean(), 2) << " (max "
      << m.accept_delay.max() << "), memory queue mean " << fixed(m.memory.queue_delay.mean(), 2)
      << " (max " << m.memory.queue_delay.max() << ") cycles; queue histogram "
      << histogram_text(m.memory.queue_delay) << "\n";
  out << "    response delay mean " << fixed(m.response_delay.mean(), 2) << " cycles; histogram "
      << histogram_text(m.response_delay) << "\n";
}

void print_verdict(std::ostream& out, const BoundVerdict& v) {
  out << "  verdict: " << v.verdict << ": " << v.explanation << "\n";
}

}  // namespace bm::cli
