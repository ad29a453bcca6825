#pragma once
// Small fixed-size vectors for the float reference. Double precision so that
// the reference error stays far below any fixed-point LSB studied.
#include <cmath>

namespace bm::golden {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(Vec3 a, double s) { return s * a; }
constexpr Vec3 operator/(Vec3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }

constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
namespace detail {
// The sum of squares leaves the doubles above about 1e154 and falls into the
// subnormals below about 1e-154; there the vector is first divided by its
// largest component. Elsewhere (every ordinary vector) the plain formula is
// used, so results in range are unchanged to the last bit.
inline bool squares_in_range(double squares) {
  return squares >= 0x1p-1000 && squares <= 0x1p1000;
}
inline double largest_component(Vec3 a) {
  return std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
}
}  // namespace detail

// |a| without overflow or underflow: 0 only for the zero vector, infinite only
// when the length itself exceeds the doubles.
inline double length(Vec3 a) {
  const double squares = dot(a, a);
  if (detail::squares_in_range(squares)) return std::sqrt(squares);
  const double m = detail::largest_component(a);
  if (m == 0.0 || !std::isfinite(m)) return m;
  const Vec3 s = a / m;
  return m * std::sqrt(dot(s, s));
}
// a / |a|, scaled first where the squares leave the doubles, so that a huge
// or tiny but finite vector still gives its direction.
// Callers check for zero length first: normalizing a zero vector is a caller's bug,
// and the reference must not hide it behind an arbitrary direction.
inline Vec3 normalize(Vec3 a) {
  const double squares = dot(a, a);
  if (detail::squares_in_range(squares)) return a / std::sqrt(squares);
  const double m = detail::largest_component(a);
  if (m == 0.0 || !std::isfinite(m)) return a / m;
  const Vec3 s = a / m;
  return s / std::sqrt(dot(s, s));
}
inline bool is_finite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

}  // namespace bm::golden
