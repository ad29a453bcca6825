#pragma once
// A decoded texture image, as stored in a file: no gamma conversion, no
// channel expansion, row 0 is the top row of the image.
#include <cstdint>
#include <string>
#include <vector>

#include "bm/scene/import_options.hpp"

namespace bm::scene {

struct TextureImage {
  int width = 0;
  int height = 0;
  int channels = 0;     // 1 gray, 2 gray+alpha, 3 RGB, 4 RGBA
  int source_bits = 8;  // bits per sample in the file: 8 or 16
  // width * height * channels samples, interleaved, row by row from the top.
  // 16-bit values: the file's 16-bit code; 8-bit codes c are stored as c * 257,
  // which is exact: c / 255 == (c * 257) / 65535.
  std::vector<std::uint16_t> samples;

  // The sample at column x (0 = left), row y (0 = top), in [0, 1]. The caller
  // keeps x, y and channel in range.
  double at(int x, int y, int channel) const {
    const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                       static_cast<std::size_t>(channels) +
                   static_cast<std::size_t>(channel);
    return samples[i] / 65535.0;
  }
};

// Decodes a PNG (8 or 16 bit), JPEG or TGA image held in memory. On failure
// throws ImportError(file, element, problem) naming why: not an image stb can
// read, a side over options.max_texture_side, a zero size.
TextureImage decode_texture_image(const std::vector<unsigned char>& bytes, const std::string& file,
                                  const std::string& element, const ImportOptions& options);

}  // namespace bm::scene
