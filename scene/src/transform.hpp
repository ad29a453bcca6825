#pragma once
// Affine transforms of scene nodes: 4x4 matrices in glTF's column-major
// layout, their composition, and what they do to points, normals and
// tangents.
#include <array>

#include "bm/golden/vec.hpp"

namespace bm::scene {

// m[c * 4 + r]: column c, row r (glTF's `matrix` order).
struct Mat4 {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double at(int row, int col) const { return m[static_cast<std::size_t>(col * 4 + row)]; }
};

Mat4 operator*(const Mat4& a, const Mat4& b);

// T * R * S; q = (x, y, z, w), normalized here (the caller checks it is finite
// and not zero).
Mat4 trs(golden::Vec3 translation, std::array<double, 4> rotation, golden::Vec3 scale);

// The upper 3x3 and what derives from it.
struct VectorTransform {
  Mat4 matrix;
  double det = 1.0;         // of the upper 3x3
  double cofactor[3][3]{};  // det * inverse transpose, [row][col]
};

VectorTransform vector_transform(const Mat4& m);

golden::Vec3 transform_point(const Mat4& m, golden::Vec3 p);
golden::Vec3 transform_direction(const Mat4& m, golden::Vec3 v);  // upper 3x3 only
// Inverse transpose times n, up to the positive factor |det|: its direction is
// the transformed normal's (callers normalize). det must not be 0.
golden::Vec3 transform_normal(const VectorTransform& t, golden::Vec3 n);

}  // namespace bm::scene
