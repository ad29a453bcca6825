#include "bm/cli/html_report.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "bm/cli/heat_map.hpp"
#include "bm/cli/number_text.hpp"
#include "bm/cli/svg_plot.hpp"
#include "bm/model/params_json.hpp"

namespace bm::cli {

namespace {

using bm::tlm::CycleUse;

// One colour per cycle use, in CycleUse order: busy, ii, blocked, setup,
// memory, starved.
constexpr std::array<const char*, bm::tlm::kCycleUses> kUseColours = {
    "#2ca02c", "#ff7f0e", "#d62728", "#9467bd", "#1f77b4", "#d9d9d9"};

std::string px(double v) { return fixed(v, 1); }

template <typename Image>
std::string data_uri(const Image& image) {
  return "data:image/png;base64," + base64(encode_png(image));
}

std::string figure(const std::string& id, const std::string& caption, const std::string& body) {
  return "<figure id=\"" + id + "\">\n" + body + "\n<figcaption>" + caption +
         "</figcaption>\n</figure>\n";
}

// The stages of one pipe, left to right: utilization and FIFO fill.
std::string pipeline_svg(const bm::tlm::SimulationResult& s) {
  constexpr double kBox = 130, kGap = 34, kHeight = 120, kTop = 10;
  const double width = static_cast<double>(s.stages.size()) * (kBox + kGap);
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\""
    << px(kHeight + 2 * kTop) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (std::size_t k = 0; k < s.stages.size(); ++k) {
    const bm::tlm::StageReport& st = s.stages[k];
    const double x = static_cast<double>(k) * (kBox + kGap) + 2;
    const double util = std::clamp(st.utilization, 0.0, 1.0);
    o << "<g class=\"stage\"><rect x=\"" << px(x) << "\" y=\"" << kTop << "\" width=\"" << kBox
      << "\" height=\"" << kHeight << "\" rx=\"6\" fill=\"#f7f7f7\" stroke=\"#333\"/>\n";
    o << "<text x=\"" << px(x + 8) << "\" y=\"" << kTop + 20 << "\" font-weight=\"bold\">"
      << xml_escape(st.name) << "</text>\n";
    o << "<text x=\"" << px(x + 8) << "\" y=\"" << kTop + 42 << "\">utilization "
      << fixed(100.0 * st.utilization, 1) << "%</text>\n";
    o << "<rect x=\"" << px(x + 8) << "\" y=\"" << kTop + 48 << "\" width=\"" << kBox - 16
      << "\" height=\"10\" fill=\"#ddd\"/><rect x=\"" << px(x + 8) << "\" y=\"" << kTop + 48
      << "\" width=\"" << px((kBox - 16) * util) << "\" height=\"10\" fill=\"#2ca02c\"/>\n";
    if (st.fifo_depth > 0) {
      const double fill =
          std::clamp(static_cast<double>(st.peak_occupancy) / st.fifo_depth, 0.0, 1.0);
      o << "<text x=\"" << px(x + 8) << "\" y=\"" << kTop + 80 << "\">FIFO peak "
        << st.peak_occupancy << "/" << st.fifo_depth << "</text>\n";
      o << "<rect x=\"" << px(x + 8) << "\" y=\"" << kTop + 86 << "\" width=\"" << kBox - 16
        << "\" height=\"10\" fill=\"#ddd\"/><rect x=\"" << px(x + 8) << "\" y=\"" << kTop + 86
        << "\" width=\"" << px((kBox - 16) * fill) << "\" height=\"10\" fill=\"#1f77b4\"/>\n";
    }
    o << "<text x=\"" << px(x + 8) << "\" y=\"" << kTop + 114 << "\">" << st.items
      << " items</text></g>\n";
    if (k + 1 < s.stages.size()) {
      const double ax = x + kBox, ay = kTop + kHeight / 2;
      o << "<path d=\"M" << px(ax + 2) << " " << px(ay) << " h" << px(kGap - 10) << " m-6 -5 l6 5 "
        << "l-6 5\" stroke=\"#333\" fill=\"none\" stroke-width=\"1.5\"/>\n";
    }
  }
  o << "</svg>";
  return o.str();
}

// One stacked bar per stage: the shares of the frame's cycles by use.
std::string accounting_svg(const bm::tlm::CycleAccounting& a) {
  constexpr double kLabel = 50, kBar = 640, kRow = 26, kLegend = 30;
  const double height = static_cast<double>(a.stages.size()) * kRow + kLegend + 10;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(kLabel + kBar + 20)
    << "\" height=\"" << px(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (std::size_t k = 0; k < a.stages.size(); ++k) {
    const bm::tlm::StageAccounting& s = a.stages[k];
    const double y = static_cast<double>(k) * kRow + 4;
    o << "<text x=\"0\" y=\"" << px(y + 15) << "\">" << xml_escape(s.stage) << "</text>\n";
    double x = kLabel;
    for (int u = 0; u < bm::tlm::kCycleUses; ++u) {
      const auto use = static_cast<CycleUse>(u);
      const double w = kBar * s.share(use);
      if (w <= 0) continue;
      o << "<rect x=\"" << px(x) << "\" y=\"" << px(y) << "\" width=\"" << px(w)
        << "\" height=\"20\" fill=\"" << kUseColours[static_cast<std::size_t>(u)]
        << "\"><title>" << xml_escape(s.stage) << " " << bm::tlm::to_string(use) << " "
        << fixed(100.0 * s.share(use), 1) << "%</title></rect>\n";
      x += w;
    }
  }
  double x = kLabel;
  const double y = static_cast<double>(a.stages.size()) * kRow + 12;
  for (int u = 0; u < bm::tlm::kCycleUses; ++u) {
    o << "<rect x=\"" << px(x) << "\" y=\"" << px(y) << "\" width=\"12\" height=\"12\" fill=\""
      << kUseColours[static_cast<std::size_t>(u)] << "\"/><text x=\"" << px(x + 16) << "\" y=\""
      << px(y + 11) << "\">" << bm::tlm::to_string(static_cast<CycleUse>(u)) << "</text>\n";
    x += 96;
  }
  o << "</svg>";
  return o.str();
}

std::string latency_svg(const bm::tlm::LatencyProfile& l) {
  constexpr double kW = 640, kH = 220, kLeft = 60, kBottom = 40;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(kW + kLeft + 20) << "\" height=\""
    << px(kH + kBottom + 10) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  std::int64_t top = 1;
  for (const bm::tlm::LatencyBin& b : l.histogram) top = std::max(top, b.fragments);
  const double bar = l.histogram.empty() ? 0 : kW / static_cast<double>(l.histogram.size());
  for (std::size_t k = 0; k < l.histogram.size(); ++k) {
    const bm::tlm::LatencyBin& b = l.histogram[k];
    const double h = kH * static_cast<double>(b.fragments) / static_cast<double>(top);
    o << "<rect x=\"" << px(kLeft + static_cast<double>(k) * bar) << "\" y=\"" << px(10 + kH - h)
      << "\" width=\"" << px(std::max(bar - 1, 1.0)) << "\" height=\"" << px(h)
      << "\" fill=\"#1f77b4\"><title>" << b.from << "-" << b.to << " cycles: " << b.fragments
      << " fragments</title></rect>\n";
  }
  o << "<line x1=\"" << kLeft << "\" y1=\"" << 10 + kH << "\" x2=\"" << kLeft + kW << "\" y2=\""
    << 10 + kH << "\" stroke=\"#333\"/>\n";
  o << "<text x=\"" << kLeft << "\" y=\"" << 10 + kH + 16 << "\">" << l.min << "</text>\n";
  o << "<text x=\"" << kLeft + kW << "\" y=\"" << 10 + kH + 16 << "\" text-anchor=\"end\">"
    << l.max << "</text>\n";
  o << "<text x=\"" << kLeft + kW / 2 << "\" y=\"" << 10 + kH + 34
    << "\" text-anchor=\"middle\">latency in the pipe, L2 to sink (cycles)</text>\n";
  o << "<text x=\"" << kLeft - 6 << "\" y=\"20\" text-anchor=\"end\">" << top << "</text>\n";
  o << "<text x=\"" << kLeft - 6 << "\" y=\"" << 10 + kH << "\" text-anchor=\"end\">0</text>\n";
  o << "</svg>";
  return o.str();
}

// The heat map's colour bar, from the smallest latency to the 99th percentile.
std::string heat_scale_svg(const bm::tlm::LatencyProfile& l) {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"340\" height=\"44\" "
       "font-family=\"sans-serif\" font-size=\"12\">\n";
  constexpr int kSteps = 64;
  for (int k = 0; k < kSteps; ++k) {
    const Rgb8 c = heat_colour((k + 0.5) / kSteps);
    o << "<rect x=\"" << 10 + 5 * k << "\" y=\"4\" width=\"5\" height=\"16\" fill=\"rgb("
      << int{c.r} << "," << int{c.g} << "," << int{c.b} << ")\"/>\n";
  }
  o << "<text x=\"10\" y=\"36\">" << l.min << " cycles</text><text x=\"330\" y=\"36\" "
    << "text-anchor=\"end\">" << l.p99 << " (99th percentile) and above</text>\n</svg>";
  return o.str();
}

std::string summary_table(const SimulationReport& r) {
  const bm::tlm::SimulationResult& s = r.result;
  const model::MicroArchParams& m = r.params.microarchitecture;
  std::ostringstream o;
  const auto row = [&](const std::string& k, const std::string& v) {
    o << "<tr><th>" << xml_escape(k) << "</th><td>" << xml_escape(v) << "</td></tr>\n";
  };
  o << "<table class=\"summary\">\n";
  row("scene", r.setup);
  row("timing", bm::tlm::to_string(s.mode) + ", " + std::to_string(m.pipes) + " pipe(s) at " +
                    fixed(m.clock_mhz, 0) + " MHz");
  row("fragments", std::to_string(s.fragments));
  row("cycles", std::to_string(s.cycles));
  row("fragments per cycle", fixed(s.fragments_per_cycle, 3));
  row("pixels per second", si(s.pixels_per_second, 3) + "pixels/s");
  row("bottleneck", r.accounting.bottleneck.explanation);
  row("latency in the pipe", "mean " + fixed(r.latency.mean, 1) + ", median " +
                                 std::to_string(r.latency.p50) + ", 99th percentile " +
                                 std::to_string(r.latency.p99) + " cycles");
  o << "</table>\n";
  return o.str();
}

std::string what_if_table(const std::vector<WhatIfOutcome>& w) {
  std::ostringstream o;
  o << "<table><tr><th>speed-up</th><th>cycles</th><th>change</th></tr>\n";
  for (const WhatIfOutcome& x : w) {
    o << "<tr><td>" << fixed(x.speedup, 3) << "&#215;</td><td>" << x.cycles << "</td><td>"
      << xml_escape(x.description) << "</td></tr>\n";
  }
  o << "</table>";
  return o.str();
}

// The SVG document without its XML declaration, to sit inside the page.
std::string inline_svg(const std::string& svg) {
  const std::size_t at = svg.find("<svg");
  return at == std::string::npos ? svg : svg.substr(at);
}

}  // namespace

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 3 <= bytes.size(); k += 3) {
    const auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])) << 16 |
                   static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 1])) << 8 |
                   static_cast<unsigned char>(bytes[k + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kDigits[(v >> s) & 63];
  }
  const std::size_t left = bytes.size() - k;
  if (left > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])) << 16;
    if (left == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k + 1])) << 8;
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += left == 2 ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string html_report(const SimulationReport& r, const HtmlFigures& f) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>bumpsim simulate: " << xml_escape(r.setup) << "</title>\n"
    << "<style>\nbody{font-family:sans-serif;margin:24px;max-width:1200px;color:#222}\n"
    << "figure{margin:24px 0;padding:12px;border:1px solid #ccc;border-radius:6px}\n"
    << "figcaption{margin-top:8px;color:#555}\ntable{border-collapse:collapse}\n"
    << "th,td{padding:3px 10px;text-align:left;border-bottom:1px solid #eee}\n"
    << "img.frame{image-rendering:pixelated;width:512px;max-width:100%}\n"
    << "pre{background:#f7f7f7;padding:8px;overflow:auto;max-height:400px}\n</style>\n"
    << "</head>\n<body data-figures=\"pending\">\n<h1>bumpsim simulate</h1>\n"
    << summary_table(r);
  o << figure("pipeline",
              "One pipe's stages: utilization (items &#215; II / cycles, averaged over pipes) and "
              "the peak occupancy of each output FIFO against its depth.",
              pipeline_svg(r.result));
  o << figure("accounting",
              "Cycle accounting: per stage the share of the frame's cycles (all pipes) by use; "
              "each bar adds up to 100%. Bottleneck: " +
                  xml_escape(r.accounting.bottleneck.explanation) + ".",
              accounting_svg(r.accounting));
  o << figure("intervals", "The interval series over the frame.", inline_svg(f.interval_svg));
  o << figure("latency",
              "Latency in the pipe, L2's accept to the sink's, per fragment: mean " +
                  fixed(r.latency.mean, 1) + ", 99th percentile " + std::to_string(r.latency.p99) +
                  " cycles.",
              latency_svg(r.latency));
  if (f.heat_map) {
    o << figure("heatmap",
                "Each pixel's latency (the largest of its fragments); grey: no fragment.",
                "<img class=\"frame\" alt=\"latency heat map\" src=\"" + data_uri(*f.heat_map) +
                    "\"><br>" + heat_scale_svg(r.latency));
  }
  o << figure("frame", "The frame's output codes.",
              "<img class=\"frame\" alt=\"frame\" src=\"" + data_uri(f.frame) + "\">");
  if (!r.what_if.empty()) {
    o << figure("what-if", "The frame rerun with each single change, best first.",
                what_if_table(r.what_if));
  }
  o << figure("parameters", "The effective parameters.",
              "<pre>" + xml_escape(model::to_json(r.params).dump(2)) + "</pre>");
  o << "<script>\nwindow.addEventListener('load', function () {\n"
    << "  var ok = Array.prototype.every.call(document.images, function (i) {\n"
    << "    return i.complete && i.naturalWidth > 0; });\n"
    << "  document.body.setAttribute('data-figures', ok ? 'ok' : 'broken');\n});\n</script>\n"
    << "</body>\n</html>\n";
  return o.str();
}

}  // namespace bm::cli
