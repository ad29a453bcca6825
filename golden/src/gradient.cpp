#include "bm/golden/gradient.hpp"

#include <cmath>

#include "bm/golden/enum_names.hpp"
#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {

int resolve(int k, int n, Edge edge) {
  if (edge == Edge::kWrap) return ((k % n) + n) % n;
  return k < 0 ? 0 : (k >= n ? n - 1 : k);
}

// Derivative of h along +i and along -j (i.e. +v) with a 3x3 smoothing mask
// whose cross-axis weights are w_side, w_centre, w_side (Prewitt 1,1,1; Sobel
// 1,2,1; central 0,1,0). Dividing by 2 * (sum of weights) makes the result
// exact on a linear ramp.
Gradient smoothed_central(const HeightMap& h, int i, int j, Edge edge, double w_side,
                          double w_centre) {
  auto at = [&](int di, int dj) { return sample_height(h, i + di, j + dj, edge); };
  const double norm = 2.0 * (2.0 * w_side + w_centre);
  const double du = w_side * (at(1, -1) - at(-1, -1)) + w_centre * (at(1, 0) - at(-1, 0)) +
                    w_side * (at(1, 1) - at(-1, 1));
  const double dv = w_side * (at(-1, -1) - at(-1, 1)) + w_centre * (at(0, -1) - at(0, 1)) +
                    w_side * (at(1, -1) - at(1, 1));
  return {du / norm, dv / norm};
}

}  // namespace

double sample_height(const HeightMap& h, int i, int j, Edge edge) {
  return h.at(resolve(i, h.width, edge), resolve(j, h.height, edge));
}

Gradient gradient_at(const HeightMap& h, int i, int j, Filter filter, Edge edge,
                     double bump_scale) {
  Gradient g;
  switch (filter) {
    case Filter::kForward:
      g = {sample_height(h, i + 1, j, edge) - sample_height(h, i, j, edge),
           sample_height(h, i, j - 1, edge) - sample_height(h, i, j, edge)};
      break;
    case Filter::kCentral:
      g = smoothed_central(h, i, j, edge, 0.0, 1.0);
      break;
    case Filter::kPrewitt:
      g = smoothed_central(h, i, j, edge, 1.0, 1.0);
      break;
    case Filter::kSobel:
      g = smoothed_central(h, i, j, edge, 1.0, 2.0);
      break;
  }
  return {bump_scale * g.fu, bump_scale * g.fv};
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
