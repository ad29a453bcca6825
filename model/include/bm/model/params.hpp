#pragma once
// The one parameter set of the hardware: every width, table size and rounding
// mode of the datapath. Defaults are the reference configuration; a JSON file
// overrides any subset. Every key is checked, and an impossible combination
// is an error naming the key.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/golden/sampler_mode.hpp"
#include "bm/model/fixed.hpp"
#include "bm/model/memory_system_params.hpp"

namespace bm::model {

enum class Renormalize { kOff, kNewton, kTable };
enum class Domain { kVector, kAngle };

// What the host (rasterizer) hands in. Frame, light and half-vector
// components are signed with 2 integer bits (s2.F, range [-2, 2)), so +1 is
// exact; barycentrics are unsigned u1.F; texel angles are codes of their own
// width; material weights are unsigned u1.F.
struct HostParams {
  int frame_bits = 16;
  int vector_bits = 16;
  int bary_frac_bits = 16;
  int texel_theta_bits = 10;  // theta_n over [0, pi/2)
  int texel_phi_bits = 10;    // phi_n over the full circle
  int coef_frac_bits = 10;    // ambient and specular weights
  // The filtering A2 (DATAPATH.md 5a): texel vector components, the
  // fragment's u and v, and its level of detail.
  int texel_vector_bits = 8;  // s1.(V - 1)
  int uv_frac_bits = 16;      // u0.U
  int lod_frac_bits = 4;      // u4.Lambda
};

// L1 rotate, L2 interpolate, optional renormalization.
struct LightUnitParams {
  int vertex_bits = 16;  // l', h' per vertex, s2.(vertex_bits - 2)
  Rounding vertex_rounding = Rounding::kConvergent;
  int interp_bits = 18;  // interpolated l', h', s2.(interp_bits - 2)
  Rounding interp_rounding = Rounding::kConvergent;
  Renormalize renormalize = Renormalize::kOff;
  int renorm_addr_bits = 8;    // table address (the seed table for newton)
  int renorm_entry_bits = 16;  // 1/sqrt entries, u2.(entry_bits - 2)
  Rounding renorm_rounding = Rounding::kConvergent;
  Domain domain = Domain::kVector;  // interpolate vectors, or angles (Ikedo)
};

// A1 to angles (CORDIC), A2 texel, A3 shade (cosine and specular tables).
struct AngularUnitParams {
  int angle_bits = 12;  // binary angles: the full circle is 2^angle_bits
  int cordic_iterations = 12;
  int cordic_frac_bits = 16;  // fraction bits of the CORDIC x, y datapath
  int cordic_guard_bits = 4;  // extra fraction bits of the angle accumulator
  Rounding cordic_rounding = Rounding::kRoundHalfUp;
  int cos_addr_bits = 10;  // quarter-wave cosine table
  int cos_entry_bits = 12;
  int shade_frac_bits = 12;
  Rounding shade_rounding = Rounding::kRoundHalfUp;
  int spec_addr_bits = 8;  // power table of 2^a + 1 entries, linearly interpolated
  int spec_entry_bits = 12;
  int output_bits = 8;
  Rounding output_rounding = Rounding::kRoundHalfUp;
  // A2: one angular texel (nearest), or a vector blend of 4 (bilinear) or up
  // to 8 (trilinear) texels of the mip chain (DATAPATH.md 5a).
  golden::SamplerMode sampler = golden::SamplerMode::kNearest;
};

// One pipeline stage's timing: a fixed-latency pipeline of `latency` cycles
// accepting one item every `ii` cycles, with an output FIFO of `fifo_depth`
// entries and credit flow control (TIMING.md). The datapath ignores these;
// only the TLM model and the RTL harness know time.
struct StageTiming {
  int latency = 1;
  int ii = 1;
  int fifo_depth = 2;
};

// The pipe's structure, fixed when the RTL is verilated: the number of pipes
// and every stage's timing.
struct PipeParams {
  int pipes = 1;
  StageTiming l1{4, 2, 32};  // per triangle: six rotations on three rotators
  StageTiming l2{3, 1, 4};
  StageTiming a1{27, 1, 28};  // the RTL unit: 2 cordic_iterations + 3 cycles
  StageTiming a3{5, 1, 6};
  // A2 issues one texel request per clock and holds the fragments waiting
  // for their texels in a2_fifo_depth entries.
  int a2_fifo_depth = 24;
  // The programmable state (pipe_state.hpp): 1 buffer (a draw's state
  // waits for the pipe to drain the earlier draws) or 2 (written while the
  // draw before runs); power-table entries per configuration write.
  int state_buffers = 1;
  int table_write_rate = 1;
};

// What surrounds the pipe and may change from run to run of one hardware
// build: the clock the figures are quoted at, the rasterizer's rate, the
// texture memory and its cache, and the sink.
struct EnvironmentParams {
  double clock_mhz = 400.0;
  // The rasterizer offers a pipe one fragment every source_interval cycles,
  // plus seeded one-cycle bubbles with this probability.
  int source_interval = 1;
  double source_bubble_probability = 0.0;
  // The texture memory answers after memory_latency cycles, moving
  // memory_bytes_per_cycle; responses in order.
  int memory_latency = 20;
  int memory_bytes_per_cycle = 4;
  // Texel cache after Kugler (1998): 0 bytes means no cache.
  int cache_bytes = 0;
  int cache_line_bytes = 32;
  int cache_ways = 2;
  int cache_hit_latency = 2;
  // The sink accepts on a cycle with this probability (1: always ready).
  double sink_ready_probability = 1.0;
  int seed = 1;
  // Which texture memory the pipes share (the "memory_system" section):
  // private, the port above per pipe; shared, TIMING.md section 11.
  MemorySystemParams memory_system;
};

// The parameter file's "microarchitecture" section: both parts, so that a
// stage's timing and the memory it waits for are set in one place.
struct MicroArchParams : PipeParams, EnvironmentParams {};

struct Params {
  HostParams host;
  LightUnitParams light_unit;
  AngularUnitParams angular_unit;
  MicroArchParams microarchitecture;

  // The hardware is everything but the environment (host, light_unit,
  // angular_unit and the pipe): what a verilated build fixes.
  const PipeParams& pipe() const { return microarchitecture; }
  const EnvironmentParams& environment() const { return microarchitecture; }
  EnvironmentParams& environment() { return microarchitecture; }
};

// Bytes of one texel word in texture memory: the word's bytes rounded up to
// a power of two (an angular texel for nearest, a vector texel for a filter).
int texel_bytes(const Params& p);
// Bytes of an angular texel's word (T + P bits, rounded so), whatever the
// sampler: texel_bytes(p) for nearest.
int angular_texel_bytes(const Params& p);

// Throws ParamError naming the first offending key.
void validate(const Params& p);
// The filtering A2's widths (DATAPATH.md 5a), host.texel_vector_bits,
// uv_frac_bits and lod_frac_bits: each in range, and the blend's
// V - 1 + 2U + Lambda fraction bits at most 52. Part of validate.
void validate_filter_widths(int texel_vector_bits, int uv_frac_bits, int lod_frac_bits);

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One physical table of the datapath.
struct TableSize {
  std::string name;
  int instances = 1;  // parallel copies needed for one fragment per clock
  std::int64_t entries = 0;
  int entry_bits = 0;
  double bytes() const { return instances * static_cast<double>(entries) * entry_bits / 8.0; }
};
std::vector<TableSize> table_sizes(const Params& p);
double total_table_bytes(const Params& p);

// Limits: each table at most 2^16 entries, in all at most 1 MiB.
inline constexpr int kMaxTableAddrBits = 16;
inline constexpr double kMaxTotalTableBytes = 1024.0 * 1024.0;

std::string to_string(Renormalize r);
std::string to_string(Domain d);
std::optional<Renormalize> parse_renormalize(const std::string& name);
std::optional<Domain> parse_domain(const std::string& name);

}  // namespace bm::model
