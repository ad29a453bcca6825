// ImportError's one-line message, and the clean-up of foreign text that goes
// into it.
#include "bm/scene/import_error.hpp"

namespace bm::scene {

namespace {

std::string compose(const std::string& file, const std::string& element,
                    const std::string& problem) {
  std::string message = one_line(file, 1000) + ": ";
  if (!element.empty()) message += one_line(element, 1000) + ": ";
  return message + one_line(problem, 1000);
}

}  // namespace

ImportError::ImportError(const std::string& file, const std::string& element,
                         const std::string& problem)
    : golden::InputError(compose(file, element, problem)),
      file_(file),
      element_(element),
      problem_(problem) {}

std::string one_line(const std::string& text, std::size_t max_chars) {
  std::string out;
  bool pending_space = false;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || c == ' ') {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += c;
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace bm::scene
