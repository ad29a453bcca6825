#include "bm/cli/what_if.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "bm/cli/number_text.hpp"
#include "bm/cli/option_values.hpp"

namespace bm::cli {

namespace {

std::string change_text(const std::string& key, long long from, long long to) {
  return key + " " + std::to_string(from) + " -> " + std::to_string(to);
}

// 0.4, not 0.400000.
std::string shortest(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

int half_up(int v) { return v + (v + 1) / 2; }  // 50% more, rounded up

}  // namespace

std::vector<WhatIfChange> what_if_changes(const model::Params& p) {
  const model::MicroArchParams& m = p.microarchitecture;
  const bool shared = m.memory_system.kind == model::MemorySystemKind::kShared;
  std::vector<WhatIfChange> out;
  const auto add = [&](std::string name, std::string description, model::Params changed) {
    try {
      model::validate(changed);
    } catch (const model::ParamError&) {
      return;  // beyond a limit of the hardware: not a change one could make
    }
    out.push_back({std::move(name), std::move(description), std::move(changed)});
  };

  {
    model::Params q = p;
    ++q.microarchitecture.pipes;
    add("pipes", "one more pipe (" + change_text("microarchitecture.pipes", m.pipes, m.pipes + 1) + ")",
        q);
  }
  {
    model::Params q = p;
    model::MicroArchParams& n = q.microarchitecture;
    for (model::StageTiming* t : {&n.l1, &n.l2, &n.a1, &n.a3}) t->fifo_depth = half_up(t->fifo_depth);
    n.a2_fifo_depth = half_up(n.a2_fifo_depth);
    add("fifos",
        "every FIFO 50% deeper (L1 " + std::to_string(m.l1.fifo_depth) + " -> " +
            std::to_string(n.l1.fifo_depth) + ", L2 " + std::to_string(m.l2.fifo_depth) + " -> " +
            std::to_string(n.l2.fifo_depth) + ", A1 " + std::to_string(m.a1.fifo_depth) + " -> " +
            std::to_string(n.a1.fifo_depth) + ", A2 " + std::to_string(m.a2_fifo_depth) + " -> " +
            std::to_string(n.a2_fifo_depth) + ", A3 " + std::to_string(m.a3.fifo_depth) + " -> " +
            std::to_string(n.a3.fifo_depth) + ")",
        q);
  }
  {
    model::Params q = p;
    if (shared) {
      int& b = q.microarchitecture.memory_system.bytes_per_cycle;
      b *= 2;
      add("bandwidth",
          "twice the memory bandwidth (" +
              change_text("memory_system.bytes_per_cycle", m.memory_system.bytes_per_cycle, b) + ")",
          q);
    } else {
      int& b = q.microarchitecture.memory_bytes_per_cycle;
      b *= 2;
      add("bandwidth",
          "twice the memory bandwidth (" +
              change_text("microarchitecture.memory_bytes_per_cycle", m.memory_bytes_per_cycle, b) +
              ")",
          q);
    }
  }
  {
    model::Params q = p;
    if (shared && m.memory_system.l1.bytes > 0) {
      int& b = q.microarchitecture.memory_system.l1.bytes;
      b *= 2;
      add("cache",
          "twice the L1 texel cache per pipe (" +
              change_text("memory_system.l1.bytes", m.memory_system.l1.bytes, b) + ")",
          q);
    } else if (!shared && m.cache_bytes > 0) {
      int& b = q.microarchitecture.cache_bytes;
      b *= 2;
      add("cache",
          "twice the texel cache (" + change_text("microarchitecture.cache_bytes", m.cache_bytes, b) +
              ")",
          q);
    }
  }
  {
    model::Params q = p;
    if (shared) {
      model::DramParams& d = q.microarchitecture.memory_system.dram;
      const model::DramParams& was = m.memory_system.dram;
      if (was.row_miss_latency > 1) {
        d.row_hit_latency = std::max(1, was.row_hit_latency / 2);
        d.row_miss_latency = std::max(1, was.row_miss_latency / 2);
        add("latency",
            "half the memory latency (memory_system.dram row hit " +
                std::to_string(was.row_hit_latency) + " -> " + std::to_string(d.row_hit_latency) +
                ", row miss " + std::to_string(was.row_miss_latency) + " -> " +
                std::to_string(d.row_miss_latency) + ")",
            q);
      }
    } else if (m.memory_latency > 1) {
      q.microarchitecture.memory_latency = m.memory_latency / 2;
      add("latency",
          "half the memory latency (" +
              change_text("microarchitecture.memory_latency", m.memory_latency,
                          q.microarchitecture.memory_latency) +
              ")",
          q);
    }
  }
  for (const auto& [stage, member] :
       {std::pair{"l1", &model::PipeParams::l1}, std::pair{"l2", &model::PipeParams::l2},
        std::pair{"a1", &model::PipeParams::a1}, std::pair{"a3", &model::PipeParams::a3}}) {
    const model::StageTiming& t = m.*member;
    if (t.ii <= 1) continue;
    model::Params q = p;
    (q.microarchitecture.*member).ii = 1;
    add(std::string("ii-") + stage,
        std::string(stage) + " fully pipelined (" +
            change_text(std::string("microarchitecture.") + stage + "_ii", t.ii, 1) + ")",
        q);
  }
  if (m.sink_ready_probability < 1.0) {
    model::Params q = p;
    q.microarchitecture.sink_ready_probability = 1.0;
    add("sink",
        "a sink that is always ready (microarchitecture.sink_ready_probability " +
            shortest(m.sink_ready_probability) + " -> 1; the consumer, not the pipe)",
        q);
  }
  return out;
}

std::vector<WhatIfOutcome> run_what_if(
    const model::Params& p, bm::tlm::Cycle base_cycles,
    const std::function<bm::tlm::Cycle(const model::Params&, const std::string&)>& run_one) {
  const std::vector<WhatIfChange> changes = what_if_changes(p);
  if (changes.empty()) {
    throw UsageError("--what-if: no change applies to this parameter set (every one is beyond a "
                     "limit of the hardware); nothing to vary");
  }
  std::vector<WhatIfOutcome> out;
  for (const WhatIfChange& c : changes) {
    const bm::tlm::Cycle cycles = run_one(c.params, c.name);
    out.push_back({c.name, c.description, cycles,
                   cycles > 0 ? static_cast<double>(base_cycles) / static_cast<double>(cycles) : 0.0});
  }
  std::stable_sort(out.begin(), out.end(), [](const WhatIfOutcome& a, const WhatIfOutcome& b) {
    return a.speedup > b.speedup;
  });
  return out;
}

nlohmann::ordered_json what_if_json(const std::vector<WhatIfOutcome>& outcomes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const WhatIfOutcome& o : outcomes) {
    j.push_back({{"change", o.name},
                 {"description", o.description},
                 {"cycles", o.cycles},
                 {"speedup", o.speedup}});
  }
  return j;
}

void print_what_if(std::ostream& out, const std::vector<WhatIfOutcome>& outcomes,
                   bm::tlm::TimingMode mode) {
  out << "  what if (the frame rerun, " << bm::tlm::to_string(mode)
      << " timing, with each change alone; best first):\n";
  for (const WhatIfOutcome& o : outcomes) {
    out << "    " << std::right << std::setw(7) << fixed(o.speedup, 3) << "x " << std::setw(12)
        << o.cycles << " cycles  " << o.description << "\n";
  }
}

}  // namespace bm::cli
