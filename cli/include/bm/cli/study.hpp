#pragma once
// A design-space study: a base parameter set, sweep axes over any parameter
// key (a Cartesian product, or a Latin hypercube sample of it), the scenes
// and the frame size. Its points are numbered, so that a task of a cluster
// job array and a local worker can each run "every point k with k mod T =
// t" and the results can be merged by number. The study lives in a folder:
// study.json (this spec, written once), results/ (one JSON line per point
// and task) and the SQLite database (study_db.hpp).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bm/cli/sweep.hpp"

namespace bm::cli {

struct StudySpec {
  nlohmann::json base;          // the parameter set every point starts from
  std::vector<SweepAxis> axes;  // --sweep
  std::vector<std::string> scenes = {"sphere"};
  std::string size = "256x256";
  std::optional<std::size_t> samples;  // Latin hypercube: this many points
  std::uint64_t seed = 1;
};

struct StudyPoint {
  std::size_t index = 0;
  std::string scene;
  nlohmann::json params;  // the point's whole parameter set
  std::string label;      // "scene=sphere pipes=2 l1_bytes=4096"
};

// The points in order: scenes outermost, then the axes' product (last axis
// fastest), or the sample. Throws UsageError for an axis that names no
// parameter, a value of the wrong kind, or a parameter set that the model
// refuses (naming the point).
std::vector<StudyPoint> study_points(const StudySpec& spec);

// A Latin hypercube sample of n points of the axes' product: each axis is cut
// into n equal strata of its values, every stratum used once, in an order
// drawn from the seed; the value is the stratum's (an axis with fewer values
// than n repeats them evenly). Deterministic for a seed.
std::vector<std::vector<std::size_t>> latin_hypercube(const std::vector<SweepAxis>& axes,
                                                      std::size_t n, std::uint64_t seed);

nlohmann::json to_json(const StudySpec& spec);
StudySpec study_spec_from_json(const nlohmann::json& j);
// The identity of a study: a hash of its canonical JSON, stored with its
// results so that a database from another study is refused.
std::string study_id(const StudySpec& spec);

// Figures of one point: simulate's (cycles, throughput, stalls, memory,
// hit rate, verdict) and the image's error against the float reference.
struct PointResult {
  std::size_t index = 0;
  bool ok = false;
  std::string error;       // when !ok: the one-line reason
  nlohmann::json figures;  // flat: name -> number or string
  double seconds = 0.0;
};

// Names of the figures every successful point has, in column order.
const std::vector<std::string>& figure_names();

nlohmann::json to_json(const PointResult& r);
PointResult point_result_from_json(const nlohmann::json& j);

// Runs the points of `points` whose index k satisfies k mod tasks == task,
// in order, calling done() after each (for progress and for appending the
// result to the task's file). Scenes are imported once per process.
void run_study_points(const std::vector<StudyPoint>& points, const std::string& size,
                      std::size_t task, std::size_t tasks,
                      const std::function<void(const PointResult&)>& done);

}  // namespace bm::cli
