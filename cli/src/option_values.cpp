#include "bm/cli/option_values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace bm::cli {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

bool parse_int(const std::string& text, long& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  out = std::strtol(text.c_str(), nullptr, 10);
  return errno == 0;
}

}  // namespace

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = text.find(sep, begin);
    if (end == std::string::npos) {
      parts.push_back(text.substr(begin));
      return parts;
    }
    parts.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
}

double parse_number(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  // strtod skips leading white space of every kind, line breaks included.
  if (text.empty() || end != text.c_str() + text.size() ||
      text.find_first_of(" \t\n\v\f\r") != std::string::npos) {
    throw UsageError(option + ": " + quoted(text) + " is not a number");
  }
  if (!std::isfinite(v) || errno == ERANGE) {
    throw UsageError(option + ": " + quoted(text) + " is not a finite number");
  }
  return v;
}

golden::Vec3 parse_vec3(const std::string& option, const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 3) {
    throw UsageError(option + ": expected three numbers x,y,z, got " + quoted(text));
  }
  return {parse_number(option, parts[0]), parse_number(option, parts[1]),
          parse_number(option, parts[2])};
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  for (const std::string& part : split(text, ',')) out.push_back(parse_number(option, part));
  return out;
}

Size parse_size(const std::string& option, const std::string& text, int max_dimension) {
  const std::vector<std::string> parts = split(text, 'x');
  long w = 0, h = 0;
  if (parts.size() != 2 || !parse_int(parts[0], w) || !parse_int(parts[1], h)) {
    throw UsageError(option + ": expected a size WxH such as 512x512, got " + quoted(text));
  }
  if (w < 1 || h < 1 || w > max_dimension || h > max_dimension) {
    throw UsageError(option + ": " + quoted(text) + " is outside 1x1 .. " +
                     std::to_string(max_dimension) + "x" + std::to_string(max_dimension));
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

double require_range(const std::string& option, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    std::ostringstream msg;
    msg << option << ": " << value << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(msg.str());
  }
  return value;
}

}  // namespace bm::cli
