#include "bm/golden/gradient_source.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bm/golden/error.hpp"
#include "bm/golden/parallel_for.hpp"
#include "filtered_gradient.hpp"

namespace bm::golden {

HeightMapRows::HeightMapRows(HeightMap map) : map_(std::move(map)) {}

void HeightMapRows::row(int j, double* out) const {
  const auto w = static_cast<std::size_t>(map_.width);
  std::copy_n(map_.data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j) * w), w,
              out);
}

HeightMap height_map(const HeightRows& rows) {
  HeightMap h(rows.width(), rows.height());
  const auto w = static_cast<std::size_t>(rows.width());
  for (int j = 0; j < h.height; ++j) rows.row(j, h.data.data() + static_cast<std::size_t>(j) * w);
  return h;
}

GradientMapSource::GradientMapSource(GradientMap map) : map_(std::move(map)) {}

void GradientMapSource::rows(int first, int end, Gradient* out) const {
  const auto w = static_cast<std::size_t>(map_.width);
  std::copy(map_.data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(first) * w),
            map_.data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(end) * w),
            out);
}

HeightGradientSource::HeightGradientSource(std::shared_ptr<const HeightRows> heights, Filter filter,
                                           Edge edge, double bump_scale)
    : heights_(std::move(heights)), filter_(filter), edge_(edge), bump_scale_(bump_scale) {
  if (heights_->width() < 1 || heights_->height() < 1) {
    throw InputError("height map is empty");
  }
  if (!std::isfinite(bump_scale_)) throw InputError("bump scale is not finite");
}

void HeightGradientSource::rows(int first, int end, Gradient* out) const {
  const int w = heights_->width();
  const int h = heights_->height();
  const auto width = static_cast<std::size_t>(w);
  // Rows j - 1, j and j + 1 of the heights (edges resolved), slid down one
  // row per output row; each row of the band's heights is made once.
  std::array<std::vector<double>, 3> window;
  for (auto& r : window) r.resize(width);
  const auto load = [&](std::vector<double>& r, int j) {
    heights_->row(detail::resolve_index(j, h, edge_), r.data());
  };
  load(window[0], first - 1);
  load(window[1], first);
  for (int j = first; j < end; ++j) {
    load(window[2], j + 1);
    const std::vector<double>& centre = window[1];
    for (int i = 0; i < w; ++i) {
      if (!std::isfinite(centre[static_cast<std::size_t>(i)])) {
        throw InputError("height at texel (" + std::to_string(i) + ", " + std::to_string(j) +
                         ") is not finite");
      }
    }
    Gradient* row_out = out + static_cast<std::size_t>(j - first) * width;
    for (int i = 0; i < w; ++i) {
      const auto at = [&](int di, int dj) {
        return window[static_cast<std::size_t>(dj + 1)]
                     [static_cast<std::size_t>(detail::resolve_index(i + di, w, edge_))];
      };
      row_out[i] = detail::filtered_gradient(at, filter_, bump_scale_);
    }
    std::rotate(window.begin(), window.begin() + 1, window.end());
  }
}

GradientMap gradient_map(const GradientSource& source) {
  GradientMap g(source.width(), source.height());
  const auto w = static_cast<std::size_t>(source.width());
  parallel_rows(source.height(), [&](int first, int end) {
    source.rows(first, end, g.data.data() + static_cast<std::size_t>(first) * w);
  });
  return g;
}

}  // namespace bm::golden
