#include "bm/golden/gradient.hpp"

#include <cmath>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"
#include "filtered_gradient.hpp"

namespace bm::golden {

double sample_height(const HeightMap& h, int i, int j, Edge edge) {
  return h.at(detail::resolve_index(i, h.width, edge), detail::resolve_index(j, h.height, edge));
}

Gradient gradient_at(const HeightMap& h, int i, int j, Filter filter, Edge edge,
                     double bump_scale) {
  const auto at = [&](int di, int dj) { return sample_height(h, i + di, j + dj, edge); };
  return detail::filtered_gradient(at, filter, bump_scale);
}

GradientMap gradients(const HeightMap& h, Filter filter, Edge edge, double bump_scale) {
  if (h.empty()) throw InputError("height map is empty");
  if (!std::isfinite(bump_scale)) throw InputError("bump scale is not finite");
  for (int j = 0; j < h.height; ++j) {
    for (int i = 0; i < h.width; ++i) {
      if (!std::isfinite(h.at(i, j))) {
        throw InputError("height at texel (" + std::to_string(i) + ", " + std::to_string(j) +
                         ") is not finite");
      }
    }
  }
  GradientMap g(h.width, h.height);
  for (int j = 0; j < h.height; ++j) {
    for (int i = 0; i < h.width; ++i) g.at(i, j) = gradient_at(h, i, j, filter, edge, bump_scale);
  }
  return g;
}

namespace {
constexpr NameTable<Filter, 4> kFilterNames{{{Filter::kForward, "forward"},
                                             {Filter::kCentral, "central"},
                                             {Filter::kPrewitt, "prewitt"},
                                             {Filter::kSobel, "sobel"}}};
constexpr NameTable<Edge, 2> kEdgeNames{{{Edge::kClamp, "clamp"}, {Edge::kWrap, "wrap"}}};
}  // namespace

std::string to_string(Filter f) { return name_of(kFilterNames, f); }
std::string to_string(Edge e) { return name_of(kEdgeNames, e); }
std::optional<Filter> parse_filter(const std::string& name) { return value_of(kFilterNames, name); }
std::optional<Edge> parse_edge(const std::string& name) { return value_of(kEdgeNames, name); }

}  // namespace bm::golden
