// The area figures of a study's points: the model's, the whole pipe's
// synthesis through an injected command (a fake that counts its runs), the
// cache that keeps a configuration from being synthesized twice, and a cache
// folder that cannot be written.
#include "bm/cli/study_area.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bm/cli/image_io.hpp"
#include "bm/cli/sweep.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

class StudyAreaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bm_study_area_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The fake synthesis: counts its runs and reports figures that grow
    // with the pipes (read from the parameter file scripts/synth takes).
    fake_ = dir_ / "fake-synth";
    std::ofstream(fake_) << "#!/bin/sh\n"
                         << "echo run >> '" << (dir_ / "runs").string() << "'\n"
                         << "pipes=$(grep -o '\"pipes\": [0-9]*' \"$2\" | tr -dc 0-9)\n"
                         << "echo \"unit cells flops longest\"\n"
                         << "echo \"bm_top $((1000 * pipes)) $((10 * pipes)) 44\"\n";
    fs::permissions(fake_, fs::perms::owner_all);
    StudySpec spec;
    spec.base = model::to_json(model::Params{});
    // Two environments of each of two hardware configurations.
    spec.axes = {parse_sweep("microarchitecture.pipes=1:2"),
                 parse_sweep("microarchitecture.memory_latency=10,30")};
    spec.size = "32x32";
    points_ = study_points(spec);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<PointResult> ok_results() const {
    std::vector<PointResult> r;
    for (const StudyPoint& p : points_) {
      PointResult x;
      x.index = p.index;
      x.ok = true;
      x.figures["cycles"] = 1;
      r.push_back(x);
    }
    return r;
  }
  int runs() const {
    std::ifstream in(dir_ / "runs");
    int n = 0;
    std::string line;
    while (std::getline(in, line)) ++n;
    return n;
  }
  StudyAreaOptions synth_options() const {
    StudyAreaOptions o;
    o.mode = "synth";
    o.synthesis.cache_dir = (dir_ / "cache").string();
    o.synthesis.command = fake_.string();
    return o;
  }

  fs::path dir_, fake_;
  std::vector<StudyPoint> points_;
};

TEST_F(StudyAreaTest, SynthesizesEachHardwareOnceAndThenReadsTheCache) {
  ASSERT_EQ(points_.size(), 4u);
  const StudyAreaOptions o = synth_options();
  prepare_area_cache(o.synthesis);
  std::vector<PointResult> r = ok_results();
  std::ostringstream log;
  add_area_figures(points_, r, o, log);
  EXPECT_EQ(runs(), 2);  // pipes 1 and 2; the memory latency is the environment's
  for (const PointResult& x : r) {
    ASSERT_TRUE(x.ok) << x.error;
    const int pipes = points_[x.index].params["microarchitecture"]["pipes"].get<int>();
    EXPECT_EQ(x.figures["area_cells"], 1000 * pipes);
    EXPECT_EQ(x.figures["area_ffs"], 10 * pipes);
    EXPECT_EQ(x.figures["area_levels"], 44);
    // No texel cache in these points: the total is the cells.
    EXPECT_EQ(x.figures["sram_bytes"], 0);
    EXPECT_EQ(x.figures["area_total_cells"], 1000 * pipes);
  }
  EXPECT_NE(log.str().find("2 configuration(s) synthesized, 0 from the cache"), std::string::npos)
      << log.str();
  // A second request for the same hardware: from the cache, no run.
  std::vector<PointResult> again = ok_results();
  std::ostringstream log2;
  add_area_figures(points_, again, o, log2);
  EXPECT_EQ(runs(), 2);
  EXPECT_EQ(again[3].figures["area_cells"], r[3].figures["area_cells"]);
  EXPECT_NE(log2.str().find("0 configuration(s) synthesized, 2 from the cache"), std::string::npos)
      << log2.str();
}

TEST_F(StudyAreaTest, AFailedSynthesisFailsItsPointsByName) {
  StudyAreaOptions o = synth_options();
  o.synthesis.command = "false";
  std::vector<PointResult> r = ok_results();
  std::ostringstream log;
  add_area_figures(points_, r, o, log);
  for (const PointResult& x : r) {
    EXPECT_FALSE(x.ok);
    EXPECT_NE(x.error.find("area synthesis: `false"), std::string::npos) << x.error;
  }
  EXPECT_TRUE(!fs::exists(dir_ / "cache") || fs::is_empty(dir_ / "cache"));
}

TEST_F(StudyAreaTest, ModelAndOff) {
  StudyAreaOptions o;
  o.mode = "model";
  std::vector<PointResult> r = ok_results();
  std::ostringstream log;
  add_area_figures(points_, r, o, log);
  const double one = r[0].figures["area_cells"].get<double>();
  EXPECT_GT(one, 0);
  EXPECT_NEAR(r[2].figures["area_cells"].get<double>(), 2 * one, 1.0);  // pipes = 2
  EXPECT_EQ(r[0].figures["area_cells"], r[1].figures["area_cells"]);    // same hardware
  o.mode = "off";
  std::vector<PointResult> none = ok_results();
  add_area_figures(points_, none, o, log);
  EXPECT_FALSE(none[0].figures.contains("area_cells"));
}

TEST_F(StudyAreaTest, AnUnwritableCacheIsNamed) {
  std::ofstream(dir_ / "file") << "x";
  AreaSynthesisOptions o;
  o.cache_dir = (dir_ / "file" / "cache").string();
  try {
    prepare_area_cache(o);
    FAIL() << "a cache under a file was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("--area-cache"), std::string::npos) << e.what();
  }
}

TEST(AreaSynthesis, HashFollowsTheHardwareOnly) {
  model::Params a, b, c;
  b.environment().memory_latency = 99;
  c.microarchitecture.pipes = 2;
  EXPECT_EQ(hardware_hash(a), hardware_hash(b));
  EXPECT_NE(hardware_hash(a), hardware_hash(c));
  EXPECT_EQ(hardware_hash(a).size(), 16u);
}

// The SRAM the texel caches hold: 2 pipes x 4 KiB of private cache; 3 pipes
// x 16 KiB of shared L1 plus a 64 KiB L2.
TEST(TexelCacheBytes, PrivateAndShared) {
  model::Params p;
  p.microarchitecture.pipes = 2;
  p.microarchitecture.cache_bytes = 4096;
  EXPECT_DOUBLE_EQ(texel_cache_bytes(p), 8192.0);
  p.microarchitecture.cache_bytes = 0;
  p.microarchitecture.pipes = 3;
  p.microarchitecture.memory_system.kind = model::MemorySystemKind::kShared;
  p.microarchitecture.memory_system.l1.bytes = 16384;
  p.microarchitecture.memory_system.l2.bytes = 65536;
  EXPECT_DOUBLE_EQ(texel_cache_bytes(p), 3 * 16384.0 + 65536.0);
}

}  // namespace
}  // namespace bm::cli
