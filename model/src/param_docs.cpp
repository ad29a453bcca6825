#include "bm/model/param_docs.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bm/model/params_json.hpp"

namespace bm::model {

namespace {

// The ranges are validate()'s (params.cpp, memory_system_params.cpp); a
// range that depends on another key names it.
const std::vector<ParamDoc> kDocs = {
    // host
    {"host.frame_bits", "bits", "[4, 24]",
     "Width of each tangent-frame component (t, b, n) the host sends per vertex, signed with 2 "
     "integer bits (s2.F)."},
    {"host.vector_bits", "bits", "[4, 24]",
     "Width of each light- and half-vector component the host sends per vertex (s2.F)."},
    {"host.bary_frac_bits", "bits", "[4, 24]",
     "Fraction bits of the two barycentric weights of each fragment word (u1.F)."},
    {"host.texel_theta_bits", "bits", "[2, 16], at most angular_unit.angle_bits - 2",
     "Width of a nearest texel's polar angle theta_n, which spans [0, pi/2)."},
    {"host.texel_phi_bits", "bits", "[2, 16], at most angular_unit.angle_bits",
     "Width of a nearest texel's azimuth phi_n, which spans the full circle."},
    {"host.coef_frac_bits", "bits", "[2, 16]",
     "Fraction bits of the material's ambient and specular weights (u1.F)."},
    {"host.lod_frac_bits", "bits", "[0, 8]",
     "Fraction bits of a filtering fragment's level of detail (u4.Lambda): the trilinear blend "
     "weight between two mip levels."},
    {"host.texel_vector_bits", "bits", "[4, 16]",
     "Width of each component of a filtering sampler's texel vector (s1.(V - 1))."},
    {"host.uv_frac_bits", "bits",
     "[4, 24], with texel_vector_bits - 1 + 2 uv_frac_bits + lod_frac_bits <= 52",
     "Fraction bits of a filtering fragment's texture coordinates u and v (u0.U)."},
    // light_unit
    {"light_unit.vertex_bits", "bits", "[4, 24]",
     "Width of the tangent-space light and half vectors L1 computes per vertex (s2.F)."},
    {"light_unit.vertex_rounding", "name", "truncate|round_half_up|convergent",
     "How L1 rounds the rotated vectors to vertex_bits."},
    {"light_unit.interp_bits", "bits", "[4, 26]",
     "Width of the vectors L2 interpolates across the triangle (s2.F)."},
    {"light_unit.interp_rounding", "name", "truncate|round_half_up|convergent",
     "How L2 rounds the interpolated vectors to interp_bits."},
    {"light_unit.renormalize", "name", "off|newton|table (off in the angle domain)",
     "Whether the interpolated vectors are renormalized: not at all (the angular unit ignores "
     "length), by a table seed and one Newton step, or by a 1/sqrt table."},
    {"light_unit.renorm_addr_bits", "bits", "[3, 16], at most 2 (interp_bits - 2)",
     "Address bits of the renormalization table (the seed table for newton)."},
    {"light_unit.renorm_entry_bits", "bits", "[4, 24]",
     "Width of the 1/sqrt entries of the renormalization table (u2.F)."},
    {"light_unit.renorm_rounding", "name", "truncate|round_half_up|convergent",
     "How the renormalized vector is rounded back to interp_bits."},
    {"light_unit.domain", "name", "vector|angle",
     "What L2 interpolates: the tangent-space vectors (Peercy) or their angles (Ikedo and "
     "Ohbuchi), converted per vertex in L1."},
    // angular_unit
    {"angular_unit.angle_bits", "bits", "[6, 20]",
     "Width of a binary angle: the full circle is 2^angle_bits codes."},
    {"angular_unit.cordic_iterations", "count", "[1, cordic_frac_bits]",
     "Micro-rotations of each CORDIC that turns a vector into its angles (A1)."},
    {"angular_unit.cordic_frac_bits", "bits", "[4, 30]",
     "Fraction bits of the CORDIC's x and y datapath."},
    {"angular_unit.cordic_guard_bits", "bits", "[0, 8]",
     "Extra fraction bits of the CORDIC's angle accumulator, dropped by the final rounding."},
    {"angular_unit.cordic_rounding", "name", "truncate|round_half_up|convergent",
     "How the CORDIC's accumulated angle is rounded to angle_bits."},
    {"angular_unit.cos_addr_bits", "bits", "[2, min(16, angle_bits - 2)]",
     "Address bits of the quarter-wave cosine table A3 reads six times a fragment."},
    {"angular_unit.cos_entry_bits", "bits", "[4, 24]", "Width of the cosine table's entries."},
    {"angular_unit.shade_frac_bits", "bits", "[4, 24]",
     "Fraction bits of A3's dot products and shading sum."},
    {"angular_unit.shade_rounding", "name", "truncate|round_half_up|convergent",
     "How A3 rounds its products to shade_frac_bits."},
    {"angular_unit.spec_addr_bits", "bits", "[1, min(15, shade_frac_bits)]",
     "Address bits of the specular power table (2^a + 1 knots, linearly interpolated)."},
    {"angular_unit.spec_entry_bits", "bits", "[4, 24]",
     "Width of the specular power table's entries."},
    {"angular_unit.output_bits", "bits", "[1, 16]",
     "Width of the output intensity code (full scale = 2^output_bits - 1)."},
    {"angular_unit.output_rounding", "name", "truncate|round_half_up|convergent",
     "How the shaded intensity is rounded to output_bits."},
    {"angular_unit.sampler", "name", "nearest|bilinear|trilinear",
     "A2's texture filter: one angular texel, or a vector blend of 4 texels of one mip level "
     "or 8 of two."},
    // microarchitecture: the pipe
    {"microarchitecture.pipes", "count", "[1, 64]",
     "Pipes in parallel; fragments go to them in turn (fragment k to pipe k mod pipes)."},
    {"microarchitecture.l1_latency", "cycles", "[1, 1000]",
     "Cycles from L1's (per-triangle rotate) accept to its result."},
    {"microarchitecture.l1_ii", "cycles", "[1, 1000]",
     "Cycles between two triangles L1 accepts (its initiation interval)."},
    {"microarchitecture.l1_fifo_depth", "entries", "[1, 4096]",
     "L1's output FIFO, which its credits count."},
    {"microarchitecture.l2_latency", "cycles", "[1, 1000]",
     "Cycles from L2's (per-fragment interpolate) accept to its result."},
    {"microarchitecture.l2_ii", "cycles", "[1, 1000]",
     "Cycles between two fragments L2 accepts."},
    {"microarchitecture.l2_fifo_depth", "entries", "[1, 4096]", "L2's output FIFO."},
    {"microarchitecture.a1_latency", "cycles", "[1, 1000]",
     "Cycles from A1's (vector to angles) accept to its result."},
    {"microarchitecture.a1_ii", "cycles", "[1, 1000]",
     "Cycles between two fragments A1 accepts."},
    {"microarchitecture.a1_fifo_depth", "entries", "[1, 4096]", "A1's output FIFO."},
    {"microarchitecture.a2_fifo_depth", "entries", "[1, 4096]",
     "Fragments A2 holds while their texels are in flight (its credits)."},
    {"microarchitecture.a3_latency", "cycles", "[1, 1000]",
     "Cycles from A3's (shade) accept to its result."},
    {"microarchitecture.a3_ii", "cycles", "[1, 1000]",
     "Cycles between two fragments A3 accepts."},
    {"microarchitecture.a3_fifo_depth", "entries", "[1, 4096]", "A3's output FIFO."},
    {"microarchitecture.state_buffers", "count", "[1, 2]",
     "Copies of the programmable state: with 1 a draw's state waits for the pipe to drain, with "
     "2 it is written while the draw before runs."},
    {"microarchitecture.table_write_rate", "entries/write",
     "[1, 8], times spec_entry_bits at most 64",
     "Power-table entries one configuration-port write carries."},
    // microarchitecture: the environment
    {"microarchitecture.clock_mhz", "MHz", "(0, 100000]",
     "The clock at which cycles are quoted as pixels per second."},
    {"microarchitecture.source_interval", "cycles", "[1, 1000]",
     "Cycles between two fragments the rasterizer offers a pipe."},
    {"microarchitecture.source_bubble_probability", "probability", "[0, 1)",
     "Chance of a seeded one-cycle bubble before each offered fragment."},
    {"microarchitecture.memory_latency", "cycles", "[1, 100000]",
     "Private port: cycles from a texel request to its response."},
    {"microarchitecture.memory_bytes_per_cycle", "bytes/cycle", "[1, 4096]",
     "Private port: bytes the memory moves a cycle, per pipe."},
    {"microarchitecture.cache_bytes", "bytes", "0, or line_bytes x ways x 2^k up to 2^24",
     "Private port: the per-pipe texel cache (0: none)."},
    {"microarchitecture.cache_line_bytes", "bytes", "power of two, one texel to 4096",
     "Private port: the texel cache's line."},
    {"microarchitecture.cache_ways", "count", "[1, 64]",
     "Private port: the texel cache's associativity."},
    {"microarchitecture.cache_hit_latency", "cycles", "[1, 1000]",
     "Private port: cycles from a cache lookup to its data on a hit."},
    {"microarchitecture.sink_ready_probability", "probability", "(0, 1]",
     "Chance the sink accepts on a cycle (seeded backpressure; 1: always ready)."},
    {"microarchitecture.seed", "count", ">= 0",
     "Seed of the bubble and backpressure patterns and of random cache replacement."},
    // memory_system
    {"memory_system.kind", "name", "private|shared",
     "Each pipe its own texture port (the microarchitecture keys above), or per-pipe L1s, an "
     "optional L2 and one memory shared by all pipes (TIMING.md 11)."},
    {"memory_system.l1_bytes", "bytes", "0, or line_bytes x ways x 2^k up to 2^26",
     "Shared system: each pipe's L1 texel cache (0: none)."},
    {"memory_system.l1_line_bytes", "bytes", "power of two, one texel to 4096",
     "Shared system: the L1's line."},
    {"memory_system.l1_ways", "count", "[1, 64]", "Shared system: the L1's associativity."},
    {"memory_system.l1_replacement", "name", "lru|random",
     "Shared system: which way of a set the L1 evicts."},
    {"memory_system.l1_hit_latency", "cycles", "[1, 1000]",
     "Shared system: cycles from an L1 lookup to its data on a hit."},
    {"memory_system.l1_mshrs", "count", "[1, 64]",
     "Shared system: distinct lines an L1 may have in flight (misses to one line merge)."},
    {"memory_system.l2_bytes", "bytes", "0, or line_bytes x ways x 2^k up to 2^26",
     "Shared system: the L2 all pipes share (0: none)."},
    {"memory_system.l2_line_bytes", "bytes", "power of two, at least l1_line_bytes, up to 4096",
     "Shared system: the L2's line."},
    {"memory_system.l2_ways", "count", "[1, 64]", "Shared system: the L2's associativity."},
    {"memory_system.l2_replacement", "name", "lru|random",
     "Shared system: which way of a set the L2 evicts."},
    {"memory_system.l2_hit_latency", "cycles", "[1, 1000]",
     "Shared system: cycles from an L2 lookup to its data on a hit."},
    {"memory_system.l2_mshrs", "count", "[1, 64]",
     "Shared system: distinct lines the L2 may have in flight."},
    {"memory_system.bytes_per_cycle", "bytes/cycle", "[1, 4096]",
     "Shared system: the memory's total bandwidth."},
    {"memory_system.queue_depth", "entries", "[1, 1024]",
     "Shared system: memory requests that may wait for the memory."},
    {"memory_system.dram_banks", "count", "power of two in [1, 64]",
     "Shared system: DRAM banks, each with one open row."},
    {"memory_system.dram_row_bytes", "bytes",
     "power of two, at least the widest request, up to 2^20",
     "Shared system: bytes of one DRAM row (rows go to banks in turn)."},
    {"memory_system.dram_row_hit_latency", "cycles", "[1, 100000]",
     "Shared system: cycles of a request to the open row of its bank."},
    {"memory_system.dram_row_miss_latency", "cycles", "[dram_row_hit_latency, 100000]",
     "Shared system: cycles of a request to another row (precharge and activate)."},
    {"memory_system.layout", "name", "linear|blocked|morton",
     "Shared system: where texels sit in memory: row-major, in layout_block-square blocks, or "
     "in Z order."},
    {"memory_system.layout_block", "texels", "power of two in [1, 256]",
     "Shared system: the block edge of the blocked layout."},
};

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      flatten(*it, key, out);
    } else {
      out.emplace_back(key, it->dump());
    }
  }
}

std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\";
    out += c;
  }
  return out;
}

}  // namespace

const std::vector<ParamDoc>& param_docs() { return kDocs; }

const ParamDoc* find_param_doc(const std::string& key) {
  for (const ParamDoc& d : kDocs) {
    if (key == d.key) return &d;
  }
  return nullptr;
}

std::vector<ParamDescription> describe_params(const Params& defaults) {
  std::vector<std::pair<std::string, std::string>> values, hardware;
  flatten(to_json(defaults), "", values);
  flatten(hardware_json(defaults), "", hardware);
  std::vector<ParamDescription> out;
  for (const ParamDoc& d : kDocs) {
    ParamDescription p{d, "", false};
    for (const auto& [key, value] : values) {
      if (key == d.key) p.default_value = value;
    }
    for (const auto& [key, value] : hardware) {
      if (key == d.key) p.hardware = true;
    }
    out.push_back(p);
  }
  return out;
}

std::string param_table_markdown(const Params& defaults) {
  std::ostringstream out;
  out << "| key | unit | range | default | fixed by | meaning |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const ParamDescription& p : describe_params(defaults)) {
    out << "| `" << p.doc.key << "` | " << p.doc.unit << " | " << escape_cell(p.doc.range)
        << " | `" << p.default_value << "` | " << (p.hardware ? "hardware" : "environment")
        << " | " << p.doc.meaning << " |\n";
  }
  return out.str();
}

std::string param_table_text(const Params& defaults) {
  const std::vector<ParamDescription> all = describe_params(defaults);
  std::size_t key_width = 0, unit_width = 0, default_width = 0;
  for (const ParamDescription& p : all) {
    key_width = std::max(key_width, std::string(p.doc.key).size());
    unit_width = std::max(unit_width, std::string(p.doc.unit).size());
    default_width = std::max(default_width, p.default_value.size());
  }
  std::ostringstream out;
  for (const ParamDescription& p : all) {
    const std::string key = p.doc.key, unit = p.doc.unit;
    out << key << std::string(key_width + 2 - key.size(), ' ') << unit
        << std::string(unit_width + 2 - unit.size(), ' ') << p.default_value
        << std::string(default_width + 2 - p.default_value.size(), ' ')
        << (p.hardware ? "hardware   " : "environment") << "  range " << p.doc.range << "\n"
        << std::string(key_width + 2, ' ') << p.doc.meaning << "\n";
  }
  return out.str();
}

}  // namespace bm::model
