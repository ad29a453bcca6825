#include "bm/golden/angular.hpp"

#include <cmath>

namespace bm::golden {

Angles to_angles(Vec3 v) { return {std::atan2(std::hypot(v.x, v.y), v.z), std::atan2(v.y, v.x)}; }

Vec3 from_angles(Angles a) {
  const double s = std::sin(a.theta);
  return {s * std::cos(a.phi), s * std::sin(a.phi), std::cos(a.theta)};
}

double angular_cosine(Angles a, Angles b) {
  return std::cos(a.theta) * std::cos(b.theta) +
         std::sin(a.theta) * std::sin(b.theta) * std::cos(a.phi - b.phi);
}

}  // namespace bm::golden
