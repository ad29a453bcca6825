#include "bm/golden/procedural.hpp"

#include <algorithm>
#include <cmath>

#include "bm/golden/error.hpp"
#include "bm/golden/gradient_source.hpp"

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

// Running-bond brickwork, a row at a time.
class BrickRows : public HeightRows {
 public:
  BrickRows(int width, int height)
      : width_(width),
        height_(height),
        course_h_(static_cast<double>(height) / kCourses),
        brick_w_(static_cast<double>(width) / kBricksPerCourse),
        mortar_(0.08 * course_h_),
        bevel_(0.12 * course_h_) {}
  int width() const override { return width_; }
  int height() const override { return height_; }
  void row(int j, double* out) const override {
    const double y = j + 0.5;
    const int course = static_cast<int>(y / course_h_);
    const double y_in = y - course * course_h_;
    const double offset = (course % 2) * 0.5 * brick_w_;
    for (int i = 0; i < width_; ++i) {
      const double x = std::fmod(i + 0.5 + offset, static_cast<double>(width_));
      const double x_in = std::fmod(x, brick_w_);
      const double edge = std::min({y_in, course_h_ - y_in, x_in, brick_w_ - x_in});
      out[i] = brick_profile(edge, 0.5 * mortar_, bevel_);
    }
  }

 private:
  static constexpr int kCourses = 8, kBricksPerCourse = 4;
  int width_, height_;
  double course_h_, brick_w_, mortar_, bevel_;
};

class RippleRows : public HeightRows {
 public:
  RippleRows(int width, int height)
      : width_(width), height_(height), wavelength_(std::max(width, height) / 8.0) {}
  int width() const override { return width_; }
  int height() const override { return height_; }
  void row(int j, double* out) const override {
    for (int i = 0; i < width_; ++i) {
      const double r = std::hypot(i + 0.5 - 0.5 * width_, j + 0.5 - 0.5 * height_);
      out[i] = 0.5 + 0.5 * std::cos(2.0 * kPi * r / wavelength_);
    }
  }

 private:
  int width_, height_;
  double wavelength_;
};

class NoiseRows : public HeightRows {
 public:
  NoiseRows(int width, int height, std::uint32_t seed)
      : width_(width), height_(height), seed_(seed) {
    for (int o = 0; o < kOctaves; ++o) total_weight_ += std::ldexp(1.0, -o);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void row(int j, double* out) const override {
    for (int i = 0; i < width_; ++i) {
      double sum = 0.0;
      for (int o = 0; o < kOctaves; ++o) {
        const int cells = 4 << o;  // lattice cells across the map at this octave
        const double x = (i + 0.5) * cells / width_;
        const double y = (j + 0.5) * cells / height_;
        sum +=
            std::ldexp(1.0, -o) * value_noise(x, y, cells, seed_ + static_cast<std::uint32_t>(o));
      }
      out[i] = sum / total_weight_;
    }
  }

 private:
  static constexpr int kOctaves = 5;
  int width_, height_;
  std::uint32_t seed_;
  double total_weight_ = 0.0;
};

}  // namespace

std::unique_ptr<HeightRows> brick_rows(int width, int height) {
  require_size(width, height);
  return std::make_unique<BrickRows>(width, height);
}

std::unique_ptr<HeightRows> ripple_rows(int width, int height) {
  require_size(width, height);
  return std::make_unique<RippleRows>(width, height);
}

std::unique_ptr<HeightRows> noise_rows(int width, int height, std::uint32_t seed) {
  require_size(width, height);
  return std::make_unique<NoiseRows>(width, height, seed);
}

HeightMap bricks(int width, int height) { return height_map(*brick_rows(width, height)); }

HeightMap ripples(int width, int height) { return height_map(*ripple_rows(width, height)); }

HeightMap noise(int width, int height, std::uint32_t seed) {
  return height_map(*noise_rows(width, height, seed));
}

std::unique_ptr<HeightRows> builtin_height_rows(const std::string& name, int width, int height) {
  if (name == "bricks") return brick_rows(width, height);
  if (name == "ripples") return ripple_rows(width, height);
  if (name == "noise") return noise_rows(width, height, 1);
  return nullptr;
}

std::optional<HeightMap> builtin_height_map(const std::string& name, int width, int height) {
  const std::unique_ptr<HeightRows> rows = builtin_height_rows(name, width, height);
  if (!rows) return std::nullopt;
  return height_map(*rows);
}

std::vector<std::string> builtin_height_map_names() { return {"bricks", "ripples", "noise"}; }

}  // namespace bm::golden
