#include "bm/model/angle.hpp"

#include <cmath>

#include "bm/model/fixed.hpp"

namespace bm::model {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double angle_to_radians(std::int64_t angle, int bits) {
  return static_cast<double>(angle) * (2.0 * kPi) / std::ldexp(1.0, bits);
}

std::int64_t radians_to_angle(double radians, int bits) {
  // Nearest, ties to even, as every host quantization (DATAPATH.md section 1).
  const double units = radians / (2.0 * kPi) * std::ldexp(1.0, bits);
  return wrap_angle(
      from_double(units, Format{62, 62, true}, Rounding::kConvergent, Overflow::kSaturate).raw,
      bits);
}

}  // namespace bm::model
