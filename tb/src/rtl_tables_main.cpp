// bm_rtl_tables: writes the $readmemh files the RTL loads, for one parameter
// set. The entries come from the one table generator (bm::model::make_tables)
// and the one file format (bm::model::readmemh) that `bumpsim tables` uses;
// this tool exists so the RTL build needs only bm_model, and it adds the CORDIC
// gain K_raw as a one-entry file (bm_gain.memh), which the RTL reads as a ROM
// so that no constant has to be copied by hand. It writes the 1/sqrt table of
// renormalization (bm_rsqrt.memh) for every set, also one with
// light_unit.renormalize off, because the RTL unit is built and tested
// regardless; its entries depend only on the renorm widths (the same for
// table and newton), so the file is the one `bumpsim tables` writes for the
// set with renormalize = table.
//
//   bm_rtl_tables --out-dir DIR [--params FILE.json] [--shininess S]
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bm/model/params.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/tables.hpp"

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  // Written beside the target and renamed, so a build interrupted half-way
  // never leaves a truncated table that the next build would take as fresh.
  const std::filesystem::path temp = path.string() + ".tmp";
  {
    std::ofstream out(temp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("'" + temp.string() + "': cannot write");
  }
  std::filesystem::rename(temp, path);
}

int run(int argc, char** argv) {
  std::string params_file;
  std::string out_dir;
  double shininess = 32.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::runtime_error(arg + ": missing value");
    const std::string value = argv[++i];
    if (arg == "--params") {
      params_file = value;
    } else if (arg == "--out-dir") {
      out_dir = value;
    } else if (arg == "--shininess") {
      shininess = std::stod(value);
    } else {
      throw std::runtime_error(arg + ": unknown option");
    }
  }
  if (out_dir.empty()) throw std::runtime_error("--out-dir is required");

  bm::model::Params p;
  if (!params_file.empty()) {
    std::ifstream in(params_file);
    if (!in) throw std::runtime_error("'" + params_file + "': cannot read");
    p = bm::model::params_from_json(nlohmann::json::parse(in));
  }
  bm::model::validate(p);
  // make_tables builds the 1/sqrt table only when renormalization is on; the
  // other tables do not depend on it.
  bm::model::Params with_rsqrt = p;
  if (with_rsqrt.light_unit.renormalize == bm::model::Renormalize::kOff) {
    with_rsqrt.light_unit.renormalize = bm::model::Renormalize::kTable;
  }
  const bm::model::Tables t = bm::model::make_tables(with_rsqrt, shininess);
  const bm::model::AngularUnitParams& a = p.angular_unit;
  const int atan_bits = a.angle_bits + a.cordic_guard_bits;

  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  write_file(dir / "bm_cos.memh",
             bm::model::readmemh(t.cos, a.cos_entry_bits,
                                 "quarter-wave cosine at bucket midpoints, u0." +
                                     std::to_string(a.cos_entry_bits)));
  write_file(dir / "bm_spec.memh",
             bm::model::readmemh(t.spec, a.spec_entry_bits,
                                 "x^" + std::to_string(shininess) + " at " +
                                     std::to_string(t.spec.size()) + " knots, u1." +
                                     std::to_string(a.spec_entry_bits - 1)));
  write_file(dir / "bm_atan.memh",
             bm::model::readmemh(
                 t.atan, atan_bits,
                 "CORDIC atan(2^-i) in 2^" + std::to_string(atan_bits) + " units of a turn"));
  write_file(dir / "bm_gain.memh",
             bm::model::readmemh({t.cordic_gain}, a.cordic_frac_bits + 2,
                                 "CORDIC gain K, u2." + std::to_string(a.cordic_frac_bits)));
  const int rsqrt_bits = p.light_unit.renorm_entry_bits;
  write_file(dir / "bm_rsqrt.memh",
             bm::model::readmemh(t.rsqrt, rsqrt_bits,
                                 "1/sqrt(m), m in [1/4, 1), u2." + std::to_string(rsqrt_bits - 2)));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bm_rtl_tables: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
