#pragma once
// `simulate --heat-map F.png`: the frame coloured by each pixel's latency
// (the largest, L2 to sink, of the fragments drawn there), so that slow
// screen regions (poles, minified regions, cache-hostile areas) show. The
// scale runs from the frame's smallest latency (dark) to its 99th percentile
// (bright yellow); the latencies above it are drawn at full scale, which the
// summary says. Pixels without a fragment are mid grey.
#include <cstdint>
#include <string>

#include "bm/cli/image_io.hpp"
#include "bm/tlm/latency_profile.hpp"

namespace bm::cli {

// The largest frame a heat map is kept for: its grid holds 4 bytes a pixel.
inline constexpr std::int64_t kMaxHeatMapPixels = 4096LL * 4096LL;

// The colour of t in [0, 1] on a dark-purple-orange-yellow ramp that rises
// in lightness all the way (readable in grey, and by the colour-blind).
Rgb8 heat_colour(double t);
inline constexpr Rgb8 kNoFragment{128, 128, 128};

// The image of a profile's pixel grid on the scale [low, high] (high > low,
// or every drawn pixel dark).
Rgb8Image heat_map_image(const golden::Grid<std::int32_t>& pixel_max, tlm::Cycle low,
                         tlm::Cycle high);

// Throws UsageError naming the option (--heat-map, --html) when a width x
// height frame exceeds kMaxHeatMapPixels.
void check_heat_map_size(const std::string& option, int width, int height);

}  // namespace bm::cli
