#include "bm/cli/bump_source.hpp"

#include <CLI/CLI.hpp>
#include <sstream>

#include "bm/cli/image_io.hpp"
#include "bm/golden/error.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/golden/procedural.hpp"

namespace bm::cli {

namespace {

// Heights are in [0, 1], so the scale is the steepest possible gradient per
// texel; beyond 1000 the normals are all but horizontal.
constexpr double kMaxBumpScale = 1000.0;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

std::string format_scale(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

void add_bump_source_options(CLI::App& command, BumpSourceOptions& o) {
  auto* hm = command.add_option("--height-map", o.height_map,
                                "Height map: grayscale PNG (8 or 16 bit) or PGM (P2/P5)");
  auto* nm = command.add_option("--normal-map", o.normal_map,
                                "Normal map: RGB8 PNG, OpenGL convention (green is +v)");
  auto* bi = command
                 .add_option("--bump", o.builtin,
                             "Built-in height map: " + join(golden::builtin_height_map_names()))
                 ->check(CLI::IsMember(golden::builtin_height_map_names()))
                 ->capture_default_str();
  hm->excludes(nm)->excludes(bi);
  nm->excludes(bi);
  command.add_option("--filter", o.filter, "Gradient filter for height maps")
      ->check(CLI::IsMember({"forward", "central", "prewitt", "sobel"}))
      ->capture_default_str();
  command.add_option("--edge", o.edge, "Texture edges: clamp or wrap")
      ->check(CLI::IsMember({"clamp", "wrap"}))
      ->capture_default_str();
  command.add_option("--bump-scale", o.bump_scale,
                     "Heights in [0, 1] times this are texel units (default 4; for normal maps "
                     "it multiplies the decoded gradients, default 1)");
  command.add_option("--map-size", o.map_size, "Size WxH of a built-in map (default 256x256)");
}

bool bump_source_is_file(const BumpSourceOptions& o) {
  return !o.height_map.empty() || !o.normal_map.empty();
}

BumpSource load_bump_source(const BumpSourceOptions& o, Size default_size) {
  BumpSource b;
  b.edge = *golden::parse_edge(o.edge);
  const golden::Filter filter = *golden::parse_filter(o.filter);
  const bool normal_map = !o.normal_map.empty();
  double scale = normal_map ? 1.0 : 4.0;
  if (!o.bump_scale.empty()) {
    scale = require_range("--bump-scale", parse_number("--bump-scale", o.bump_scale),
                          -kMaxBumpScale, kMaxBumpScale);
  }
  if (!o.map_size.empty() && bump_source_is_file(o)) {
    throw UsageError("--map-size applies to built-in maps; a file has its own size");
  }
  if (normal_map) {
    const Rgb8Image rgb = load_rgb8_png(o.normal_map);
    golden::Grid<golden::Rgb8> texels(rgb.width, rgb.height);
    for (std::size_t k = 0; k < rgb.data.size(); ++k) {
      texels.data[k] = {rgb.data[k].r, rgb.data[k].g, rgb.data[k].b};
    }
    try {
      b.gradients = golden::gradients_from_rgb8(texels);
    } catch (const golden::InputError& e) {
      throw FileError("'" + o.normal_map + "': " + e.what());
    }
    for (auto& g : b.gradients.data) g = {scale * g.fu, scale * g.fv};
    b.description = "normal map " + o.normal_map;
  } else {
    golden::HeightMap h;
    if (!o.height_map.empty()) {
      h = load_height_map(o.height_map);
      b.description = "height map " + o.height_map;
    } else {
      const Size size = o.map_size.empty()
                            ? default_size
                            : parse_size("--map-size", o.map_size, kMaxImageDimension);
      h = *golden::builtin_height_map(o.builtin, size.width, size.height);
      b.description = o.builtin;
    }
    b.gradients = golden::gradients(h, filter, b.edge, scale);
    b.description += ", " + o.filter;
  }
  b.description += " " + std::to_string(b.gradients.width) + "x" +
                   std::to_string(b.gradients.height) + ", scale " + format_scale(scale) + ", " +
                   o.edge;
  return b;
}

}  // namespace bm::cli
