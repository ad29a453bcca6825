// Design-space studies: the points, the Latin hypercube, the database that
// resumes a study and refuses another's, and the Pareto front.
#include "bm/cli/study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include "bm/cli/option_values.hpp"
#include "bm/cli/study_db.hpp"
#include "bm/cli/sweep_command.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {
namespace {

namespace fs = std::filesystem;

StudySpec spec_of(std::vector<std::string> sweeps, std::vector<std::string> scenes = {"sphere"}) {
  StudySpec s;
  s.base = model::to_json(model::Params{});
  for (const std::string& w : sweeps) s.axes.push_back(parse_sweep(w));
  s.scenes = std::move(scenes);
  s.size = "32x32";
  return s;
}

TEST(Study, PointsAreScenesTimesTheProductInOrder) {
  const StudySpec s = spec_of({"microarchitecture.pipes=1:2", "memory_system.l1_bytes=1024,4096"},
                              {"sphere", "torus"});
  const std::vector<StudyPoint> p = study_points(s);
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[0].label, "scene=sphere pipes=1 l1_bytes=1024");
  EXPECT_EQ(p[3].label, "scene=sphere pipes=2 l1_bytes=4096");
  EXPECT_EQ(p[4].scene, "torus");
  EXPECT_EQ(p[5].params["memory_system"]["l1_bytes"], 4096);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i].index, i);
}

TEST(Study, APointTheModelRefusesIsNamed) {
  try {
    study_points(spec_of({"microarchitecture.pipes=0:1"}));
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("point 0 (scene=sphere pipes=0): microarchitecture.pipes"),
              std::string::npos)
        << e.what();
  }
}

// Each axis's strata are used once each: with n = values, every value once.
TEST(Study, LatinHypercubeUsesEveryStratumOnce) {
  const std::vector<SweepAxis> axes = {parse_sweep("a=1:8"), parse_sweep("b=x,y,z,w")};
  const auto picks = latin_hypercube(axes, 8, 7);
  ASSERT_EQ(picks.size(), 8u);
  std::multiset<std::size_t> a, b;
  for (const auto& p : picks) {
    a.insert(p[0]);
    b.insert(p[1]);
  }
  for (std::size_t v = 0; v < 8; ++v) EXPECT_EQ(a.count(v), 1u) << v;
  for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(b.count(v), 2u) << v;  // 8 strata over 4 values
  EXPECT_EQ(latin_hypercube(axes, 8, 7), picks);                       // deterministic
  EXPECT_NE(latin_hypercube(axes, 8, 8), picks);
  StudySpec s = spec_of({"microarchitecture.pipes=1:16"});
  s.samples = 5;
  EXPECT_EQ(study_points(s).size(), 5u);
}

TEST(Study, IdentityFollowsTheSpec) {
  EXPECT_EQ(study_id(spec_of({"microarchitecture.pipes=1:2"})),
            study_id(spec_of({"microarchitecture.pipes=1:2"})));
  EXPECT_NE(study_id(spec_of({"microarchitecture.pipes=1:2"})),
            study_id(spec_of({"microarchitecture.pipes=1:3"})));
  const StudySpec s = spec_of({"microarchitecture.pipes=1:2"}, {"flat", "torus"});
  EXPECT_EQ(study_id(study_spec_from_json(to_json(s))), study_id(s));
}

TEST(Pareto, KeepsThePointsNoOtherBeatsOnBoth) {
  // cost:   1  2  2  3  4  nan
  // figure: 1  3  2  3  5  9
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::size_t> front = pareto_front({1, 2, 2, 3, 4, nan}, {1, 3, 2, 3, 5, 9});
  EXPECT_EQ(front, (std::vector<std::size_t>{0, 1, 4}));
}

class StudyDbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bm_study_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(StudyDbTest, RunsStoresResumesAndRefusesAnotherStudy) {
  const StudySpec spec = spec_of({"microarchitecture.pipes=1:2"}, {"sphere", "flat"});
  const std::vector<StudyPoint> points = study_points(spec);
  std::vector<PointResult> results;
  run_study_points(points, spec.size, 1, 2, [&](const PointResult& r) { results.push_back(r); });
  ASSERT_EQ(results.size(), 2u);  // points 1 and 3
  EXPECT_EQ(results[0].index, 1u);
  EXPECT_EQ(results[1].index, 3u);
  ASSERT_TRUE(results[0].ok) << results[0].error;
  EXPECT_GT(results[0].figures["cycles"].get<std::int64_t>(), 0);
  EXPECT_EQ(results[0].figures["fragments"].get<std::int64_t>() > 0, true);
  const std::string path = (dir_ / "study.db").string();
  {
    StudyDb db(path, spec, false);
    PointResult bad;
    bad.index = 2;
    bad.error = "broken";
    results.push_back(bad);
    db.store(points, results);
    EXPECT_EQ(db.done(), (std::set<std::size_t>{1, 3}));
    EXPECT_EQ(db.failed(), (std::set<std::size_t>{2}));
    const auto rows = db.rows();
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0]["microarchitecture_pipes"], 2);
    EXPECT_EQ(rows[0]["scene"], "sphere");
    EXPECT_EQ(rows[1]["status"], "failed");
    EXPECT_TRUE(rows[1]["cycles"].is_null());
    const std::string csv = rows_csv(rows);
    EXPECT_EQ(csv.rfind("idx,scene,label,microarchitecture_pipes,status,error,cycles,", 0), 0u);
  }
  {
    StudyDb again(path, spec, false);  // the same study: kept
    EXPECT_EQ(again.done().size(), 2u);
  }
  const StudySpec other = spec_of({"microarchitecture.pipes=1:3"});
  EXPECT_THROW(StudyDb(path, other, false), UsageError);
  {
    StudyDb forced(path, other, true);
    EXPECT_TRUE(forced.done().empty());
  }
  fs::path junk = dir_ / "junk.db";
  { std::ofstream(junk) << "not a database at all, not even close, really not"; }
  EXPECT_THROW(StudyDb(junk.string(), spec, false), std::runtime_error);
}

}  // namespace
}  // namespace bm::cli
