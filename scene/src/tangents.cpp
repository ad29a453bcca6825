// Tangent generation (the method and how it differs from MikkTSpace are in
// tangents.hpp).
#include "bm/scene/tangents.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace bm::scene {

using golden::Vec3;

namespace {

// The key that welds corners: the bits of p, n and uv.
using WeldKey = std::array<std::uint64_t, 8>;

WeldKey weld_key(const Vertex& v) {
  const double values[8] = {v.p.x, v.p.y, v.p.z, v.n.x, v.n.y, v.n.z, v.uv.x, v.uv.y};
  WeldKey key{};
  for (int i = 0; i < 8; ++i) {
    // +0 and -0 weld together.
    const double d = values[i] == 0.0 ? 0.0 : values[i];
    std::memcpy(&key[static_cast<std::size_t>(i)], &d, sizeof d);
  }
  return key;
}

double corner_angle(Vec3 at, Vec3 a, Vec3 b) {
  const Vec3 u = a - at;
  const Vec3 v = b - at;
  return std::atan2(golden::length(golden::cross(u, v)), golden::dot(u, v));
}

struct Accumulator {
  Vec3 sum[2];  // [0]: w = +1, [1]: w = -1
  bool used[2] = {false, false};
};

}  // namespace

Vec3 any_tangent(Vec3 n) {
  const double ax = std::abs(n.x);
  const double ay = std::abs(n.y);
  const double az = std::abs(n.z);
  Vec3 axis{1, 0, 0};
  if (ay < ax && ay <= az) {
    axis = {0, 1, 0};
  } else if (az < ax && az < ay) {
    axis = {0, 0, 1};
  }
  return golden::normalize(axis - golden::dot(axis, n) * n);
}

int generate_tangents(std::vector<Vertex>& vertices, std::vector<Triangle>& triangles) {
  const std::size_t original_count = vertices.size();
  std::vector<int> group(original_count);
  std::map<WeldKey, int> group_of_key;
  for (std::size_t i = 0; i < original_count; ++i) {
    const auto inserted =
        group_of_key.emplace(weld_key(vertices[i]), static_cast<int>(group_of_key.size()));
    group[i] = inserted.first->second;
  }
  std::vector<Accumulator> acc(group_of_key.size());
  // The handedness each triangle's corners accumulated into: 0 or 1, or -1
  // when the triangle gave no direction (zero UV area).
  std::vector<int> triangle_sign(triangles.size(), -1);

  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Triangle& tri = triangles[k];
    const Vertex& v0 = vertices[static_cast<std::size_t>(tri[0])];
    const Vertex& v1 = vertices[static_cast<std::size_t>(tri[1])];
    const Vertex& v2 = vertices[static_cast<std::size_t>(tri[2])];
    const Vec3 e1 = v1.p - v0.p;
    const Vec3 e2 = v2.p - v0.p;
    // Texture coordinates with v pointing up the image: (u, -v).
    const double du1 = v1.uv.x - v0.uv.x;
    const double dv1 = -(v1.uv.y - v0.uv.y);
    const double du2 = v2.uv.x - v0.uv.x;
    const double dv2 = -(v2.uv.y - v0.uv.y);
    const double det = du1 * dv2 - du2 * dv1;
    if (det == 0.0 || !std::isfinite(det)) continue;
    // e1 = s du1 + g dv1, e2 = s du2 + g dv2, solved for s and g.
    const Vec3 s = (dv2 * e1 - dv1 * e2) / det;
    const Vec3 g = (du1 * e2 - du2 * e1) / det;
    const Vec3 face_n = golden::cross(e1, e2);
    // The triangle's handedness, from its own geometry so that all three
    // corners agree (MikkTSpace takes it from the UV winding).
    const int sign = golden::dot(golden::cross(face_n, s), g) < 0.0 ? 1 : 0;
    triangle_sign[k] = sign;
    const Vertex* corner[3] = {&v0, &v1, &v2};
    for (int c = 0; c < 3; ++c) {
      const Vertex& v = *corner[c];
      const Vec3 projected = s - golden::dot(v.n, s) * v.n;
      const double len = golden::length(projected);
      if (!(len > 0.0) || !std::isfinite(len)) continue;
      const double angle = corner_angle(v.p, corner[(c + 1) % 3]->p, corner[(c + 2) % 3]->p);
      Accumulator& a = acc[static_cast<std::size_t>(group[static_cast<std::size_t>(tri[c])])];
      a.sum[sign] = a.sum[sign] + (angle / len) * projected;
      a.used[sign] = true;
    }
  }

  // A vertex whose group collected both handednesses gets a twin for w = -1.
  std::vector<int> twin(original_count, -1);
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    if (triangle_sign[k] != 1) continue;
    for (int& index : triangles[k]) {
      const auto i = static_cast<std::size_t>(index);
      if (i >= original_count) continue;  // already a twin
      const Accumulator& a = acc[static_cast<std::size_t>(group[i])];
      if (!(a.used[0] && a.used[1])) continue;
      if (twin[i] < 0) {
        twin[i] = static_cast<int>(vertices.size());
        vertices.push_back(vertices[i]);
        group.push_back(group[i]);
      }
      index = twin[i];
    }
  }

  for (std::size_t i = 0; i < vertices.size(); ++i) {
    Vertex& v = vertices[i];
    const Accumulator& a = acc[static_cast<std::size_t>(group[i])];
    int sign = a.used[0] ? 0 : 1;
    if (i >= original_count) sign = 1;  // a twin
    const Vec3 sum = a.sum[sign];
    const double len = golden::length(sum);
    if (a.used[sign] && len > 0.0 && std::isfinite(len)) {
      // Once more against n: the sum of unit projections is in the plane
      // already, this only removes rounding.
      const Vec3 t = sum / len;
      const Vec3 ortho = t - golden::dot(v.n, t) * v.n;
      v.t = golden::normalize(ortho);
      v.w = sign == 0 ? 1.0 : -1.0;
    } else {
      v.t = any_tangent(v.n);
      v.w = 1.0;
    }
  }
  return static_cast<int>(vertices.size() - original_count);
}

}  // namespace bm::scene
