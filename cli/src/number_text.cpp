#include "bm/cli/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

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

std::string significant(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fixed(v, 0);
  const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(v))));
  return fixed(v, std::clamp(digits - 1 - magnitude, 0, 17));
}

}  // namespace bm::cli
