#include "bm/model/params_json.hpp"

#include <set>

namespace bm::model {

namespace {

using nlohmann::json;

// Every field once, with its section and key: both directions of the JSON
// mapping, the unknown-key check and the hardware comparison come from these
// lists. The hardware is what a verilated build fixes; the environment (the
// rest of the microarchitecture section) may change from run to run.
template <typename P, typename F>
void visit_hardware_fields(P& p, F&& f) {
  f("host", "frame_bits", p.host.frame_bits);
  f("host", "vector_bits", p.host.vector_bits);
  f("host", "bary_frac_bits", p.host.bary_frac_bits);
  f("host", "texel_theta_bits", p.host.texel_theta_bits);
  f("host", "texel_phi_bits", p.host.texel_phi_bits);
  f("host", "coef_frac_bits", p.host.coef_frac_bits);
  f("host", "texel_vector_bits", p.host.texel_vector_bits);
  f("host", "uv_frac_bits", p.host.uv_frac_bits);
  f("host", "lod_frac_bits", p.host.lod_frac_bits);
  f("light_unit", "vertex_bits", p.light_unit.vertex_bits);
  f("light_unit", "vertex_rounding", p.light_unit.vertex_rounding);
  f("light_unit", "interp_bits", p.light_unit.interp_bits);
  f("light_unit", "interp_rounding", p.light_unit.interp_rounding);
  f("light_unit", "renormalize", p.light_unit.renormalize);
  f("light_unit", "renorm_addr_bits", p.light_unit.renorm_addr_bits);
  f("light_unit", "renorm_entry_bits", p.light_unit.renorm_entry_bits);
  f("light_unit", "renorm_rounding", p.light_unit.renorm_rounding);
  f("light_unit", "domain", p.light_unit.domain);
  f("angular_unit", "angle_bits", p.angular_unit.angle_bits);
  f("angular_unit", "cordic_iterations", p.angular_unit.cordic_iterations);
  f("angular_unit", "cordic_frac_bits", p.angular_unit.cordic_frac_bits);
  f("angular_unit", "cordic_guard_bits", p.angular_unit.cordic_guard_bits);
  f("angular_unit", "cordic_rounding", p.angular_unit.cordic_rounding);
  f("angular_unit", "cos_addr_bits", p.angular_unit.cos_addr_bits);
  f("angular_unit", "cos_entry_bits", p.angular_unit.cos_entry_bits);
  f("angular_unit", "shade_frac_bits", p.angular_unit.shade_frac_bits);
  f("angular_unit", "shade_rounding", p.angular_unit.shade_rounding);
  f("angular_unit", "spec_addr_bits", p.angular_unit.spec_addr_bits);
  f("angular_unit", "spec_entry_bits", p.angular_unit.spec_entry_bits);
  f("angular_unit", "output_bits", p.angular_unit.output_bits);
  f("angular_unit", "output_rounding", p.angular_unit.output_rounding);
  f("angular_unit", "sampler", p.angular_unit.sampler);
  auto& m = p.microarchitecture;
  f("microarchitecture", "pipes", m.pipes);
  f("microarchitecture", "l1_latency", m.l1.latency);
  f("microarchitecture", "l1_ii", m.l1.ii);
  f("microarchitecture", "l1_fifo_depth", m.l1.fifo_depth);
  f("microarchitecture", "l2_latency", m.l2.latency);
  f("microarchitecture", "l2_ii", m.l2.ii);
  f("microarchitecture", "l2_fifo_depth", m.l2.fifo_depth);
  f("microarchitecture", "a1_latency", m.a1.latency);
  f("microarchitecture", "a1_ii", m.a1.ii);
  f("microarchitecture", "a1_fifo_depth", m.a1.fifo_depth);
  f("microarchitecture", "a2_fifo_depth", m.a2_fifo_depth);
  f("microarchitecture", "a3_latency", m.a3.latency);
  f("microarchitecture", "a3_ii", m.a3.ii);
  f("microarchitecture", "a3_fifo_depth", m.a3.fifo_depth);
  f("microarchitecture", "state_buffers", m.state_buffers);
  f("microarchitecture", "table_write_rate", m.table_write_rate);
}

template <typename P, typename F>
void visit_environment_fields(P& p, F&& f) {
  auto& m = p.microarchitecture;
  f("microarchitecture", "clock_mhz", m.clock_mhz);
  f("microarchitecture", "source_interval", m.source_interval);
  f("microarchitecture", "source_bubble_probability", m.source_bubble_probability);
  f("microarchitecture", "memory_latency", m.memory_latency);
  f("microarchitecture", "memory_bytes_per_cycle", m.memory_bytes_per_cycle);
  f("microarchitecture", "cache_bytes", m.cache_bytes);
  f("microarchitecture", "cache_line_bytes", m.cache_line_bytes);
  f("microarchitecture", "cache_ways", m.cache_ways);
  f("microarchitecture", "cache_hit_latency", m.cache_hit_latency);
  f("microarchitecture", "sink_ready_probability", m.sink_ready_probability);
  f("microarchitecture", "seed", m.seed);
  auto& ms = m.memory_system;
  f("memory_system", "kind", ms.kind);
  f("memory_system", "l1_bytes", ms.l1.bytes);
  f("memory_system", "l1_line_bytes", ms.l1.line_bytes);
  f("memory_system", "l1_ways", ms.l1.ways);
  f("memory_system", "l1_replacement", ms.l1.replacement);
  f("memory_system", "l1_hit_latency", ms.l1.hit_latency);
  f("memory_system", "l1_mshrs", ms.l1.mshrs);
  f("memory_system", "l2_bytes", ms.l2.bytes);
  f("memory_system", "l2_line_bytes", ms.l2.line_bytes);
  f("memory_system", "l2_ways", ms.l2.ways);
  f("memory_system", "l2_replacement", ms.l2.replacement);
  f("memory_system", "l2_hit_latency", ms.l2.hit_latency);
  f("memory_system", "l2_mshrs", ms.l2.mshrs);
  f("memory_system", "bytes_per_cycle", ms.bytes_per_cycle);
  f("memory_system", "queue_depth", ms.queue_depth);
  f("memory_system", "dram_banks", ms.dram.banks);
  f("memory_system", "dram_row_bytes", ms.dram.row_bytes);
  f("memory_system", "dram_row_hit_latency", ms.dram.row_hit_latency);
  f("memory_system", "dram_row_miss_latency", ms.dram.row_miss_latency);
  f("memory_system", "layout", ms.layout);
  f("memory_system", "layout_block", ms.layout_block);
}

template <typename P, typename F>
void visit_fields(P& p, F&& f) {
  visit_hardware_fields(p, f);
  visit_environment_fields(p, f);
}

json value_json(int v) { return v; }
json value_json(double v) { return v; }
json value_json(Rounding v) { return to_string(v); }
json value_json(Renormalize v) { return to_string(v); }
json value_json(Domain v) { return to_string(v); }
json value_json(golden::SamplerMode v) { return golden::to_string(v); }
json value_json(MemorySystemKind v) { return to_string(v); }
json value_json(Replacement v) { return to_string(v); }
json value_json(LayoutKind v) { return to_string(v); }

std::string choices(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

template <typename E, typename Parse>
void read_enum(const json& v, const std::string& key, E& out, Parse parse, const char* names) {
  if (!v.is_string()) throw ParamError(key + ": expected a string (" + names + ")");
  const auto parsed = parse(v.get<std::string>());
  if (!parsed) {
    throw ParamError(key + ": '" + v.get<std::string>() + "' is not one of " + names);
  }
  out = *parsed;
}

void read_value(const json& v, const std::string& key, int& out) {
  if (!v.is_number_integer()) throw ParamError(key + ": expected an integer, got " + v.dump());
  const auto x = v.get<long long>();
  if (x < -1000000 || x > 1000000) throw ParamError(key + ": " + v.dump() + " is out of range");
  out = static_cast<int>(x);
}
void read_value(const json& v, const std::string& key, double& out) {
  if (!v.is_number()) throw ParamError(key + ": expected a number, got " + v.dump());
  out = v.get<double>();
}
void read_value(const json& v, const std::string& key, Rounding& out) {
  read_enum(v, key, out, parse_rounding, "truncate, round_half_up, convergent");
}
void read_value(const json& v, const std::string& key, Renormalize& out) {
  read_enum(v, key, out, parse_renormalize, "off, newton, table");
}
void read_value(const json& v, const std::string& key, Domain& out) {
  read_enum(v, key, out, parse_domain, "vector, angle");
}
void read_value(const json& v, const std::string& key, golden::SamplerMode& out) {
  read_enum(v, key, out, golden::parse_sampler_mode, "nearest, bilinear, trilinear");
}
void read_value(const json& v, const std::string& key, MemorySystemKind& out) {
  read_enum(v, key, out, parse_memory_system_kind, "private, shared");
}
void read_value(const json& v, const std::string& key, Replacement& out) {
  read_enum(v, key, out, parse_replacement, "lru, random");
}
void read_value(const json& v, const std::string& key, LayoutKind& out) {
  read_enum(v, key, out, parse_layout_kind, "linear, blocked, morton");
}

}  // namespace

json to_json(const Params& p) {
  json j = json::object();
  visit_fields(p, [&](const char* section, const char* key, const auto& value) {
    j[section][key] = value_json(value);
  });
  return j;
}

Params params_from_json(const json& j) {
  if (!j.is_object()) throw ParamError("parameters: expected a JSON object");
  Params p;
  std::set<std::string> sections, keys;
  visit_fields(p, [&](const char* section, const char* key, auto&) {
    sections.insert(section);
    keys.insert(std::string(section) + "." + key);
  });
  std::vector<std::string> section_list(sections.begin(), sections.end());
  for (const auto& [section, body] : j.items()) {
    if (!sections.count(section)) {
      throw ParamError(section + ": unknown section (expected one of " + choices(section_list) +
                       ")");
    }
    if (!body.is_object()) throw ParamError(section + ": expected an object");
    for (const auto& [key, value] : body.items()) {
      if (!keys.count(section + "." + key)) throw ParamError(section + "." + key + ": unknown key");
    }
  }
  visit_fields(p, [&](const char* section, const char* key, auto& field) {
    if (j.contains(section) && j[section].contains(key)) {
      read_value(j[section][key], std::string(section) + "." + key, field);
    }
  });
  validate(p);
  return p;
}

json hardware_json(const Params& p) {
  json j = json::object();
  visit_hardware_fields(p, [&](const char* section, const char* key, const auto& value) {
    j[section][key] = value_json(value);
  });
  return j;
}

bool same_hardware(const Params& a, const Params& b) {
  return hardware_json(a) == hardware_json(b);
}

Params with_environment(const Params& hardware, const EnvironmentParams& environment) {
  Params p = hardware;
  p.environment() = environment;
  return p;
}

json derived_json(const Params& p) {
  json tables = json::array();
  for (const TableSize& t : table_sizes(p)) {
    tables.push_back({{"name", t.name},
                      {"instances", t.instances},
                      {"entries", t.entries},
                      {"entry_bits", t.entry_bits},
                      {"bytes", t.bytes()}});
  }
  return {{"tables", tables},
          {"total_table_bytes", total_table_bytes(p)},
          {"texel_bits", p.host.texel_theta_bits + p.host.texel_phi_bits}};
}

}  // namespace bm::model
