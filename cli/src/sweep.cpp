#include "bm/cli/sweep.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "bm/cli/option_values.hpp"

namespace bm::cli {

namespace {

using nlohmann::json;

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}


bool parse_int64(const std::string& text, std::int64_t& out) {
  const std::size_t digits = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos) {
    return false;
  }
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return false;
  out = static_cast<std::int64_t>(v);
  return true;
}

// Only decimal notation counts as a number: strtod alone would also take
// "inf", "nan" and hex floats, which are more likely typos or mode names.
bool looks_numeric(const std::string& text) {
  return text.find_first_not_of("0123456789+-.eE") == std::string::npos &&
         text.find_first_of("0123456789") != std::string::npos;
}

json parse_item(const std::string& spec, const std::string& item) {
  if (item == "true") return true;
  if (item == "false") return false;
  std::int64_t i = 0;
  if (parse_int64(item, i)) return i;
  if (looks_numeric(item)) {
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (end == item.c_str() + item.size()) {
      if (!std::isfinite(d) || errno == ERANGE) {
        throw UsageError("--sweep: value " + in_quotes(item) + " in " + in_quotes(spec) +
                         " is out of range");
      }
      return d;
    }
  }
  return item;
}

std::vector<json> parse_range(const std::string& spec, const std::string& text) {
  const std::vector<std::string> parts = split(text, ':');
  const std::string bad = "--sweep: bad range in " + in_quotes(spec) + ": ";
  if (parts.size() != 2 && parts.size() != 3) {
    throw UsageError(bad + "expected start:end or start:end:step");
  }
  std::int64_t bounds[3] = {0, 0, 1};
  static const char* const kNames[3] = {"start", "end", "step"};
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string part = trimmed(parts[k]);
    if (!parse_int64(part, bounds[k])) {
      throw UsageError(bad + kNames[k] + " " + in_quotes(part) + " is not an integer");
    }
  }
  const auto [start, end, step] = bounds;
  if (step <= 0) throw UsageError(bad + "step " + std::to_string(step) + " is not positive");
  if (start > end) {
    throw UsageError(bad + "start " + std::to_string(start) + " is greater than end " +
                     std::to_string(end));
  }
  // Unsigned arithmetic: end - start may not fit in int64 but always fits in
  // uint64 once start <= end.
  const std::uint64_t span = static_cast<std::uint64_t>(end) - static_cast<std::uint64_t>(start);
  // Compared before adding one: the widest range has 2^64 values.
  const std::uint64_t intervals = span / static_cast<std::uint64_t>(step);
  if (intervals >= kMaxSweepValues) {
    const std::string count =
        intervals == UINT64_MAX ? "18446744073709551616" : std::to_string(intervals + 1);
    throw UsageError("--sweep: too many values in " + in_quotes(spec) + " (" + count +
                     ", at most " + std::to_string(kMaxSweepValues) + ")");
  }
  const std::uint64_t count = intervals + 1;
  std::vector<json> values;
  values.reserve(count);
  for (std::uint64_t k = 0; k < count; ++k) {
    // k * step can exceed int64 on the way (-9e18:9e18:9e18); the sum cannot.
    values.emplace_back(static_cast<std::int64_t>(static_cast<std::uint64_t>(start) +
                                                  k * static_cast<std::uint64_t>(step)));
  }
  return values;
}

std::vector<json> parse_list(const std::string& spec, const std::string& text) {
  const std::vector<std::string> items = split(text, ',');
  if (items.size() > kMaxSweepValues) {
    throw UsageError("--sweep: too many values in " + in_quotes(spec) + " (" +
                     std::to_string(items.size()) + ", at most " + std::to_string(kMaxSweepValues) +
                     ")");
  }
  std::vector<json> values;
  std::set<json> seen;
  for (const std::string& raw : items) {
    const std::string item = trimmed(raw);
    if (item.empty()) throw UsageError("--sweep: empty value in " + in_quotes(spec));
    json value = parse_item(spec, item);
    if (!seen.insert(value).second) {
      throw UsageError("--sweep: value " + in_quotes(item) + " appears twice in " +
                       in_quotes(spec));
    }
    values.push_back(std::move(value));
  }
  return values;
}

enum class Kind { kNumber, kString, kBool, kOther };

Kind kind_of(const json& j) {
  if (j.is_number()) return Kind::kNumber;
  if (j.is_string()) return Kind::kString;
  if (j.is_boolean()) return Kind::kBool;
  return Kind::kOther;
}

std::string kind_name(const json& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a bool";
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  return "null";
}

std::string value_text(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

std::string join(const std::vector<std::string>& parts, std::size_t count, const char* sep) {
  std::string out;
  for (std::size_t k = 0; k < count && k < parts.size(); ++k) {
    if (k > 0) out += sep;
    out += parts[k];
  }
  return out;
}

// The parameter at a dotted key, or nullptr; on failure *parent is the
// deepest object found on the way, for listing what does exist there.
const json* find_key(const json& base, const std::vector<std::string>& components,
                     const json** parent, std::size_t* parent_depth) {
  const json* node = &base;
  for (std::size_t k = 0; k < components.size(); ++k) {
    *parent = node;
    *parent_depth = k;
    if (!node->is_object()) return nullptr;
    const auto it = node->find(components[k]);
    if (it == node->end()) return nullptr;
    node = &*it;
  }
  return node;
}

[[noreturn]] void throw_unknown(const std::string& key, const std::vector<std::string>& components,
                                const json& parent, std::size_t depth) {
  std::string message = "--sweep: unknown parameter " + in_quotes(key);
  if (parent.is_object() && !parent.empty()) {
    // Listing the neighbours turns most typos into an obvious fix.
    constexpr std::size_t kMaxListed = 12;
    std::vector<std::string> names;
    for (const auto& item : parent.items()) names.push_back(item.key());
    message += depth == 0 ? "; top-level parameters: "
                          : "; parameters in " + in_quotes(join(components, depth, ".")) + ": ";
    message += join(names, kMaxListed, ", ");
    if (names.size() > kMaxListed) message += ", ...";
  }
  throw UsageError(message);
}

}  // namespace

SweepAxis parse_sweep(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos) {
    throw UsageError("--sweep: missing '=' in " + in_quotes(spec) + " (expected key=values)");
  }
  SweepAxis axis;
  axis.key = trimmed(spec.substr(0, eq));
  if (axis.key.empty()) throw UsageError("--sweep: empty key in " + in_quotes(spec));
  for (const std::string& component : split(axis.key, '.')) {
    if (component.empty()) {
      throw UsageError("--sweep: empty component in key " + in_quotes(axis.key) + " of " +
                       in_quotes(spec));
    }
  }
  const std::string text = trimmed(spec.substr(eq + 1));
  if (text.empty()) throw UsageError("--sweep: empty value in " + in_quotes(spec));
  const bool is_range = text.find(',') == std::string::npos && text.find(':') != std::string::npos;
  axis.values = is_range ? parse_range(spec, text) : parse_list(spec, text);
  return axis;
}

std::vector<json> expand_points(const json& base, const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  std::vector<std::vector<std::string>> paths;
  std::size_t total = 1;
  for (const SweepAxis& axis : axes) {
    if (!keys.insert(axis.key).second) {
      throw UsageError("--sweep: parameter " + in_quotes(axis.key) + " is swept twice");
    }
    paths.push_back(split(axis.key, '.'));
    const json* parent = nullptr;
    std::size_t depth = 0;
    const json* target = find_key(base, paths.back(), &parent, &depth);
    if (target == nullptr) throw_unknown(axis.key, paths.back(), *parent, depth);
    if (kind_of(*target) == Kind::kOther) {
      throw UsageError("--sweep: parameter " + in_quotes(axis.key) + " is " + kind_name(*target) +
                       "; only numbers, strings and bools can be swept");
    }
    if (axis.values.empty()) {
      throw UsageError("--sweep: parameter " + in_quotes(axis.key) + " has no values");
    }
    for (const json& value : axis.values) {
      if (kind_of(value) != kind_of(*target)) {
        throw UsageError("--sweep: parameter " + in_quotes(axis.key) + " is " + kind_name(*target) +
                         ", but value " + in_quotes(value_text(value)) + " is " + kind_name(value));
      }
    }
    // Checked before multiplying so that the product cannot overflow.
    if (axis.values.size() > kMaxSweepPoints / total) {
      throw UsageError("--sweep: more than " + std::to_string(kMaxSweepPoints) +
                       " points; sweep fewer values");
    }
    total *= axis.values.size();
  }

  std::vector<json> points;
  points.reserve(total);
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t n = 0; n < total; ++n) {
    json point = base;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      json* node = &point;
      for (const std::string& component : paths[a]) node = &(*node)[component];
      *node = axes[a].values[index[a]];
    }
    points.push_back(std::move(point));
    // Odometer: the last axis turns fastest.
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++index[a] < axes[a].values.size()) break;
      index[a] = 0;
    }
  }
  return points;
}

std::string point_label(const std::vector<SweepAxis>& axes, const json& point) {
  std::vector<std::vector<std::string>> paths;
  for (const SweepAxis& axis : axes) paths.push_back(split(axis.key, '.'));
  const auto suffix = [&](std::size_t a, std::size_t length) {
    const std::vector<std::string>& c = paths[a];
    const std::size_t n = std::min(length, c.size());
    std::string s;
    for (std::size_t k = c.size() - n; k < c.size(); ++k) s += (s.empty() ? "" : ".") + c[k];
    return s;
  };

  std::string label;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    std::size_t length = 1;
    for (bool clash = true; clash && length < paths[a].size();) {
      clash = false;
      for (std::size_t b = 0; b < axes.size() && !clash; ++b) {
        clash = b != a && suffix(b, length) == suffix(a, length);
      }
      if (clash) ++length;
    }
    const json* parent = nullptr;
    std::size_t depth = 0;
    const json* value = find_key(point, paths[a], &parent, &depth);
    if (value == nullptr) {
      throw std::invalid_argument("point_label: the point has no parameter " +
                                  in_quotes(axes[a].key));
    }
    if (!label.empty()) label += ' ';
    label += suffix(a, length) + "=" + value_text(*value);
  }
  return label;
}

}  // namespace bm::cli
