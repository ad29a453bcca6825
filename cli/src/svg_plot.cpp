#include "bm/cli/svg_plot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/number_text.hpp"

namespace bm::cli {

namespace {

constexpr int kMinWidth = 200;
constexpr int kMinHeight = 150;
constexpr double kCharWidth = 7.0;  // rough advance of a 12px sans-serif glyph
constexpr int kMaxLogLabels = 10;

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];
// Past the palette, colours repeat and the dash pattern tells series apart.
const char* const kDashes[] = {"", "8 3", "2 3", "8 3 2 3"};


std::string shortest(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// Pixel coordinates: two decimals are finer than any display needs.
std::string px(double v) { return fixed(v, 2); }

double text_width(const std::string& text) {
  // Counts UTF-8 lead bytes, so that non-ASCII names are not overestimated.
  const auto glyphs = std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  });
  return static_cast<double>(glyphs) * kCharWidth;
}

struct Tick {
  // Position in axis units (log10 of the value on a log axis): 10^-324
  // underflows to zero as a value but not as a position.
  double t;
  std::string label;
};

// One axis after choosing its range: positions are linear in t(value), where
// t is log10 on a log axis.
struct Axis {
  bool log = false;
  double t_lo = 0.0;
  double t_hi = 1.0;
  std::vector<Tick> ticks;

  double t(double value) const { return log ? std::log10(value) : value; }
  double fraction_t(double t_value) const { return (t_value - t_lo) / (t_hi - t_lo); }
  double fraction(double value) const { return fraction_t(t(value)); }
};

std::vector<Tick> linear_labels(const std::vector<double>& values, double step) {
  double magnitude = 0.0;
  for (const double v : values) magnitude = std::max(magnitude, std::fabs(v));
  const int step_exp = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  std::vector<Tick> ticks;
  if (magnitude >= 1e7 || step_exp < -6) {
    // Fixed notation would need too many digits; give each label as many
    // significant digits as the step resolves.
    const int top_exp = magnitude > 0 ? static_cast<int>(std::floor(std::log10(magnitude))) : 0;
    const int precision = std::clamp(top_exp - step_exp, 0, 16);
    for (const double v : values) {
      char buf[64];
      const auto r =
          std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, precision);
      ticks.push_back({v, std::string(buf, r.ptr)});
    }
  } else {
    const int decimals = std::max(0, -step_exp);
    for (const double v : values) ticks.push_back({v, fixed(v, decimals)});
  }
  return ticks;
}

// Extends [lo, hi] to multiples of a step of 1, 2 or 5 times a power of ten
// that gives about five intervals.
Axis linear_axis(double lo, double hi) {
  const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
  // A range lost in rounding counts as a single value, which gets a range
  // around it so that the point sits inside the plot.
  if (hi - lo <= 1e-9 * magnitude) {
    const double pad = magnitude > 0 ? 0.1 * magnitude : 1.0;
    lo -= pad;
    hi += pad;
  }
  if (!std::isfinite(hi - lo)) throw std::invalid_argument("render_svg: values too large to plot");
  const double raw = (hi - lo) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  // The slack keeps 0.2 / 0.1 == 2.0000000000000004 a step of 2, not 5.
  const double r = raw / power * (1.0 - 1e-9);
  const double step = power * (r <= 1.0 ? 1.0 : r <= 2.0 ? 2.0 : r <= 5.0 ? 5.0 : 10.0);
  // The small slack keeps 10/2 == 5.0000000001 from adding a tick.
  const double k_lo = std::floor(lo / step + 1e-9);
  double k_hi = std::ceil(hi / step - 1e-9);
  if (k_hi <= k_lo) k_hi = k_lo + 1;
  std::vector<double> values;
  for (double k = k_lo; k <= k_hi; k += 1.0) {
    const double v = k * step;
    values.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);  // no "-0"
  }
  Axis axis;
  axis.t_lo = k_lo * step;
  axis.t_hi = k_hi * step;
  axis.ticks = linear_labels(values, step);
  return axis;
}

std::string decade_label(int e) {
  if (e >= 0 && e <= 6) return "1" + std::string(static_cast<std::size_t>(e), '0');
  if (e < 0 && e >= -4) return "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + "1";
  return "1e" + std::to_string(e);
}

// Whole decades; over a wide range only every k-th decade, to keep the labels
// apart.
Axis log_axis(double lo, double hi) {
  int e_lo = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int e_hi = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (e_hi <= e_lo) {
    // A single decade value (10, 100): centre it.
    --e_lo;
    ++e_hi;
  }
  const int stride = (e_hi - e_lo + kMaxLogLabels - 1) / kMaxLogLabels;
  const auto floor_div = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  e_lo = floor_div(e_lo, stride) * stride;
  e_hi = -floor_div(-e_hi, stride) * stride;
  Axis axis;
  axis.log = true;
  axis.t_lo = e_lo;
  axis.t_hi = e_hi;
  for (int e = e_lo; e <= e_hi; e += stride) {
    axis.ticks.push_back({static_cast<double>(e), decade_label(e)});
  }
  return axis;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return lo > hi; }
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

Axis make_axis(bool log, const Range& range) {
  if (range.empty()) return log ? log_axis(1.0, 10.0) : linear_axis(0.0, 1.0);
  return log ? log_axis(range.lo, range.hi) : linear_axis(range.lo, range.hi);
}

bool plotted(const std::pair<double, double>& p) {
  return std::isfinite(p.first) && std::isfinite(p.second);
}

void check_log_value(bool log, double v, const char* axis, const std::string& series) {
  if (log && v <= 0.0) {
    throw std::invalid_argument("render_svg: series '" + series + "' has " + axis + " value " +
                                shortest(v) + " on a logarithmic " + axis +
                                " axis; values must be positive");
  }
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 forbids these even as character references.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

std::string render_svg(const PlotSpec& spec) {
  if (spec.width < kMinWidth || spec.height < kMinHeight) {
    throw std::invalid_argument("render_svg: size " + std::to_string(spec.width) + "x" +
                                std::to_string(spec.height) + " is below " +
                                std::to_string(kMinWidth) + "x" + std::to_string(kMinHeight));
  }
  std::vector<const PlotSeries*> series;
  Range x_range;
  Range y_range;
  for (const PlotSeries& s : spec.series) {
    if (s.points.empty()) continue;
    series.push_back(&s);
    for (const auto& p : s.points) {
      check_log_value(spec.log_x, p.first, "x", s.name);
      check_log_value(spec.log_y, p.second, "y", s.name);
      if (!plotted(p)) continue;
      x_range.add(p.first);
      y_range.add(p.second);
    }
  }
  for (const double y : spec.y_reference_lines) {
    if (!std::isfinite(y)) {
      throw std::invalid_argument("render_svg: reference line " + shortest(y) + " is not finite");
    }
    if (spec.log_y && y <= 0.0) {
      throw std::invalid_argument("render_svg: reference line " + shortest(y) +
                                  " on a logarithmic y axis must be positive");
    }
    y_range.add(y);
  }
  const Axis x_axis = make_axis(spec.log_x, x_range);
  const Axis y_axis = make_axis(spec.log_y, y_range);

  // Layout: margins sized from the text they hold, each capped so that the
  // plot keeps at least a third of the picture.
  const double width = spec.width;
  const double height = spec.height;
  double widest_tick = 0.0;
  for (const Tick& t : y_axis.ticks) widest_tick = std::max(widest_tick, text_width(t.label));
  double widest_name = 0.0;
  for (const PlotSeries* s : series) widest_name = std::max(widest_name, text_width(s->name));
  const double top = spec.title.empty() ? 16.0 : 40.0;
  const double bottom = spec.x_label.empty() ? 30.0 : 50.0;
  const double left =
      std::min(width / 3.0, widest_tick + 14.0 + (spec.y_label.empty() ? 0.0 : 24.0));
  const double right = series.empty() ? 20.0 : std::min(width / 3.0, widest_name + 54.0);
  const double plot_x = left;
  const double plot_y = top;
  const double plot_w = width - left - right;
  const double plot_h = height - top - bottom;
  const auto sx = [&](double x) { return plot_x + x_axis.fraction(x) * plot_w; };
  const auto sy = [&](double y) { return plot_y + (1.0 - y_axis.fraction(y)) * plot_h; };
  const auto tick_x = [&](const Tick& t) { return plot_x + x_axis.fraction_t(t.t) * plot_w; };
  const auto tick_y = [&](const Tick& t) {
    return plot_y + (1.0 - y_axis.fraction_t(t.t)) * plot_h;
  };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(spec.width) +
         "\" height=\"" + std::to_string(spec.height) + "\" viewBox=\"0 0 " +
         std::to_string(spec.width) + " " + std::to_string(spec.height) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(spec.width) + "\" height=\"" +
         std::to_string(spec.height) + "\" fill=\"white\"/>\n";
  if (!spec.title.empty()) {
    svg += "<text x=\"" + px(width / 2) + "\" y=\"26\" text-anchor=\"middle\" font-size=\"16\">" +
           xml_escape(spec.title) + "</text>\n";
  }

  svg += "<g stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
  for (const Tick& t : x_axis.ticks) {
    const std::string x = px(tick_x(t));
    svg += "<line x1=\"" + x + "\" y1=\"" + px(plot_y) + "\" x2=\"" + x + "\" y2=\"" +
           px(plot_y + plot_h) + "\"/>\n";
  }
  for (const Tick& t : y_axis.ticks) {
    const std::string y = px(tick_y(t));
    svg += "<line x1=\"" + px(plot_x) + "\" y1=\"" + y + "\" x2=\"" + px(plot_x + plot_w) +
           "\" y2=\"" + y + "\"/>\n";
  }
  svg += "</g>\n";
  svg += "<rect x=\"" + px(plot_x) + "\" y=\"" + px(plot_y) + "\" width=\"" + px(plot_w) +
         "\" height=\"" + px(plot_h) + "\" fill=\"none\" stroke=\"black\"/>\n";

  svg += "<g class=\"x-ticks\" text-anchor=\"middle\">\n";
  for (const Tick& t : x_axis.ticks) {
    const std::string x = px(tick_x(t));
    svg += "<line x1=\"" + x + "\" y1=\"" + px(plot_y + plot_h) + "\" x2=\"" + x + "\" y2=\"" +
           px(plot_y + plot_h + 5) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + x + "\" y=\"" + px(plot_y + plot_h + 18) + "\">" + xml_escape(t.label) +
           "</text>\n";
  }
  svg += "</g>\n";
  svg += "<g class=\"y-ticks\" text-anchor=\"end\">\n";
  for (const Tick& t : y_axis.ticks) {
    const std::string y = px(tick_y(t));
    svg += "<line x1=\"" + px(plot_x - 5) + "\" y1=\"" + y + "\" x2=\"" + px(plot_x) + "\" y2=\"" +
           y + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + px(plot_x - 8) + "\" y=\"" + px(tick_y(t) + 4) + "\">" +
           xml_escape(t.label) + "</text>\n";
  }
  svg += "</g>\n";

  if (!spec.x_label.empty()) {
    svg += "<text x=\"" + px(plot_x + plot_w / 2) + "\" y=\"" + px(height - 12) +
           "\" text-anchor=\"middle\">" + xml_escape(spec.x_label) + "</text>\n";
  }
  if (!spec.y_label.empty()) {
    const std::string cy = px(plot_y + plot_h / 2);
    svg += "<text x=\"16\" y=\"" + cy + "\" transform=\"rotate(-90 16 " + cy +
           ")\" text-anchor=\"middle\">" + xml_escape(spec.y_label) + "</text>\n";
  }

  for (const double value : spec.y_reference_lines) {
    const std::string y = px(sy(value));
    svg += "<g class=\"reference\">\n";
    svg += "<line x1=\"" + px(plot_x) + "\" y1=\"" + y + "\" x2=\"" + px(plot_x + plot_w) +
           "\" y2=\"" + y + "\" stroke=\"#444444\" stroke-dasharray=\"6 4\"/>\n";
    svg += "<text x=\"" + px(plot_x + plot_w - 4) + "\" y=\"" + px(sy(value) - 4) +
           "\" text-anchor=\"end\" fill=\"#444444\">" + xml_escape(shortest(value)) + "</text>\n";
    svg += "</g>\n";
  }

  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = *series[k];
    const std::string colour = kPalette[k % kPaletteSize];
    const std::string dash = kDashes[(k / kPaletteSize) % (sizeof kDashes / sizeof kDashes[0])];
    const std::string dash_attr = dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"";
    svg += "<g class=\"series\">\n";
    std::vector<std::string> segment;
    const auto flush = [&] {
      // A lone point has no line; its marker is enough.
      if (segment.size() >= 2) {
        svg += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"" + dash_attr +
               " points=\"";
        for (std::size_t i = 0; i < segment.size(); ++i) svg += (i ? " " : "") + segment[i];
        svg += "\"/>\n";
      }
      segment.clear();
    };
    for (const auto& p : s.points) {
      if (plotted(p)) {
        segment.push_back(px(sx(p.first)) + "," + px(sy(p.second)));
      } else {
        flush();
      }
    }
    flush();
    for (const auto& p : s.points) {
      if (!plotted(p)) continue;
      // The <title> shows the exact values when hovering in a browser.
      svg += "<circle cx=\"" + px(sx(p.first)) + "\" cy=\"" + px(sy(p.second)) +
             "\" r=\"3\" fill=\"" + colour + "\"><title>" +
             xml_escape(s.name + ": " + shortest(p.first) + ", " + shortest(p.second)) +
             "</title></circle>\n";
    }
    svg += "</g>\n";
  }

  if (!series.empty()) {
    svg += "<g class=\"legend\">\n";
    const double lx = plot_x + plot_w + 12;
    for (std::size_t k = 0; k < series.size(); ++k) {
      const std::string colour = kPalette[k % kPaletteSize];
      const std::string dash = kDashes[(k / kPaletteSize) % (sizeof kDashes / sizeof kDashes[0])];
      const double y = plot_y + 10 + 18.0 * static_cast<double>(k);
      svg += "<line x1=\"" + px(lx) + "\" y1=\"" + px(y) + "\" x2=\"" + px(lx + 24) + "\" y2=\"" +
             px(y) + "\" stroke=\"" + colour + "\" stroke-width=\"2\"" +
             (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/>\n";
      svg += "<circle cx=\"" + px(lx + 12) + "\" cy=\"" + px(y) + "\" r=\"3\" fill=\"" + colour +
             "\"/>\n";
      svg += "<text x=\"" + px(lx + 30) + "\" y=\"" + px(y + 4) + "\">" +
             xml_escape(series[k]->name) + "</text>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

void write_svg(const std::string& path, const PlotSpec& spec) {
  // Rendered first, so that a bad spec leaves no file at all.
  const std::string svg = render_svg(spec);
  write_text_atomically(path, svg);
}

void write_svg(OutputSet& outputs, const std::string& path, const PlotSpec& spec) {
  const std::string svg = render_svg(spec);
  write_text(outputs, path, svg);
}

}  // namespace bm::cli
