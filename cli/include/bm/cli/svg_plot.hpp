#pragma once
// A small SVG line chart, enough for sweep results (PSNR against bit width and
// the like). Written here because Debian packages no C++ library for plotting
// to SVG, and a plot should not need Python or gnuplot on the machine.
#include <string>
#include <utility>
#include <vector>

namespace bm::cli {

class OutputSet;

struct PlotSeries {
  std::string name;
  // Drawn in the given order, joined by a line, each with a marker. A point
  // with a non-finite coordinate (an infinite PSNR for an exact match) is left
  // out and breaks the line.
  std::vector<std::pair<double, double>> points;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<PlotSeries> series;  // empty series are left out, legend included
  // Dashed horizontal lines labelled with their value, e.g. a target PSNR.
  std::vector<double> y_reference_lines;
  int width = 800;
  int height = 500;
};

// The chart as a standalone SVG document: axes with tick values in steps of
// 1, 2 or 5 times a power of ten (powers of ten on log axes), grid lines, axis
// labels, title and legend. Throws std::invalid_argument for a size below
// 200x150, for a non-positive value on a log axis (naming the series), and for
// a non-finite reference line.
std::string render_svg(const PlotSpec& spec);

// Text made safe inside XML (and HTML) elements and attribute values: the five
// special characters as entities, the control characters XML forbids left out.
std::string xml_escape(const std::string& text);

// render_svg() written to path through write_atomically(): nothing is written
// if rendering fails. The overload with an OutputSet writes into the set
// (output_set.hpp).
void write_svg(const std::string& path, const PlotSpec& spec);
void write_svg(OutputSet& outputs, const std::string& path, const PlotSpec& spec);

}  // namespace bm::cli
