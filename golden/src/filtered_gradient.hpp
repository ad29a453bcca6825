#pragma once
// The gradient filters of gradient.hpp over any way of reading a texel's
// neighbours, so that a whole map and a window of rows give the same values:
// at(di, dj) is the height at (i + di, j + dj), edges already resolved.
#include "bm/golden/gradient.hpp"

namespace bm::golden::detail {

inline int resolve_index(int k, int n, Edge edge) {
  if (edge == Edge::kWrap) return ((k % n) + n) % n;
  return k < 0 ? 0 : (k >= n ? n - 1 : k);
}

// Derivative of h along +i and along -j (i.e. +v) with a 3x3 smoothing mask
// whose cross-axis weights are w_side, w_centre, w_side (Prewitt 1,1,1; Sobel
// 1,2,1; central 0,1,0). Dividing by 2 * (sum of weights) makes the result
// exact on a linear ramp.
template <typename At>
Gradient smoothed_central(const At& at, double w_side, double w_centre) {
  const double norm = 2.0 * (2.0 * w_side + w_centre);
  const double du = w_side * (at(1, -1) - at(-1, -1)) + w_centre * (at(1, 0) - at(-1, 0)) +
                    w_side * (at(1, 1) - at(-1, 1));
  const double dv = w_side * (at(-1, -1) - at(-1, 1)) + w_centre * (at(0, -1) - at(0, 1)) +
                    w_side * (at(1, -1) - at(1, 1));
  return {du / norm, dv / norm};
}

template <typename At>
Gradient filtered_gradient(const At& at, Filter filter, double bump_scale) {
  Gradient g;
  switch (filter) {
    case Filter::kForward:
      g = {at(1, 0) - at(0, 0), at(0, -1) - at(0, 0)};
      break;
    case Filter::kCentral:
      g = smoothed_central(at, 0.0, 1.0);
      break;
    case Filter::kPrewitt:
      g = smoothed_central(at, 1.0, 1.0);
      break;
    case Filter::kSobel:
      g = smoothed_central(at, 1.0, 2.0);
      break;
  }
  return {bump_scale * g.fu, bump_scale * g.fv};
}

}  // namespace bm::golden::detail
