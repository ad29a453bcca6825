#include "bm/cli/heat_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "bm/cli/option_values.hpp"

namespace bm::cli {

namespace {

// Stops of the ramp, equally spaced in t: near black, purple, red, orange,
// pale yellow (lightness rising from stop to stop).
constexpr std::array<Rgb8, 5> kStops{{{0, 0, 4}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9},
                                      {252, 255, 164}}};

std::uint8_t mix(std::uint8_t a, std::uint8_t b, double f) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
}

}  // namespace

Rgb8 heat_colour(double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  const double at = t * static_cast<double>(kStops.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(at), kStops.size() - 2);
  const double f = at - static_cast<double>(k);
  const Rgb8 a = kStops[k];
  const Rgb8 b = kStops[k + 1];
  return {mix(a.r, b.r, f), mix(a.g, b.g, f), mix(a.b, b.b, f)};
}

Rgb8Image heat_map_image(const golden::Grid<std::int32_t>& pixel_max, tlm::Cycle low,
                         tlm::Cycle high) {
  Rgb8Image image(pixel_max.width, pixel_max.height, kNoFragment);
  const double span = static_cast<double>(high - low);
  for (std::size_t i = 0; i < pixel_max.data.size(); ++i) {
    const std::int32_t v = pixel_max.data[i];
    if (v < 0) continue;
    image.data[i] = heat_colour(span > 0 ? (static_cast<double>(v) - low) / span : 0.0);
  }
  return image;
}

void check_heat_map_size(const std::string& option, int width, int height) {
  if (static_cast<std::int64_t>(width) * height > kMaxHeatMapPixels) {
    throw UsageError(option + ": the frame is " + std::to_string(width) + "x" +
                     std::to_string(height) +
                     "; a heat map is kept for frames of at most 4096x4096 pixels");
  }
}

}  // namespace bm::cli
