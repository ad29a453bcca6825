#include "bm/cli/intensity_image.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "bm/cli/image_io.hpp"
#include "bm/cli/option_values.hpp"

namespace bm::cli {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

ImageFormat image_format_of(const std::string& option, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return ImageFormat::kPng;
  if (ext == ".pfm") return ImageFormat::kPfm;
  throw UsageError(option + ": '" + path + "' must end in .png or .pfm");
}

long long write_intensity_image(OutputSet& outputs, const std::string& path,
                                const golden::Image& image) {
  if (image_format_of("--out", path) == ImageFormat::kPfm) {
    write_pfm(outputs, path, image);
    return 0;
  }
  Gray8Image gray(image.width, image.height);
  long long clipped = 0;
  for (std::size_t k = 0; k < image.data.size(); ++k) {
    const double x = image.data[k];
    if (x < 0.0 || x > 1.0) ++clipped;
    gray.data[k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
  }
  write_png(outputs, path, gray);
  return clipped;
}

void write_code_image(OutputSet& outputs, const std::string& option, const std::string& path,
                      const golden::Grid<std::uint16_t>& codes, int bits) {
  const double max_code = std::ldexp(1.0, bits) - 1.0;
  if (image_format_of(option, path) == ImageFormat::kPfm) {
    golden::Image image(codes.width, codes.height);
    for (std::size_t k = 0; k < codes.data.size(); ++k) image.data[k] = codes.data[k] / max_code;
    write_pfm(outputs, path, image);
    return;
  }
  if (bits > 8) {
    throw UsageError(option + ": an 8-bit PNG cannot hold " + std::to_string(bits) +
                     "-bit output codes; write .pfm");
  }
  write_png(outputs, path, code_image_gray(codes, bits));
}

Gray8Image code_image_gray(const golden::Grid<std::uint16_t>& codes, int bits) {
  const double max_code = std::ldexp(1.0, bits) - 1.0;
  Gray8Image gray(codes.width, codes.height);
  for (std::size_t k = 0; k < codes.data.size(); ++k) {
    gray.data[k] = static_cast<std::uint8_t>(std::lround(codes.data[k] * 255.0 / max_code));
  }
  return gray;
}

std::string tagged_path(const std::string& path, const std::string& tag) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return path + "-" + tag;
  }
  return path.substr(0, dot) + "-" + tag + path.substr(dot);
}

}  // namespace bm::cli
