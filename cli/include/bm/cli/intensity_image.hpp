#pragma once
// Writing a rendered intensity image in the format its file name asks for.
// PNG is 8-bit: intensities are mapped to round(255 I) and values outside
// [0, 1] cannot be stored, so they are clipped and counted, and the caller
// reports the count. PFM keeps the exact float values.
#include <cstdint>
#include <string>

#include "bm/cli/image_io.hpp"
#include "bm/golden/grid.hpp"

namespace bm::cli {

class OutputSet;

enum class ImageFormat { kPng, kPfm };

// By extension (.png or .pfm, case-insensitive); UsageError otherwise.
ImageFormat image_format_of(const std::string& option, const std::string& path);

// The file name's extension in lower case with its dot (".png"), or "" when
// the last path component has none.
std::string lower_extension(const std::string& path);

// Into `outputs` (output_set.hpp). Returns the number of pixels clipped to
// fit the format (0 for PFM).
long long write_intensity_image(OutputSet& outputs, const std::string& path,
                                const golden::Image& image);

// The datapath's output codes of `bits` bits: PFM as code / (2^bits - 1);
// PNG as 8-bit, which holds codes of up to 8 bits exactly (UsageError
// naming `option` for wider codes).
// The codes of `bits` bits as 8-bit grey levels, code * 255 / (2^bits - 1)
// rounded (the PNG write_code_image writes).
Gray8Image code_image_gray(const golden::Grid<std::uint16_t>& codes, int bits);
void write_code_image(OutputSet& outputs, const std::string& option, const std::string& path,
                      const golden::Grid<std::uint16_t>& codes, int bits);

// "dir/name.png" -> "dir/name-<tag>.png"
std::string tagged_path(const std::string& path, const std::string& tag);

}  // namespace bm::cli
