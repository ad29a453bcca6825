// The option parsers. The first line of the input picks the parser, the rest
// is the option's text:
//   size, vec3, list, number   parse_size, parse_vec3, parse_number_list, parse_number
//   sweep                      parse_sweep, then its points over the default
//                              parameters and their labels
//   trace                      parse_trace_window
// UsageError is the failure of all of them.
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bm/cli/option_values.hpp"
#include "bm/cli/simulate_command.hpp"
#include "bm/cli/sweep.hpp"
#include "bm/model/params.hpp"
#include "bm/model/params_json.hpp"
#include "fuzz_files.hpp"

namespace {

void check_finite(double x) {
  if (!std::isfinite(x)) bm::fuzz::broken("an accepted number is finite");
}

// The number parsers take the whole text and nothing else, so text they
// accept holds no white space anywhere.
void check_no_space(const std::string& text) {
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      bm::fuzz::broken("accepted text holds no white space");
    }
  }
}

void parse(const std::string& parser, const std::string& text) {
  using namespace bm::cli;
  if (parser == "size") {
    const Size s = parse_size("--size", text, 8192);
    if (s.width < 1 || s.width > 8192 || s.height < 1 || s.height > 8192) {
      bm::fuzz::broken("an accepted size lies in 1..8192");
    }
  } else if (parser == "vec3") {
    const bm::golden::Vec3 v = parse_vec3("--light", text);
    check_finite(v.x);
    check_finite(v.y);
    check_finite(v.z);
  } else if (parser == "list") {
    for (const double x : parse_number_list("--levels", text)) check_finite(x);
  } else if (parser == "number") {
    check_finite(parse_number("--scale", text));
  } else if (parser == "sweep") {
    const SweepAxis axis = parse_sweep(text);
    if (axis.values.empty() || axis.values.size() > kMaxSweepValues) {
      bm::fuzz::broken("an accepted sweep has 1..kMaxSweepValues values");
    }
    static const nlohmann::json base = bm::model::to_json(bm::model::Params{});
    // A point is a copy of the whole parameter set: thousands of them take
    // seconds under the sanitizers, and the work is the same for each.
    if (axis.values.size() > 100) return;
    const std::vector<SweepAxis> axes = {axis};
    for (const nlohmann::json& point : expand_points(base, axes)) point_label(axes, point);
  } else if (parser == "trace") {
    const bm::tlm::TraceWindow w = parse_trace_window(text);
    if (w.begin >= w.end || w.end - w.begin > bm::tlm::kMaxTraceWindowCycles) {
      bm::fuzz::broken("an accepted trace window is nonempty and within the limit");
    }
  } else {
    return;
  }
  if (parser != "sweep") check_no_space(text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bm::fuzz::SplitText parts = bm::fuzz::split_at(bm::fuzz::as_text(data, size), "\n");
  if (!parts.found) return 0;
  try {
    parse(std::string(parts.head), std::string(parts.tail));
  } catch (const bm::cli::UsageError&) {
  }
  return 0;
}
