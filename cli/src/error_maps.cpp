#include "bm/cli/error_maps.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "bm/cli/atomic_file.hpp"
#include "bm/cli/output_set.hpp"

namespace bm::cli {

namespace {

constexpr Rgb8 kUncovered{128, 128, 128};

std::string scene_file_name(const std::string& scene) {
  std::string s = scene;
  std::replace(s.begin(), s.end(), '/', '-');
  return s;
}

std::string hex(const Rgb8& c) {
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for (std::uint8_t v : {c.r, c.g, c.b}) {
    s += digits[v >> 4];
    s += digits[v & 15];
  }
  return s;
}

// The point's maps side by side, the colour bar and the pooled histogram.
std::string maps_svg(const std::string& label, const std::vector<model::StudyScene>& scenes,
                     const model::PointResult& r, int scale) {
  const int tile = 256, gap = 24, top = 48;
  const int width = std::max(640, static_cast<int>(scenes.size()) * (tile + gap) + gap);
  const int bar_y = top + tile + 48, hist_y = bar_y + 80, hist_h = 160;
  const int height = hist_y + hist_h + 56;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << gap << "\" y=\"24\" font-size=\"16\">Signed error, fixed - float angular "
    << "(output LSBs): " << label << "</text>\n";
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const int x = gap + static_cast<int>(k) * (tile + gap);
    const std::string file = scene_file_name(scenes[k].name) + "-error.png";
    const model::CodeError& e = r.scenes[k].quantization;
    s << "<image href=\"" << file << "\" x=\"" << x << "\" y=\"" << top << "\" width=\"" << tile
      << "\" height=\"" << tile << "\" style=\"image-rendering:pixelated\"/>\n";
    s << "<text x=\"" << x << "\" y=\"" << top + tile + 16 << "\">" << scenes[k].name
      << ": bias " << std::fixed;
    s.precision(3);
    s << e.mean_signed << ", max " << std::setprecision(0) << e.max_abs << " LSB</text>\n";
  }
  // The legend: the colour bar from -scale to +scale.
  const int bar_w = width - 2 * gap, steps = 2 * scale + 1;
  s << "<text x=\"" << gap << "\" y=\"" << bar_y - 8 << "\">colour scale (grey: no surface)"
    << "</text>\n";
  for (int i = 0; i < steps; ++i) {
    const int e = i - scale;
    const double x0 = gap + static_cast<double>(bar_w) * i / steps;
    s << "<rect x=\"" << x0 << "\" y=\"" << bar_y << "\" width=\""
      << static_cast<double>(bar_w) / steps + 0.5 << "\" height=\"20\" fill=\""
      << hex(diverging_colour(e, scale)) << "\"/>\n";
  }
  for (int e : {-scale, 0, scale}) {
    const double x = gap + static_cast<double>(bar_w) * (e + scale + 0.5) / steps;
    s << "<text x=\"" << x << "\" y=\"" << bar_y + 36 << "\" text-anchor=\"middle\">"
      << (e > 0 ? "+" : "") << e << (e == -scale ? " and below" : e == scale ? " and above" : "")
      << "</text>\n";
  }
  // The histogram of the pooled error, log-scaled bars.
  const model::CodeError& q = r.quantization;
  s << "<text x=\"" << gap << "\" y=\"" << hist_y - 8
    << "\">pixels by signed error, all scenes (log scale)</text>\n";
  if (!q.histogram.empty()) {
    const double peak = std::log10(1.0 + static_cast<double>(*std::max_element(
                                             q.histogram.begin(), q.histogram.end())));
    const int bins = static_cast<int>(q.histogram.size());
    const double w = static_cast<double>(bar_w) / bins;
    for (int i = 0; i < bins; ++i) {
      const auto n = q.histogram[static_cast<std::size_t>(i)];
      const double h = peak > 0 ? hist_h * std::log10(1.0 + static_cast<double>(n)) / peak : 0;
      const int e = q.histogram_min + i;
      s << "<rect x=\"" << gap + w * i << "\" y=\"" << hist_y + hist_h - h << "\" width=\""
        << std::max(1.0, w - 1) << "\" height=\"" << h << "\" fill=\""
        << hex(diverging_colour(e, scale)) << "\" stroke=\"#444\" stroke-width=\"0.5\"><title>"
        << e << " LSB: " << n << " pixels</title></rect>\n";
      if (bins <= 33 || e == q.histogram_min || e == 0 || i == bins - 1) {
        s << "<text x=\"" << gap + w * (i + 0.5) << "\" y=\"" << hist_y + hist_h + 16
          << "\" text-anchor=\"middle\">" << e << "</text>\n";
      }
    }
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

Rgb8 diverging_colour(int error, int scale) {
  const double t = std::clamp(static_cast<double>(error) / std::max(1, scale), -1.0, 1.0);
  const auto fade = [](double a) { return static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - a))); };
  if (t >= 0) return {255, fade(t), fade(t)};
  return {fade(-t), fade(-t), 255};
}

SignedErrorMap signed_error_map(const model::CodeImage& fixed, const model::CodeImage& reference,
                                const golden::Grid<std::uint8_t>& covered) {
  SignedErrorMap m{golden::Grid<int>(fixed.width, fixed.height, 0), covered};
  for (std::size_t k = 0; k < fixed.data.size(); ++k) {
    if (covered.data[k]) {
      m.error.data[k] = static_cast<int>(fixed.data[k]) - static_cast<int>(reference.data[k]);
    }
  }
  return m;
}

std::string map_folder_name(const std::string& label) {
  std::string s;
  for (char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' ||
                      c == '-' || c == '_' || c == '+';
    s += keep ? c : '_';
  }
  return s.empty() ? "_" : s;
}

std::vector<std::string> error_map_paths(const std::string& dir, const std::string& label,
                                         const std::vector<model::StudyScene>& scenes) {
  const std::string folder = dir + "/" + map_folder_name(label) + "/";
  std::vector<std::string> paths;
  for (const model::StudyScene& s : scenes) {
    const std::string base = folder + scene_file_name(s.name);
    paths.push_back(base + "-error.png");
    paths.push_back(base + "-error.pfm");
    paths.push_back(base + "-mask.png");
  }
  paths.push_back(folder + "maps.svg");
  return paths;
}

void write_error_maps(OutputSet& files, const std::string& dir, const std::string& label,
                      const std::vector<model::StudyScene>& scenes, const model::PointResult& r,
                      int output_bits) {
  const std::vector<std::string> paths = error_map_paths(dir, label, scenes);
  const int scale = std::max(1, static_cast<int>(r.quantization.max_abs));
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const model::StudyScene& s = scenes[k];
    const SignedErrorMap m = signed_error_map(
        r.scenes[k].codes, model::reference_codes(s.angular.image, output_bits), s.angular.covered);
    Rgb8Image colour(m.error.width, m.error.height, kUncovered);
    golden::Image lsb(m.error.width, m.error.height, 0.0);
    Gray8Image mask(m.error.width, m.error.height, 0);
    for (std::size_t i = 0; i < m.error.data.size(); ++i) {
      if (!m.covered.data[i]) continue;
      colour.data[i] = diverging_colour(m.error.data[i], scale);
      lsb.data[i] = m.error.data[i];
      mask.data[i] = 255;
    }
    write_png(files, paths[3 * k], colour);
    write_pfm(files, paths[3 * k + 1], lsb);
    write_png(files, paths[3 * k + 2], mask);
  }
  write_text(files, paths.back(), maps_svg(label, scenes, r, scale));
}

}  // namespace bm::cli
