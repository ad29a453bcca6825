#include "bm/tlm/simulator.hpp"

#include <tlm_utils/tlm_quantumkeeper.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "bm/tlm/angle_unit_module.hpp"
#include "bm/tlm/fragment_window.hpp"
#include "bm/tlm/light_unit_module.hpp"
#include "bm/tlm/shade_unit_module.hpp"
#include "bm/tlm/shared_memory_module.hpp"
#include "bm/tlm/sim_context.hpp"
#include "bm/tlm/source_module.hpp"
#include "bm/tlm/texel_cache_module.hpp"
#include "bm/tlm/texel_fetch_module.hpp"
#include "bm/tlm/texture_memory_module.hpp"

namespace bm::tlm {

namespace {

struct Pipe {
  PipeContext context;
  std::unique_ptr<SourceModule> source;
  std::unique_ptr<LightUnitModule> light;
  std::unique_ptr<AngleUnitModule> angle;
  std::unique_ptr<TexelFetchModule> fetch;
  std::unique_ptr<TexelCacheModule> cache;
  std::unique_ptr<TextureMemoryModule> memory;
  std::unique_ptr<ShadeUnitModule> shade;
  std::unique_ptr<SinkModule> sink;
};

void add_stage(std::vector<StageReport>& stages, const std::string& name, const StageTimer& t,
               Cycle cycles) {
  StageReport* r = nullptr;
  for (StageReport& s : stages) {
    if (s.name == name) r = &s;
  }
  if (r == nullptr) {
    stages.push_back({});
    r = &stages.back();
    r->name = name;
    r->fifo_depth = t.timing().fifo_depth;
  }
  const StageStats& s = t.stats();
  r->items += s.items;
  r->ii_stall += s.ii_stall;
  r->credit_stall += s.credit_stall;
  r->peak_occupancy = std::max(r->peak_occupancy, s.peak_occupancy);
  r->utilization += cycles > 0 ? static_cast<double>(s.items) * t.timing().ii / cycles : 0.0;
}

void add_counters(model::DatapathCounters& to, const model::DatapathCounters& c) {
  to.triangles += c.triangles;
  to.fragments += c.fragments;
  to.l1_saturated += c.l1_saturated;
  to.l2_saturated += c.l2_saturated;
  to.renorm_saturated += c.renorm_saturated;
  to.a3_saturated += c.a3_saturated;
  to.output_clipped += c.output_clipped;
}

}  // namespace

void require_simulated(const model::Params& p, const model::HostStream& host) {
  if (p.angular_unit.sampler != golden::SamplerMode::kNearest && host.mips == nullptr) {
    throw model::ParamError("angular_unit.sampler: " + golden::to_string(p.angular_unit.sampler) +
                            ": the stream has no mip chain for the filtering A2");
  }
}

std::size_t exact_batch_limit(const model::MicroArchParams& m) {
  const int depth = std::min({m.l2.fifo_depth, m.a1.fifo_depth, m.a2_fifo_depth, m.a3.fifo_depth});
  return static_cast<std::size_t>(std::max(depth, 1));
}

std::string to_string(TimingMode m) { return m == TimingMode::kExact ? "exact" : "loose"; }

SimulationResult simulate(const model::HostStream& host, const model::Params& p,
                          const SimulationOptions& options) {
  model::HostStreamFeed feed(host);
  return simulate(feed, p, options);
}

SimulationResult simulate(model::FragmentFeed& feed, const model::Params& p,
                          const SimulationOptions& options) {
  model::validate(p);
  const model::HostStream& host = feed.host();
  require_simulated(p, host);
  const auto wall_start = std::chrono::steady_clock::now();
  fresh_simulation_context();
  const model::MicroArchParams& m = p.microarchitecture;
  const bool exact = options.mode == TimingMode::kExact;
  const Clock clock{sc_core::sc_time(1e3 / m.clock_mhz, sc_core::SC_NS)};
  tlm_utils::tlm_quantumkeeper::set_global_quantum(clock.at(options.quantum_cycles));

  SimulationResult r;
  r.mode = options.mode;
  r.fragments = feed.fragments();
  if (options.records) {
    r.records.codes.assign(static_cast<std::size_t>(r.fragments), 0);
    r.records.stamps.assign(static_cast<std::size_t>(r.fragments), {});
  }
  FragmentWindow window(feed, m.pipes, host.width, host.height);
  const auto accepted = [&](const FragmentToken& t) {
    window.set_code(t.index, t.code);
    if (options.records) {
      r.records.codes[static_cast<std::size_t>(t.index)] = t.code;
      r.records.stamps[static_cast<std::size_t>(t.index)] = t.stamps;
    }
    if (options.on_fragment) options.on_fragment(t.pipe, t.stamps, *t.fragment);
  };
  const std::size_t batch =
      exact ? (options.exact_batch == 0 ? exact_batch_limit(m)
                                        : std::min(options.exact_batch, exact_batch_limit(m)))
            : options.loose_batch;
  // What L2, A1, A2 and A3 accept before their pops come back (no credits
  // loosely timed).
  const std::int64_t timer_batch = exact ? static_cast<std::int64_t>(batch) : 1;
  std::vector<std::int64_t> done(static_cast<std::size_t>(m.pipes), 0);
  // TIMING.md section 11: one memory system for all pipes, whose pipes then
  // run as threads (SharedMemoryModule waits for the others' requests).
  const bool shared = m.memory_system.kind == model::MemorySystemKind::kShared;
  std::unique_ptr<SharedMemoryModule> shared_memory;
  if (shared) {
    shared_memory = std::make_unique<SharedMemoryModule>("memory_system", p, host, clock);
    shared_memory->record_busy(&r.memory_busy);
    r.memory_channels = shared_memory->config().private_paths ? m.pipes : 1;
  } else {
    r.memory_channels = m.pipes;
  }
  std::vector<std::unique_ptr<Pipe>> pipes;
  for (int i = 0; i < m.pipes; ++i) {
    auto pipe = std::make_unique<Pipe>();
    pipe->context = {&p, &host, clock, i, exact, timer_batch, {}, &r.memory_busy};
    PipeContext& c = pipe->context;
    const std::string n = "pipe" + std::to_string(i) + "_";
    auto progress = [&, i](std::int64_t sent) {
      done[static_cast<std::size_t>(i)] = sent;
      if (!options.progress) return;
      std::int64_t all = 0;
      for (std::int64_t d : done) all += d;
      options.progress(all, r.fragments);
    };
    pipe->source = std::make_unique<SourceModule>((n + "source").c_str(), c, window, m.pipes, batch,
                                                  progress, shared, [&shared_memory, i] {
                                                    if (shared_memory) shared_memory->finished(i);
                                                  });
    pipe->light = std::make_unique<LightUnitModule>((n + "light_unit").c_str(), c);
    pipe->angle = std::make_unique<AngleUnitModule>((n + "angle_unit").c_str(), c);
    pipe->fetch = std::make_unique<TexelFetchModule>((n + "texel_fetch").c_str(), c);
    pipe->shade = std::make_unique<ShadeUnitModule>((n + "shade_unit").c_str(), c);
    pipe->sink = std::make_unique<SinkModule>((n + "sink").c_str(), c, accepted);
    pipe->source->out.bind(pipe->light->in);
    pipe->light->out.bind(pipe->angle->in);
    pipe->angle->out.bind(pipe->fetch->in);
    if (shared) {
      pipe->fetch->memory.bind(shared_memory->socket);
    } else if (m.cache_bytes > 0) {
      pipe->memory = std::make_unique<TextureMemoryModule>((n + "texture_memory").c_str(), c);
      pipe->cache = std::make_unique<TexelCacheModule>((n + "texel_cache").c_str(), c);
      pipe->fetch->memory.bind(pipe->cache->in);
      pipe->cache->memory.bind(pipe->memory->socket);
    } else {
      pipe->memory = std::make_unique<TextureMemoryModule>((n + "texture_memory").c_str(), c);
      pipe->fetch->memory.bind(pipe->memory->socket);
    }
    pipe->fetch->out.bind(pipe->shade->in);
    pipe->shade->out.bind(pipe->sink->in);
    pipes.push_back(std::move(pipe));
  }

  sc_core::sc_start();
  window.rethrow_error();
  window.finish();

  Cycle last = -1;
  for (const auto& pipe : pipes) last = std::max(last, pipe->sink->last_accept());
  r.cycles = last + 1;
  for (const auto& pipe : pipes) {
    add_stage(r.stages, "l1", pipe->light->l1(), r.cycles);
    add_stage(r.stages, "l2", pipe->light->l2(), r.cycles);
    add_stage(r.stages, "a1", pipe->angle->timer(), r.cycles);
    add_stage(r.stages, "a2", pipe->fetch->timer(), r.cycles);
    add_stage(r.stages, "a3", pipe->shade->timer(), r.cycles);
    r.stages[1].setup_stall += pipe->light->setup_stall();
    r.stages[3].memory_stall += pipe->fetch->memory_stall();
    if (pipe->memory) {
      r.memory_bytes += pipe->memory->bytes_read();
      r.memory_requests += pipe->memory->requests();
    }
    if (pipe->cache) {
      r.cache_hits += pipe->cache->hits();
      r.cache_misses += pipe->cache->misses();
    }
    add_counters(r.counters, pipe->context.counters);
    const StatePortStats& sp = pipe->source->state_port();
    r.state_port.changes += sp.changes;
    r.state_port.writes += sp.writes;
    r.state_port.wait_cycles += sp.wait_cycles;
    r.state_held_cycles += pipe->source->state_held_cycles();
  }
  if (shared_memory) {
    r.memory_system = shared_memory->stats();
    r.memory_bytes = r.memory_system->memory.bytes;
    r.memory_requests = r.memory_system->memory.requests;
    const CacheStats l1 = r.memory_system->l1_total();
    r.cache_hits = l1.hits + l1.merges;
    r.cache_misses = l1.misses;
  }
  StageReport sink;
  sink.name = "sink";
  for (const auto& pipe : pipes) {
    sink.items += pipe->sink->accepted();
    sink.backpressure_stall += pipe->sink->backpressure_stall();
  }
  sink.utilization = r.cycles > 0 ? static_cast<double>(sink.items) / r.cycles : 0.0;
  r.stages.push_back(sink);
  for (StageReport& s : r.stages) s.utilization /= m.pipes;
  r.triangles = r.stages[0].items;
  r.fragments_per_cycle = r.cycles > 0 ? static_cast<double>(r.fragments) / r.cycles : 0.0;
  r.pixels_per_second = r.fragments_per_cycle * m.clock_mhz * 1e6;

  r.codes = std::move(window.codes());
  r.covered = std::move(window.covered());
  r.peak_window_fragments = window.peak_fragments();
  pipes.clear();
  shared_memory.reset();
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace bm::tlm
