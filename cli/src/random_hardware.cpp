#include "bm/cli/random_hardware.hpp"

#include <algorithm>
#include <array>

#include "bm/model/params_json.hpp"
#include "bm/model/rtl_build.hpp"

namespace bm::cli {

namespace {

// splitmix64: a small generator whose sequence is fixed by its definition,
// unlike the standard library's distributions, so that a seed draws the same
// configurations with any compiler.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi]; lo when hi < lo.
  int in(int lo, int hi) {
    if (hi <= lo) return lo;
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  template <typename T, std::size_t N>
  T one_of(const std::array<T, N>& v) {
    return v[static_cast<std::size_t>(in(0, static_cast<int>(N) - 1))];
  }

 private:
  std::uint64_t state_;
};

constexpr std::array<model::Rounding, 3> kRoundings{
    model::Rounding::kTruncate, model::Rounding::kRoundHalfUp, model::Rounding::kConvergent};

// A stage padded 0..3 cycles beyond its unit, ii 1..max_ii, and a FIFO from
// one entry (a stage that issues once per round trip) to two beyond full
// throughput.
void draw_stage(Draw& d, model::StageTiming& t, int unit_latency, int max_ii) {
  t.latency = std::max(1, unit_latency + d.in(0, 3));
  t.ii = d.chance(0.7) ? 1 : d.in(2, max_ii);
  t.fifo_depth = d.chance(0.6) ? t.latency + d.in(1, 2) : d.in(1, t.latency + 2);
}

model::Params draw_once(Draw& d) {
  model::Params p;
  model::HostParams& h = p.host;
  model::LightUnitParams& l = p.light_unit;
  model::AngularUnitParams& a = p.angular_unit;
  model::MicroArchParams& m = p.microarchitecture;

  a.angle_bits = d.in(8, 16);
  a.cordic_frac_bits = d.in(8, 24);
  a.cordic_iterations = d.in(4, std::min(20, a.cordic_frac_bits));
  a.cordic_guard_bits = d.in(0, 6);
  a.cordic_rounding = d.one_of(kRoundings);
  a.cos_addr_bits = d.in(4, std::min(12, a.angle_bits - 2));
  a.cos_entry_bits = d.in(6, 16);
  a.shade_frac_bits = d.in(6, 16);
  a.shade_rounding = d.one_of(kRoundings);
  a.spec_addr_bits = d.in(3, std::min(12, a.shade_frac_bits));
  a.spec_entry_bits = d.in(6, 16);
  a.output_bits = d.in(4, 12);
  a.output_rounding = d.one_of(kRoundings);
  a.sampler = d.one_of(std::array<golden::SamplerMode, 4>{
      golden::SamplerMode::kNearest, golden::SamplerMode::kNearest, golden::SamplerMode::kBilinear,
      golden::SamplerMode::kTrilinear});

  h.frame_bits = d.in(8, 24);
  h.vector_bits = d.in(8, 24);
  h.bary_frac_bits = d.in(8, 24);
  h.texel_theta_bits = d.in(4, std::min(12, a.angle_bits - 2));
  h.texel_phi_bits = d.in(4, std::min(12, a.angle_bits));
  h.coef_frac_bits = d.in(4, 16);
  h.texel_vector_bits = d.in(6, 12);
  h.uv_frac_bits = d.in(8, 16);
  h.lod_frac_bits = d.in(0, 6);

  l.domain = d.chance(0.25) ? model::Domain::kAngle : model::Domain::kVector;
  l.vertex_bits = d.in(8, 24);
  l.vertex_rounding = d.one_of(kRoundings);
  l.interp_bits = d.in(8, 26);
  l.interp_rounding = d.one_of(kRoundings);
  l.renormalize =
      l.domain == model::Domain::kAngle
          ? model::Renormalize::kOff
          : d.one_of(std::array<model::Renormalize, 3>{
                model::Renormalize::kOff, model::Renormalize::kNewton, model::Renormalize::kTable});
  l.renorm_addr_bits = d.in(4, std::min(12, 2 * (l.interp_bits - 2)));
  l.renorm_entry_bits = d.in(8, 20);
  l.renorm_rounding = d.one_of(kRoundings);

  // Pipes multiply the verilated design; three are enough to exercise the
  // arbitration between them.
  m.pipes = d.one_of(std::array<int, 6>{1, 1, 1, 2, 2, 3});
  m.l1.ii = d.in(1, 3);  // 2 and up: the shared rotator
  const model::RtlUnitLatencies unit = model::rtl_unit_latencies(p);
  model::StageTiming l1 = m.l1;
  draw_stage(d, l1, unit.l1, 3);
  l1.ii = m.l1.ii;
  m.l1 = l1;
  draw_stage(d, m.l2, unit.l2, 2);
  draw_stage(d, m.a1, unit.a1, 2);
  draw_stage(d, m.a3, unit.a3, 2);
  m.a2_fifo_depth = d.in(2, 32);
  m.state_buffers = d.in(1, 2);
  m.table_write_rate = d.in(1, std::min(8, 64 / a.spec_entry_bits));

  // The environment: backpressure and bubbles in most runs, and one of the
  // texture memories.
  m.sink_ready_probability = d.chance(0.2) ? 1.0 : d.uniform(0.3, 0.95);
  m.source_bubble_probability = d.chance(0.2) ? 0.0 : d.uniform(0.0, 0.5);
  m.seed = d.in(1, 999999);  // what a parameter file can hold
  m.memory_latency = d.in(1, 40);
  m.memory_bytes_per_cycle = d.one_of(std::array<int, 4>{2, 4, 8, 16});
  if (d.chance(0.3)) {
    m.memory_system.kind = model::MemorySystemKind::kShared;
    m.memory_system.l1.bytes = d.one_of(std::array<int, 3>{1024, 4096, 16384});
  } else if (d.chance(0.5)) {
    m.cache_line_bytes = d.one_of(std::array<int, 2>{32, 64});
    m.cache_ways = d.one_of(std::array<int, 3>{1, 2, 4});
    m.cache_bytes = m.cache_line_bytes * m.cache_ways * d.one_of(std::array<int, 3>{16, 32, 64});
  }
  return p;
}

}  // namespace

RandomHardware draw_random_hardware(std::uint64_t seed, int index) {
  // One generator per configuration, seeded from both, so that configuration
  // k does not depend on how many came before.
  Draw d(seed * 0xD1B54A32D192ED03ull + static_cast<std::uint64_t>(index));
  RandomHardware r;
  r.index = index;
  for (;;) {
    model::Params p = draw_once(d);
    std::string why;
    try {
      model::validate(p);
      why = model::rtl_pipe_latency_error(p);
    } catch (const model::ParamError& e) {
      why = e.what();
    }
    if (why.empty()) {
      r.params = p;
      return r;
    }
    ++r.redraws;
    r.refusals.push_back(why);
  }
}

std::vector<RandomHardware> draw_random_hardware_set(std::uint64_t seed, int count) {
  std::vector<RandomHardware> v;
  for (int k = 0; k < count; ++k) v.push_back(draw_random_hardware(seed, k));
  return v;
}


}  // namespace bm::cli
