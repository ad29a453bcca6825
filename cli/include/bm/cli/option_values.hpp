#pragma once
// Strict parsers for option values the CLI reads as text: "x,y,z" vectors and
// "WxH" sizes. Every failure throws UsageError naming the option and the text.
#include <stdexcept>
#include <string>
#include <vector>

#include "bm/golden/vec.hpp"

namespace bm::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Size {
  int width = 0;
  int height = 0;
};

// A finite number, the whole text and nothing else ("1e3" yes, "2x", "nan", "" no).
double parse_number(const std::string& option, const std::string& text);
// Three finite numbers separated by commas.
golden::Vec3 parse_vec3(const std::string& option, const std::string& text);
// The parts of text between the separators, empty ones kept at either end
// (so that "a." and "1,2," are caught as empty components): "a,,b" gives a,
// "", b; "" gives one empty part.
std::vector<std::string> split(const std::string& text, char sep);
// Finite numbers separated by commas, at least one.
std::vector<double> parse_number_list(const std::string& option, const std::string& text);
// "WxH", both in [1, max_dimension].
Size parse_size(const std::string& option, const std::string& text, int max_dimension);
// A finite number in [lo, hi].
double require_range(const std::string& option, double value, double lo, double hi);

}  // namespace bm::cli
