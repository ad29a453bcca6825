#pragma once
// A bump map's gradients a band of rows at a time. A flat frame of 8192x8192
// is a map of 67 million texels, whose heights (8 bytes a texel) and
// gradients (16) would outweigh everything else the simulation holds; a
// source makes only the rows it is asked for, from heights it makes a row at
// a time, so its consumer keeps nothing but what it converts them to.
#include <memory>

#include "bm/golden/gradient.hpp"
#include "bm/golden/grid.hpp"

namespace bm::golden {

// Heights in [0, 1] a row at a time: a procedural map (procedural.hpp) or a
// map held whole. row() may be called from several threads at once.
class HeightRows {
 public:
  virtual ~HeightRows() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The heights of row j (0 <= j < height()) into out[0, width()).
  virtual void row(int j, double* out) const = 0;
};

// A height map held whole, as rows.
class HeightMapRows : public HeightRows {
 public:
  explicit HeightMapRows(HeightMap map);
  int width() const override { return map_.width; }
  int height() const override { return map_.height; }
  void row(int j, double* out) const override;

 private:
  HeightMap map_;
};

// Every row of a source, as one map.
HeightMap height_map(const HeightRows& rows);

// Gradients F_u, F_v a band of rows at a time. rows() may be called from
// several threads at once.
class GradientSource {
 public:
  virtual ~GradientSource() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The gradients of rows [first, end) (0 <= first < end <= height()) into
  // out, row-major: (end - first) * width() values.
  virtual void rows(int first, int end, Gradient* out) const = 0;
};

// A gradient map held whole (a normal map's), as rows.
class GradientMapSource : public GradientSource {
 public:
  explicit GradientMapSource(GradientMap map);
  int width() const override { return map_.width; }
  int height() const override { return map_.height; }
  void rows(int first, int end, Gradient* out) const override;

 private:
  GradientMap map_;
};

// The gradients gradients() makes of the heights, value for value, made from
// rows first - 1 to end of the heights (resolved by the edge mode) and
// nothing else. rows() throws InputError for a non-finite height among rows
// [first, end), naming the first in row-major order, as gradients() does.
// Throws InputError for an empty map or a non-finite scale.
class HeightGradientSource : public GradientSource {
 public:
  HeightGradientSource(std::shared_ptr<const HeightRows> heights, Filter filter, Edge edge,
                       double bump_scale);
  int width() const override { return heights_->width(); }
  int height() const override { return heights_->height(); }
  void rows(int first, int end, Gradient* out) const override;

 private:
  std::shared_ptr<const HeightRows> heights_;
  Filter filter_;
  Edge edge_;
  double bump_scale_;
};

// Every row of a source, as one map (row blocks on every core; the first
// failing block in row order is the one whose exception is rethrown).
GradientMap gradient_map(const GradientSource& source);

}  // namespace bm::golden
