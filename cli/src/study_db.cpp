#include "bm/cli/study_db.hpp"

#include <sqlite3.h>

#include <sstream>

#include "bm/cli/image_io.hpp"
#include "bm/cli/option_values.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::string column_of(const std::string& key) {
  std::string c = key;
  for (char& ch : c) {
    if (ch == '.') ch = '_';
  }
  return c;
}

std::string quoted(const std::string& name) { return "\"" + name + "\""; }

// The value at a dotted key.
const json& at_key(const json& j, const std::string& key) {
  const json* at = &j;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = key.find('.', from);
    at = &at->at(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
    if (dot == std::string::npos) return *at;
    from = dot + 1;
  }
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw FileError("'" + path + "': " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return stmt_; }

  void bind(int i, const json& v) {
    if (v.is_null()) {
      sqlite3_bind_null(stmt_, i);
    } else if (v.is_boolean()) {
      sqlite3_bind_int(stmt_, i, v.get<bool>() ? 1 : 0);
    } else if (v.is_number_integer()) {
      sqlite3_bind_int64(stmt_, i, v.get<std::int64_t>());
    } else if (v.is_number()) {
      sqlite3_bind_double(stmt_, i, v.get<double>());
    } else {
      const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
      sqlite3_bind_text(stmt_, i, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    }
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

StudyDb::StudyDb(const std::string& path, const StudySpec& spec, bool force) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw FileError("'" + path + "': cannot open the study database: " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  for (const SweepAxis& a : spec.axes) {
    axis_keys_.push_back(a.key);
    axis_columns_.push_back(column_of(a.key));
  }
  try {
    exec("CREATE TABLE IF NOT EXISTS study (key TEXT PRIMARY KEY, value TEXT)");
    const std::string id = study_id(spec);
    std::string stored;
    {
      Statement q(db_, "SELECT value FROM study WHERE key = 'id'", path_);
      if (sqlite3_step(q.get()) == SQLITE_ROW) {
        stored = reinterpret_cast<const char*>(sqlite3_column_text(q.get(), 0));
      }
    }
    if (!stored.empty() && stored != id) {
      if (!force) {
        throw UsageError("'" + path + "' holds another study (" + stored + ", this one is " + id +
                         "); choose another --study folder, or pass --force to empty it");
      }
      exec("DROP TABLE IF EXISTS points");
    }
    std::string columns = "idx INTEGER PRIMARY KEY, scene TEXT, label TEXT";
    for (const std::string& c : axis_columns_) columns += ", " + quoted(c);
    columns += ", status TEXT, error TEXT";
    for (const std::string& f : figure_names()) columns += ", " + quoted(f);
    columns += ", seconds REAL, params TEXT";
    exec("CREATE TABLE IF NOT EXISTS points (" + columns + ")");
    Statement put(db_, "INSERT OR REPLACE INTO study (key, value) VALUES (?, ?)", path_);
    for (const auto& [k, v] :
         {std::pair{std::string("id"), id}, std::pair{std::string("spec"), to_json(spec).dump()}}) {
      sqlite3_reset(put.get());
      put.bind(1, k);
      put.bind(2, v);
      if (sqlite3_step(put.get()) != SQLITE_DONE) {
        throw FileError("'" + path_ + "': " + sqlite3_errmsg(db_));
      }
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

StudyDb::~StudyDb() { sqlite3_close(db_); }

void StudyDb::exec(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw FileError("'" + path_ + "': " + why);
  }
}

void StudyDb::store(const std::vector<StudyPoint>& points,
                    const std::vector<PointResult>& results) {
  std::string sql = "INSERT OR REPLACE INTO points (idx, scene, label";
  std::string marks = "?, ?, ?";
  for (const std::string& c : axis_columns_) {
    sql += ", " + quoted(c);
    marks += ", ?";
  }
  sql += ", status, error";
  marks += ", ?, ?";
  for (const std::string& f : figure_names()) {
    sql += ", " + quoted(f);
    marks += ", ?";
  }
  sql += ", seconds, params) VALUES (" + marks + ", ?, ?)";
  exec("BEGIN IMMEDIATE");
  try {
    Statement insert(db_, sql, path_);
    for (const PointResult& r : results) {
      if (r.index >= points.size()) {
        throw UsageError("a result for point " + std::to_string(r.index) + " of a study of " +
                         std::to_string(points.size()));
      }
      const StudyPoint& p = points[r.index];
      sqlite3_reset(insert.get());
      sqlite3_clear_bindings(insert.get());
      int i = 1;
      insert.bind(i++, static_cast<std::int64_t>(p.index));
      insert.bind(i++, p.scene);
      insert.bind(i++, p.label);
      for (const std::string& k : axis_keys_) insert.bind(i++, at_key(p.params, k));
      insert.bind(i++, r.ok ? "ok" : "failed");
      insert.bind(i++, r.error);
      for (const std::string& f : figure_names()) {
        insert.bind(i++, r.ok && r.figures.contains(f) ? r.figures[f] : json(nullptr));
      }
      insert.bind(i++, r.seconds);
      insert.bind(i++, p.params.dump());
      if (sqlite3_step(insert.get()) != SQLITE_DONE) {
        throw FileError("'" + path_ + "': " + sqlite3_errmsg(db_));
      }
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::set<std::size_t> StudyDb::with_status(const std::string& status) const {
  std::set<std::size_t> out;
  Statement q(db_, "SELECT idx FROM points WHERE status = ?", path_);
  q.bind(1, status);
  while (sqlite3_step(q.get()) == SQLITE_ROW) {
    out.insert(static_cast<std::size_t>(sqlite3_column_int64(q.get(), 0)));
  }
  return out;
}

std::set<std::size_t> StudyDb::done() const { return with_status("ok"); }
std::set<std::size_t> StudyDb::failed() const { return with_status("failed"); }

std::vector<ordered_json> StudyDb::rows() const {
  std::vector<ordered_json> out;
  Statement q(db_, "SELECT * FROM points ORDER BY idx", path_);
  const int n = sqlite3_column_count(q.get());
  while (sqlite3_step(q.get()) == SQLITE_ROW) {
    ordered_json row;
    for (int c = 0; c < n; ++c) {
      const std::string name = sqlite3_column_name(q.get(), c);
      switch (sqlite3_column_type(q.get(), c)) {
        case SQLITE_INTEGER:
          row[name] = sqlite3_column_int64(q.get(), c);
          break;
        case SQLITE_FLOAT:
          row[name] = sqlite3_column_double(q.get(), c);
          break;
        case SQLITE_NULL:
          row[name] = nullptr;
          break;
        default:
          row[name] = std::string(reinterpret_cast<const char*>(sqlite3_column_text(q.get(), c)));
      }
    }
    out.push_back(std::move(row));
  }
  return out;
}

std::string rows_csv(const std::vector<ordered_json>& rows) {
  std::ostringstream out;
  if (rows.empty()) return "";
  bool first = true;
  for (const auto& [k, v] : rows[0].items()) {
    if (k == "params") continue;
    out << (first ? "" : ",") << k;
    first = false;
  }
  out << "\n";
  for (const ordered_json& r : rows) {
    first = true;
    for (const auto& [k, v] : r.items()) {
      if (k == "params") continue;
      out << (first ? "" : ",");
      first = false;
      if (v.is_string()) {
        std::string s = v.get<std::string>();
        const bool quote = s.find_first_of(",\"\n") != std::string::npos;
        if (quote) {
          std::string q = "\"";
          for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
          out << q << "\"";
        } else {
          out << s;
        }
      } else if (!v.is_null()) {
        out << v.dump();
      }
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace bm::cli
