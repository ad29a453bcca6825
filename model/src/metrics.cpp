#include "bm/model/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bm/golden/angular.hpp"
#include "bm/model/host_interface.hpp"

namespace bm::model {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CodeImage reference_codes(const golden::Image& intensity, int output_bits) {
  const double max_code = std::ldexp(1.0, output_bits) - 1.0;
  CodeImage c(intensity.width, intensity.height);
  for (std::size_t k = 0; k < intensity.data.size(); ++k) {
    c.data[k] =
        static_cast<std::uint16_t>(std::lround(std::clamp(intensity.data[k], 0.0, 1.0) * max_code));
  }
  return c;
}

CodeError compare_codes(const CodeImage& test, const CodeImage& reference,
                        const golden::Grid<std::uint8_t>& mask, int output_bits) {
  CodeError e;
  double sum = 0.0, sum_sq = 0.0, sum_signed = 0.0;
  std::int64_t exact = 0, within = 0;
  // Codes have at most 16 bits: errors lie in [-(2^16 - 1), 2^16 - 1].
  int lo = 0, hi = -1;
  std::vector<std::int64_t> all(2 * 65536, 0);
  for (std::size_t k = 0; k < test.data.size(); ++k) {
    if (!mask.data[k]) continue;
    const int signed_error = static_cast<int>(test.data[k]) - static_cast<int>(reference.data[k]);
    const double d = std::fabs(static_cast<double>(signed_error));
    ++e.pixels;
    e.max_abs = std::max(e.max_abs, d);
    sum += d;
    sum_sq += d * d;
    sum_signed += signed_error;
    exact += d == 0.0;
    within += d <= 1.0;
    ++all[static_cast<std::size_t>(signed_error + 65536)];
    if (hi < lo) {
      lo = hi = signed_error;
    } else {
      lo = std::min(lo, signed_error);
      hi = std::max(hi, signed_error);
    }
  }
  if (e.pixels == 0) return e;
  const double n = static_cast<double>(e.pixels);
  e.mean_abs = sum / n;
  e.mean_signed = sum_signed / n;
  e.exact_percent = 100.0 * static_cast<double>(exact) / n;
  e.within_one_percent = 100.0 * static_cast<double>(within) / n;
  const double peak = std::ldexp(1.0, output_bits) - 1.0;
  e.psnr_db = sum_sq == 0.0 ? std::numeric_limits<double>::infinity()
                            : 10.0 * std::log10(peak * peak / (sum_sq / n));
  e.histogram_min = lo;
  e.histogram.assign(all.begin() + (lo + 65536), all.begin() + (hi + 65536) + 1);
  return e;
}

AngleError texel_normal_error(const golden::NormalMap& normals, const Params& p) {
  std::vector<double> degrees;
  degrees.reserve(normals.data.size());
  for (const golden::Vec3& n : normals.data) {
    const Texel t = quantize_texel(n, p);
    const golden::Vec3 q =
        golden::from_angles({texel_theta_radians(t, p), texel_phi_radians(t, p)});
    const double c = std::clamp(golden::dot(q, golden::normalize(n)), -1.0, 1.0);
    degrees.push_back(std::acos(c) * 180.0 / kPi);
  }
  AngleError e;
  if (degrees.empty()) return e;
  e.max_degrees = *std::max_element(degrees.begin(), degrees.end());
  e.p99_degrees = percentile(std::move(degrees), 99.0);
  return e;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()) / 100.0));
  const std::size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

}  // namespace bm::model
