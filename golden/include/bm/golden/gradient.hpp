#pragma once
// Height-map gradients F_u, F_v per texel.
//
// Units: heights h in [0, 1] times the bump scale s give a displacement in
// texel units, so F_u is the rise per texel step along +u (to the right) and
// F_v the rise per texel step along +v (up the image, i.e. towards row j-1).
// Every filter is normalized to return exactly (s*a, s*c) on the linear ramp
// h(i, j) = a*i - c*j, so the filters differ only in how they smooth. The
// central difference, for example, is F_u = s*(h(i+1, j) - h(i-1, j))/2 and
// F_v = s*(h(i, j-1) - h(i, j+1))/2.
#include <optional>
#include <string>

#include "bm/golden/grid.hpp"
#include "bm/golden/vec.hpp"

namespace bm::golden {

enum class Filter { kForward, kCentral, kPrewitt, kSobel };
enum class Edge { kClamp, kWrap };

struct Gradient {
  double fu = 0.0;
  double fv = 0.0;
};
using GradientMap = Grid<Gradient>;

// The height at (i, j) with out-of-range indices resolved by the edge mode.
double sample_height(const HeightMap& h, int i, int j, Edge edge);

Gradient gradient_at(const HeightMap& h, int i, int j, Filter filter, Edge edge, double bump_scale);

// Throws InputError for an empty map, non-finite heights or a non-finite scale.
GradientMap gradients(const HeightMap& h, Filter filter, Edge edge, double bump_scale);

std::string to_string(Filter f);
std::string to_string(Edge e);
std::optional<Filter> parse_filter(const std::string& name);
std::optional<Edge> parse_edge(const std::string& name);

}  // namespace bm::golden
