#include "bm/model/rtl_build.hpp"

#include <functional>
#include <sstream>

#include "bm/model/params_json.hpp"
#include "bm/model/pipe_state.hpp"
#include "bm/model/tables.hpp"

namespace bm::model {

namespace {

// The one conversion from the parameter set to RTL parameter values: every
// parameter any module takes, by its SystemVerilog name.
struct Conversion {
  const char* name;
  std::function<int(const Params&)> value;
};

const std::vector<Conversion>& conversions() {
  static const std::vector<Conversion> c{
      // host
      {"FrameBits", [](const Params& p) { return p.host.frame_bits; }},
      {"VectorBits", [](const Params& p) { return p.host.vector_bits; }},
      {"BaryFracBits", [](const Params& p) { return p.host.bary_frac_bits; }},
      {"CoefFracBits", [](const Params& p) { return p.host.coef_frac_bits; }},
      {"TexelThetaBits", [](const Params& p) { return p.host.texel_theta_bits; }},
      {"TexelPhiBits", [](const Params& p) { return p.host.texel_phi_bits; }},
      {"TexelBytes", [](const Params& p) { return texel_bytes(p); }},
      {"TexelVectorBits", [](const Params& p) { return p.host.texel_vector_bits; }},
      {"UvFracBits", [](const Params& p) { return p.host.uv_frac_bits; }},
      {"LodFracBits", [](const Params& p) { return p.host.lod_frac_bits; }},
      // light_unit
      {"VertexBits", [](const Params& p) { return p.light_unit.vertex_bits; }},
      {"VertexRounding", [](const Params& p) { return rtl_code(p.light_unit.vertex_rounding); }},
      {"InterpBits", [](const Params& p) { return p.light_unit.interp_bits; }},
      {"InterpRounding", [](const Params& p) { return rtl_code(p.light_unit.interp_rounding); }},
      {"Renormalize", [](const Params& p) { return rtl_code(p.light_unit.renormalize); }},
      {"Domain", [](const Params& p) { return rtl_code(p.light_unit.domain); }},
      {"RenormAddrBits", [](const Params& p) { return p.light_unit.renorm_addr_bits; }},
      {"RenormEntryBits", [](const Params& p) { return p.light_unit.renorm_entry_bits; }},
      {"RenormRounding", [](const Params& p) { return rtl_code(p.light_unit.renorm_rounding); }},
      // angular_unit
      {"AngleBits", [](const Params& p) { return p.angular_unit.angle_bits; }},
      {"CordicIterations", [](const Params& p) { return p.angular_unit.cordic_iterations; }},
      {"CordicFracBits", [](const Params& p) { return p.angular_unit.cordic_frac_bits; }},
      {"CordicGuardBits", [](const Params& p) { return p.angular_unit.cordic_guard_bits; }},
      {"CordicRounding", [](const Params& p) { return rtl_code(p.angular_unit.cordic_rounding); }},
      {"CosAddrBits", [](const Params& p) { return p.angular_unit.cos_addr_bits; }},
      {"CosEntryBits", [](const Params& p) { return p.angular_unit.cos_entry_bits; }},
      {"ShadeFracBits", [](const Params& p) { return p.angular_unit.shade_frac_bits; }},
      {"ShadeRounding", [](const Params& p) { return rtl_code(p.angular_unit.shade_rounding); }},
      {"SpecAddrBits", [](const Params& p) { return p.angular_unit.spec_addr_bits; }},
      {"SpecEntryBits", [](const Params& p) { return p.angular_unit.spec_entry_bits; }},
      {"OutputBits", [](const Params& p) { return p.angular_unit.output_bits; }},
      {"OutputRounding", [](const Params& p) { return rtl_code(p.angular_unit.output_rounding); }},
      {"Sampler", [](const Params& p) { return rtl_code(p.angular_unit.sampler); }},
      // The filtering A2's blend (DATAPATH.md 5a): V + 2U + Lambda + 3 bits
      // with V - 1 + 2U + Lambda fraction bits.
      {"BlendBits",
       [](const Params& p) {
         return p.host.texel_vector_bits + 2 * p.host.uv_frac_bits + p.host.lod_frac_bits + 3;
       }},
      {"BlendFracBits",
       [](const Params& p) {
         return p.host.texel_vector_bits - 1 + 2 * p.host.uv_frac_bits + p.host.lod_frac_bits;
       }},
      // A1's input: the interpolated vectors.
      {"InBits", [](const Params& p) { return p.light_unit.interp_bits; }},
      // The standalone CORDIC in A1's theta configuration (the wider
      // accumulator): x, y with C fraction bits and 5 integer bits, the
      // angle table with G guard bits.
      {"Width", [](const Params& p) { return p.angular_unit.cordic_frac_bits + 5; }},
      {"Iterations", [](const Params& p) { return p.angular_unit.cordic_iterations; }},
      {"AtanBits",
       [](const Params& p) {
         return p.angular_unit.angle_bits + p.angular_unit.cordic_guard_bits;
       }},
      {"AngleWidth",
       [](const Params& p) {
         return p.angular_unit.angle_bits + p.angular_unit.cordic_guard_bits + 1;
       }},
      // microarchitecture: the pipe
      {"Pipes", [](const Params& p) { return p.microarchitecture.pipes; }},
      {"L1Latency", [](const Params& p) { return p.microarchitecture.l1.latency; }},
      {"L1Ii", [](const Params& p) { return p.microarchitecture.l1.ii; }},
      {"L1Depth", [](const Params& p) { return p.microarchitecture.l1.fifo_depth; }},
      {"L2Latency", [](const Params& p) { return p.microarchitecture.l2.latency; }},
      {"L2Ii", [](const Params& p) { return p.microarchitecture.l2.ii; }},
      {"L2Depth", [](const Params& p) { return p.microarchitecture.l2.fifo_depth; }},
      {"A1Latency", [](const Params& p) { return p.microarchitecture.a1.latency; }},
      {"A1Ii", [](const Params& p) { return p.microarchitecture.a1.ii; }},
      {"A1Depth", [](const Params& p) { return p.microarchitecture.a1.fifo_depth; }},
      {"A2Depth", [](const Params& p) { return p.microarchitecture.a2_fifo_depth; }},
      {"A3Latency", [](const Params& p) { return p.microarchitecture.a3.latency; }},
      {"A3Ii", [](const Params& p) { return p.microarchitecture.a3.ii; }},
      {"A3Depth", [](const Params& p) { return p.microarchitecture.a3.fifo_depth; }},
      {"StateBuffers", [](const Params& p) { return p.microarchitecture.state_buffers; }},
      {"TableWriteRate", [](const Params& p) { return p.microarchitecture.table_write_rate; }},
  };
  return c;
}

int value_of(const std::string& name, const Params& p) {
  for (const Conversion& c : conversions()) {
    if (name == c.name) return c.value(p);
  }
  throw std::logic_error("rtl_build: no conversion for RTL parameter " + name);
}

struct TableParameter {
  const char* parameter;  // e.g. "CosFile"
  const char* file;       // e.g. "bm_cos.memh"
};

struct ModuleSpec {
  RtlModule module;
  const char* file_stem;
  std::vector<const char*> parameters;  // decided by the parameter set
  std::vector<TableParameter> tables;   // <Name>File = <table_dir>/<file>
  std::vector<RtlParameter> variant;    // the variant's own switches
};

const std::vector<ModuleSpec>& module_specs() {
  static const std::vector<ModuleSpec> specs{
      {RtlModule::kTop,
       "bm_top",
       {"Pipes",           "FrameBits",      "VectorBits",    "BaryFracBits",     "CoefFracBits",
        "TexelThetaBits",  "TexelPhiBits",   "TexelBytes",    "VertexBits",       "VertexRounding",
        "InterpBits",      "InterpRounding", "Renormalize",   "Domain",           "RenormAddrBits",
        "RenormEntryBits", "RenormRounding", "AngleBits",     "CordicIterations", "CordicFracBits",
        "CordicGuardBits", "CordicRounding", "CosAddrBits",   "CosEntryBits",     "ShadeFracBits",
        "ShadeRounding",   "SpecAddrBits",   "SpecEntryBits", "OutputBits",       "OutputRounding",
        "L1Latency",       "L1Ii",           "L1Depth",       "L2Latency",        "L2Ii",
        "L2Depth",         "A1Latency",      "A1Ii",          "A1Depth",          "A2Depth",
        "A3Latency",       "A3Ii",           "A3Depth",       "StateBuffers",     "TableWriteRate",
        "TexelVectorBits", "UvFracBits",     "LodFracBits",   "Sampler"},
       {{"AtanFile", "bm_atan.memh"},
        {"GainFile", "bm_gain.memh"},
        {"CosFile", "bm_cos.memh"},
        {"SpecFile", "bm_spec.memh"},
        {"RsqrtFile", "bm_rsqrt.memh"}},
       {}},
      {RtlModule::kL1Rotate,
       "bm_l1_rotate",
       {"FrameBits", "VectorBits", "VertexBits", "VertexRounding"},
       {},
       {}},
      {RtlModule::kL1RotateShared,
       "bm_l1_rotate_shared",
       {"FrameBits", "VectorBits", "VertexBits", "VertexRounding"},
       {},
       {}},
      {RtlModule::kL2Angles,
       "bm_l2_angles",
       {"BaryFracBits", "AngleBits", "InterpRounding"},
       {},
       {}},
      {RtlModule::kL2Interpolate,
       "bm_l2_interpolate",
       {"BaryFracBits", "VertexBits", "InterpBits", "InterpRounding"},
       {},
       {}},
      {RtlModule::kRenormalize,
       "bm_renormalize",
       {"InterpBits", "RenormAddrBits", "RenormEntryBits", "RenormRounding"},
       {{"RsqrtFile", "bm_rsqrt.memh"}},
       {}},
      {RtlModule::kRenormNewton,
       "bm_renormalize_newton",
       {"InterpBits", "RenormAddrBits", "RenormEntryBits", "RenormRounding"},
       {{"RsqrtFile", "bm_rsqrt.memh"}},
       {{"Newton", "1'b1"}}},
      {RtlModule::kA1ToAngles,
       "bm_a1_to_angles",
       {"InBits", "AngleBits", "CordicIterations", "CordicFracBits", "CordicGuardBits",
        "CordicRounding"},
       {{"AtanFile", "bm_atan.memh"}, {"GainFile", "bm_gain.memh"}},
       {}},
      {RtlModule::kCordic,
       "bm_cordic_vectoring",
       {"Width", "Iterations", "AtanBits", "AngleWidth"},
       {{"AtanFile", "bm_atan.memh"}},
       {}},
      {RtlModule::kCosLookup,
       "bm_cos_lookup",
       {"AngleBits", "CosAddrBits", "CosEntryBits"},
       {{"CosFile", "bm_cos.memh"}},
       {}},
      {RtlModule::kA2Taps, "bm_a2_taps", {"UvFracBits", "LodFracBits"}, {}, {}},
      {RtlModule::kA2TapsTrilinear,
       "bm_a2_taps_trilinear",
       {"UvFracBits", "LodFracBits"},
       {},
       {{"Trilinear", "1'b1"}}},
      {RtlModule::kVectorToAngles,
       "bm_vector_to_angles",
       {"BlendBits", "BlendFracBits", "AngleBits", "CordicIterations", "CordicFracBits",
        "CordicGuardBits", "CordicRounding"},
       {{"AtanFile", "bm_atan.memh"}, {"GainFile", "bm_gain.memh"}},
       {}},
      {RtlModule::kA3Shade,
       "bm_a3_shade",
       {"AngleBits", "CosAddrBits", "CosEntryBits", "ShadeFracBits", "ShadeRounding",
        "SpecAddrBits", "SpecEntryBits", "OutputBits", "OutputRounding", "CoefFracBits"},
       {{"CosFile", "bm_cos.memh"}, {"SpecFile", "bm_spec.memh"}},
       {}},
  };
  return specs;
}

const ModuleSpec& spec_of(RtlModule m) {
  for (const ModuleSpec& s : module_specs()) {
    if (s.module == m) return s;
  }
  throw std::logic_error("rtl_build: unknown module");
}

}  // namespace

int rtl_code(Rounding r) {
  switch (r) {
    case Rounding::kTruncate:
      return 0;
    case Rounding::kRoundHalfUp:
      return 1;
    case Rounding::kConvergent:
      return 2;
  }
  return -1;
}

int rtl_code(Renormalize r) {
  switch (r) {
    case Renormalize::kOff:
      return 0;
    case Renormalize::kTable:
      return 1;
    case Renormalize::kNewton:
      return 2;
  }
  return -1;
}

int rtl_code(Domain d) {
  switch (d) {
    case Domain::kVector:
      return 0;
    case Domain::kAngle:
      return 1;
  }
  return -1;
}

int rtl_code(golden::SamplerMode m) {
  switch (m) {
    case golden::SamplerMode::kNearest:
      return 0;
    case golden::SamplerMode::kBilinear:
      return 1;
    case golden::SamplerMode::kTrilinear:
      return 2;
  }
  return -1;
}

RtlUnitLatencies rtl_unit_latencies(const Params& p) {
  const bool angle = p.light_unit.domain == Domain::kAngle;
  const int a1 = 2 * p.angular_unit.cordic_iterations + kA1FixedStages;
  int renorm = 0;
  if (p.light_unit.renormalize == Renormalize::kTable) renorm = kRenormTableLatency;
  if (p.light_unit.renormalize == Renormalize::kNewton) {
    renorm = kRenormTableLatency + kRenormNewtonSteps;
  }
  RtlUnitLatencies u;
  u.l1 = (p.microarchitecture.l1.ii >= 2 ? kL1SharedRotateLatency : kL1RotateLatency) +
         (angle ? a1 : 0);
  u.l2 = kL2InterpolateLatency + renorm;
  u.a1 = angle ? 0 : a1;
  u.a3 = kA3ShadeLatency;
  return u;
}

std::string rtl_pipe_latency_error(const Params& p) {
  const RtlUnitLatencies u = rtl_unit_latencies(p);
  const MicroArchParams& a = p.microarchitecture;
  const std::string domain = p.light_unit.domain == Domain::kAngle ? "angle" : "vector";
  const auto below = [&](const char* key, int latency, int unit, const char* what) {
    return "microarchitecture." + std::string(key) + ": " + std::to_string(latency) + " is below " +
           std::to_string(unit) + ", the latency of the RTL's " + what + " in the " + domain +
           " domain (a stage pads its unit, it cannot be faster)";
  };
  if (a.l1.latency < u.l1) {
    return below("l1_latency", a.l1.latency, u.l1,
                 a.l1.ii >= 2 ? "L1 unit (shared rotator)" : "L1 unit (full-rate rotator)");
  }
  if (a.l2.latency < u.l2) return below("l2_latency", a.l2.latency, u.l2, "L2 unit");
  if (a.a1.latency < u.a1) return below("a1_latency", a.a1.latency, u.a1, "A1 unit");
  if (a.a3.latency < u.a3) return below("a3_latency", a.a3.latency, u.a3, "A3 unit");
  return "";
}

int rtl_parameter_value(const std::string& name, const Params& p) { return value_of(name, p); }

std::string rtl_parameter_file_name(RtlModule m) {
  return std::string(spec_of(m).file_stem) + ".f";
}

std::vector<RtlParameter> rtl_parameters(const Params& p, RtlModule m,
                                         const std::string& table_dir) {
  if (table_dir.find_first_of(" \t\n\"\\") != std::string::npos) {
    throw ParamError("'" + table_dir +
                     "': a table directory for the RTL must not contain whitespace, quotes or "
                     "backslashes (Verilator parameter files cannot hold them)");
  }
  const ModuleSpec& s = spec_of(m);
  std::vector<RtlParameter> out;
  if (!same_hardware(p, Params{})) {
    for (const char* name : s.parameters) out.push_back({name, std::to_string(value_of(name, p))});
  }
  out.insert(out.end(), s.variant.begin(), s.variant.end());
  for (const TableParameter& t : s.tables) {
    out.push_back({t.parameter, "\\\"" + table_dir + "/" + t.file + "\\\""});
  }
  return out;
}

std::string verilator_parameter_file(const std::vector<RtlParameter>& parameters,
                                     const std::string& comment) {
  std::string text = "// " + comment + "\n";
  for (const RtlParameter& r : parameters) text += "-G" + r.name + "=" + r.value + "\n";
  return text;
}

std::vector<GeneratedFile> table_images(const Params& p, double shininess) {
  // make_tables builds the 1/sqrt table only when renormalization is on; its
  // entries depend only on the renormalization widths, the same for table
  // and newton, and the other tables do not depend on it.
  Params with_rsqrt = p;
  if (with_rsqrt.light_unit.renormalize == Renormalize::kOff) {
    with_rsqrt.light_unit.renormalize = Renormalize::kTable;
  }
  const Tables t = make_tables(with_rsqrt, shininess);
  const AngularUnitParams& a = p.angular_unit;
  const int atan_bits = a.angle_bits + a.cordic_guard_bits;
  std::ostringstream power;
  power << shininess;
  const int rsqrt_bits = p.light_unit.renorm_entry_bits;
  return {
      {"bm_cos.memh",
       readmemh(t.cos, a.cos_entry_bits,
                "quarter-wave cosine at bucket midpoints, u0." + std::to_string(a.cos_entry_bits))},
      {"bm_spec.memh", readmemh(t.spec, a.spec_entry_bits,
                                "x^" + power.str() + " at " + std::to_string(t.spec.size()) +
                                    " knots, u1." + std::to_string(a.spec_entry_bits - 1))},
      {"bm_atan.memh",
       readmemh(t.atan, atan_bits,
                "CORDIC atan(2^-i) in 2^" + std::to_string(atan_bits) + " units of a turn")},
      {"bm_gain.memh", readmemh({t.cordic_gain}, a.cordic_frac_bits + 2,
                                "CORDIC gain K, u2." + std::to_string(a.cordic_frac_bits))},
      {"bm_rsqrt.memh", readmemh(t.rsqrt, rsqrt_bits,
                                 "1/sqrt(m), m in [1/4, 1), u2." + std::to_string(rsqrt_bits - 2))},
  };
}

std::vector<GeneratedFile> rtl_build_files(const Params& p, double shininess,
                                           const std::string& table_dir) {
  std::vector<GeneratedFile> files = table_images(p, shininess);
  for (RtlModule m : kRtlModules) {
    files.push_back({rtl_parameter_file_name(m),
                     verilator_parameter_file(
                         rtl_parameters(p, m, table_dir),
                         "Verilator parameters of " + std::string(spec_of(m).file_stem) +
                             ", generated from the parameter set (model/src/rtl_build.cpp)")});
  }
  return files;
}

std::string rtl_package() {
  const Params d;
  const auto v = [&](const char* name) { return std::to_string(value_of(name, d)); };
  const auto line = [](const std::string& name, const std::string& value,
                       const std::string& comment) {
    std::string s = "  localparam int unsigned " + name;
    s.resize(std::max<std::size_t>(s.size(), 50), ' ');
    s += "= " + value + ";";
    if (!comment.empty()) s += "  // " + comment;
    return s + "\n";
  };
  const auto rounding = [&](const std::string& name, Rounding r, const std::string& key) {
    const char* names[] = {"RoundTruncate", "RoundHalfUp", "RoundConvergent"};
    return line(name, names[rtl_code(r)], key);
  };
  const MicroArchParams& m = d.microarchitecture;
  std::string s =
      "// Shared constants of the bumpsim RTL. Generated from the parameter set's\n"
      "// defaults (model/include/bm/model/params.hpp) and the RTL's codes and unit\n"
      "// latencies (model/src/rtl_build.cpp) by bm_rtl_build --package; do not edit:\n"
      "// tests/model/rtl_build_test.cpp fails when this file and the generator differ.\n"
      "// A unit's parameters default to these values; every other parameter set is\n"
      "// passed with a generated Verilator parameter file (-f).\n"
      "package bm_pkg;\n\n"
      "  // Rounding modes of DATAPATH.md section 0. They are plain integers, not an\n"
      "  // enum, because Yosys 0.23 rejects enum-typed parameters.\n";
  s += line("RoundTruncate", std::to_string(rtl_code(Rounding::kTruncate)), "floor, SC_TRN");
  s += line("RoundHalfUp", std::to_string(rtl_code(Rounding::kRoundHalfUp)),
            "nearest, ties towards +inf, SC_RND");
  s += line("RoundConvergent", std::to_string(rtl_code(Rounding::kConvergent)),
            "nearest, ties to even, SC_RND_CONV");
  s += "\n  // Renormalization in L2 (light_unit.renormalize).\n";
  s += line("RenormOff", std::to_string(rtl_code(Renormalize::kOff)), "");
  s += line("RenormTable", std::to_string(rtl_code(Renormalize::kTable)), "");
  s += line("RenormNewton", std::to_string(rtl_code(Renormalize::kNewton)), "");
  s += "\n  // What L2 interpolates (light_unit.domain).\n";
  s += line("DomainVector", std::to_string(rtl_code(Domain::kVector)), "");
  s += line("DomainAngle", std::to_string(rtl_code(Domain::kAngle)), "");
  s += "\n  // The texel sampler (angular_unit.sampler): nearest reads one angular texel,\n"
       "  // bilinear and trilinear blend vector texels (DATAPATH.md section 5a).\n";
  s += line("SamplerNearest", std::to_string(rtl_code(golden::SamplerMode::kNearest)), "");
  s += line("SamplerBilinear", std::to_string(rtl_code(golden::SamplerMode::kBilinear)), "");
  s += line("SamplerTrilinear", std::to_string(rtl_code(golden::SamplerMode::kTrilinear)), "");
  s += "\n  // host\n";
  s += line("DefaultFrameBits", v("FrameBits"), "host.frame_bits (F)");
  s += line("DefaultVectorBits", v("VectorBits"), "host.vector_bits (Vb)");
  s += line("DefaultBaryFracBits", v("BaryFracBits"), "host.bary_frac_bits (W)");
  s += line("DefaultCoefFracBits", v("CoefFracBits"), "host.coef_frac_bits (Q)");
  s += line("DefaultTexelThetaBits", v("TexelThetaBits"), "host.texel_theta_bits (T)");
  s += line("DefaultTexelPhiBits", v("TexelPhiBits"), "host.texel_phi_bits (P)");
  s += line("DefaultTexelBytes", v("TexelBytes"),
            "model::texel_bytes: T + P bits rounded up to 1, 2, 4 or 8 bytes");
  s += line("DefaultTexelVectorBits", v("TexelVectorBits"), "host.texel_vector_bits (V)");
  s += line("DefaultUvFracBits", v("UvFracBits"), "host.uv_frac_bits (U)");
  s += line("DefaultLodFracBits", v("LodFracBits"), "host.lod_frac_bits (Lambda)");
  s += "  // light_unit\n";
  s += line("DefaultVertexBits", v("VertexBits"), "light_unit.vertex_bits (V)");
  s +=
      rounding("DefaultVertexRounding", d.light_unit.vertex_rounding, "light_unit.vertex_rounding");
  s += line("DefaultInterpBits", v("InterpBits"), "light_unit.interp_bits (I): A1 input s2.(I-2)");
  s +=
      rounding("DefaultInterpRounding", d.light_unit.interp_rounding, "light_unit.interp_rounding");
  s += line("DefaultDomain", d.light_unit.domain == Domain::kAngle ? "DomainAngle" : "DomainVector",
            "light_unit.domain");
  s += line("DefaultRenormAddrBits", v("RenormAddrBits"), "light_unit.renorm_addr_bits (a)");
  s += line("DefaultRenormEntryBits", v("RenormEntryBits"), "light_unit.renorm_entry_bits");
  s +=
      rounding("DefaultRenormRounding", d.light_unit.renorm_rounding, "light_unit.renorm_rounding");
  s += "  // angular_unit\n";
  s += line("DefaultAngleBits", v("AngleBits"), "angular_unit.angle_bits (A)");
  s += line("DefaultCordicIterations", v("CordicIterations"), "angular_unit.cordic_iterations (n)");
  s += line("DefaultCordicFracBits", v("CordicFracBits"), "angular_unit.cordic_frac_bits (C)");
  s += line("DefaultCordicGuardBits", v("CordicGuardBits"), "angular_unit.cordic_guard_bits (G)");
  s += rounding("DefaultCordicRounding", d.angular_unit.cordic_rounding,
                "angular_unit.cordic_rounding");
  s += line("DefaultCosAddrBits", v("CosAddrBits"), "angular_unit.cos_addr_bits");
  s += line("DefaultCosEntryBits", v("CosEntryBits"), "angular_unit.cos_entry_bits (E)");
  s += line("DefaultShadeFracBits", v("ShadeFracBits"), "angular_unit.shade_frac_bits (S)");
  s += rounding("DefaultShadeRounding", d.angular_unit.shade_rounding,
                "angular_unit.shade_rounding");
  s += line("DefaultSpecAddrBits", v("SpecAddrBits"), "angular_unit.spec_addr_bits");
  s += line("DefaultSpecEntryBits", v("SpecEntryBits"), "angular_unit.spec_entry_bits (Es)");
  s += line("DefaultOutputBits", v("OutputBits"), "angular_unit.output_bits (B)");
  s += rounding("DefaultOutputRounding", d.angular_unit.output_rounding,
                "angular_unit.output_rounding");
  s += line("DefaultSampler",
            d.angular_unit.sampler == golden::SamplerMode::kNearest    ? "SamplerNearest"
            : d.angular_unit.sampler == golden::SamplerMode::kBilinear ? "SamplerBilinear"
                                                                       : "SamplerTrilinear",
            "angular_unit.sampler");
  s += "\n  // Unit latencies (cycles from acceptance to valid output without stalls).\n";
  s += line("L1Latency", std::to_string(kL1RotateLatency),
            "L1: the exact dot products, their narrowing");
  s += line("L1SharedLatency", std::to_string(kL1SharedRotateLatency),
            "L1 with three rotators: l's products, h's products, h's narrowing");
  s += line("L2Latency", std::to_string(kL2InterpolateLatency),
            "L2: weights, weighted sums, narrowing");
  s += line("RenormTableLatency", std::to_string(kRenormTableLatency),
            "|v|^2, table read, v y, narrowing");
  s += line("RenormNewtonLatency", std::to_string(kRenormTableLatency + kRenormNewtonSteps),
            "and Newton's y^2, m y^2, correction");
  s += line("A1FixedStages", std::to_string(kA1FixedStages),
            "A1 = 2 n + 3: alignment, K multiply, rounding");
  s += line("A3Latency", std::to_string(kA3ShadeLatency),
            "A3: cosines, combine, narrow, power, code");
  s += "\n  // Stage timing of the pipe (microarchitecture.*, TIMING.md). A stage's\n"
       "  // latency may exceed its unit's (a delay line pads it), never fall short.\n";
  const auto stage = [&](const char* prefix, const char* key, const StageTiming& t,
                         bool latency_is_stage) {
    std::string r =
        line(std::string("Default") + prefix + (latency_is_stage ? "StageLatency" : "Latency"),
             std::to_string(t.latency), std::string("microarchitecture.") + key + "_latency");
    r += line(std::string("Default") + prefix + "Ii", std::to_string(t.ii),
              std::string("microarchitecture.") + key + "_ii");
    r += line(std::string("Default") + prefix + "Depth", std::to_string(t.fifo_depth),
              std::string("microarchitecture.") + key + "_fifo_depth");
    return r;
  };
  s += line("DefaultPipes", v("Pipes"), "microarchitecture.pipes");
  s += stage("L1", "l1", m.l1, false);
  s += stage("L2", "l2", m.l2, true);
  s += stage("A1", "a1", m.a1, true);
  s += line("DefaultA2Depth", v("A2Depth"), "microarchitecture.a2_fifo_depth");
  s += stage("A3", "a3", m.a3, true);
  s += line("DefaultStateBuffers", std::to_string(m.state_buffers),
            "microarchitecture.state_buffers");
  s += line("DefaultTableWriteRate", std::to_string(m.table_write_rate),
            "microarchitecture.table_write_rate");
  s += "\n  // The configuration port's register map (model/include/bm/model/pipe_state.hpp,\n"
       "  // rtl/REGISTERS.md). A3 reads the power table StateReadOffset cycles after\n"
       "  // it accepts a fragment.\n";
  s += line("CfgAddrBits", std::to_string(kConfigAddrBits), "");
  s += line("CfgDataBits", "64", "");
  s += line("RegAmbient", std::to_string(kRegAmbient), "AMBIENT");
  s += line("RegSpecular", std::to_string(kRegSpecular), "SPECULAR");
  s += line("RegCommit", std::to_string(kRegCommit), "COMMIT");
  s += line("SpecTableBase", std::to_string(kSpecTableBase), "SPEC_TABLE[0]");
  s += line("StateReadOffset", std::to_string(kStateReadOffset), "");
  s += "\nendpackage\n";
  return s;
}

}  // namespace bm::model
