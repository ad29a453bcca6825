#include "bm/model/params.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bm/model/params_json.hpp"

namespace bm::model {
namespace {

using nlohmann::json;

// Runs f, which must throw ParamError, and returns the message.
template <typename F>
std::string param_error(F&& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParamError";
  return "";
}

// The message of a ParamError must start with the dotted key and ": ", so that
// the CLI's one-line error points the user at the line to fix.
void expect_key_error(const json& j, const std::string& key) {
  SCOPED_TRACE(j.dump());
  const std::string msg = param_error([&] { params_from_json(j); });
  EXPECT_EQ(msg.rfind(key + ": ", 0), 0u) << msg;
}

void expect_invalid(const Params& p, const std::string& key) {
  const std::string msg = param_error([&] { validate(p); });
  EXPECT_EQ(msg.rfind(key + ": ", 0), 0u) << msg;
}

// A parameter set that differs from the defaults in every field but the
// domain (the angle domain forbids renormalization, which is changed here),
// so that a round trip which dropped or swapped a field would show.
Params every_field_changed() {
  Params p;
  p.host.frame_bits = 17;
  p.host.vector_bits = 15;
  p.host.bary_frac_bits = 14;
  p.host.texel_theta_bits = 9;
  p.host.texel_phi_bits = 11;
  p.host.coef_frac_bits = 8;
  p.host.texel_vector_bits = 10;
  p.host.uv_frac_bits = 12;
  p.host.lod_frac_bits = 3;
  p.light_unit.vertex_bits = 18;
  p.light_unit.vertex_rounding = Rounding::kTruncate;
  p.light_unit.interp_bits = 20;
  p.light_unit.interp_rounding = Rounding::kRoundHalfUp;
  p.light_unit.renormalize = Renormalize::kNewton;
  p.light_unit.renorm_addr_bits = 6;
  p.light_unit.renorm_entry_bits = 14;
  p.light_unit.renorm_rounding = Rounding::kTruncate;
  p.light_unit.domain = Domain::kVector;
  p.angular_unit.angle_bits = 13;
  p.angular_unit.cordic_iterations = 11;
  p.angular_unit.cordic_frac_bits = 18;
  p.angular_unit.cordic_guard_bits = 3;
  p.angular_unit.cordic_rounding = Rounding::kConvergent;
  p.angular_unit.cos_addr_bits = 9;
  p.angular_unit.cos_entry_bits = 13;
  p.angular_unit.shade_frac_bits = 14;
  p.angular_unit.shade_rounding = Rounding::kConvergent;
  p.angular_unit.spec_addr_bits = 7;
  p.angular_unit.spec_entry_bits = 11;
  p.angular_unit.output_bits = 10;
  p.angular_unit.output_rounding = Rounding::kTruncate;
  p.angular_unit.sampler = golden::SamplerMode::kTrilinear;
  return p;
}

TEST(Params, DefaultsValidate) {
  EXPECT_NO_THROW(validate(Params{}));
  EXPECT_NO_THROW(validate(every_field_changed()));
}

TEST(Params, DefaultsAreTheDocumentedReferenceSet) {
  // DATAPATH.md section 0 gives the defaults in brackets.
  const Params p;
  EXPECT_EQ(p.angular_unit.angle_bits, 12);
  EXPECT_EQ(p.angular_unit.cordic_frac_bits, 16);
  EXPECT_EQ(p.angular_unit.cordic_guard_bits, 4);
  EXPECT_EQ(p.angular_unit.shade_frac_bits, 12);
  EXPECT_EQ(p.angular_unit.cos_entry_bits, 12);
  EXPECT_EQ(p.angular_unit.output_bits, 8);
  EXPECT_EQ(p.host.bary_frac_bits, 16);
  EXPECT_EQ(p.host.coef_frac_bits, 10);
  EXPECT_EQ(p.light_unit.vertex_bits, 16);
  EXPECT_EQ(p.light_unit.interp_bits, 18);
  EXPECT_EQ(p.light_unit.renormalize, Renormalize::kOff);
  EXPECT_EQ(p.light_unit.domain, Domain::kVector);
  // Section 5a.
  EXPECT_EQ(p.host.texel_vector_bits, 8);
  EXPECT_EQ(p.host.uv_frac_bits, 16);
  EXPECT_EQ(p.host.lod_frac_bits, 4);
  EXPECT_EQ(p.angular_unit.sampler, golden::SamplerMode::kNearest);
  EXPECT_EQ(p.angular_unit.cordic_rounding, Rounding::kRoundHalfUp);
  EXPECT_EQ(p.light_unit.vertex_rounding, Rounding::kConvergent);
}

TEST(ParamsJson, RoundTripDefaults) {
  const json j = to_json(Params{});
  EXPECT_EQ(to_json(params_from_json(j)), j);
  // Every datapath key is written, in its section (other sections, such as
  // the micro-architecture's timing, are not the datapath's).
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("host").size(), 9u);
  EXPECT_EQ(j.at("light_unit").size(), 9u);
  EXPECT_EQ(j.at("angular_unit").size(), 14u);
  EXPECT_EQ(j.at("light_unit").at("renormalize"), "off");
  EXPECT_EQ(j.at("light_unit").at("vertex_rounding"), "convergent");
  EXPECT_EQ(j.at("angular_unit").at("angle_bits"), 12);
}

TEST(ParamsJson, RoundTripEveryFieldChanged) {
  const Params p = every_field_changed();
  const json j = to_json(p);
  const Params q = params_from_json(j);
  EXPECT_EQ(to_json(q), j);
  EXPECT_NE(j, to_json(Params{}));
  // Spot checks that the values land in the right fields, not only that the
  // JSON image is stable.
  EXPECT_EQ(q.host.vector_bits, 15);
  EXPECT_EQ(q.light_unit.renorm_rounding, Rounding::kTruncate);
  EXPECT_EQ(q.light_unit.renormalize, Renormalize::kNewton);
  EXPECT_EQ(q.angular_unit.cordic_guard_bits, 3);
  EXPECT_EQ(q.angular_unit.output_rounding, Rounding::kTruncate);
  EXPECT_EQ(q.angular_unit.sampler, golden::SamplerMode::kTrilinear);
  EXPECT_EQ(q.host.uv_frac_bits, 12);
  EXPECT_EQ(j["angular_unit"]["sampler"], "trilinear");
  // Through text, as a file would be.
  EXPECT_EQ(to_json(params_from_json(json::parse(j.dump(2)))), j);

  Params angle;
  angle.light_unit.domain = Domain::kAngle;
  const Params r = params_from_json(to_json(angle));
  EXPECT_EQ(r.light_unit.domain, Domain::kAngle);
  EXPECT_EQ(to_json(r), to_json(angle));
}

TEST(ParamsJson, PartialFileKeepsDefaults) {
  const Params p = params_from_json(
      json::parse(R"({"light_unit": {"interp_bits": 20, "renormalize": "table"}})"));
  EXPECT_EQ(p.light_unit.interp_bits, 20);
  EXPECT_EQ(p.light_unit.renormalize, Renormalize::kTable);
  Params expected;
  expected.light_unit.interp_bits = 20;
  expected.light_unit.renormalize = Renormalize::kTable;
  EXPECT_EQ(to_json(p), to_json(expected));
  // An empty object and empty sections are the defaults.
  EXPECT_EQ(to_json(params_from_json(json::object())), to_json(Params{}));
  EXPECT_EQ(to_json(params_from_json(json::parse(R"({"host": {}, "angular_unit": {}})"))),
            to_json(Params{}));
}

TEST(ParamsJson, UnknownSectionAndKey) {
  expect_key_error(json::parse(R"({"shader": {"angle_bits": 12}})"), "shader");
  expect_key_error(json::parse(R"({"host": {"frame_bit": 16}})"), "host.frame_bit");
  // A key of another section is unknown in this one.
  expect_key_error(json::parse(R"({"host": {"angle_bits": 12}})"), "host.angle_bits");
  expect_key_error(json::parse(R"({"host": 3})"), "host");
  expect_key_error(json::parse("[1, 2]"), "parameters");
}

TEST(ParamsJson, WrongTypes) {
  // A string, a float, a bool for an integer.
  expect_key_error(json::parse(R"({"host": {"frame_bits": "16"}})"), "host.frame_bits");
  expect_key_error(json::parse(R"({"host": {"frame_bits": 16.0}})"), "host.frame_bits");
  expect_key_error(json::parse(R"({"host": {"frame_bits": true}})"), "host.frame_bits");
  expect_key_error(json::parse(R"({"angular_unit": {"angle_bits": null}})"),
                   "angular_unit.angle_bits");
  // An integer for an enum.
  expect_key_error(json::parse(R"({"light_unit": {"vertex_rounding": 1}})"),
                   "light_unit.vertex_rounding");
  expect_key_error(json::parse(R"({"light_unit": {"domain": 0}})"), "light_unit.domain");
  // A name that is not one of the enum's.
  expect_key_error(json::parse(R"({"light_unit": {"renormalize": "exact"}})"),
                   "light_unit.renormalize");
  expect_key_error(json::parse(R"({"angular_unit": {"shade_rounding": "Truncate"}})"),
                   "angular_unit.shade_rounding");
  expect_key_error(json::parse(R"({"light_unit": {"domain": "angles"}})"), "light_unit.domain");
  expect_key_error(json::parse(R"({"angular_unit": {"sampler": "anisotropic"}})"),
                   "angular_unit.sampler");
}

TEST(ParamsJson, OutOfRangeWidths) {
  expect_key_error(json::parse(R"({"light_unit": {"interp_bits": 27}})"), "light_unit.interp_bits");
  expect_key_error(json::parse(R"({"light_unit": {"interp_bits": 3}})"), "light_unit.interp_bits");
  expect_key_error(json::parse(R"({"angular_unit": {"angle_bits": 21}})"),
                   "angular_unit.angle_bits");
  expect_key_error(json::parse(R"({"host": {"frame_bits": -16}})"), "host.frame_bits");
  // Far outside int: rejected before the conversion to int, not wrapped.
  expect_key_error(json::parse(R"({"host": {"frame_bits": 4294967312}})"), "host.frame_bits");
  expect_key_error(json::parse(R"({"angular_unit": {"output_bits": 0}})"),
                   "angular_unit.output_bits");
  expect_key_error(json::parse(R"({"host": {"texel_vector_bits": 3}})"), "host.texel_vector_bits");
  expect_key_error(json::parse(R"({"host": {"lod_frac_bits": 9}})"), "host.lod_frac_bits");
  // 15 + 2 * 24 + 8 = 71 blend fraction bits do not fit.
  expect_key_error(
      json::parse(R"({"host": {"texel_vector_bits": 16, "uv_frac_bits": 24, "lod_frac_bits": 8}})"),
      "host.uv_frac_bits");
}

TEST(ParamsValidate, InconsistentCombinations) {
  {
    Params p;
    p.light_unit.domain = Domain::kAngle;
    EXPECT_NO_THROW(validate(p));
    p.light_unit.renormalize = Renormalize::kTable;
    expect_invalid(p, "light_unit.renormalize");
    p.light_unit.renormalize = Renormalize::kNewton;
    expect_invalid(p, "light_unit.renormalize");
  }
  {
    // theta_n spans a quarter circle: at most angle_bits - 2 bits.
    Params p;
    p.host.texel_theta_bits = p.angular_unit.angle_bits - 2;
    EXPECT_NO_THROW(validate(p));
    p.host.texel_theta_bits = p.angular_unit.angle_bits - 1;
    expect_invalid(p, "host.texel_theta_bits");
  }
  {
    Params p;
    p.host.texel_phi_bits = p.angular_unit.angle_bits;
    EXPECT_NO_THROW(validate(p));
    p.host.texel_phi_bits = p.angular_unit.angle_bits + 1;
    expect_invalid(p, "host.texel_phi_bits");
  }
  {
    // The quarter-wave table cannot have more buckets than angles per quadrant.
    Params p;
    p.angular_unit.cos_addr_bits = p.angular_unit.angle_bits - 2;
    EXPECT_NO_THROW(validate(p));
    p.angular_unit.cos_addr_bits = p.angular_unit.angle_bits - 1;
    expect_invalid(p, "angular_unit.cos_addr_bits");
  }
  {
    Params p;
    p.angular_unit.cordic_iterations = p.angular_unit.cordic_frac_bits;
    EXPECT_NO_THROW(validate(p));
    p.angular_unit.cordic_iterations = p.angular_unit.cordic_frac_bits + 1;
    expect_invalid(p, "angular_unit.cordic_iterations");
  }
  {
    // |l|^2 has 2 (interp_bits - 2) fraction bits to address the table with.
    Params p;
    p.light_unit.interp_bits = 6;
    p.light_unit.renorm_addr_bits = 8;  // = 2 * (6 - 2)
    EXPECT_NO_THROW(validate(p));
    p.light_unit.renorm_addr_bits = 9;
    expect_invalid(p, "light_unit.renorm_addr_bits");
  }
  {
    // Six cosine tables of 2^16 entries of 24 bits: 6 * 65536 * 3 bytes =
    // 1179648 > 1 MiB = 1048576; with 2^15 entries 589824 bytes are fine.
    Params p;
    p.angular_unit.angle_bits = 18;
    p.angular_unit.cos_entry_bits = 24;
    p.angular_unit.cos_addr_bits = 15;
    EXPECT_NO_THROW(validate(p));
    p.angular_unit.cos_addr_bits = 16;
    EXPECT_GT(total_table_bytes(p), kMaxTotalTableBytes);
    expect_invalid(p, "tables");
  }
}

// DATAPATH.md section 4: "Each table is limited to 2^16 entries". The power
// table has 2^spec_addr_bits + 1 entries, so spec_addr_bits = 16 makes 65537
// entries and must be rejected; validate() accepts spec_addr_bits up to
// kMaxTableAddrBits = 16 (params.cpp, validate_angular_unit). Disabled until
// the code (or the spec) is fixed; the lead decides which.
TEST(ParamsValidate, SpecularTableOfMoreThan2To16EntriesIsRejected) {
  Params p;
  p.angular_unit.shade_frac_bits = 16;
  p.angular_unit.spec_addr_bits = 15;  // 32769 entries
  EXPECT_NO_THROW(validate(p));
  p.angular_unit.spec_addr_bits = 16;  // 65537 entries > 2^16
  ASSERT_GT(table_sizes(p)[1].entries, std::int64_t{1} << kMaxTableAddrBits);
  expect_invalid(p, "angular_unit.spec_addr_bits");
}

TEST(ParamsValidate, InconsistencyThroughJsonNamesTheKey) {
  expect_key_error(json::parse(R"({"light_unit": {"domain": "angle", "renormalize": "newton"}})"),
                   "light_unit.renormalize");
  expect_key_error(json::parse(R"({"host": {"texel_phi_bits": 13}})"), "host.texel_phi_bits");
}

TEST(ParamsTables, DefaultSizesByHand) {
  // cosine:   6 copies x 2^10 entries x 12 bits / 8 = 6 x 1536  = 9216
  // specular: 1 copy  x (2^8 + 1) entries x 12 bits / 8         =  385.5
  // atan:     4 copies x 12 entries x (12 + 4) bits / 8 = 4 x 24 =   96
  // total                                                       = 9697.5
  // DATAPATH.md section 8 quotes this figure.
  const std::vector<TableSize> t = table_sizes(Params{});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].instances, 6);
  EXPECT_EQ(t[0].entries, 1024);
  EXPECT_EQ(t[0].entry_bits, 12);
  EXPECT_DOUBLE_EQ(t[0].bytes(), 9216.0);
  EXPECT_EQ(t[1].instances, 1);
  EXPECT_EQ(t[1].entries, 257);
  EXPECT_EQ(t[1].entry_bits, 12);
  EXPECT_DOUBLE_EQ(t[1].bytes(), 385.5);
  EXPECT_EQ(t[2].instances, 4);
  EXPECT_EQ(t[2].entries, 12);
  EXPECT_EQ(t[2].entry_bits, 16);
  EXPECT_DOUBLE_EQ(t[2].bytes(), 96.0);
  EXPECT_DOUBLE_EQ(total_table_bytes(Params{}), 9697.5);
  // Within the 16.75 KB budget of Sung Kim et al.
  EXPECT_LE(total_table_bytes(Params{}), 16.75 * 1024);
}

TEST(ParamsTables, RenormalizeTableAddsTwoRsqrtTables) {
  // 1/sqrt over m in [1/4, 1): 3 * 2^(8 - 2) = 192 entries of 16 bits, one per
  // light vector: 2 x 192 x 16 / 8 = 768 bytes; total 9697.5 + 768 = 10465.5.
  Params p;
  p.light_unit.renormalize = Renormalize::kTable;
  const std::vector<TableSize> t = table_sizes(p);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[3].instances, 2);
  EXPECT_EQ(t[3].entries, 192);
  EXPECT_EQ(t[3].entry_bits, 16);
  EXPECT_DOUBLE_EQ(t[3].bytes(), 768.0);
  EXPECT_DOUBLE_EQ(total_table_bytes(p), 10465.5);
  // Newton needs the same seed table.
  p.light_unit.renormalize = Renormalize::kNewton;
  EXPECT_DOUBLE_EQ(total_table_bytes(p), 10465.5);
  // A smaller address: 3 * 2^(5 - 2) = 24 entries x 12 bits x 2 = 72 bytes.
  p.light_unit.renorm_addr_bits = 5;
  p.light_unit.renorm_entry_bits = 12;
  EXPECT_DOUBLE_EQ(total_table_bytes(p), 9697.5 + 72.0);
}

TEST(ParamsJson, DerivedJson) {
  const json d = derived_json(Params{});
  ASSERT_TRUE(d.contains("tables"));
  ASSERT_EQ(d.at("tables").size(), 3u);
  const json& cos = d.at("tables").at(0);
  EXPECT_EQ(cos.at("instances"), 6);
  EXPECT_EQ(cos.at("entries"), 1024);
  EXPECT_EQ(cos.at("entry_bits"), 12);
  EXPECT_DOUBLE_EQ(cos.at("bytes").get<double>(), 9216.0);
  EXPECT_FALSE(cos.at("name").get<std::string>().empty());
  EXPECT_DOUBLE_EQ(d.at("tables").at(1).at("bytes").get<double>(), 385.5);
  EXPECT_DOUBLE_EQ(d.at("tables").at(2).at("bytes").get<double>(), 96.0);
  EXPECT_DOUBLE_EQ(d.at("total_table_bytes").get<double>(), 9697.5);
  // 10 bits of theta_n and 10 of phi_n per texel.
  EXPECT_EQ(d.at("texel_bits"), 20);

  Params p;
  p.light_unit.renormalize = Renormalize::kTable;
  p.host.texel_phi_bits = 12;
  const json e = derived_json(p);
  EXPECT_EQ(e.at("tables").size(), 4u);
  EXPECT_EQ(e.at("tables").at(3).at("entries"), 192);
  EXPECT_DOUBLE_EQ(e.at("total_table_bytes").get<double>(), 10465.5);
  EXPECT_EQ(e.at("texel_bits"), 22);
}

TEST(ParamsNames, EnumNamesRoundTrip) {
  for (Renormalize r : {Renormalize::kOff, Renormalize::kNewton, Renormalize::kTable}) {
    EXPECT_EQ(parse_renormalize(to_string(r)), r);
  }
  for (Domain d : {Domain::kVector, Domain::kAngle}) EXPECT_EQ(parse_domain(to_string(d)), d);
  EXPECT_EQ(to_string(Renormalize::kNewton), "newton");
  EXPECT_EQ(to_string(Domain::kAngle), "angle");
  EXPECT_FALSE(parse_renormalize("Off").has_value());
  EXPECT_FALSE(parse_domain("").has_value());
}

}  // namespace
}  // namespace bm::model

namespace bm::model {
namespace {

// The memory_system section: read and written like every other, its
// impossible configurations named by key before any run.
TEST(ParamsMemorySystem, SectionRoundTripsAndReadsIntoTheFields) {
  const json j = json::parse(R"({"microarchitecture": {"pipes": 2},
    "memory_system": {"kind": "shared", "l1_bytes": 2048, "l1_ways": 4, "l1_replacement": "random",
                      "l2_bytes": 65536, "l2_line_bytes": 128, "bytes_per_cycle": 16,
                      "dram_banks": 8, "dram_row_miss_latency": 60, "layout": "blocked",
                      "layout_block": 8}})");
  const Params p = params_from_json(j);
  const MemorySystemParams& ms = p.microarchitecture.memory_system;
  EXPECT_EQ(ms.kind, MemorySystemKind::kShared);
  EXPECT_EQ(ms.l1.bytes, 2048);
  EXPECT_EQ(ms.l1.ways, 4);
  EXPECT_EQ(ms.l1.replacement, Replacement::kRandom);
  EXPECT_EQ(ms.l1.line_bytes, 32);  // the default
  EXPECT_EQ(ms.l2.bytes, 65536);
  EXPECT_EQ(ms.l2.line_bytes, 128);
  EXPECT_EQ(ms.bytes_per_cycle, 16);
  EXPECT_EQ(ms.dram.banks, 8);
  EXPECT_EQ(ms.dram.row_miss_latency, 60);
  EXPECT_EQ(ms.layout, LayoutKind::kBlocked);
  EXPECT_EQ(ms.layout_block, 8);
  EXPECT_EQ(to_json(params_from_json(to_json(p))), to_json(p));
  EXPECT_EQ(to_json(p)["memory_system"]["layout"], "blocked");
  // The private port is the default: the section changes nothing there.
  EXPECT_EQ(Params{}.microarchitecture.memory_system.kind, MemorySystemKind::kPrivate);
}

TEST(ParamsMemorySystem, ImpossibleConfigurationsNameTheirKey) {
  const auto shared = [](const std::string& body) {
    return json::parse(R"({"memory_system": {"kind": "shared", )" + body + "}}");
  };
  expect_key_error(shared(R"("l1_ways": 0)"), "memory_system.l1_ways");
  expect_key_error(shared(R"("l1_bytes": 16, "l1_line_bytes": 32)"), "memory_system.l1_line_bytes");
  expect_key_error(shared(R"("l1_bytes": 3072)"), "memory_system.l1_bytes");
  expect_key_error(shared(R"("l1_mshrs": 65)"), "memory_system.l1_mshrs");
  expect_key_error(shared(R"("bytes_per_cycle": 0)"), "memory_system.bytes_per_cycle");
  expect_key_error(shared(R"("dram_banks": 3)"), "memory_system.dram_banks");
  expect_key_error(shared(R"("l1_line_bytes": 2, "l1_bytes": 1024)"),
                   "memory_system.l1_line_bytes");  // narrower than a 4-byte texel
  expect_key_error(shared(R"("layout": "hilbert")"), "memory_system.layout");
  expect_key_error(shared(R"("layout_block": 6)"), "memory_system.layout_block");
  expect_key_error(shared(R"("l3_bytes": 6)"), "memory_system.l3_bytes");
  expect_key_error(json::parse(R"({"memory_system": {"kind": "both"}})"), "memory_system.kind");
  // The private port's cache and the shared L1 are not both meant.
  expect_key_error(json::parse(R"({"microarchitecture": {"cache_bytes": 4096},
                                   "memory_system": {"kind": "shared"}})"),
                   "microarchitecture.cache_bytes");
}

}  // namespace
}  // namespace bm::model
