#include "bm/cli/number_text.hpp"

#include <charconv>

namespace bm::cli {

std::string fixed(double v, int decimals) {
  char buf[400];
  const auto result = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, result.ptr);
}

std::string si(double v, int decimals) {
  if (v >= 1e9) return fixed(v / 1e9, decimals) + " G";
  if (v >= 1e6) return fixed(v / 1e6, decimals) + " M";
  if (v >= 1e3) return fixed(v / 1e3, decimals) + " k";
  return fixed(v, decimals) + " ";
}

}  // namespace bm::cli
