#pragma once
// What every RTL test of one executable shares: the parameter set it was
// built for (tests/rtl/CMakeLists.txt builds one executable per set; the same
// JSON file gave the RTL its parameters and tables through bm_rtl_build), the
// seed, mismatch reporting that stays short when many items differ, and the
// checks every stream unit's run ends with.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "bm/model/fx_vec.hpp"
#include "bm/model/params.hpp"
#include "bm/model/params_json.hpp"
#include "bm/model/tables.hpp"
#include "bm/tb/stream_harness.hpp"

// In bm::model, beside the types, so that argument-dependent lookup finds them
// from every test's namespace (and GoogleTest prints them in its messages).
namespace bm::model {

inline std::ostream& operator<<(std::ostream& os, FxVec3 v) {
  return os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}

inline std::ostream& operator<<(std::ostream& os, FxAngles a) {
  return os << "(" << a.theta << ", " << a.phi << ")";
}

}  // namespace bm::model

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

// Every output of a stream run against the model's, in order: the run's own
// errors, the count, then item by item; describe(i, want) words a mismatch.
template <class Input, class Output, class Reference, class Describe>
void expect_each_output(const std::vector<Input>& inputs, const tb::StreamResult<Output>& result,
                        Reference reference, Describe describe) {
  EXPECT_TRUE(result.errors.empty()) << join(result.errors);
  EXPECT_EQ(result.outputs.size(), inputs.size());
  if (result.outputs.size() != inputs.size()) return;
  Mismatches bad;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const Output want = reference(inputs[i]);
    if (!(want == result.outputs[i])) bad.add(describe(i, want));
  }
  EXPECT_EQ(bad.count(), 0) << bad.text();
}

// "<item> i [input]: rtl [output], model [want]", for types with operator<<.
template <class Input, class Output>
std::string describe_mismatch(const char* item, std::size_t i, const Input& input,
                              const Output& got, const Output& want) {
  std::ostringstream s;
  s << item << " " << i << " [" << input << "]: rtl [" << got << "], model [" << want << "]";
  return s.str();
}

// Without back-pressure and with an offer on every cycle the unit can take
// one, every item leaves `latency` cycles after it was taken and one is
// taken every `interval` cycles: n items take interval (n - 1) + latency
// cycles and the one on which the last leaves.
template <class Output>
void expect_steady_rate(const tb::StreamResult<Output>& result, std::size_t n, int latency,
                        int interval = 1) {
  for (std::uint64_t l : result.latencies) ASSERT_EQ(l, static_cast<std::uint64_t>(latency));
  EXPECT_EQ(result.cycles, static_cast<std::uint64_t>(interval) * (n - 1) +
                               static_cast<std::uint64_t>(latency) + 1);
}

// Under back-pressure or bubbles no item leaves sooner than the latency.
template <class Output>
void expect_latency_at_least(const tb::StreamResult<Output>& result, int latency) {
  for (std::uint64_t l : result.latencies) ASSERT_GE(l, static_cast<std::uint64_t>(latency));
}

// The harness's end-of-run checks (nothing left inside, no assertion fired).
template <class Harness>
void expect_clean_finish(Harness& h, const std::string& context = "") {
  const auto errors = h.finish();
  EXPECT_TRUE(errors.empty()) << join(errors) << context;
}

// What tb::change_input_while_stalled must see for a live handshake
// assertion: the unit stalled, stayed quiet while the data was held, and
// reported the change.
inline void expect_stalled_change_caught(const tb::StalledChange& r) {
  ASSERT_TRUE(r.stalled) << "a stalled sink never stalled the unit";
  EXPECT_TRUE(r.quiet_while_held);
  EXPECT_TRUE(r.caught);
}

}  // namespace bm::rtl_test
