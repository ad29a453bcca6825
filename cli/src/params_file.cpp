#include "bm/cli/params_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "bm/cli/image_io.hpp"
#include "bm/cli/quoted_text.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;

// nlohmann's messages start with "[json.exception.parse_error.101] " and
// end with the token last read, which can be the rest of the file.
std::string json_problem(const std::string& what) {
  std::string text = what;
  if (text.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = text.find("] ");
    if (end != std::string::npos) text.erase(0, end + 2);
  }
  const std::string marker = "last read: '";
  const std::size_t at = text.find(marker);
  if (at != std::string::npos) {
    std::string token = text.substr(at + marker.size());
    if (!token.empty() && token.back() == '\'') token.pop_back();
    text = text.substr(0, at + marker.size()) + shortened(token) + "'";
  }
  return text;
}

// JSON lets an object name a key twice and nlohmann keeps the last value;
// in a parameter file the first would be ignored without a word, so a
// repeated key is an error naming its place.
class DuplicateKeyCheck {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back({true, {}, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back({false, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) {
          throw model::ParamError(shortened(path()) + ": duplicate key");
        }
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;
  };
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.object) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  std::vector<Frame> frames_;
};

// The names a string-valued key accepts, in the model's words: its message
// for an empty name ends with them.
std::string names_of(const std::string& section, const std::string& key) {
  try {
    model::params_from_json(json{{section, {{key, ""}}}});
  } catch (const model::ParamError& e) {
    const std::string what = e.what();
    const std::string marker = " is not one of ";
    const std::size_t at = what.find(marker);
    if (at != std::string::npos) return what.substr(at + marker.size());
  }
  return "its names";
}

// The model's checks echo a wrong value whole (v.dump()). No valid value is
// long (numbers and short names), so a long value or name is refused here,
// shortened, in the model's words. Integers beyond int64 are refused too:
// the model reads them as signed, and 2^64 - 1 would become -1.
void refuse_hostile_values(const json& j) {
  if (!j.is_object()) return;
  const json defaults = model::to_json(model::Params{});
  for (auto section = j.begin(); section != j.end(); ++section) {
    if (section.key().size() > kQuotedChars) {
      throw model::ParamError(shortened(section.key()) + ": unknown section");
    }
    if (!section->is_object()) continue;
    for (auto key = section->begin(); key != section->end(); ++key) {
      const std::string name = section.key() + "." + key.key();
      if (key.key().size() > kQuotedChars) {
        throw model::ParamError(shortened(name) + ": unknown key");
      }
      const json& v = *key;
      if (v.is_number_unsigned() &&
          v.get<std::uint64_t>() >
              static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        throw model::ParamError(name + ": " + v.dump() + " is out of range");
      }
      const bool is_long = v.is_array() || v.is_object() ||
                           (v.is_string() && v.get_ref<const std::string&>().size() > kQuotedChars);
      if (!is_long) continue;
      std::string expected = "a value";
      if (defaults.contains(section.key()) && defaults[section.key()].contains(key.key())) {
        const json& d = defaults[section.key()][key.key()];
        if (d.is_string() && v.is_string()) {
          throw model::ParamError(name + ": " + shortened_json(v) + " is not one of " +
                                  names_of(section.key(), key.key()));
        }
        expected = d.is_number_integer() ? "an integer" : d.is_number() ? "a number" : "a string";
      }
      throw model::ParamError(name + ": expected " + expected + ", got " + shortened_json(v));
    }
  }
}

}  // namespace

nlohmann::json load_json_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw FileError("'" + path + "': cannot read: " + std::strerror(EISDIR) +
                    "; expected a JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("'" + path + "': cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError("'" + path + "': cannot read: " + std::strerror(errno));
  try {
    return json::parse(text.str(), DuplicateKeyCheck());
  } catch (const model::ParamError& e) {
    throw model::ParamError("'" + path + "': " + e.what());
  } catch (const json::exception& e) {
    // Syntax errors, and numbers beyond a double (out_of_range.406).
    throw model::ParamError("'" + path + "': not valid JSON: " + json_problem(e.what()));
  }
}

model::Params load_params(const std::string& path) {
  if (path.empty()) return model::Params{};
  const nlohmann::json j = load_json_file(path);
  try {
    refuse_hostile_values(j);
    return model::params_from_json(j);
  } catch (const model::ParamError& e) {
    throw model::ParamError("'" + path + "': " + e.what());
  }
}

}  // namespace bm::cli
