// The $readmemh files the RTL of this executable loads are the shared
// generator's current output for its parameter set (not a stale build).
#include "bm/model/tables.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "rtl_test_support.hpp"

namespace bm::rtl_test {
namespace {

std::string entries_of(const std::string& text) {
  // The comments may differ (they name the parameters); the entries may not.
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) != 0) out += line + "\n";
  }
  return out;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RtlTables, FilesMatchTheGenerator) {
  const Config& c = config();
  const model::AngularUnitParams& a = c.params.angular_unit;
  const model::Tables& t = c.tables;
  EXPECT_EQ(entries_of(read(c.table_dir + "/bm_cos.memh")),
            entries_of(model::readmemh(t.cos, a.cos_entry_bits, "")));
  EXPECT_EQ(entries_of(read(c.table_dir + "/bm_spec.memh")),
            entries_of(model::readmemh(t.spec, a.spec_entry_bits, "")));
  EXPECT_EQ(entries_of(read(c.table_dir + "/bm_atan.memh")),
            entries_of(model::readmemh(t.atan, a.angle_bits + a.cordic_guard_bits, "")));
  EXPECT_EQ(entries_of(read(c.table_dir + "/bm_gain.memh")),
            entries_of(model::readmemh({t.cordic_gain}, a.cordic_frac_bits + 2, "")));
}

}  // namespace
}  // namespace bm::rtl_test
