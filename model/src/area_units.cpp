#include "bm/model/area_units.hpp"

#include "bm/model/rtl_build.hpp"

namespace bm::model {

namespace {

// Field widths of bm_pipe's links (its localparams of the same names).
struct PipeWidths {
  std::int64_t setup = 0;      // L1's set-up: l', h' of three vertices, or their angles
  std::int64_t frag_user = 0;  // state copy, texel fields, pixel
  std::int64_t l2 = 0;
  std::int64_t a1 = 0;
  std::int64_t a2_user = 0;
  std::int64_t a3 = 0;
};

constexpr std::int64_t kCoordBits = 16;  // bm_top's CoordBits
constexpr std::int64_t kAddrBits = 32;   // bm_top's AddrBits
constexpr std::int64_t kPixelWidth = 2 * kCoordBits;

PipeWidths pipe_widths(const Params& p) {
  const bool angle = p.light_unit.domain == Domain::kAngle;
  const bool filter = p.angular_unit.sampler != golden::SamplerMode::kNearest;
  const std::int64_t a = p.angular_unit.angle_bits;
  const std::int64_t filter_width = 2 * (p.host.uv_frac_bits + 1) + p.host.lod_frac_bits + 4;
  const std::int64_t texel_width = filter ? filter_width : 2 * kCoordBits;
  const std::int64_t vec_width = 3 * static_cast<std::int64_t>(p.light_unit.interp_bits);
  PipeWidths w;
  w.setup = angle ? 4 * 3 * a : 2 * 9 * static_cast<std::int64_t>(p.light_unit.vertex_bits);
  w.frag_user = 1 + texel_width + kPixelWidth;
  w.a1 = 4 * a + 2 + w.frag_user;
  w.l2 = angle ? w.a1 : 2 * vec_width + 2 + w.frag_user;
  w.a2_user = 4 * a + 2 + 1 + kPixelWidth;
  w.a3 = p.angular_unit.output_bits + 4 + kPixelWidth;
  return w;
}

}  // namespace

std::vector<AreaUnitInstance> area_units(const Params& p) {
  const int pipes = p.microarchitecture.pipes;
  const auto v = [&](const char* name) -> std::int64_t { return rtl_parameter_value(name, p); };
  const auto with = [&](std::initializer_list<const char*> names) {
    std::map<std::string, std::int64_t> m;
    for (const char* n : names) m[n] = v(n);
    return m;
  };
  const PipeWidths w = pipe_widths(p);
  const RtlUnitLatencies unit = rtl_unit_latencies(p);
  const bool angle = p.light_unit.domain == Domain::kAngle;
  std::vector<AreaUnitInstance> out;
  const auto add = [&](const char* instance, const char* unit_name, const char* module,
                       int per_pipe, std::map<std::string, std::int64_t> parameters) {
    out.push_back({instance, unit_name, module, per_pipe * pipes, std::move(parameters)});
  };
  const auto stage = [&](const char* instance, std::int64_t width, const StageTiming& t,
                         int unit_latency) {
    add(instance, "padded_stage", "bm_padded_stage", 1,
        {{"Width", width},
         {"Latency", t.latency},
         {"UnitLatency", unit_latency},
         {"Ii", t.ii},
         {"Depth", t.fifo_depth}});
  };
  const auto a1_to_angles = [&](std::int64_t in_bits, std::int64_t user_width) {
    auto m = with(
        {"AngleBits", "CordicIterations", "CordicFracBits", "CordicGuardBits", "CordicRounding"});
    m["InBits"] = in_bits;
    m["UserWidth"] = user_width;
    return m;
  };
  const MicroArchParams& a = p.microarchitecture;

  // L1
  stage("l1_stage", w.setup, a.l1, unit.l1);
  auto rotate = with({"FrameBits", "VectorBits", "VertexBits", "VertexRounding"});
  rotate["UserWidth"] = 1;
  if (a.l1.ii >= 2) {
    add("l1", "l1_rotate_shared", "bm_l1_rotate_shared", 1, rotate);
  } else {
    add("l1", "l1_rotate", "bm_l1_rotate", 1, rotate);
  }
  if (angle) {
    add("l1_convert", "a1_to_angles", "bm_a1_to_angles", 6, a1_to_angles(v("VertexBits"), 1));
  }

  // L2
  stage("l2_stage", w.l2, a.l2, unit.l2);
  if (angle) {
    auto m = with({"BaryFracBits", "AngleBits", "InterpRounding"});
    m["UserWidth"] = w.frag_user;
    add("l2", "l2_angles", "bm_l2_angles", 1, m);
  } else {
    auto m = with({"BaryFracBits", "VertexBits", "InterpBits", "InterpRounding"});
    m["UserWidth"] = w.frag_user;
    add("l2", "l2_interpolate", "bm_l2_interpolate", 1, m);
    if (p.light_unit.renormalize != Renormalize::kOff) {
      const bool newton = p.light_unit.renormalize == Renormalize::kNewton;
      auto r = with({"InterpBits", "RenormAddrBits", "RenormEntryBits", "RenormRounding"});
      r["Newton"] = newton ? 1 : 0;
      r["UserWidth"] = 1 + w.frag_user;
      add("renormalize", newton ? "renormalize_newton" : "renormalize_table", "bm_renormalize", 1,
          r);
    }
  }

  // A1
  stage("a1_stage", w.a1, a.a1, unit.a1);
  if (!angle) {
    add("a1_light", "a1_to_angles", "bm_a1_to_angles", 1,
        a1_to_angles(v("InterpBits"), 2 + w.frag_user));
    add("a1_half", "a1_to_angles", "bm_a1_to_angles", 1, a1_to_angles(v("InterpBits"), 1));
  }

  // A2
  if (p.angular_unit.sampler == golden::SamplerMode::kNearest) {
    auto m = with({"TexelBytes", "TexelThetaBits", "TexelPhiBits", "AngleBits", "A2Depth"});
    m.erase("A2Depth");
    m["Depth"] = a.a2_fifo_depth;
    m["CoordBits"] = kCoordBits;
    m["AddrBits"] = kAddrBits;
    m["UserWidth"] = w.a2_user;
    add("a2", "a2_fetch", "bm_a2_fetch", 1, m);
  } else {
    const bool trilinear = p.angular_unit.sampler == golden::SamplerMode::kTrilinear;
    auto m = with({"TexelBytes", "TexelVectorBits", "UvFracBits", "LodFracBits", "AngleBits",
                   "CordicIterations", "CordicFracBits", "CordicGuardBits", "CordicRounding"});
    m["CoordBits"] = kCoordBits;
    m["AddrBits"] = kAddrBits;
    m["LevelBits"] = 5;
    m["MaxLevels"] = 16;
    m["Trilinear"] = trilinear ? 1 : 0;
    m["Depth"] = a.a2_fifo_depth;
    m["UserWidth"] = w.a2_user;
    add("a2", trilinear ? "a2_filter_trilinear" : "a2_filter_bilinear", "bm_a2_filter", 1, m);
  }

  // A3
  stage("a3_stage", w.a3, a.a3, unit.a3);
  auto shade = with({"AngleBits", "CosAddrBits", "CosEntryBits", "ShadeFracBits", "ShadeRounding",
                     "SpecAddrBits", "SpecEntryBits", "OutputBits", "OutputRounding",
                     "CoefFracBits", "StateBuffers", "TableWriteRate"});
  shade["TableWritePort"] = 1;
  shade["UserWidth"] = 2 + kPixelWidth;
  shade["ExposeTerms"] = 0;
  add("a3", "a3_shade", "bm_a3_shade", 1, shade);

  // The programmable state.
  auto state =
      with({"CoefFracBits", "SpecAddrBits", "SpecEntryBits", "StateBuffers", "TableWriteRate"});
  state["Triangles"] = a.l1.fifo_depth;
  state["Fragments"] = a.l2.fifo_depth + a.a1.fifo_depth + a.a2_fifo_depth + a.a3.fifo_depth;
  add("state", "state", "bm_state", 1, state);
  return out;
}

}  // namespace bm::model
