#pragma once
// A row-major 2-D array. Row 0 is the top row of an image file, column 0 its
// left column: texel (i, j) is column i, row j. The texture coordinate v
// points up the image, so v grows as j falls.
#include <cstddef>
#include <vector>

namespace bm::golden {

template <typename T>
struct Grid {
  int width = 0;
  int height = 0;
  std::vector<T> data;

  Grid() = default;
  Grid(int w, int h, T fill = T{})
      : width(w),
        height(h),
        data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  T& at(int i, int j) { return data[index(i, j)]; }
  const T& at(int i, int j) const { return data[index(i, j)]; }
  bool empty() const { return data.empty(); }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(i);
  }
};

// Heights in [0, 1]; an image of intensities (unclamped floats).
using HeightMap = Grid<double>;
using Image = Grid<double>;

}  // namespace bm::golden
