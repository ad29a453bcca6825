#include "bm/tlm/memory_system_config.hpp"

namespace bm::tlm {

void validate(const MemorySystemConfig& c) {
  if (c.pipes < 1 || c.pipes > kMaxMemoryPipes) {
    throw model::ParamError("memory_system.pipes: " + std::to_string(c.pipes) + " is outside [1, " +
                            std::to_string(kMaxMemoryPipes) + "]");
  }
  model::validate(static_cast<const model::MemoryHierarchyParams&>(c));
  if (c.response_interval < 0 || c.response_interval > 1000) {
    throw model::ParamError("memory_system.response_interval: " +
                            std::to_string(c.response_interval) + " is outside [0, 1000]");
  }
}

MemorySystemConfig private_port_config(const model::MicroArchParams& m) {
  MemorySystemConfig c;
  c.pipes = m.pipes;
  c.private_paths = true;
  c.l1.bytes = m.cache_bytes;
  c.l1.line_bytes = m.cache_line_bytes;
  c.l1.ways = m.cache_ways;
  c.l1.replacement = Replacement::kLru;
  c.l1.hit_latency = m.cache_hit_latency;
  c.l1.mshrs = kMaxMshrs;
  c.l2.bytes = 0;
  c.bytes_per_cycle = m.memory_bytes_per_cycle;
  c.queue_depth = kMaxQueueDepth;
  // One latency: the bank and row never change a cycle. One bank, and a row
  // as wide as allowed, so that the row bookkeeping stays trivial.
  c.dram.banks = 1;
  c.dram.row_bytes = 1 << 20;
  c.dram.row_hit_latency = m.memory_latency;
  c.dram.row_miss_latency = m.memory_latency;
  c.response_interval = 1;
  c.seed = static_cast<std::uint64_t>(m.seed);
  return c;
}

MemorySystemConfig memory_system_config(const model::Params& p) {
  const model::MicroArchParams& m = p.microarchitecture;
  if (m.memory_system.kind == model::MemorySystemKind::kPrivate) return private_port_config(m);
  MemorySystemConfig c;
  static_cast<model::MemoryHierarchyParams&>(c) = m.memory_system;
  c.pipes = m.pipes;
  c.response_interval = 1;
  c.private_paths = false;
  c.seed = static_cast<std::uint64_t>(m.seed);
  return c;
}

}  // namespace bm::tlm
