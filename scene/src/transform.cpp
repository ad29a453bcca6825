// Node transforms: composition, TRS, and the normal matrix.
#include "transform.hpp"

#include <cmath>

namespace bm::scene {

using golden::Vec3;

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 out;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a.at(r, k) * b.at(k, c);
      out.m[static_cast<std::size_t>(c * 4 + r)] = sum;
    }
  }
  return out;
}

Mat4 trs(Vec3 t, std::array<double, 4> q, Vec3 s) {
  const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double x = q[0] / len;
  const double y = q[1] / len;
  const double z = q[2] / len;
  const double w = q[3] / len;
  // Rotation matrix of a unit quaternion, rows r, columns c.
  const double r[3][3] = {
      {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
  };
  const double scale[3] = {s.x, s.y, s.z};
  Mat4 out;
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) {
      out.m[static_cast<std::size_t>(col * 4 + row)] = r[row][col] * scale[col];
    }
  }
  out.m[12] = t.x;
  out.m[13] = t.y;
  out.m[14] = t.z;
  return out;
}

VectorTransform vector_transform(const Mat4& m) {
  VectorTransform t;
  t.matrix = m;
  auto a = [&](int r, int c) { return m.at(r, c); };
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int r1 = (r + 1) % 3;
      const int r2 = (r + 2) % 3;
      const int c1 = (c + 1) % 3;
      const int c2 = (c + 2) % 3;
      // Cyclic indices give the signed cofactor directly.
      t.cofactor[r][c] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
    }
  }
  t.det = a(0, 0) * t.cofactor[0][0] + a(0, 1) * t.cofactor[0][1] + a(0, 2) * t.cofactor[0][2];
  return t;
}

Vec3 transform_point(const Mat4& m, Vec3 p) {
  return {m.at(0, 0) * p.x + m.at(0, 1) * p.y + m.at(0, 2) * p.z + m.at(0, 3),
          m.at(1, 0) * p.x + m.at(1, 1) * p.y + m.at(1, 2) * p.z + m.at(1, 3),
          m.at(2, 0) * p.x + m.at(2, 1) * p.y + m.at(2, 2) * p.z + m.at(2, 3)};
}

Vec3 transform_direction(const Mat4& m, Vec3 v) {
  return {m.at(0, 0) * v.x + m.at(0, 1) * v.y + m.at(0, 2) * v.z,
          m.at(1, 0) * v.x + m.at(1, 1) * v.y + m.at(1, 2) * v.z,
          m.at(2, 0) * v.x + m.at(2, 1) * v.y + m.at(2, 2) * v.z};
}

Vec3 transform_normal(const VectorTransform& t, Vec3 n) {
  // inverse transpose = cofactor / det; dividing by det's sign keeps the
  // direction for mirrors.
  const double sign = t.det < 0.0 ? -1.0 : 1.0;
  const auto& c = t.cofactor;
  return Vec3{c[0][0] * n.x + c[0][1] * n.y + c[0][2] * n.z,
              c[1][0] * n.x + c[1][1] * n.y + c[1][2] * n.z,
              c[2][0] * n.x + c[2][1] * n.y + c[2][2] * n.z} *
         sign;
}

}  // namespace bm::scene
