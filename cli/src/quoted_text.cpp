#include "bm/cli/quoted_text.hpp"

namespace bm::cli {

namespace {

std::string printable(std::string text) {
  for (char& c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = '?';
  }
  return text;
}

// Appends value's JSON text to out until out holds more than `limit`
// characters. Descends at most `limit` levels, since every level adds a
// bracket, so a deeply nested value costs no more than a flat one.
void append_json(const nlohmann::json& value, std::size_t limit, std::string& out) {
  if (out.size() > limit) return;
  if (value.is_array() || value.is_object()) {
    const bool array = value.is_array();
    out += array ? '[' : '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (out.size() > limit) return;
      if (!first) out += ',';
      first = false;
      if (!array) {
        out += nlohmann::json(it.key().substr(0, limit + 1)).dump();
        out += ':';
      }
      append_json(*it, limit, out);
    }
    out += array ? ']' : '}';
  } else if (value.is_string()) {
    // Only the start is escaped: the whole string may be huge.
    const std::string& s = value.get_ref<const std::string&>();
    out += nlohmann::json(s.substr(0, limit + 1)).dump();
  } else {
    out += value.dump();
  }
}

}  // namespace

std::string shortened(const std::string& text) {
  if (text.size() <= kQuotedChars) return printable(text);
  return printable(text.substr(0, kQuotedChars)) + "... (" + std::to_string(text.size()) +
         " characters)";
}

std::string shortened_json(const nlohmann::json& value) {
  std::string text;
  append_json(value, kQuotedChars, text);
  if (text.size() <= kQuotedChars) return printable(text);
  std::string size;
  if (value.is_array()) {
    size = "an array of " + std::to_string(value.size()) + " values";
  } else if (value.is_object()) {
    size = "an object of " + std::to_string(value.size()) + " members";
  } else if (value.is_string()) {
    size =
        "a string of " + std::to_string(value.get_ref<const std::string&>().size()) + " characters";
  } else {
    size = std::to_string(text.size()) + " characters";
  }
  return printable(text.substr(0, kQuotedChars)) + "... (" + size + ")";
}

}  // namespace bm::cli
