#include "bm/golden/procedural.hpp"

#include <algorithm>
#include <cmath>

#include "bm/golden/error.hpp"

namespace bm::golden {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require_size(int width, int height) {
  if (width < 1 || height < 1) throw InputError("height map size must be at least 1x1");
}

// 0 in the mortar, rising linearly over the bevel to 1 on the brick face.
double brick_profile(double distance_to_edge, double mortar, double bevel) {
  if (distance_to_edge <= mortar) return 0.0;
  return std::min(1.0, (distance_to_edge - mortar) / bevel);
}

// A 32-bit integer hash (xorshift-multiply), so that the noise is the same on
// every platform and standard library.
std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return h;
}

double lattice(int x, int y, int period, std::uint32_t seed) {
  const int xm = ((x % period) + period) % period;
  const int ym = ((y % period) + period) % period;
  return hash(static_cast<std::uint32_t>(xm), static_cast<std::uint32_t>(ym), seed) / 4294967295.0;
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

double value_noise(double x, double y, int period, std::uint32_t seed) {
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  const double fx = smooth(x - x0), fy = smooth(y - y0);
  const double a = lattice(x0, y0, period, seed), b = lattice(x0 + 1, y0, period, seed);
  const double c = lattice(x0, y0 + 1, period, seed), d = lattice(x0 + 1, y0 + 1, period, seed);
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

}  // namespace

HeightMap bricks(int width, int height) {
  require_size(width, height);
  constexpr int kCourses = 8, kBricksPerCourse = 4;
  const double course_h = static_cast<double>(height) / kCourses;
  const double brick_w = static_cast<double>(width) / kBricksPerCourse;
  const double mortar = 0.08 * course_h, bevel = 0.12 * course_h;
  HeightMap h(width, height);
  for (int j = 0; j < height; ++j) {
    const double y = j + 0.5;
    const int course = static_cast<int>(y / course_h);
    const double y_in = y - course * course_h;
    const double offset = (course % 2) * 0.5 * brick_w;
    for (int i = 0; i < width; ++i) {
      const double x = std::fmod(i + 0.5 + offset, static_cast<double>(width));
      const double x_in = std::fmod(x, brick_w);
      const double edge = std::min({y_in, course_h - y_in, x_in, brick_w - x_in});
      h.at(i, j) = brick_profile(edge, 0.5 * mortar, bevel);
    }
  }
  return h;
}

HeightMap ripples(int width, int height) {
  require_size(width, height);
  const double wavelength = std::max(width, height) / 8.0;
  HeightMap h(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double r = std::hypot(i + 0.5 - 0.5 * width, j + 0.5 - 0.5 * height);
      h.at(i, j) = 0.5 + 0.5 * std::cos(2.0 * kPi * r / wavelength);
    }
  }
  return h;
}

HeightMap noise(int width, int height, std::uint32_t seed) {
  require_size(width, height);
  constexpr int kOctaves = 5;
  HeightMap h(width, height);
  double total_weight = 0.0;
  for (int o = 0; o < kOctaves; ++o) total_weight += std::ldexp(1.0, -o);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      double sum = 0.0;
      for (int o = 0; o < kOctaves; ++o) {
        const int cells = 4 << o;  // lattice cells across the map at this octave
        const double x = (i + 0.5) * cells / width;
        const double y = (j + 0.5) * cells / height;
        sum += std::ldexp(1.0, -o) * value_noise(x, y, cells, seed + static_cast<std::uint32_t>(o));
      }
      h.at(i, j) = sum / total_weight;
    }
  }
  return h;
}

std::optional<HeightMap> builtin_height_map(const std::string& name, int width, int height) {
  if (name == "bricks") return bricks(width, height);
  if (name == "ripples") return ripples(width, height);
  if (name == "noise") return noise(width, height, 1);
  return std::nullopt;
}

std::vector<std::string> builtin_height_map_names() { return {"bricks", "ripples", "noise"}; }

}  // namespace bm::golden
