#pragma once
// What every RTL test of one executable shares: the parameter set it was
// built for (tests/rtl/CMakeLists.txt builds one executable per set; the same
// JSON file gave the RTL its parameters and tables through bm_rtl_build), the
// seed, and mismatch reporting that stays short when many items differ.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bm/model/params.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/tables.hpp"
#include "bm/tb/stream_harness.hpp"

namespace bm::rtl_test {

struct Config {
  model::Params params;
  double shininess = 0.0;
  model::Tables tables;
  std::string table_dir;
  // The RTL was verilated without -G: its bm_pkg defaults are under test.
  bool rtl_defaults = false;
};

inline Config load_config() {
  Config c;
  std::ifstream in(BM_RTL_PARAMS_FILE);
  if (!in) throw std::runtime_error("cannot read " BM_RTL_PARAMS_FILE);
  const nlohmann::json j = nlohmann::json::parse(in);
  c.params = model::params_from_json(j);
  c.rtl_defaults = j.empty();
  c.shininess = BM_RTL_SHININESS;
  c.tables = model::make_tables(c.params, c.shininess);
  c.table_dir = BM_RTL_TABLE_DIR;
  return c;
}

inline const Config& config() {
  static const Config c = load_config();
  return c;
}

// BM_RTL_SEED in the environment replaces the fixed seeds, to explore.
inline std::uint32_t seed(std::uint32_t fixed) {
  if (const char* s = std::getenv("BM_RTL_SEED")) {
    return static_cast<std::uint32_t>(std::strtoul(s, nullptr, 0)) ^ fixed;
  }
  return fixed;
}

// Harness options for a 16-bit order tag (-GUserWidth=16 in every build).
inline tb::StreamOptions stream_options(std::uint32_t seed, double valid_probability = 1.0,
                                        double ready_probability = 1.0,
                                        bool check_valid_independent_of_ready = false) {
  tb::StreamOptions o;
  o.seed = seed;
  o.valid_probability = valid_probability;
  o.ready_probability = ready_probability;
  o.check_valid_independent_of_ready = check_valid_independent_of_ready;
  o.user_bits = 16;
  return o;
}

inline std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Counts mismatches and keeps the first few descriptions.
class Mismatches {
 public:
  void add(const std::string& what) {
    if (++count_ <= 10) text_ << what << "\n";
  }
  int count() const { return count_; }
  std::string text() const { return text_.str(); }

 private:
  int count_ = 0;
  std::ostringstream text_;
};

}  // namespace bm::rtl_test
