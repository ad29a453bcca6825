#pragma once
// A study's results in SQLite (Debian's libsqlite3): one row per point with
// its scene, every swept parameter as a column, its figures and its status,
// so that a user can query it with sqlite3 and a rerun skips what is done.
// The database names its study (study_id); another study's is refused.
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bm/cli/study.hpp"

struct sqlite3;

namespace bm::cli {

class StudyDb {
 public:
  // Opens or creates `path` for `spec`. Throws FileError for a file that is
  // not a database or is damaged, and UsageError for another study's
  // database unless `force` (which empties it).
  StudyDb(const std::string& path, const StudySpec& spec, bool force);
  ~StudyDb();
  StudyDb(const StudyDb&) = delete;
  StudyDb& operator=(const StudyDb&) = delete;

  // Stores (replaces) a point's result, in one transaction with the others
  // of the call.
  void store(const std::vector<StudyPoint>& points, const std::vector<PointResult>& results);
  std::set<std::size_t> done() const;    // points stored with ok
  std::set<std::size_t> failed() const;  // points stored with an error
  // Every stored row in point order, as JSON objects (column -> value).
  std::vector<nlohmann::ordered_json> rows() const;
  const std::vector<std::string>& axis_columns() const { return axis_columns_; }

 private:
  void exec(const std::string& sql) const;
  std::set<std::size_t> with_status(const std::string& status) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  std::vector<std::string> axis_keys_;
  std::vector<std::string> axis_columns_;  // "microarchitecture_pipes"
};

// CSV of the rows (the columns of the first row, in order).
std::string rows_csv(const std::vector<nlohmann::ordered_json>& rows);

}  // namespace bm::cli
