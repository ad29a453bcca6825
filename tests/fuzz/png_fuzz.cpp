// The PNG readers: load_height_map (grayscale) and load_rgb8_png (RGB) on the
// same bytes. FileError is the documented failure of both.
#include <cstddef>
#include <cstdint>

#include "bm/cli/image_io.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = bm::fuzz::write_input("input.png", bm::fuzz::as_text(data, size));
  try {
    bm::cli::load_height_map(path);
  } catch (const bm::cli::FileError&) {
  }
  try {
    bm::cli::load_rgb8_png(path);
  } catch (const bm::cli::FileError&) {
  }
  return 0;
}
