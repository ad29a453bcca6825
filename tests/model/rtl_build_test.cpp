// The RTL build's files from the parameter set (bm::model::rtl_build): the
// committed package rtl/bm_pkg.sv is the generator's output (a test that
// fails on any drift), the parameter files name what each module takes, and
// hardware the RTL does not have is refused with the key's name.
#include "bm/model/rtl_build.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bm/model/params_json.hpp"
#include "bm/model/pipe_state.hpp"

namespace bm::model {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RtlBuild, CommittedPackageIsTheGeneratorsOutput) {
  EXPECT_EQ(read_file(std::string(BM_RTL_DIR) + "/bm_pkg.sv"), rtl_package())
      << "rtl/bm_pkg.sv differs from the generator: run build/release/bm_rtl_build --package "
         "rtl/bm_pkg.sv";
}

// The value of `localparam int unsigned <name> = <value>;` in a package.
std::string constant(const std::string& pkg, const std::string& name) {
  const std::size_t at = pkg.find("localparam int unsigned " + name + " ");
  if (at == std::string::npos) return "(absent)";
  const std::size_t eq = pkg.find("= ", at) + 2;
  return pkg.substr(eq, pkg.find(';', eq) - eq);
}

TEST(RtlBuild, CommittedRegisterPageIsTheGeneratorsOutput) {
  EXPECT_EQ(read_file(std::string(BM_RTL_DIR) + "/REGISTERS.md"), register_map_markdown(Params{}))
      << "rtl/REGISTERS.md differs from the generator: run build/release/bm_rtl_build "
         "--registers rtl/REGISTERS.md";
}

TEST(RtlBuild, PackageHoldsTheDefaultsAndCodes) {
  const std::string pkg = rtl_package();
  EXPECT_EQ(constant(pkg, "RoundTruncate"), "0");
  EXPECT_EQ(constant(pkg, "RoundHalfUp"), "1");
  EXPECT_EQ(constant(pkg, "RoundConvergent"), "2");
  EXPECT_EQ(constant(pkg, "RenormNewton"), "2");
  EXPECT_EQ(constant(pkg, "DefaultAngleBits"), "12");
  EXPECT_EQ(constant(pkg, "DefaultCordicRounding"), "RoundHalfUp");
  EXPECT_EQ(constant(pkg, "DefaultVertexRounding"), "RoundConvergent");
  EXPECT_EQ(constant(pkg, "DefaultTexelBytes"), "4");  // 10 + 10 bits
  EXPECT_EQ(constant(pkg, "DefaultA1StageLatency"), "27");
  EXPECT_EQ(constant(pkg, "DefaultL1Ii"), "2");
  EXPECT_EQ(constant(pkg, "RenormNewtonLatency"), "7");
  EXPECT_EQ(constant(pkg, "A3Latency"), "5");
  EXPECT_EQ(constant(pkg, "DefaultPipes"), "1");
  EXPECT_EQ(constant(pkg, "DomainVector"), "0");
  EXPECT_EQ(constant(pkg, "DomainAngle"), "1");
  EXPECT_EQ(constant(pkg, "DefaultDomain"), "DomainVector");
  EXPECT_EQ(constant(pkg, "L1Latency"), "2");
  EXPECT_EQ(constant(pkg, "L1SharedLatency"), "3");
}

TEST(RtlBuild, CodesAreTheRtlsIntegers) {
  EXPECT_EQ(rtl_code(Rounding::kTruncate), 0);
  EXPECT_EQ(rtl_code(Rounding::kRoundHalfUp), 1);
  EXPECT_EQ(rtl_code(Rounding::kConvergent), 2);
  EXPECT_EQ(rtl_code(Renormalize::kOff), 0);
  EXPECT_EQ(rtl_code(Renormalize::kTable), 1);
  EXPECT_EQ(rtl_code(Renormalize::kNewton), 2);
  EXPECT_EQ(rtl_code(Domain::kVector), 0);
  EXPECT_EQ(rtl_code(Domain::kAngle), 1);
}

// The units bm_pipe builds for a parameter set, by hand: the default L1
// (ii 2) is the shared rotator (3 cycles), ii 1 the full-rate one (2); the
// angle domain adds A1's 2 n + 3 to L1 and leaves A1 a delay (0); L2 is 3,
// plus renormalization's 4 (table) or 7 (newton); A3 is 5.
TEST(RtlBuild, UnitLatenciesFollowTheHardware) {
  Params p;
  RtlUnitLatencies u = rtl_unit_latencies(p);
  EXPECT_EQ(u.l1, 3);
  EXPECT_EQ(u.l2, 3);
  EXPECT_EQ(u.a1, 27);  // 2 * 12 + 3
  EXPECT_EQ(u.a3, 5);
  p.microarchitecture.l1.ii = 1;
  p.light_unit.renormalize = Renormalize::kNewton;
  u = rtl_unit_latencies(p);
  EXPECT_EQ(u.l1, 2);
  EXPECT_EQ(u.l2, 10);
  p = Params{};
  p.light_unit.domain = Domain::kAngle;
  p.angular_unit.cordic_iterations = 10;
  u = rtl_unit_latencies(p);
  EXPECT_EQ(u.l1, 26);  // 3 + 2 * 10 + 3
  EXPECT_EQ(u.l2, 3);
  EXPECT_EQ(u.a1, 0);
}

std::string value(const std::vector<RtlParameter>& ps, const std::string& name) {
  for (const RtlParameter& p : ps) {
    if (p.name == name) return p.value;
  }
  return "(absent)";
}

TEST(RtlBuild, DefaultHardwarePassesOnlyTheTables) {
  Params p;
  p.microarchitecture.memory_latency = 77;  // the environment is not the hardware
  const auto top = rtl_parameters(p, RtlModule::kTop, "/t");
  ASSERT_EQ(top.size(), 5u);
  EXPECT_EQ(value(top, "CosFile"), "\\\"/t/bm_cos.memh\\\"");
  EXPECT_EQ(value(top, "AngleBits"), "(absent)");
  const auto newton = rtl_parameters(p, RtlModule::kRenormNewton, "/t");
  EXPECT_EQ(value(newton, "Newton"), "1'b1");
  EXPECT_EQ(value(newton, "RsqrtFile"), "\\\"/t/bm_rsqrt.memh\\\"");
}

TEST(RtlBuild, OtherHardwareGivesEveryParameterOfTheModule) {
  Params p;
  p.angular_unit.angle_bits = 14;
  p.angular_unit.cordic_guard_bits = 2;
  p.angular_unit.cordic_frac_bits = 18;
  p.host.texel_theta_bits = 4;
  p.host.texel_phi_bits = 4;
  p.light_unit.interp_rounding = Rounding::kTruncate;
  const auto cordic = rtl_parameters(p, RtlModule::kCordic, "/t");
  EXPECT_EQ(value(cordic, "Width"), "23");       // C + 5
  EXPECT_EQ(value(cordic, "AtanBits"), "16");    // A + G
  EXPECT_EQ(value(cordic, "AngleWidth"), "17");  // A + G + 1
  EXPECT_EQ(value(cordic, "Iterations"), "12");
  const auto top = rtl_parameters(p, RtlModule::kTop, "/t");
  EXPECT_EQ(value(top, "TexelBytes"), "1");  // 8 bits
  EXPECT_EQ(value(top, "InterpRounding"), "0");
  EXPECT_EQ(value(top, "AngleBits"), "14");
  const auto l2 = rtl_parameters(p, RtlModule::kL2Interpolate, "/t");
  EXPECT_EQ(l2.size(), 4u);  // no tables
  EXPECT_EQ(value(l2, "InterpRounding"), "0");
}

TEST(RtlBuild, ParameterFileIsOneGPerLine) {
  EXPECT_EQ(verilator_parameter_file({{"A", "1"}, {"F", "\\\"/x\\\""}}, "c"),
            "// c\n-GA=1\n-GF=\\\"/x\\\"\n");
}

TEST(RtlBuild, NamesStagesFasterThanTheirUnits) {
  Params p;
  EXPECT_EQ(rtl_pipe_latency_error(p), "");
  p.light_unit.domain = Domain::kAngle;  // L1 needs 3 + 27 cycles; 4 are configured
  EXPECT_EQ(rtl_pipe_latency_error(p),
            "microarchitecture.l1_latency: 4 is below 30, the latency of the RTL's L1 unit "
            "(shared rotator) in the angle domain (a stage pads its unit, it cannot be faster)");
  p.microarchitecture.l1.latency = 30;
  EXPECT_EQ(rtl_pipe_latency_error(p), "");
  EXPECT_EQ(value(rtl_parameters(p, RtlModule::kTop, "/t"), "Domain"), "1");
  p = Params{};
  p.microarchitecture.l1 = {1, 1, 4};
  EXPECT_NE(rtl_pipe_latency_error(p).find("l1_latency: 1 is below 2, the latency of the RTL's "
                                           "L1 unit (full-rate rotator) in the vector domain"),
            std::string::npos)
      << rtl_pipe_latency_error(p);
  p = Params{};
  p.light_unit.renormalize = Renormalize::kTable;
  EXPECT_NE(rtl_pipe_latency_error(p).find("l2_latency: 3 is below 7"), std::string::npos);
  p = Params{};
  p.microarchitecture.a1.latency = 26;
  EXPECT_NE(rtl_pipe_latency_error(p).find("a1_latency: 26 is below 27"), std::string::npos);
  p = Params{};
  p.microarchitecture.a3.latency = 4;
  EXPECT_NE(rtl_pipe_latency_error(p).find("a3_latency: 4 is below 5"), std::string::npos);
}

TEST(RtlBuild, RefusesUnwritableDirectories) {
  EXPECT_THROW(rtl_parameters(Params{}, RtlModule::kTop, "/a b"), ParamError);
  EXPECT_THROW(rtl_parameters(Params{}, RtlModule::kTop, "/a\"b"), ParamError);
}

TEST(RtlBuild, BuildFilesAreTheTablesAndOneParameterFilePerModule) {
  const auto files = rtl_build_files(Params{}, 32.0, "/t");
  std::vector<std::string> names;
  for (const GeneratedFile& f : files) names.push_back(f.name);
  const std::vector<std::string> want{
      "bm_cos.memh",          "bm_spec.memh",          "bm_atan.memh",
      "bm_gain.memh",         "bm_rsqrt.memh",         "bm_top.f",
      "bm_l1_rotate.f",       "bm_l1_rotate_shared.f", "bm_l2_interpolate.f",
      "bm_l2_angles.f",       "bm_renormalize.f",      "bm_renormalize_newton.f",
      "bm_a1_to_angles.f",    "bm_cordic_vectoring.f", "bm_cos_lookup.f",
      "bm_a3_shade.f",        "bm_a2_taps.f",          "bm_a2_taps_trilinear.f",
      "bm_vector_to_angles.f"};
  EXPECT_EQ(names, want);
  // The power table for shininess 32 at 2^8 + 1 knots: the last entry is 1.0
  // in u1.11, the first 0.
  const std::string& spec = files[1].content;
  EXPECT_EQ(spec.rfind("800\n"), spec.size() - 4);
  EXPECT_NE(spec.find("\n000\n"), std::string::npos);
}

TEST(RtlBuild, SameHardwareIgnoresTheEnvironmentOnly) {
  Params a, b;
  b.microarchitecture.cache_bytes = 4096;
  b.microarchitecture.seed = 9;
  b.microarchitecture.clock_mhz = 1000;
  EXPECT_TRUE(same_hardware(a, b));
  EXPECT_EQ(with_environment(a, b.environment()).microarchitecture.cache_bytes, 4096);
  b.microarchitecture.a2_fifo_depth = 25;
  EXPECT_FALSE(same_hardware(a, b));
  b = a;
  b.light_unit.renormalize = Renormalize::kTable;
  EXPECT_FALSE(same_hardware(a, b));
}

}  // namespace
}  // namespace bm::model
