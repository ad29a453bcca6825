#include "bm/model/params.hpp"

#include <cmath>

#include "bm/golden/enum_names.hpp"

namespace bm::model {

namespace {

using golden::NameTable;

constexpr NameTable<Renormalize, 3> kRenormalizeNames{
    {{Renormalize::kOff, "off"}, {Renormalize::kNewton, "newton"}, {Renormalize::kTable, "table"}}};
constexpr NameTable<Domain, 2> kDomainNames{
    {{Domain::kVector, "vector"}, {Domain::kAngle, "angle"}}};

void require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw ParamError(key + ": " + why);
}

void require_range(int value, int lo, int hi, const std::string& key) {
  require(value >= lo && value <= hi, key,
          std::to_string(value) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
              "]");
}

void validate_host(const HostParams& h) {
  require_range(h.frame_bits, 4, 24, "host.frame_bits");
  require_range(h.vector_bits, 4, 24, "host.vector_bits");
  require_range(h.bary_frac_bits, 4, 24, "host.bary_frac_bits");
  require_range(h.texel_theta_bits, 2, 16, "host.texel_theta_bits");
  require_range(h.texel_phi_bits, 2, 16, "host.texel_phi_bits");
  require_range(h.coef_frac_bits, 2, 16, "host.coef_frac_bits");
  validate_filter_widths(h.texel_vector_bits, h.uv_frac_bits, h.lod_frac_bits);
}

void validate_light_unit(const LightUnitParams& l) {
  require_range(l.vertex_bits, 4, 24, "light_unit.vertex_bits");
  require_range(l.interp_bits, 4, 26, "light_unit.interp_bits");
  require_range(l.renorm_addr_bits, 3, kMaxTableAddrBits, "light_unit.renorm_addr_bits");
  require_range(l.renorm_entry_bits, 4, 24, "light_unit.renorm_entry_bits");
  // The table is addressed by the top bits of |l|^2, which has
  // 2 (interp_bits - 2) fraction bits.
  require(l.renorm_addr_bits <= 2 * (l.interp_bits - 2), "light_unit.renorm_addr_bits",
          "must not exceed 2 * (light_unit.interp_bits - 2)");
  require(l.domain == Domain::kVector || l.renormalize == Renormalize::kOff,
          "light_unit.renormalize",
          "must be off when light_unit.domain is angle (angles carry no length)");
}

void validate_angular_unit(const AngularUnitParams& a, const HostParams& h) {
  require_range(a.angle_bits, 6, 20, "angular_unit.angle_bits");
  require_range(a.cordic_frac_bits, 4, 30, "angular_unit.cordic_frac_bits");
  // Beyond the datapath's fraction bits the shifted operands are all sign bits.
  require_range(a.cordic_iterations, 1, a.cordic_frac_bits, "angular_unit.cordic_iterations");
  require_range(a.cordic_guard_bits, 0, 8, "angular_unit.cordic_guard_bits");
  require_range(a.cos_addr_bits, 2, std::min(kMaxTableAddrBits, a.angle_bits - 2),
                "angular_unit.cos_addr_bits");
  require_range(a.cos_entry_bits, 4, 24, "angular_unit.cos_entry_bits");
  require_range(a.shade_frac_bits, 4, 24, "angular_unit.shade_frac_bits");
  // The power table holds 2^spec_addr_bits + 1 knots.
  require_range(a.spec_addr_bits, 1, std::min(kMaxTableAddrBits - 1, a.shade_frac_bits),
                "angular_unit.spec_addr_bits");
  require_range(a.spec_entry_bits, 4, 24, "angular_unit.spec_entry_bits");
  require_range(a.output_bits, 1, 16, "angular_unit.output_bits");
  require(h.texel_theta_bits <= a.angle_bits - 2, "host.texel_theta_bits",
          "must not exceed angular_unit.angle_bits - 2 (theta_n spans a quarter circle)");
  require(h.texel_phi_bits <= a.angle_bits, "host.texel_phi_bits",
          "must not exceed angular_unit.angle_bits");
}

void validate_stage(const StageTiming& t, const std::string& stage) {
  const std::string key = "microarchitecture." + stage;
  require_range(t.latency, 1, 1000, key + "_latency");
  require_range(t.ii, 1, 1000, key + "_ii");
  // A stage accepts only when its FIFO can hold everything in flight plus the
  // new item, so a depth of zero would never accept.
  require_range(t.fifo_depth, 1, 4096, key + "_fifo_depth");
}

bool is_power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

void validate_microarchitecture(const MicroArchParams& m, const Params& p) {
  const std::string k = "microarchitecture.";
  require(std::isfinite(m.clock_mhz) && m.clock_mhz > 0.0 && m.clock_mhz <= 100000.0,
          k + "clock_mhz", "must be in (0, 100000]");
  require_range(m.pipes, 1, 64, k + "pipes");
  require_range(m.source_interval, 1, 1000, k + "source_interval");
  require(std::isfinite(m.source_bubble_probability) && m.source_bubble_probability >= 0.0 &&
              m.source_bubble_probability < 1.0,
          k + "source_bubble_probability", "must be in [0, 1)");
  validate_stage(m.l1, "l1");
  validate_stage(m.l2, "l2");
  validate_stage(m.a1, "a1");
  validate_stage(m.a3, "a3");
  require_range(m.a2_fifo_depth, 1, 4096, k + "a2_fifo_depth");
  require_range(m.state_buffers, 1, 2, k + "state_buffers");
  require_range(m.table_write_rate, 1, 8, k + "table_write_rate");
  require(m.table_write_rate * p.angular_unit.spec_entry_bits <= 64, k + "table_write_rate",
          "times angular_unit.spec_entry_bits must not exceed the port's 64 data bits");
  require_range(m.memory_latency, 1, 100000, k + "memory_latency");
  require_range(m.memory_bytes_per_cycle, 1, 4096, k + "memory_bytes_per_cycle");
  require_range(m.cache_bytes, 0, 1 << 24, k + "cache_bytes");
  if (m.cache_bytes > 0) {
    require(is_power_of_two(m.cache_line_bytes) && m.cache_line_bytes >= texel_bytes(p) &&
                m.cache_line_bytes <= 4096,
            k + "cache_line_bytes",
            "must be a power of two of at least one texel (" + std::to_string(texel_bytes(p)) +
                " bytes) and at most 4096");
    require_range(m.cache_ways, 1, 64, k + "cache_ways");
    require(m.cache_bytes % (m.cache_line_bytes * m.cache_ways) == 0 &&
                is_power_of_two(m.cache_bytes / (m.cache_line_bytes * m.cache_ways)),
            k + "cache_bytes",
            "must be cache_line_bytes x cache_ways x a power-of-two number of sets");
    require_range(m.cache_hit_latency, 1, 1000, k + "cache_hit_latency");
  }
  require(std::isfinite(m.sink_ready_probability) && m.sink_ready_probability > 0.0 &&
              m.sink_ready_probability <= 1.0,
          k + "sink_ready_probability", "must be in (0, 1]; at 0 the sink never accepts");
  require(m.seed >= 0, k + "seed", "must not be negative");
  const MemorySystemParams& ms = m.memory_system;
  validate_layout_block(ms.layout_block);
  if (ms.kind == MemorySystemKind::kShared) {
    require(m.cache_bytes == 0, k + "cache_bytes",
            "is the private port's cache; the shared memory system's L1 is memory_system.l1_bytes");
    validate(static_cast<const MemoryHierarchyParams&>(ms));
    for (const auto& [level, c] : {std::pair{"l1", &ms.l1}, std::pair{"l2", &ms.l2}}) {
      require(c->bytes == 0 || c->line_bytes >= texel_bytes(p),
              std::string("memory_system.") + level + "_line_bytes",
              "must hold at least one texel (" + std::to_string(texel_bytes(p)) + " bytes)");
    }
  }
}

}  // namespace

namespace {

// Words are stored at a power-of-two stride so that no texel straddles a
// cache line (lines are powers of two too).
int word_stride(int bits) {
  const int bytes = (bits + 7) / 8;
  int stride = 1;
  while (stride < bytes) stride *= 2;
  return stride;
}

}  // namespace

int texel_bytes(const Params& p) {
  return p.angular_unit.sampler == golden::SamplerMode::kNearest
             ? angular_texel_bytes(p)
             : word_stride(3 * p.host.texel_vector_bits);  // DATAPATH.md 5a
}

int angular_texel_bytes(const Params& p) {
  return word_stride(p.host.texel_theta_bits + p.host.texel_phi_bits);
}

void validate_filter_widths(int texel_vector_bits, int uv_frac_bits, int lod_frac_bits) {
  require_range(texel_vector_bits, 4, 16, "host.texel_vector_bits");
  require_range(uv_frac_bits, 4, 24, "host.uv_frac_bits");
  require_range(lod_frac_bits, 0, 8, "host.lod_frac_bits");
  // The blend (DATAPATH.md 5a) holds V - 1 + 2U + Lambda fraction bits, a
  // sign and 3 integer bits in 64.
  const int blend = texel_vector_bits - 1 + 2 * uv_frac_bits + lod_frac_bits;
  require(blend <= 52, "host.uv_frac_bits",
          "the filter blend's " + std::to_string(blend) +
              " fraction bits (texel_vector_bits - 1 + 2 uv_frac_bits + lod_frac_bits) exceed 52");
}

void validate(const Params& p) {
  validate_host(p.host);
  validate_light_unit(p.light_unit);
  validate_angular_unit(p.angular_unit, p.host);
  validate_microarchitecture(p.microarchitecture, p);
  const double total = total_table_bytes(p);
  require(total <= kMaxTotalTableBytes, "tables",
          "total " + std::to_string(static_cast<long long>(total)) +
              " bytes exceeds the limit of 1 MiB");
}

std::vector<TableSize> table_sizes(const Params& p) {
  const AngularUnitParams& a = p.angular_unit;
  const LightUnitParams& l = p.light_unit;
  std::vector<TableSize> t;
  // A3 looks up cos(phi_n - phi), cos(theta_n - theta), cos(theta_n + theta)
  // for l and for h in the same clock: six copies.
  t.push_back({"cosine (quarter wave)", 6, std::int64_t{1} << a.cos_addr_bits, a.cos_entry_bits});
  // One writable power table per state buffer.
  t.push_back({"specular power", p.microarchitecture.state_buffers,
               (std::int64_t{1} << a.spec_addr_bits) + 1, a.spec_entry_bits});
  // Two CORDICs (phi, then theta) for each of l and h.
  t.push_back({"CORDIC arctangent", 4, a.cordic_iterations, a.angle_bits + a.cordic_guard_bits});
  if (l.renormalize != Renormalize::kOff) {
    // m in [1/4, 1): the top quarter of the address space is never read.
    t.push_back({l.renormalize == Renormalize::kTable ? "renormalization 1/sqrt"
                                                      : "renormalization seed 1/sqrt",
                 2, 3 * (std::int64_t{1} << (l.renorm_addr_bits - 2)), l.renorm_entry_bits});
  }
  return t;
}

double total_table_bytes(const Params& p) {
  double sum = 0.0;
  for (const TableSize& t : table_sizes(p)) sum += t.bytes();
  return sum;
}

std::string to_string(Renormalize r) { return golden::name_of(kRenormalizeNames, r); }
std::string to_string(Domain d) { return golden::name_of(kDomainNames, d); }
std::optional<Renormalize> parse_renormalize(const std::string& name) {
  return golden::value_of(kRenormalizeNames, name);
}
std::optional<Domain> parse_domain(const std::string& name) {
  return golden::value_of(kDomainNames, name);
}

}  // namespace bm::model
