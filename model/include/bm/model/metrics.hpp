#pragma once
// Error metrics of the precision study, in output LSBs.
#include <cstdint>
#include <vector>

#include "bm/golden/grid.hpp"
#include "bm/golden/normal_map.hpp"
#include "bm/model/params.hpp"

namespace bm::model {

using CodeImage = golden::Grid<std::uint16_t>;

// A float intensity image as the codes a perfect B-bit output would hold:
// round(clamp(I, 0, 1) (2^B - 1)).
CodeImage reference_codes(const golden::Image& intensity, int output_bits);

struct CodeError {
  std::int64_t pixels = 0;  // pixels compared (covered in the mask)
  double max_abs = 0.0;     // LSBs
  double mean_abs = 0.0;
  double exact_percent = 0.0;
  double within_one_percent = 0.0;
  double psnr_db = 0.0;  // infinite when the images are identical
  double mean_signed = 0.0;  // test - reference, LSBs: the bias
  // Pixels by signed error test - reference in LSBs (codes are integers):
  // histogram[e - histogram_min] pixels have error e.
  int histogram_min = 0;
  std::vector<std::int64_t> histogram;
  std::int64_t pixels_with_error(int lsb) const {
    const int k = lsb - histogram_min;
    return k < 0 || k >= static_cast<int>(histogram.size()) ? 0
                                                            : histogram[static_cast<std::size_t>(k)];
  }
};

// Compares test against reference over the pixels where mask is non-zero.
CodeError compare_codes(const CodeImage& test, const CodeImage& reference,
                        const golden::Grid<std::uint8_t>& mask, int output_bits);

struct AngleError {
  double max_degrees = 0.0;
  double p99_degrees = 0.0;
};

// Angle between each float normal and the normal its quantized texel encodes.
AngleError texel_normal_error(const golden::NormalMap& normals, const Params& p);

// The p-th percentile (0..100) by nearest rank; 0 for an empty list.
double percentile(std::vector<double> values, double p);

}  // namespace bm::model
