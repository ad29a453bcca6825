#pragma once
// Image files for the CLI: height maps in (PNG, PGM), normal maps in (RGB PNG),
// results out (PNG, PFM). Readers pick the format by the file's magic bytes,
// never by its extension, and take sample values as they are: no gamma, sRGB
// or colour-profile conversion, because the pipeline treats them as data.
//
// Every failure throws FileError whose message is one line that starts with
// the quoted path, e.g. "'maps/x.png': cannot open: No such file or
// directory", so the CLI can print it unchanged.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bm/golden/grid.hpp"

namespace bm::cli {

class OutputSet;

// Width and height are each limited so that a hostile header cannot make a
// reader allocate gigabytes; readers check it before allocating anything.
inline constexpr int kMaxImageDimension = 8192;

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Rgb8 {
  std::uint8_t r, g, b;
};

using Rgb8Image = golden::Grid<Rgb8>;
using Gray8Image = golden::Grid<std::uint8_t>;

// A height map from a grayscale PNG (bit depth 1 to 16, no alpha) or a PGM
// (P2 plain or P5 raw, maxval 1..65535, 16-bit P5 samples big-endian).
// Height = raw sample / max, where max is 2^depth - 1 for PNG (255 or 65535
// for the usual depths) and maxval for PGM. A tRNS chunk is ignored. Row 0 is
// the top row of the file.
golden::HeightMap load_height_map(const std::string& path);

// An 8-bit RGB PNG (a normal map). Any other PNG kind (16-bit, grayscale,
// alpha, palette) is an error naming what the file holds. Row 0 is the top
// row; a tRNS chunk is ignored.
Rgb8Image load_rgb8_png(const std::string& path);

// Writers replace path atomically (see write_atomically): after a failure no
// file and no temporary is left, and an existing file is untouched. They
// reject empty images and images beyond kMaxImageDimension. The PNGs carry no
// gamma or colour chunks.
// The overloads with an OutputSet write into the set (output_set.hpp): the
// file appears at commit(), with the set's other files.
void write_png(const std::string& path, const Gray8Image& image);
void write_png(const std::string& path, const Rgb8Image& image);
void write_png(OutputSet& outputs, const std::string& path, const Gray8Image& image);
void write_png(OutputSet& outputs, const std::string& path, const Rgb8Image& image);
// The bytes write_png would write, in memory (to embed an image in a page).
std::string encode_png(const Gray8Image& image);
std::string encode_png(const Rgb8Image& image);

// Grayscale little-endian PFM: "Pf\n<w> <h>\n-1.0\n" and float32 samples,
// bottom row first as the format requires (row height-1 of the grid is written
// first). Samples are rounded to float; NaN, infinities and values beyond the
// float range are errors naming the pixel.
void write_pfm(const std::string& path, const golden::Image& image);
void write_pfm(OutputSet& outputs, const std::string& path, const golden::Image& image);

// A grayscale PFM ("Pf") of either byte order (by the sign of the scale; its
// magnitude is ignored). Colour PFM ("PF") is an error, so are non-finite
// samples, reported as (column, row) with row 0 the top row. Returns the grid
// with row 0 = top row of the image, i.e. the last row stored in the file.
golden::Image read_pfm(const std::string& path);

}  // namespace bm::cli
