#include "bm/cli/random_hardware.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "bm/model/params_json.hpp"
#include "bm/model/rtl_build.hpp"

namespace bm::cli {
namespace {

using nlohmann::json;

TEST(RandomHardware, TheDrawIsFixedByTheSeed) {
  const std::vector<RandomHardware> a = draw_random_hardware_set(1, 8);
  const std::vector<RandomHardware> b = draw_random_hardware_set(1, 8);
  const std::vector<RandomHardware> longer = draw_random_hardware_set(1, 9);
  const std::vector<RandomHardware> other = draw_random_hardware_set(2, 8);
  ASSERT_EQ(a.size(), 8u);
  int differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, static_cast<int>(k));
    EXPECT_EQ(model::to_json(a[k].params), model::to_json(b[k].params)) << k;
    EXPECT_EQ(a[k].redraws, b[k].redraws) << k;
    EXPECT_EQ(model::to_json(a[k].params), model::to_json(longer[k].params)) << k;
    differ += model::to_json(a[k].params) != model::to_json(other[k].params) ? 1 : 0;
  }
  EXPECT_EQ(differ, 8);
}

TEST(RandomHardware, EveryDrawIsLegalAndBuildable) {
  for (std::uint64_t seed : {1u, 2u, 3u, 77u}) {
    for (const RandomHardware& r : draw_random_hardware_set(seed, 32)) {
      EXPECT_NO_THROW(model::validate(r.params)) << seed << "/" << r.index;
      EXPECT_EQ(model::rtl_pipe_latency_error(r.params), "") << seed << "/" << r.index;
      EXPECT_EQ(r.refusals.size(), static_cast<std::size_t>(r.redraws));
    }
  }
}

// Every key of the hardware (model::hardware_json) takes more than one
// value over a few dozen draws: the draw leaves no part of it at its default.
TEST(RandomHardware, TheDrawVariesEveryHardwareKey) {
  std::map<std::string, std::set<std::string>> values;
  for (const RandomHardware& r : draw_random_hardware_set(5, 64)) {
    const json hardware = model::hardware_json(r.params);
    for (auto section = hardware.begin(); section != hardware.end(); ++section) {
      for (auto key = section->begin(); key != section->end(); ++key) {
        values[section.key() + "." + key.key()].insert(key->dump());
      }
    }
  }
  ASSERT_FALSE(values.empty());
  for (const auto& [key, seen] : values) EXPECT_GE(seen.size(), 2u) << key;
}

TEST(RandomHardware, TheReproducerRoundTripsToTheSameHardware) {
  for (const RandomHardware& r : draw_random_hardware_set(1, 16)) {
    const json saved = json::parse(model::to_json(r.params).dump(2));
    const model::Params back = model::params_from_json(saved);
    EXPECT_TRUE(model::same_hardware(back, r.params)) << r.index;
    EXPECT_EQ(model::to_json(back), model::to_json(r.params)) << r.index;
    EXPECT_EQ(hardware_hash(back), hardware_hash(r.params)) << r.index;
  }
}

TEST(RandomHardware, TheHashNamesTheHardwareOnly) {
  const std::vector<RandomHardware> v = draw_random_hardware_set(3, 16);
  std::set<std::string> hashes;
  for (const RandomHardware& r : v) {
    const std::string h = hardware_hash(r.params);
    EXPECT_EQ(h.size(), 16u);
    EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos) << h;
    hashes.insert(h);
    model::Params elsewhere = r.params;
    elsewhere.microarchitecture.sink_ready_probability = 0.5;
    elsewhere.microarchitecture.memory_latency += 7;
    EXPECT_EQ(hardware_hash(elsewhere), h);
    model::Params wider = r.params;
    wider.angular_unit.output_bits += wider.angular_unit.output_bits < 16 ? 1 : -1;
    EXPECT_NE(hardware_hash(wider), h);
  }
  EXPECT_EQ(hashes.size(), v.size());
}

}  // namespace
}  // namespace bm::cli
