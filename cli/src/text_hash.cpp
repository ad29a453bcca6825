#include "bm/cli/text_hash.hpp"

#include "bm/model/params_json.hpp"

#include <cstdint>
#include <cstdio>

namespace bm::cli {

std::string text_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // the FNV-1a offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string hardware_hash(const model::Params& p) {
  return text_hash(model::hardware_json(p).dump());
}

}  // namespace bm::cli
