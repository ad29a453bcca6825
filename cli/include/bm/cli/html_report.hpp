#pragma once
// `simulate --html FILE`: the architect's report as one self-contained HTML
// page (inline SVG and PNGs as data: URIs, no network, no external script or
// style), with a figure each for
//   pipeline      the stages of one pipe as boxes with utilization and the
//                 peak occupancy of each FIFO against its depth
//   accounting    the cycle accounting as one stacked bar per stage
//   intervals     the interval series (throughput, memory busy, FIFO fill)
//   latency       the histogram of the latency in the pipe
//   heatmap       the frame coloured by each pixel's latency, with its scale
//   frame         the frame's output codes
//   what-if       the ranked reruns (with --what-if)
//   parameters    the effective parameter set, as the JSON report holds it
// A small inline script marks the page (body data-figures="ok") once every
// image has decoded, which the browser test reads.
#include <optional>
#include <string>

#include "bm/cli/image_io.hpp"
#include "bm/cli/simulate_command.hpp"

namespace bm::cli {

struct HtmlFigures {
  std::string interval_svg;           // render_svg of the interval plot
  Gray8Image frame;                   // the output codes as grey levels
  std::optional<Rgb8Image> heat_map;  // heat_map_image of the latency grid
};

std::string html_report(const SimulationReport& report, const HtmlFigures& figures);

// RFC 4648 base64 of bytes (for data: URIs). Written here: Debian packages
// no C++ library the build already uses that has one.
std::string base64(const std::string& bytes);

}  // namespace bm::cli
