#pragma once
// What a hardware build of the RTL is made of, from the one parameter set:
// the Verilator parameter file (-G values) of every module the harness
// verilates, the table images ($readmemh) and the SystemVerilog package of
// defaults and codes (rtl/bm_pkg.sv). Every width, rounding code, latency
// and default that the RTL sees is written here or in params.hpp, nowhere
// else; the files are text, and writing them is the caller's business.
#include <string>
#include <vector>

#include "bm/model/fixed.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

struct GeneratedFile {
  std::string name;  // a plain file name
  std::string content;
};

// The RTL's codes for the enumerations (plain integers: Yosys 0.23 takes no
// enum-typed parameters).
int rtl_code(Rounding r);
int rtl_code(Renormalize r);
int rtl_code(Domain d);
int rtl_code(golden::SamplerMode m);

// The latencies of the RTL units, in cycles from acceptance to a valid output
// without stalls. A stage's configured latency (PipeParams) may exceed its
// unit's, never fall short of it.
inline constexpr int kL1RotateLatency = 2;        // the exact dot products, their narrowing
inline constexpr int kL1SharedRotateLatency = 3;  // l's products, h's products, h's narrowing
inline constexpr int kL2InterpolateLatency = 3;   // weights, weighted sums, narrowing
inline constexpr int kRenormTableLatency = 4;     // |v|^2, table read, v y, narrowing
inline constexpr int kRenormNewtonSteps = 3;      // y^2, m y^2, the correction
inline constexpr int kA1FixedStages = 3;          // A1 = 2 cordic_iterations + 3
inline constexpr int kA3ShadeLatency = 5;         // cosines, combine, narrow, power, code

// The latency of each stage's unit in bm_pipe for a parameter set: L1 is
// the shared rotator (bm_l1_rotate_shared) when microarchitecture.l1_ii >= 2,
// else the full-rate one, followed in the angle domain by A1's conversion of
// every vertex; L2 interpolates (and renormalizes) vectors, or angles; A1 is
// the per-fragment conversion in the vector domain and a plain delay (0) in
// the angle domain.
struct RtlUnitLatencies {
  int l1 = 0;
  int l2 = 0;
  int a1 = 0;
  int a3 = 0;
};
RtlUnitLatencies rtl_unit_latencies(const Params& p);

// Why bm_pipe cannot be built for p: the first stage whose configured latency
// is below its unit's, naming the key ("microarchitecture.l1_latency: 4 is
// below 30, ..."); empty when every stage can be built. (bm_padded_stage
// stops elaboration in that case; a unit-test parameter set may have such
// stage timing, since it builds only the units.)
std::string rtl_pipe_latency_error(const Params& p);

// A module the harness verilates, and the parameter set's values of its
// parameters. `table_dir` is where the table images are (absolute; the
// values name files in it).
enum class RtlModule {
  kTop,              // bm_top: the whole pipe, Pipes of them
  kL1Rotate,         // bm_l1_rotate
  kL1RotateShared,   // bm_l1_rotate_shared: three rotators, ii 2
  kL2Interpolate,    // bm_l2_interpolate
  kL2Angles,         // bm_l2_angles: L2 in the angle domain
  kRenormalize,      // bm_renormalize, table mode
  kRenormNewton,     // bm_renormalize with Newton = 1
  kA1ToAngles,       // bm_a1_to_angles
  kCordic,           // bm_cordic_vectoring with A1's theta configuration
  kCosLookup,        // bm_cos_lookup
  kA3Shade,          // bm_a3_shade
  kA2Taps,           // bm_a2_taps: the filtering A2's footprint, bilinear
  kA2TapsTrilinear,  // bm_a2_taps with Trilinear = 1
  kVectorToAngles,   // bm_vector_to_angles: the filtering A2's conversion of its blend
};
inline constexpr RtlModule kRtlModules[] = {RtlModule::kTop,
                                            RtlModule::kL1Rotate,
                                            RtlModule::kL1RotateShared,
                                            RtlModule::kL2Interpolate,
                                            RtlModule::kL2Angles,
                                            RtlModule::kRenormalize,
                                            RtlModule::kRenormNewton,
                                            RtlModule::kA1ToAngles,
                                            RtlModule::kCordic,
                                            RtlModule::kCosLookup,
                                            RtlModule::kA3Shade,
                                            RtlModule::kA2Taps,
                                            RtlModule::kA2TapsTrilinear,
                                            RtlModule::kVectorToAngles};

// The parameter file's name: <module file stem>.f, e.g. "bm_l1_rotate.f".
std::string rtl_parameter_file_name(RtlModule m);

struct RtlParameter {
  std::string name;   // the SystemVerilog parameter, e.g. "AngleBits"
  std::string value;  // as Verilator's -G takes it: 12, 1'b1, \"path\"
};

// Every parameter of `m` that the parameter set decides. For the default
// hardware only the table files (and a module variant's own switch) are
// given, so that a default build elaborates the RTL's own defaults (bm_pkg,
// generated from the same defaults). Throws ParamError for a table
// directory that a Verilator parameter file cannot hold (whitespace or
// quotes).
std::vector<RtlParameter> rtl_parameters(const Params& p, RtlModule m,
                                         const std::string& table_dir);

// The parameter set's value of one RTL parameter, by its SystemVerilog name
// ("AngleBits", "L1Depth", "CordicRounding" as its code). Throws
// std::logic_error for a name no module takes.
int rtl_parameter_value(const std::string& name, const Params& p);

// A Verilator -f file: a comment line, then one -G<name>=<value> per line.
std::string verilator_parameter_file(const std::vector<RtlParameter>& parameters,
                                     const std::string& comment);

// Every table image the RTL reads, from make_tables: bm_cos.memh,
// bm_spec.memh, bm_atan.memh, bm_gain.memh (the CORDIC gain, one entry) and
// bm_rsqrt.memh (for the set's renormalization widths, also when
// renormalization is off: its unit is built and tested regardless).
std::vector<GeneratedFile> table_images(const Params& p, double shininess);

// Everything a hardware build needs: the table images and one parameter
// file per module (rtl_parameter_file_name), the files naming the tables
// in `table_dir`.
std::vector<GeneratedFile> rtl_build_files(const Params& p, double shininess,
                                           const std::string& table_dir);

// rtl/bm_pkg.sv: the rounding and renormalization codes, the unit latencies
// and the defaults of Params{}.
std::string rtl_package();

}  // namespace bm::model
